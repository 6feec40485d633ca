// The exact one-sided Clopper-Pearson upper bound against published values, closed forms and the
// binomial sum it inverts; the size of a fresh set that can certify a target.
#include <cmath>

#include <gtest/gtest.h>

#include "studies/aggregate/aggregate.hpp"
#include "studies/optimize/clopper_pearson.hpp"

namespace spinfin::test {
namespace {

using studies::certifiable_trials;
using studies::clopper_pearson_upper;

// P(X <= k), X ~ Binomial(n, p), summed term by term in long double (independent of Boost).
long double binomial_cdf(std::uint64_t k, std::uint64_t n, long double p) {
  long double term = std::pow(1.0L - p, static_cast<long double>(n)), sum = term;  // P(X = 0)
  for (std::uint64_t i = 1; i <= k; ++i) {
    term *= static_cast<long double>(n - i + 1) / static_cast<long double>(i) * p / (1.0L - p);
    sum += term;
  }
  return sum;
}

TEST(ClopperPearson, ZeroOf299IsOnePercentAt95) {
  // The example and the "rule of three" (Hanley & Lippman-Hand 1983, JAMA 249:1743:
  // 0 of n gives about 3/n at 95 %); exactly 1 - 0.05^(1/299) = 0.0099691 (Clopper & Pearson
  // 1934: P(X = 0) = (1 - p)^n).
  EXPECT_NEAR(clopper_pearson_upper(0, 299, 0.95), 1 - std::pow(0.05, 1.0 / 299), 1e-15);
  EXPECT_NEAR(clopper_pearson_upper(0, 299, 0.95), 0.0099691468, 1e-10);
  EXPECT_LE(clopper_pearson_upper(0, 299, 0.95), 0.01);
  EXPECT_GT(clopper_pearson_upper(0, 298, 0.95), 0.01);  // 299 is the smallest such n
  EXPECT_NEAR(clopper_pearson_upper(0, 1000, 0.95), 0.0029912495, 1e-10);
}

TEST(ClopperPearson, PublishedTwoSidedIntervals) {
  // R's binom.test (the exact Clopper-Pearson interval; R Core Team, stats package): 1 of 10 ->
  // 95 % CI 0.002528579-0.445016117, 5 of 10 -> 0.1870860-0.8129140, 0 of 10 -> 0-0.3084971. A
  // two-sided 95 % interval's ends are the one-sided 97.5 % bounds; the lower end of k of n is
  // 1 - the upper bound of n - k of n.
  EXPECT_NEAR(clopper_pearson_upper(1, 10, 0.975), 0.445016117, 1e-9);
  EXPECT_NEAR(1 - clopper_pearson_upper(9, 10, 0.975), 0.002528579, 1e-9);
  EXPECT_NEAR(clopper_pearson_upper(5, 10, 0.975), 0.8129140, 1e-7);
  EXPECT_NEAR(clopper_pearson_upper(0, 10, 0.975), 0.3084971, 1e-7);
}

TEST(ClopperPearson, InvertsTheBinomialSum) {
  // Reference values from a 200-step bisection of the binomial sum at 60 decimal digits (Python
  // decimal): 3 of 1000 -> 0.0077352447, 2 of 1000 -> 0.0062822845, 10 of 1000 -> 0.0169031751,
  // 1 of 473 -> 0.0099897075 (all at 95 %).
  EXPECT_NEAR(clopper_pearson_upper(3, 1000, 0.95), 0.0077352447, 1e-10);
  EXPECT_NEAR(clopper_pearson_upper(2, 1000, 0.95), 0.0062822845, 1e-10);
  EXPECT_NEAR(clopper_pearson_upper(10, 1000, 0.95), 0.0169031751, 1e-10);
  EXPECT_NEAR(clopper_pearson_upper(1, 473, 0.95), 0.0099897075, 1e-10);
  for (const auto& [k, n, c] : {std::tuple{0u, 5u, 0.9}, {4u, 37u, 0.95}, {12u, 200u, 0.99}, {60u, 61u, 0.8}}) {
    const double p = clopper_pearson_upper(k, n, c);
    EXPECT_NEAR(static_cast<double>(binomial_cdf(k, n, p)), 1 - c, 1e-12) << k << " of " << n;
  }
  // k = n - 1: P(X <= n - 1) = 1 - p^n, so p_U = c^(1/n).
  EXPECT_NEAR(clopper_pearson_upper(19, 20, 0.95), std::pow(0.95, 1.0 / 20), 1e-14);
  EXPECT_EQ(clopper_pearson_upper(20, 20, 0.95), 1.0);
}

TEST(ClopperPearson, WilsonIsOptimisticNearZero) {
  // Why the certificate does not use Wilson: its upper end of 0 of 299 at one-sided 95 %
  // (z = 1.645) is 0.90 %, below the exact 1.00 %: it would certify 1 % with 270 draws.
  const double z = 1.6448536269514722;
  EXPECT_LT(studies::wilson_interval(0, 299, z).high, clopper_pearson_upper(0, 299, 0.95) - 0.0009);
}

TEST(ClopperPearson, RefusesWhatIsNotABinomialCount) {
  EXPECT_THROW(clopper_pearson_upper(0, 0, 0.95), std::invalid_argument);
  EXPECT_THROW(clopper_pearson_upper(3, 2, 0.95), std::invalid_argument);
  EXPECT_THROW(clopper_pearson_upper(0, 10, 1.0), std::invalid_argument);
}

TEST(ClopperPearson, CertifiableTrialsIsTheSmallestSufficientSet) {
  // A design with no failures to expect: the zero-failure size, 299 for 1 % at 95 %.
  EXPECT_EQ(certifiable_trials(0.0, 0.01, 0.95, 100000), 299u);
  // A design planned at a quarter of the target: the first n whose expected failures,
  // ceil(n / 400), still give a bound <= 1 %; checked against the definition on both sides.
  const std::uint64_t n = certifiable_trials(0.0025, 0.01, 0.95, 100000);
  ASSERT_GT(n, 299u);
  const auto k_of = [](std::uint64_t m) { return static_cast<std::uint64_t>(std::ceil(static_cast<double>(m) * 0.0025 - 1e-12)); };
  EXPECT_LE(clopper_pearson_upper(k_of(n), n, 0.95), 0.01);
  for (std::uint64_t m = 299; m < n; ++m) EXPECT_GT(clopper_pearson_upper(k_of(m), m, 0.95), 0.01) << m;
  // At the target itself no set is large enough (the expected count's bound stays above it).
  EXPECT_EQ(certifiable_trials(0.01, 0.01, 0.95, 20000), 0u);
}

}  // namespace
}  // namespace spinfin::test
