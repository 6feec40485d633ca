// Sobol' indices (studies/aggregate/sobol_indices.hpp) against closed forms, block by block:
// an additive function y = sum c_i x_i of independent uniforms, whose first-order and total
// indices are both c_i^2 / sum c_k^2 (no interactions; Saltelli et al. 2008, "Global Sensitivity
// Analysis. The Primer", sec. 4.1), and the product y = x1 x2 of uniforms on [0, 1], whose
// indices are S = 3/7 and ST = 4/7 each (V = 7/144, V_i = 1/48, V_12 = 1/144: the Primer's
// decomposition). The estimators are fed independent random blocks here; the design's own
// points are tested through the CLI (test_cli_sensitivity.cpp).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "studies/aggregate/sobol_indices.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::studies {
namespace {

template <class F>
std::vector<SobolBlock> random_blocks(std::size_t n, std::size_t d, F f, unsigned seed = 11) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SobolBlock> blocks;
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> a(d), b(d);
    for (auto& x : a) x = u(rng);
    for (auto& x : b) x = u(rng);
    SobolBlock blk{f(a), f(b), {}};
    for (std::size_t i = 0; i < d; ++i) {
      std::vector<double> ab = a;
      ab[i] = b[i];
      blk.ab.push_back(f(ab));
    }
    blocks.push_back(std::move(blk));
  }
  return blocks;
}

TEST(SobolIndices, AnAdditiveFunctionHasEqualFirstOrderAndTotalIndices) {
  const std::vector<double> c{1.0, 2.0, 0.0};  // 1/5, 4/5, and an input the output does not use
  const auto blocks = random_blocks(20000, 3, [&](const std::vector<double>& x) { return c[0] * x[0] + c[1] * x[1] + c[2] * x[2]; });
  const auto s = sobol_indices(blocks, 1, 200);
  const double expected[] = {0.2, 0.8, 0.0};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_VALIDATED(s[i].first, expected[i], 0.03, "Sobol first-order index of an additive function",
                     "c_i^2 / sum c_k^2 (Saltelli et al. 2008, The Primer, sec. 4.1)");
    EXPECT_VALIDATED(s[i].total, expected[i], 0.03, "Sobol total index of an additive function",
                     "c_i^2 / sum c_k^2 (no interactions)");
    EXPECT_LE(s[i].first_low, s[i].first);
    EXPECT_GE(s[i].first_high, s[i].first);
  }
  // An unused input: every A_B row equals A, so the Jansen total is exactly 0 with no spread.
  EXPECT_EQ(s[2].total, 0.0);
  EXPECT_EQ(s[2].total_low, 0.0);
  EXPECT_EQ(s[2].total_high, 0.0);
}

TEST(SobolIndices, AProductHasItsInteractionInTheTotalIndex) {
  const auto blocks = random_blocks(40000, 2, [](const std::vector<double>& x) { return x[0] * x[1]; });
  const auto s = sobol_indices(blocks, 3, 200);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_VALIDATED(s[i].first, 3.0 / 7.0, 0.03, "Sobol first-order index of x1 x2", "V_i / V = (1/48) / (7/144)");
    EXPECT_VALIDATED(s[i].total, 4.0 / 7.0, 0.03, "Sobol total index of x1 x2", "(V_i + V_12) / V = (4/144) / (7/144)");
  }
}

TEST(SobolIndices, BootstrapIntervalsShrinkAsOneOverRootN) {
  // The interval width at N and 16 N: a ratio of sqrt(16) = 4 for a sqrt(N)-consistent estimator.
  const auto f = [](const std::vector<double>& x) { return x[0] + 2.0 * x[1] * x[1]; };
  const auto small = sobol_indices(random_blocks(500, 2, f, 5), 2, 400);
  const auto large = sobol_indices(random_blocks(8000, 2, f, 6), 2, 400);
  for (std::size_t i = 0; i < 2; ++i) {
    const double ratio = (small[i].total_high - small[i].total_low) / (large[i].total_high - large[i].total_low);
    EXPECT_GT(ratio, 3.0) << i;
    EXPECT_LT(ratio, 5.3) << i;
  }
}

TEST(SobolIndices, NoVarianceGivesNoIndexAndTheSameSeedTheSameIntervals) {
  const auto constant = random_blocks(100, 2, [](const std::vector<double>&) { return 1.0; });
  for (const SobolIndex& s : sobol_indices(constant, 1)) {
    EXPECT_TRUE(std::isnan(s.first));
    EXPECT_TRUE(std::isnan(s.total_high));
  }
  const auto blocks = random_blocks(300, 2, [](const std::vector<double>& x) { return x[0] * (1.0 + x[1]); });
  const auto a = sobol_indices(blocks, 9), b = sobol_indices(blocks, 9), c = sobol_indices(blocks, 10);
  EXPECT_EQ(a[0].first_low, b[0].first_low);
  EXPECT_EQ(a[1].total_high, b[1].total_high);
  EXPECT_NE(a[0].first_low, c[0].first_low) << "another seed, other resamples";
  EXPECT_EQ(a[0].first, c[0].first) << "the point estimate does not depend on the seed";
}

}  // namespace
}  // namespace spinfin::studies
