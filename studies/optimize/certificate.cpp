#include "studies/optimize/certificate.hpp"

#include <algorithm>
#include <cmath>

#include "studies/aggregate/likely_draw.hpp"
#include "studies/optimize/chance_draws.hpp"
#include "studies/optimize/clopper_pearson.hpp"
#include "studies/output/csv.hpp"

namespace spinfin::studies {

using Json = nlohmann::ordered_json;

Json CertificateAttempt::json() const {
  Json j{{"attempt", attempt}, {"seed", seed}, {"fresh_samples", samples}, {"failures", failures},
         {"failures_by_constraint", failures_by_constraint}, {"upper_bound", upper_bound}, {"certified", certified}};
  if (!most_likely_lock_in.is_null()) j["most_likely_lock_in"] = most_likely_lock_in;
  return j;
}

std::uint64_t certificate_samples(const ChanceSettings& c, std::uint64_t attempt, double planned, std::uint64_t remaining) {
  const double confidence = c.attempt_confidence();
  std::uint64_t n = c.certificate.samples > 0 ? c.certificate.samples << std::min<std::uint64_t>(attempt, 20)
                                              : certifiable_trials(planned, c.target, confidence, remaining);
  n = std::min(n, remaining);
  // Not even a set without failures of this size could certify the target.
  if (n == 0 || clopper_pearson_upper(0, n, confidence) > c.target) return 0;
  return n;
}

CertificateAttempt certify(const OptimizationSpec& spec, const std::vector<double>& x, std::uint64_t attempt,
                           std::uint64_t samples, int threads, const BatchRunner& batches) {
  const ChanceSettings& c = *spec.chance;
  const Study& set = *spec.samples;
  CertificateAttempt a;
  a.attempt = attempt, a.seed = c.certificate.seed + attempt, a.samples = samples, a.x = x;
  const SampleDraws draws = fresh_draws(set, a.seed, samples);
  const nlohmann::json candidate = candidate_document(spec, 0, x);
  std::vector<nlohmann::json> docs;
  for (const auto& v : draws.values) docs.push_back(resolve_sample(set, v, candidate));
  SharedCache tables;
  const std::vector<Row> rows = (batches ? batches : BatchRunner(evaluate_batch))(*spec.evaluator, docs, tables, threads, a.seed, 0);
  const auto outputs = spec.evaluator->outputs();
  std::vector<const Term*> terms;
  for (const Term& t : spec.terms)
    if (t.chance) terms.push_back(&t);
  a.failures_by_constraint.assign(terms.size(), 0);
  std::optional<std::size_t> worst;
  const Term& first = *terms.front();
  const auto margin = [&](std::size_t i) {
    const double v = rows[i].values[first.output_index];
    return first.low_is_bad ? v : -v;
  };
  a.csv = csv_header(set.columns());
  a.output_max.assign(outputs.size(), NAN);
  for (const Row& r : rows)
    for (std::size_t k = 0; k < outputs.size(); ++k)
      if (std::isfinite(r.values[k]) && !(r.values[k] <= a.output_max[k])) a.output_max[k] = r.values[k];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    append_row(a.csv, i, draws.values[i], rows[i], outputs, set.output_indices);
    bool failed = false;
    for (std::size_t k = 0; k < terms.size(); ++k)
      if (chance_fails(*terms[k]->chance, rows[i].values)) ++a.failures_by_constraint[k], failed = true;
    a.failures += failed ? 1 : 0;
    if (std::isfinite(margin(i)) && (!worst || margin(i) < margin(*worst))) worst = i;
  }
  a.upper_bound = clopper_pearson_upper(a.failures, samples, c.attempt_confidence());
  a.certified = a.upper_bound <= c.target;
  for (std::size_t k = 0; k < outputs.size(); ++k)
    if (outputs[k].name == "lock_in") {  // the most likely fresh draw that locks in: the tolerance to guard first
      std::vector<bool> locked;
      for (const Row& r : rows) locked.push_back(r.values[k] > 0.5);
      a.most_likely_lock_in = most_likely_draw_json(set.parameters, draws.values, locked);
    }
  if (worst) {
    Json w = {{"index", *worst}, {"parameters", Json::object()}, {"outputs", Json::object()}};
    for (std::size_t p = 0; p < set.parameters.size(); ++p) w["parameters"][set.parameters[p].column] = Json::parse(draws.values[*worst][p].dump());
    for (std::size_t k = 0; k < outputs.size(); ++k)
      w["outputs"][outputs[k].name] = std::isfinite(rows[*worst].values[k]) ? Json(rows[*worst].values[k]) : Json(nullptr);
    w["status"] = status_name(rows[*worst].status);
    a.worst = w;
  }
  return a;
}

}  // namespace spinfin::studies
