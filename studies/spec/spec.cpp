// Study file → Study: top-level keys, base document (files and "$file" references), design,
// outputs, and the canonical resolved form that is hashed.
#include "studies/spec/spec.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "studies/scenario/fin_layout.hpp"
#include "studies/spec/file_kind.hpp"
#include "studies/spec/hash.hpp"
#include "studies/spec/spec_design.hpp"
#include "studies/spec/spec_parameters.hpp"
#include "studies/spec/spec_reader.hpp"
#include "studies/spec/spec_values.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;

std::vector<std::string> design_type_names() {
  return {"grid", "zip", "one_at_a_time", "latin_hypercube", "monte_carlo", "sobol"};
}
std::string design_type_name(DesignType t) { return design_type_names()[static_cast<std::size_t>(t)]; }
std::vector<std::string> distribution_type_names() { return {"uniform", "normal", "truncated_normal", "choice"}; }
std::string distribution_type_name(DistributionType t) {
  return distribution_type_names()[static_cast<std::size_t>(t)];
}
bool is_random(DesignType t) {
  return t == DesignType::latin_hypercube || t == DesignType::monte_carlo || t == DesignType::sobol;
}

double Distribution::quantile(double u) const {
  switch (type) {
    case DistributionType::uniform:  // max - min may overflow (-1e308 to 1e308): then weighted ends
      return std::isfinite(max - min) ? min + (max - min) * u : min * (1.0 - u) + max * u;
    case DistributionType::normal: return mean + std * normal_quantile(u);
    case DistributionType::truncated_normal: {
      const double lo = normal_cdf((min - mean) / std), hi = normal_cdf((max - mean) / std);
      const double x = mean + std * normal_quantile(lo + (hi - lo) * u);
      return std::fmin(std::fmax(x, min), max);  // rounding in the far tail must not leave [min, max]
    }
    case DistributionType::choice: break;  // not numeric: see draw()
  }
  return mean;
}

double Distribution::standard_normal(const nlohmann::json& value) const {
  if (type == DistributionType::choice) {
    for (std::size_t k = 0; k < choices.size(); ++k)
      if (choices[k] == value) return normal_quantile(0.5 * ((k == 0 ? 0.0 : cumulative[k - 1]) + cumulative[k]));
    return std::nan("");
  }
  if (!value.is_number()) return std::nan("");
  const double x = value.get<double>();
  double p = 0.0;
  switch (type) {
    case DistributionType::normal: return (x - mean) / std;
    case DistributionType::uniform: p = (x - min) / (max - min); break;
    case DistributionType::truncated_normal: {
      const double lo = normal_cdf((min - mean) / std), hi = normal_cdf((max - mean) / std);
      p = (normal_cdf((x - mean) / std) - lo) / (hi - lo);
      break;
    }
    case DistributionType::choice: break;
  }
  if (!(p >= 0.0 && p <= 1.0)) return std::nan("");
  // The ends of the support map to +-8.3 sigma (the 53-bit cells a draw can reach), not infinity.
  return normal_quantile(std::clamp(p, 0x1p-54, 1.0 - 0x1p-54));
}

nlohmann::json Distribution::draw(double u) const {
  if (type != DistributionType::choice) return quantile(u);
  const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u);
  const auto k = std::min<std::size_t>(static_cast<std::size_t>(it - cumulative.begin()), choices.size() - 1);
  return choices[k];
}

std::vector<std::string> Study::columns() const {
  std::vector<std::string> c = {"sample"};
  if (inner) c.insert(c.end(), {"outer_sample", "inner_sample"});
  for (const Parameter* p : sample_parameters()) c.push_back(p->column);
  for (const auto& o : outputs) c.push_back(o);
  c.push_back("status");
  c.push_back("message");
  return c;
}

std::vector<const Parameter*> Study::sample_parameters() const {
  std::vector<const Parameter*> all;
  for (const auto& p : parameters) all.push_back(&p);
  if (inner)
    for (const auto& p : inner->parameters) all.push_back(&p);
  return all;
}

std::string Study::parameter_pointer(std::size_t k) const {
  return k < parameters.size() ? pointer_join("/parameters", k)
                               : pointer_join("/design/inner/parameters", k - parameters.size());
}

std::vector<OutputColumn> Study::selected_outputs() const {
  if (!evaluator) throw std::logic_error("selected_outputs: the study's kind is not available");
  const std::vector<OutputColumn> all = evaluator->outputs();
  std::vector<OutputColumn> selected;
  for (const std::size_t k : output_indices) selected.push_back(all[k]);
  return selected;
}

namespace {

const std::vector<std::string> kTopKeys = {"name", "description", "kind", "base", "parameters", "design", "outputs"};

// What all the "$file" references of one base may read together: a reference included twice is
// read (and held) twice, so a few small files that each include the next twice would otherwise
// grow the base exponentially (15 levels: 3.7 GB).
struct InlineBudget {
  std::uintmax_t bytes_left = kMaxJsonFileBytes;
  int files_left = 10'000;
};

// Replaces every {"$file": "relative.json"} object by the file's contents (recursively, from
// the folder of the file that holds the reference).
void inline_files(nlohmann::json& j, const fs::path& dir, const std::string& ptr, int depth, InlineBudget& budget) {
  if (depth > 16) throw SpecError(ptr, "\"$file\" references nested more than 16 deep (a cycle?)");
  if (j.is_object() && j.contains("$file")) {
    if (j.size() != 1) throw SpecError(ptr, "an object with \"$file\" may hold no other key", &j);
    const fs::path file = dir / string_at(j["$file"], pointer_join(ptr, "$file"));
    std::error_code ec;
    const std::uintmax_t size = fs::is_regular_file(file, ec) ? fs::file_size(file, ec) : 0;
    if (--budget.files_left < 0 || (!ec && size > budget.bytes_left))
      throw SpecError(ptr, "the \"$file\" references of this input read more than " + std::to_string(kMaxJsonFileBytes >> 20) +
                               " MiB or 10000 files in all (a file included twice counts twice), at '" + file.string() + "'");
    if (!ec) budget.bytes_left -= size;
    j = read_json_file(file, ptr);
    inline_files(j, file.parent_path(), ptr, depth + 1, budget);
    return;
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) inline_files(it.value(), dir, pointer_join(ptr, it.key()), depth, budget);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) inline_files(j[i], dir, pointer_join(ptr, i), depth, budget);
  }
}

std::vector<ParameterReach> parameter_reach(const Study& s) {
  std::vector<ParameterReach> reach;
  const auto largest = [](const std::vector<nlohmann::json>& values, double& top) {
    bool numeric = false;
    for (const auto& v : values)
      if (v.is_number()) top = std::max(top, std::abs(v.get<double>())), numeric = true;
    return numeric;
  };
  for (const Parameter* p : s.sample_parameters()) {
    double top = 0.0;
    bool numeric = false;
    if (!p->distribution) {
      numeric = largest(p->values, top);
    } else if (p->distribution->type == DistributionType::choice) {
      numeric = largest(p->distribution->choices, top);
    } else {
      const Distribution& d = *p->distribution;
      numeric = true;
      top = d.type == DistributionType::normal ? std::abs(d.mean) + 6.0 * d.std : std::max(std::abs(d.min), std::abs(d.max));
    }
    if (numeric) reach.push_back({p->path.text, top});
  }
  return reach;
}

void check_columns(const Study& s) {
  std::set<std::string> seen = {"sample", "status", "message"};
  if (s.inner) seen.insert({"outer_sample", "inner_sample"});
  for (const auto& o : s.outputs) seen.insert(o);
  std::set<std::string> paths;
  const std::vector<const Parameter*> params = s.sample_parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto& p = *params[i];
    const std::string ptr = s.parameter_pointer(i);
    if (!paths.insert(p.path.text).second) throw SpecError(ptr + "/path", "the same path is given twice", nullptr);
    if (!seen.insert(p.column).second)
      throw SpecError(ptr, "column name '" + p.column + "' is already used; give this parameter a distinct 'name'");
  }
}

nlohmann::json resolved_form(const Study& s, const nlohmann::json& doc) {
  nlohmann::json r;
  r["name"] = s.name;
  r["description"] = doc.value("description", "");
  r["kind"] = s.kind;
  r["base"] = s.base;
  r["design"] = resolved_design(s);
  r["parameters"] = nlohmann::json::array();
  for (const auto& p : s.parameters) r["parameters"].push_back(resolved_parameter(p, s.design.type));
  r["outputs"] = s.outputs;
  return r;
}

}  // namespace

nlohmann::json read_base(const nlohmann::json& b, const fs::path& base_dir, const Evaluator* evaluator) {
  nlohmann::json base;
  fs::path dir = base_dir;
  if (b.is_string()) {
    const fs::path file = base_dir / b.get<std::string>();
    base = read_json_file(file, "/base");
    dir = file.parent_path();
    InlineBudget budget;
    inline_files(base, dir, "/base", 1, budget);
  } else {
    base = require_object(b, "/base");
    InlineBudget budget;
    inline_files(base, dir, "/base", 0, budget);
  }
  require_object(base, "/base");
  if (evaluator) evaluator->prepare_base(base, dir.empty() ? fs::path(".") : dir);
  return base;
}

Study parse_study(const nlohmann::json& doc, const ParseOptions& options) {
  require_object(doc, "");
  allow_only(doc, "", kTopKeys);
  Study s;
  if (doc.contains("name")) s.name = string_at(doc["name"], "/name");
  if (doc.contains("description")) string_at(doc["description"], "/description");

  s.kind = string_at(require_key(doc, "kind", ""), "/kind");
  const auto kind = find_kind(s.kind);
  if (!kind) {
    throw SpecError("/kind", "unknown evaluation kind '" + s.kind + "' (closest: '" +
                                 closest(s.kind, evaluation_kind_names()) + "')", &doc["kind"]);
  }
  if (kind->factory) s.evaluator = kind->factory();
  else if (options.require_available_kind)
    throw SpecError("/kind", "kind '" + s.kind + "' is not available in this build", &doc["kind"]);

  s.base = doc.contains("base") ? read_base(doc["base"], options.base_dir, s.evaluator.get())
                                 : nlohmann::json::object();

  s.design = parse_design(doc);

  std::vector<InputSpec> inputs;
  const bool strict = s.evaluator && s.evaluator->strict_inputs();
  if (s.evaluator) inputs = s.evaluator->inputs();
  if (strict) {  // the base may only hold declared inputs, of the declared type
    std::vector<std::string> names;
    for (const auto& in : inputs) names.push_back(in.key);
    for (auto it = s.base.begin(); it != s.base.end(); ++it) {
      const std::string ptr = pointer_join("/base", it.key());
      const InputSpec* in = nullptr;
      for (const auto& x : inputs) in = x.key == it.key() ? &x : in;
      if (in == nullptr)
        throw SpecError(ptr, "'" + it.key() + "' is not an input of kind '" + s.kind + "' (closest: '" +
                                 closest(it.key(), names) + "')");
      if (in->numeric) number_at(it.value(), ptr);
    }
  }

  const nlohmann::json& params = require_key(doc, "parameters", "");
  if (!params.is_array()) throw SpecError("/parameters", "must be an array", &params);
  if (params.empty()) throw SpecError("/parameters", "empty list: a study needs at least one parameter", &params);
  const ParameterContext ctx{s.base, s.design.type, s.kind, s.evaluator ? &inputs : nullptr, strict,
                             s.evaluator && options.require_available_kind};
  for (std::size_t i = 0; i < params.size(); ++i)
    s.parameters.push_back(parse_parameter(params[i], pointer_join("/parameters", i), ctx));
  s.inner = parse_inner(doc, ctx);
  if (s.evaluator) s.evaluator->prepare_for_parameters(s.base, parameter_reach(s));

  if (strict) {  // every required input is given by the base or a parameter
    for (const auto& in : inputs) {
      if (!in.required || s.base.contains(in.key)) continue;
      bool given = false;
      for (const Parameter* p : s.sample_parameters()) given = given || p->path.steps[0].key == in.key;
      if (!given) throw SpecError("/base", "kind '" + s.kind + "' needs input '" + in.key + "' (" + in.description +
                                               "): set it in the base or make it a parameter");
    }
  }

  // The kind's own document checks (vehicle, scenario) are not kind-independent rules.
  if (s.evaluator && options.require_available_kind) {
    s.evaluator->validate_base(s.base);
    for (const std::string& w : s.evaluator->unusual_inputs(s.base)) s.warnings.push_back("/base" + w);
    for (const std::string& w : check_parameter_values(s, doc))
      if (std::find(s.warnings.begin(), s.warnings.end(), w) == s.warnings.end()) s.warnings.push_back(w);
  }

  check_design(s);

  if (s.evaluator) {
    // Output columns renamed for one name per quantity (issue 13 item 8, docs/names.md): an old
    // name in "outputs" still selects the column, with a notice.
    struct Renamed {
      const char* kind;
      const char* old_name;
      const char* name;
      const char* why;
    };
    static constexpr Renamed kRenamed[] = {
        {"fins", "cl_delta_per_deg", "cl_delta_per_rad", "per rad now, as `spinfin fins` prints it"},
        {"fins", "cm_yaw", "cn_yaw", "C_n is the yawing moment"},
        {"fins", "cn_pitch", "cm_pitch", "C_m is the pitching moment"}};
    const auto all = s.evaluator->outputs();
    std::vector<std::string> names;
    for (const auto& o : all) names.push_back(o.name);
    if (doc.contains("outputs")) {
      const nlohmann::json& o = doc["outputs"];
      if (!o.is_array()) throw SpecError("/outputs", "must be an array of output names", &o);
      if (o.empty()) throw SpecError("/outputs", "empty list (omit 'outputs' for all of them)", &o);
      std::set<std::string> wanted;
      for (std::size_t i = 0; i < o.size(); ++i) {
        const std::string ptr = pointer_join("/outputs", i);
        std::string name = string_at(o[i], ptr);
        for (const Renamed& r : kRenamed)
          if (s.kind == r.kind && name == r.old_name) {
            s.notices.push_back(ptr + ": output '" + name + "' is now '" + r.name + "' (" + r.why + ")");
            name = r.name;
          }
        if (std::find(names.begin(), names.end(), name) == names.end())
          throw SpecError(ptr, "kind '" + s.kind + "' has no output '" + name + "' (closest: '" + closest(name, names) + "')", &o[i]);
        if (!wanted.insert(name).second) throw SpecError(ptr, "output listed twice", &o[i]);
      }
      for (std::size_t k = 0; k < names.size(); ++k)
        if (wanted.count(names[k])) s.outputs.push_back(names[k]), s.output_indices.push_back(k);
    } else {
      for (std::size_t k = 0; k < names.size(); ++k) s.outputs.push_back(names[k]), s.output_indices.push_back(k);
    }
  } else if (doc.contains("outputs")) {
    const nlohmann::json& o = doc["outputs"];
    if (!o.is_array() || o.empty()) throw SpecError("/outputs", "must be a non-empty array of output names", &o);
    for (std::size_t i = 0; i < o.size(); ++i) s.outputs.push_back(string_at(o[i], pointer_join("/outputs", i)));
  }
  parse_inner_summary(doc, s);
  check_columns(s);
  s.resolved = resolved_form(s, doc);
  s.hash = json_hash(s.resolved);
  return s;
}

Study load_study(const fs::path& file, bool require_available_kind) {
  const nlohmann::json doc = read_json_file(file, "");
  require_file_kind(doc, FileKind::study, file.string());
  ParseOptions o;
  o.base_dir = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  o.require_available_kind = require_available_kind;
  return parse_study(doc, o);
}

void apply_parameter(nlohmann::json& doc, const Parameter& p, const nlohmann::json& value) {
  if (p.role == ParameterRole::plain) {
    apply_path(doc, p.path, value);
    return;
  }
  ParameterPath owner = p.path;
  owner.steps.pop_back();
  nlohmann::json* node = &doc;
  for (const auto& st : owner.steps) node = st.is_index ? &(*node)[st.index] : &(*node)[st.key];
  const FinLayout layout = p.role == ParameterRole::fin_count ? FinLayout{value.get<int>(), 0.0, false}
                                                              : *named_fin_layout(value.get<std::string>());
  apply_fin_layout(*node, layout);
}

nlohmann::json resolve_sample(const Study& study, const std::vector<nlohmann::json>& values) {
  return resolve_sample(study, values, study.base);
}

nlohmann::json resolve_sample(const Study& study, const std::vector<nlohmann::json>& values,
                              const nlohmann::json& base) {
  nlohmann::json doc = base;
  apply_parameters(doc, study.sample_parameters(), values);
  return doc;
}

void apply_parameters(nlohmann::json& doc, const std::vector<const Parameter*>& params,
                      const std::vector<nlohmann::json>& values) {
  for (const bool layouts : {true, false})  // layouts first: they rebuild `fins`
    for (std::size_t i = 0; i < params.size(); ++i)
      if ((params[i]->role != ParameterRole::plain) == layouts) apply_parameter(doc, *params[i], values[i]);
}

}  // namespace spinfin::studies
