// `spinfin optimize` with a chance constraint, on the test-only `limit_state` kind (a linear limit
// state of normal loads, studies/kinds/limit_state_kind.cpp): load = z1 + 0.3 z2, failure when the
// capacity is below it, so P(failure) = Phi(-capacity / s), s = sqrt(1 + 0.09) = 1.044031, and the
// smallest capacity with P(failure) <= eps is s Phi^-1(1 - eps) in closed form.
//  - the growing sample sets find the closed-form optimum of the level they are optimized to;
//  - the certificate's design truly fails no more often than the target (closed form), its
//    failures are the fresh rows' and its bound their exact Clopper-Pearson bound;
//  - no certificate, or no feasible design: exit 1 with the reason; bad files: exit 2;
//  - the same bytes on 1 and 2 threads, and after a kill and --resume.
#include <signal.h>
#include <sys/wait.h>

#include <cmath>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "studies/design/random.hpp"
#include "studies/optimize/clopper_pearson.hpp"
#include "tests/studies/study_test_support.hpp"
#include "tests/support/cli_expect.hpp"
#include "tests/support/png.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;
using nlohmann::json;

const double kSigma = std::sqrt(1 + 0.3 * 0.3);  // of the load z1 + 0.3 z2

json limit_state_optimization() {
  enable_test_evaluators();
  return json::parse(R"({"name": "limit-state", "kind": "limit_state", "base": {"capacity": 3, "a1": 1, "a2": 0.3},
    "variables": [{"path": "capacity", "min": 0, "max": 6, "initial": 3}],
    "samples": {"parameters": [{"path": "z1", "distribution": {"type": "normal", "mean": 0, "std": 1}},
                               {"path": "z2", "distribution": {"type": "normal", "mean": 0, "std": 1}}],
                "design": {"type": "monte_carlo", "samples": 4096, "seed": 3}},
    "objective": {"minimize": "cost"},
    "constraints": [{"output": "failure", "probability_max": 0.05, "confidence": 0.95}],
    "chance": {"stages": [64, 256, 1024, 4096], "target_fraction": 0.5,
               "stratify": {"parameter": "z1", "tail_from": 0.8, "tail_fraction": 0.5}},
    "algorithm": "LN_COBYLA", "stop": {"max_evaluations": 60, "x_tolerance": 1e-6}})");
}

CliResult optimize(const TempDir& dir, const json& opt, const std::string& out, const std::string& extra = "") {
  write_text(dir.path() / (out + ".json"), opt.dump());
  return run_cli("optimize " + (dir / (out + ".json")) + " --out " + (dir / out) + " " + extra);
}

TEST(CliOptimizeChance, FindsTheClosedFormOptimumOfItsLevelAndCertifiesIt) {
  TempDir dir("opt-chance");
  const CliResult r = optimize(dir, limit_state_optimization(), "o", "--threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json best = json::parse(slurp(dir.path() / "o/best.json"));
  ASSERT_TRUE(best["certified"].get<bool>()) << best["certificate"].dump(1);
  const json& stages = best["stages"];
  ASSERT_GE(stages.size(), 4u);
  // The fourth stage (4096 draws, level 0.5 x 5 % = 2.5 %) optimizes the smoothed 2.5 %-quantile
  // of the margin to 0: its capacity is the 97.5 % quantile of the load, s Phi^-1(0.975) =
  // 2.046264. Tolerance: 3 standard errors of a plain Monte Carlo quantile of 4096 draws,
  // sqrt(q (1 - q) / n) / f(x_q) = 0.0436 (stratification only shrinks it); using the target 5 %
  // instead of the level (1.717) or unweighted stratified draws (the 2.5 % of a set whose half
  // lies in z1's top 20 %: about 2.5) would be caught.
  const double level_optimum = kSigma * studies::normal_quantile(0.975);
  EXPECT_NEAR(stages[3]["best_variables"]["capacity"].get<double>(), level_optimum, 3 * 0.0436) << stages.dump(1);
  EXPECT_EQ(stages[3]["levels"]["chance_failure"].get<double>(), 0.025);
  // Each stage starts where the one before ended (warm start): its first evaluation is there.
  const std::string history = slurp(dir.path() / "o/history.csv");
  EXPECT_EQ(history.substr(0, history.find('\n')),
            "stage,start,evaluation,capacity,objective,chance_failure,samples_not_ok,worst_sample,p_failure,failed_samples,"
            "max_violation,feasible,status,message");
  std::ostringstream warm;
  warm << "\n1,0,0," << stages[0]["best_variables"]["capacity"].get<double>();
  EXPECT_THAT(history, HasSubstr(warm.str().substr(0, 12)));

  // The certificate: the final design truly fails no more often than the target (closed form),
  // with the bound of its own fresh rows.
  const json& c = best["certificate"];
  const double capacity = best["best"]["variables"]["capacity"].get<double>();
  EXPECT_LE(studies::normal_cdf(-capacity / kSigma), 0.05) << capacity;
  EXPECT_EQ(c["target"], 0.05);
  EXPECT_EQ(c["confidence"], 0.95);
  EXPECT_EQ(c["method"], "clopper_pearson");
  std::stringstream rows(slurp(dir.path() / "o/certificate-samples.csv"));
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "sample,z1,z2,cost,load,failure_margin,failure,status,message");
  std::uint64_t n = 0, failures = 0;
  while (std::getline(rows, line)) ++n, failures += line.find(",true,") != std::string::npos ? 1 : 0;
  EXPECT_EQ(c["fresh_samples"].get<std::uint64_t>(), n);
  EXPECT_EQ(c["failures"].get<std::uint64_t>(), failures);
  // Three attempts allowed: each at 1 - 0.05 / 3 (Bonferroni), the bound of its own count.
  EXPECT_NEAR(c["confidence_per_attempt"].get<double>(), 1 - 0.05 / 3, 1e-15);
  EXPECT_EQ(c["upper_bound"].get<double>(), studies::clopper_pearson_upper(failures, n, 1 - 0.05 / 3));
  EXPECT_LE(c["upper_bound"].get<double>(), 0.05);
  EXPECT_NE(c["seed"], 3);  // never the optimized set's draws
  // The answer in words and units.
  EXPECT_THAT(r.err, HasSubstr("  capacity = "));
  EXPECT_THAT(r.err, HasSubstr("a draw fails when: failure is true"));
  EXPECT_THAT(r.err, HasSubstr("target 5 %: certified"));
  // The picture's design space states the certificate (best.json's numbers) and puts the best
  // design on the objective-against-capacity curve.
  ASSERT_EQ(run_cli("plot " + (dir / "o")).exit_code, 0);
  const CliResult facts = run_command("/usr/bin/python3 " + source_path("tools/report/figure_facts.py") + " " + (dir / "o"));
  ASSERT_EQ(facts.exit_code, 0) << facts.err;
  const json space = json::parse(facts.out)[0]["panels"][0];
  const json& cert = best["certificate"];
  char bound[64];
  std::snprintf(bound, sizeof bound, "%.3g %%", 100 * cert["upper_bound"].get<double>());
  EXPECT_THAT(space["title"].get<std::string>(),
              HasSubstr(std::string("certificate: P(failure) \u2264 ") + bound + " at 95 % confidence (" +
                        std::to_string(cert["failures"].get<int>()) + " failures in " +
                        std::to_string(cert["fresh_samples"].get<int>()) + " fresh draws); target 5 %: certified"));
  EXPECT_EQ(space["series"]["best design"][0][0], best["best"]["variables"]["capacity"]);
}

TEST(CliOptimizeChance, WithoutACertificateItSaysSoAndExitsOne) {
  TempDir dir("opt-chance-uncertified");
  json opt = limit_state_optimization();
  // Optimized at the target itself, with one attempt: the design fails about 5 % of the fresh
  // draws, whose exact bound then lies above 5 %.
  opt["chance"]["target_fraction"] = 1;
  opt["chance"]["certificate"] = {{"max_attempts", 1}, {"samples", 400}};
  const CliResult r = optimize(dir, opt, "u", "--threads 2");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("NOT certified"));
  EXPECT_THAT(r.err, HasSubstr("all 1 certificate attempts failed"));
  const json best = json::parse(slurp(dir.path() / "u/best.json"));
  EXPECT_FALSE(best["certified"].get<bool>());
  EXPECT_FALSE(best["certificate"]["certified"].get<bool>());
  EXPECT_GT(best["certificate"]["upper_bound"].get<double>(), 0.05);
  EXPECT_EQ(best["certificate"]["fresh_samples"], 400);
}

// A failed certificate starts a new round: a stage on twice the draws at half the level,
// warm-started, and the next attempt on the next fresh set, twice as large.
TEST(CliOptimizeChance, AFailedCertificateEnlargesTheSetAndTriesAgain) {
  TempDir dir("opt-chance-rounds");
  json opt = limit_state_optimization();
  opt["chance"]["target_fraction"] = 1;  // the first design sits at the target: its certificate fails
  opt["chance"]["certificate"] = {{"samples", 400}, {"max_attempts", 3}};
  const CliResult r = optimize(dir, opt, "r", "--threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json best = json::parse(slurp(dir.path() / "r/best.json"));
  const json& attempts = best["certificate"]["attempts"];
  ASSERT_GE(attempts.size(), 2u) << attempts.dump(1);
  EXPECT_FALSE(attempts[0]["certified"].get<bool>());
  EXPECT_GT(attempts[0]["upper_bound"].get<double>(), 0.05);
  EXPECT_EQ(attempts[0]["fresh_samples"], 400);
  EXPECT_EQ(attempts[1]["fresh_samples"], 800);
  EXPECT_EQ(attempts[1]["seed"].get<int>(), attempts[0]["seed"].get<int>() + 1);
  const json& stages = best["stages"];
  ASSERT_EQ(stages.size(), 4u + attempts.size() - 1);
  EXPECT_EQ(stages[4]["round"], 1);
  EXPECT_EQ(stages[4]["samples"], 8192);
  EXPECT_EQ(stages[4]["levels"]["chance_failure"].get<double>(), 0.025);
  // The first design: the 5 % quantile of the load, s Phi^-1(0.95) = 1.7173 (3 plain standard
  // errors of 4096 draws at 5 %: 3 x 0.0345), which fails about 5 % of the fresh draws; the certified
  // one of round 1 sits near the 2.5 % quantile and truly fails less than the target.
  EXPECT_NEAR(stages[3]["best_variables"]["capacity"].get<double>(), kSigma * studies::normal_quantile(0.95), 3 * 0.0345);
  const double capacity = best["best"]["variables"]["capacity"].get<double>();
  EXPECT_EQ(capacity, stages.back()["best_variables"]["capacity"].get<double>());
  EXPECT_LE(studies::normal_cdf(-capacity / kSigma), 0.05);
  EXPECT_TRUE(best["certified"].get<bool>());
  EXPECT_EQ(best["certificate"]["fresh_flights"].get<int>(), 1200);
}

TEST(CliOptimizeChance, AnInfeasibleOptimizationExitsOne) {
  TempDir dir("opt-chance-infeasible");
  json opt = limit_state_optimization();
  opt["variables"][0]["max"] = 1;  // P(failure) >= Phi(-1 / 1.044) = 17 % everywhere
  opt["variables"][0]["initial"] = 1;
  const CliResult r = optimize(dir, opt, "i");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("no feasible design"));
  const json best = json::parse(slurp(dir.path() / "i/best.json"));
  EXPECT_FALSE(best["feasible"].get<bool>());
  EXPECT_TRUE(best["certificate"].is_null());
  EXPECT_EQ(best["stages"].size(), 4u);  // an earlier stage only warm-starts the next: the last decides
  EXPECT_THAT(best["note"].get<std::string>(), HasSubstr("no design meets the chance constraints on the 4096 draws of stage 3"));
}

TEST(CliOptimizeChance, SameBytesOnOneAndTwoThreads) {
  TempDir dir("opt-chance-threads");
  const json opt = limit_state_optimization();
  ASSERT_EQ(optimize(dir, opt, "t1", "--quiet --threads 1").exit_code, 0);
  ASSERT_EQ(optimize(dir, opt, "t2", "--quiet --threads 2").exit_code, 0);
  for (const char* f : {"history.csv", "best.json", "optimization.json", "certificate-samples.csv"})
    EXPECT_EQ(slurp(dir.path() / "t1" / f), slurp(dir.path() / "t2" / f)) << f;
}

TEST(CliOptimizeChance, ResumeAfterAKillGivesTheBytesOfAnUninterruptedRun) {
  TempDir dir("opt-chance-resume");
  json opt = limit_state_optimization();
  opt["base"]["sleep_ms"] = 0.05;  // ~50 ms per candidate of the 1024-draw stage on 1 thread
  ASSERT_EQ(optimize(dir, opt, "reference", "--quiet --threads 2").exit_code, 0);
  write_text(dir.path() / "o.json", opt.dump());
  const std::filesystem::path history = dir.path() / "run/history.csv";
  const pid_t pid = spawn_spinfin({"optimize", dir / "o.json", "--quiet", "--threads", "1", "--out", dir / "run"});
  ASSERT_GT(pid, 0);
  wait_for_lines(history, 20);
  const int status = kill_and_reap(pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed";
  const CliResult resumed = run_cli("optimize " + (dir / "o.json") + " --quiet --threads 2 --resume --out " + (dir / "run"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  for (const char* f : {"history.csv", "best.json", "optimization.json", "certificate-samples.csv"})
    EXPECT_EQ(slurp(dir.path() / "run" / f), slurp(dir.path() / "reference" / f)) << f;
}

// The trade curve: one certified run per target, each in its own folder, summarized in
// tradeoff.csv. A second, numeric chance constraint (load <= 3, violated with probability
// Phi(-3 / 1.044) = 0.2 % whatever the design) never binds; its peak over each certificate's
// fresh draws is the curve's max_load column.
TEST(CliOptimizeChance, ASweepOfTargetsIsTheTradeCurve) {
  TempDir dir("opt-chance-sweep");
  json opt = limit_state_optimization();
  opt["samples"]["design"]["samples"] = 1024;
  opt["chance"]["stages"] = {64, 1024};
  opt["chance"]["sweep"] = {0.2, 0.1, 0.05};
  opt["constraints"].push_back({{"output", "load"}, {"max", 3}, {"probability_max", 0.05}});
  const CliResult r = optimize(dir, opt, "s", "--threads 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("3 of 3 targets certified"));
  std::stringstream csv(slurp(dir.path() / "s/tradeoff.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "target,certified,capacity,max_cost,upper_bound,failures,fresh_samples,max_load,note");
  double previous = 0;
  for (const double target : {0.2, 0.1, 0.05}) {
    ASSERT_TRUE(std::getline(csv, line));
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) f.push_back(cell);
    ASSERT_GE(f.size(), 8u) << line;
    EXPECT_EQ(std::stod(f[0]), target);
    EXPECT_EQ(f[1], "true") << line;
    const double capacity = std::stod(f[2]);
    EXPECT_GT(capacity, previous) << "a smaller risk needs a larger capacity";
    previous = capacity;
    EXPECT_LE(studies::normal_cdf(-capacity / kSigma), target) << line;  // the closed-form probability
    EXPECT_LE(std::stod(f[4]), target);
    // Each point is its own run, with its files; the row is its best.json and certificate rows.
    std::ostringstream folder;
    folder << "s/target-" << target;
    const json best = json::parse(slurp(dir.path() / folder.str() / "best.json"));
    EXPECT_EQ(best["best"]["variables"]["capacity"].get<double>(), capacity);
    EXPECT_EQ(best["certificate"]["target"].get<double>(), target);
    std::stringstream rows(slurp(dir.path() / folder.str() / "certificate-samples.csv"));
    std::getline(rows, line);
    double peak = -1e300;
    for (std::string row; std::getline(rows, row);) {
      std::stringstream cells(row);
      std::string cell;
      for (int k = 0; k < 5; ++k) std::getline(cells, cell, ',');  // sample, z1, z2, cost, load
      peak = std::max(peak, std::stod(cell));
    }
    EXPECT_EQ(std::stod(f[7]), peak);
  }
  const CliResult plot = run_cli("plot " + (dir / "s"));
  ASSERT_EQ(plot.exit_code, 0) << plot.err;
  EXPECT_EQ(plot.out, (dir / "s/tradeoff.png") + "\n");
  EXPECT_GT(read_png(dir.path() / "s/tradeoff.png").width, 500u);
  // The same sweep again: refused without --resume, unchanged with it.
  EXPECT_EQ(optimize(dir, opt, "s", "--quiet").exit_code, 2);
  const std::string before = slurp(dir.path() / "s/tradeoff.csv");
  ASSERT_EQ(optimize(dir, opt, "s", "--quiet --resume").exit_code, 0);
  EXPECT_EQ(slurp(dir.path() / "s/tradeoff.csv"), before);
}

TEST(CliOptimizeChance, BadChanceConstraintsAreOneLineErrors) {
  TempDir dir("opt-chance-bad");
  const auto refused = [&](const json& opt, const std::string& mention) {
    write_text(dir.path() / "bad.json", opt.dump());
    expect_usage_error("optimize " + (dir / "bad.json") + " --out " + (dir / "never"), {mention});
  };
  json o = limit_state_optimization();
  o["constraints"][0]["probability_max"] = 1.5;
  refused(o, "/constraints/0/probability_max: must lie in (0, 1)");
  o = limit_state_optimization();
  o["constraints"][0]["min"] = 0;
  refused(o, "/constraints/0: 'failure' is true/false: a draw fails when it is true; leave out 'min' and 'max'");
  o = limit_state_optimization();
  o["constraints"][0] = {{"output", "failure_margin"}, {"probability_max", 0.05}};
  refused(o, "/constraints/0: give exactly one of 'min' (a draw fails below it) and 'max' (above it)");
  o = limit_state_optimization();
  o["chance"]["stages"] = {64, 256};
  refused(o, "/chance/stages: the last stage is the whole sample set: samples.design.samples (4096)");
  o = limit_state_optimization();
  o["samples"]["design"]["type"] = "latin_hypercube";
  refused(o, "/samples/design/type: chance constraints need independent draws");
  o = limit_state_optimization();
  o["chance"]["certificate"] = {{"seed", 3}};
  refused(o, "/chance/certificate/seed: the fresh sets (seeds 3 to 5, one per attempt) need a seed other than the optimized set's (3)");
  o = limit_state_optimization();
  o["chance"]["stratify"]["parameter"] = "z3";
  refused(o, "/chance/stratify/parameter: 'z3' is not a parameter of the sample set (closest: 'z1')");
  o = limit_state_optimization();
  o["chance"]["sweep"] = {0.05, 0.1};
  refused(o, "/chance/sweep/1: the targets must decrease");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "never"));
}

}  // namespace
}  // namespace spinfin::test
