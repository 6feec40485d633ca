// bracketed_root (engine/core/root.hpp): the root to the asked precision inside its iteration
// cap, and every way a bracket can fail reported as not converged instead of Boost's
// exceptions ("do not bracket the root", "a and b out of order") or a hang.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/core/root.hpp"

namespace spinfin {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(BracketedRoot, FindsTheRootToTheAskedBits) {
  // x^2 - 2 on [1, 2]: the root is sqrt(2) (analytic).
  int calls = 0;
  const auto f = [&](double x) { ++calls; return x * x - 2.0; };
  const Root r = bracketed_root(f, 1.0, 2.0, 50, 100);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, std::sqrt(2.0), 4.0 * std::ldexp(std::sqrt(2.0), -50));
  EXPECT_LT(calls, 20);  // superlinear: far inside the cap
  // A zero at an end is that end, without a search.
  EXPECT_EQ(bracketed_root(f, std::sqrt(2.0), 2.0, 0.0, 2.0, 50, 100).x, std::sqrt(2.0));
}

TEST(BracketedRoot, TheIterationCapEndsTheSearchAsNotConverged) {
  // 52 bits of a root cannot come from 3 evaluations; the bracket so far is still returned.
  const auto f = [](double x) { return std::exp(x) - 3.0; };
  const Root r = bracketed_root(f, 0.0, 10.0, 52, 3);
  EXPECT_FALSE(r.converged);
  EXPECT_GE(r.x, 0.0);
  EXPECT_LE(r.x, 10.0);
}

TEST(BracketedRoot, BadBracketsAreReportedNotThrown) {
  const auto f = [](double x) { return x - 0.5; };
  for (const Root r : {bracketed_root(f, 1.0, 2.0, 50, 100),                 // one sign
                       bracketed_root(f, 2.0, 0.0, 1.5, -0.5, 50, 100),       // out of order
                       bracketed_root(f, 0.0, 1.0, kNaN, 0.5, 50, 100),       // a NaN end value
                       bracketed_root(f, 0.0, kNaN, -0.5, 0.5, 50, 100)}) {  // a NaN end
    EXPECT_FALSE(r.converged);
    EXPECT_TRUE(std::isnan(r.x));
  }
  // NaN inside the bracket (a model failing between the ends): no exception escapes.
  const auto holed = [](double x) { return x > 0.2 && x < 0.8 ? kNaN : x - 0.5; };
  EXPECT_NO_THROW(bracketed_root(holed, 0.0, 1.0, 50, 100));
}

}  // namespace
}  // namespace spinfin
