// Taylor-Maccoll conical flow: analytic limits, a second method (inverse problem round trip,
// oblique shock at the shock ray), and published cone tables (see ConeTables below).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/core/units.hpp"
#include "engine/gas/oblique_shock.hpp"
#include "engine/gas/taylor_maccoll.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::gas {
namespace {

TEST(TaylorMaccoll, ZeroAngleIsTheMachCone) {
  // Analytic limit: a cone of vanishing angle carries a Mach wave.
  for (double mach : {1.2, 2.0, 8.0}) {
    const ConeFlow c = taylor_maccoll(mach, deg_to_rad(0.01));
    EXPECT_NEAR(c.shock_angle, std::asin(1.0 / mach), 1e-6) << mach;
    EXPECT_NEAR(c.surface_pressure_ratio, 1.0, 1e-3) << mach;
  }
}

TEST(TaylorMaccoll, SlenderConeLimit) {
  // Slender-body theory (Liepmann & Roshko, Elements of Gasdynamics, sec. 9.11):
  // Cp = theta^2 (2 ln(2 / (beta theta)) - 1), beta = sqrt(M^2 - 1); the neglected terms are
  // O(theta^2) relative (1.1% at M = 1.5, 1 deg), hence the 1.5% band.
  for (double mach : {1.5, 2.0, 3.0})
    for (double deg : {0.5, 1.0}) {
      const double t = deg_to_rad(deg), b = std::sqrt(mach * mach - 1.0);
      const double slender = t * t * (2.0 * std::log(2.0 / (b * t)) - 1.0);
      EXPECT_NEAR(taylor_maccoll(mach, t).surface_cp, slender, 0.015 * slender) << mach << " " << deg;
    }
}

TEST(TaylorMaccoll, DirectAndInverseProblemsAgree) {
  // Second method: the inverse problem (cone angle from shock angle, one integration) must
  // return the direct problem's half-angle.
  int evaluated = 0;
  for (double mach : {1.5, 3.0, 7.0, 20.0})
    for (double deg : {2.0, 10.0, 25.0}) {
      const ConeFlow direct = taylor_maccoll(mach, deg_to_rad(deg));
      if (direct.status == Status::detached) continue;
      ++evaluated;
      const ConeFlow inverse = cone_from_shock_angle(mach, direct.shock_angle);
      EXPECT_NEAR(rad_to_deg(inverse.half_angle), deg, 1e-8) << mach << " " << deg;
      EXPECT_NEAR(inverse.surface_pressure_ratio, direct.surface_pressure_ratio, 1e-9);
    }
  EXPECT_EQ(evaluated, 12);  // all attached: a false detachment fails here
}

TEST(TaylorMaccoll, ShockRayMatchesObliqueShockJump) {
  // Second method: just behind the conical shock the state is the oblique-shock state with the
  // same shock angle (Rankine-Hugoniot), so the outermost ray's pressure must match it.
  const double mach = 4.0;
  const auto rays = cone_rays(mach, deg_to_rad(15.0), 9);
  ASSERT_EQ(rays.size(), 9u);
  const double beta = rays.back().theta;
  const double theta_wedge = deflection_from_shock_angle(mach, beta);
  const ObliqueShock s = oblique_shock(mach, theta_wedge);
  EXPECT_NEAR(rays.back().pressure_ratio, s.jump.pressure_ratio, 1e-8);
  // Isentropic compression between shock and body: pressure rises monotonically inward.
  for (std::size_t i = 1; i < rays.size(); ++i)
    EXPECT_GE(rays[i - 1].pressure_ratio, rays[i].pressure_ratio - 1e-12);
}

TEST(TaylorMaccoll, ConeShockWeakerThanWedgeShock) {
  // Three-dimensional relief: at equal angle a cone's shock is weaker than a wedge's
  // (Anderson, Modern Compressible Flow, sec. 10.2).
  for (double mach : {1.8, 3.0, 10.0})
    for (double deg : {5.0, 12.0}) {
      const ConeFlow cone = taylor_maccoll(mach, deg_to_rad(deg));
      const ObliqueShock wedge = oblique_shock(mach, deg_to_rad(deg));
      EXPECT_LT(cone.shock_angle, wedge.shock_angle);
      EXPECT_LT(cone.surface_pressure_ratio, wedge.jump.pressure_ratio);
    }
}

TEST(TaylorMaccoll, DetachedBeyondMaximumIsAStatus) {
  const double max_angle = max_cone_half_angle(2.0);
  // NACA 1135 Chart 5: maximum cone half-angle for an attached shock at M = 2 is about 40.7 deg.
  EXPECT_NEAR(rad_to_deg(max_angle), 40.7, 0.15);
  const ConeFlow c = taylor_maccoll(2.0, max_angle + deg_to_rad(0.5));
  EXPECT_EQ(c.status, Status::detached);
  EXPECT_TRUE(std::isfinite(c.surface_pressure_ratio));
  const ConeFlow near = taylor_maccoll(2.0, max_angle - deg_to_rad(0.05));
  EXPECT_NE(near.status, Status::detached);
}

TEST(TaylorMaccoll, BracketHoldsNearTheMachAngle) {
  // Low supersonic Mach and tiny angles: the root sits a hair above the Mach angle.
  for (double mach : {1.01, 1.05, 1.1})
    for (double deg : {0.001, 0.1, 1.0}) {
      const ConeFlow c = taylor_maccoll(mach, deg_to_rad(deg));
      EXPECT_NE(c.status, Status::not_converged);
      EXPECT_GE(c.shock_angle, std::asin(1.0 / mach));
    }
}

// NASA SP-3004 (Sims 1964, "Tables for Supersonic Flow Around Right Circular Cones at Zero
// Angle of Attack"), cells as transcribed in pandorobo11/aerophysics,
// tests/reference_data/compressible_flow/nasa_sp3004_conical.csv (commit 52898f3).
struct Sp3004Cell {
  double half_angle_deg, mach;
  int table;
  double shock_angle_rad, surface_mach, pressure_ratio;
};
constexpr Sp3004Cell kSp3004[] = {
    {2.5, 3.0, 23, 0.34011057, 2.96275985, 1.0575531},
    {5.0, 1.5, 36, 0.73078308, 1.45793177, 1.0624668},
    {5.0, 5.0, 44, 0.21458047, 4.7148068, 1.4033707},
    {7.5, 2.0, 55, 0.53140176, 1.89123347, 1.1836274},
    {10.0, 1.5, 70, 0.74466072, 1.37485785, 1.1949823},
    {10.0, 2.0, 72, 0.54464827, 1.83404522, 1.2924832},
    {10.0, 5.0, 78, 0.27241579, 4.29218438, 2.308246},
    {15.0, 3.0, 108, 0.44085123, 2.50673878, 2.0905385},
    {20.0, 2.0, 140, 0.65966357, 1.56774295, 1.9115269},
    {25.0, 1.5, 172, 0.95579223, 1.01005441, 1.8977664},
    {25.0, 5.0, 180, 0.52635097, 2.93567796, 7.8426519},
    {30.0, 3.0, 210, 0.69436436, 1.83099502, 4.6227658},
};

TEST(TaylorMaccoll, MatchesSimsConeTables) {
  // Issue 2 bounds: shock angle within 0.05 deg and surface pressure within 0.5%. spinfin is far
  // tighter; the tabulated pressures below 17.5 deg sit ~3e-5 low (print rounding in SP-3004),
  // so 1e-4 relative is the honest bound on pressure, 1e-5 rad on shock angle.
  for (const Sp3004Cell& cell : kSp3004) {
    const ConeFlow c = taylor_maccoll(cell.mach, deg_to_rad(cell.half_angle_deg));
    SCOPED_TRACE(testing::Message() << "SP-3004 table " << cell.table);
    EXPECT_EQ(c.status, Status::ok);
    const std::string ref = "NASA SP-3004 table " + std::to_string(cell.table);
    const std::string at = " (M " + std::to_string(cell.mach).substr(0, 4) + ", " +
                           std::to_string(cell.half_angle_deg).substr(0, 4) + " deg cone)";
    EXPECT_VALIDATED(c.shock_angle, cell.shock_angle_rad, 1e-5, "cone shock angle, rad" + at, ref);
    EXPECT_VALIDATED(c.surface_mach, cell.surface_mach, 1e-4 * cell.surface_mach,
                     "cone surface Mach" + at, ref);
    EXPECT_VALIDATED(c.surface_pressure_ratio, cell.pressure_ratio, 1e-4 * cell.pressure_ratio,
                     "cone surface p/p_inf" + at, ref);
  }
}

TEST(TaylorMaccoll, MaximumConeAngleRisesTowardsHypersonicLimit) {
  // Maximum attached half-angle rises with Mach to ~57.7 deg as M -> inf for gamma = 1.4
  // (Anderson, Modern Compressible Flow, Fig. 10.4 cone theta-beta-M curves; the wedge value is
  // 45.6 deg), and always exceeds the wedge detachment angle (three-dimensional relief).
  double previous = 0.0;
  for (double mach : {1.5, 2.0, 3.0, 5.0, 10.0, 30.0}) {
    const double cone = max_cone_half_angle(mach);
    EXPECT_GT(cone, previous);
    EXPECT_GT(cone, max_deflection(mach));
    previous = cone;
  }
  EXPECT_NEAR(rad_to_deg(previous), 57.7, 0.5);
}

}  // namespace
}  // namespace spinfin::gas
