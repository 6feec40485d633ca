// The perfect-gas solvers over the corners of their domain (engine/gas/perfect_gas.hpp: gamma
// 1.01-5/3, Mach 1 + 1e-8 to 100): every call returns, and a result with status ok holds only
// finite numbers (issue 11: NaN with status ok at gamma 1 + 2e-16, a Taylor-Maccoll solution
// that never returned at 1e-9 deg). Outside the domain the inputs are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/core/units.hpp"
#include "engine/gas/cone_table.hpp"
#include "engine/gas/oblique_shock.hpp"
#include "engine/gas/prandtl_meyer.hpp"
#include "engine/gas/taylor_maccoll.hpp"

namespace spinfin::gas {
namespace {

const double kGammas[] = {kMinGamma, 1.1, 1.4, kMaxGamma};
const double kMachs[] = {kMinMach, 1.0001, 1.01, 1.5, 3.0, 10.0, 30.0, kMaxMach};

bool finite(std::initializer_list<double> values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

TEST(GasDomain, EveryOkResultIsFiniteAtTheCorners) {
  int evaluated = 0, ok = 0;
  for (const double g : kGammas)
    for (const double m : kMachs) {
      const PerfectGas gas{g};
      const double max_turn = prandtl_meyer_max(gas) - prandtl_meyer(m, gas);
      for (const double turn : {0.0, 1e-6, deg_to_rad(10.0), 0.5 * max_turn, 0.999 * max_turn, max_turn + 0.1}) {
        const Expansion e = expansion(m, turn, gas);
        ++evaluated, ok += e.status == Status::ok;
        if (e.status == Status::ok) {
          EXPECT_TRUE(finite({e.downstream_mach, e.pressure_ratio})) << g << " " << m << " " << turn;
        }
      }
      const double max_deflection = gas::max_deflection(m, gas);
      for (const double d : {0.0, 1e-9, 0.5 * max_deflection, 0.999 * max_deflection}) {
        const ObliqueShock s = oblique_shock(m, d, gas);
        ++evaluated, ok += s.status == Status::ok;
        if (s.status == Status::ok) {
          EXPECT_TRUE(finite({s.shock_angle, s.jump.pressure_ratio, s.jump.density_ratio, s.jump.temperature_ratio,
                              s.jump.downstream_mach, s.jump.stagnation_pressure_ratio}))
              << g << " " << m << " " << d;
        }
      }
      const double max_cone = max_cone_half_angle(m, gas);
      ASSERT_TRUE(std::isfinite(max_cone)) << g << " " << m;
      for (const double h : {1e-11, 1e-6, 1e-3, 0.5 * kSlenderConeLimit, 2.0 * kSlenderConeLimit, 0.5 * max_cone,
                             0.99 * max_cone, 1.01 * max_cone}) {
        const ConeFlow c = taylor_maccoll(m, h, gas);
        ++evaluated, ok += c.status == Status::ok;
        if (c.status == Status::ok) {
          EXPECT_TRUE(finite({c.shock_angle, c.surface_mach, c.surface_pressure_ratio, c.surface_density_ratio,
                              c.surface_temperature_ratio, c.surface_cp, c.surface_speed_ratio}))
              << g << " " << m << " " << h;
        }
      }
    }
  // Every corner was evaluated, and most are inside the models (the rest detached or vacuum).
  EXPECT_EQ(evaluated, 4 * 8 * (6 + 4 + 8));
  EXPECT_GT(ok, evaluated / 2);
}

TEST(GasDomain, TheIssuesReproducersReturn) {
  // Taylor-Maccoll never returned for 1e-9 deg at Mach 69.44 (the conical ODE is singular at a
  // shock within 2e-15 rad of the Mach angle); thin cones now take slender-cone theory, whose
  // Cp = delta^2 (2 ln(2 / (sqrt(M^2 - 1) delta)) - 1) is the answer to double precision there.
  const double h = deg_to_rad(1e-9);
  for (const double m : {69.44072989471093, 14.49, 2.0}) {
    const ConeFlow c = taylor_maccoll(m, h);
    EXPECT_EQ(c.status, Status::ok) << m;
    const double b = std::sqrt(m * m - 1.0);
    EXPECT_DOUBLE_EQ(c.surface_cp, h * h * (2.0 * std::log(2.0 / (b * h)) - 1.0)) << m;
    EXPECT_DOUBLE_EQ(c.shock_angle, std::asin(1.0 / m)) << m;
  }
  // slender_cone() itself against Taylor-Maccoll where both hold (1 deg: the neglected terms are
  // O(delta^2) and O((M delta)^2) relative, 1.1% at M 1.5; Liepmann & Roshko sec. 9.11; at
  // Mach 100 below the 2e-3 rad switch that is < 4% of a Cp below 1e-5). Just above the switch,
  // at 2e-3 rad, Taylor-Maccoll's Cp is not the reference: its absolute floor ~4e-5
  // (taylor_maccoll.hpp) is 30-70% of Cp there, which is why thin cones take slender theory.
  for (const double m : {1.5, 2.0, 3.0}) {
    const double t = deg_to_rad(1.0);
    EXPECT_NEAR(slender_cone(m, t).surface_cp / taylor_maccoll(m, t).surface_cp, 1.0, 0.015) << m;
  }
  // Mach 1 + 1e-12 leaves no room for the shock-angle search ("a and b out of order"): refused.
  EXPECT_THROW(taylor_maccoll(1.0000000000010001, deg_to_rad(10.0)), std::invalid_argument);
  EXPECT_THROW(max_cone_half_angle(1.0000000000010001), std::invalid_argument);
  // Outside the perfect-gas domain ("do not bracket the root" at Mach 1e308; NaN at gamma
  // 1 + 2e-16): refused with the reason.
  EXPECT_THROW(oblique_shock(1e308, deg_to_rad(57.8)), std::invalid_argument);
  EXPECT_THROW(expansion(50.0, 1.0, PerfectGas{1.0000000000000002}), std::invalid_argument);
  EXPECT_THROW(taylor_maccoll(50.0, deg_to_rad(20.0819), PerfectGas{1.000000000001}), std::invalid_argument);
}

TEST(GasDomain, AConeSliceJustAboveSonicReportsItsUnconvergedNodes) {
  // Found by tools/fuzz (spinfin body --mach 1.0000000100000195 ...): at M - 1 = 1e-8 some
  // Taylor-Maccoll nodes of a slice do not converge and the build threw ("cone table:
  // Taylor-Maccoll did not converge", exit 1). Now the slice is built, those nodes say
  // not_converged through every lookup that touches them, and nothing is non-finite.
  const ConeSlice slice(1.0000000100000195);
  int not_converged = 0;
  for (int i = 0; i <= 200; ++i) {
    const double angle = slice.max_half_angle() * i / 200.0;
    const ConeState s = slice.at(angle);
    EXPECT_TRUE(finite({s.pressure_ratio, s.density_ratio, s.stagnation_pressure_ratio, s.surface_mach, s.shock_angle}))
        << angle;
    not_converged += s.status == Status::not_converged;
  }
  EXPECT_GT(not_converged, 0) << "the reproducer's nodes converge now: find another Mach for this test";
  // A slice at a Mach where every node converges reports no such status (the flag is per node,
  // not per slice).
  const ConeSlice fine(1.5);
  for (int i = 0; i < 200; ++i) EXPECT_NE(fine.at(fine.max_half_angle() * i / 200.0).status, Status::not_converged) << i;
}

}  // namespace
}  // namespace spinfin::gas
