// `mpirun -n R spinfin study` (issue 16): the MPI plugin, the master-worker run through real MPI
// processes, and their failure modes. Built only with -DSPINFIN_MPI=ON (tools/build.sh turns it
// on where Open MPI is installed); the same master and workers are tested without MPI in
// tests/studies/run/test_distributed.cpp.
#ifdef SPINFIN_MPI_TESTS

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// As root (CI), Open MPI wants both variables; one TBB thread per rank, ranks oversubscribed.
// In the sanitizer build (tools/sanitize.sh) leak checks are off for the MPI processes only:
// Open MPI unloads its components at MPI_Finalize, so what they keep shows as leaks from unknown
// modules that no suppression can name. spinfin's side of the MPI run keeps every other check,
// and the same master and workers run leak-checked in tests/studies/run/test_distributed.cpp.
const std::string kMpiEnv = std::string("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1") +
#ifdef __SANITIZE_ADDRESS__
                            " ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:abort_on_error=1"
#endif
                            "";

CliResult mpirun(int ranks, const std::string& args) {
  return run_command("env " + kMpiEnv + " XDG_CACHE_HOME=" + (fs::temp_directory_path() / "spinfin-test-cache").string() +
                     " mpirun --oversubscribe -n " + std::to_string(ranks) + " " + SPINFIN_EXE + " " + args);
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// 3000 Monte Carlo cone solutions: each row depends on its index through its draw.
const char* kConeStudy = R"({"kind": "cone", "design": {"type": "monte_carlo", "samples": 3000, "seed": 5},
  "parameters": [{"path": "mach", "distribution": {"type": "uniform", "min": 1.5, "max": 15}},
                 {"path": "half_angle_deg", "distribution": {"type": "uniform", "min": 1, "max": 45}}]})";

TEST(CliMpi, StudyOnOneToFourRanksIsByteIdenticalToTheSerialRun) {
  TempDir dir("mpi-identical");
  write_text(dir.path() / "s.json", kConeStudy);
  ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --out " + (dir / "serial")).exit_code, 0);
  const std::string reference = slurp(dir.path() / "serial/results.csv");
  for (int ranks = 1; ranks <= 4; ++ranks) {
    const std::string out = dir / ("ranks" + std::to_string(ranks));
    const auto r = mpirun(ranks, "study " + (dir / "s.json") + " --threads 1 --out " + out);
    ASSERT_EQ(r.exit_code, 0) << ranks << " ranks: " << r.err;
    EXPECT_EQ(slurp(out + "/results.csv"), reference) << ranks << " ranks";
    EXPECT_EQ(slurp(out + "/study.json"), slurp(dir.path() / "serial/study.json"));
    // Progress and summary from rank 0 only: the closing progress line and one summary line. A
    // slow machine may add timed "progress:" lines (one every few seconds): they are not counted.
    std::istringstream lines(r.err);
    std::size_t counted = 0;
    for (std::string line; std::getline(lines, line);) counted += line.rfind("progress: ", 0) != 0;
    EXPECT_EQ(counted, 2u) << r.err;
    EXPECT_EQ(occurrences(r.err, "done: 3000/3000 rows"), 1u) << r.err;
    EXPECT_EQ(occurrences(r.err, "results.csv: 3000 rows"), 1u) << r.err;
  }
}

TEST(CliMpi, ASobolStudyOnTwoRanksWritesTheSerialSensitivityIndices) {
  TempDir dir("mpi-sobol");
  write_text(dir.path() / "s.json", R"({"kind": "ishigami", "design": {"type": "sobol", "samples": 128, "seed": 2},
    "parameters": [{"path": "x1", "distribution": {"type": "uniform", "min": -3.14, "max": 3.14}},
                   {"path": "x2", "distribution": {"type": "uniform", "min": -3.14, "max": 3.14}},
                   {"path": "x3", "distribution": {"type": "uniform", "min": -3.14, "max": 3.14}}]})");
  ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --out " + (dir / "serial")).exit_code, 0);
  const auto r = mpirun(2, "study " + (dir / "s.json") + " --quiet --threads 1 --out " + (dir / "mpi"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir.path() / "mpi/results.csv"), slurp(dir.path() / "serial/results.csv"));
  EXPECT_EQ(slurp(dir.path() / "mpi/sensitivity.csv"), slurp(dir.path() / "serial/sensitivity.csv"));
  EXPECT_FALSE(slurp(dir.path() / "serial/sensitivity.csv").empty());
}

TEST(CliMpi, AKilledRankEndsTheJobNonZeroAndTheFolderResumes) {
  enable_test_evaluators();
  TempDir dir("mpi-killed");
  write_text(dir.path() / "s.json", R"({"kind": "sleep", "base": {"sleep_ms": 3},
    "parameters": [{"path": "x", "range": {"from": 0, "to": 999, "step": 1}}]})");
  ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --out " + (dir / "serial")).exit_code, 0);
  const std::string csv = dir / "d/results.csv";
  const pid_t job = ::fork();
  if (job == 0) {
    const std::string command = "exec env " + kMpiEnv + " SPINFIN_TEST_EVALUATORS=1 mpirun --oversubscribe -n 3 " +
                                SPINFIN_EXE + " study " + (dir / "s.json") + " --quiet --threads 1 --out " + (dir / "d") +
                                " >/dev/null 2>&1";
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  wait_for_lines(csv, 100);
  // The worker ranks are mpirun's children; kill one without warning.
  const auto children = run_command("pgrep -n -P " + std::to_string(job) + " -f 'spinfin study'");
  ASSERT_EQ(children.exit_code, 0) << "no rank found";
  ::kill(std::stoi(children.out), SIGKILL);
  int status = 0;
  ::waitpid(job, &status, 0);
  EXPECT_FALSE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the job went on without a rank";
  EXPECT_LT(lines_in(csv), 1001u);
  // Resumed by a single process, then checked against the serial run.
  const auto r = run_cli("study " + (dir / "s.json") + " --quiet --resume --out " + (dir / "d"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(csv), slurp(dir.path() / "serial/results.csv"));
}

TEST(CliMpi, ErrorsAreReportedOnceAndOtherCommandsAreRefused) {
  TempDir dir("mpi-errors");
  write_text(dir.path() / "s.json", kConeStudy);
  ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --out " + (dir / "d")).exit_code, 0);
  const std::string before = slurp(dir.path() / "d/results.csv");
  // A folder of a finished run without --resume: refused by rank 0, the workers stop, exit 2.
  auto r = mpirun(3, "study " + (dir / "s.json") + " --quiet --out " + (dir / "d"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(occurrences(r.err, "spinfin: error:"), 1u) << r.err;
  EXPECT_THAT(r.err, HasSubstr("spinfin: error: --out " + (dir / "d")));
  EXPECT_EQ(slurp(dir.path() / "d/results.csv"), before);
  // A bad study file: every rank reads it, rank 0 says so.
  write_text(dir.path() / "bad.json", R"({"kind": "cone", "parameters": [{"path": "mach", "values": [0.5]}]})");
  r = mpirun(2, "study " + (dir / "bad.json") + " --quiet --out " + (dir / "bad"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(occurrences(r.err, "spinfin: error: "), 1u) << r.err;
  // Commands that do not spread over ranks would run R times: refused.
  r = mpirun(2, "fly " + source_path("configs/scenarios/linear-reentry-demo.json") + " --out " + (dir / "fly"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("under mpirun only `spinfin study` and `spinfin optimize` spread over the ranks"));
  EXPECT_FALSE(fs::exists(dir.path() / "fly"));
  // One rank is an ordinary run.
  r = mpirun(1, "cone --mach 3 --half-angle 10");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("shock_angle_deg"));
}

TEST(CliMpi, NoticesAreSaidOnceForTheJob) {
  // A renamed key (docs/names.md) in the vehicle and an old output name: every rank parses the
  // study, rank 0 alone says the notices (studies/spec/notice.hpp, silenced on the others).
  TempDir dir("mpi-notices");
  nlohmann::json v = nlohmann::json::parse(slurp(source_path("configs/vehicles/paper-blunt-two-fin.json")));
  v["cg_offset_m"] = 0.001;
  const nlohmann::json study = {{"kind", "fins"},
                                {"base", {{"mach", 8}, {"alpha_deg", 4}, {"vehicle", v}}},
                                {"parameters", {{{"path", "alpha_deg"}, {"values", {0, 4, 8, 12}}}}},
                                {"outputs", {"cl_cant", "cn_pitch"}}};
  write_text(dir.path() / "s.json", study.dump());
  const auto r = mpirun(3, "study " + (dir / "s.json") + " --quiet --threads 1 --out " + (dir / "d"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(occurrences(r.err, "spinfin: note: vehicle key 'cg_offset_m' is now 'cg_offset_y_m'"), 1u) << r.err;
  EXPECT_EQ(occurrences(r.err, "spinfin study: note: /outputs/1: output 'cn_pitch' is now 'cm_pitch'"), 1u) << r.err;
}

TEST(CliMpi, OptimizeSpreadsEachCandidatesSamplesAndDecidesAsOneProcessDoes) {
  // The test-only Rosenbrock kind over a 6-draw sample set and an 8-draw fresh check: every
  // candidate's batch goes out to the workers, the rows come back in order.
  enable_test_evaluators();
  TempDir dir("mpi-optimize");
  write_text(dir.path() / "o.json", R"({"name": "rosenbrock-mpi", "kind": "rosenbrock", "base": {"x": 0, "y": 0},
    "variables": [{"path": "x", "min": -2, "max": 2, "initial": -1.2}, {"path": "y", "min": -2, "max": 2, "initial": 1}],
    "objective": {"minimize": "rosenbrock"}, "constraints": [{"output": "disk", "max": 1}],
    "algorithm": "LN_COBYLA", "stop": {"max_evaluations": 40},
    "samples": {"parameters": [{"path": "shift", "distribution": {"type": "uniform", "min": -0.1, "max": 0.1}}],
                "design": {"type": "monte_carlo", "samples": 6, "seed": 1},
                "fresh_design": {"type": "monte_carlo", "samples": 8, "seed": 2}}})");
  ASSERT_EQ(run_cli("optimize " + (dir / "o.json") + " --quiet --out " + (dir / "single")).exit_code, 0);
  const auto r = mpirun(3, "optimize " + (dir / "o.json") + " --quiet --threads 1 --out " + (dir / "mpi"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* file : {"history.csv", "best.json", "fresh-samples.csv"})
    EXPECT_EQ(slurp(dir.path() / "mpi" / file), slurp(dir.path() / "single" / file)) << file;
  EXPECT_GT(lines_in(dir.path() / "mpi/history.csv"), 20u);  // COBYLA stops after 32 evaluations
}

// A chance-constrained run under MPI: each stage's candidate batches and each certificate's fresh
// set go out to the workers; the files are those of one process.
TEST(CliMpi, ChanceConstrainedRunIsTheSingleProcessRun) {
  enable_test_evaluators();
  TempDir dir("mpi-chance");
  write_text(dir.path() / "o.json", R"({"name": "limit-state-mpi", "kind": "limit_state", "base": {"capacity": 3, "a1": 1, "a2": 0.3},
    "variables": [{"path": "capacity", "min": 0, "max": 6, "initial": 3}],
    "samples": {"parameters": [{"path": "z1", "distribution": {"type": "normal", "mean": 0, "std": 1}},
                               {"path": "z2", "distribution": {"type": "normal", "mean": 0, "std": 1}}],
                "design": {"type": "monte_carlo", "samples": 256, "seed": 3}},
    "objective": {"minimize": "cost"},
    "constraints": [{"output": "failure", "probability_max": 0.05}],
    "chance": {"stages": [64, 256], "target_fraction": 0.5,
               "stratify": {"parameter": "z1", "tail_from": 0.8, "tail_fraction": 0.5}},
    "algorithm": "LN_COBYLA", "stop": {"max_evaluations": 30, "x_tolerance": 1e-6}})");
  ASSERT_EQ(run_cli("optimize " + (dir / "o.json") + " --quiet --out " + (dir / "single")).exit_code, 0);
  const auto r = mpirun(3, "optimize " + (dir / "o.json") + " --quiet --threads 1 --out " + (dir / "mpi"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* file : {"history.csv", "best.json", "optimization.json", "certificate-samples.csv"})
    EXPECT_EQ(slurp(dir.path() / "mpi" / file), slurp(dir.path() / "single" / file)) << file;
}

}  // namespace
}  // namespace spinfin::test

#endif  // SPINFIN_MPI_TESTS
