// fly() always terminates and never reports a non-finite number (issue 11): the step and
// wall-time budgets end a flight that would run for hours with status not_converged and the
// reason, and a model that overflows stops the flight at its last finite row.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/core/units.hpp"
#include "engine/flight/composite_aero.hpp"
#include "flight_test_support.hpp"

namespace spinfin::flight {
namespace {

const ConstantAtmosphere& kAir = test::small_body_air;

FlightConfig body_flight() {
  FlightConfig c = test::small_body_flight();
  c.initial.alpha_total = deg_to_rad(1.0);
  return c;
}

LinearAero stable_aero() {
  LinearAeroParameters a;
  a.pitching_slope = -0.2;
  return LinearAero(a);
}

bool all_rows_finite(const FlightResult& r) {
  for (const TrajectoryRow& w : r.rows)
    for (double v : {w.time_s, w.altitude_m, w.speed_m_s, w.mach, w.alpha_total, w.body_rates.x(), w.omega_n,
                     w.critical_spin, w.spin_over_critical, w.fin_normal_force_N})
      if (!std::isfinite(v)) return false;
  return true;
}

TEST(FlightBudgets, TheStepBudgetEndsTheFlightWithTheReason) {
  FlightConfig c = body_flight();
  const LinearAero aero = stable_aero();
  const FlightResult full = fly(c, aero, kAir);
  ASSERT_EQ(full.status, Status::ok);
  ASSERT_GT(full.steps, 1000);
  c.integrator.max_steps = 1000;
  const FlightResult r = fly(c, aero, kAir);
  EXPECT_EQ(r.steps, 1000);
  EXPECT_EQ(r.termination, Termination::step_budget);
  EXPECT_EQ(r.status, Status::not_converged);
  EXPECT_NE(r.message.find("the step budget of 1000 steps (integrator.max_steps) ran out at t = "), std::string::npos)
      << r.message;
  // The rows so far are those of the full flight, and the last is at the time it stopped.
  ASSERT_GE(r.rows.size(), 2u);
  EXPECT_LT(r.final_time_s, full.final_time_s);
  EXPECT_EQ(r.rows[1].time_s, full.rows[1].time_s);
  EXPECT_EQ(r.rows[1].alpha_total, full.rows[1].alpha_total);
  EXPECT_TRUE(all_rows_finite(r));
}

TEST(FlightBudgets, TheDefaultStepBudgetFollowsTheFlightLength) {
  IntegratorOptions io;
  io.max_step_s = 0.01;
  EXPECT_EQ(step_budget(io, 60.0), 1'600'000u);  // 10^6 + 100 x 6000 steps of the largest size
  io.max_steps = 42;
  EXPECT_EQ(step_budget(io, 60.0), 42u);
}

TEST(FlightBudgets, TheWallTimeBudgetEndsTheFlight) {
  FlightConfig c = body_flight();
  c.integrator.max_wall_time_s = 1e-9;  // spent before the first step
  const LinearAero aero = stable_aero();
  const FlightResult r = fly(c, aero, kAir);
  EXPECT_EQ(r.termination, Termination::wall_time_budget);
  EXPECT_EQ(r.status, Status::not_converged);
  EXPECT_NE(r.message.find("wall-time budget of 1e-09 s (integrator.max_wall_time_s)"), std::string::npos) << r.message;
  EXPECT_EQ(r.steps, 0);
}

TEST(FlightBudgets, AHopelessToleranceMeetsTheBudgetInsteadOfRunningForever) {
  // The issue: integrator.abs_tol 1e-320 ran for minutes or forever.
  FlightConfig c = body_flight();
  c.integrator.abs_tol = 1e-320;
  c.integrator.rel_tol = 1e-300;
  c.integrator.max_steps = 20000;
  const FlightResult r = fly(c, stable_aero(), kAir);
  EXPECT_EQ(r.status, Status::not_converged);
  EXPECT_TRUE(r.termination == Termination::step_budget || r.termination == Termination::integrator_failure)
      << termination_name(r.termination);
  EXPECT_TRUE(all_rows_finite(r));
}

TEST(FlightBudgets, ADestabilisingRollDampingMeetsTheBudget) {
  // The third case: a destabilising damping sign ran for minutes or forever. Clp = +5
  // spins this body up at lambda = Clp q S d^2 / (2 V I_x) = 9.2 /s (q = 112.5 kPa): e^184 over
  // the 20 s flight, so the steps (a fraction of a turn each) could never reach its end.
  FlightConfig c = body_flight();
  c.initial.body_rates.x() = 2.0 * kPi * 3.0;
  c.integrator.max_steps = 20000;
  LinearAeroParameters p;
  p.pitching_slope = -0.2;
  p.damping.roll = 5.0;
  const LinearAero aero(p);
  const FlightResult r = fly(c, aero, kAir);
  EXPECT_EQ(r.status, Status::not_converged);
  EXPECT_TRUE(r.termination == Termination::step_budget || r.termination == Termination::non_finite_state)
      << termination_name(r.termination);
  EXPECT_LT(r.final_time_s, c.stop.max_time_s);
  // It did spin up (so the budget, not a crash, ended it): the last spin is far above 3 Hz.
  EXPECT_GT(r.rows.back().body_rates.x(), 100.0 * c.initial.body_rates.x());
  EXPECT_TRUE(all_rows_finite(r));
}

// A model whose pitching moment overflows at Mach < 4.9 (the flight slows through it).
class OverflowingAero final : public AeroModel {
 public:
  AeroCoefficients coefficients(const FlightCondition& c) const override {
    AeroCoefficients a;
    a.force.x() = -0.5;  // drag: the flight slows down
    if (c.mach < 4.9) a.moment.y() = std::numeric_limits<double>::infinity();
    return a;
  }
};

TEST(FlightBudgets, ANonFiniteStateStopsTheFlightAtItsLastFiniteRow) {
  FlightConfig c = body_flight();
  c.initial.launch.speed_m_s = 1490.0;  // Mach 4.97 in 300 m/s air
  const FlightResult r = fly(c, OverflowingAero{}, kAir);
  EXPECT_EQ(r.termination, Termination::non_finite_state);
  EXPECT_EQ(r.status, Status::not_converged);
  EXPECT_NE(r.message.find("the state became non-finite"), std::string::npos) << r.message;
  ASSERT_FALSE(r.rows.empty());
  EXPECT_TRUE(all_rows_finite(r));
  EXPECT_GT(r.rows.back().mach, 4.9 - 0.01);
  EXPECT_TRUE(std::isfinite(r.summary.peak_alpha));
}

}  // namespace
}  // namespace spinfin::flight
