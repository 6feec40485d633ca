// `spinfin optimize` with a worst case over the tolerance box ("over": "worst_case"), on the
// test-only `limit_state` kind with uniform loads z1 in [-1, 2], z2 in [-1, 1]: the margin
// capacity - (z1 + 0.3 z2) is smallest at the corner (2, 1), so the smallest capacity passing the
// whole box is 2 + 0.3 = 2.3 exactly, while a worst case over 4 interior draws asks for less.
//  - the cutting-plane loop finds that corner, adds it, and ends at capacity 2.3, passed;
//  - a capacity bound below 2.3: no design passes, exit 1, the least violating one and its worst
//    draw reported;
//  - the same bytes on 1 and 2 threads.
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/cli_expect.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;
using nlohmann::json;

json box_optimization() {
  enable_test_evaluators();
  return json::parse(R"({"name": "limit-state-box", "kind": "limit_state", "base": {"capacity": 3, "a1": 1, "a2": 0.3},
    "variables": [{"path": "capacity", "min": 0, "max": 6, "initial": 3}],
    "samples": {"parameters": [{"path": "z1", "distribution": {"type": "uniform", "min": -1, "max": 2}},
                               {"path": "z2", "distribution": {"type": "truncated_normal", "mean": 0, "std": 0.5, "min": -1, "max": 1}}],
                "design": {"type": "monte_carlo", "samples": 4, "seed": 5}},
    "objective": {"minimize": "cost"},
    "constraints": [{"output": "failure_margin", "min": 0, "over": "worst_case"}],
    "worst_case": {"screen": 16, "starts": 2, "local_evaluations": 20, "max_iterations": 4},
    "algorithm": "LN_COBYLA", "stop": {"max_evaluations": 60, "x_tolerance": 1e-7}})");
}

CliResult optimize(const TempDir& dir, const json& opt, const std::string& out, const std::string& extra = "") {
  write_text(dir.path() / (out + ".json"), opt.dump());
  return run_cli("optimize " + (dir / (out + ".json")) + " --out " + (dir / out) + " " + extra);
}

TEST(CliOptimizeWorstCase, FindsTheWorstCornerAndTheDesignThatPassesIt) {
  TempDir dir("opt-worst");
  const CliResult r = optimize(dir, box_optimization(), "w", "--threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json best = json::parse(slurp(dir.path() / "w/best.json"));
  const json& w = best["worst_case"];
  ASSERT_TRUE(w["passed"].get<bool>()) << w.dump(1);
  // Round 0 over the 4 draws asks for less than the box; its worst draw is the corner (2, 1).
  ASSERT_GE(w["rounds"].size(), 2u);
  EXPECT_LT(w["rounds"][0]["objective"].get<double>(), 2.3 - 0.05);
  const json& first = w["rounds"][0]["worst"][0];
  EXPECT_EQ(first["parameters"]["z1"].get<double>(), 2.0);
  EXPECT_EQ(first["parameters"]["z2"].get<double>(), 1.0);
  EXPECT_LT(first["margin"].get<double>(), 0.0);
  EXPECT_THAT(first["found_by"].get<std::string>(), HasSubstr("corner"));
  // The design passing the whole box: capacity 2.3 to COBYLA's tolerances, its worst margin 0.
  EXPECT_NEAR(best["best"]["variables"]["capacity"].get<double>(), 2.3, 1e-5);
  EXPECT_NEAR(w["worst_draw"][0]["margin"].get<double>(), 0.0, 1e-5);
  EXPECT_THAT(r.err, HasSubstr("worst case over the tolerance box: passed"));
  EXPECT_THAT(r.err, HasSubstr("at z1 = 2.0, z2 = 1.0"));
  // The scenario set grew by the worst draws; the history's stage column is the round.
  const json record = json::parse(slurp(dir.path() / "w/optimization.json"));
  EXPECT_EQ(record["samples"].size(), 4u + w["rounds"].size() - 1);
  EXPECT_EQ(slurp(dir.path() / "w/history.csv").substr(0, 6), "stage,");
}

TEST(CliOptimizeWorstCase, NoDesignPassingTheBoxExitsOneWithTheLeastViolatingOne) {
  TempDir dir("opt-worst-none");
  json opt = box_optimization();
  opt["variables"][0]["max"] = 2.2;
  opt["variables"][0]["initial"] = 2;
  const CliResult r = optimize(dir, opt, "n");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("NOT passed"));
  const json best = json::parse(slurp(dir.path() / "n/best.json"));
  EXPECT_FALSE(best["passed_worst_case"].get<bool>());
  EXPECT_THAT(best["note"].get<std::string>(), HasSubstr("so none passes the box within the bounds"));
  // The least violating design is the largest capacity allowed, its worst draw the corner.
  EXPECT_NEAR(best["best"]["variables"]["capacity"].get<double>(), 2.2, 1e-6);
  EXPECT_NEAR(best["worst_case"]["worst_draw"][0]["margin"].get<double>(), 2.2 - 2.3, 1e-9);
}

TEST(CliOptimizeWorstCase, SameBytesOnOneAndTwoThreadsAndBadFilesRefused) {
  TempDir dir("opt-worst-threads");
  const json opt = box_optimization();
  ASSERT_EQ(optimize(dir, opt, "t1", "--quiet --threads 1").exit_code, 0);
  ASSERT_EQ(optimize(dir, opt, "t2", "--quiet --threads 2").exit_code, 0);
  for (const char* f : {"history.csv", "best.json", "optimization.json"})
    EXPECT_EQ(slurp(dir.path() / "t1" / f), slurp(dir.path() / "t2" / f)) << f;
  // --resume of the complete folder replays every round from its history (the rounds' stage
  // keys), searches the box again and writes the same bytes.
  const std::string history = slurp(dir.path() / "t1/history.csv"), best = slurp(dir.path() / "t1/best.json");
  ASSERT_EQ(run_cli("optimize " + (dir / "t1.json") + " --quiet --resume --out " + (dir / "t1")).exit_code, 0);
  EXPECT_EQ(slurp(dir.path() / "t1/history.csv"), history);
  EXPECT_EQ(slurp(dir.path() / "t1/best.json"), best);
  json bad = opt;
  bad["samples"]["parameters"][1]["distribution"] = {{"type", "normal"}, {"mean", 0}, {"std", 1}};
  write_text(dir.path() / "bad.json", bad.dump());
  expect_usage_error("optimize " + (dir / "bad.json") + " --out " + (dir / "never"),
                     {"/samples/parameters/1/distribution: a worst case over the tolerance box needs bounded distributions"});
  bad = opt;
  bad["constraints"][0]["over"] = "worst";
  write_text(dir.path() / "bad.json", bad.dump());
  expect_usage_error("optimize " + (dir / "bad.json") + " --out " + (dir / "never"), {"/constraints/0/over: the only value is"});
}

}  // namespace
}  // namespace spinfin::test
