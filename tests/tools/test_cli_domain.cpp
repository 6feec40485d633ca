// The one-point commands at the edges of the perfect-gas domain (engine/gas/perfect_gas.hpp):
// the issue-11 reproducers return an answer or exit 2 naming the option, and no command prints
// a null (a non-finite number) under status ok.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/cli_expect.hpp"

namespace spinfin::test {
namespace {

// The first null under "status": "ok", or "" (a null is how a non-finite number is printed).
std::string null_under_ok(const std::string& out) {
  if (out.find("\"status\": \"ok\"") == std::string::npos) return "";
  const auto at = out.find(": null");
  return at == std::string::npos ? "" : out.substr(out.rfind('\n', at) + 1, at - out.rfind('\n', at) + 5);
}

TEST(CliDomain, TheIssuesReproducersAnswerOrNameTheOption) {
  // Never returned (the conical ODE singular at a shock 2e-15 rad from the Mach angle).
  const auto cone = run_cli("cone --half-angle 1e-09 --mach 69.44072989471093");
  EXPECT_EQ(cone.exit_code, 0) << cone.err;
  EXPECT_NE(cone.out.find("\"status\": \"ok\""), std::string::npos) << cone.out;
  EXPECT_EQ(null_under_ok(cone.out), "") << cone.out;
  // `crossflow` reached the same integration through its cone solution.
  const auto cross = run_cli("crossflow --half-angle 1e-09 --mach 69.44072989471093 --bluntness 0.1 --alpha 5");
  EXPECT_EQ(cross.exit_code, 0) << cross.err;
  EXPECT_NE(cross.out.find("\"status\": "), std::string::npos) << cross.out;
  EXPECT_EQ(null_under_ok(cross.out), "") << cross.out;
  // toms748 "a and b out of order" and "do not bracket the root" (exit 1, library text).
  expect_usage_error("cone --half-angle 1e-09 --mach 1.0000000000010001", {"--mach", "1.0000000000010001", "[1.00000001, 100]"});
  expect_usage_error("shock --mach 1e308 --deflection 57.8", {"--mach", "1e308", "[1.00000001, 100]"});
  // NaN pressure ratios with status ok.
  expect_usage_error("expansion --mach 49847.247 --gamma 1.0000000000000002 --turn 92.2235", {"--mach", "49847.247"});
  expect_usage_error("expansion --mach 50 --gamma 1.0000000000000002 --turn 92.2235", {"--gamma", "1.0000000000000002", "[1.01,"});
  expect_usage_error("cone --gamma 1.000000000001 --mach 50 --half-angle 20.0819", {"--gamma", "1.000000000001"});
}

TEST(CliDomain, TheFuzzersReproducersAnswerWithAStatus) {
  // Found by tools/fuzz (spinfin_fuzz --seed 1): just above sonic the tangent-cone slice threw
  // "cone table: Taylor-Maccoll did not converge" / "no attached solution near the limit", exit
  // 1, in body, crossflow and fins. They answer now, the status saying the numbers are not ok.
  for (const std::string& args : std::initializer_list<std::string>{
           "body --mach 1.0000000100000195 --half-angle 1.001751384990296e-06 --bluntness 0.99999899982680851 --alpha 1.000000000000044",
        "crossflow --mach 1.0000000099999999 --half-angle 1.0046648650847167e-06 --bluntness 8.3984494961481255e-09 "
        "--alpha 89.929865012495924 --gamma 1.0100000004850749 --decay-start-deg 9.9999999999999995e-07",
        "fins --vehicle " + source_path("configs/vehicles/rvrtv.json") + " --mach 1.0000000814975514 --alpha 59.999999999997321 --cant 30"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.err;
    EXPECT_NE(r.out.find("\"status\": "), std::string::npos) << r.out;
    EXPECT_EQ(null_under_ok(r.out), "") << args << "\n" << r.out;
  }
}

TEST(CliDomain, NoNullUnderStatusOkAtTheCorners) {
  int runs = 0;
  for (const char* gamma : {"1.01", "1.4", "1.6666666666666667"})
    for (const char* mach : {"1.00000001", "1.01", "3", "30", "100"})
      for (const std::string cmd : {"shock --deflection 10", "expansion --turn 60", "cone --half-angle 10",
                                    "cone --half-angle 1e-6", "body --half-angle 10 --bluntness 0.2 --alpha 5",
                                    "crossflow --half-angle 10 --bluntness 0.1 --alpha 10"}) {
        const auto r = run_cli(cmd + " --mach " + mach + " --gamma " + gamma);
        ++runs;
        // Either an answer or a usage error (a cone beyond detachment at Mach 1 + 1e-8).
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2) << cmd << " " << mach << " " << gamma << ": " << r.err;
        EXPECT_EQ(null_under_ok(r.out), "") << cmd << " --mach " << mach << " --gamma " << gamma << "\n" << r.out;
      }
  EXPECT_EQ(runs, 3 * 5 * 6);
}

}  // namespace
}  // namespace spinfin::test
