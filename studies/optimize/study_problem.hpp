#pragma once
// The Problem of an optimization file: a candidate (the base with the variables and the case
// applied) is evaluated by the file's kind over the frozen sample set, the same draws for every
// candidate (common random numbers: candidates differ by their design only), the samples in
// parallel through the study runner (evaluate_batch); each term is its output aggregated over
// the samples (min, max, mean, or a quantile), a design output is read from the candidate itself.
//
// Metrics: the terms' columns, then (with a sample set) samples_not_ok (samples whose status is
// not ok), worst_sample (the sample at the bad end of the first aggregated term) and, when the
// kind has a `lock_in` output, lock_in_samples (how many samples locked in).
//
// A candidate fails (its terms NaN, status error, message saying which sample and why) when its
// document cannot be made or a term's output has no value on some sample; a sample whose status
// is not ok but which has values counts, and the candidate's status is the worst of its samples'.
//
// A chance-constrained run (spec.chance) evaluates over the draws of one stage (ChanceStage: the
// first n draws of the design, weighted when stratified): a chance term is the smoothed quantile
// of its margin at the round's level (chance_estimate.hpp), read as the output's own quantile
// (chance_<output>), and after the other metrics come each chance term's weighted failure
// estimate p_<output> and failed_samples (draws failing any chance constraint).
#include <memory>
#include <mutex>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/kinds/evaluator.hpp"
#include "studies/optimize/chance_draws.hpp"
#include "studies/optimize/optimization_spec.hpp"
#include "studies/optimize/problem.hpp"
#include "studies/run/runner.hpp"

namespace spinfin::studies {

// Aggregate of `values` (all finite): min, max, mean, or the quantile q with linear
// interpolation between order statistics (Hyndman & Fan 1996 type 7, numpy's default).
double aggregate(std::vector<double> values, Aggregate a, double q);

// One stage of a chance-constrained run: its draws and the round whose level it is optimized to.
struct ChanceStage {
  SampleDraws draws;
  std::uint64_t round = 0;
};

class StudyProblem final : public Problem {
 public:
  // `threads`: the arena size of each candidate's sample batch (0: all cores); `batches`
  // evaluates the batches (empty: evaluate_batch); `stage`: required when spec.chance is set.
  StudyProblem(const OptimizationSpec& spec, int threads, BatchRunner batches = {},
               std::shared_ptr<const ChanceStage> stage = nullptr);
  std::vector<std::string> metric_names() const override;
  Evaluation evaluate(std::size_t case_index, const std::vector<double>& x) const override;

  struct Samples {
    nlohmann::json candidate;                        // the candidate document
    std::vector<std::vector<nlohmann::json>> values; // each sample's parameter values
    std::vector<Row> rows;                           // each sample's evaluation
  };
  // The candidate and every sample row (best.json shows the best design's). Throws what making
  // the candidate's documents throws (the candidate then fails as a whole).
  Samples samples(std::size_t case_index, const std::vector<double>& x) const;

 private:
  Evaluation aggregate_rows(const Samples& s) const;
  double chance_metric(const Term& t, const std::vector<Row>& rows) const;  // NaN when a value is missing
  std::shared_ptr<SharedCache> candidate_cache() const;
  static constexpr std::size_t kCandidatesPerCache = 32;
  const OptimizationSpec& spec_;
  std::vector<std::vector<nlohmann::json>> sample_values_;  // drawn once: frozen
  int threads_ = 0;
  BatchRunner batches_;
  mutable std::mutex cache_mutex_;
  mutable std::shared_ptr<SharedCache> cache_;
  mutable std::size_t cache_uses_ = 0;
  std::optional<std::size_t> lock_in_output_;
  std::optional<std::size_t> worst_term_;  // the first aggregated (not design) term
  std::shared_ptr<const ChanceStage> stage_;
};

}  // namespace spinfin::studies
