// studies/spec/limits.hpp and the bounds it sets on studies: counts are computed before any
// value is made, integer ranges in checked arithmetic, Latin-hypercube strata within memory,
// closest-match suggestions in bounded time.
#include <chrono>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "studies/spec/limits.hpp"
#include "studies/spec/spec.hpp"
#include "tests/studies/study_test_support.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

std::string error_of(const std::string& study) {
  try {
    parse_study(json::parse(study));
  } catch (const SpecError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Limits, PointsInRangeCountsWithoutMakingThem) {
  EXPECT_EQ(points_in_range(0.0, 1.0, 0.1), 11u);  // (1 - 0) / 0.1 = 9.999...: the end included
  EXPECT_EQ(points_in_range(2.0, 2.0, 1.0), 1u);
  EXPECT_EQ(points_in_range(2.0, 3.0, 1e-8), 100000001u);
  // A span that overflows a double (2e308) with a count that does not: 21 points, not "too many".
  EXPECT_EQ(points_in_range(-1e308, 1e308, 1e307), 21u);
  EXPECT_FALSE(points_in_range(2.0, 1e300, 1e-300).has_value());  // beyond 2^53: no defined cast
  EXPECT_FALSE(points_in_range(3.0, 2.0, 1.0).has_value());
  EXPECT_FALSE(points_in_range(0.0, 1.0, 0.0).has_value());
}

TEST(Limits, RefusalsNameTheCountTheMemoryAndTheLimit) {
  EXPECT_EQ(beyond_limit(100, 1000, 8, "values"), "");
  EXPECT_EQ(beyond_limit(100000001, 10000000, 8, "values"), "100000001 values (about 800 MB), more than the 10000000 allowed");
  EXPECT_EQ(beyond_limit(5e8, 1e12, 4, "samples"), "500000000 samples (about 2 GB), more than the 1.07 GB one input may take");
  EXPECT_EQ(byte_text(940), "940 B");
  EXPECT_EQ(byte_text(1.83e9), "1.83 GB");
}

TEST(Limits, HugeDesignsAreRefusedBeforeAnyAllocation) {
  // The issue: LHS "samples": 4294967295 threw std::bad_alloc.
  EXPECT_THAT(error_of(R"({"kind": "cone", "base": {"half_angle_deg": 10}, "design": {"type": "latin_hypercube", "samples": 4294967295},
    "parameters": [{"path": "mach", "distribution": {"type": "uniform", "min": 2, "max": 3}}]})"),
              HasSubstr("/design/samples: 4294967295 samples (about 17.2 GB), more than the 1.07 GB one input may take for the "
                        "strata of a latin_hypercube of 1 parameters (value: 4294967295)"));
  EXPECT_THAT(error_of(R"({"kind": "cone", "base": {"half_angle_deg": 10}, "design": {"type": "monte_carlo", "samples": 10000000000000},
    "parameters": [{"path": "mach", "distribution": {"type": "uniform", "min": 2, "max": 3}}]})"),
              HasSubstr("/design/samples: 10000000000000 samples, more than the 1000000000000 allowed"));
  EXPECT_THAT(error_of(R"({"kind": "cone", "base": {"half_angle_deg": 10},
    "parameters": [{"path": "mach", "range": {"from": 2, "to": 3, "count": 100000000}}]})"),
              HasSubstr("/parameters/0/range/count: 100000000 values (about 1.6 GB), more than the 10000000 allowed"));
  EXPECT_THAT(error_of(R"({"kind": "cone", "base": {"half_angle_deg": 10},
    "parameters": [{"path": "mach", "range": {"from": 2, "to": 1e300, "step": 1e-300}}]})"),
              HasSubstr("/parameters/0/range: the step is too small for the span"));
}

TEST(Limits, IntegerRangesNeverOverflow) {
  // The issue: signed overflow in expand_range (UBSan): from + i * step past 2^63.
  EXPECT_THAT(error_of(R"({"kind": "cone", "base": {"half_angle_deg": 10},
    "parameters": [{"path": "mach", "range": {"from": -9223372036854775807, "to": 1e19, "step": 9223372036854775807}}]})"),
              HasSubstr("/parameters/0/range: the values leave the range of a 64-bit integer"));
  EXPECT_THAT(error_of(R"({"kind": "cone", "base": {"half_angle_deg": 10},
    "parameters": [{"path": "mach", "range": {"from": 18446744073709551615, "to": 1.9e19, "step": 1000000000000000000}}]})"),
              HasSubstr("beyond the range of a 64-bit integer"));
  // Small integer ranges stay integers (nlohmann reads 2 and 1 as unsigned).
  const Study s = parse_study(json::parse(R"({"kind": "cone", "base": {"half_angle_deg": 10},
    "parameters": [{"path": "mach", "range": {"from": 2, "to": 4, "step": 1}}]})"));
  EXPECT_EQ(json(s.parameters[0].values).dump(), "[2,3,4]");
}

TEST(Limits, RangesWhoseSpanOverflowsADoubleKeepTheirValuesFinite) {
  // Issue 25: from -1e308 to 1e308 (each finite, their difference not) gave an infinite value
  // ("must be finite (value: null)") or "more than 2^53 values" for a 21-point step.
  spinfin::test::enable_test_evaluators();
  const Study by_count = parse_study(json::parse(R"({"kind": "rosenbrock", "base": {"x": 0, "y": 0},
    "parameters": [{"path": "x", "range": {"from": -1e308, "to": 1e308, "count": 3}}]})"));
  EXPECT_EQ(json(by_count.parameters[0].values).dump(), "[-1e+308,0.0,1e+308]");
  const Study by_step = parse_study(json::parse(R"({"kind": "rosenbrock", "base": {"x": 0, "y": 0},
    "parameters": [{"path": "x", "range": {"from": -1e308, "to": 1e308, "step": 1e307}}]})"));
  ASSERT_EQ(by_step.parameters[0].values.size(), 21u);
  EXPECT_EQ(by_step.parameters[0].values.front().get<double>(), -1e308);
  EXPECT_DOUBLE_EQ(by_step.parameters[0].values.back().get<double>(), 1e308);
  // A finite range keeps its exact formula: the same values as before (0.1 steps from 0).
  const Study small = parse_study(json::parse(R"({"kind": "rosenbrock", "base": {"x": 0, "y": 0},
    "parameters": [{"path": "x", "range": {"from": 0, "to": 1, "count": 4}}]})"));
  EXPECT_EQ(small.parameters[0].values[1].get<double>(), (1.0 - 0.0) * 1.0 / 3.0);
}

TEST(Limits, ClosestMatchIsBoundedInTime) {
  // The issue: a 10 MB key took 30 s and 2.6 GB in the closest-match search. Keys are cut at
  // 64 KiB by the JSON reader; the search compares 64 characters and stays fast even for a
  // base with many long keys.
  const std::string key(65536, 'x');
  std::vector<std::string> candidates(20000, std::string(1000, 'y'));
  candidates.push_back("xx");
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(closest(key, candidates), std::string(1000, 'y'));  // the first 10000 scanned
  EXPECT_EQ(closest("prameters", {"parameters", "path"}), "parameters");
  // 2 s in an optimised build (the unbounded search took 30 s); scaled for a sanitizer build.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(2 * SPINFIN_TEST_SLOWDOWN));
  EXPECT_LT(unknown_key_reason(key, {"a"}).size(), 200u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // Levenshtein's example
  EXPECT_EQ(edit_distance("rnage", "range"), 1u);     // a swapped pair is one edit
}

}  // namespace
}  // namespace spinfin::studies
