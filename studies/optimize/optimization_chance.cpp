// Chance constraints of an optimization file ({"output", ["min" | "max"], "probability_max",
// "confidence"}) and its "chance" object: the growing sample sets, the level they are optimized
// to, the stratified input and the certificate (docs/optimize.md, "Chance constraints").
#include <algorithm>
#include <cmath>
#include <set>

#include "studies/optimize/optimization_parts.hpp"
#include "studies/spec/spec_reader.hpp"

namespace spinfin::studies {

namespace {

double open_unit(const nlohmann::json& j, const std::string& ptr, bool closed_above = false) {
  const double x = number_at(j, ptr);
  if (!(x > 0 && (closed_above ? x <= 1 : x < 1))) throw SpecError(ptr, closed_above ? "must lie in (0, 1]" : "must lie in (0, 1)", &j);
  return x;
}

std::optional<std::size_t> output_named(const Evaluator& e, const std::string& name) {
  const auto outputs = e.outputs();
  for (std::size_t k = 0; k < outputs.size(); ++k)
    if (outputs[k].name == name) return k;
  return std::nullopt;
}

void parse_stratify(const nlohmann::json& j, OptimizationSpec& s, ChanceSettings& c) {
  const std::string ptr = "/chance/stratify";
  require_object(j, ptr);
  allow_only(j, ptr, {"parameter", "tail_from", "tail_fraction"});
  const std::string path = string_at(require_key(j, "parameter", ptr), ptr + "/parameter");
  Stratification st;
  const auto& params = s.samples->parameters;
  const auto it = std::find_if(params.begin(), params.end(), [&](const Parameter& p) { return p.path.text == path; });
  if (it == params.end()) {
    std::vector<std::string> names;
    for (const auto& p : params) names.push_back(p.path.text);
    throw SpecError(ptr + "/parameter", "'" + path + "' is not a parameter of the sample set (closest: '" + closest(path, names) + "')",
                    &j["parameter"]);
  }
  if (!it->distribution || it->distribution->type == DistributionType::choice)
    throw SpecError(ptr + "/parameter", "stratify a parameter with a continuous distribution (uniform, normal, truncated_normal)",
                    &j["parameter"]);
  st.parameter = static_cast<std::size_t>(it - params.begin());
  if (j.contains("tail_from")) st.tail_from = open_unit(j["tail_from"], ptr + "/tail_from");
  if (j.contains("tail_fraction")) st.tail_fraction = open_unit(j["tail_fraction"], ptr + "/tail_fraction");
  c.stratify = st;
}

void parse_certificate(const nlohmann::json& j, ChanceSettings& c) {
  const std::string ptr = "/chance/certificate";
  require_object(j, ptr);
  allow_only(j, ptr, {"seed", "samples", "max_attempts", "max_samples"});
  if (j.contains("seed")) c.certificate.seed = count_at(j["seed"], ptr + "/seed", 0);
  if (j.contains("samples")) c.certificate.samples = count_at(j["samples"], ptr + "/samples", 1);
  if (j.contains("max_attempts")) c.certificate.max_attempts = count_at(j["max_attempts"], ptr + "/max_attempts", 1);
  if (j.contains("max_samples")) c.certificate.max_samples = count_at(j["max_samples"], ptr + "/max_samples", 1);
  if (c.certificate.samples > c.certificate.max_samples)
    throw SpecError(ptr + "/samples", "exceeds max_samples (" + std::to_string(c.certificate.max_samples) + ")", &j["samples"]);
}

}  // namespace

double ChanceSettings::level(const ChanceTerm& t, std::uint64_t round) const {
  return target_fraction * t.probability_max * std::ldexp(1.0, -static_cast<int>(round));
}

double ChanceSettings::attempt_confidence() const {
  return 1 - (1 - confidence) / static_cast<double>(certificate.max_attempts);
}

MetricBound parse_chance_constraint(const nlohmann::json& c, const std::string& ptr, OptimizationSpec& s) {
  const std::string out_ptr = pointer_join(ptr, "output");
  if (!c.contains("probability_max")) throw SpecError(ptr, "'confidence' goes with 'probability_max' (a chance constraint)", &c);
  for (const char* k : {"aggregate", "quantile"})
    if (c.contains(k))
      throw SpecError(pointer_join(ptr, k), "a chance constraint is over the distribution, not an aggregate of the sample set", &c[k]);
  if (!s.samples) throw SpecError(ptr + "/probability_max", "a chance constraint needs a sample set (\"samples\")", &c["probability_max"]);
  ChanceTerm ch;
  ch.probability_max = open_unit(c["probability_max"], ptr + "/probability_max");
  if (c.contains("confidence")) ch.confidence = open_unit(c["confidence"], ptr + "/confidence");
  Term t;
  t.output = string_at(c["output"], out_ptr);
  const auto outputs = s.evaluator->outputs();
  const auto k = output_named(*s.evaluator, t.output);
  if (!k) {
    std::vector<std::string> names;
    for (const auto& o : outputs) names.push_back(o.name);
    throw SpecError(out_ptr, "kind '" + s.kind + "' has no output '" + t.output + "' (closest: '" + closest(t.output, names) + "')",
                    &c["output"]);
  }
  ch.indicator = *k;
  ch.boolean = outputs[*k].boolean;
  MetricBound b;
  if (ch.boolean) {
    if (c.contains("min") || c.contains("max"))
      throw SpecError(ptr, "'" + t.output + "' is true/false: a draw fails when it is true; leave out 'min' and 'max'", &c);
    if (const auto m = output_named(*s.evaluator, t.output + "_margin"); m && !outputs[*m].boolean) ch.margin = m;
    t.output_index = ch.margin.value_or(*k);
    b.lower = true, b.bound = 0.0;
  } else {
    if (c.contains("min") == c.contains("max"))
      throw SpecError(ptr, "give exactly one of 'min' (a draw fails below it) and 'max' (above it)", &c);
    ch.upper = c.contains("max");
    ch.threshold = number_at(c[ch.upper ? "max" : "min"], pointer_join(ptr, ch.upper ? "max" : "min"));
    t.output_index = *k;
    b.lower = !ch.upper, b.bound = ch.threshold;
  }
  b.scale = b.bound != 0 ? std::fabs(b.bound) : 1.0;
  if (c.contains("scale")) {
    b.scale = number_at(c["scale"], pointer_join(ptr, "scale"));
    if (!(b.scale > 0)) throw SpecError(pointer_join(ptr, "scale"), "must be positive", &c["scale"]);
  }
  t.low_is_bad = ch.boolean ? ch.margin.has_value() : !ch.upper;  // the worst draw: lowest margin, or true
  t.aggregate = Aggregate::quantile;
  t.column = "chance_" + t.output;
  t.chance = ch;
  for (const Term& other : s.terms)
    if (other.column == t.column) throw SpecError(ptr, "a second chance constraint on '" + t.output + "': give one per output", &c);
  s.terms.push_back(t);
  b.metric = s.terms.size() - 1;
  return b;
}

void parse_chance(const nlohmann::json& doc, OptimizationSpec& s) {
  const bool any = std::any_of(s.terms.begin(), s.terms.end(), [](const Term& t) { return t.chance.has_value(); });
  if (!any) {
    if (doc.contains("chance")) throw SpecError("/chance", "goes with chance constraints (a constraint with \"probability_max\")", &doc["chance"]);
    return;
  }
  if (s.samples->design.type != DesignType::monte_carlo)
    throw SpecError("/samples/design/type", "chance constraints need independent draws: use \"monte_carlo\"");
  if (s.has_cases) throw SpecError("/cases", "chance constraints with cases: run one optimization file per case");
  ChanceSettings c;
  c.certificate.seed = s.samples->design.seed + 1000;
  c.certificate.max_samples = 20000;
  const nlohmann::json empty = nlohmann::json::object();
  const nlohmann::json& j = doc.contains("chance") ? require_object(doc["chance"], "/chance") : empty;
  allow_only(j, "/chance", {"stages", "target_fraction", "stratify", "certificate", "sweep"});
  const std::uint64_t n = s.samples->design.samples;
  if (j.contains("stages")) {
    const nlohmann::json& st = j["stages"];
    if (!st.is_array() || st.empty()) throw SpecError("/chance/stages", "must be a non-empty array of sample counts", &st);
    for (std::size_t i = 0; i < st.size(); ++i) {
      const std::uint64_t v = count_at(st[i], pointer_join("/chance/stages", i), 1);
      if (!c.stages.empty() && v <= c.stages.back())
        throw SpecError(pointer_join("/chance/stages", i), "the stages must grow (" + std::to_string(c.stages.back()) + " before)", &st[i]);
      c.stages.push_back(v);
    }
    if (c.stages.back() != n)
      throw SpecError("/chance/stages", "the last stage is the whole sample set: samples.design.samples (" + std::to_string(n) + ")", &st);
  } else {
    c.stages = {n};
  }
  if (j.contains("target_fraction")) c.target_fraction = open_unit(j["target_fraction"], "/chance/target_fraction", true);
  if (j.contains("stratify")) parse_stratify(j["stratify"], s, c);
  if (c.stratify) {
    const double f = c.stratify->tail_fraction;
    const std::uint64_t first = c.stages.front();
    const auto tail = static_cast<std::uint64_t>(std::floor(static_cast<double>(first) * f));
    if (tail == 0 || tail == first)
      throw SpecError("/chance/stratify/tail_fraction", "the first stage (" + std::to_string(first) +
                                                            " draws) must hold draws of both strata");
  }
  if (j.contains("certificate")) parse_certificate(j["certificate"], c);
  if (j.contains("sweep")) {
    const nlohmann::json& sw = j["sweep"];
    if (!sw.is_array() || sw.empty()) throw SpecError("/chance/sweep", "must be a non-empty array of probability targets", &sw);
    for (std::size_t i = 0; i < sw.size(); ++i) {
      const double t = open_unit(sw[i], pointer_join("/chance/sweep", i));
      if (!c.sweep.empty() && t >= c.sweep.back())
        throw SpecError(pointer_join("/chance/sweep", i), "the targets must decrease (the curve from the largest risk down)", &sw[i]);
      c.sweep.push_back(t);
    }
  }
  // Attempt a flies the monte_carlo draws of seed + a: none may be the optimized set's.
  const std::uint64_t seed = s.samples->design.seed;
  if (seed >= c.certificate.seed && seed - c.certificate.seed < c.certificate.max_attempts)
    throw SpecError("/chance/certificate/seed", "the fresh sets (seeds " + std::to_string(c.certificate.seed) + " to " +
                                                    std::to_string(c.certificate.seed + c.certificate.max_attempts - 1) +
                                                    ", one per attempt) need a seed other than the optimized set's (" +
                                                    std::to_string(seed) + "): they must be independent of it");
  c.target = 1.0, c.confidence = 0.0;
  for (const Term& t : s.terms)
    if (t.chance) c.target = std::min(c.target, t.chance->probability_max), c.confidence = std::max(c.confidence, t.chance->confidence);
  s.chance = c;
}

void resolved_chance(const OptimizationSpec& s, nlohmann::json& r) {
  if (!s.chance) return;
  const ChanceSettings& c = *s.chance;
  nlohmann::json j = {{"stages", c.stages}, {"target_fraction", c.target_fraction},
                      {"certificate", {{"seed", c.certificate.seed}, {"samples", c.certificate.samples},
                                       {"max_attempts", c.certificate.max_attempts}, {"max_samples", c.certificate.max_samples}}}};
  if (!c.sweep.empty()) j["sweep"] = c.sweep;
  if (c.stratify)
    j["stratify"] = {{"parameter", s.samples->parameters[c.stratify->parameter].path.text},
                     {"tail_from", c.stratify->tail_from}, {"tail_fraction", c.stratify->tail_fraction}};
  r["chance"] = j;
}

}  // namespace spinfin::studies
