// Inputs that would change nothing or lie outside what the models cover are refused before
// anything runs (exit 2, one line naming the JSON key, the value and the reason), a file of the
// wrong kind is named with the command that takes it, and no shipped configuration is refused
// (issue 27 items 4 and 5).
#include <filesystem>
#include <functional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "studies/optimize/optimization_spec.hpp"
#include "studies/scenario/flight_scenario.hpp"
#include "studies/scenario/unusual_inputs.hpp"
#include "studies/scenario/vehicle_json.hpp"
#include "studies/spec/spec.hpp"
#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

json read(const std::string& relative) { return json::parse(slurp(source_path(relative))); }

// A scenario of configs/scenarios written beside its vehicle file's folder layout (the vehicle
// named by absolute path), changed by `edit`, then `spinfin fly`: exit code and stderr.
CliResult fly_edited(const TempDir& dir, const std::string& scenario, const std::function<void(json&)>& edit) {
  json s = read("configs/scenarios/" + scenario);
  if (s["vehicle"].is_string()) s["vehicle"] = source_path("configs/scenarios/" + s["vehicle"].get<std::string>());
  edit(s);
  write_text(dir.path() / "s.json", s.dump());
  return run_cli("fly " + (dir / "s.json") + " --out " + (dir / "out"));
}

void expect_refused(const CliResult& r, const std::vector<std::string>& parts) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("spinfin: error: ", 0), 0u) << r.err;
  for (const std::string& p : parts) EXPECT_THAT(r.err, HasSubstr(p));
}

// RVRTV's fins with none movable (the vehicle's four fins, "movable": false).
json fixed_fins() {
  json fins = read("configs/vehicles/rvrtv.json")["fins"];
  for (json& f : fins) f["movable"] = false;
  return fins;
}

TEST(CliRefusedInputs, ACantOnAVehicleWithoutMovableFinsIsRefused) {
  TempDir dir("refused-cant");
  // Without control: the fixed cant of the (absent) movable fins would change nothing.
  expect_refused(fly_edited(dir, "rvrtv-uncontrolled.json", [](json& s) {
                   s["vehicle_overrides"] = {{"fins", fixed_fins()}};
                   s["initial"]["cant_deg"] = 3.0;
                 }),
                 {"/initial/cant_deg: the vehicle has no movable fin", "(value: 3.0)"});
  // With control (RVRTV controlled: on): the controller would cant no fin.
  expect_refused(fly_edited(dir, "rvrtv-controlled.json", [](json& s) {
                   s["vehicle_overrides"] = {{"fins", fixed_fins()}};
                   s["initial"]["cant_deg"] = 0.0;
                 }),
                 {"/control", "no movable fin to cant", "\"enabled\": false"});
  // The same vehicle with its cant at 0 and no control flies.
  const CliResult ok = fly_edited(dir, "rvrtv-uncontrolled.json", [](json& s) {
    s["vehicle_overrides"] = {{"fins", fixed_fins()}};
    s["initial"]["cant_deg"] = 0.0;
    s["stop"]["max_time_s"] = 0.5;
  });
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
}

TEST(CliRefusedInputs, AnInitialCantBeyondTheCantLimitIsRefused) {
  TempDir dir("refused-limit");
  // rvrtv-uncontrolled: control.cant_limit_deg 5.
  expect_refused(fly_edited(dir, "rvrtv-uncontrolled.json", [](json& s) { s["initial"]["cant_deg"] = -8.0; }),
                 {"/initial/cant_deg: beyond /control/cant_limit_deg = 5.0", "(value: -8.0)"});
  const CliResult at = fly_edited(dir, "rvrtv-uncontrolled.json", [](json& s) {
    s["initial"]["cant_deg"] = 5.0;  // at the limit: flies
    s["stop"]["max_time_s"] = 0.5;
  });
  EXPECT_EQ(at.exit_code, 0) << at.err;
}

// The vehicle checks, through `spinfin fins --vehicle` (the vehicle file's own key paths) and
// through a scenario (the scenario's pointer).
TEST(CliRefusedInputs, FinsOutsideTheFinModelAreRefused) {
  TempDir dir("refused-fins");
  const auto fins_of = [&](const std::function<void(json&)>& edit) {
    json v = read("configs/vehicles/rvrtv.json");
    edit(v);
    write_text(dir.path() / "v.json", v.dump());
    return run_cli("fins --vehicle " + (dir / "v.json") + " --mach 3 --alpha 2");
  };
  expect_refused(fins_of([](json& v) { v["fins"][2]["cant_deg"] = 45.0; }),
                 {"fins[2].cant_deg: value 45 is outside the allowed range [-30, 30]"});
  expect_refused(fins_of([](json& v) { v["fins"][3]["roll_deg"] = -270.0; }),  // = +90, fins[2]
                 {"fins[3].roll_deg: value -270 is the roll position of fins[2]: two fins cannot share one"});
  expect_refused(fins_of([](json& v) { v["fins"][0]["area_fraction"] = 0.6; }),
                 {"fins[0].area_fraction: value 0.6 is outside the allowed range [0, 0.31831"});
  expect_refused(fins_of([](json& v) {
                   v["fins"][1].erase("area_fraction");
                   v["fins"][1].erase("roll_arm_calibers");
                   v["fins"][1]["root_chord_calibers"] = 0.3;
                   v["fins"][1]["span_calibers"] = 0.8;
                 }),
                 {"fins[1].span_calibers: value 0.8 is outside the allowed range [1e-06, 0.5]"});
  // The control cant of `spinfin fins` has the same range as a fin's own cant.
  expect_refused(run_cli("fins --vehicle " + source_path("configs/vehicles/rvrtv.json") + " --mach 3 --alpha 2 --cant 40"),
                 {"--cant", "40"});
  // In a scenario the key is the scenario's: the override that set it.
  expect_refused(fly_edited(dir, "rvrtv-uncontrolled.json", [](json& s) {
                   json fins = read("configs/vehicles/rvrtv.json")["fins"];
                   fins[3]["cant_deg"] = 45.0;
                   s["vehicle_overrides"] = {{"fins", fins}};
                 }),
                 {"/vehicle_overrides/fins/3/cant_deg: value 45 is outside the allowed range [-30, 30]"});
}

// Legal but unusual values are warned about, not refused: on stderr, in summary.json and in
// study.json, naming the key (and for a study the parameter value that gives it).
TEST(CliRefusedInputs, UnusualValuesAreWarnedAbout) {
  TempDir dir("unusual");
  const CliResult fly = fly_edited(dir, "rvrtv-uncontrolled.json", [](json& s) {
    s["vehicle_overrides"] = {{"trim_angle_deg", 5.0}};
    s["stop"]["max_time_s"] = 0.2;
  });
  ASSERT_EQ(fly.exit_code, 0) << fly.err;
  const std::string trim = "/vehicle/trim_angle_deg: value 5 is above 3: 3 times the paper's 1 deg nonrolling trim";
  EXPECT_THAT(fly.err, HasSubstr("spinfin fly: warning: " + trim + "\n"));
  const json summary = json::parse(slurp(dir.path() / "out" / "summary.json"));
  EXPECT_EQ(summary["warnings"], json::array({trim}));

  json base = read("configs/scenarios/rvrtv-uncontrolled.json");
  base["vehicle"] = source_path("configs/vehicles/rvrtv.json");
  base["stop"]["max_time_s"] = 0.2;
  base["control"]["cant_limit_deg"] = 15.0;
  const json study = {{"kind", "trajectory"}, {"base", base},
                      {"parameters", json::array({{{"path", "initial.cant_deg"}, {"values", {2, 12}}}})}};
  write_text(dir.path() / "study.json", study.dump());
  const CliResult run = run_cli("study " + (dir / "study.json") + " --out " + (dir / "st"));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string cant = "/parameters/0/values/1: with initial.cant_deg = 12: /base/initial/cant_deg: value 12 is above 10: "
                           "beyond the paper's largest fin cant, 10 deg";
  EXPECT_THAT(run.err, HasSubstr("spinfin study: warning: " + cant + "\n"));
  EXPECT_EQ(run.err.find("values/0"), std::string::npos) << "2 deg is usual";
  EXPECT_EQ(json::parse(slurp(dir.path() / "st" / "study.json"))["warnings"], json::array({cant}));
}

// RVRTV without roll control as a study or optimization base (the vehicle by absolute path).
json uncontrolled_base() {
  json base = read("configs/scenarios/rvrtv-uncontrolled.json");
  base["vehicle"] = source_path("configs/vehicles/rvrtv.json");
  base["stop"]["max_time_s"] = 0.2;
  return base;
}

json study_over(const json& base, const json& parameters) {
  return {{"kind", "trajectory"}, {"base", base}, {"parameters", parameters}};
}

// A parameter whose values all give the flight the same inputs (the resolved scenario, not the
// document) is refused naming it; one that changes what the flight reads is not, and neither is
// one whose effect another parameter switches on.
TEST(CliRefusedInputs, AParameterThatChangesNoInputIsRefused) {
  TempDir dir("dead-parameter");
  const json base = uncontrolled_base();  // "control": {"enabled": false}
  const auto study_cli = [&](const json& study) {
    write_text(dir.path() / "study.json", study.dump());
    return run_cli("study " + (dir / "study.json") + " --out " + (dir / "out"));
  };
  expect_refused(study_cli(study_over(base, json::array({{{"path", "control.gain_s"}, {"values", {0.1, 0.5}}}}))),
                 {"/parameters/0: control.gain_s changes no input of the evaluation: its values 0.1 and 0.5 give "
                  "kind 'trajectory' the same inputs, so every row would repeat"});
  expect_refused(study_cli(study_over(base, json::array({{{"path", "initial.spin_hz"}, {"values", {2.0, 2.5}}},
                                                         {{"path", "description"}, {"values", {"a", "b"}}}}))),
                 {"/parameters/1: description changes no input of the evaluation"});
  EXPECT_FALSE(fs::exists(dir.path() / "out"));

  // Read by the flight: the cant limit spans the tables' cant grid even with the control off;
  // the gain counts where another parameter turns the control on.
  EXPECT_NO_THROW(studies::parse_study(study_over(base, json::array({{{"path", "control.cant_limit_deg"}, {"values", {5, 8}}}}))));
  EXPECT_NO_THROW(studies::parse_study(study_over(base, json::array({{{"path", "control.gain_s"}, {"values", {0.1, 0.5}}},
                                                                      {{"path", "control.enabled"}, {"values", {true, false}}}}))));
  json on = base;
  on["control"]["enabled"] = true;
  on["vehicle_overrides"] = json::object();
  EXPECT_NO_THROW(studies::parse_study(study_over(on, json::array({{{"path", "control.gain_s"}, {"values", {0.1, 0.5}}}}))));

  // A design variable likewise, under the optimization file's own pointer.
  const json opt = {{"kind", "trajectory"}, {"base", base},
                    {"variables", json::array({{{"path", "control.gain_s"}, {"min", 0.0}, {"max", 1.0}, {"initial", 0.5}}})},
                    {"objective", {{"minimize", "peak_alpha_deg"}}}, {"algorithm", "LN_COBYLA"},
                    {"stop", {{"max_evaluations", 2}}}};
  write_text(dir.path() / "opt.json", opt.dump());
  expect_refused(run_cli("optimize " + (dir / "opt.json") + " --out " + (dir / "out")),
                 {"/variables/0: control.gain_s changes no input of the evaluation: its values 0.0 and 1.0"});
}

// An optimization's unusual values are warned about like a study's, under the file's pointers,
// and kept in the spec that optimization.json records.
TEST(CliRefusedInputs, AnOptimizationWarnsOfUnusualValues) {
  json base = uncontrolled_base();
  base["control"]["cant_limit_deg"] = 15.0;
  const json opt = {{"kind", "trajectory"}, {"base", base},
                    {"variables", json::array({{{"path", "initial.cant_deg"}, {"min", 1.0}, {"max", 12.0}, {"initial", 3.0}}})},
                    {"objective", {{"minimize", "peak_alpha_deg"}}}, {"algorithm", "LN_COBYLA"},
                    {"stop", {{"max_evaluations", 2}}}};
  const studies::OptimizationSpec spec = studies::parse_optimization(opt);
  EXPECT_EQ(spec.warnings, std::vector<std::string>({"/variables/0/max: with initial.cant_deg = 12.0: /base/initial/cant_deg: "
                                                     "value 12 is above 10: beyond the paper's largest fin cant, 10 deg"}));
}

TEST(CliRefusedInputs, TheWrongKindOfFileIsNamed) {
  const std::string vehicle = source_path("configs/vehicles/rvrtv.json");
  const std::string scenario = source_path("configs/scenarios/rvrtv-controlled.json");
  const std::string study = source_path("configs/studies/default.json");
  const std::string optimization = source_path("configs/optimize/fin-sizing.json");
  TempDir dir("wrong-kind");
  const std::string out = " --out " + (dir / "out");
  expect_refused(run_cli("fly " + vehicle + out), {"/: '" + vehicle + "' is a vehicle description, not a flight scenario: "
                                                   "spinfin fins --vehicle and spinfin table --vehicle take it"});
  expect_refused(run_cli("fly " + study + out), {"is a study, not a flight scenario: spinfin study takes it"});
  expect_refused(run_cli("fly " + optimization + out), {"is an optimization, not a flight scenario: spinfin optimize takes it"});
  expect_refused(run_cli("study " + scenario + out), {"'" + scenario + "' is a flight scenario, not a study: spinfin fly takes it"});
  expect_refused(run_cli("study " + optimization + out), {"is an optimization, not a study: spinfin optimize takes it"});
  expect_refused(run_cli("optimize " + study + out), {"is a study, not an optimization: spinfin study takes it"});
  expect_refused(run_cli("fins --vehicle " + scenario + " --mach 3 --alpha 2"),
                 {"is a flight scenario, not a vehicle description: spinfin fly takes it"});
  EXPECT_FALSE(fs::exists(dir.path() / "out"));
}

// Every shipped configuration parses with its own loader (the checks above refuse none of them)
// and holds no unusual value (no warning).
TEST(CliRefusedInputs, NoShippedConfigurationIsRefused) {
  const fs::path configs = source_path("configs");
  std::size_t checked = 0;
  for (const auto& [folder, load] : std::vector<std::pair<std::string, std::function<void(const fs::path&)>>>{
           {"scenarios", [](const fs::path& p) {
              EXPECT_EQ(studies::unusual_scenario_inputs(studies::load_flight_scenario(p.string())), std::vector<std::string>{});
            }},
           {"vehicles", [](const fs::path& p) {
              EXPECT_EQ(studies::unusual_vehicle_inputs(studies::load_vehicle(p.string()), ""), std::vector<std::string>{});
            }},
           {"studies", [](const fs::path& p) { EXPECT_EQ(studies::load_study(p).warnings, std::vector<std::string>{}); }},
           {"optimize", [](const fs::path& p) { EXPECT_EQ(studies::load_optimization(p).warnings, std::vector<std::string>{}); }}})
    for (const auto& entry : fs::directory_iterator(configs / folder)) {
      if (entry.path().extension() != ".json") continue;
      EXPECT_NO_THROW(load(entry.path())) << entry.path();
      ++checked;
    }
  EXPECT_GE(checked, 20u);  // 8 scenarios, 5 vehicles, 6 studies, 1 optimization
}

}  // namespace
}  // namespace spinfin::test
