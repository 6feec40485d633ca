// fly(): events located on the dense output, failure paths reported as statuses, and the same
// answer from concurrent calls (pure function over shared const models).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <vector>

#include "engine/core/units.hpp"
#include "engine/flight/composite_aero.hpp"
#include "flight_test_support.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::flight {
namespace {

const ConstantAtmosphere& kAir = test::small_body_air;

FlightConfig unstable_body() {
  FlightConfig c = test::small_body_flight();
  c.initial.alpha_total = deg_to_rad(0.1);
  c.stop.alpha_limit = deg_to_rad(30.0);
  c.integrator.abs_tol = c.integrator.rel_tol = 1e-10;
  return c;
}

TEST(FlightEvents, AlphaLimitStopsAStaticallyUnstableBodyAtTheLimit) {
  LinearAeroParameters a;
  a.pitching_slope = +0.2;  // statically unstable: alpha diverges
  const LinearAero aero(a);
  const FlightResult r = fly(unstable_body(), aero, kAir);
  EXPECT_EQ(r.termination, Termination::alpha_limit);
  // A diverging flight computed correctly: the numbers are good (status ok), the divergence is
  // the outcome (issue 13: outcome is not validity), and nothing is said in the message.
  EXPECT_EQ(r.status, Status::ok);
  EXPECT_TRUE(r.summary.alpha_divergence);  // 30 deg limit stop, also the default 30 deg metric
  EXPECT_TRUE(r.message.empty()) << r.message;
  EXPECT_FALSE(r.summary.recovered);
  // Root finding on the dense output puts the last row on the limit.
  EXPECT_NEAR(rad_to_deg(r.rows.back().alpha_total), 30.0, 1e-6);
  // Small-angle divergence: alpha = alpha0 cosh(lambda t), lambda^2 = Cm_alpha q S d / It (the
  // unstable counterpart of omega_n); alpha reaches 1 deg (sin-linear error 5e-5) at
  // t = acosh(10) / lambda.
  const double q = 0.5 * 0.1 * 1500.0 * 1500.0;
  const double lambda = std::sqrt(0.2 * q * kPi * 0.0625 * 0.5 / 10.0);
  const double t1 = std::acosh(10.0) / lambda;
  double t_sim = 0.0;
  for (std::size_t k = 1; k < r.rows.size(); ++k)
    if (r.rows[k].alpha_total >= deg_to_rad(1.0)) {
      const auto& a0 = r.rows[k - 1];
      const auto& a1 = r.rows[k];
      t_sim = a0.time_s + (deg_to_rad(1.0) - a0.alpha_total) /
                              (a1.alpha_total - a0.alpha_total) * (a1.time_s - a0.time_s);
      break;
    }
  EXPECT_VALIDATED(t_sim, t1, 2e-3 * t1, "time for unstable alpha 0.1 -> 1 deg, s",
                   "linear divergence alpha0 cosh(lambda t), lambda^2 = Cm_alpha q S d / It");
}

TEST(FlightEvents, AltitudeCeilingInVacuumClimb) {
  // Vertical climb at 500 m/s from 1 km under constant g: reaches 10 km at
  // t = (v - sqrt(v^2 - 2 g dh)) / g (closed form).
  FlightConfig c;
  c.initial.launch = {1000.0, 0.0, 0.0, 500.0, kPi / 2, 0.0};
  c.stop.altitude_ceiling_m = 10000.0;
  c.stop.max_time_s = 100.0;
  c.integrator.abs_tol = c.integrator.rel_tol = 1e-10;
  const ConstantAtmosphere vacuum({0.0, 0.0, 300.0});
  const LinearAero aero(LinearAeroParameters{});
  const FlightResult r = fly(c, aero, vacuum);
  const double g = 9.80665, v = 500.0;
  EXPECT_EQ(r.termination, Termination::altitude_ceiling);
  EXPECT_NEAR(r.final_time_s, (v - std::sqrt(v * v - 2.0 * g * 9000.0)) / g, 1e-8);
  EXPECT_NEAR(r.rows.back().altitude_m, 10000.0, 1e-6);
}

class ThrowingAero final : public AeroModel {
 public:
  AeroCoefficients coefficients(const FlightCondition& c) const override {
    if (c.mach < 4.9) throw std::out_of_range("Mach below the table");
    return {};
  }
};

TEST(FlightEvents, ModelErrorIsAStatusNotACrash) {
  // A model that throws outside its Mach range (here below 4.9; the flight starts at Mach 4.8):
  // fly() reports termination model_error, status error and the model's message.
  FlightConfig c = unstable_body();
  c.initial.launch.speed_m_s = 1440.0;  // Mach 4.8 in 300 m/s air
  const ThrowingAero aero;
  const FlightResult r = fly(c, aero, kAir);
  EXPECT_EQ(r.termination, Termination::model_error);
  EXPECT_EQ(r.status, Status::error);
  EXPECT_NE(r.message.find("Mach below the table"), std::string::npos);
}

// A model that is fine except in two windows of Mach: mildly flagged (vacuum_limit) at the
// start, worse (outside_table) later, as the flight slows down.
class FlaggingAero final : public AeroModel {
 public:
  AeroCoefficients coefficients(const FlightCondition& c) const override {
    AeroCoefficients a;
    if (c.mach > 4.95) a.status = Status::vacuum_limit;
    if (c.mach < 4.8) a.status = Status::outside_table;
    return a;
  }
};

TEST(FlightEvents, StatusIsTheWorstRowStatusAndTheMessageSaysWhereAndWhen) {
  // The stand-in has no drag: gravity slows a vertical climb from Mach 5 (300 m/s air) instead.
  FlightConfig c = unstable_body();
  c.earth.g0_m_s2 = 9.80665;
  c.initial.launch.speed_m_s = 1500.0;  // Mach 5.0
  c.initial.launch.flight_path_angle = kPi / 2;
  c.initial.alpha_total = 0.0;
  c.stop.max_time_s = 10.0;
  c.integrator.output_interval_s = 0.01;
  const FlaggingAero aero;
  const FlightResult r = fly(c, aero, kAir);
  // The flight's status is the most severe row status (status_severity: outside_table 4 >
  // vacuum_limit 1), although vacuum_limit came first.
  EXPECT_EQ(r.status, Status::outside_table);
  // The message counts and times each status from the rows themselves.
  std::size_t vac = 0, out = 0;
  double out_first = -1.0, out_last = -1.0;
  for (const TrajectoryRow& w : r.rows) {
    if (w.status == Status::vacuum_limit) ++vac;
    if (w.status == Status::outside_table) {
      if (out == 0) out_first = w.time_s;
      out_last = w.time_s;
      ++out;
    }
  }
  // Mach 4.95 and 4.8 are passed at t = (1500 - 1485) / g = 1.53 s and (1500 - 1440) / g = 6.12 s
  // (v = v0 - g t, vacuum climb).
  ASSERT_GT(vac, 0u);
  ASSERT_GT(out, 0u);
  EXPECT_NEAR(out_first, 60.0 / 9.80665, 0.011);
  char expected[200];
  std::snprintf(expected, sizeof expected,
                "vacuum_limit in %zu of %zu rows (t = 0.00-%.2f s); outside_table in %zu of %zu rows "
                "(t = %.2f-%.2f s); termination: time_limit",
                vac, r.rows.size(), r.rows[vac - 1].time_s, out, r.rows.size(), out_first, out_last);
  EXPECT_EQ(r.message, expected);
}

TEST(FlightEvents, ConcurrentTrajectoriesGiveTheSerialAnswer) {
  // One const model and atmosphere shared by four threads: each result equals the serial one
  // bit for bit (fly() keeps no shared mutable state).
  LinearAeroParameters a;
  a.pitching_slope = -0.2;
  a.damping = {-5.0, -0.01};
  a.trim = {deg_to_rad(1.0), 0.3};
  a.roll_per_cant = 0.02;
  const LinearAero aero(a);
  FlightConfig c = unstable_body();
  c.stop.max_time_s = 3.0;
  c.initial.body_rates = {20.0, 0.0, 0.0};
  const FlightResult serial = fly(c, aero, kAir);
  std::vector<FlightResult> results(4);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < results.size(); ++i)
    threads.emplace_back([&, i] { results[i] = fly(c, aero, kAir); });
  for (auto& t : threads) t.join();
  for (const FlightResult& r : results) {
    ASSERT_EQ(r.rows.size(), serial.rows.size());
    EXPECT_EQ(r.rows.back().alpha_total, serial.rows.back().alpha_total);
    EXPECT_EQ(r.rows.back().body_rates, serial.rows.back().body_rates);
    EXPECT_EQ(r.summary.peak_alpha, serial.summary.peak_alpha);
  }
}

}  // namespace
}  // namespace spinfin::flight
