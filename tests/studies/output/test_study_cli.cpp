// `spinfin study` / `spinfin merge` end to end through the real executable: identical bytes for
// any thread count, shards merged into the single-run output, resume after SIGKILL, bad studies
// refused with the JSON path before any output is touched.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string default_study() { return source_path("configs/studies/default.json"); }

// 3000 cone solutions over Mach x half-angle: slow enough to exercise many chunks, ~0.1 s.
const char* kConeStudy = R"({"kind": "cone",
  "parameters": [{"path": "mach", "range": {"from": 1.5, "to": 15, "count": 60}},
                 {"path": "half_angle_deg", "range": {"from": 1, "to": 50, "count": 50}}]})";

TEST(StudiesCli, CsvIsByteIdenticalForOneTwoAndEightThreads) {
  TempDir dir("cli-threads");
  write_text(dir.path() / "s.json", kConeStudy);
  for (int t : {1, 2, 8}) {
    const auto r = run_cli("study " + (dir / "s.json") + " --quiet --threads " + std::to_string(t) + " --out " +
                           (dir / ("t" + std::to_string(t))));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string one = slurp(dir.path() / "t1/results.csv");
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 3001);  // header + 60 x 50 rows
  EXPECT_EQ(slurp(dir.path() / "t2/results.csv"), one);
  EXPECT_EQ(slurp(dir.path() / "t8/results.csv"), one);
  EXPECT_EQ(slurp(dir.path() / "t2/study.json"), slurp(dir.path() / "t1/study.json"));
}

TEST(StudiesCli, DefaultStudyRunsAndMatchesTheCrossflowCommand) {
  TempDir dir("cli-default");
  const auto r = run_cli("study " + test::source_path("configs/studies/crossflow-paper-case.json") + " --out " + (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("42 rows"));  // 2 bluntnesses x 21 incidences
  const std::string csv = slurp(dir.path() / "out/results.csv");
  EXPECT_THAT(csv, HasSubstr("sample,bluntness,alpha_deg,max_crossflow_angle_deg,roll_of_max_deg,"));
  // Analytic limit: at alpha = 0 the flow is axisymmetric, no cross-flow (sample 0).
  EXPECT_THAT(csv, HasSubstr("\n0,0.017,0,0,0,0,"));
  // Independent second path: `spinfin crossflow` on sample 5 (eta 0.017, alpha 5 deg).
  const auto cf = run_cli("crossflow --mach 8 --half-angle 10 --bluntness 0.017 --alpha 5");
  ASSERT_EQ(cf.exit_code, 0) << cf.err;
  const auto j = nlohmann::json::parse(cf.out);
  const std::size_t at = csv.find("\n5,0.017,5,");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(csv.substr(at + 11, 30)), j["max_crossflow_angle_deg"].get<double>(), 1e-12);
}

TEST(StudiesCli, ShardsMergeIntoTheSingleRunBytes) {
  TempDir dir("cli-shards");
  write_text(dir.path() / "s.json", kConeStudy);
  ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --out " + (dir / "single")).exit_code, 0);
  for (const char* shard : {"0/3", "1/3", "2/3"})
    ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --shard " + shard + " --out " + (dir / ("part" + std::string(1, shard[0])))).exit_code, 0);
  const auto r = run_cli("merge " + (dir / "part2") + " " + (dir / "part0") + " " + (dir / "part1") + " --out " + (dir / "merged"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir.path() / "merged/results.csv"), slurp(dir.path() / "single/results.csv"));
  EXPECT_EQ(slurp(dir.path() / "merged/study.json"), slurp(dir.path() / "single/study.json"));
  // Missing and duplicated shards are refused.
  auto bad = run_cli("merge " + (dir / "part0") + " " + (dir / "part1") + " --out " + (dir / "m2"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("shard 2/3 is missing"));
  bad = run_cli("merge " + (dir / "part0") + " " + (dir / "part0") + " " + (dir / "part1") + " --out " + (dir / "m3"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("given twice"));
  EXPECT_FALSE(fs::exists(dir.path() / "m2"));  // a failed merge creates no folder
  // A damaged shard (its last row cut) fails the merge into the earlier merged folder, which
  // stays as it was: same bytes, no stray temporary file.
  const std::string cut = slurp(dir.path() / "part2/results.csv");
  write_text(dir.path() / "part2/results.csv", cut.substr(0, cut.rfind('\n', cut.size() - 2) + 1));
  const std::string merged_before = slurp(dir.path() / "merged/results.csv");
  bad = run_cli("merge " + (dir / "part0") + " " + (dir / "part1") + " " + (dir / "part2") + " --out " + (dir / "merged"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--resume"));
  EXPECT_EQ(slurp(dir.path() / "merged/results.csv"), merged_before);
  EXPECT_FALSE(fs::exists(dir.path() / "merged/results.csv.tmp"));
}

TEST(StudiesCli, TwoShardsOfTheDefaultStudyMerge) {
  TempDir dir("cli-shards2");
  ASSERT_EQ(run_cli("study " + default_study() + " --quiet --out " + (dir / "single")).exit_code, 0);
  ASSERT_EQ(run_cli("study " + default_study() + " --quiet --shard 0/2 --out " + (dir / "a")).exit_code, 0);
  ASSERT_EQ(run_cli("study " + default_study() + " --quiet --shard 1/2 --out " + (dir / "b")).exit_code, 0);
  ASSERT_EQ(run_cli("merge " + (dir / "a") + " " + (dir / "b") + " --out " + (dir / "m")).exit_code, 0);
  EXPECT_EQ(slurp(dir.path() / "m/results.csv"), slurp(dir.path() / "single/results.csv"));
}

TEST(StudiesCli, BadStudiesExitTwoNamingThePathAndLeaveOutputUntouched) {
  TempDir dir("cli-bad");
  ASSERT_EQ(run_cli("study " + default_study() + " --quiet --out " + (dir / "out")).exit_code, 0);
  const std::string before_csv = slurp(dir.path() / "out/results.csv");
  const std::string before_json = slurp(dir.path() / "out/study.json");
  const auto before_time = fs::last_write_time(dir.path() / "out/results.csv");
  struct Case {
    const char* text;
    const char* message;
  };
  const Case cases[] = {
      {"{\"kind\": \"cone\", ", "malformed JSON"},
      {R"({"kind": "cone", "parameters": [{"path": "mach", "values": "2"}]})", "/parameters/0/values: must be an array"},
      {R"({"kind": "cone", "parametres": []})", "/parametres: unknown key 'parametres' (closest valid key: 'parameters'"},
      {R"({"kind": "cone", "parameters": [{"path": "mach", "range": {"from": 3, "to": 2, "step": 1}}]})", "/parameters/0/range: empty range"},
      {R"({"kind": "cone", "parameters": [{"path": "mach.x", "values": [2]}]})", "/parameters/0/path:"},
      {R"({"kind": "fins", "parameters": [{"path": "mach", "values": [2]}]})", "/base: kind 'fins' needs 'mach' in the base"},
      {R"({"kind": "cone", "base": {"half_angle_deg": 10}, "parameters": [{"path": "mach", "values": [2, 0.5]}]})",
       "/parameters/0/values/1: with mach = 0.5: /base/mach: value 0.5 is outside [1.00000001, 100]"},
      {R"({"kind": "cone", "base": {"half_angle_deg": 10}, "design": {"type": "monte_carlo", "samples": 5},
           "parameters": [{"path": "mach", "distribution": {"type": "choice", "values": [2, 3], "weights": [1, -1]}}]})",
       "/parameters/0/distribution/weights/1: a weight must be finite and >= 0"},
  };
  for (const auto& c : cases) {
    write_text(dir.path() / "bad.json", c.text);
    const auto r = run_cli("study " + (dir / "bad.json") + " --out " + (dir / "out"));
    EXPECT_EQ(r.exit_code, 2) << c.text;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.text;
    EXPECT_THAT(r.err, HasSubstr("spinfin: error: "));
  }
  EXPECT_EQ(slurp(dir.path() / "out/results.csv"), before_csv);
  EXPECT_EQ(slurp(dir.path() / "out/study.json"), before_json);
  EXPECT_EQ(fs::last_write_time(dir.path() / "out/results.csv"), before_time);
}

TEST(StudiesCli, OutputOfAnotherStudyOrTheSameWithoutResumeIsRefused) {
  TempDir dir("cli-refuse");
  write_text(dir.path() / "s.json", kConeStudy);
  ASSERT_EQ(run_cli("study " + default_study() + " --quiet --out " + (dir / "out")).exit_code, 0);
  const std::string before = slurp(dir.path() / "out/results.csv");
  auto r = run_cli("study " + (dir / "s.json") + " --quiet --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("holds results of a different study"));
  r = run_cli("study " + (dir / "s.json") + " --quiet --resume --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 2);  // --resume does not override a changed study
  r = run_cli("study " + default_study() + " --quiet --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("pass --resume"));
  r = run_cli("study " + default_study() + " --quiet --resume --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.err;  // complete already: nothing to do
  EXPECT_EQ(slurp(dir.path() / "out/results.csv"), before);
}

TEST(StudiesCli, ResumeAfterSigkillGivesTheUninterruptedCsv) {
  enable_test_evaluators();
  TempDir dir("cli-kill");
  // 600 samples of 5 ms each on 2 threads: ~1.5 s; killed after about a sixth of the rows, so a
  // stalled test process still kills it long before it ends.
  const char* slow = R"({"kind": "sleep", "base": {"sleep_ms": 5, "fail_below": 25},
    "parameters": [{"path": "x", "range": {"from": 0, "to": 599, "step": 1}}]})";
  const char* fast = R"({"kind": "sleep", "base": {"sleep_ms": 0, "fail_below": 25},
    "parameters": [{"path": "x", "range": {"from": 0, "to": 599, "step": 1}}]})";
  write_text(dir.path() / "slow.json", slow);
  write_text(dir.path() / "fast.json", fast);
  ASSERT_EQ(run_cli("study " + (dir / "fast.json") + " --quiet --out " + (dir / "reference")).exit_code, 0);

  const fs::path csv = dir.path() / "killed/results.csv";
  const pid_t pid = spawn_spinfin({"study", dir / "slow.json", "--quiet", "--threads", "2", "--out", dir / "killed"});
  ASSERT_GT(pid, 0);
  wait_for_lines(csv, 100);
  const int status = kill_and_reap(pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study finished before it was killed";
  const std::size_t rows_at_kill = lines_in(csv) - 1;
  // The killed run's lock file is still there; the kernel released its lock, so it must not
  // block the resume below.
  EXPECT_TRUE(fs::exists(dir.path() / "killed/.spinfin.lock"));
  EXPECT_GE(rows_at_kill, 99u);
  EXPECT_LT(rows_at_kill, 600u);

  // Simulate the worst moment of a crash as well: half a row written, no newline.
  { std::ofstream(csv, std::ios::app | std::ios::binary) << "99999,12"; }
  const auto r = run_cli("study " + (dir / "slow.json") + " --threads 2 --resume --out " + (dir / "killed"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("resuming"));
  // The kill changes nothing but timing: same bytes as the uninterrupted run (sleep_ms is not an
  // output, and rows 0..24 fail in both with the same message), each index exactly once.
  const std::string reference = slurp(dir.path() / "reference/results.csv");
  EXPECT_EQ(slurp(csv), reference);
  EXPECT_EQ(lines_in(csv), 601u);
}

}  // namespace
}  // namespace spinfin::test
