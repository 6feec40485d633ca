// The `design` object of a study: its type, size and seed, and a nested design's inner set.
#include "studies/spec/spec_design.hpp"

#include <cmath>
#include <cstdio>
#include <set>

#include "studies/spec/limits.hpp"
#include "studies/spec/spec_reader.hpp"

namespace spinfin::studies {

namespace {

const std::string kInnerPtr = "/design/inner";

DesignSpec parse_spec(const nlohmann::json& j, const std::string& ptr, const std::vector<std::string>& keys) {
  DesignSpec d;
  require_object(j, ptr);
  allow_only(j, ptr, keys);
  if (j.contains("type")) {
    const std::string tptr = pointer_join(ptr, "type");
    const std::string t = string_at(j["type"], tptr);
    const auto names = design_type_names();
    std::size_t i = 0;
    while (i < names.size() && names[i] != t) ++i;
    if (i == names.size())
      throw SpecError(tptr, "unknown design type '" + t + "' (closest: '" + closest(t, names) +
                                "'; allowed: grid, zip, one_at_a_time, latin_hypercube, monte_carlo, sobol)", &j["type"]);
    d.type = static_cast<DesignType>(i);
  }
  const std::string sptr = pointer_join(ptr, "samples");
  if (is_random(d.type)) {
    d.samples = count_at(require_key(j, "samples", ptr), sptr, 1);
  } else if (j.contains("samples")) {
    throw SpecError(sptr, "'samples' is used by latin_hypercube, monte_carlo and sobol designs only; a " +
                              design_type_name(d.type) + " design's size follows from its values");
  }
  if (j.contains("seed")) d.seed = count_at(j["seed"], pointer_join(ptr, "seed"), 0);
  return d;
}

// The samples of one level, or a SpecError at `ptr` when it is beyond the limits.
double level_size(const std::vector<Parameter>& params, const DesignSpec& d, const std::string& ptr) {
  if (d.type == DesignType::zip) {
    for (std::size_t i = 1; i < params.size(); ++i)
      if (params[i].values.size() != params[0].values.size())
        throw SpecError(pointer_join(pointer_join(ptr, i), "values"),
                        "a zip design needs equal lengths: " + std::to_string(params[i].values.size()) +
                            " values here, " + std::to_string(params[0].values.size()) + " in " + pointer_join(ptr, 0));
    return static_cast<double>(params.front().values.size());
  }
  if (d.type == DesignType::one_at_a_time) {
    double n = 1;
    for (const auto& p : params) n += static_cast<double>(p.values.size());
    return n;
  }
  if (d.type == DesignType::grid) {
    double n = 1;
    for (const auto& p : params) n *= static_cast<double>(p.values.size());
    if (auto why = beyond_limit(n, kMaxSamples, 0.0, "grid samples"); !why.empty()) throw SpecError(ptr, why);
    return n;
  }
  if (d.type == DesignType::sobol) {  // N base points, each d + 2 rows: A, B and A with column i of B
    const double dims = static_cast<double>(params.size());
    if (2.0 * dims > kMaxSobolDimensions)
      throw SpecError(ptr, "a sobol design of " + std::to_string(params.size()) + " parameters needs " +
                               std::to_string(2 * params.size()) + " Sobol' dimensions, more than the " +
                               std::to_string(kMaxSobolDimensions) + " its direction numbers cover");
    const double rows = static_cast<double>(d.samples) * (dims + 2.0);
    if (auto why = beyond_limit(rows, static_cast<double>(kMaxSamples), 0.0, "samples (N base points x (parameters + 2))");
        !why.empty()) {
      const nlohmann::json value = d.samples;
      throw SpecError("/design/samples", why, &value);
    }
    return rows;
  }
  const double n = static_cast<double>(d.samples);
  const bool lhs = d.type == DesignType::latin_hypercube;
  const double max = lhs ? 4294967295.0 : static_cast<double>(kMaxSamples);  // LHS strata are 32-bit
  const double bytes = lhs ? 4.0 * static_cast<double>(params.size()) : 0.0;
  if (auto why = beyond_limit(n, max, bytes, "samples"); !why.empty()) {
    const nlohmann::json value = d.samples;
    const std::string where = ptr == "/parameters" ? "/design/samples" : kInnerPtr + "/samples";
    throw SpecError(where, why + (lhs ? " for the strata of a latin_hypercube of " + std::to_string(params.size()) +
                                            " parameters" : ""), &value);
  }
  return n;
}

}  // namespace

DesignSpec parse_design(const nlohmann::json& doc) {
  if (!doc.contains("design")) return {};
  return parse_spec(doc["design"], "/design", {"type", "samples", "seed", "inner"});
}

std::optional<InnerDesign> parse_inner(const nlohmann::json& doc, const ParameterContext& ctx) {
  if (!doc.contains("design") || !doc["design"].contains("inner")) return std::nullopt;
  const nlohmann::json& j = doc["design"]["inner"];
  if (ctx.design == DesignType::sobol)
    throw SpecError(kInnerPtr, "a sobol design takes no inner design: its indices are over all of its parameters "
                               "(put the asymmetries in /parameters)");
  if (j.is_object() && j.contains("inner"))
    throw SpecError(pointer_join(kInnerPtr, "inner"), "an inner design holds no inner design of its own (one level of nesting)");
  InnerDesign in;
  in.design = parse_spec(j, kInnerPtr, {"type", "samples", "seed", "parameters", "quantiles", "worst"});
  if (in.design.type == DesignType::sobol)
    throw SpecError(pointer_join(kInnerPtr, "type"), "a sobol design is an outer design only (its indices come from the whole "
                                                     "study); use monte_carlo or latin_hypercube inside");
  const std::string pptr = pointer_join(kInnerPtr, "parameters");
  const nlohmann::json& params = require_key(j, "parameters", kInnerPtr);
  if (!params.is_array() || params.empty())
    throw SpecError(pptr, "must be a non-empty array of parameters (as /parameters)", &params);
  ParameterContext inner_ctx = ctx;
  inner_ctx.design = in.design.type;
  for (std::size_t i = 0; i < params.size(); ++i)
    in.parameters.push_back(parse_parameter(params[i], pointer_join(pptr, i), inner_ctx));
  return in;
}

std::string quantile_name(double q) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", 100.0 * q);
  std::string s = text;
  if (s.size() == 1) s = "0" + s;  // q05, not q5
  for (char& c : s)
    if (c == '.') c = '_';
  return "q" + s;
}

void parse_inner_summary(const nlohmann::json& doc, Study& s) {
  if (!s.inner) return;
  const nlohmann::json& j = doc["design"]["inner"];
  AggregateOptions& o = s.inner->summary;
  if (j.contains("quantiles")) {
    const std::string ptr = pointer_join(kInnerPtr, "quantiles");
    const nlohmann::json& q = j["quantiles"];
    if (!q.is_array()) throw SpecError(ptr, "must be an array of probabilities in [0, 1]", &q);
    o.quantiles.clear();
    std::set<std::string> names;
    for (std::size_t k = 0; k < q.size(); ++k) {
      const std::string qptr = pointer_join(ptr, k);
      const double v = number_at(q[k], qptr);
      if (v < 0.0 || v > 1.0) throw SpecError(qptr, "a quantile is a probability in [0, 1]", &q[k]);
      if (!names.insert(quantile_name(v)).second) throw SpecError(qptr, "quantile listed twice", &q[k]);
      o.quantiles.push_back(v);
    }
  }
  if (!s.evaluator) return;
  std::vector<std::string> numeric;
  for (const OutputColumn& c : s.selected_outputs())
    if (c.numeric()) numeric.push_back(c.name);
  o.worst_output = numeric.empty() ? "" : numeric.front();
  o.worst_is_max = true;
  if (!j.contains("worst")) return;
  const std::string ptr = pointer_join(kInnerPtr, "worst");
  const nlohmann::json& w = require_object(j["worst"], ptr);
  allow_only(w, ptr, {"output", "sense"});
  const std::string optr = pointer_join(ptr, "output");
  o.worst_output = string_at(require_key(w, "output", ptr), optr);
  if (std::find(numeric.begin(), numeric.end(), o.worst_output) == numeric.end())
    throw SpecError(optr, "'" + o.worst_output + "' is not a selected numeric output (closest: '" +
                              closest(o.worst_output, numeric) + "')", &w["output"]);
  if (w.contains("sense")) {
    const std::string sense = string_at(w["sense"], pointer_join(ptr, "sense"));
    if (sense != "min" && sense != "max")
      throw SpecError(pointer_join(ptr, "sense"), "must be \"min\" (the smallest value is the worst) or \"max\"", &w["sense"]);
    o.worst_is_max = sense == "max";
  }
}

void check_design(const Study& s) {
  double n = level_size(s.parameters, s.design, "/parameters");
  if (s.inner) {
    n *= level_size(s.inner->parameters, s.inner->design, pointer_join(kInnerPtr, "parameters"));
    if (auto why = beyond_limit(n, kMaxSamples, 0.0, "samples (outer x inner)"); !why.empty()) throw SpecError("/design", why);
  }
}

nlohmann::json resolved_parameter(const Parameter& p, DesignType design) {
  nlohmann::json e = {{"path", p.path.text}, {"name", p.column}};
  if (!p.distribution) {
    e["values"] = p.values;
    if (design == DesignType::one_at_a_time) e["nominal"] = p.nominal;
    return e;
  }
  const Distribution& d = *p.distribution;
  e["distribution"] = {{"type", distribution_type_name(d.type)}};
  if (d.type == DistributionType::choice) {
    std::vector<double> probabilities;  // normalised weights, from the cumulative ones
    for (std::size_t k = 0; k < d.cumulative.size(); ++k)
      probabilities.push_back(d.cumulative[k] - (k == 0 ? 0.0 : d.cumulative[k - 1]));
    e["distribution"]["values"] = d.choices, e["distribution"]["weights"] = probabilities;
  } else {
    if (d.type != DistributionType::uniform) e["distribution"]["mean"] = d.mean, e["distribution"]["std"] = d.std;
    if (d.type != DistributionType::normal) e["distribution"]["min"] = d.min, e["distribution"]["max"] = d.max;
  }
  return e;
}

nlohmann::json resolved_design(const Study& s) {
  const auto spec = [](const DesignSpec& d) {
    nlohmann::json r = {{"type", design_type_name(d.type)}};
    if (is_random(d.type)) r["samples"] = d.samples, r["seed"] = d.seed;
    return r;
  };
  nlohmann::json r = spec(s.design);
  if (!s.inner) return r;
  nlohmann::json in = spec(s.inner->design);
  in["parameters"] = nlohmann::json::array();
  for (const auto& p : s.inner->parameters) in["parameters"].push_back(resolved_parameter(p, s.inner->design.type));
  in["quantiles"] = s.inner->summary.quantiles;
  if (!s.inner->summary.worst_output.empty())
    in["worst"] = {{"output", s.inner->summary.worst_output}, {"sense", s.inner->summary.worst_is_max ? "max" : "min"}};
  r["inner"] = std::move(in);
  return r;
}

}  // namespace spinfin::studies
