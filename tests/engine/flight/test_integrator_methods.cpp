// Every IntegratorMethod flies the NESC tumbling brick (tests/support/nesc_check_case.hpp) to the
// check case's body rates, with steps far longer than its 5 s rows, so the rows come from each
// stepper's dense output (Odeint's own for dopri5 and Bulirsch-Stoer, the Hermite interpolant
// over the last two steps for Cash-Karp and Fehlberg); and each method is the stepper it names (its
// right-hand sides per step).
#include <gtest/gtest.h>

#include "engine/core/units.hpp"
#include "engine/flight/composite_aero.hpp"
#include "engine/flight/fly.hpp"
#include "tests/support/nesc_check_case.hpp"

namespace spinfin::flight {
namespace {

FlightResult brick(IntegratorMethod method, double tol, double max_step_s) {
  FlightConfig c = test::nesc_brick_config();
  c.integrator.method = method;
  c.integrator.abs_tol = c.integrator.rel_tol = tol;
  c.integrator.max_step_s = max_step_s;
  const ConstantAtmosphere vacuum({0.0, 0.0, 300.0});
  return fly(c, LinearAero(LinearAeroParameters{}), vacuum);
}

TEST(FlightIntegratorMethods, EveryMethodFliesTheNescBrickToItsRates) {
  for (IntegratorMethod m : kIntegratorMethods) {
    const FlightResult r = brick(m, 1e-11, 0.2);
    ASSERT_EQ(r.rows.size(), 7u) << integrator_method_name(m);
    // Steps set by the tolerance, above the default 0.01 s cap (3000 steps), far below the 5 s rows.
    EXPECT_LT(r.steps, 2000) << integrator_method_name(m);
    for (const test::BrickRates& ref : test::kNescBrickRates) {
      const TrajectoryRow& row = r.rows[static_cast<std::size_t>(ref.t / 5.0 + 0.5)];
      // NESC-RP-12-00770 atmospheric case 2 (Atmos_02_sim_01.csv); 1e-5 deg/s as the check-case test.
      EXPECT_NEAR(rad_to_deg(row.body_rates.x()), ref.p, 1e-5) << integrator_method_name(m) << " t " << ref.t;
      EXPECT_NEAR(rad_to_deg(row.body_rates.y()), ref.q, 1e-5) << integrator_method_name(m) << " t " << ref.t;
      EXPECT_NEAR(rad_to_deg(row.body_rates.z()), ref.r, 1e-5) << integrator_method_name(m) << " t " << ref.t;
    }
  }
}

TEST(FlightIntegratorMethods, EachMethodIsTheStepperItNames) {
  // Right-hand sides per accepted step (few rejections at a loose tolerance): Dormand-Prince 6
  // (FSAL: 7 stages, the last reused), Cash-Karp 6, Fehlberg 13; Bulirsch-Stoer many more
  // (extrapolation columns of modified-midpoint sequences).
  auto per_step = [](IntegratorMethod m) {
    const FlightResult r = brick(m, 1e-8, 0.2);
    return static_cast<double>(r.rhs_evaluations) / static_cast<double>(r.steps);
  };
  EXPECT_NEAR(per_step(IntegratorMethod::dopri5), 6.0, 0.3);
  EXPECT_NEAR(per_step(IntegratorMethod::cash_karp54), 6.0, 0.3);
  EXPECT_NEAR(per_step(IntegratorMethod::fehlberg78), 13.0, 0.5);
  EXPECT_GT(per_step(IntegratorMethod::bulirsch_stoer), 15.0);
  // Cash-Karp and Dormand-Prince cost the same per step but are different steppers.
  EXPECT_NE(brick(IntegratorMethod::dopri5, 1e-8, 0.2).rows.back().body_rates.x(),
            brick(IntegratorMethod::cash_karp54, 1e-8, 0.2).rows.back().body_rates.x());
}

}  // namespace
}  // namespace spinfin::flight
