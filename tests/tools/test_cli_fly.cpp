// `spinfin fly`: files written, summary consistent with the trajectory it summarises, bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <algorithm>
#include <cmath>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "studies/output/output_lock.hpp"
#include "tests/support/cli_expect.hpp"

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  return out;
}

TEST(CliFly, DemoScenarioWritesTrajectoryAndSummary) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("spinfin_fly_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const auto r = spinfin::test::run_cli(
      "fly " + spinfin::test::source_path("configs/scenarios/linear-reentry-demo.json") +
      " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream sj(dir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(sj);
  for (const char* key : {"peak_alpha_deg", "time_in_resonance_s", "lock_in", "alpha_divergence",
                          "final_spin_hz", "max_fin_normal_force_N", "status", "recovered",
                          "lock_in_margin", "lock_in_margin_time_s", "lock_in_time_s", "lock_in_status",
                          "alpha_divergence_time_s", "alpha_divergence_status", "recovered_time_s", "recovered_status",
                          "peak_alpha_status", "lock_in_margin_status", "max_fin_normal_force_time_s",
                          "max_fin_normal_force_status"})
    EXPECT_TRUE(summary.contains(key)) << key;
  // Each outcome's decision lies within the flight, and with every row ok each was decided in
  // valid flow (docs/resonance-metrics.md, "Validity per outcome").
  for (const char* outcome : {"lock_in", "alpha_divergence", "recovered"}) {
    const double t = summary[std::string(outcome) + "_time_s"].get<double>();
    EXPECT_GE(t, 0.0) << outcome;
    EXPECT_LE(t, summary["final_time_s"].get<double>()) << outcome;
    EXPECT_EQ(summary[std::string(outcome) + "_status"], "ok") << outcome;
  }
  EXPECT_EQ(summary["status"], "ok");
  for (const char* outcome : {"lock_in", "alpha_divergence", "recovered"})
    EXPECT_TRUE(summary[outcome].is_boolean()) << outcome;
  ASSERT_TRUE(summary["lock_in_margin"].is_number());
  EXPECT_EQ(summary["lock_in"].get<bool>(), summary["lock_in_margin"].get<double>() < 0.0);
  EXPECT_EQ(nlohmann::json::parse(r.out), summary);  // stdout = the file

  // The summary's peak alpha and final spin are those of the CSV it was computed from.
  std::ifstream csv(dir / "trajectory.csv");
  std::string line;
  std::getline(csv, line);
  const std::vector<std::string> head = split(line);
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
  };
  const std::size_t ia = col("alpha_total_deg"), is = col("spin_hz"), ir = col("p_over_p_crit");
  const std::size_t id = col("roll_drive_at_critical_rad_s2"), ih = col("roll_hold_max_rad_s2");
  ASSERT_LT(ia, head.size());
  ASSERT_LT(is, head.size());
  ASSERT_LT(ir, head.size());
  ASSERT_LT(ih, head.size());
  double peak = 0.0, last_spin = 0.0, ratio_min = 1e9, ratio_max = 0.0, closest_outside = 1e9;
  while (std::getline(csv, line)) {
    const auto c = split(line);
    peak = std::max(peak, std::stod(c[ia]));
    last_spin = std::stod(c[is]);
    const double ratio = std::stod(c[ir]);
    ratio_min = std::min(ratio_min, ratio);
    ratio_max = std::max(ratio_max, ratio);
    // The roll balance behind lock_in_margin is written in the resonance band and only there.
    const bool in_band = std::abs(ratio - 1.0) < 0.1;
    EXPECT_EQ(id < c.size() && !c[id].empty(), in_band) << line;
    if (!in_band && ratio > 0.0) closest_outside = std::min(closest_outside, std::abs(ratio - 1.0) / 0.1);
  }
  // The margin is a minimum over the rows, so at most the closest approach from outside the band.
  EXPECT_LE(summary["lock_in_margin"].get<double>(), closest_outside + 1e-9);
  EXPECT_NEAR(summary["peak_alpha_deg"].get<double>(), peak, 1e-6);
  EXPECT_NEAR(summary["final_spin_hz"].get<double>(), last_spin, 1e-6);
  // The scenario was chosen to pass through first roll resonance: p/p_crit goes from far above
  // 1 (thin air) to below 1 (dense air), and some time is spent within the 10% band.
  EXPECT_GT(ratio_max, 10.0);
  EXPECT_LT(ratio_min, 0.9);
  EXPECT_GT(summary["time_in_resonance_s"].get<double>(), 0.0);
  std::filesystem::remove_all(dir);
}

TEST(CliFly, BadScenarioExitsTwoNamingThePointer) {
  const std::filesystem::path f =
      std::filesystem::temp_directory_path() / ("spinfin_bad_" + std::to_string(::getpid()) + ".json");
  std::ofstream(f) << R"({"vehicle": {"mass_kg": 0}})";
  spinfin::test::expect_usage_error("fly " + f.string() + " --out /tmp/unused_spinfin_fly", {"/vehicle/mass_kg"});
  std::filesystem::remove(f);
}

// A scenario file in the temporary directory (removed by the caller).
std::filesystem::path temp_scenario(const std::string& tag, const nlohmann::json& j) {
  const std::filesystem::path f = std::filesystem::temp_directory_path() /
                                  ("spinfin_fly_" + tag + "_" + std::to_string(::getpid()) + ".json");
  std::ofstream(f) << j.dump();
  return f;
}

nlohmann::json paper_scenario(const std::string& name) {
  std::ifstream in(spinfin::test::source_path("configs/scenarios/" + name));
  nlohmann::json j = nlohmann::json::parse(in);
  // Absolute vehicle path: the copy lives in the temporary directory.
  j["vehicle"] = spinfin::test::source_path("configs/vehicles/paper-blunt-two-fin.json");
  return j;
}

TEST(CliFly, OutThatIsAFileFailsBeforeTheFlight) {
  // --out names an existing file: exit 2 naming --out, before the tables are built (no
  // "tables ready" progress line) or the trajectory flown.
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("spinfin_fly_outfile_" + std::to_string(::getpid()));
  std::ofstream(file) << "not a directory\n";
  const auto r = spinfin::test::expect_usage_error(
      "fly " + spinfin::test::source_path("configs/scenarios/paper-two-fin-linear.json") + " --no-cache --out " +
          file.string(),
      {"--out " + file.string() + " exists and is not a folder"});
  EXPECT_EQ(r.err.find("tables ready"), std::string::npos) << r.err;
  std::filesystem::remove(file);
}

TEST(CliFly, SubsonicTableScenarioNamesTheInitialSpeed) {
  // 100 m/s at 80 km is Mach 0.35 (a = 282.5 m/s, US 1976): no supersonic table grid.
  nlohmann::json j = paper_scenario("paper-two-fin-linear.json");
  j["aero"].erase("mach_min");
  j["initial"]["speed_m_s"] = 100.0;
  const auto f = temp_scenario("subsonic", j);
  const auto r = spinfin::test::expect_usage_error(
      "fly " + f.string() + " --no-cache --out /tmp/unused_spinfin_fly",
      {"/initial/speed_m_s: table aerodynamics need a supersonic initial Mach (> 1)"});
  EXPECT_EQ(r.err.find("cone slice"), std::string::npos) << r.err;
  std::filesystem::remove(f);
}

TEST(CliFly, BadTableInputsNameTheirPointers) {
  struct Case {
    const char* key;
    nlohmann::json value;
    const char* expected;
  };
  const Case cases[] = {
      {"mach_min", 30.0, "/aero/mach_min: must be below mach_max (25.0)"},
      {"mach_nodes", 1, "/aero/mach_nodes: outside the allowed range [2, 64]"},
  };
  for (const Case& c : cases) {
    nlohmann::json j = paper_scenario("paper-two-fin-linear.json");
    j["aero"]["mach_max"] = 25.0;
    j["aero"][c.key] = c.value;
    const auto f = temp_scenario("bad_aero", j);
    spinfin::test::expect_usage_error("fly " + f.string() + " --no-cache --out /tmp/unused_spinfin_fly", {c.expected});
    std::filesystem::remove(f);
  }
  nlohmann::json j = paper_scenario("paper-two-fin-linear.json");
  j["vehicle_overrides"] = {{"mass_kgg", 90.0}};
  auto f = temp_scenario("override_typo", j);
  spinfin::test::expect_usage_error("fly " + f.string() + " --no-cache --out /tmp/unused_spinfin_fly",
                                    {"/vehicle_overrides/mass_kgg: unknown key (did you mean 'mass_kg'?)"});
  std::filesystem::remove(f);
  j = paper_scenario("paper-two-fin-linear.json");
  j["vehicle_overrides"] = {{"cg_from_nose_calibers", 3.0}};  // past the base (2.24 calibers)
  f = temp_scenario("cg_off_body", j);
  spinfin::test::expect_usage_error("fly " + f.string() + " --no-cache --out /tmp/unused_spinfin_fly",
                                    {"/vehicle_overrides/cg_from_nose_calibers: the mass centre must lie on the body"});
  std::filesystem::remove(f);
}

TEST(CliFly, HelpDocumentsThreadsZeroAsAllCores) {
  const auto r = spinfin::test::run_cli("fly --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("0 = all cores"), std::string::npos) << r.out;
}

}  // namespace

namespace spinfin::test {
namespace {

std::string slurp_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CliFly, FolderInUseByAnotherSpinfinExitsTwoBeforeTheFlight) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("spinfin_fly_locked_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  {
    const auto lock = studies::OutputLock::folder(dir);
    const auto r = run_cli("fly " + source_path("configs/scenarios/paper-two-fin-linear.json") + " --no-cache --out " + dir.string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("--out " + dir.string() + " is in use by another spinfin: pid " + std::to_string(::getpid())),
              std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("tables ready"), std::string::npos) << r.err;
  }
  std::filesystem::remove_all(dir);
}

TEST(CliFly, FullDiskExitsNonZeroAndKeepsTheEarlierFiles) {
  // The issue: `fly` on a full disk exited 0 with a truncated trajectory.csv and an empty
  // summary.json. Now both files are replaced together or not at all.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("spinfin_fly_full_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const std::string args = "fly " + source_path("configs/scenarios/linear-reentry-demo.json") + " --out " + dir.string();
  ASSERT_EQ(run_cli(args).exit_code, 0);
  const std::string csv = slurp_file(dir / "trajectory.csv"), summary = slurp_file(dir / "summary.json");
  ASSERT_GT(csv.size(), 1'000'000u);  // far above the limit below
  const auto r = run_cli_with_file_limit(args, 64);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(r.out, "");  // no summary printed for files that were not written
  EXPECT_NE(r.err.find("spinfin: error: cannot write " + (dir / "trajectory.csv").string() + ": File too large"),
            std::string::npos) << r.err;
  EXPECT_EQ(slurp_file(dir / "trajectory.csv"), csv);
  EXPECT_EQ(slurp_file(dir / "summary.json"), summary);
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace spinfin::test
