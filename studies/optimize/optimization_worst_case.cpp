// Worst-case constraints of an optimization file ({"output", "min" | "max", "over": "worst_case"})
// and its "worst_case" object (the inner search of the cutting-plane loop, worst_case_settings.hpp).
#include <algorithm>
#include <cmath>

#include "studies/optimize/optimization_parts.hpp"
#include "studies/spec/spec_reader.hpp"

namespace spinfin::studies {

MetricBound parse_worst_case_constraint(const nlohmann::json& c, const std::string& ptr, OptimizationSpec& s) {
  if (string_at(c["over"], ptr + "/over") != "worst_case")
    throw SpecError(ptr + "/over", "the only value is \"worst_case\" (the worst draw of the tolerance box); a chance "
                                   "constraint is {\"probability_max\": ...}", &c["over"]);
  for (const char* k : {"aggregate", "quantile", "probability_max", "confidence"})
    if (c.contains(k)) throw SpecError(pointer_join(ptr, k), "a worst case over the box has no aggregate or probability", &c[k]);
  if (!s.samples)
    throw SpecError(ptr + "/over", "a worst case over the tolerance box needs the box: \"samples\" with bounded distributions");
  if (c.contains("min") == c.contains("max"))
    throw SpecError(ptr, "give exactly one of 'min' (output >= min at the worst draw) and 'max'", &c);
  Term t;
  t.output = string_at(c["output"], pointer_join(ptr, "output"));
  const auto outputs = s.evaluator->outputs();
  const auto it = std::find_if(outputs.begin(), outputs.end(), [&](const OutputColumn& o) { return o.name == t.output; });
  if (it == outputs.end() || it->boolean) {
    std::vector<std::string> names;
    for (const auto& o : outputs)
      if (!o.boolean) names.push_back(o.name);
    throw SpecError(pointer_join(ptr, "output"), "kind '" + s.kind + "' has no numeric output '" + t.output + "' (closest: '" +
                                                     closest(t.output, names) + "'): a worst case needs a margin to search", &c["output"]);
  }
  t.output_index = static_cast<std::size_t>(it - outputs.begin());
  MetricBound b;
  b.lower = c.contains("min");
  b.bound = number_at(c[b.lower ? "min" : "max"], pointer_join(ptr, b.lower ? "min" : "max"));
  b.scale = b.bound != 0 ? std::fabs(b.bound) : 1.0;
  if (c.contains("scale")) {
    b.scale = number_at(c["scale"], pointer_join(ptr, "scale"));
    if (!(b.scale > 0)) throw SpecError(pointer_join(ptr, "scale"), "must be positive", &c["scale"]);
  }
  t.low_is_bad = b.lower;
  t.aggregate = b.lower ? Aggregate::min : Aggregate::max;
  t.worst_case = true;
  t.column = "worst_case_" + t.output;
  for (const Term& other : s.terms)
    if (other.column == t.column) throw SpecError(ptr, "a second worst case of '" + t.output + "': give one per output", &c);
  s.terms.push_back(t);
  b.metric = s.terms.size() - 1;
  return b;
}

void parse_worst_case(const nlohmann::json& doc, OptimizationSpec& s) {
  const bool any = std::any_of(s.terms.begin(), s.terms.end(), [](const Term& t) { return t.worst_case; });
  if (!any) {
    if (doc.contains("worst_case")) throw SpecError("/worst_case", "goes with worst-case constraints (\"over\": \"worst_case\")");
    return;
  }
  if (s.chance) throw SpecError("/constraints", "chance and worst-case constraints in one file: give each its own file");
  if (s.has_cases) throw SpecError("/cases", "worst-case constraints with cases: run one optimization file per case");
  for (std::size_t i = 0; i < s.samples->parameters.size(); ++i) {
    const auto& d = s.samples->parameters[i].distribution;
    if (!d || d->type == DistributionType::normal)
      throw SpecError("/samples/parameters/" + std::to_string(i) + "/distribution",
                      "a worst case over the tolerance box needs bounded distributions (uniform, truncated_normal, choice)");
  }
  WorstCaseSettings w;
  if (doc.contains("worst_case")) {
    const nlohmann::json& j = require_object(doc["worst_case"], "/worst_case");
    allow_only(j, "/worst_case", {"screen", "starts", "local_evaluations", "max_iterations", "seed"});
    if (j.contains("screen")) w.screen = count_at(j["screen"], "/worst_case/screen", 0);
    if (j.contains("starts")) w.starts = count_at(j["starts"], "/worst_case/starts", 0);
    if (j.contains("local_evaluations")) w.local_evaluations = count_at(j["local_evaluations"], "/worst_case/local_evaluations", 0);
    if (j.contains("max_iterations")) w.max_iterations = count_at(j["max_iterations"], "/worst_case/max_iterations", 1);
    if (j.contains("seed")) w.seed = count_at(j["seed"], "/worst_case/seed", 0);
  }
  s.worst_case = w;
}

void resolved_worst_case(const OptimizationSpec& s, nlohmann::json& r) {
  if (!s.worst_case) return;
  const WorstCaseSettings& w = *s.worst_case;
  r["worst_case"] = {{"screen", w.screen}, {"starts", w.starts}, {"local_evaluations", w.local_evaluations},
                     {"max_iterations", w.max_iterations}, {"seed", w.seed}};
}

}  // namespace spinfin::studies
