// Nested designs: (outer, inner) order, the same inner draws for every outer point (common
// random numbers), inner streams apart from outer ones, the study's columns and the documents of
// one outer point over the frozen inner set (the optimizer's entry point).
#include <set>

#include <gtest/gtest.h>

#include "studies/design/design.hpp"
#include "studies/spec/spec.hpp"
#include "tests/studies/study_test_support.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;

// Outer: a grid over Mach (3 values); inner: a Monte Carlo of the half-angle (5 draws, seed 7).
json nested_doc(std::uint64_t outer_seed = 7) {
  return {{"kind", "cone"},
          {"base", {{"mach", 5.0}, {"half_angle_deg", 10.0}}},
          {"parameters", {{{"path", "mach"}, {"values", {2, 4, 6}}}}},
          {"design", {{"type", "grid"},
                      {"inner", {{"type", "monte_carlo"}, {"samples", 5}, {"seed", outer_seed},
                                 {"parameters", {{{"path", "half_angle_deg"},
                                                  {"distribution", {{"type", "uniform"}, {"min", 5}, {"max", 15}}}}}}}}}}};
}

TEST(StudiesNestedDesign, RowsAreOuterMajorWithTheSameInnerDrawsForEveryOuterPoint) {
  const Study s = parse_study(nested_doc());
  const Design d(s);
  ASSERT_TRUE(d.nested());
  EXPECT_EQ(d.size(), 15u);
  EXPECT_EQ(d.outer_size(), 3u);
  EXPECT_EQ(d.inner_size(), 5u);
  EXPECT_EQ(d.split(7), (std::pair<std::uint64_t, std::uint64_t>{1, 2}));
  std::set<double> draws;
  for (std::uint64_t o = 0; o < 3; ++o)
    for (std::uint64_t j = 0; j < 5; ++j) {
      const auto v = d.sample(o * 5 + j);
      ASSERT_EQ(v.size(), 2u);
      EXPECT_EQ(v[0].get<double>(), std::vector<double>({2, 4, 6})[o]);
      EXPECT_EQ(v[1], d.sample(j)[1]) << "inner draw " << j << " differs at outer point " << o;  // CRN
      EXPECT_EQ(d.stream_seed_of(o * 5 + j), d.stream_seed_of(j));
      draws.insert(v[1].get<double>());
    }
  EXPECT_EQ(draws.size(), 5u);  // five distinct draws, repeated per outer point
  EXPECT_EQ(s.columns(), (std::vector<std::string>{"sample", "outer_sample", "inner_sample", "mach", "half_angle_deg",
                                                   "shock_angle_deg", "surface_pressure_ratio", "surface_mach",
                                                   "surface_density_ratio", "surface_temperature_ratio", "surface_cp",
                                                   "status", "message"}));
}

TEST(StudiesNestedDesign, InnerDrawsAreNotTheOuterDesignsOfTheSameSeed) {
  // A Monte Carlo outer design and an inner set with the same seed and distribution must not
  // draw the same values (the inner streams have their own domain).
  json doc = nested_doc();
  doc["parameters"] = {{{"path", "mach"}, {"distribution", {{"type", "uniform"}, {"min", 5}, {"max", 15}}}}};
  doc["design"]["type"] = "monte_carlo";
  doc["design"]["samples"] = 5;
  doc["design"]["seed"] = 7;
  const Design d(parse_study(doc));
  for (std::uint64_t j = 0; j < 5; ++j) EXPECT_NE(d.sample(j * 5 + j)[0], d.sample(j * 5 + j)[1]) << j;
  // The outer draws are those of the same study without the inner set (adding one changes none).
  json flat = doc;
  flat["design"].erase("inner");
  const Design f(parse_study(flat));
  for (std::uint64_t o = 0; o < 5; ++o) EXPECT_EQ(d.sample(o * 5)[0], f.sample(o)[0]);
}

TEST(StudiesNestedDesign, InnerDocumentsApplyTheFrozenSetToAnyOuterDocument) {
  const Study s = parse_study(nested_doc());
  const Design d(s);
  const json candidate = {{"mach", 9.5}, {"half_angle_deg", 10.0}};  // not an outer grid point
  const std::vector<json> docs = inner_documents(s, candidate);
  ASSERT_EQ(docs.size(), 5u);
  for (std::uint64_t j = 0; j < 5; ++j) {
    EXPECT_EQ(docs[j]["mach"], 9.5);
    EXPECT_EQ(docs[j]["half_angle_deg"], d.sample(j)[1]);
    EXPECT_EQ(docs[j], resolve_sample(s, {9.5, d.sample(j)[1]}));
  }
  json flat = nested_doc();
  flat["design"].erase("inner");
  EXPECT_THROW(inner_documents(parse_study(flat), candidate), std::invalid_argument);
}

TEST(StudiesNestedDesign, BadInnerDesignsNameTheirPointer) {
  const auto error = [](const json& doc) {
    try {
      parse_study(doc);
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  json d = nested_doc();
  d["design"]["inner"].erase("parameters");
  EXPECT_NE(error(d).find("/design/inner"), std::string::npos) << error(d);
  d = nested_doc();
  d["design"]["inner"]["inner"] = json::object();
  EXPECT_NE(error(d).find("/design/inner/inner"), std::string::npos) << error(d);
  d = nested_doc();
  d["design"]["inner"]["samplez"] = 3;
  EXPECT_NE(error(d).find("/design/inner/samplez: unknown key 'samplez'"), std::string::npos) << error(d);
  d = nested_doc();
  d["design"]["inner"]["parameters"][0]["path"] = "mach";  // the outer path again
  EXPECT_NE(error(d).find("/design/inner/parameters/0"), std::string::npos) << error(d);
  d = nested_doc();
  d["design"]["inner"]["parameters"][0]["distribution"]["max"] = 95;  // the kind's domain, checked per value
  EXPECT_NE(error(d).find("/design/inner/parameters/0/distribution/max"), std::string::npos) << error(d);
  d = nested_doc();
  d["design"]["inner"]["quantiles"] = {0.5, 1.5};
  EXPECT_NE(error(d).find("/design/inner/quantiles/1"), std::string::npos) << error(d);
  d = nested_doc();
  d["design"]["inner"]["worst"] = {{"output", "shock_angle"}};
  EXPECT_NE(error(d).find("closest: 'shock_angle_deg'"), std::string::npos) << error(d);
  d = nested_doc();
  d["design"]["inner"]["worst"] = {{"output", "shock_angle_deg"}, {"sense", "lowest"}};
  EXPECT_NE(error(d).find("/design/inner/worst/sense"), std::string::npos) << error(d);
  d = nested_doc();
  d["design"]["inner"]["samples"] = 2000000;
  d["design"]["inner"]["type"] = "monte_carlo";
  d["parameters"] = {{{"path", "mach"}, {"range", {{"from", 2}, {"to", 3}, {"count", 1000}}}},
                     {{"path", "gamma"}, {"range", {{"from", 1.1}, {"to", 1.6}, {"count", 1000}}}}};
  EXPECT_NE(error(d).find("/design: "), std::string::npos) << error(d);  // 1e6 x 2e6 samples > 1e12
}

TEST(StudiesNestedDesign, ResolvedFormRecordsTheInnerSetAndItsSummary) {
  json doc = nested_doc();
  doc["design"]["inner"]["worst"] = {{"output", "surface_cp"}, {"sense", "min"}};
  const Study s = parse_study(doc);
  const json& in = s.resolved["design"]["inner"];
  EXPECT_EQ(in["type"], "monte_carlo");
  EXPECT_EQ(in["samples"], 5);
  EXPECT_EQ(in["seed"], 7);
  EXPECT_EQ(in["parameters"][0]["path"], "half_angle_deg");
  EXPECT_EQ(in["quantiles"], json({0.05, 0.5, 0.95}));
  EXPECT_EQ(in["worst"], json({{"output", "surface_cp"}, {"sense", "min"}}));
  // The resolved form parses back to itself (study.json is enough to rebuild the study).
  const Study again = parse_study(s.resolved);
  EXPECT_EQ(again.hash, s.hash);
  // The inner seed is part of the study: another seed is another study.
  EXPECT_NE(parse_study(nested_doc(8)).hash, parse_study(nested_doc(7)).hash);
}

}  // namespace
}  // namespace spinfin::studies
