#pragma once
// The smooth estimate a chance-constrained optimizer works on (docs/optimize.md, "Chance
// constraints"): the level-q quantile of a failure margin m (a draw fails when m < 0) under the
// kernel-smoothed distribution function of the weighted draws,
//
//   F_h(t) = sum_i w_i Phi((t - m_i) / h),   q = F_h^-1(level),
//
// with the bandwidth shrinking as the set grows, h = s * n^(-1/3) (s the weighted standard
// deviation of the margins; n^(-1/3) the rate of the kernel distribution-function estimator's
// optimal bandwidth, Azzalini 1981, Biometrika 68:326). P(m < 0) <= level is q >= 0 on the
// sample set: the optimizer sees how far the design is from its constraint (in the margin's unit)
// instead of a count that is flat away from it. h = 0 (all margins equal) gives the weighted
// empirical quantile: the smallest m_(j) whose cumulative weight reaches the level.
#include <cstdint>
#include <vector>

namespace spinfin::studies {

// The bandwidth for `n` draws of margins `m` with weights `w` (sum 1).
double chance_bandwidth(const std::vector<double>& m, const std::vector<double>& w, std::uint64_t n);

// q with F_h(q) = level (level in (0, 1)); margins finite, weights summing to 1.
double smoothed_quantile(const std::vector<double>& m, const std::vector<double>& w, double level, double h);

}  // namespace spinfin::studies
