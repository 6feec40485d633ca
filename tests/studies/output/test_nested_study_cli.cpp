// A nested study end to end through the real executable: one row per (outer, inner) pair with
// both indices, summary.csv checked against the rows it summarises (counts, probabilities,
// Wilson intervals, statistics, worst sample), the same bytes for 1 and 2 threads, after a
// resume, and from merged shards.
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

// Outer grid: threshold 2, 5, 8 (3 points); inner Monte Carlo: x uniform on [0, 10], 40 draws;
// x < 1 throws (status error: not counted), x_above is x > threshold.
const char* kNested = R"({"name": "nested", "kind": "sleep", "base": {"fail_below": 1, "threshold": 0},
  "parameters": [{"path": "threshold", "values": [2, 5, 8]}],
  "design": {"type": "grid", "inner": {"type": "monte_carlo", "samples": 40, "seed": 7,
    "parameters": [{"path": "x", "distribution": {"type": "uniform", "min": 0, "max": 10}}],
    "quantiles": [0.1, 0.5], "worst": {"output": "x_squared", "sense": "max"}}}})";

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(slurp(p));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

std::map<std::string, std::size_t> index_of(const std::vector<std::string>& header) {
  std::map<std::string, std::size_t> m;
  for (std::size_t k = 0; k < header.size(); ++k) m[header[k]] = k;
  return m;
}

TEST(NestedStudyCli, SummaryAggregatesEachOuterPointsInnerRows) {
  enable_test_evaluators();
  TempDir dir("nested-cli");
  write_text(dir.path() / "s.json", kNested);
  const auto r = run_cli("study " + (dir / "s.json") + " --quiet --threads 1 --out " + (dir / "one"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto results = read_csv(dir.path() / "one/results.csv");
  ASSERT_EQ(results.size(), 1u + 3 * 40);
  EXPECT_EQ(results[0], (std::vector<std::string>{"sample", "outer_sample", "inner_sample", "threshold", "x",
                                                  "x_squared", "x_above", "status", "message"}));
  const auto summary = read_csv(dir.path() / "one/summary.csv");
  ASSERT_EQ(summary.size(), 4u);
  const auto col = index_of(summary[0]);
  for (const char* c : {"outer_sample", "threshold", "inner_samples", "ok_samples", "flagged_samples", "mean_x_squared", "min_x_squared",
                        "max_x_squared", "q10_x_squared", "q50_x_squared", "x_above_count", "x_above_count_ok", "x_above_probability",
                        "x_above_probability_low", "x_above_probability_high", "worst_sample", "worst_inner_sample"})
    EXPECT_TRUE(col.count(c)) << c << " missing from summary.csv";
  const double z = 1.959963984540054;
  for (std::size_t o = 0; o < 3; ++o) {
    // Recount from results.csv: the rows of outer point o are samples 40 o ... 40 o + 39.
    std::size_t ok = 0, above = 0, worst = 0;
    double sum = 0, largest = -1;
    for (std::size_t j = 0; j < 40; ++j) {
      const auto& row = results[1 + 40 * o + j];
      EXPECT_EQ(row[1], std::to_string(o));
      EXPECT_EQ(row[2], std::to_string(j));
      EXPECT_EQ(row[4], results[1 + j][4]) << "inner draw " << j << " differs between outer points";
      if (row[7] != "ok") continue;
      ++ok;
      above += row[6] == "true";
      const double x2 = std::stod(row[5]);
      sum += x2;
      if (x2 > largest) largest = x2, worst = 40 * o + j;
    }
    const auto& s = summary[1 + o];
    EXPECT_EQ(s[col.at("outer_sample")], std::to_string(o));
    EXPECT_EQ(s[col.at("threshold")], std::vector<std::string>({"2", "5", "8"})[o]);
    EXPECT_EQ(s[col.at("inner_samples")], "40");
    EXPECT_EQ(s[col.at("ok_samples")], std::to_string(ok));
    EXPECT_LT(ok, 40u) << "some draws fall below fail_below and must not count";
    EXPECT_EQ(s[col.at("flagged_samples")], "0");  // the sleep kind flags nothing
    EXPECT_EQ(s[col.at("x_above_count")], std::to_string(above));
    EXPECT_EQ(s[col.at("x_above_count_ok")], std::to_string(above));
    // No status column of its own: an outcome is decided in valid flow where the row is ok.
    EXPECT_EQ(s[col.at("x_above_decided_ok")], std::to_string(ok));
    EXPECT_EQ(s[col.at("x_above_decided_not_ok")], "0");
    const double n = static_cast<double>(ok), p = static_cast<double>(above) / n;
    EXPECT_NEAR(std::stod(s[col.at("x_above_probability")]), p, 1e-15);
    const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
    const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
    EXPECT_NEAR(std::stod(s[col.at("x_above_probability_low")]), centre - half, 1e-12);
    EXPECT_NEAR(std::stod(s[col.at("x_above_probability_high")]), centre + half, 1e-12);
    EXPECT_NEAR(std::stod(s[col.at("mean_x_squared")]), sum / n, 1e-12 * sum / n);
    EXPECT_EQ(std::stod(s[col.at("max_x_squared")]), largest);
    EXPECT_EQ(s[col.at("worst_sample")], std::to_string(worst));
    EXPECT_EQ(s[col.at("worst_inner_sample")], std::to_string(worst - 40 * o));
  }
  // The probability falls with the threshold: x uniform on [0, 10].
  EXPECT_GT(std::stod(summary[1][col.at("x_above_probability")]), std::stod(summary[3][col.at("x_above_probability")]));

  // Two threads, a resume of a cut run, and four merged shards: the same bytes.
  ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --threads 2 --out " + (dir / "two")).exit_code, 0);
  EXPECT_EQ(slurp(dir.path() / "two/results.csv"), slurp(dir.path() / "one/results.csv"));
  EXPECT_EQ(slurp(dir.path() / "two/summary.csv"), slurp(dir.path() / "one/summary.csv"));
  fs::copy(dir.path() / "one", dir.path() / "cut", fs::copy_options::recursive);
  const std::string all = slurp(dir.path() / "one/results.csv");
  write_text(dir.path() / "cut/results.csv", all.substr(0, all.find("\n57,") + 6));  // row 57 torn
  fs::remove(dir.path() / "cut/summary.csv");
  ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --resume --out " + (dir / "cut")).exit_code, 0);
  EXPECT_EQ(slurp(dir.path() / "cut/summary.csv"), slurp(dir.path() / "one/summary.csv"));
  std::string parts;
  for (const char* shard : {"0/4", "1/4", "2/4", "3/4"}) {  // 30 rows each: shards cut outer points
    const std::string out = dir / ("part" + std::string(1, shard[0]));
    ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --shard " + shard + " --out " + out).exit_code, 0);
    EXPECT_FALSE(fs::exists(fs::path(out) / "summary.csv")) << "a shard holds part of an outer point";
    parts += " " + out;
  }
  const auto m = run_cli("merge" + parts + " --out " + (dir / "merged"));
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(slurp(dir.path() / "merged/results.csv"), slurp(dir.path() / "one/results.csv"));
  EXPECT_EQ(slurp(dir.path() / "merged/summary.csv"), slurp(dir.path() / "one/summary.csv"));
}

}  // namespace
}  // namespace spinfin::test
