// The most likely draw with an outcome (studies/aggregate/likely_draw.hpp): nearest the nominal
// in standard-normal space, each parameter through its own distribution. Expected values by hand:
// a uniform on [0, 1] maps 0.5 to z = 0 and 0.841344746 to z = 1 (Phi(1) = 0.841344746, Abramowitz
// & Stegun 26.2), a normal N(2, 0.5) maps 3 to z = 2.
#include <cmath>

#include <gtest/gtest.h>

#include "studies/aggregate/likely_draw.hpp"
#include "tests/studies/study_test_support.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;

std::vector<Parameter> two_parameters() {
  test::enable_test_evaluators();
  return parse_study(json::parse(R"({"kind": "rosenbrock",
    "parameters": [{"path": "x", "distribution": {"type": "uniform", "min": 0, "max": 1}},
                   {"path": "y", "distribution": {"type": "normal", "mean": 2, "std": 0.5}}],
    "design": {"type": "monte_carlo", "samples": 4}})")).parameters;
}

TEST(LikelyDraw, TheNearestHappenedDrawInStandardNormalSpaceIsChosen) {
  const auto params = two_parameters();
  const std::vector<std::vector<json>> values = {{0.5, 3.0},           // z = (0, 2): distance 2
                                                 {0.841344746, 2.5},   // z = (1, 1): distance sqrt 2, the nearest
                                                 {0.5, 2.0},           // z = (0, 0), but the outcome did not happen
                                                 {0.99, 2.0}};         // z = (2.326, 0)
  const json d = most_likely_draw_json(params, values, {true, true, false, true});
  ASSERT_FALSE(d.is_null());
  EXPECT_EQ(d["index"], 1);
  EXPECT_NEAR(d["distance_sigma"].get<double>(), std::sqrt(2.0), 1e-8);
  EXPECT_NEAR(d["parameters"]["x"]["sigma"].get<double>(), 1.0, 1e-8);
  EXPECT_NEAR(d["parameters"]["y"]["sigma"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(d["draws_with_outcome"], 3);
  EXPECT_TRUE(most_likely_draw_json(params, values, {false, false, false, false}).is_null());
  // A value outside its distribution (a uniform's 1.5) is no candidate.
  const json outside = most_likely_draw_json(params, {{1.5, 2.0}, {0.99, 2.0}}, {true, true});
  EXPECT_EQ(outside["index"], 1);
}

}  // namespace
}  // namespace spinfin::studies
