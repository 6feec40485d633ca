// Study validation: every bad study fails with the JSON pointer, the value and the reason.
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "studies/kinds/evaluator.hpp"
#include "studies/scenario/fin_layout.hpp"
#include "studies/spec/parameter_path.hpp"
#include "studies/spec/spec.hpp"
#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

json cone_grid() {
  return json::parse(R"({"kind": "cone", "base": {"gamma": 1.4},
    "parameters": [{"path": "mach", "values": [2, 4]}, {"path": "half_angle_deg", "range": {"from": 5, "to": 10, "count": 2}}]})");
}

std::string error_of(const json& doc, bool require_kind = true) {
  try {
    ParseOptions o;
    o.require_available_kind = require_kind;
    parse_study(doc, o);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "no error";
}

TEST(StudiesSpec, ValidStudyResolvesAndHashesStably) {
  const Study a = parse_study(cone_grid()), b = parse_study(cone_grid());
  EXPECT_EQ(a.hash, b.hash);
  json changed = cone_grid();
  changed["parameters"][0]["values"][1] = 5;
  EXPECT_NE(parse_study(changed).hash, a.hash);
  EXPECT_EQ(a.columns(), (std::vector<std::string>{"sample", "mach", "half_angle_deg", "shock_angle_deg",
                                                   "surface_pressure_ratio", "surface_mach", "surface_density_ratio",
                                                   "surface_temperature_ratio", "surface_cp", "status", "message"}));
}

TEST(StudiesSpec, UnknownKeysNameTheKeyAndTheClosestValidOne) {
  json d = cone_grid();
  d["paramters"] = json::array();
  EXPECT_THAT(error_of(d), HasSubstr("/paramters: unknown key 'paramters' (closest valid key: 'parameters'"));
  d = cone_grid();
  d["parameters"][1]["rnage"] = 1;
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/1/rnage: unknown key 'rnage' (closest valid key: 'range'"));
  d = cone_grid();
  d["design"] = {{"type", "grid"}, {"seeed", 3}};
  EXPECT_THAT(error_of(d), HasSubstr("/design/seeed: unknown key 'seeed' (closest valid key: 'seed'"));
}

TEST(StudiesSpec, EmptyRangesAndListsAreRejected) {
  json d = cone_grid();
  d["parameters"][0]["values"] = json::array();
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/0/values: empty list"));
  d = cone_grid();
  d["parameters"][1]["range"] = {{"from", 10}, {"to", 5}, {"step", 1}};
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/1/range: empty range (value: "));
  d = cone_grid();
  d["parameters"][1]["range"]["count"] = 0;
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/1/range: empty range"));
  d = cone_grid();
  d["parameters"] = json::array();
  EXPECT_THAT(error_of(d), HasSubstr("/parameters: empty list"));
}

TEST(StudiesSpec, WrongTypesNameThePointerAndTheValue) {
  json d = cone_grid();
  d["parameters"][0]["values"][1] = "fast";
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/0/values/1: wrong type: expected a number, got a string (value: \"fast\")"));
  d = cone_grid();
  d["kind"] = 3;
  EXPECT_THAT(error_of(d), HasSubstr("/kind: must be a string (value: 3)"));
  d = cone_grid();
  d["design"] = {{"type", "monte_carlo"}, {"samples", -5}};
  EXPECT_THAT(error_of(d), HasSubstr("/design/samples: must be a non-negative integer"));
  d = cone_grid();
  d["base"]["gamma"] = "air";
  EXPECT_THAT(error_of(d), HasSubstr("/base/gamma: must be a number"));
}

TEST(StudiesSpec, BadPathsAreRejected) {
  json d = cone_grid();
  d["parameters"][0]["path"] = "mahc";
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/0/path: 'mahc' is not an input of kind 'cone' (closest: 'mach')"));
  d = cone_grid();
  d["parameters"][0]["path"] = "mach..x";
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/0/path: bad parameter path 'mach..x': empty key"));
  // Kind-independent path checks against the base document (as for the vehicle kinds).
  json v = json::parse(R"({"kind": "fins", "base": {"vehicle": {"bluntness": 0.1, "fins": [{"cant_deg": 1}, {"cant_deg": 1}]}},
    "parameters": [{"path": "vehicle.fins[2].cant_deg", "values": [1]}]})");
  EXPECT_THAT(error_of(v, false), HasSubstr("/parameters/0/path: index 2 is out of range: 'vehicle.fins' has 2 elements"));
  v["parameters"][0]["path"] = "vehicle.bluntnes";
  EXPECT_THAT(error_of(v, false), HasSubstr("key 'bluntnes' does not exist in 'vehicle' (closest existing key: 'bluntness')"));
  v["parameters"][0]["path"] = "vehicle.fins[*].cant_deg";
  EXPECT_EQ(error_of(v, false), "no error");
  v["parameters"][0]["values"] = {"steep"};  // the base holds numbers there
  EXPECT_THAT(error_of(v, false), HasSubstr("/parameters/0/values/0: wrong type: expected a number, got a string"));
}

TEST(StudiesSpec, KindsAreCheckedBeforeAnythingElse) {
  json d = cone_grid();
  d["kind"] = "conee";
  EXPECT_THAT(error_of(d), HasSubstr("/kind: unknown evaluation kind 'conee' (closest: 'cone')"));
  // The physics kinds are available in this build (they once were registered placeholders).
  for (const char* k : {"crossflow", "fins", "trajectory", "cone", "shock"}) {
    const auto info = find_kind(k);
    ASSERT_TRUE(info.has_value()) << k;
    EXPECT_TRUE(static_cast<bool>(info->factory)) << k;
  }
  d["kind"] = "fins";  // a document kind: the path 'mach' must exist in the base
  EXPECT_THAT(error_of(d), HasSubstr("does not exist in the base document"));
}

TEST(StudiesSpec, DesignRulesAreEnforced) {
  json d = cone_grid();
  d["design"] = {{"type", "zip"}};
  d["parameters"][1]["range"]["count"] = 3;
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/1/values: a zip design needs equal lengths"));
  d = cone_grid();
  d["design"] = {{"type", "latin_hypercub"}};
  EXPECT_THAT(error_of(d), HasSubstr("/design/type: unknown design type 'latin_hypercub' (closest: 'latin_hypercube'"));
  d = cone_grid();
  d["design"] = {{"type", "monte_carlo"}, {"samples", 10}};
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/0/values: 'values' is not used by a monte_carlo design"));
  d = cone_grid();
  d["parameters"][0] = {{"path", "mach"}, {"distribution", {{"type", "uniform"}, {"min", 3}, {"max", 3}}}};
  d["parameters"][1] = {{"path", "half_angle_deg"}, {"distribution", {{"type", "normal"}, {"mean", 3}, {"std", 1}}}};
  d["design"] = {{"type", "monte_carlo"}, {"samples", 10}};
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/0/distribution: empty range: min must be below max"));
  d = cone_grid();
  d["outputs"] = {"shock_angle_deg", "surface_machh"};
  EXPECT_THAT(error_of(d), HasSubstr("/outputs/1: kind 'cone' has no output 'surface_machh' (closest: 'surface_mach')"));
  d = cone_grid();
  d["parameters"].erase(1);
  EXPECT_THAT(error_of(d), HasSubstr("needs input 'half_angle_deg'"));
}

TEST(StudiesSpec, BadChoicesNameThePointer) {
  const auto mc = [](const char* distribution) {
    return json::parse(std::string(R"({"kind": "cone", "base": {"half_angle_deg": 10},
      "parameters": [{"path": "mach", "distribution": )") + distribution + R"(}],
      "design": {"type": "monte_carlo", "samples": 4}})");
  };
  EXPECT_THAT(error_of(mc(R"({"type": "choice", "values": []})")), HasSubstr("/parameters/0/distribution/values: empty list"));
  EXPECT_THAT(error_of(mc(R"({"type": "choice", "values": [2, 3], "weights": [1]})")),
              HasSubstr("/parameters/0/distribution/weights: must be an array of 2 numbers"));
  EXPECT_THAT(error_of(mc(R"({"type": "choice", "values": [2, 3], "weights": [1, -1]})")),
              HasSubstr("/parameters/0/distribution/weights/1: a weight must be finite and >= 0"));
  EXPECT_THAT(error_of(mc(R"({"type": "choice", "values": [2, 3], "weights": [0, 0]})")),
              HasSubstr("the weights must not all be 0"));
  EXPECT_THAT(error_of(mc(R"({"type": "choice", "values": [2, "fast"]})")),
              HasSubstr("/parameters/0/distribution/values/1: wrong type: expected a number, got a string"));
  EXPECT_THAT(error_of(mc(R"({"type": "choise", "values": [2]})")), HasSubstr("closest: 'choice'"));
}

TEST(StudiesSpec, ValuesOutsideAnInputsDomainAreRejected) {
  // The cone kind's declared domains: Mach in [1 + 1e-8, 100], half-angle in (0, 90) deg, gamma in [1.01, 5/3].
  json d = cone_grid();
  d["parameters"][0]["values"] = {2, 0.5};
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/0/values/1: with mach = 0.5: /base/mach: value 0.5 is outside [1.00000001, 100]: supersonic free stream"));
  d = cone_grid();
  d["base"]["gamma"] = 1.9;
  EXPECT_THAT(error_of(d), HasSubstr("/base/gamma: value 1.9 is outside [1.01, 1.6666666666666667]"));
  d = cone_grid();
  d["parameters"][1]["range"] = {{"from", 0}, {"to", 10}, {"count", 3}};
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/1/range: with half_angle_deg = 0"));
  d = json::parse(R"({"kind": "cone", "base": {"half_angle_deg": 10}, "design": {"type": "monte_carlo", "samples": 3},
    "parameters": [{"path": "mach", "distribution": {"type": "uniform", "min": 0.8, "max": 3}}]})");
  EXPECT_THAT(error_of(d), HasSubstr("/parameters/0/distribution/min: with mach = 0.8"));
}

TEST(StudiesSpec, MalformedJsonNamesLineAndColumn) {
  test::TempDir dir("spec-malformed");
  test::write_text(dir.path() / "bad.json", "{\n  \"kind\": \"cone\",\n  \"parameters\": [,]\n}\n");
  try {
    load_study(dir.path() / "bad.json");
    FAIL() << "no error";
  } catch (const SpecError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("malformed JSON"));
    EXPECT_THAT(std::string(e.what()), HasSubstr("line 3"));
  }
}

TEST(StudiesSpec, BaseFilesAreInlined) {
  test::TempDir dir("spec-base");
  test::write_text(dir.path() / "gas.json", R"({"gamma": 1.3})");
  test::write_text(dir.path() / "study.json", R"({"kind": "cone", "base": "gas.json",
    "parameters": [{"path": "mach", "values": [3]}, {"path": "half_angle_deg", "values": [10]}]})");
  EXPECT_EQ(load_study(dir.path() / "study.json").base, json({{"gamma", 1.3}}));
  test::write_text(dir.path() / "fin.json", R"({"cant_deg": 2, "roll_deg": 0})");
  const json v = json::parse(R"({"kind": "fins", "base": {"vehicle": {"fins": [{"$file": "fin.json"}]}},
    "parameters": [{"path": "vehicle.fin_count", "values": [2, 4]}]})");
  ParseOptions o;
  o.base_dir = dir.path();
  o.require_available_kind = false;
  const Study s = parse_study(v, o);
  EXPECT_EQ(s.base["vehicle"]["fins"][0]["cant_deg"], 2);
}

TEST(StudiesSpec, FinCountRegeneratesAnEvenlySpacedFinSet) {
  const json v = json::parse(R"({"kind": "fins",
    "base": {"vehicle": {"fins": [{"cant_deg": 2, "roll_deg": 10}]}},
    "parameters": [{"path": "vehicle.fin_count", "values": [3]}, {"path": "vehicle.fins[*].cant_deg", "values": [5]}]})");
  ParseOptions o;
  o.require_available_kind = false;
  const Study s = parse_study(v, o);
  const json doc = resolve_sample(s, {3, 5});
  ASSERT_EQ(doc["vehicle"]["fins"].size(), 3u);
  EXPECT_EQ(doc["vehicle"]["fins"][1]["roll_deg"].get<double>(), 130.0);  // 10 + 360/3
  EXPECT_EQ(doc["vehicle"]["fins"][2]["cant_deg"], 5);
  const auto x = named_fin_layout("x");
  ASSERT_TRUE(x.has_value());
  EXPECT_EQ(x->count, 4);
  EXPECT_EQ(x->first_roll_deg, 45.0);
}

TEST(StudiesSpec, ReadyStudiesParseWithTheKindIndependentRules) {
  // Every ready study parses with the kind-independent rules and with its kind's own checks
  // (vehicle documents, scenarios): all their kinds are available.
  const std::filesystem::path dir = test::source_path("configs/studies");
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_study(e.path(), /*require_available_kind=*/false));
    ++checked;
  }
  EXPECT_GE(checked, 4);
  for (const char* f : {"default.json", "cant-bluntness.json", "lock-in-map.json", "dispersion.json", "lock-in-probability.json"})
    EXPECT_NO_THROW(load_study(dir / f)) << f;
}

TEST(StudiesSpec, ParameterPathSyntax) {
  const auto p = ParameterPath::parse("vehicle.fins[12].cant_deg");
  ASSERT_EQ(p.steps.size(), 4u);
  EXPECT_EQ(p.steps[2].index, 12u);
  EXPECT_THROW(ParameterPath::parse("fins[x]"), std::invalid_argument);
  EXPECT_THROW(ParameterPath::parse("[0]"), std::invalid_argument);
  EXPECT_THROW(ParameterPath::parse("a."), std::invalid_argument);
}

}  // namespace
}  // namespace spinfin::studies
