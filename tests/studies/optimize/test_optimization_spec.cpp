// Optimization files: every bad file fails with the optimization file's JSON pointer, the value
// and the reason; a good one resolves (defaults filled, "worst" resolved by its sense) and
// hashes stably.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "studies/optimize/optimization_spec.hpp"
#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

json rosenbrock_file() {
  test::enable_test_evaluators();
  return json::parse(R"({"name": "r", "kind": "rosenbrock", "base": {"x": 0, "y": 0},
    "variables": [{"path": "x", "min": -2, "max": 2, "initial": -1.2}, {"path": "y", "min": -2, "max": 2}],
    "objective": {"minimize": "rosenbrock"},
    "constraints": [{"output": "disk", "max": 1}, {"output": "line", "min": -1}]})");
}

// The paper's blunt two-fin vehicle in the fins kind: its vehicle fields are checked by the kind.
json fins_file() {
  json vehicle = json::parse(test::slurp(test::source_path("configs/vehicles/paper-blunt-two-fin.json")));
  return json{{"kind", "fins"}, {"base", {{"mach", 8}, {"alpha_deg", 6}, {"vehicle", vehicle}}},
              {"variables", json::array({{{"path", "vehicle.fins[*].area_fraction"}, {"min", 0.002}, {"max", 0.03}}})},
              {"objective", {{"maximize", "cl_cant"}}}};
}

std::string error_of(const json& doc) {
  try {
    parse_optimization(doc);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "no error";
}

TEST(OptimizationSpec, ResolvesDefaultsAndHashesStably) {
  const OptimizationSpec a = parse_optimization(rosenbrock_file());
  EXPECT_EQ(a.hash, parse_optimization(rosenbrock_file()).hash);
  ASSERT_EQ(a.settings.variables.size(), 2u);
  EXPECT_EQ(a.settings.variables[0].name, "x");
  EXPECT_EQ(a.settings.variables[0].initial, -1.2);
  EXPECT_EQ(a.settings.variables[1].initial, 0.0);  // the base's value, inside the bounds
  EXPECT_EQ(a.settings.algorithm.name, Algorithm::LN_COBYLA);
  EXPECT_EQ(a.settings.stop.max_evaluations, 200u);
  ASSERT_EQ(a.terms.size(), 3u);
  EXPECT_EQ(a.terms[1].column, "disk");  // no sample set: one value per candidate, no aggregate
  EXPECT_EQ(a.settings.constraints[0].scale, 1.0);  // |bound|
  EXPECT_EQ(a.resolved["objective"]["sense"], "minimize");
  EXPECT_EQ(a.resolved["stop"]["x_tolerance"], 1e-4);
  json changed = rosenbrock_file();
  changed["variables"][0]["max"] = 3;
  EXPECT_NE(parse_optimization(changed).hash, a.hash);
  // The initial value defaults to the middle when the base's value is outside the bounds.
  changed["base"]["x"] = 5;
  changed["variables"][0].erase("initial");
  EXPECT_EQ(parse_optimization(changed).settings.variables[0].initial, 0.5);
}

TEST(OptimizationSpec, WorstIsTheBadEndOfEachUse) {
  json d = rosenbrock_file();
  d["samples"] = json::parse(R"({"parameters": [{"path": "shift", "values": [0, 0.1]}]})");
  d["objective"] = {{"maximize", "rosenbrock"}};  // worst: the smallest over the samples
  d["constraints"] = json::parse(R"([{"output": "disk", "max": 1}, {"output": "line", "min": -1},
                                     {"output": "disk", "max": 2, "aggregate": "quantile", "quantile": 0.9},
                                     {"output": "line", "max": 5, "aggregate": "mean"}])");
  const OptimizationSpec s = parse_optimization(d);
  std::vector<std::string> columns;
  for (const auto& t : s.terms) columns.push_back(t.column);
  EXPECT_EQ(columns, (std::vector<std::string>{"min_rosenbrock", "max_disk", "min_line", "q90_disk", "mean_line"}));
  EXPECT_EQ(s.sample_count(), 2u);
}

TEST(OptimizationSpec, BadFilesNameTheirJsonPointer) {
  json d = rosenbrock_file();
  d["variabels"] = 1;
  EXPECT_THAT(error_of(d), HasSubstr("/variabels: unknown key 'variabels' (closest valid key: 'variables'"));
  d = rosenbrock_file();
  d["variables"][0]["path"] = "xx";
  EXPECT_THAT(error_of(d), HasSubstr("/variables/0/path: "));
  d = rosenbrock_file();
  d["variables"][1]["min"] = 3;
  EXPECT_THAT(error_of(d), HasSubstr("/variables/1: 'min' must be below 'max'"));
  d = rosenbrock_file();
  d["variables"][0]["initial"] = 7;
  EXPECT_THAT(error_of(d), HasSubstr("/variables/0/initial: outside [min, max] (value: 7)"));
  d = rosenbrock_file();
  d["variables"][0]["nmae"] = "a";
  EXPECT_THAT(error_of(d), HasSubstr("/variables/0/nmae: unknown key 'nmae' (closest valid key: 'name'"));
  d = rosenbrock_file();
  d["variables"][1]["name"] = "x";
  EXPECT_THAT(error_of(d), HasSubstr("/variables/1: column name 'x' is already used"));
  d = rosenbrock_file();
  d["objective"] = {{"minimize", "rosenbrok"}};
  EXPECT_THAT(error_of(d), HasSubstr("/objective/minimize: kind 'rosenbrock' has no output 'rosenbrok' (closest: 'rosenbrock'"));
  d = rosenbrock_file();
  d["objective"] = {{"minimize", "rosenbrock"}, {"maximize", "disk"}};
  EXPECT_THAT(error_of(d), HasSubstr("/objective: give exactly one of 'minimize' and 'maximize'"));
  d = rosenbrock_file();
  d["objective"]["aggregate"] = "wrost";
  EXPECT_THAT(error_of(d), HasSubstr("/objective/aggregate: unknown aggregate 'wrost' (closest: 'worst'"));
  d = rosenbrock_file();
  d["constraints"][0]["min"] = 0;
  EXPECT_THAT(error_of(d), HasSubstr("/constraints/0: give exactly one of 'min' (output >= min) and 'max'"));
  d = rosenbrock_file();
  d["constraints"][1]["scale"] = 0;
  EXPECT_THAT(error_of(d), HasSubstr("/constraints/1/scale: must be positive (value: 0)"));
  d = rosenbrock_file();
  d["constraints"][1]["quantile"] = 0.5;
  EXPECT_THAT(error_of(d), HasSubstr("/constraints/1/quantile: 'quantile' goes with \"aggregate\": \"quantile\" only"));
  d = rosenbrock_file();
  d["algorithm"] = "LN_COBYLLA";
  EXPECT_THAT(error_of(d), HasSubstr("/algorithm: unknown algorithm 'LN_COBYLLA' (closest: 'LN_COBYLA'"));
  d = rosenbrock_file();
  d["algorithm"] = "LN_BOBYQA";
  EXPECT_THAT(error_of(d), HasSubstr("/algorithm: LN_BOBYQA handles bounds only, and this optimization has constraints: "
                                     "use LN_COBYLA, GN_ISRES, or {\"name\": \"LN_AUGLAG\", \"local\": \"LN_BOBYQA\"}"));
  d = rosenbrock_file();
  d["algorithm"] = {{"name", "LN_COBYLA"}, {"population", 10}};
  EXPECT_THAT(error_of(d), HasSubstr("/algorithm/population: a population goes with GN_ISRES only"));
  d = rosenbrock_file();
  d["algorithm"] = {{"name", "LN_AUGLAG"}, {"local", "GN_ISRES"}};
  EXPECT_THAT(error_of(d), HasSubstr("/algorithm/local: LN_AUGLAG's local algorithm is one of"));
  d = rosenbrock_file();
  d["algorithm"] = {{"name", "LN_COBYLA"}, {"initial_step", 2}};
  EXPECT_THAT(error_of(d), HasSubstr("/algorithm/initial_step: must lie in (0, 1]"));
  d = rosenbrock_file();
  d["algorithm"] = "grid";
  EXPECT_THAT(error_of(d), HasSubstr("/algorithm: a grid needs 'points'"));
  d["algorithm"] = {{"name", "grid"}, {"points", 5}};
  d["multistart"] = {{"starts", 2}};
  EXPECT_THAT(error_of(d), HasSubstr("/multistart/starts: a grid has no starts"));
  d.erase("multistart");
  EXPECT_EQ(parse_optimization(d).settings.stop.max_evaluations, 25u);  // 5^2 lattice points
  d["algorithm"]["points"] = 10000;
  EXPECT_THAT(error_of(d), HasSubstr("/algorithm/points: 100000000 evaluations"));
  d = rosenbrock_file();
  d["stop"] = {{"max_evaluations", 0}, {"x_tolerance", 0}};
  EXPECT_THAT(error_of(d), HasSubstr("/stop: no stopping rule"));
  d = rosenbrock_file();
  d["algorithm"] = "GN_ISRES";
  d["stop"] = {{"max_evaluations", 0}, {"x_tolerance", 1e-3}};
  EXPECT_THAT(error_of(d), HasSubstr("/stop: GN_ISRES stops on max_evaluations or max_time_s only"));
  d = rosenbrock_file();
  d["multistart"] = {{"starts", 100}, {"seed", 1}};
  d["stop"] = {{"max_evaluations", 1000000}};
  EXPECT_THAT(error_of(d), HasSubstr("/stop/max_evaluations: 100000000 evaluations (about 25.6 GB), more than the 10000000 allowed"));
  d = rosenbrock_file();
  d["multistart"] = {{"starts", 0}};
  EXPECT_THAT(error_of(d), HasSubstr("/multistart/starts: must be at least 1"));
  d = rosenbrock_file();
  d["kind"] = "rosenbrok";
  EXPECT_THAT(error_of(d), HasSubstr("/kind: unknown evaluation kind 'rosenbrok' (closest: 'rosenbrock')"));
  d = rosenbrock_file();
  d.erase("base");
  EXPECT_THAT(error_of(d), HasSubstr("/: missing required key 'base'"));
}

TEST(OptimizationSpec, SampleSetErrorsAreUnderSamples) {
  json d = rosenbrock_file();
  d["samples"] = json::parse(R"({"parameters": [{"path": "shift", "distribution": {"type": "unifrom", "min": 0, "max": 1}}],
                                 "design": {"type": "monte_carlo", "samples": 4}})");
  EXPECT_THAT(error_of(d), HasSubstr("/samples/parameters/0/distribution/type: "));
  d["samples"]["parameters"][0]["distribution"]["type"] = "uniform";
  d["samples"]["design"]["samples"] = 0;
  EXPECT_THAT(error_of(d), HasSubstr("/samples/design/samples: must be at least 1"));
  d["samples"]["design"]["samples"] = 4;
  d["samples"]["parameters"][0]["path"] = "x";
  EXPECT_THAT(error_of(d), HasSubstr("/samples/parameters/0/path: 'x' is also a design variable"));
  d["samples"]["parameters"][0]["path"] = "shift";
  d["samples"]["fresh_design"] = {{"type", "monte_carlo"}, {"samples", 8}, {"seed", 1}};
  EXPECT_THAT(error_of(d), HasSubstr("/samples/fresh_design/seed: the fresh set needs a seed other than the optimized set's (1)"));
  d["samples"]["fresh_design"]["samplse"] = 3;
  EXPECT_THAT(error_of(d), HasSubstr("/samples/fresh_design/samplse: unknown key"));
  d["samples"].erase("fresh_design");
  d["samples"]["desgin"] = 1;
  EXPECT_THAT(error_of(d), HasSubstr("/samples/desgin: unknown key 'desgin' (closest valid key: 'design'"));
}

// The kind checks every bound and initial value of a variable, and every case value, before
// anything runs (as it checks a study's parameter values).
TEST(OptimizationSpec, TheKindChecksBoundsAndCases) {
  json d = fins_file();
  d["variables"].push_back({{"path", "vehicle.bluntness"}, {"min", 0.1}, {"max", 1.5}});
  EXPECT_THAT(error_of(d), HasSubstr("/variables/1/max: with vehicle.bluntness = 1.5: "));
  d = fins_file();
  d["cases"] = json::parse(R"({"path": "vehicle.fin_layout", "values": ["two", "fuor"]})");
  EXPECT_THAT(error_of(d), HasSubstr("/cases/values/1: "));
  d = fins_file();
  d["variables"][0]["path"] = "vehicle.fin_count";
  EXPECT_THAT(error_of(d), HasSubstr("/variables/0/path: a fin count or layout is not a continuous variable"));
  d = fins_file();
  d["cases"] = json::parse(R"({"path": "vehicle.fin_layout", "values": ["two", "four"]})");
  const OptimizationSpec s = parse_optimization(d);
  EXPECT_EQ(s.case_column(), "fin_layout");
  EXPECT_EQ(s.settings.cases, 2u);
  // A candidate: the layout first (four fins), then the area on every fin.
  const json c = candidate_document(s, 1, {0.02});
  ASSERT_EQ(c["vehicle"]["fins"].size(), 4u);
  for (const auto& f : c["vehicle"]["fins"]) EXPECT_EQ(f["area_fraction"], 0.02);
}

TEST(OptimizationSpec, DesignOutputsNeedAVehicle) {
  json d = rosenbrock_file();
  d["objective"] = {{"minimize", "fin_area_m2"}};
  EXPECT_THAT(error_of(d), HasSubstr("/objective/minimize: fin_area_m2 needs a vehicle description with fins at /base/vehicle"));
  d = fins_file();
  d["objective"] = {{"minimize", "fin_area_m2"}};
  const OptimizationSpec s = parse_optimization(d);
  EXPECT_EQ(s.terms[0].design, DesignOutput::fin_area_m2);
}

}  // namespace
}  // namespace spinfin::studies
