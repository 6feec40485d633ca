// Contract of `spinfin optimize OPT.json --out DIR [--threads N] [--resume] [--quiet]` on the
// test-only `rosenbrock` kind (the constrained Rosenbrock problem through the study machinery,
// milliseconds per run): the files it writes, the same bytes for 1, 2 or N threads, a killed run
// resumed to the bytes of an uninterrupted one, failures as rows, refusals with exit 2.
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/studies/optimize/analytic_problem.hpp"
#include "tests/studies/study_test_support.hpp"
#include "tests/support/cli_expect.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;
using nlohmann::json;
namespace fs = std::filesystem;

json rosenbrock_optimization(int starts = 3, int evaluations = 150, double sleep_ms = 0) {
  enable_test_evaluators();
  json j = json::parse(R"({"name": "rosenbrock-disk", "kind": "rosenbrock", "base": {"x": 0, "y": 0},
    "variables": [{"path": "x", "min": -2, "max": 2, "initial": -1.2}, {"path": "y", "min": -2, "max": 2, "initial": 1}],
    "objective": {"minimize": "rosenbrock"},
    "constraints": [{"output": "disk", "max": 1}, {"output": "line", "min": -1}],
    "algorithm": "GN_ISRES", "stop": {"max_evaluations": 150}, "multistart": {"starts": 3, "seed": 5}})");
  j["multistart"]["starts"] = starts;
  j["stop"]["max_evaluations"] = evaluations;
  j["base"]["sleep_ms"] = sleep_ms;
  return j;
}

std::string optimize(const TempDir& dir, const json& opt, const std::string& out, const std::string& extra = "") {
  write_text(dir.path() / (out + ".json"), opt.dump());
  const CliResult r = run_cli("optimize " + (dir / (out + ".json")) + " --quiet --out " + (dir / out) + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return slurp(dir.path() / out / "history.csv");
}

TEST(CliOptimize, WritesHistoryBestAndTheResolvedInput) {
  TempDir dir("opt-files");
  json opt = rosenbrock_optimization(1, 3000);
  opt["algorithm"] = "LN_COBYLA";
  opt["stop"] = {{"max_evaluations", 3000}, {"x_tolerance", 1e-9}};
  write_text(dir.path() / "o.json", opt.dump());
  const CliResult r = run_cli("optimize " + (dir / "o.json") + " --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("optimize: done, "));
  // Within the constraint tolerance (1e-6) of the disk: a hair below the optimum 0.0456748.
  EXPECT_THAT(r.err, HasSubstr("/best.json: best feasible design, objective 0.045674"));
  EXPECT_THAT(r.err, HasSubstr("\nconstraints: disk = "));  // each constraint's value against its bound
  const std::string history = slurp(dir.path() / "out/history.csv");
  EXPECT_EQ(history.substr(0, history.find('\n')),
            "start,evaluation,x,y,objective,disk,line,max_violation,feasible,status,message");
  EXPECT_EQ(history.substr(history.find('\n') + 1, 14), "0,0,-1.2,1,24.");  // the initial point first
  const json best = json::parse(slurp(dir.path() / "out/best.json"));
  EXPECT_TRUE(best["feasible"].get<bool>());
  EXPECT_EQ(best["objective_column"], "rosenbrock");
  EXPECT_NEAR(best["best"]["variables"]["x"].get<double>(), kOptimumX, 1e-5);
  EXPECT_NEAR(best["best"]["variables"]["y"].get<double>(), kOptimumY, 1e-5);
  EXPECT_EQ(best["best"]["constraints"][0]["column"], "disk");
  EXPECT_TRUE(best["best"]["constraints"][1]["satisfied"].get<bool>());
  const json record = json::parse(slurp(dir.path() / "out/optimization.json"));
  EXPECT_TRUE(record["complete"].get<bool>());
  EXPECT_EQ(record["optimization"]["algorithm"]["name"], "LN_COBYLA");
  EXPECT_EQ(record["starts"][0]["initial"]["x"], -1.2);
  EXPECT_THAT(record["starts"][0]["result"].get<std::string>(), testing::AnyOf("xtol_reached", "ftol_reached", "success"));
  EXPECT_FALSE(fs::exists(dir.path() / "out/best-vehicle.json"));  // no vehicle in this kind
  EXPECT_FALSE(fs::exists(dir.path() / "out/.spinfin.lock"));
}

// Three ISRES starts (random numbers: NLopt's thread-local generator seeded per start).
TEST(CliOptimize, SameBytesForOneTwoAndFourThreads) {
  TempDir dir("opt-threads");
  const json opt = rosenbrock_optimization();
  const std::string one = optimize(dir, opt, "t1", "--threads 1");
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 1 + 3 * 150);
  EXPECT_EQ(optimize(dir, opt, "t2", "--threads 2"), one);
  EXPECT_EQ(optimize(dir, opt, "t4", "--threads 4"), one);
  EXPECT_EQ(slurp(dir.path() / "t4/best.json"), slurp(dir.path() / "t1/best.json"));
  json other = opt;
  other["multistart"]["seed"] = 6;
  EXPECT_NE(optimize(dir, other, "seed6", "--threads 2"), one);
}

// Killed while running (the history is a snapshot at most a second old), then --resume: the
// evaluations in the snapshot are replayed, the rest computed, and the files are the bytes of
// an uninterrupted run.
TEST(CliOptimize, ResumeAfterAKillGivesTheBytesOfAnUninterruptedRun) {
  TempDir dir("opt-resume");
  const json opt = rosenbrock_optimization(2, 300, 4.0);  // ~1.2 s per start
  const std::string reference = optimize(dir, opt, "reference", "--threads 2");
  write_text(dir.path() / "o.json", opt.dump());
  const fs::path history = dir.path() / "run/history.csv";
  const pid_t pid = spawn_spinfin({"optimize", dir / "o.json", "--quiet", "--threads", "2", "--out", dir / "run"});
  ASSERT_GT(pid, 0);
  wait_for_lines(history, 100);
  const int status = kill_and_reap(pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed";
  const std::size_t snapshot = lines_in(history);
  ASSERT_GE(snapshot, 100u);
  ASSERT_LT(snapshot, 601u) << "the run finished before it was killed";
  EXPECT_FALSE(json::parse(slurp(dir.path() / "run/optimization.json"))["complete"].get<bool>());
  const CliResult again = run_cli("optimize " + (dir / "o.json") + " --out " + (dir / "run"));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.err, HasSubstr("already holds this optimization; pass --resume"));
  const CliResult resumed = run_cli("optimize " + (dir / "o.json") + " --threads 1 --resume --out " + (dir / "run"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_THAT(resumed.err, HasSubstr("resuming: " + std::to_string(snapshot - 1) + " evaluations of the earlier run"));
  EXPECT_EQ(slurp(history), reference);
  for (const char* f : {"best.json", "optimization.json"})
    EXPECT_EQ(slurp(dir.path() / "run" / f), slurp(dir.path() / "reference" / f)) << f;
  // --resume of a complete folder changes nothing.
  ASSERT_EQ(run_cli("optimize " + (dir / "o.json") + " --quiet --resume --out " + (dir / "run")).exit_code, 0);
  EXPECT_EQ(slurp(history), reference);
}

TEST(CliOptimize, RefusesAnotherOptimizationsFolderAndBadFiles) {
  TempDir dir("opt-refuse");
  const json opt = rosenbrock_optimization(1, 20);
  optimize(dir, opt, "a");
  json changed = opt;
  changed["variables"][0]["max"] = 1.5;
  write_text(dir.path() / "changed.json", changed.dump());
  expect_usage_error("optimize " + (dir / "changed.json") + " --resume --out " + (dir / "a"),
                     {"--out " + (dir / "a") + " holds a different optimization (fnv1a64:", "choose another --out"});
  write_text(dir.path() / "notes/readme.txt", "");
  fs::create_directories(dir.path() / "notes");
  write_text(dir.path() / "notes/readme.txt", "mine");
  expect_usage_error("optimize " + (dir / "a.json") + " --out " + (dir / "notes"), {"holds no spinfin optimization"});
  json bad = opt;
  bad["constraints"][0]["output"] = "disc";
  write_text(dir.path() / "bad.json", bad.dump());
  expect_usage_error("optimize " + (dir / "bad.json") + " --out " + (dir / "never"),
                     {"/constraints/0/output: kind 'rosenbrock' has no output 'disc' (closest: 'disk'"});
  EXPECT_FALSE(fs::exists(dir.path() / "never"));
}

// An enumerated outer loop (as a fin count or layout would be): one optimization per value,
// each with every start. Shifting x and y by s moves the constrained optimum by -s and leaves
// its objective alone, so each case's best is the known optimum of its own shifted problem.
TEST(CliOptimize, CasesAreOneOptimizationEach) {
  TempDir dir("opt-cases");
  json opt = rosenbrock_optimization(2, 3000);
  opt["algorithm"] = "LN_COBYLA";
  opt["stop"] = {{"max_evaluations", 3000}, {"x_tolerance", 1e-9}};
  opt["cases"] = {{"path", "shift"}, {"values", {0, 0.25}}};
  const std::string history = optimize(dir, opt, "c");
  EXPECT_EQ(history.substr(0, history.find('\n')), "shift,start,evaluation,x,y,objective,disk,line,max_violation,feasible,status,message");
  EXPECT_THAT(history, HasSubstr("\n0,1,0,"));     // case shift = 0, start 1
  EXPECT_THAT(history, HasSubstr("\n0.25,1,0,"));  // case shift = 0.25, start 1
  const json best = json::parse(slurp(dir.path() / "c/best.json"));
  ASSERT_EQ(best["cases"].size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    const json& b = best["cases"][c];
    const double shift = c == 0 ? 0.0 : 0.25;
    EXPECT_EQ(b["case"]["shift"].get<double>(), shift);
    EXPECT_TRUE(b["feasible"].get<bool>());
    EXPECT_NEAR(b["variables"]["x"].get<double>(), kOptimumX - shift, 1e-5) << b.dump();
    EXPECT_NEAR(b["variables"]["y"].get<double>(), kOptimumY - shift, 1e-5) << b.dump();
    EXPECT_NEAR(b["objective"].get<double>(), kOptimumF, 1e-5);
  }
}

// Every evaluation with x > 0.5 throws: those rows carry status error and the message, are
// infeasible, and the run still finds the best feasible point on the allowed side.
TEST(CliOptimize, FailedEvaluationsAreRowsNotCrashes) {
  TempDir dir("opt-fail");
  json opt = rosenbrock_optimization(1, 300);
  opt["algorithm"] = "LN_COBYLA";
  opt["base"]["fail_above_x"] = 0.5;
  const std::string history = optimize(dir, opt, "f");
  EXPECT_THAT(history, HasSubstr(",,,,,false,error,\"x above fail_above_x, as requested\"\n"));
  const json best = json::parse(slurp(dir.path() / "f/best.json"));
  ASSERT_TRUE(best["feasible"].get<bool>());
  EXPECT_LE(best["best"]["variables"]["x"].get<double>(), 0.5);
}

// A sample set: each candidate is evaluated at x + shift, y + shift for three shifts, and the
// terms aggregate over them (the objective's worst is the largest, the disk bound's the largest).
TEST(CliOptimize, SampleSetsAggregateEveryTerm) {
  TempDir dir("opt-samples");
  json opt = rosenbrock_optimization(1, 60);
  opt["algorithm"] = "LN_COBYLA";
  opt["samples"] = json::parse(R"({"parameters": [{"path": "shift", "values": [-0.1, 0, 0.05]}]})");
  opt["constraints"][1]["aggregate"] = "mean";
  const std::string history = optimize(dir, opt, "s");
  EXPECT_EQ(history.substr(0, history.find('\n')),
            "start,evaluation,x,y,objective,max_disk,mean_line,samples_not_ok,worst_sample,max_violation,feasible,status,message");
  // The initial point (-1.2, 1): rosenbrock is largest at shift -0.1 (sample 0), the disk at
  // shift -0.1 too (1.3^2 + 0.9^2 = 2.5); the mean of x + y over the shifts is -0.2 - 0.1 / 3.
  const std::size_t row = history.find('\n') + 1;
  std::vector<std::string> f;
  std::stringstream fields(history.substr(row, history.find('\n', row) - row));
  for (std::string cell; std::getline(fields, cell, ',');) f.push_back(cell);
  ASSERT_EQ(f.size(), 12u) << history.substr(row, 200);  // the empty message is not read back by getline
  const auto rosen = [](double x, double y) { return (1 - x) * (1 - x) + 100 * (y - x * x) * (y - x * x); };
  EXPECT_NEAR(std::stod(f[4]), std::max({rosen(-1.3, 0.9), rosen(-1.2, 1.0), rosen(-1.15, 1.05)}), 1e-12);
  EXPECT_NEAR(std::stod(f[5]), 1.3 * 1.3 + 0.9 * 0.9, 1e-12);
  EXPECT_NEAR(std::stod(f[6]), -0.2 - 0.1 / 3, 1e-12);
  EXPECT_EQ(f[7], "0");  // samples not ok
  EXPECT_EQ(f[8], "0");  // the worst sample for the objective: shift -0.1
}

// The best design flown over a fresh sample set (the same distribution, another seed):
// fresh-samples.csv holds the rows a study of that set on the best design writes.
TEST(CliOptimize, TheBestDesignIsFlownOverTheFreshSampleSet) {
  TempDir dir("opt-fresh");
  json opt = rosenbrock_optimization(1, 80);
  opt["algorithm"] = "LN_COBYLA";
  opt["samples"] = json::parse(R"({"parameters": [{"path": "shift", "distribution": {"type": "uniform", "min": -0.1, "max": 0.1}}],
                                   "design": {"type": "monte_carlo", "samples": 4, "seed": 1},
                                   "fresh_design": {"type": "monte_carlo", "samples": 8, "seed": 2}})");
  optimize(dir, opt, "f");
  const json best = json::parse(slurp(dir.path() / "f/best.json"));
  ASSERT_TRUE(best["feasible"].get<bool>());
  EXPECT_EQ(best["fresh_samples"]["samples"], 8);
  EXPECT_EQ(best["fresh_samples"]["design"]["seed"], 2);
  const double x = best["best"]["variables"]["x"].get<double>(), y = best["best"]["variables"]["y"].get<double>();
  std::stringstream csv(slurp(dir.path() / "f/fresh-samples.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "sample,shift,rosenbrock,disk,line,status,message");
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<double> v;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',') && v.size() < 5;) v.push_back(std::stod(cell));
    const double a = x + v[1], b = y + v[1];
    EXPECT_EQ(v[0], rows++);
    EXPECT_NEAR(v[2], (1 - a) * (1 - a) + 100 * (b - a * a) * (b - a * a), 1e-12) << line;
    EXPECT_NEAR(v[3], a * a + b * b, 1e-12) << line;
  }
  EXPECT_EQ(rows, 8);
}

// A trajectory optimization on RVRTV (table aerodynamics, two candidates, no sample set): the best
// design's files are what spinfin reads again - best-vehicle.json a vehicle file with the
// optimized fin area, best-scenario.json a scenario `spinfin fly` flies to the numbers of the
// history row.
TEST(CliOptimize, BestDesignFilesFlyAgain) {
  TempDir dir("opt-rvrtv");
  const json opt = {{"kind", "trajectory"}, {"base", source_path("configs/scenarios/rvrtv-uncontrolled.json")},
                    {"variables", json::array({{{"path", "vehicle.fins[*].area_fraction"}, {"min", 0.006}, {"max", 0.014}}})},
                    {"objective", {{"minimize", "fin_area_m2"}}},
                    {"constraints", json::array({{{"output", "max_fin_normal_force_N"}, {"max", 80}}})},
                    {"stop", {{"max_evaluations", 2}}}};
  const std::string history = optimize(dir, opt, "o", "--threads 2");
  ASSERT_EQ(std::count(history.begin(), history.end(), '\n'), 3) << history;
  const json best = json::parse(slurp(dir.path() / "o/best.json"));
  ASSERT_TRUE(best["feasible"].get<bool>()) << best.dump(1);
  const double area = best["best"]["variables"]["area_fraction"].get<double>();
  const json vehicle = json::parse(slurp(dir.path() / "o/best-vehicle.json"));
  ASSERT_EQ(vehicle["fins"].size(), 4u);
  for (const auto& f : vehicle["fins"]) EXPECT_EQ(f["area_fraction"].get<double>(), area);
  // fin_area_m2 = 4 fins x area fraction x pi Rb^2 (Rb = 0.178 m, configs/vehicles/rvrtv.json).
  EXPECT_NEAR(best["best"]["objective"].get<double>(), 4 * area * M_PI * 0.178 * 0.178, 1e-15);
  const CliResult fly = run_cli("fly " + (dir / "o/best-scenario.json") + " --no-cache --out " + (dir / "fly"));
  ASSERT_EQ(fly.exit_code, 0) << fly.err;
  const json summary = json::parse(fly.out);
  EXPECT_NEAR(summary["max_fin_normal_force_N"].get<double>(),
              best["best"]["metrics"]["max_fin_normal_force_N"].get<double>(), 1e-9);
}

}  // namespace
}  // namespace spinfin::test
