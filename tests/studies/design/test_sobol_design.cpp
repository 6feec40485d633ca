// The `sobol` design (studies/design/design.hpp): N base points of d + 2 rows each (A, B and A
// with parameter i taken from B), the base points a scrambled Sobol' sequence in 2 d dimensions:
// each row is exactly A_j or B_j in every column as the scheme says, the points fill the unit
// cube more evenly than independent draws (discrepancy), seeds move the points, and lists or an
// inner design are refused.
#include <cmath>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "studies/design/design.hpp"
#include "studies/spec/spec.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

json uniform01(const char* path) { return {{"path", path}, {"distribution", {{"type", "uniform"}, {"min", 0.0}, {"max", 1.0}}}}; }

Study sobol_study(std::uint64_t n, std::uint64_t seed, int dims = 3) {
  const char* paths[] = {"x1", "x2", "x3"};
  json params = json::array();
  for (int k = 0; k < dims; ++k) params.push_back(uniform01(paths[k]));
  return parse_study({{"kind", "ishigami"}, {"base", json::object()}, {"parameters", params},
                      {"design", {{"type", "sobol"}, {"samples", n}, {"seed", seed}}}});
}

TEST(SobolDesign, EachBasePointIsABlockOfAThenBThenAWithOneColumnOfB) {
  const Study s = sobol_study(16, 3);
  const Design d(s);
  ASSERT_EQ(d.size(), 16u * (3 + 2));
  for (std::uint64_t j = 0; j < 16; ++j) {
    const auto a = d.sample(j * 5), b = d.sample(j * 5 + 1);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NE(a[i], b[i]) << "A and B are independent coordinates";
    for (std::size_t i = 0; i < 3; ++i) {
      const auto ab = d.sample(j * 5 + 2 + i);
      for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(ab[k], k == i ? b[k] : a[k]) << "block " << j << " row A_B(" << i << ")";
    }
  }
}

TEST(SobolDesign, ItsPointsAreMoreEvenThanIndependentDraws) {
  // The fraction of the first N points in the box [0, 1/2)^2 of two of A's columns: 1/4 with an
  // error of order 1/N for a Sobol' sequence (its first 2^m points fill every dyadic box exactly
  // before scrambling; a digital shift keeps that), 1/(2 sqrt(N)) for independent uniforms.
  const std::uint64_t n = 1024;
  const Design d(sobol_study(n, 7));
  std::uint64_t inside = 0;
  double sum = 0.0;
  for (std::uint64_t j = 0; j < n; ++j) {
    const auto a = d.sample(j * 5);
    inside += a[0].get<double>() < 0.5 && a[1].get<double>() < 0.5;
    for (std::size_t k = 0; k < 3; ++k) {
      const double x = a[k].get<double>();
      EXPECT_GT(x, 0.0);
      EXPECT_LT(x, 1.0);
      sum += x;
    }
  }
  EXPECT_LE(std::abs(static_cast<double>(inside) / n - 0.25), 2.0 / n) << inside;
  EXPECT_NEAR(sum / (3.0 * n), 0.5, 2.0 / n);
}

TEST(SobolDesign, SeedsScrambleThePointsAndTheSameSeedRepeatsThem) {
  const Design one(sobol_study(8, 1)), again(sobol_study(8, 1)), other(sobol_study(8, 2));
  for (std::uint64_t i = 0; i < one.size(); ++i) EXPECT_EQ(one.sample(i), again.sample(i));
  EXPECT_NE(one.sample(0), other.sample(0));
}

TEST(SobolDesign, ListsAndInnerDesignsAreRefused) {
  const auto error_of = [](const json& doc) {
    try {
      parse_study(doc);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_THAT(error_of({{"kind", "ishigami"}, {"base", json::object()},
                        {"parameters", json::array({{{"path", "x1"}, {"values", {1, 2}}}})},
                        {"design", {{"type", "sobol"}, {"samples", 8}}}}),
              HasSubstr("'values' is not used by a sobol design (give a 'distribution')"));
  EXPECT_THAT(error_of({{"kind", "ishigami"}, {"base", {{"x2", 0}, {"x3", 0}}},
                        {"parameters", json::array({uniform01("x1")})},
                        {"design", {{"type", "sobol"}, {"samples", 8},
                                    {"inner", {{"type", "monte_carlo"}, {"samples", 4}, {"parameters", json::array({uniform01("x2")})}}}}}}),
              HasSubstr("/design/inner: a sobol design takes no inner design"));
  EXPECT_THAT(error_of({{"kind", "ishigami"}, {"base", {{"x3", 0}}},
                        {"parameters", json::array({uniform01("x1")})},
                        {"design", {{"type", "monte_carlo"}, {"samples", 8},
                                    {"inner", {{"type", "sobol"}, {"samples", 4}, {"parameters", json::array({uniform01("x2")})}}}}}}),
              HasSubstr("/design/inner/type: a sobol design is an outer design only"));
}

}  // namespace
}  // namespace spinfin::studies
