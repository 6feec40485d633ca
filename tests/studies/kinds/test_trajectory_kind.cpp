// The study kind `trajectory` against fly_scenario() and `spinfin fly` on the same scenario
// (the linear-aero demo, stopped early for test speed), and its base-document check.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/units.hpp"
#include "studies/kinds/evaluator.hpp"
#include "studies/run/runner.hpp"
#include "studies/scenario/scenario_flight.hpp"
#include "studies/spec/spec.hpp"
#include "studies/spec/spec_error.hpp"
#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;
using ::testing::AllOf;
using ::testing::HasSubstr;

json short_demo() {
  std::ifstream in(test::source_path("configs/scenarios/linear-reentry-demo.json"));
  json j = json::parse(in);
  j["stop"]["max_time_s"] = 4.0;  // 100 km -> ~80 km: a few thousand steps
  return j;
}

std::size_t column(const std::string& name) {
  const auto outs = find_kind("trajectory")->factory()->outputs();
  for (std::size_t i = 0; i < outs.size(); ++i)
    if (outs[i].name == name) return i;
  ADD_FAILURE() << name;
  return 0;
}

TEST(TrajectoryEvaluator, MatchesFlyScenarioAndSpinfinFly) {
  const json scenario = short_demo();
  SharedCache cache;
  SampleContext ctx{0, 0, cache};
  const Row r = find_kind("trajectory")->factory()->evaluate(scenario, ctx);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  // Second path: the engine through the shared scenario -> flight function.
  const flight::FlightResult f = fly_scenario(parse_flight_scenario(scenario));
  EXPECT_EQ(r.values[column("peak_alpha_deg")], rad_to_deg(f.summary.peak_alpha));
  EXPECT_EQ(r.values[column("final_spin_hz")], f.summary.final_spin_hz);
  EXPECT_EQ(r.values[column("final_time_s")], 4.0);  // the time limit ends the last step exactly (fly.hpp)
  // The peak is a maximum over the trajectory, which starts at alpha_total_deg = 2.
  EXPECT_GE(r.values[column("peak_alpha_deg")], 2.0 - 1e-12);
  // Third path: `spinfin fly` on the same file; its summary JSON round-trips doubles exactly.
  test::TempDir dir("trajectory-fly");
  test::write_text(dir.path() / "s.json", scenario.dump());
  const auto cli = test::run_cli("fly " + (dir / "s.json") + " --out " + (dir / "fly"));
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const json summary = json::parse(cli.out);
  EXPECT_EQ(r.values[column("final_spin_hz")], summary["final_spin_hz"].get<double>());
  EXPECT_EQ(r.values[column("peak_alpha_deg")], summary["peak_alpha_deg"].get<double>());
  EXPECT_EQ(r.values[column("lock_in")], summary["lock_in"].get<bool>() ? 1.0 : 0.0);
  EXPECT_EQ(r.values[column("recovered")], summary["recovered"].get<bool>() ? 1.0 : 0.0);
  EXPECT_EQ(r.values[column("lock_in_margin")], summary["lock_in_margin"].get<double>());
  EXPECT_EQ(r.values[column("lock_in")], r.values[column("lock_in_margin")] < 0.0 ? 1.0 : 0.0);
  // The controller holds the 3 Hz schedule (scenario control.spin_schedule) within 10 %.
  EXPECT_NEAR(r.values[column("final_spin_hz")], 3.0, 0.3);
}

// Outcomes are columns of their own, written true / false like summary.json; the status column
// says only whether the numbers hold. A flight stopped at the alpha limit is `ok` with
// alpha_divergence true (the demo starts at 2 deg and passes 2.05 deg within the first second).
TEST(TrajectoryEvaluator, OutcomesAreTrueFalseColumnsApartFromStatus) {
  json base = short_demo();
  base["stop"]["max_time_s"] = 1.0;
  test::TempDir dir("trajectory-outcomes");
  const json study = {{"kind", "trajectory"}, {"base", base},
                      {"parameters", json::array({{{"path", "stop.alpha_limit_deg"}, {"values", {2.05, 90.0}}}})}};
  test::write_text(dir.path() / "study.json", study.dump());
  const auto cli = test::run_cli("study " + (dir / "study.json") + " --out " + (dir / "out") + " --quiet");
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  std::ifstream csv(dir.path() / "out" / "results.csv");
  std::string header, stopped, flown;
  std::getline(csv, header);
  std::getline(csv, stopped);
  std::getline(csv, flown);
  EXPECT_THAT(header, HasSubstr("lock_in,alpha_divergence,"));
  EXPECT_THAT(header, HasSubstr(",recovered,lock_in_margin,lock_in_time_s,lock_in_status,alpha_divergence_time_s,"
                                "alpha_divergence_status,recovered_time_s,recovered_status,peak_alpha_time_s,"
                                "peak_alpha_status,lock_in_margin_time_s,lock_in_margin_status,"
                                "max_fin_normal_force_time_s,max_fin_normal_force_status,status,message"));
  const auto cells = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream in(line);
    for (std::string c; std::getline(in, c, ',');) out.push_back(c);
    return out;
  };
  const auto head = cells(header);
  const auto at = [&](const std::string& line, const std::string& name) {
    const auto k = static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
    const auto c = cells(line);
    return k < c.size() ? c[k] : std::string("?");
  };
  for (const std::string& line : {stopped, flown})
    for (const char* outcome : {"lock_in", "alpha_divergence", "recovered"})
      EXPECT_THAT(at(line, outcome), ::testing::AnyOf("true", "false")) << outcome << ": " << line;
  EXPECT_EQ(at(stopped, "alpha_divergence"), "true") << stopped;
  EXPECT_EQ(at(stopped, "status"), "ok") << stopped;
  EXPECT_EQ(at(flown, "alpha_divergence"), "false") << flown;
  EXPECT_EQ(at(flown, "status"), "ok") << flown;
  // Linear aerodynamics have no entropy layer: that output is empty, and the row still ok
  // (OutputColumn::optional; the runner errors an ok row missing any other value).
  EXPECT_EQ(at(flown, "entropy_swallowed_fraction"), "") << flown;
  EXPECT_GT(std::stod(at(flown, "lock_in_margin")), 0.0);  // 1 s of thin air: far from resonance
  // Each outcome's validity is a status name; with every row ok, each is ok. The divergence of
  // the stopped flight is decided at the alpha-limit stop (its last row, the final time); the
  // flown one's pass (never near p_crit) and its non-divergence need the whole flight.
  for (const std::string& line : {stopped, flown})
    for (const char* s : {"lock_in_status", "alpha_divergence_status", "recovered_status", "peak_alpha_status",
                          "lock_in_margin_status", "max_fin_normal_force_status"})
      EXPECT_EQ(at(line, s), "ok") << s << ": " << line;
  EXPECT_EQ(at(stopped, "alpha_divergence_time_s"), at(stopped, "final_time_s"));
  EXPECT_LT(std::stod(at(stopped, "final_time_s")), 1.0);
  EXPECT_EQ(at(flown, "lock_in_time_s"), at(flown, "final_time_s"));
  EXPECT_EQ(at(flown, "alpha_divergence_time_s"), at(flown, "final_time_s"));
}

// The run's terminal line counts outcomes decided outside the model, not rows: a flight whose
// step budget runs out (not_converged) decided none of its three outcomes in valid flow; the
// other flight is ok. A resume of the complete folder reads the same count back from results.csv.
TEST(TrajectoryEvaluator, TheRunCountsOutcomesDecidedOutsideTheModel) {
  json base = short_demo();
  base["stop"]["max_time_s"] = 1.0;
  test::TempDir dir("trajectory-untrusted");
  const json study = {{"kind", "trajectory"}, {"base", base},
                      {"parameters", json::array({{{"path", "integrator.max_steps"}, {"values", {3, 1000000}}}})}};
  test::write_text(dir.path() / "study.json", study.dump());
  const std::string run = "study " + (dir / "study.json") + " --threads 1 --out " + (dir / "out");
  const auto first = test::run_cli(run);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_THAT(first.err, HasSubstr("results.csv: 2 rows, 3 outcomes decided outside the model\n"));
  EXPECT_THAT(first.err, HasSubstr("done: 2/2 rows (100%)"));
  const auto again = test::run_cli(run + " --resume");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.err, HasSubstr("2 rows (2 from the earlier run), 3 outcomes decided outside the model"));
}

TEST(TrajectoryEvaluator, BadScenarioInTheBaseIsASpecErrorBeforeAnyRun) {
  json base = short_demo();
  base["initial"]["spin_hzz"] = 3.0;
  const json study = {{"kind", "trajectory"}, {"base", base},
                      {"parameters", json::array({{{"path", "aero.trim_alpha_deg"}, {"values", {0.5, 1.0}}}})}};
  try {
    (void)parse_study(study);
    FAIL() << "expected a SpecError";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.pointer(), "/base");
    EXPECT_THAT(e.what(), HasSubstr("spin_hzz"));
  }
}

TEST(TrajectoryEvaluator, StudyOverScenarioPathsRuns) {
  // Parameters are paths into the scenario; rows come back in sample order with their values.
  json base = short_demo();
  base["stop"]["max_time_s"] = 1.0;
  const json study = {{"kind", "trajectory"}, {"base", base},
                      {"parameters", json::array({{{"path", "initial.alpha_total_deg"}, {"values", {1.0, 3.0}}}})}};
  const Study s = parse_study(study);
  SharedCache cache;
  SampleContext ctx{0, 0, cache};
  const Row low = s.evaluator->evaluate(resolve_sample(s, {json(1.0)}), ctx);
  const Row high = s.evaluator->evaluate(resolve_sample(s, {json(3.0)}), ctx);
  EXPECT_GE(low.values[column("peak_alpha_deg")], 1.0 - 1e-12);
  EXPECT_GE(high.values[column("peak_alpha_deg")], 3.0 - 1e-12);
  EXPECT_GT(high.values[column("peak_alpha_deg")], low.values[column("peak_alpha_deg")]);
}

// A study based on a table-aero scenario FILE: the scenario names its vehicle file relative to
// itself, the study inlines it (vehicle fields become parameter paths), and samples that differ
// in damping or lateral CG offset share one body table and one fin table, while another CG
// station builds its own. Reference: the same sample flown alone (fly_scenario without a cache,
// tables built for it) gives the identical row: sharing changes no number.
// paper-four-fin.json with a small table and a short flight, as dir/scenarios/s.json naming its
// vehicle file relative to itself.
void write_table_scenario(const test::TempDir& dir) {
  std::filesystem::create_directories(dir.path() / "scenarios");
  std::ifstream in(test::source_path("configs/scenarios/paper-four-fin.json"));
  json scenario = json::parse(in);
  const std::string vehicle = test::source_path("configs/vehicles/paper-blunt-four-fin.json");
  scenario["vehicle"] = std::filesystem::relative(vehicle, dir.path() / "scenarios").string();
  scenario["aero"].update({{"mach_nodes", 2}, {"roll_nodes", 8}, {"cant_nodes", 3}, {"alpha_max_deg", 6.0}});
  scenario["aero"]["pitch_damping_per_rad"] = -2.0;  // an override, the parameter below
  scenario["stop"]["max_time_s"] = 2.0;
  test::write_text(dir.path() / "scenarios" / "s.json", scenario.dump());
}

TEST(TrajectoryEvaluator, TableAeroStudiesShareTablesBetweenSamples) {
  test::TempDir dir("trajectory-tables");
  write_table_scenario(dir);
  test::write_text(dir.path() / "study.json", R"({"kind": "trajectory", "base": "scenarios/s.json",
    "parameters": [{"path": "vehicle.cg_from_nose_calibers", "values": [1.2, 1.25]},
                   {"path": "aero.pitch_damping_per_rad", "values": [-1.0, -3.0]},
                   {"path": "vehicle.cg_offset_y_over_d", "values": [0.001, 0.003]}]})");
  const Study s = load_study(dir.path() / "study.json");
  ASSERT_TRUE(s.base["vehicle"].is_object());  // inlined from the file
  EXPECT_EQ(s.base["vehicle"]["name"], "paper-blunt-four-fin");
  SharedCache cache;
  std::vector<Row> rows;
  for (std::uint64_t i = 0; i < 8; ++i) {
    const std::vector<json> v = {i < 4 ? 1.2 : 1.25, (i / 2) % 2 ? -3.0 : -1.0, i % 2 ? 0.003 : 0.001};
    SampleContext ctx{i, 0, cache};
    rows.push_back(s.evaluator->evaluate(resolve_sample(s, v), ctx));
    ASSERT_NE(rows.back().status, Status::error) << rows.back().message;
  }
  EXPECT_EQ(cache.size(), 4u);  // two CG stations x (body table + fin table)
  // The optimizer's path: a batch over the same designs, on 2 threads with the same cache,
  // builds nothing new and returns the same rows.
  const std::vector<json> batch = {resolve_sample(s, {1.2, -1.0, 0.001}), resolve_sample(s, {1.25, -3.0, 0.003})};
  const std::vector<Row> again = evaluate_batch(*s.evaluator, batch, cache, 2);
  EXPECT_EQ(cache.size(), 4u);
  EXPECT_EQ(again[0].values, rows[0].values);
  EXPECT_EQ(again[1].values, rows[7].values);
  const json last = resolve_sample(s, {1.25, -3.0, 0.003});
  const flight::FlightResult alone = fly_scenario(parse_flight_scenario(last));
  EXPECT_EQ(rows[7].values[column("peak_alpha_deg")], rad_to_deg(alone.summary.peak_alpha));
  EXPECT_EQ(rows[7].values[column("final_spin_hz")], alone.summary.final_spin_hz);
  EXPECT_EQ(rows[7].values[column("max_fin_normal_force_N")], alone.summary.max_fin_normal_force_N);
}

TEST(TrajectoryEvaluator, AHopelessRowMeetsItsBudgetAndNeverStallsTheStudy) {
  // The issue: one row with integrator.abs_tol 1e-320 (or a spin of 1e6 Hz) ran for minutes or
  // forever and stalled the whole study. Now it ends at its step budget with status
  // not_converged and the reason, and the other rows are as they were.
  json base = short_demo();
  base["integrator"]["max_steps"] = 20000;  // ~10x what the 4 s demo needs
  const json doc = {{"kind", "trajectory"}, {"base", base},
                    {"parameters", {{{"path", "integrator.abs_tol"}, {"values", {1e-8, 1e-320}}},
                                    {{"path", "initial.spin_hz"}, {"values", {3.0, 1e6}}}}}};
  const Study s = parse_study(doc);
  SharedCache cache;
  std::vector<json> samples;
  for (const auto& v : std::vector<std::vector<json>>{{1e-8, 3.0}, {1e-320, 3.0}, {1e-8, 1e6}})
    samples.push_back(resolve_sample(s, v));
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Row> rows = evaluate_batch(*s.evaluator, samples, cache, 2);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(60));
  EXPECT_EQ(rows[0].status, Status::ok) << rows[0].message;
  for (std::size_t i : {1u, 2u}) {
    EXPECT_EQ(rows[i].status, Status::not_converged) << i;
    EXPECT_THAT(rows[i].message, HasSubstr("termination: step_budget: the step budget of 20000 steps (integrator.max_steps)"));
    for (double v : rows[i].values) EXPECT_TRUE(std::isnan(v) || std::isfinite(v));  // empty or finite, never inf
  }
  // Out-of-range inputs are refused before anything runs: a spin of 1e308 Hz overflowed to inf.
  json bad = doc;
  bad["parameters"][1]["values"] = {3.0, 1e308};
  EXPECT_THAT([&] { parse_study(bad); }, ::testing::ThrowsMessage<SpecError>(HasSubstr("/initial/spin_hz: outside the allowed range")));
}

// Fields left at their default in the scenario or vehicle file (the fins' cant_deg, the trim
// plane) are parameters too; their spelling and every value are checked by the scenario parser
// before anything runs (exit 2 naming the value), not left to error rows.
TEST(TrajectoryEvaluator, DefaultedFieldsAreParametersAndBadValuesFailBeforeTheRun) {
  test::TempDir dir("trajectory-defaults");
  write_table_scenario(dir);
  const auto study = [&](const std::string& parameter) {
    test::write_text(dir.path() / "study.json",
                     R"({"kind": "trajectory", "base": "scenarios/s.json", "parameters": [)" + parameter + "]}");
    return load_study(dir.path() / "study.json");
  };
  const Study s = study(R"({"path": "vehicle.fins[*].cant_deg", "values": [0, 2]})");
  const json doc = resolve_sample(s, {2});
  for (const auto& fin : doc["vehicle"]["fins"]) EXPECT_EQ(fin["cant_deg"], 2);
  const auto error_of = [&](const std::string& parameter) {
    try {
      (void)study(parameter);
    } catch (const SpecError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of(R"({"path": "vehicle.fins[*].cant_degg", "values": [0]})"),
              AllOf(HasSubstr("/parameters/0/values/0"), HasSubstr("did you mean 'cant_deg'")));
  EXPECT_THAT(error_of(R"({"path": "vehicle.bluntness", "values": [0.2, 1.5]})"),
              AllOf(HasSubstr("/parameters/0/values/1"), HasSubstr("bluntness"), HasSubstr("[0, 0.9]")));
  EXPECT_THAT(error_of(R"({"path": "aero.fins", "values": ["nonlinear", "bogus"]})"),
              AllOf(HasSubstr("/parameters/0/values/1"), HasSubstr("allowed: nonlinear, cant_only, none")));
}

}  // namespace
}  // namespace spinfin::studies
