// The shipped fin-sizing optimization (configs/optimize/fin-sizing.json: RVRTV, four fins' area
// and the movable pair's cant, no lock-in over the asymmetry draws, fin force under 200 N),
// made small enough for the suite and otherwise unchanged (the same 16 asymmetry draws, the same
// first start): one COBYLA start of at most 12 evaluations against the brute-force grid baseline
// of the same problem at 8 x 8 points. The full-size comparison (the file's two starts against a
// 20 x 20 grid) is in docs/optimize.md.
//  - the optimizer's best feasible design is at least as good as the grid's best with >= 5x
//    fewer evaluations (issue 14, validation), and it is feasible by its own history row, not
//    only by its flag;
//  - the best design flown over a fresh set of draws (another seed) locks in no more often than
//    the upper end of the optimized set's Wilson interval;
//  - the same seed gives the same history.csv and best.json bytes on 1 and 2 threads, with the
//    draws of each candidate spread over the threads by the study runner.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;

using nlohmann::json;

constexpr std::size_t kGridPoints = 8;
constexpr int kOptimizerEvaluations = 12;

json fin_sizing() {
  json opt = json::parse(slurp(source_path("configs/optimize/fin-sizing.json")));
  opt["base"] = source_path("configs/scenarios/rvrtv-uncontrolled.json");
  opt["samples"]["fresh_design"]["samples"] = 16;
  opt["multistart"]["starts"] = 1;
  opt["stop"]["max_evaluations"] = kOptimizerEvaluations;
  return opt;
}

json grid_of(json opt) {
  opt["algorithm"] = {{"name", "grid"}, {"points", kGridPoints}};
  opt.erase("stop");
  opt.erase("multistart");
  opt["samples"].erase("fresh_design");
  return opt;
}

// `exit_code`: 0 with a feasible design, 1 without one (the answer is then no answer).
// Returns what it printed on stderr (the answer lines; the progress lines with `verbose` only).
std::string run_optimization(const TempDir& dir, const json& opt, const std::string& name, const std::string& threads,
                             int exit_code = 0, bool verbose = false) {
  write_text(dir.path() / (name + ".json"), opt.dump());
  const CliResult r = run_cli("optimize " + (dir / (name + ".json")) + (verbose ? "" : " --quiet") + " --threads " + threads +
                              " --out " + (dir / name));
  EXPECT_EQ(r.exit_code, exit_code) << r.err;
  return r.err;
}

// history.csv as rows of column -> cell; the message (last column, possibly quoted) is left out.
std::vector<std::map<std::string, std::string>> read_history(const std::filesystem::path& file) {
  std::stringstream in(slurp(file));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k + 1 < header.size(); ++k) std::getline(fields, row[header[k]], ',');
    rows.push_back(row);
  }
  return rows;
}

TEST(CliOptimizeFinSizing, BeatsADenseGridWithFiveTimesFewerEvaluationsAndHoldsOnFreshDraws) {
  TempDir dir("opt-fin-sizing");
  const json opt = fin_sizing();
  run_optimization(dir, grid_of(opt), "grid", "2");
  const std::string answer = run_optimization(dir, opt, "cobyla", "2", 0, true);

  const auto grid = read_history(dir.path() / "grid/history.csv");
  const auto cobyla = read_history(dir.path() / "cobyla/history.csv");
  ASSERT_EQ(grid.size(), kGridPoints * kGridPoints);
  ASSERT_LE(cobyla.size(), static_cast<std::size_t>(kOptimizerEvaluations));
  EXPECT_LE(5 * cobyla.size(), grid.size());

  // The constraints are active: the grid's smallest fins lock in at every cant.
  for (std::size_t k = 0; k < kGridPoints; ++k) EXPECT_EQ(grid[k].at("feasible"), "false") << "cant " << grid[k].at("cant_deg");

  const json grid_best = json::parse(slurp(dir.path() / "grid/best.json"));
  const json best = json::parse(slurp(dir.path() / "cobyla/best.json"));
  ASSERT_TRUE(grid_best["feasible"].get<bool>());
  ASSERT_TRUE(best["feasible"].get<bool>());
  const double grid_area = grid_best["best"]["objective"].get<double>();
  const double area = best["best"]["objective"].get<double>();
  EXPECT_LE(area, grid_area) << "optimizer " << best["best"]["variables"].dump() << " vs grid "
                             << grid_best["best"]["variables"].dump();
  RecordProperty("grid_best_fin_area_m2", std::to_string(grid_area));
  RecordProperty("optimizer_best_fin_area_m2", std::to_string(area));
  RecordProperty("optimizer_evaluations", std::to_string(cobyla.size()));

  // Feasible by the numbers of its own row: every draw carried through resonance, fins under
  // the limit (a best design picked without its constraints would be the smallest fin).
  const auto& row = cobyla.at(best["best"]["evaluation"].get<std::size_t>());
  EXPECT_GE(std::stod(row.at("min_lock_in_margin")), 0.0);
  EXPECT_EQ(row.at("lock_in_samples"), "0");
  EXPECT_LE(std::stod(row.at("max_max_fin_normal_force_N")), 200.0);
  EXPECT_EQ(best["best"]["lock_in"]["samples"], 0);
  EXPECT_TRUE(best["best"]["most_likely_lock_in"].is_null()) << "no sample of the best design locks in";

  // The fresh draws (seed 1014, not the optimized set's 14): no more lock-in than the optimized
  // set's 95% Wilson interval allows (0 of 16: at most 19.4%, i.e. 3 of 16).
  const json& fresh = best["fresh_samples"];
  ASSERT_EQ(fresh["samples"], 16) << best.dump(1);
  const double upper = best["best"]["lock_in"]["wilson_95"][1].get<double>();
  EXPECT_NEAR(upper, 0.1936, 1e-4);  // z^2 / (n + z^2) for k = 0, n = 16, z = 1.96
  EXPECT_LE(fresh["lock_in"]["probability"].get<double>(), upper) << fresh.dump();
  EXPECT_TRUE(fresh["lock_in_within_optimized_interval"].get<bool>());
  RecordProperty("fresh_lock_in_samples", fresh["lock_in"]["samples"].dump());

  // The terminal ends with the answer in words and units, from best.json's numbers.
  const auto g6 = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return std::string(buf);
  };
  const json& c = best["best"]["constraints"];
  EXPECT_THAT(answer, HasSubstr("\nconstraints: min_lock_in_margin = " + g6(c[0]["value"].get<double>()) +
                                " >= 0 (met), max_max_fin_normal_force_N = " + g6(c[1]["value"].get<double>()) +
                                " N <= 200 N (met)\n"));
  EXPECT_THAT(answer, HasSubstr("\nfresh set (16 draws the optimizer never saw): lock_in on " +
                                fresh["lock_in"]["samples"].dump() + " ("));
}

TEST(CliOptimizeFinSizing, SameBytesOnOneAndTwoThreads) {
  TempDir dir("opt-fin-sizing-threads");
  json opt = fin_sizing();
  opt["samples"]["design"]["samples"] = 4;
  opt["stop"]["max_evaluations"] = 6;
  opt["samples"].erase("fresh_design");
  // Six evaluations over four draws find no feasible design: exit 1, the same files either way.
  run_optimization(dir, opt, "t1", "1", 1);
  run_optimization(dir, opt, "t2", "2", 1);
  EXPECT_FALSE(json::parse(slurp(dir.path() / "t1/best.json"))["feasible"].get<bool>());
  for (const char* f : {"history.csv", "best.json", "optimization.json"})
    EXPECT_EQ(slurp(dir.path() / "t1" / f), slurp(dir.path() / "t2" / f)) << f;
  EXPECT_EQ(read_history(dir.path() / "t1/history.csv").size(), 6u);
}

}  // namespace
}  // namespace spinfin::test
