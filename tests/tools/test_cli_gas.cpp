// Contract of `spinfin shock`, `spinfin expansion`, `spinfin cone` and of the command line as a
// whole: documented JSON keys in order, values equal to the engine's and to published ones, no
// NaN, usage errors on one line naming option and value, --help and --version.
#include <algorithm>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/core/units.hpp"
#include "engine/gas/oblique_shock.hpp"
#include "engine/gas/prandtl_meyer.hpp"
#include "engine/gas/taylor_maccoll.hpp"
#include "tests/support/cli_expect.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::test {
namespace {

const std::vector<std::string> kShockKeys = {
    "shock_angle_deg", "pressure_ratio",           "density_ratio",      "temperature_ratio",
    "downstream_mach", "stagnation_pressure_ratio", "max_deflection_deg", "status"};
const std::vector<std::string> kExpansionKeys = {"downstream_mach", "pressure_ratio", "status"};
const std::vector<std::string> kConeKeys = {
    "shock_angle_deg", "surface_mach",       "surface_pressure_ratio", "surface_density_ratio",
    "surface_cp",      "max_half_angle_deg", "status"};

// JSON numbers are printed with 17 significant digits (nlohmann), so they round-trip.
constexpr double kRoundTrip = 1e-15;

TEST(CliShock, Naca1135ValuesAndEngineAgreement) {
  const auto j = expect_json("shock --mach 2 --deflection 10", kShockKeys);
  ASSERT_FALSE(j.empty());
  // NACA 1135 (oblique-shock charts), M1 = 2, theta = 10 deg: beta = 39.31 deg, p2/p1 = 1.707,
  // M2 = 1.641; maximum deflection at M1 = 2 is 22.97 deg.
  const char* naca = "NACA Report 1135 oblique-shock charts";
  EXPECT_VALIDATED(j["shock_angle_deg"].get<double>(), 39.31, 0.01, "CLI shock: beta, deg (M 2, 10 deg)", naca);
  EXPECT_VALIDATED(j["pressure_ratio"].get<double>(), 1.707, 0.0005, "CLI shock: p2/p1 (M 2, 10 deg)", naca);
  EXPECT_VALIDATED(j["downstream_mach"].get<double>(), 1.641, 0.0005, "CLI shock: M2 (M 2, 10 deg)", naca);
  EXPECT_VALIDATED(j["max_deflection_deg"].get<double>(), 22.97, 0.01,
                   "CLI shock: max deflection, deg (M 2)", naca);
  EXPECT_EQ(j["status"], "ok");
  // Rankine-Hugoniot consistency of the printed triple (perfect gas: p = rho R T).
  EXPECT_NEAR(j["pressure_ratio"].get<double>(),
              j["density_ratio"].get<double>() * j["temperature_ratio"].get<double>(), 1e-12);
  // The CLI prints what the engine computes.
  const gas::ObliqueShock s = gas::oblique_shock(2.0, deg_to_rad(10.0));
  EXPECT_NEAR(j["shock_angle_deg"].get<double>(), rad_to_deg(s.shock_angle), kRoundTrip * 40);
  EXPECT_NEAR(j["stagnation_pressure_ratio"].get<double>(), s.jump.stagnation_pressure_ratio, kRoundTrip);
}

TEST(CliShock, GammaIsPassedThrough) {
  const auto j = expect_json("shock --mach 3 --deflection 15 --gamma 1.3", kShockKeys);
  ASSERT_FALSE(j.empty());
  const gas::ObliqueShock s = gas::oblique_shock(3.0, deg_to_rad(15.0), gas::PerfectGas{1.3});
  EXPECT_NEAR(j["pressure_ratio"].get<double>(), s.jump.pressure_ratio, 1e-14 * s.jump.pressure_ratio);
}

TEST(CliShock, DetachedIsAStatusWithNullsNotNaN) {
  // 30 deg exceeds the 22.97 deg maximum at M = 2 (NACA 1135): no attached solution.
  const auto j = expect_json("shock --mach 2 --deflection 30", kShockKeys);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["status"], "detached");
  for (const char* k : {"shock_angle_deg", "pressure_ratio", "density_ratio", "temperature_ratio",
                        "downstream_mach", "stagnation_pressure_ratio"})
    EXPECT_TRUE(j[k].is_null()) << k;
  EXPECT_NEAR(j["max_deflection_deg"].get<double>(), 22.97, 0.01);
}

TEST(CliExpansion, Naca1135PrandtlMeyer) {
  // NACA 1135 Table I: nu(2) = 26.38 deg, nu(3) = 49.76 deg, so a 23.38 deg turn takes M = 2 to
  // M = 3 (to the 0.005 deg of the table); p/p0 = 0.1278 at M = 2 and 0.02722 at M = 3, so
  // p2/p1 = 0.2130.
  const auto j = expect_json("expansion --mach 2 --turn 23.38", kExpansionKeys);
  ASSERT_FALSE(j.empty());
  EXPECT_VALIDATED(j["downstream_mach"].get<double>(), 3.0, 0.001,
                   "CLI expansion: M2 (M 2, 23.38 deg turn)", "NACA Report 1135 Table II (nu)");
  EXPECT_VALIDATED(j["pressure_ratio"].get<double>(), 0.02722 / 0.1278, 0.0005,
                   "CLI expansion: p2/p1 (M 2, 23.38 deg turn)", "NACA Report 1135 Table I (p/p0)");
  EXPECT_EQ(j["status"], "ok");
  const gas::Expansion e = gas::expansion(2.0, deg_to_rad(23.38));
  EXPECT_NEAR(j["downstream_mach"].get<double>(), e.downstream_mach, kRoundTrip * 3);
}

TEST(CliExpansion, VacuumLimitIsAStatus) {
  // nu_max - nu(2) = 130.45 - 26.38 = 104.07 deg: a 150 deg turn expands to vacuum.
  const auto j = expect_json("expansion --mach 2 --turn 150", kExpansionKeys);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["status"], "vacuum_limit");
  EXPECT_EQ(j["pressure_ratio"].get<double>(), 0.0);
}

TEST(CliCone, ConicalFlowValues) {
  const auto j = expect_json("cone --mach 2 --half-angle 10", kConeKeys);
  ASSERT_FALSE(j.empty());
  // NASA SP-3004 (Sims 1964), Table 72 (p. 131), M = 2, 10 deg cone: shock angle
  // 0.54464827 rad = 31.2060 deg, surface Mach 1.83404522, pc/p = 1.2924832 (the printed cells
  // for cones <= 15 deg sit 2-5e-5 below a converged integration, so 1e-4 relative on pc/p).
  const char* sims = "NASA SP-3004 Table 72";
  EXPECT_VALIDATED(j["shock_angle_deg"].get<double>(), 0.54464827 * 180.0 / kPi, 1e-5 * 31.2,
                   "CLI cone: shock angle, deg (M 2, 10 deg)", sims);
  EXPECT_VALIDATED(j["surface_mach"].get<double>(), 1.83404522, 2e-5 * 1.834,
                   "CLI cone: surface Mach (M 2, 10 deg)", sims);
  EXPECT_VALIDATED(j["surface_pressure_ratio"].get<double>(), 1.2924832, 1e-4 * 1.2925,
                   "CLI cone: pc/p (M 2, 10 deg)", sims);
  // Definition of the pressure coefficient: cp = 2 (pc/p - 1) / (gamma M^2).
  EXPECT_NEAR(j["surface_cp"].get<double>(),
              2.0 * (j["surface_pressure_ratio"].get<double>() - 1.0) / (1.4 * 4.0), 1e-12);
  EXPECT_EQ(j["status"], "ok");
  const gas::ConeFlow c = gas::taylor_maccoll(2.0, deg_to_rad(10.0));
  EXPECT_NEAR(j["surface_mach"].get<double>(), c.surface_mach, kRoundTrip * 2);
  EXPECT_NEAR(j["surface_pressure_ratio"].get<double>(), c.surface_pressure_ratio, kRoundTrip * 2);
  EXPECT_NEAR(j["max_half_angle_deg"].get<double>(),
              rad_to_deg(gas::max_cone_half_angle(2.0, gas::PerfectGas{})), kRoundTrip * 50);
}

TEST(CliCone, DetachedIsAStatusWithNullsNotNaN) {
  const auto j = expect_json("cone --mach 2 --half-angle 50", kConeKeys);
  ASSERT_FALSE(j.empty());
  EXPECT_EQ(j["status"], "detached");
  // The maximum cone angle is below 50 deg at M = 2 (about 40.7 deg) and is still reported.
  EXPECT_LT(j["max_half_angle_deg"].get<double>(), 50.0);
  for (const char* k : {"shock_angle_deg", "surface_mach", "surface_pressure_ratio",
                        "surface_density_ratio", "surface_cp"})
    EXPECT_TRUE(j[k].is_null()) << k;
}

TEST(CliGas, BadNumbersAreUsageErrorsNamingOptionAndValue) {
  for (const char* cmd : {"shock --deflection 10", "cone --half-angle 10"}) {
    const std::string c = cmd;
    expect_usage_error(c + " --mach 1", "--mach", "1");
    expect_usage_error(c + " --mach 0.5", "--mach", "0.5");
    expect_usage_error(c + " --mach abc", "--mach", "abc");
    expect_usage_error(c + " --mach nan", "--mach", "nan");
    expect_usage_error(c + " --mach inf", "--mach", "inf");
    expect_usage_error(c + " --mach 1e999", "--mach", "1e999");
    expect_usage_error(c + " --mach 2 --gamma 1", "--gamma", "1");
    expect_usage_error(c + " --mach 2 --gamma 0.9", "--gamma", "0.9");
    expect_usage_error(c + " --mach 2 --gamma 1.7", "--gamma", "1.7");
    expect_usage_error(c + " --mach 2 --bogus 3", "--bogus", "3");
  }
  expect_usage_error("shock --mach 2 --deflection 90", "--deflection", "90");
  expect_usage_error("shock --mach 2 --deflection -1", "--deflection", "-1");
  expect_usage_error("cone --mach 2 --half-angle xyz", "--half-angle", "xyz");
  expect_usage_error("expansion --mach 0.99 --turn 5", "--mach", "0.99");
  expect_usage_error("expansion --mach 2 --turn nan", "--turn", "nan");
  expect_usage_error("expansion --mach 2 --turn 5 --gamma 1", "--gamma", "1");
}

TEST(CliGas, MissingAndUnknownWordsAreUsageErrors) {
  expect_usage_error("shock --deflection 10", "--mach", "required");
  expect_usage_error("shock --mach 2 --deflection 10 extra", "extra", "not expected");
  expect_usage_error("bogus --mach 2", "bogus", "unknown subcommand");
  expect_usage_error("--bogus", "--bogus", "unknown option");
}

// `spinfin` alone is no error: it lists what it can do, the commands in the order of the work
// (fly, study, optimize, plot ...) before the one-point models, one line each.
TEST(CliGeneral, AloneItListsTheCommandsInWorkflowOrder) {
  const CliResult r = run_cli("");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  std::size_t last = 0;
  for (const char* sub : {"\n  fly ", "\n  study ", "\n  optimize ", "\n  plot ", "\n  report ", "\n  sample ",
                          "\n  merge ", "\n  fins ", "\n  table ", "\n  crossflow ", "\n  body ", "\n  cone ",
                          "\n  shock ", "\n  expansion ", "\n  atmosphere "}) {
    const std::size_t at = r.out.find(sub);
    ASSERT_NE(at, std::string::npos) << sub << " missing:\n" << r.out;
    EXPECT_GT(at, last) << sub << " out of order:\n" << r.out;
    last = at;
    const std::size_t end = r.out.find('\n', at + 1);
    EXPECT_LE(end - at, 200u) << sub << " takes more than one line:\n" << r.out;
  }
  EXPECT_EQ(r.out, run_cli("--help").out);
}

// Every command's help names paths FILE or DIR (never TEXT), and none carries a page of field
// definitions (those are in docs/).
TEST(CliGeneral, HelpTextsNamePathsAndStayShort) {
  for (const char* sub : {"fly", "study", "optimize", "plot", "report", "sample", "merge", "fins", "table"}) {
    const CliResult r = run_cli(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    const std::string head = r.out.substr(0, r.out.find("Usage:"));
    EXPECT_EQ(std::count(head.begin(), head.end(), '\n'), 1) << sub << ": the description is not one line:\n" << head;
    for (const char* path : {"--out TEXT", "--vehicle TEXT", "--cache-dir TEXT", "--csv TEXT", "DIR TEXT", "FILE TEXT",
                             "SCENARIO TEXT", "STUDY TEXT", "OPT TEXT"})
      EXPECT_EQ(r.out.find(path), std::string::npos) << sub << ": " << path << "\n" << r.out;
  }
  EXPECT_NE(run_cli("fly --help").out.find("SCENARIO FILE REQUIRED"), std::string::npos);
  EXPECT_NE(run_cli("study --help").out.find("--out DIR REQUIRED"), std::string::npos);
  EXPECT_NE(run_cli("fins --help").out.find("--windward TEXT:{shock_expansion,wedge,conical}"), std::string::npos)
      << "the choices are listed";
}

TEST(CliGeneral, HelpForEverySubcommandAndVersion) {
  for (const char* args : {"--help", "shock --help", "expansion --help", "cone --help",
                           "atmosphere --help", "report --help", "plot --help"}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    EXPECT_NE(r.out.find("Usage:"), std::string::npos) << args << ":\n" << r.out;
  }
  // Every subcommand is listed in the top-level help.
  const CliResult top = run_cli("--help");
  for (const char* sub : {"shock", "expansion", "cone", "atmosphere", "report", "plot"})
    EXPECT_NE(top.out.find(sub), std::string::npos) << sub;
  const CliResult v = run_cli("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out, "spinfin 0.1.0\n");  // CMakeLists.txt: project(spinfin VERSION 0.1.0)
}

}  // namespace
}  // namespace spinfin::test
