#pragma once
// The certificate of a chance-constrained design (docs/optimize.md, "The certificate"): the design
// flown over a fresh set of plain Monte Carlo draws of the sample set's distributions (no
// stratification, a seed the optimizer never saw), each draw failing when any chance constraint
// fails on it (chance_fails), and the exact Clopper-Pearson upper bound of the failure
// probability at the per-attempt confidence (clopper_pearson.hpp) compared with the target.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/optimize/optimization_spec.hpp"
#include "studies/run/runner.hpp"

namespace spinfin::studies {

inline constexpr const char* kCertificateSamplesFile = "certificate-samples.csv";

struct CertificateAttempt {
  std::uint64_t attempt = 0;
  std::uint64_t seed = 0;  // of the fresh set: certificate.seed + attempt (a monte_carlo study of this seed draws the same set)
  std::uint64_t samples = 0, failures = 0;
  std::vector<std::uint64_t> failures_by_constraint;  // per chance term, in term order
  double upper_bound = 1.0;
  bool certified = false;
  std::vector<double> x;          // the design flown
  std::vector<double> output_max; // per evaluator output, the largest value over the fresh rows (NaN: none)
  std::string csv;                // the fresh rows (a study of the fresh set on the design writes these)
  nlohmann::ordered_json worst;   // the draw with the lowest margin of the first chance constraint
  // The fresh draw that locks in nearest the nominal in standard-normal space (likely_draw.hpp),
  // null when none locks in or the kind has no lock_in.
  nlohmann::json most_likely_lock_in;
  nlohmann::ordered_json json() const;  // without the rows
};

// The fresh-set size of `attempt`: certificate.samples doubled per attempt, or with samples 0
// the smallest set that certifies a design failing with probability `planned`
// (certifiable_trials); 0 when none fits `remaining` flights.
std::uint64_t certificate_samples(const ChanceSettings& c, std::uint64_t attempt, double planned, std::uint64_t remaining);

CertificateAttempt certify(const OptimizationSpec& spec, const std::vector<double>& x, std::uint64_t attempt,
                           std::uint64_t samples, int threads, const BatchRunner& batches);

}  // namespace spinfin::studies
