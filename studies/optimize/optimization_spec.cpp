// Optimization file -> OptimizationSpec: top-level keys, base, variables and cases (a study of
// the kind on the base), the sample set (a study of its own), and the resolved form that is
// hashed. Objective / constraints and the NLopt settings: optimization_terms.cpp,
// optimization_settings.cpp.
#include "studies/optimize/optimization_spec.hpp"

#include <algorithm>
#include <functional>
#include <set>

#include "studies/design/design.hpp"
#include "studies/optimize/optimization_parts.hpp"
#include "studies/spec/file_kind.hpp"
#include "studies/spec/hash.hpp"
#include "studies/spec/spec_reader.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kTopKeys = {"name", "description", "kind", "base", "variables", "cases", "samples",
                                           "objective", "constraints", "constraint_tolerance", "algorithm", "stop",
                                           "multistart", "chance", "worst_case"};

// The first value at `path` in `doc` (the first element for [*]), or null when absent.
const nlohmann::json* value_at(const nlohmann::json& doc, const ParameterPath& path) {
  const nlohmann::json* node = &doc;
  for (const PathStep& st : path.steps) {
    if (st.is_index) {
      if (!node->is_array() || node->empty()) return nullptr;
      const std::size_t i = st.index == PathStep::kAll ? 0 : st.index;
      if (i >= node->size()) return nullptr;
      node = &(*node)[i];
    } else {
      if (!node->is_object() || !node->contains(st.key)) return nullptr;
      node = &(*node)[st.key];
    }
  }
  return node;
}

// "/parameters/i/..." of the candidates study read back as the optimization file's pointer:
// the variables' entries, whose values [min, max, initial] the study lists, then the cases.
std::string candidate_pointer(const std::string& p, std::size_t variables) {
  const std::string head = "/parameters";
  if (p.rfind(head, 0) != 0) return p;
  if (p.size() == head.size()) return "/variables";
  std::size_t end = head.size() + 1, i = 0;
  while (end < p.size() && std::isdigit(static_cast<unsigned char>(p[end]))) i = i * 10 + static_cast<std::size_t>(p[end++] - '0');
  std::string rest = p.substr(end);
  if (i >= variables) return "/cases" + rest;
  static const char* kBound[] = {"/min", "/max", "/initial"};
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string values = "/values/" + std::to_string(k);
    if (rest.rfind(values, 0) == 0) rest = kBound[k] + rest.substr(values.size());
  }
  if (rest.rfind("/values", 0) == 0) rest = "/min" + rest.substr(7);
  return "/variables/" + std::to_string(i) + rest;
}

nlohmann::json parse_variable(const nlohmann::json& j, const std::string& ptr, const nlohmann::json& base,
                              VariableBounds& bounds) {
  require_object(j, ptr);
  allow_only(j, ptr, {"path", "name", "min", "max", "initial"});
  const std::string path = string_at(require_key(j, "path", ptr), pointer_join(ptr, "path"));
  const double lo = number_at(require_key(j, "min", ptr), pointer_join(ptr, "min"));
  const double hi = number_at(require_key(j, "max", ptr), pointer_join(ptr, "max"));
  if (!(lo < hi)) throw SpecError(ptr, "'min' must be below 'max'", &j);
  double initial = 0.5 * (lo + hi);
  ParameterPath parsed;
  try {
    parsed = ParameterPath::parse(path);
  } catch (const std::invalid_argument& e) {
    throw SpecError(pointer_join(ptr, "path"), e.what(), &j["path"]);
  }
  const std::string last = parsed.last_key();
  if (last == "fin_count" || last == "fin_layout")
    throw SpecError(pointer_join(ptr, "path"), "a fin count or layout is not a continuous variable: enumerate it "
                                               "as \"cases\" (one optimization per value)", &j["path"]);
  if (j.contains("initial")) {
    initial = number_at(j["initial"], pointer_join(ptr, "initial"));
    if (initial < lo || initial > hi) throw SpecError(pointer_join(ptr, "initial"), "outside [min, max]", &j["initial"]);
  } else if (const nlohmann::json* v = value_at(base, parsed); v && v->is_number()) {
    const double b = v->get<double>();
    if (b >= lo && b <= hi) initial = b;  // the base design itself, when it lies inside the bounds
  }
  nlohmann::json entry = {{"path", path}, {"values", {lo, hi, initial}}};
  if (j.contains("name")) entry["name"] = string_at(j["name"], pointer_join(ptr, "name"));
  bounds = {"", lo, hi, initial};
  return entry;
}

// A warning of a study built from the file ("POINTER: text") under the file's own pointer; kept once.
void add_warning(OptimizationSpec& s, const std::string& warning, const std::function<std::string(const std::string&)>& relocate) {
  const std::size_t colon = warning.find(": ");
  const std::string w = colon == std::string::npos ? warning : relocate(warning.substr(0, colon)) + warning.substr(colon);
  if (std::find(s.warnings.begin(), s.warnings.end(), w) == s.warnings.end()) s.warnings.push_back(w);
}

// The variables (and the cases) as a grid study of the kind on the base: paths, value types and
// every bound and initial value are checked by the kind like a study's parameter values.
void parse_candidates(const nlohmann::json& doc, OptimizationSpec& s) {
  const nlohmann::json& vars = require_key(doc, "variables", "");
  if (!vars.is_array() || vars.empty()) throw SpecError("/variables", "must be a non-empty array of variables", &vars);
  nlohmann::json study = {{"kind", s.kind}, {"base", s.base}, {"parameters", nlohmann::json::array()}};
  for (std::size_t i = 0; i < vars.size(); ++i) {
    VariableBounds b;
    study["parameters"].push_back(parse_variable(vars[i], pointer_join("/variables", i), s.base, b));
    s.settings.variables.push_back(b);
  }
  if (doc.contains("cases")) {
    const nlohmann::json& c = require_object(doc["cases"], "/cases");
    allow_only(c, "/cases", {"path", "name", "values"});
    require_key(c, "values", "/cases");
    study["parameters"].push_back(c);
    s.has_cases = true;
  }
  try {
    s.candidates = parse_study(study);
  } catch (const SpecError& e) {
    throw relocated(e, candidate_pointer(e.pointer(), vars.size()));
  }
  for (std::size_t i = 0; i < vars.size(); ++i) s.settings.variables[i].name = s.candidates.parameters[i].column;
  for (const std::string& w : s.candidates.warnings)
    add_warning(s, w, [&](const std::string& p) { return candidate_pointer(p, vars.size()); });
  if (s.has_cases) s.case_values = s.candidates.parameters.back().values;
  else s.case_values = {nullptr};
  s.settings.cases = s.case_values.size();
}

// The frozen sample set: a study of the kind on the same base, resolved on each candidate.
void parse_samples(const nlohmann::json& doc, OptimizationSpec& s) {
  if (!doc.contains("samples")) return;
  const nlohmann::json& j = require_object(doc["samples"], "/samples");
  allow_only(j, "/samples", {"parameters", "design", "fresh_design"});
  nlohmann::json study = {{"kind", s.kind}, {"base", s.base}, {"parameters", require_key(j, "parameters", "/samples")}};
  const auto parse_set = [&](const std::string& design_key) {
    if (j.contains(design_key)) study["design"] = j[design_key];
    try {
      return parse_study(study);
    } catch (const SpecError& e) {
      std::string p = e.pointer();
      if (p.rfind("/design", 0) == 0) p = "/" + design_key + p.substr(7);
      const bool inside = p.rfind("/parameters", 0) == 0 || p.rfind("/" + design_key, 0) == 0 || p.empty();
      throw relocated(e, inside ? "/samples" + p : p);
    }
  };
  const auto in_samples = [](const std::string& p) { return p.rfind("/parameters", 0) == 0 ? "/samples" + p : p; };
  s.samples = parse_set("design");
  for (const std::string& w : s.samples->warnings) add_warning(s, w, in_samples);
  if (j.contains("fresh_design")) {
    s.fresh_samples = parse_set("fresh_design");
    if (s.fresh_samples->design.seed == s.samples->design.seed && is_random(s.samples->design.type))
      throw SpecError("/samples/fresh_design/seed", "the fresh set needs a seed other than the optimized set's (" +
                                                        std::to_string(s.samples->design.seed) + ")");
  }
  std::set<std::string> variable_paths;
  for (const auto& p : s.candidates.parameters) variable_paths.insert(p.path.text);
  for (std::size_t i = 0; i < s.samples->parameters.size(); ++i)
    if (variable_paths.count(s.samples->parameters[i].path.text))
      throw SpecError("/samples/parameters/" + std::to_string(i) + "/path",
                      "'" + s.samples->parameters[i].path.text + "' is also a design variable or the cases' path");
}

void check_history_columns(const OptimizationSpec& s) {
  std::set<std::string> seen = {"start", "evaluation", "objective", "max_violation", "feasible", "status", "message"};
  if (s.chance || s.worst_case) seen.insert("stage");
  if (s.has_cases && !seen.insert(s.case_column()).second)
    throw SpecError("/cases/name", "column name '" + s.case_column() + "' is used by the history; give the cases another 'name'");
  for (std::size_t i = 0; i < s.settings.variables.size(); ++i)
    if (!seen.insert(s.settings.variables[i].name).second)
      throw SpecError("/variables/" + std::to_string(i), "column name '" + s.settings.variables[i].name +
                                                             "' is already used; give this variable a distinct 'name'");
  for (const Term& t : s.terms)
    if (!seen.insert(t.column).second)
      throw SpecError("/variables", "metric column '" + t.column + "' is also a variable's name; rename the variable");
}

nlohmann::json resolved_form(const OptimizationSpec& s, const nlohmann::json& doc) {
  nlohmann::json r;
  r["name"] = s.name;
  r["description"] = s.description;
  r["kind"] = s.kind;
  r["base"] = s.base;
  r["variables"] = nlohmann::json::array();
  for (std::size_t i = 0; i < s.settings.variables.size(); ++i) {
    const VariableBounds& v = s.settings.variables[i];
    r["variables"].push_back({{"path", s.candidates.parameters[i].path.text}, {"name", v.name}, {"min", v.min},
                              {"max", v.max}, {"initial", v.initial}});
  }
  if (s.has_cases) {
    const Parameter& c = s.candidates.parameters.back();
    r["cases"] = {{"path", c.path.text}, {"name", c.column}, {"values", c.values}};
  }
  if (s.samples) r["samples"] = {{"parameters", s.samples->resolved["parameters"]}, {"design", s.samples->resolved["design"]}};
  if (s.fresh_samples) r["samples"]["fresh_design"] = s.fresh_samples->resolved["design"];
  resolved_terms(s, doc, r);
  resolved_chance(s, r);
  resolved_worst_case(s, r);
  resolved_settings(s.settings, r);
  return r;
}

}  // namespace

std::uint64_t OptimizationSpec::sample_count() const { return samples ? Design(*samples).size() : 1; }

std::string OptimizationSpec::case_column() const { return has_cases ? candidates.parameters.back().column : ""; }

OptimizationSpec parse_optimization(const nlohmann::json& doc, const fs::path& base_dir) {
  require_object(doc, "");
  allow_only(doc, "", kTopKeys);
  OptimizationSpec s;
  if (doc.contains("name")) s.name = string_at(doc["name"], "/name");
  if (doc.contains("description")) s.description = string_at(doc["description"], "/description");
  s.kind = doc.contains("kind") ? string_at(doc["kind"], "/kind") : "trajectory";
  const auto kind = find_kind(s.kind);
  if (!kind || !kind->factory)
    throw SpecError("/kind", "unknown evaluation kind '" + s.kind + "' (closest: '" + closest(s.kind, evaluation_kind_names()) + "')");
  s.evaluator = kind->factory();
  s.base = read_base(require_key(doc, "base", ""), base_dir, s.evaluator.get());
  parse_candidates(doc, s);
  parse_samples(doc, s);
  parse_terms(doc, s);
  parse_chance(doc, s);
  parse_worst_case(doc, s);
  parse_settings(doc, s);
  check_history_columns(s);
  s.resolved = resolved_form(s, doc);
  s.hash = json_hash(s.resolved);
  s.source = doc;
  s.source_dir = base_dir;
  return s;
}

OptimizationSpec load_optimization(const fs::path& file) {
  const nlohmann::json doc = read_json_file(file, "");
  require_file_kind(doc, FileKind::optimization, file.string());
  return parse_optimization(doc, file.parent_path().empty() ? fs::path(".") : file.parent_path());
}

nlohmann::json candidate_document(const OptimizationSpec& spec, std::size_t case_index, const std::vector<double>& x) {
  std::vector<nlohmann::json> values(x.begin(), x.end());
  if (spec.has_cases) values.push_back(spec.case_values[case_index]);
  return resolve_sample(spec.candidates, values);
}

}  // namespace spinfin::studies
