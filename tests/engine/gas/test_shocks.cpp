// Normal and oblique shocks against NACA Report 1135 (Ames Research Staff, "Equations, Tables,
// and Charts for Compressible Flow", 1953), gamma = 1.4, to 4 significant figures.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/units.hpp"
#include "engine/gas/isentropic.hpp"
#include "engine/gas/normal_shock.hpp"
#include "engine/gas/oblique_shock.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::gas {
namespace {

constexpr const char* kNaca1135 = "NACA Report 1135";

// Relative agreement to 4 significant figures (half a unit in the 4th digit).
#define EXPECT_4SF(actual, table, quantity) \
  EXPECT_VALIDATED(actual, table, 5e-4 * std::abs(table), quantity, kNaca1135)

TEST(Isentropic, Naca1135TableI) {
  // NACA 1135 Table I, M = 2: p/p0 = 0.1278, rho/rho0 = 0.2300, T/T0 = 0.5556.
  EXPECT_4SF(1.0 / stagnation_pressure_ratio(2.0), 0.1278, "1.0 / stagnation_pressure_ratio(2.0)");
  EXPECT_4SF(1.0 / stagnation_density_ratio(2.0), 0.2300, "1.0 / stagnation_density_ratio(2.0)");
  EXPECT_4SF(1.0 / stagnation_temperature_ratio(2.0), 0.5556, "1.0 / stagnation_temperature_ratio(2.0)");
  // Round trip through the inverse.
  EXPECT_NEAR(mach_from_pressure_ratio(1.0 / stagnation_pressure_ratio(3.7)), 3.7, 1e-12);
  EXPECT_NEAR(mach_from_speed_ratio(speed_ratio_from_mach(6.0)), 6.0, 1e-12);
}

TEST(NormalShock, Naca1135TableII) {
  // NACA 1135 Table II, M1 = 2.
  const ShockJump m2 = normal_shock(2.0);
  EXPECT_4SF(m2.pressure_ratio, 4.500, "m2.pressure_ratio");
  EXPECT_4SF(m2.density_ratio, 2.667, "m2.density_ratio");
  EXPECT_4SF(m2.temperature_ratio, 1.688, "m2.temperature_ratio");
  EXPECT_4SF(m2.downstream_mach, 0.5774, "m2.downstream_mach");
  EXPECT_4SF(m2.stagnation_pressure_ratio, 0.7209, "m2.stagnation_pressure_ratio");
  // NACA 1135 Table II, M1 = 3.
  const ShockJump m3 = normal_shock(3.0);
  EXPECT_4SF(m3.pressure_ratio, 10.33, "m3.pressure_ratio");
  EXPECT_4SF(m3.density_ratio, 3.857, "m3.density_ratio");
  EXPECT_4SF(m3.temperature_ratio, 2.679, "m3.temperature_ratio");
  EXPECT_4SF(m3.downstream_mach, 0.4752, "m3.downstream_mach");
  EXPECT_4SF(m3.stagnation_pressure_ratio, 0.3283, "m3.stagnation_pressure_ratio");
}

TEST(NormalShock, RejectsSubsonic) { EXPECT_THROW(normal_shock(0.9), std::invalid_argument); }

TEST(ObliqueShock, Naca1135Chart) {
  // NACA 1135 (oblique-shock relations, charts 1-6); values as tabulated in Anderson, Modern
  // Compressible Flow (3rd ed.), Example 4.1 style: M1 = 2, theta = 10 deg.
  const ObliqueShock a = oblique_shock(2.0, deg_to_rad(10.0));
  EXPECT_EQ(a.status, Status::ok);
  EXPECT_NEAR(rad_to_deg(a.shock_angle), 39.31, 0.01);
  EXPECT_4SF(a.jump.pressure_ratio, 1.707, "a.jump.pressure_ratio");
  EXPECT_4SF(a.jump.downstream_mach, 1.641, "a.jump.downstream_mach");
  // M1 = 3, theta = 20 deg.
  const ObliqueShock b = oblique_shock(3.0, deg_to_rad(20.0));
  EXPECT_NEAR(rad_to_deg(b.shock_angle), 37.76, 0.01);
  EXPECT_4SF(b.jump.pressure_ratio, 3.771, "b.jump.pressure_ratio");
  EXPECT_4SF(b.jump.downstream_mach, 1.994, "b.jump.downstream_mach");
}

TEST(ObliqueShock, MaximumDeflectionNaca1135) {
  // NACA 1135 Chart 2 / Table: detachment angles, gamma = 1.4.
  EXPECT_NEAR(rad_to_deg(max_deflection(1.5)), 12.11, 0.01);
  EXPECT_NEAR(rad_to_deg(max_deflection(2.0)), 22.97, 0.01);
  EXPECT_NEAR(rad_to_deg(max_deflection(3.0)), 34.07, 0.01);
  // Hypersonic limit for gamma = 1.4: 45.58 deg (Anderson, Fig. 4.9), approached from below; at
  // Mach 100, the solvers' upper end (perfect_gas.hpp), the closed form gives 45.573 deg.
  EXPECT_NEAR(rad_to_deg(max_deflection(kMaxMach)), 45.58, 0.01);
  EXPECT_LT(max_deflection(kMaxMach), deg_to_rad(45.5847));
}

TEST(ObliqueShock, WeakDeflectionTendsToMachWave) {
  // Analytic limit: theta -> 0 gives beta -> asin(1/M) and no jump.
  for (double mach : {1.05, 1.5, 3.0, 10.0}) {
    const ObliqueShock s = oblique_shock(mach, 1e-7);
    EXPECT_NEAR(s.shock_angle, std::asin(1.0 / mach), 1e-5) << mach;
    EXPECT_NEAR(s.jump.pressure_ratio, 1.0, 1e-5) << mach;
    const ObliqueShock zero = oblique_shock(mach, 0.0);
    EXPECT_DOUBLE_EQ(zero.shock_angle, std::asin(1.0 / mach));
  }
}

TEST(ObliqueShock, DetachmentIsAStatusNotNaN) {
  const ObliqueShock s = oblique_shock(2.0, deg_to_rad(30.0));
  EXPECT_EQ(s.status, Status::detached);
  EXPECT_TRUE(std::isfinite(s.jump.pressure_ratio));
  EXPECT_NEAR(rad_to_deg(s.max_deflection), 22.97, 0.01);
}

TEST(ObliqueShock, RoundTripsThetaBetaM) {
  // Second method: the solved beta must reproduce the deflection through theta(beta, M).
  for (double mach : {1.2, 2.0, 5.0, 20.0})
    for (double frac : {0.01, 0.3, 0.9, 0.999}) {
      const double theta = frac * max_deflection(mach);
      const ObliqueShock s = oblique_shock(mach, theta);
      EXPECT_NEAR(deflection_from_shock_angle(mach, s.shock_angle), theta, 1e-12);
    }
}

}  // namespace
}  // namespace spinfin::gas
