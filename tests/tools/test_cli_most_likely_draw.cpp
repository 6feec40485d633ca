// The most likely lock-in draw (issue 28 item 3): DIR/most-likely-draws.json names, among the
// rows that lock in, the one nearest the nominal in standard-normal space. Checked against a
// second computation from results.csv: each parameter's z through Boost.Math's normal quantile
// (uniform: Phi^-1((x - a) / (b - a)); normal: (x - mu) / sigma; truncated normal: Phi^-1 of its
// renormalised CDF), the argmin of sum z^2 over the locked-in rows.
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include <boost/math/distributions/normal.hpp>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

double z_of(const json& d, double x) {
  const boost::math::normal unit;
  const std::string type = d["type"];
  if (type == "normal") return (x - d["mean"].get<double>()) / d["std"].get<double>();
  if (type == "uniform") return boost::math::quantile(unit, (x - d["min"].get<double>()) / (d["max"].get<double>() - d["min"].get<double>()));
  const boost::math::normal n(d["mean"].get<double>(), d["std"].get<double>());
  const double lo = boost::math::cdf(n, d["min"].get<double>()), hi = boost::math::cdf(n, d["max"].get<double>());
  return boost::math::quantile(unit, (boost::math::cdf(n, x) - lo) / (hi - lo));
}

TEST(CliMostLikelyDraw, IsTheLockedInRowNearestTheNominalInStandardNormalSpace) {
  TempDir dir("most-likely");
  json study = json::parse(slurp(source_path("configs/studies/dispersion.json")));
  study["base"] = source_path("configs/scenarios/linear-reentry-demo.json");
  study["design"]["samples"] = 80;
  write_text(dir.path() / "s.json", study.dump());
  const auto r = run_cli("study " + (dir / "s.json") + " --threads 2 --out " + (dir / "mc"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json draws = json::parse(slurp(dir.path() / "mc/most-likely-draws.json"));
  // The second computation, from results.csv.
  std::istringstream in(slurp(dir.path() / "mc/results.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream h(line);
    for (std::string c; std::getline(h, c, ',');) header.push_back(c);
  }
  const auto column = [&](const std::string& name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  const auto lock_in = column("lock_in");
  double best = HUGE_VAL;
  long best_sample = -1;
  int locked = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    if (f[static_cast<std::size_t>(lock_in)] != "true") continue;
    ++locked;
    double sq = 0.0;
    for (std::size_t p = 0; p < study["parameters"].size(); ++p) {
      const double z = z_of(study["parameters"][p]["distribution"], std::stod(f[1 + p]));
      sq += z * z;
    }
    if (sq < best) best = sq, best_sample = std::stol(f[0]);
  }
  ASSERT_GT(locked, 2) << "the demo's dispersion locks in on some draws";
  ASSERT_TRUE(draws.contains("lock_in"));
  EXPECT_EQ(draws["lock_in"]["sample"].get<long>(), best_sample);
  EXPECT_NEAR(draws["lock_in"]["distance_sigma"].get<double>(), std::sqrt(best), 1e-9);
  EXPECT_EQ(draws["lock_in"]["rows_with_outcome"].get<int>(), locked);
  EXPECT_EQ(draws["lock_in"]["parameters"].size(), study["parameters"].size());
  // The terminal names it with the command that flies it again, and that command works.
  EXPECT_THAT(r.err, HasSubstr("most likely lock_in draw: sample " + std::to_string(best_sample)));
  const std::string again = draws["lock_in"]["command"].get<std::string>().substr(std::string("spinfin ").size());
  const auto flown = run_cli(again);
  ASSERT_EQ(flown.exit_code, 0) << flown.err;
  const json summary = json::parse(slurp(dir.path() / ("mc/sample-" + std::to_string(best_sample) + "/summary.json")));
  EXPECT_TRUE(summary["lock_in"].get<bool>());
}

}  // namespace
}  // namespace spinfin::test
