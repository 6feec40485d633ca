#pragma once
// What an optimization file asks of its chance constraints (docs/optimize.md, "Chance
// constraints"): the constraints themselves (ChanceTerm, one per constraint with
// "probability_max"), the growing sample sets the optimizer works on, the stratification of the
// dominant input, and the certificate's fresh sets and budget.
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace spinfin::studies {

// A constraint {"output", ["min" | "max"], "probability_max", "confidence"}: P(failure) <= the
// maximum. A draw fails when a true/false output is true, or a numeric output lies below "min"
// (above "max"). The optimizer sees a smoothed quantile of the draw's margin (chance_estimate.hpp):
// value - min, max - value, or for a true/false output its numeric margin when the kind has one
// (lock_in: lock_in_margin, lock_in being lock_in_margin < 0), else -1 / +1.
struct ChanceTerm {
  std::size_t indicator = 0;           // the output deciding failure (evaluator->outputs() index)
  bool boolean = false;                // it is a true/false output: fails when true
  std::optional<std::size_t> margin;   // a boolean's numeric margin output (<output>_margin)
  bool upper = false;                  // numeric: fails above `threshold` ("max"), else below ("min")
  double threshold = 0.0;
  double probability_max = 0.01;
  double confidence = 0.95;
};

// Whether a draw with these output values fails the constraint (a missing value fails: an
// evaluation that gave no answer certifies nothing).
inline bool chance_fails(const ChanceTerm& t, const std::vector<double>& values) {
  const double v = values[t.indicator];
  if (!std::isfinite(v)) return true;
  if (t.boolean) return v > 0.5;
  return t.upper ? v > t.threshold : v < t.threshold;
}

// Stratified sampling of one input (docs/optimize.md, "Sample efficiency"): its cumulative
// probability range [tail_from, 1) (the tail where failures are) gets `tail_fraction` of the
// draws, the body [0, tail_from) the rest; each draw is weighted by its stratum's probability
// over its stratum's count, so every estimate stays unbiased.
struct Stratification {
  std::size_t parameter = 0;  // index into the sample set's parameters
  double tail_from = 0.9;
  double tail_fraction = 0.5;
};

struct CertificateSettings {
  std::uint64_t seed = 0;           // of the first fresh set (each attempt its own stream)
  std::uint64_t samples = 0;        // the first attempt's size; 0: sized to certify (clopper_pearson.hpp)
  std::uint64_t max_attempts = 3;   // certificates tried (confidence split over them, Bonferroni)
  std::uint64_t max_samples = 0;    // fresh flights over all attempts: the budget
};

struct ChanceSettings {
  std::vector<std::uint64_t> stages;  // the optimized sets' sizes, ascending (the first draws of one design)
  double target_fraction = 0.25;      // the sets are optimized to this fraction of each probability_max
  std::optional<Stratification> stratify;
  CertificateSettings certificate;
  std::vector<double> sweep; // a trade curve: one chance-constrained run per target (run_tradeoff.hpp)
  double target = 0.01;      // the certificate's: the smallest probability_max
  double confidence = 0.95;  // the largest confidence
  // The level the sets are optimized to at round r (0 the planned stages; each failed certificate
  // starts a round on a twice larger set at half the level).
  double level(const ChanceTerm& t, std::uint64_t round) const;
  // The per-attempt confidence: 1 - (1 - confidence) / max_attempts.
  double attempt_confidence() const;
};

}  // namespace spinfin::studies
