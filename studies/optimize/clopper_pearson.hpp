#pragma once
// The exact (Clopper & Pearson 1934, Biometrika 26:404-413) one-sided upper confidence bound of a
// failure probability from k failures in n independent trials, and the size of a fresh set that
// can certify a target with it.
//
// Upper bound at confidence c: the p_U with P(X <= k | n, p_U) = 1 - c, X ~ Binomial(n, p), which
// is the c-quantile of Beta(k + 1, n - k) (1 when k = n). It covers the true p with probability at
// least c for every p (exact, conservative), unlike Wilson's score interval, whose upper end is
// below the exact one near k = 0 (0 of 299 at 95 %: Wilson's two-sided upper end 1.27 %, its
// one-sided 0.90 %, the exact one-sided 1.00 %). Boost.Math's beta quantile does the numerics.
#include <cstdint>

namespace spinfin::studies {

// Requires n >= 1, k <= n, confidence in (0, 1).
double clopper_pearson_upper(std::uint64_t failures, std::uint64_t trials, double confidence);

// The smallest n >= 1 (at most `max_trials`) for which a set of n fresh draws of a design whose
// failure probability is `planned` would certify `target`: clopper_pearson_upper(ceil(n planned), n,
// confidence) <= target. 0 when no n up to max_trials does (planned too close to target).
std::uint64_t certifiable_trials(double planned, double target, double confidence, std::uint64_t max_trials);

}  // namespace spinfin::studies
