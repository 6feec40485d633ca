// Stone's first-order yawed cone (engine/gas/yawed_cone) against its published tables: NASA
// SP-3007 (Sims 1964) Table 2, dCN/dalpha at alpha = 0 per rad on the base area, as transcribed
// in github Nurozen/RocketWright tests/validation/nasa_sp_3007/nasa-sp-3007_table-2_dcn-dalpha.csv
// (commit 172d0c9; read from the printed table, five faint cells second-checked); the NACA TN 3527
// (Syvertson & Dennis 1956) measured slopes of a fineness-3 cone; and analytic limits.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "engine/core/units.hpp"
#include "engine/gas/taylor_maccoll.hpp"
#include "engine/gas/yawed_cone.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::gas {
namespace {

constexpr std::array<double, 16> kSimsMach = {1.5, 1.75, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5,
                                              5.0, 6.0,  7.0, 8.0, 10.0, 12.0, 15.0, 20.0};
// Columns: half-angle 2.5, 5, ..., 30 deg. 0 = blank in the report (M 1.5, 27.5 and 30 deg).
constexpr double kSimsCnAlpha[16][12] = {
    {1.9770483, 1.9336127, 1.8821566, 1.8280992, 1.7735619, 1.7187816, 1.6630926, 1.6057182, 1.5462941, 1.4852936, 0, 0},
    {1.9731742, 1.9258447, 1.8737533, 1.8224578, 1.7730646, 1.7243971, 1.6746400, 1.6223425, 1.5666956, 1.5075064, 1.4451701, 1.3808820},
    {1.9690287, 1.9180672, 1.8661051, 1.8183423, 1.7742540, 1.7310117, 1.6859216, 1.6372641, 1.5842135, 1.5265736, 1.4645815, 1.3988695},
    {1.9602967, 1.9036740, 1.8548454, 1.8161039, 1.7820973, 1.7472553, 1.7083329, 1.6638860, 1.6134668, 1.5571606, 1.4953496, 1.4286279},
    {1.9514206, 1.8917127, 1.8493550, 1.8202950, 1.7941549, 1.7645092, 1.7287097, 1.6859461, 1.6362061, 1.5798551, 1.5174588, 1.4497109},
    {1.9426977, 1.8826075, 1.8487600, 1.8282076, 1.8074148, 1.7806466, 1.7461812, 1.7037859, 1.6537994, 1.5968132, 1.5335317, 1.4647351},
    {1.9343213, 1.8763907, 1.8516843, 1.8377630, 1.8203259, 1.7949749, 1.7608321, 1.7181330, 1.6674853, 1.6096523, 1.5454397, 1.4756774},
    {1.9264473, 1.8728601, 1.8568202, 1.8477350, 1.8322685, 1.8074272, 1.7730368, 1.7296967, 1.6782310, 1.6195188, 1.5544309, 1.4838272},
    {1.9191785, 1.8715909, 1.8632046, 1.8574765, 1.8430453, 1.8181556, 1.7832011, 1.7390731, 1.6867491, 1.6272149, 1.5613461, 1.4900257},
    {1.9066985, 1.8741557, 1.8772933, 1.8752450, 1.8611884, 1.8352940, 1.7988073, 1.7530357, 1.6991506, 1.6381839, 1.5710540, 1.4986224},
    {1.8972025, 1.8808308, 1.8911403, 1.8902959, 1.8754007, 1.8479983, 1.8098978, 1.7626404, 1.7074620, 1.6453960, 1.5773421, 1.5041237},
    {1.8906735, 1.8893943, 1.9037986, 1.9027991, 1.8865235, 1.8575153, 1.8179511, 1.7694507, 1.7132534, 1.6503536, 1.5816157, 1.5078364},
    {1.8854155, 1.9075860, 1.9248544, 1.9216225, 1.9022129, 1.8703588, 1.8284727, 1.7781460, 1.7205191, 1.6564935, 1.5868584, 1.5123524},
    {1.8876297, 1.9243231, 1.9408134, 1.9345246, 1.9122898, 1.8782443, 1.8347389, 1.7832191, 1.7246910, 1.6599792, 1.5898124, 1.5148790},
    {1.8980460, 1.9449893, 1.9576949, 1.9470431, 1.9215589, 1.8852675, 1.8402027, 1.7875704, 1.7282369, 1.6629184, 1.5922831, 1.5169846},
    {1.9201707, 1.9690214, 1.9743436, 1.9583547, 1.9295376, 1.8911343, 1.8446777, 1.7910947, 1.7310758, 1.6652577, 1.5942431, 1.5186494}};

const char* kSp3007 = "NASA SP-3007 (Sims 1964) Table 2, via Nurozen/RocketWright transcription";

TEST(YawedCone, Sp3007Table2EveryCell) {
  double worst = 0.0;
  int evaluated = 0;
  for (std::size_t i = 0; i < kSimsMach.size(); ++i) {
    for (int k = 0; k < 12; ++k) {
      const double expected = kSimsCnAlpha[i][k];
      if (expected == 0.0) continue;  // not printed (detached)
      ++evaluated;
      const double angle = 2.5 * (k + 1);
      const YawedCone y = yawed_cone(kSimsMach[i], deg_to_rad(angle));
      SCOPED_TRACE(testing::Message() << "M " << kSimsMach[i] << ", " << angle << " deg");
      EXPECT_TRUE(y.status == Status::ok || y.status == Status::subsonic_surface);
      EXPECT_NEAR(y.normal_force_slope, expected, 2e-4 * expected);
      worst = std::max(worst, std::abs(y.normal_force_slope / expected - 1.0));
    }
  }
  EXPECT_EQ(evaluated, 190);  // every printed cell
  // The worst cell over the 190 printed ones, as one validation record.
  EXPECT_VALIDATED(worst, 0.0, 2e-4, "yawed cone: worst relative CN_alpha error over Table 2 (190 cells)", kSp3007);
}

TEST(YawedCone, Sp3007Cells10Deg) {
  // The three cells quoted in /work/research/issue12-references.md section 3.2.
  const double angle = deg_to_rad(10.0);
  EXPECT_VALIDATED(yawed_cone(3.0, angle).normal_force_slope, 1.8202950, 2e-4, "yawed cone: CN_alpha, 10 deg, M 3", kSp3007);
  EXPECT_VALIDATED(yawed_cone(5.0, angle).normal_force_slope, 1.8574765, 2e-4, "yawed cone: CN_alpha, 10 deg, M 5", kSp3007);
  EXPECT_VALIDATED(yawed_cone(10.0, angle).normal_force_slope, 1.9216225, 2e-4, "yawed cone: CN_alpha, 10 deg, M 10", kSp3007);
}

TEST(YawedCone, Tn3527FinenessThreeCone) {
  // NACA TN 3527 Table I (Syvertson & Dennis 1956; transcribed in nrdptel/hpr-sim
  // validation/fixtures/aero/tn3527-bodies.json): 9.46 deg cone, measured CN_alpha per rad with
  // the stated maximum errors. The bound: within 10% over Mach 3-6.3.
  const double angle = std::atan(1.0 / 6.0);  // fineness 3: tan theta_c = 0.5 / 3
  const struct { double mach, measured, error; } rows[] = {
      {3.00, 1.86, 0.15}, {4.24, 1.83, 0.15}, {5.05, 1.88, 0.20}, {6.28, 1.88, 0.25}};
  for (const auto& r : rows) {
    const double cna = yawed_cone(r.mach, angle).normal_force_slope;
    EXPECT_VALIDATED(cna, r.measured, 0.10 * r.measured,
                     "yawed cone: CN_alpha per rad, 9.46 deg cone, M " + std::to_string(r.mach).substr(0, 4),
                     "NACA TN 3527 Table I (experiment; issue 12 bound 10%)");
    EXPECT_NEAR(cna, r.measured, r.error);  // inside the tunnel's own error band too
  }
}

TEST(YawedCone, SlenderLimitAndWallCrossflow) {
  // Slender-body theory: CN_alpha -> 2 per rad for any pointed body (Munk), Mach-independent.
  // The first-order solution tends to it as theta_c -> 0 (1.996 at 0.25 deg, M 6), and below
  // 0.115 deg (where the shock is a Mach wave to double precision) it is used directly.
  for (double mach : {1.5, 3.0, 6.0}) {
    EXPECT_VALIDATED(yawed_cone(mach, deg_to_rad(0.25)).normal_force_slope, 2.0, 0.005,
                     "yawed cone: CN_alpha at 0.25 deg, M " + std::to_string(mach).substr(0, 3),
                     "slender-body theory, CN_alpha = 2 per rad");
    EXPECT_EQ(yawed_cone(mach, deg_to_rad(0.1)).normal_force_slope, 2.0);
  }
  // phi momentum at the wall (v0 = v1 = 0): u0 w1 = p1 / (rho0 sin theta_c). The integrated w1
  // must reach it: the homogeneous part grows like sqrt(theta - theta_c) away from the wall.
  for (double mach : {2.0, 10.0}) {
    const double angle = deg_to_rad(10.0);
    const YawedCone y = yawed_cone(mach, angle);
    const ConeFlow tm = taylor_maccoll(mach, angle);
    const double p1 = 0.5 * y.pressure_derivative;  // over rho_inf V_inf^2 (q_inf = 1/2)
    EXPECT_NEAR(y.surface_speed_ratio, tm.surface_speed_ratio, 1e-7);
    EXPECT_NEAR(y.crossflow_velocity,
                p1 / (tm.surface_density_ratio * tm.surface_speed_ratio * std::sin(angle)),
                1e-4 * y.crossflow_velocity);
  }
}

TEST(YawedCone, DetachedAndZeroAngleNeverNaN) {
  const double limit = max_cone_half_angle(3.0);
  const YawedCone d = yawed_cone(3.0, 0.999 * limit);
  EXPECT_EQ(d.status, Status::detached);
  EXPECT_EQ(d.normal_force_slope, 0.0);
  const YawedCone z = yawed_cone(3.0, 0.0);
  EXPECT_EQ(z.status, Status::ok);
  EXPECT_EQ(z.pressure_derivative, 0.0);
  EXPECT_THROW(yawed_cone(0.9, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace spinfin::gas
