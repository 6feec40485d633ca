// `spinfin study` with a sobol design writes DIR/sensitivity.csv (issue 28): the first-order and
// total Sobol' indices of the Ishigami function and of the Sobol' g-function agree with their
// closed forms within the bootstrap intervals, and the files are the same bytes on 1 and 2
// threads, after a resume of a torn results.csv and from merged shards.
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

// "x3" (appended: GCC 12's -Wrestrict misreads `"x" + std::to_string(i)`).
std::string indexed(const char* prefix, int i) {
  std::string name = prefix;
  name += std::to_string(i);
  return name;
}

struct Index {
  double first, first_low, first_high, total, total_low, total_high;
};

std::map<std::string, Index> read_indices(const fs::path& csv) {
  std::map<std::string, Index> out;
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "output,parameter,first_order,first_order_low,first_order_high,total,total_low,total_high,base_points");
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    out[f[1]] = {std::stod(f[2]), std::stod(f[3]), std::stod(f[4]), std::stod(f[5]), std::stod(f[6]), std::stod(f[7])};
  }
  return out;
}

json uniform(const std::string& path, double lo, double hi) {
  return {{"path", path}, {"distribution", {{"type", "uniform"}, {"min", lo}, {"max", hi}}}};
}

json ishigami_study(std::uint64_t n, double b = 0.1) {
  return {{"name", "ishigami"}, {"kind", "ishigami"}, {"base", {{"a", 7.0}, {"b", b}}},
          {"parameters", {uniform("x1", -kPi, kPi), uniform("x2", -kPi, kPi), uniform("x3", -kPi, kPi)}},
          {"design", {{"type", "sobol"}, {"samples", n}, {"seed", 1}}}};
}

std::map<std::string, Index> run_sensitivity(const TempDir& dir, const std::string& name, const json& study) {
  write_text(dir.path() / (name + ".json"), study.dump());
  const auto r = run_cli("study " + (dir / (name + ".json")) + " --quiet --out " + (dir / name));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_indices(dir.path() / name / "sensitivity.csv");
}

// The analytic value within the interval, widened by a quarter of its width on each side: the
// 95% intervals of six indices hold all six in about three runs of four, so the margin keeps a
// seed from deciding the test while a wrong estimator (a missing 1/2, a swapped matrix) is far out.
void expect_within(double analytic, double estimate, double low, double high, const std::string& what, const std::string& source) {
  const double margin = 0.25 * (high - low);
  EXPECT_GE(analytic, low - margin) << what;
  EXPECT_LE(analytic, high + margin) << what;
  EXPECT_VALIDATED(estimate, analytic, (high - low) / 2.0 + margin, what, source);
}

TEST(CliSensitivity, IshigamiIndicesMatchTheirClosedForms) {
  // Ishigami & Homma 1990; the decomposition in Saltelli et al. 2008 (The Primer, sec. 4.7):
  // V1 = (1 + b pi^4 / 5)^2 / 2, V2 = a^2 / 8, V13 = 8 b^2 pi^8 / 225, V = a^2/8 + b pi^4/5 + b^2 pi^8/18 + 1/2.
  const double a = 7.0, b = 0.1, pi4 = std::pow(kPi, 4), pi8 = std::pow(kPi, 8);
  const double v1 = 0.5 * std::pow(1.0 + b * pi4 / 5.0, 2), v2 = a * a / 8.0, v13 = 8.0 * b * b * pi8 / 225.0;
  const double v = a * a / 8.0 + b * pi4 / 5.0 + b * b * pi8 / 18.0 + 0.5;
  TempDir dir("sensitivity-ishigami");
  const auto s = run_sensitivity(dir, "ish", ishigami_study(8192));
  const std::string src = "Ishigami & Homma 1990 (a = 7, b = 0.1; Saltelli et al. 2008 sec. 4.7)";
  const std::map<std::string, std::pair<double, double>> exact{
      {"x1", {v1 / v, (v1 + v13) / v}}, {"x2", {v2 / v, v2 / v}}, {"x3", {0.0, v13 / v}}};
  for (const auto& [p, e] : exact) {
    const Index& i = s.at(p);
    expect_within(e.first, i.first, i.first_low, i.first_high, "Ishigami first-order index of " + p + ", N=8192", src);
    expect_within(e.second, i.total, i.total_low, i.total_high, "Ishigami total index of " + p + ", N=8192", src);
  }
  // Sums: first-order indices at most 1, each total at least its first order (within intervals).
  EXPECT_LE(s.at("x1").first_low + s.at("x2").first_low + s.at("x3").first_low, 1.0);
  for (const auto& [p, i] : s) EXPECT_GE(i.total_high, i.first_low) << p;
}

TEST(CliSensitivity, AnInputTheOutputDoesNotUseHasTotalIndexZero) {
  TempDir dir("sensitivity-unused");
  const auto s = run_sensitivity(dir, "b0", ishigami_study(512, 0.0));  // b = 0: y does not depend on x3
  EXPECT_EQ(s.at("x3").total, 0.0);
  EXPECT_EQ(s.at("x3").total_high, 0.0);
  EXPECT_LE(s.at("x3").first_low, 0.0);
  EXPECT_GE(s.at("x3").first_high, 0.0);
}

TEST(CliSensitivity, SobolGIndicesMatchTheirClosedForms) {
  // Saltelli & Sobol' 1995: V_i = 1 / (3 (1 + a_i)^2), V = prod (1 + V_i) - 1, S_i = V_i / V,
  // ST_i = V_i prod_{j != i} (1 + V_j) / V; a = 0, 1, 4.5, 9, 99, 99, 99, 99 (Saltelli et al. 2010).
  const double coef[8] = {0, 1, 4.5, 9, 99, 99, 99, 99};
  double vi[8], prod = 1.0;
  for (int i = 0; i < 8; ++i) vi[i] = 1.0 / (3.0 * (1.0 + coef[i]) * (1.0 + coef[i])), prod *= 1.0 + vi[i];
  const double v = prod - 1.0;
  json params = json::array();
  for (int i = 1; i <= 8; ++i) params.push_back(uniform(indexed("x", i), 0.0, 1.0));
  TempDir dir("sensitivity-g");
  const auto s = run_sensitivity(dir, "g", {{"kind", "sobol_g"}, {"base", json::object()}, {"parameters", params},
                                            {"design", {{"type", "sobol"}, {"samples", 4096}, {"seed", 3}}}});
  const std::string src = "Sobol' g-function, closed form (Saltelli & Sobol' 1995; a of Saltelli et al. 2010)";
  for (int i = 0; i < 4; ++i) {  // the four that matter; 5-8 (a = 99) are ~1e-4
    const std::string p = indexed("x", i + 1);
    const Index& e = s.at(p);
    expect_within(vi[i] / v, e.first, e.first_low, e.first_high, "g-function first-order index of " + p + ", N=4096", src);
    expect_within(vi[i] * prod / (1.0 + vi[i]) / v, e.total, e.total_low, e.total_high,
                  "g-function total index of " + p + ", N=4096", src);
  }
  EXPECT_LT(s.at("x8").total_high, 0.01);
}

TEST(CliSensitivity, TheSameBytesOnAnyThreadCountAfterAResumeAndFromShards) {
  TempDir dir("sensitivity-determinism");
  write_text(dir.path() / "s.json", ishigami_study(256).dump());
  const std::string study = "study " + (dir / "s.json") + " --quiet";
  ASSERT_EQ(run_cli(study + " --threads 1 --out " + (dir / "one")).exit_code, 0);
  ASSERT_EQ(run_cli(study + " --threads 2 --out " + (dir / "two")).exit_code, 0);
  const std::string reference = slurp(dir.path() / "one/sensitivity.csv");
  ASSERT_FALSE(reference.empty());
  EXPECT_EQ(slurp(dir.path() / "two/sensitivity.csv"), reference);
  EXPECT_EQ(slurp(dir.path() / "two/results.csv"), slurp(dir.path() / "one/results.csv"));
  // A run killed mid-row: results.csv cut in the middle of a line, no sensitivity.csv yet.
  fs::create_directories(dir.path() / "torn");
  fs::copy_file(dir.path() / "one/study.json", dir.path() / "torn/study.json");
  const std::string rows = slurp(dir.path() / "one/results.csv");
  write_text(dir.path() / "torn/results.csv", rows.substr(0, rows.size() / 3 + 7));
  ASSERT_EQ(run_cli(study + " --resume --out " + (dir / "torn")).exit_code, 0);
  EXPECT_EQ(slurp(dir.path() / "torn/sensitivity.csv"), reference);
  // Three shards merged.
  std::string parts;
  for (int k = 0; k < 3; ++k) {
    const std::string part = dir / indexed("part", k);
    ASSERT_EQ(run_cli(study + " --shard " + std::to_string(k) + "/3 --out " + part).exit_code, 0);
    EXPECT_FALSE(fs::exists(part + "/sensitivity.csv")) << "a shard holds part of the base points";
    parts += " " + part;
  }
  ASSERT_EQ(run_cli("merge" + parts + " --out " + (dir / "merged")).exit_code, 0);
  EXPECT_EQ(slurp(dir.path() / "merged/sensitivity.csv"), reference);
}

}  // namespace
}  // namespace spinfin::test
