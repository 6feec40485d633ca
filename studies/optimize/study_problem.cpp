#include "studies/optimize/study_problem.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "studies/aggregate/aggregate.hpp"
#include "studies/design/design.hpp"
#include "studies/optimize/chance_estimate.hpp"
#include "studies/optimize/optimization_parts.hpp"
#include "studies/run/runner.hpp"

namespace spinfin::studies {

double aggregate(std::vector<double> v, Aggregate a, double q) {
  switch (a) {
    case Aggregate::min: return *std::min_element(v.begin(), v.end());
    case Aggregate::max: return *std::max_element(v.begin(), v.end());
    case Aggregate::mean: return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    case Aggregate::quantile:
      std::sort(v.begin(), v.end());
      return sorted_quantile(v, q);
  }
  return NAN;
}

namespace {
// "status: message", the status left out when the message already begins with it.
std::string status_and_message(const Row& r) {
  const std::string status(status_name(r.status));
  if (r.message.empty()) return status;
  return r.message.rfind(status + ":", 0) == 0 ? r.message : status + ": " + r.message;
}
}  // namespace

StudyProblem::StudyProblem(const OptimizationSpec& spec, int threads, BatchRunner batches,
                           std::shared_ptr<const ChanceStage> stage)
    : spec_(spec), threads_(threads), batches_(std::move(batches)), stage_(std::move(stage)) {
  if (spec.chance && !stage_) throw std::invalid_argument("StudyProblem: a chance-constrained optimization needs its stage");
  if (stage_) {
    sample_values_ = stage_->draws.values;
  } else if (spec.samples) {
    const Design design(*spec.samples);
    for (std::uint64_t i = 0; i < design.size(); ++i) sample_values_.push_back(design.sample(i));
  }
  if (spec.samples) {
    const auto outputs = spec.evaluator->outputs();
    for (std::size_t k = 0; k < outputs.size(); ++k)
      if (outputs[k].name == "lock_in") lock_in_output_ = k;
  }
  for (std::size_t t = 0; t < spec.terms.size() && !worst_term_; ++t)
    if (spec.terms[t].design == DesignOutput::none && spec.samples) worst_term_ = t;
}

std::vector<std::string> StudyProblem::metric_names() const {
  std::vector<std::string> names;
  for (const Term& t : spec_.terms) names.push_back(t.column);
  if (spec_.samples) {
    names.push_back("samples_not_ok");
    if (worst_term_) names.push_back("worst_sample");
    if (lock_in_output_) names.push_back("lock_in_samples");
  }
  if (stage_ && spec_.chance) {
    for (const Term& t : spec_.terms)
      if (t.chance) names.push_back("p_" + t.output);
    names.push_back("failed_samples");
  }
  return names;
}

StudyProblem::Samples StudyProblem::samples(std::size_t case_index, const std::vector<double>& x) const {
  Samples s;
  s.candidate = candidate_document(spec_, case_index, x);
  std::vector<nlohmann::json> docs;
  if (spec_.samples) {
    s.values = sample_values_;
    for (const auto& v : sample_values_) docs.push_back(resolve_sample(*spec_.samples, v, s.candidate));
  } else {
    s.values = {{}};
    docs = {s.candidate};
  }
  // Through the study runner, each sample with the stream a study of the sample set gives it.
  s.rows = (batches_ ? batches_ : BatchRunner(evaluate_batch))(*spec_.evaluator, docs, *candidate_cache(), threads_,
                                                               spec_.sample_seed(), 0);
  return s;
}

// Tables are keyed by their inputs, so a cache shared by candidates serves each candidate's
// samples its own fin table and every candidate the body table they have in common; a new cache
// every kCandidatesPerCache candidates bounds the memory (a fin table is about a megabyte and a
// run visits hundreds of designs). Which cache a candidate gets changes no number.
std::shared_ptr<SharedCache> StudyProblem::candidate_cache() const {
  std::lock_guard lock(cache_mutex_);
  if (!cache_ || ++cache_uses_ > kCandidatesPerCache) cache_ = std::make_shared<SharedCache>(), cache_uses_ = 1;
  return cache_;
}

Evaluation StudyProblem::aggregate_rows(const Samples& s) const {
  Evaluation e;
  std::size_t not_ok = 0;
  for (std::size_t i = 0; i < s.rows.size(); ++i) {
    const Row& r = s.rows[i];
    if (r.status == Status::ok) continue;
    if (not_ok++ == 0)  // the row's own status is the candidate's without a sample set
      e.message = !spec_.samples ? r.message : "sample " + std::to_string(i) + ": " + status_and_message(r);
    e.status = worse_status(e.status, r.status);
  }
  if (not_ok > 1) e.message += " (and " + std::to_string(not_ok - 1) + " more samples not ok)";
  bool missing = false;
  for (const Term& t : spec_.terms) {
    if (t.design != DesignOutput::none) {
      e.metrics.push_back(design_output_value(t.design, s.candidate));
      continue;
    }
    if (t.chance) {
      const double q = chance_metric(t, s.rows);
      missing = missing || !std::isfinite(q);
      e.metrics.push_back(q);
      continue;
    }
    std::vector<double> v;
    for (const Row& r : s.rows) v.push_back(r.values[t.output_index]);
    const bool complete = std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    missing = missing || !complete;
    e.metrics.push_back(complete ? aggregate(v, t.aggregate, t.quantile) : NAN);
  }
  if (missing) e.status = Status::error;
  if (!spec_.samples) return e;
  e.metrics.push_back(static_cast<double>(not_ok));
  if (worst_term_) {
    const Term& t = spec_.terms[*worst_term_];
    std::size_t worst = 0;
    for (std::size_t i = 1; i < s.rows.size(); ++i) {
      const double a = s.rows[i].values[t.output_index], b = s.rows[worst].values[t.output_index];
      if (std::isfinite(a) && (!std::isfinite(b) || (t.low_is_bad ? a < b : a > b))) worst = i;
    }
    e.metrics.push_back(static_cast<double>(worst));
  }
  if (lock_in_output_) {
    double count = 0;
    for (const Row& r : s.rows) count += r.values[*lock_in_output_] > 0.5 ? 1 : 0;
    e.metrics.push_back(count);
  }
  if (stage_ && spec_.chance) {
    const std::vector<double>& w = stage_->draws.weights;
    std::vector<bool> any(s.rows.size(), false);
    for (const Term& t : spec_.terms) {
      if (!t.chance) continue;
      double p = 0.0;
      for (std::size_t i = 0; i < s.rows.size(); ++i)
        if (chance_fails(*t.chance, s.rows[i].values)) p += w[i], any[i] = true;
      e.metrics.push_back(p);
    }
    e.metrics.push_back(static_cast<double>(std::count(any.begin(), any.end(), true)));
  }
  return e;
}

double StudyProblem::chance_metric(const Term& t, const std::vector<Row>& rows) const {
  const ChanceTerm& c = *t.chance;
  std::vector<double> m;
  for (const Row& r : rows) {
    const double v = r.values[t.output_index];
    if (!std::isfinite(v)) return NAN;
    if (c.boolean) m.push_back(c.margin ? v : (v > 0.5 ? -1.0 : 1.0));
    else m.push_back(c.upper ? c.threshold - v : v - c.threshold);
  }
  const std::vector<double>& w = stage_->draws.weights;
  const double q = smoothed_quantile(m, w, spec_.chance->level(c, stage_->round), chance_bandwidth(m, w, m.size()));
  if (c.boolean) return q;
  return c.upper ? c.threshold - q : c.threshold + q;
}

Evaluation StudyProblem::evaluate(std::size_t case_index, const std::vector<double>& x) const {
  try {
    return aggregate_rows(samples(case_index, x));
  } catch (const std::exception& e) {  // the candidate document could not be made
    return Evaluation{std::vector<double>(metric_names().size(), NAN), Status::error, e.what()};
  }
}

}  // namespace spinfin::studies
