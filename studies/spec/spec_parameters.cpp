// Parsing of one study parameter: its path, its values (list designs) or its distribution
// (random designs), checked against the base document and the evaluator's declared inputs.
#include "studies/spec/spec_parameters.hpp"

#include <climits>
#include <cmath>
#include <string_view>

#include "studies/scenario/fin_layout.hpp"
#include "studies/spec/limits.hpp"
#include "studies/spec/notice.hpp"
#include "studies/spec/spec_reader.hpp"

namespace spinfin::studies {

namespace {

// What one parameter value costs in memory (a nlohmann::json number), for the list limit.
constexpr double kJsonValueBytes = sizeof(nlohmann::json);

const std::vector<std::string> kParameterKeys = {"path", "name", "values", "range", "nominal", "distribution"};

std::vector<nlohmann::json> expand_range(const nlohmann::json& r, const std::string& ptr) {
  require_object(r, ptr);
  allow_only(r, ptr, {"from", "to", "count", "step"});
  const double from = number_at(require_key(r, "from", ptr), pointer_join(ptr, "from"));
  const double to = number_at(require_key(r, "to", ptr), pointer_join(ptr, "to"));
  const bool has_count = r.contains("count"), has_step = r.contains("step");
  if (has_count == has_step) throw SpecError(ptr, "give exactly one of 'count' and 'step'", &r);
  std::vector<nlohmann::json> values;
  if (has_count) {
    const std::uint64_t n = count_at(r["count"], pointer_join(ptr, "count"), 0);
    if (n == 0) throw SpecError(ptr, "empty range", &r);
    if (auto why = beyond_limit(static_cast<double>(n), kMaxListValues, kJsonValueBytes, "values"); !why.empty())
      throw SpecError(pointer_join(ptr, "count"), why, &r["count"]);
    if (n == 1 && from != to) throw SpecError(ptr, "count 1 needs from == to", &r);
    const double span = to - from;  // may overflow (from -1e308 to 1e308): then weighted ends
    for (std::uint64_t i = 0; i < n; ++i) {  // endpoints exact: the last value is `to` itself
      const double k = static_cast<double>(i), last = static_cast<double>(n - 1);
      values.emplace_back(i + 1 == n ? to : std::isfinite(span) ? from + span * k / last : from * ((last - k) / last) + to * (k / last));
    }
    return values;
  }
  const double step = number_at(r["step"], pointer_join(ptr, "step"));
  if (step == 0.0 || (to - from) / step < 0.0) throw SpecError(ptr, "empty range", &r);
  const auto count = step > 0.0 ? points_in_range(from, to, step) : points_in_range(to, from, -step);
  if (!count) throw SpecError(ptr, "the step is too small for the span: more than 2^53 values", &r);
  if (auto why = beyond_limit(static_cast<double>(*count), kMaxListValues, kJsonValueBytes, "values"); !why.empty())
    throw SpecError(ptr, why, &r);
  const std::uint64_t n = *count;
  // Integer ranges stay integers, computed in checked 64-bit arithmetic (from + i step must stay
  // within a long long).
  const auto signed_integer = [](const nlohmann::json& v, long long& out) {
    if (!v.is_number_integer()) return false;
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(LLONG_MAX)) return false;
    out = v.get<long long>();
    return true;
  };
  long long first = 0, increment = 0;
  const bool integers = signed_integer(r["from"], first) && signed_integer(r["step"], increment);
  if (r["from"].is_number_integer() && r["step"].is_number_integer() && !integers)
    throw SpecError(ptr, "'from' or 'step' is beyond the range of a 64-bit integer", &r);
  for (std::uint64_t i = 0; i < n; ++i) {
    if (integers) {
      long long offset = 0, value = 0;
      if (__builtin_mul_overflow(static_cast<long long>(i), increment, &offset) || __builtin_add_overflow(first, offset, &value))
        throw SpecError(ptr, "the values leave the range of a 64-bit integer", &r);
      values.emplace_back(value);
    } else {
      const double k = static_cast<double>(i), value = from + step * k;
      // step * k may overflow where the value does not (from -1e308 in steps of 1e307): in halves.
      values.emplace_back(std::isfinite(value) ? value : (from / 2.0 + step / 2.0 * k) * 2.0);
    }
  }
  return values;
}

// A discrete distribution: "values" (non-empty) with optional "weights" (same length, >= 0,
// not all 0; default equal), kept as cumulative probabilities.
void parse_choices(const nlohmann::json& d, const std::string& ptr, Distribution& dist) {
  const std::string vptr = pointer_join(ptr, "values");
  const nlohmann::json& values = require_key(d, "values", ptr);
  if (!values.is_array()) throw SpecError(vptr, "must be an array", &values);
  if (values.empty()) throw SpecError(vptr, "empty list", &values);
  std::vector<double> weights(values.size(), 1.0);
  if (d.contains("weights")) {
    const std::string wptr = pointer_join(ptr, "weights");
    const nlohmann::json& w = d["weights"];
    if (!w.is_array() || w.size() != values.size())
      throw SpecError(wptr, "must be an array of " + std::to_string(values.size()) + " numbers, one per value", &w);
    for (std::size_t i = 0; i < w.size(); ++i) {
      weights[i] = number_at(w[i], pointer_join(wptr, i));  // finite
      if (!(weights[i] >= 0.0))
        throw SpecError(pointer_join(wptr, i), "a weight must be finite and >= 0", &w[i]);
    }
  }
  double total = 0.0;
  for (const double w : weights) total += w;
  if (!(total > 0.0)) throw SpecError(pointer_join(ptr, "weights"), "the weights must not all be 0", &d["weights"]);
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    dist.choices.push_back(values[i]);
    sum += weights[i];
    dist.cumulative.push_back(i + 1 == values.size() ? 1.0 : sum / total);
  }
}

Distribution parse_distribution(const nlohmann::json& d, const std::string& ptr) {
  require_object(d, ptr);
  const std::string type = string_at(require_key(d, "type", ptr), pointer_join(ptr, "type"));
  Distribution dist;
  const auto num = [&](const char* key) { return number_at(require_key(d, key, ptr), pointer_join(ptr, key)); };
  if (type == "uniform") {
    allow_only(d, ptr, {"type", "min", "max"});
    dist.type = DistributionType::uniform;
    dist.min = num("min"), dist.max = num("max");
  } else if (type == "normal") {
    allow_only(d, ptr, {"type", "mean", "std"});
    dist.type = DistributionType::normal;
    dist.mean = num("mean"), dist.std = num("std");
  } else if (type == "truncated_normal") {
    allow_only(d, ptr, {"type", "mean", "std", "min", "max"});
    dist.type = DistributionType::truncated_normal;
    dist.mean = num("mean"), dist.std = num("std"), dist.min = num("min"), dist.max = num("max");
  } else if (type == "choice") {
    allow_only(d, ptr, {"type", "values", "weights"});
    dist.type = DistributionType::choice;
    parse_choices(d, ptr, dist);
    return dist;  // the values are checked against the parameter's path by the caller
  } else {
    const std::vector<std::string> names = distribution_type_names();
    std::string allowed;
    for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
    throw SpecError(pointer_join(ptr, "type"),
                    "unknown distribution '" + type + "' (closest: '" + closest(type, names) + "'; allowed: " + allowed + ")",
                    &d["type"]);
  }
  if (dist.type != DistributionType::normal && !(dist.min < dist.max))
    throw SpecError(ptr, "empty range: min must be below max", &d);
  if (dist.type != DistributionType::uniform && !(dist.std > 0.0))
    throw SpecError(pointer_join(ptr, "std"), "must be > 0", &d["std"]);
  if (dist.type == DistributionType::truncated_normal) {
    const double mass = normal_cdf((dist.max - dist.mean) / dist.std) - normal_cdf((dist.min - dist.mean) / dist.std);
    if (!(mass > 1e-12)) throw SpecError(ptr, "[min, max] holds no probability of this normal", &d);
  }
  return dist;
}

// The kind of JSON value a base field holds, for type checks of parameter values.
const char* scalar_kind(const nlohmann::json& v) {
  if (v.is_number()) return "number";
  if (v.is_string()) return "string";
  if (v.is_boolean()) return "boolean";
  return nullptr;
}

void check_value(const Parameter& p, const nlohmann::json& v, const std::string& ptr, const char* expected) {
  if (p.role != ParameterRole::plain) {
    if (auto why = check_fin_layout_value(p.path.last_key(), v); !why.empty()) throw SpecError(ptr, why, &v);
    return;
  }
  const char* got = scalar_kind(v);
  if (got == nullptr) throw SpecError(ptr, "a parameter value must be a number, string or boolean", &v);
  if (v.is_number() && !std::isfinite(v.get<double>())) throw SpecError(ptr, "must be finite", &v);
  if (expected != nullptr && std::string(got) != expected)
    throw SpecError(ptr, std::string("wrong type: expected a ") + expected + ", got a " + got, &v);
}

// The expected value type at the path ("number" for declared numeric inputs, else the type of
// the base value there), or nullptr when anything scalar goes.
const char* expected_kind(const nlohmann::json& base, const Parameter& p, const InputSpec* input) {
  if (input != nullptr && input->numeric) return "number";
  try {  // the type of the base value there ([*]: that of the first element)
    nlohmann::json::json_pointer pointer;
    for (const auto& s : p.path.steps)
      pointer /= s.is_index ? std::to_string(s.index == PathStep::kAll ? 0 : s.index) : s.key;
    return scalar_kind(base.at(pointer));
  } catch (const std::exception&) {
    return nullptr;  // a new input with a default: any scalar
  }
}

}  // namespace

Parameter parse_parameter(const nlohmann::json& j, const std::string& ptr, const ParameterContext& ctx) {
  require_object(j, ptr);
  allow_only(j, ptr, kParameterKeys);
  Parameter p;
  const std::string path_ptr = pointer_join(ptr, "path");
  const std::string text = string_at(require_key(j, "path", ptr), path_ptr);
  try {
    p.path = ParameterPath::parse(text);
  } catch (const std::invalid_argument& e) {
    throw SpecError(path_ptr, e.what(), &j["path"]);
  }
  // A renamed vehicle key (docs/names.md): the old path still reaches the value, with a notice.
  constexpr std::string_view kOldCgKey = "cg_offset_m";
  if (p.path.last_key() == kOldCgKey) {
    const std::string renamed = text.substr(0, text.size() - kOldCgKey.size()) + "cg_offset_y_m";
    p.path = ParameterPath::parse(renamed);
    notice_once(path_ptr + ": '" + text + "' is now '" + renamed + "' (the vehicle key cg_offset_m was renamed)");
  }
  const std::string& last = p.path.last_key();
  p.role = last == kFinCountKey ? ParameterRole::fin_count : last == kFinLayoutKey ? ParameterRole::fin_layout : ParameterRole::plain;

  // Where the value goes must exist: in the base document, or as a declared input of the kind.
  const InputSpec* input = nullptr;
  if (ctx.inputs != nullptr) {
    std::vector<std::string> names;
    for (const auto& in : *ctx.inputs) {
      names.push_back(in.key);
      if (!p.path.steps[0].is_index && in.key == p.path.steps[0].key) input = &in;
    }
    if (ctx.strict && input == nullptr)
      throw SpecError(path_ptr, "'" + p.path.steps[0].key + "' is not an input of kind '" + ctx.kind + "' (closest: '" +
                                    closest(p.path.steps[0].key, names) + "')", &j["path"]);
    if (ctx.strict && p.path.steps.size() > 1)
      throw SpecError(path_ptr, "input '" + p.path.steps[0].key + "' of kind '" + ctx.kind + "' is a single value", &j["path"]);
  }
  if (p.role == ParameterRole::plain) {
    // A declared input of a strict kind may be absent from the base (it has a default); in a
    // nested document (scenario, vehicle) the last key may be new too: a field left at its
    // default. Its spelling is then checked by the kind on the base with each value
    // (spec_values.hpp), so a typo still fails before anything runs.
    const bool may_be_new =
        (input != nullptr && p.path.steps.size() == 1) || (ctx.values_checked && !ctx.strict && p.path.steps.size() > 1);
    if (auto why = check_path(ctx.base, p.path, may_be_new); !why.empty()) throw SpecError(path_ptr, why, &j["path"]);
  } else {
    if (p.path.text.find("[*]") != std::string::npos)
      throw SpecError(path_ptr, "a " + last + " parameter names one fin set: use an index, not [*]", &j["path"]);
    ParameterPath owner = p.path;
    owner.steps.pop_back();
    const nlohmann::json* node = &ctx.base;
    if (!owner.steps.empty()) {
      owner.steps.push_back(PathStep{false, "fins", 0});
      owner.steps.push_back(PathStep{true, "", 0});
      if (auto why = check_path(ctx.base, owner, false); !why.empty())
        throw SpecError(path_ptr, "a " + last + " parameter needs a 'fins' array beside it: " + why, &j["path"]);
    } else if (!node->contains("fins") || !(*node)["fins"].is_array() || (*node)["fins"].empty()) {
      throw SpecError(path_ptr, "a " + last + " parameter needs a 'fins' array beside it", &j["path"]);
    }
  }

  p.column = last.empty() ? p.path.text : last;
  if (j.contains("name")) p.column = string_at(j["name"], pointer_join(ptr, "name"));
  for (const char c : p.column)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '[' || c == ']')) {
      // The rejected text: the name given, else the path the column is named after.
      const bool named = j.contains("name");
      throw SpecError(named ? pointer_join(ptr, "name") : path_ptr, "a column name may hold letters, digits and _ . - [ ] only",
                      named ? &j["name"] : &j["path"]);
    }

  const char* expected = expected_kind(ctx.base, p, input);
  const bool random = is_random(ctx.design);
  if (random) {
    for (const char* k : {"values", "range", "nominal"})
      if (j.contains(k))
        throw SpecError(pointer_join(ptr, k), std::string("'") + k + "' is not used by a " + design_type_name(ctx.design) +
                                                  " design (give a 'distribution')");
    if (!j.contains("distribution"))
      throw SpecError(ptr, "a " + design_type_name(ctx.design) + " design needs a 'distribution' for each parameter");
    const std::string dptr = pointer_join(ptr, "distribution");
    p.distribution = parse_distribution(j["distribution"], dptr);
    if (p.distribution->type == DistributionType::choice) {
      for (std::size_t i = 0; i < p.distribution->choices.size(); ++i)
        check_value(p, p.distribution->choices[i], pointer_join(pointer_join(dptr, "values"), i), expected);
    } else if (p.role != ParameterRole::plain || (expected != nullptr && std::string(expected) != "number")) {
      throw SpecError(path_ptr, "only numeric parameters can follow a continuous distribution (use a 'choice')",
                      &j["path"]);
    }
    return p;
  }
  if (j.contains("distribution"))
    throw SpecError(pointer_join(ptr, "distribution"),
                    "distributions are used by latin_hypercube, monte_carlo and sobol designs, not " + design_type_name(ctx.design));
  if (j.contains("values") == j.contains("range"))
    throw SpecError(ptr, "give exactly one of 'values' and 'range'");
  if (j.contains("values")) {
    const std::string vptr = pointer_join(ptr, "values");
    if (!j["values"].is_array()) throw SpecError(vptr, "must be an array", &j["values"]);
    if (j["values"].empty()) throw SpecError(vptr, "empty list", &j["values"]);
    for (std::size_t i = 0; i < j["values"].size(); ++i) {
      check_value(p, j["values"][i], pointer_join(vptr, i), expected);
      p.values.push_back(j["values"][i]);
    }
  } else {
    if (p.role != ParameterRole::plain && p.role != ParameterRole::fin_count)
      throw SpecError(pointer_join(ptr, "range"), "a fin_layout takes 'values' (layout names)");
    p.values = expand_range(j["range"], pointer_join(ptr, "range"));
    for (std::size_t i = 0; i < p.values.size(); ++i) check_value(p, p.values[i], pointer_join(ptr, "range"), expected);
  }
  if (ctx.design == DesignType::one_at_a_time) {
    if (j.contains("nominal")) {
      check_value(p, j["nominal"], pointer_join(ptr, "nominal"), expected);
      p.nominal = j["nominal"];
    } else if (p.values.size() % 2 == 1) {
      p.nominal = p.values[p.values.size() / 2];  // centred: the middle value
    } else {
      throw SpecError(ptr, "one_at_a_time needs a 'nominal' (centre) value when the list has an even length");
    }
  } else if (j.contains("nominal")) {
    throw SpecError(pointer_join(ptr, "nominal"), "'nominal' is used by one_at_a_time designs only");
  }
  return p;
}

}  // namespace spinfin::studies
