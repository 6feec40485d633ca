// The chance-constrained optimizer's sample sets and smooth estimate: the draws are a study's
// monte_carlo draws (nested across stages), the stratified draws estimate a known failure
// probability without bias and with the variance Cochran's formula gives, and the smoothed
// quantile inverts the kernel distribution function.
#include <cmath>

#include <gtest/gtest.h>

#include "studies/design/design.hpp"
#include "studies/design/random.hpp"
#include "studies/optimize/chance_draws.hpp"
#include "studies/optimize/chance_estimate.hpp"
#include "tests/studies/study_test_support.hpp"

namespace spinfin::test {
namespace {

using nlohmann::json;
using studies::SampleDraws;

studies::Study normal_loads(std::uint64_t samples, std::uint64_t seed) {
  enable_test_evaluators();
  return studies::parse_study(json{
      {"kind", "limit_state"}, {"base", {{"capacity", 0}}},
      {"parameters", json::array({{{"path", "z1"}, {"distribution", {{"type", "normal"}, {"mean", 0}, {"std", 1}}}},
                                  {{"path", "z2"}, {"distribution", {{"type", "uniform"}, {"min", -1}, {"max", 1}}}}})},
      {"design", {{"type", "monte_carlo"}, {"samples", samples}, {"seed", seed}}}});
}

TEST(ChanceDraws, AreTheStudysMonteCarloDrawsAndNestAcrossStages) {
  const studies::Study s = normal_loads(64, 7);
  const studies::Design design(s);
  const SampleDraws d = studies::chance_draws(s, std::nullopt, 64);
  const SampleDraws first = studies::chance_draws(s, std::nullopt, 16);
  ASSERT_EQ(d.values.size(), 64u);
  for (std::uint64_t i = 0; i < 64; ++i) {
    EXPECT_EQ(d.values[i], design.sample(i)) << i;  // `spinfin study` of the same design draws the same set
    EXPECT_EQ(d.weights[i], 1.0 / 64);
    if (i < 16) {
      EXPECT_EQ(first.values[i], d.values[i]);
    }
  }
  // A fresh set of another seed is another set.
  EXPECT_NE(studies::fresh_draws(s, 8, 4).values[0], d.values[0]);
}

TEST(ChanceDraws, StratifiedDrawsFillTheirStrataWithWeightsSummingToOne) {
  const studies::Study s = normal_loads(10, 7);
  const studies::Stratification st{0, 0.9, 0.3};
  const SampleDraws d = studies::chance_draws(s, st, 10);
  const double z90 = studies::normal_quantile(0.9);
  double sum = 0;
  std::size_t tail = 0;
  for (std::size_t i = 0; i < 10; ++i) {
    const double z = d.values[i][0].get<double>();
    EXPECT_EQ(d.tail[i], z >= z90) << i;  // the tail stratum is z1's top decile, the body the rest
    tail += d.tail[i] ? 1 : 0;
    sum += d.weights[i];
    EXPECT_DOUBLE_EQ(d.weights[i], d.tail[i] ? 0.1 / 3 : 0.9 / 7);  // stratum probability / stratum count
  }
  EXPECT_EQ(tail, 3u);  // floor(10 x 0.3)
  EXPECT_NEAR(sum, 1.0, 1e-15);
}

// P(z1 > 3) = Phi(-3) = 1.3498980e-3 (Abramowitz & Stegun 1964, table 26.1). Every failure lies
// in the tail stratum [0.9, 1) of z1 (3 > Phi^-1(0.9) = 1.2816), so the stratified estimator's
// variance is (1 - a)^2 p_t (1 - p_t) / n_t with p_t = Phi(-3) / (1 - a) (the variance of a
// stratified mean without the finite-population factor, Cochran 1977, Sampling Techniques,
// ch. 5), against Phi(-3)(1 - Phi(-3)) / n for plain Monte Carlo: 5.07 times smaller at a = 0.9,
// half the draws in the tail.
TEST(ChanceDraws, StratificationEstimatesAKnownTailProbabilityWithTheVarianceOfItsFormula) {
  constexpr double kP = 1.3498980316e-3;
  constexpr std::uint64_t kN = 1000, kReplications = 400;
  const studies::Stratification st{0, 0.9, 0.5};
  std::vector<double> strat, plain;
  for (std::uint64_t r = 0; r < kReplications; ++r) {
    const studies::Study s = normal_loads(kN, 100 + r);
    for (const auto& [stratify, out] : {std::pair{std::optional(st), &strat}, std::pair{std::optional<studies::Stratification>(), &plain}}) {
      const SampleDraws d = studies::chance_draws(s, stratify, kN);
      double p = 0;
      for (std::size_t i = 0; i < kN; ++i) p += d.values[i][0].get<double>() > 3 ? d.weights[i] : 0.0;
      out->push_back(p);
    }
  }
  const auto mean_var = [](const std::vector<double>& v) {
    double m = 0, q = 0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    for (double x : v) q += (x - m) * (x - m);
    return std::pair{m, q / static_cast<double>(v.size() - 1)};
  };
  const double pt = kP / 0.1;
  const double var_strat = 0.1 * 0.1 * pt * (1 - pt) / 500.0, var_plain = kP * (1 - kP) / kN;
  const auto [ms, vs] = mean_var(strat);
  const auto [mp, vp] = mean_var(plain);
  // Unbiased: the mean of 400 replications within 3 standard errors of Phi(-3).
  EXPECT_NEAR(ms, kP, 3 * std::sqrt(var_strat / kReplications));
  EXPECT_NEAR(mp, kP, 3 * std::sqrt(var_plain / kReplications));
  // The variance as the formula says (a sample variance of 400 has a relative sd of 7 %: 25 % is
  // 3.5 of them), and 5 times below plain Monte Carlo's.
  EXPECT_NEAR(vs / var_strat, 1.0, 0.25);
  EXPECT_NEAR(vp / var_plain, 1.0, 0.25);
  EXPECT_GT(vp / vs, 3.5);
}

TEST(SmoothedQuantile, InvertsTheKernelDistributionFunction) {
  using studies::smoothed_quantile;
  // One draw: F_h(t) = Phi(t / h), so the level-0.05 quantile is h Phi^-1(0.05) = -1.644854 h.
  EXPECT_NEAR(smoothed_quantile({0.0}, {1.0}, 0.05, 0.2), 0.2 * -1.6448536269514722, 1e-12);
  // Without smoothing, the weighted empirical quantile: the first margin whose cumulative weight
  // reaches the level.
  EXPECT_EQ(smoothed_quantile({3, 1, 2}, {0.2, 0.3, 0.5}, 0.3, 0.0), 1.0);
  EXPECT_EQ(smoothed_quantile({3, 1, 2}, {0.2, 0.3, 0.5}, 0.31, 0.0), 2.0);
  EXPECT_EQ(smoothed_quantile({3, 1, 2}, {0.2, 0.3, 0.5}, 0.01, 0.0), 1.0);  // below every weight: the smallest
  // Many draws: F_h at the answer is the level.
  std::vector<double> m, w(50, 0.02);
  for (int i = 0; i < 50; ++i) m.push_back(std::sin(i * 1.7) + 0.01 * i);
  const double h = studies::chance_bandwidth(m, w, 50);
  const double q = smoothed_quantile(m, w, 0.1, h);
  double F = 0;
  for (int i = 0; i < 50; ++i) F += w[i] * studies::normal_cdf((q - m[i]) / h);
  EXPECT_NEAR(F, 0.1, 1e-12);
}

TEST(SmoothedQuantile, BandwidthShrinksAsTheCubeRootOfTheSetSize) {
  // Weighted standard deviation 1 (margins -1, +1 at equal weight) times n^(-1/3) (Azzalini 1981).
  EXPECT_NEAR(studies::chance_bandwidth({-1, 1}, {0.5, 0.5}, 8), 0.5, 1e-15);
  EXPECT_NEAR(studies::chance_bandwidth({-1, 1}, {0.5, 0.5}, 1000), 0.1, 1e-15);
  EXPECT_EQ(studies::chance_bandwidth({0.3, 0.3}, {0.5, 0.5}, 64), 0.0);
}

}  // namespace
}  // namespace spinfin::test
