// Torque-free rigid body: conservation laws and the analytic solutions of Euler's equations.
#include <gtest/gtest.h>

#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <cmath>

#include "engine/core/units.hpp"
#include "engine/flight/composite_aero.hpp"
#include "engine/flight/fly.hpp"
#include "flight_test_support.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::flight {
namespace {

const ConstantAtmosphere kVacuum({0.0, 0.0, 300.0});
const LinearAero kNoAero(LinearAeroParameters{});

FlightConfig torque_free(double ix, double iy, double iz, const Eigen::Vector3d& w0, double t) {
  FlightConfig c = test::quiet_flight(0.0, t);
  c.mass.axial_inertia = ix;
  c.mass.transverse_inertia_y = iy;
  c.mass.transverse_inertia_z = iz;
  c.initial.body_rates = w0;
  c.integrator.abs_tol = 1e-13;
  c.integrator.rel_tol = 1e-13;
  c.integrator.max_step_s = 0.05;
  return c;
}

Eigen::Quaterniond attitude(const TrajectoryRow& r) {
  return {r.attitude[0], r.attitude[1], r.attitude[2], r.attitude[3]};
}

TEST(FlightRigidBody, InertiaTensorFromTiltedPrincipalAxes) {
  MassProperties m;
  m.axial_inertia = 2.0;
  m.transverse_inertia_y = 10.0;
  m.transverse_inertia_z = 12.0;
  m.tilt_pitch = 0.1;
  const Eigen::Matrix3d i = inertia_tensor(m);
  // Rotating diag(Ix, Iy, Iz) by eps about y (I' = R D R^T): Ixz = (Iz - Ix) sin eps cos eps,
  // Ixx = Ix cos^2 + Iz sin^2 (tensor transformation law, e.g. Goldstein, Classical Mechanics,
  // sec. 5.3).
  const double s = std::sin(0.1), c = std::cos(0.1);
  EXPECT_NEAR(i(0, 2), (12.0 - 2.0) * s * c, 1e-12);
  EXPECT_NEAR(i(0, 0), 2.0 * c * c + 12.0 * s * s, 1e-12);
  EXPECT_NEAR(i(1, 1), 10.0, 1e-12);
  // Trace (sum of principal moments) is invariant.
  EXPECT_NEAR(i.trace(), 24.0, 1e-12);
}

TEST(FlightRigidBody, TorqueFreeConservesMomentumAndEnergyOver1000Rotations) {
  // Asymmetric body with tilted principal axes, so the full tensor (all products of inertia)
  // is exercised; spin ~1 rev/s about body x for 1000 s.
  FlightConfig c = torque_free(1.0, 2.0, 3.0, {2.0 * kPi, 0.3, 0.2}, 1000.0);
  c.mass.tilt_pitch = 0.3;
  c.mass.tilt_yaw = 0.2;
  c.integrator.output_interval_s = 10.0;
  const FlightResult r = fly(c, kNoAero, kVacuum);
  ASSERT_EQ(r.termination, Termination::time_limit);
  const Eigen::Matrix3d i = inertia_tensor(c.mass);
  auto h_inertial = [&](const TrajectoryRow& row) {
    return Eigen::Vector3d(attitude(row) * (i * row.body_rates));
  };
  auto energy = [&](const TrajectoryRow& row) {
    return 0.5 * row.body_rates.dot(i * row.body_rates);
  };
  const Eigen::Vector3d h0 = h_inertial(r.rows.front());
  const double e0 = energy(r.rows.front());
  // Conservation laws of torque-free motion (Euler): |dH| / |H| and dT / T < 1e-8 (issue 5).
  EXPECT_VALIDATED((h_inertial(r.rows.back()) - h0).norm() / h0.norm(), 0.0, 1e-8,
                   "torque-free |dH|/|H| after 1000 rotations", "conservation of angular momentum");
  EXPECT_VALIDATED(std::abs(energy(r.rows.back()) - e0) / e0, 0.0, 1e-8,
                   "torque-free dT/T after 1000 rotations", "conservation of rotational energy");
  EXPECT_NEAR(r.rows.back().time_s, 1000.0, 1e-9);
}

TEST(FlightRigidBody, AxisymmetricPrecessionMatchesAnalyticSolution) {
  // Ix = 0.5, It = 2, spin p = 10 rad/s, transverse rate q0 = 1 rad/s.
  const double ix = 0.5, it = 2.0, p = 10.0, q0 = 1.0;
  FlightConfig c = torque_free(ix, it, it, {p, q0, 0.0}, 20.0);
  c.integrator.output_interval_s = 0.1;
  const FlightResult r = fly(c, kNoAero, kVacuum);
  // Body frame: (q, r) rotates at lambda = (It - Ix) / It * p (Euler's equations for a
  // symmetric top: q = q0 cos(lambda t), r = -q0 sin(lambda t); Goldstein sec. 5.6).
  const double lambda = (it - ix) / it * p;
  // Inertial frame: the symmetry axis cones about H at |H| / It with cos(theta) = Ix p / |H|.
  const Eigen::Vector3d h0 = Eigen::Vector3d(ix * p, it * q0, 0.0);  // initial attitude = identity
  const Eigen::Vector3d hu = h0.normalized();
  const double rate = h0.norm() / it;
  const Eigen::Vector3d e0 = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d u1 = (e0 - e0.dot(hu) * hu).normalized();
  const Eigen::Vector3d u2 = hu.cross(u1);
  const double ct = ix * p / h0.norm(), st = std::sqrt(1.0 - ct * ct);
  double worst_body = 0.0, worst_axis = 0.0;
  for (const TrajectoryRow& row : r.rows) {
    const double t = row.time_s;
    worst_body = std::max(worst_body, std::abs(row.body_rates.y() - q0 * std::cos(lambda * t)));
    worst_body = std::max(worst_body, std::abs(row.body_rates.z() + q0 * std::sin(lambda * t)));
    EXPECT_NEAR(row.body_rates.x(), p, 1e-10);
    const Eigen::Vector3d e = attitude(row) * Eigen::Vector3d::UnitX();
    const Eigen::Vector3d e_ref = ct * hu + st * (std::cos(rate * t) * u1 + std::sin(rate * t) * u2);
    worst_axis = std::max(worst_axis, (e - e_ref).norm());
  }
  EXPECT_VALIDATED(worst_body, 0.0, 1e-9, "symmetric top: max body-rate error, rad/s (20 s)",
                   "Euler's equations, body-frame precession (It - Ix)/It p (Goldstein 5.6)");
  EXPECT_VALIDATED(worst_axis, 0.0, 1e-9, "symmetric top: max symmetry-axis direction error",
                   "torque-free coning about H at |H|/It (Goldstein 5.6)");
}

// The rows of Cash-Karp and Fehlberg flights come from the interpolant over the last two steps
// (fly.cpp, HermiteDenseOutput: quintic, O(h^6)). Fehlberg 7(8) at tolerance 1e-12 takes steps
// of ~22 ms on the symmetric top (spin 10 rad/s, the (q, r) pair turning at 7.5 rad/s), ~11
// rows of 2 ms each: its rows must follow the closed form (Goldstein 5.6) to 1e-8 rad/s. They
// do to 4.2e-9; a cubic Hermite over the last step alone (O(h^4), the interpolant before
// 2026-12-24, tried as a mutation) is off by 1.9e-6.
TEST(FlightRigidBody, RowsBetweenLongFehlbergStepsFollowTheSymmetricTop) {
  const double ix = 0.5, it = 2.0, p = 10.0, q0 = 1.0;
  FlightConfig c = torque_free(ix, it, it, {p, q0, 0.0}, 20.0);
  c.integrator.method = IntegratorMethod::fehlberg78;
  c.integrator.abs_tol = c.integrator.rel_tol = 1e-12;
  c.integrator.max_step_s = 0.2;
  c.integrator.output_interval_s = 0.002;
  const FlightResult r = fly(c, kNoAero, kVacuum);
  EXPECT_LT(r.steps, 1000);  // steps of ~22 ms: ~11 rows each, interpolated
  const double lambda = (it - ix) / it * p;
  double worst = 0.0;
  for (const TrajectoryRow& row : r.rows) {
    const double t = row.time_s;
    worst = std::max(worst, std::abs(row.body_rates.y() - q0 * std::cos(lambda * t)));
    worst = std::max(worst, std::abs(row.body_rates.z() + q0 * std::sin(lambda * t)));
  }
  EXPECT_VALIDATED(worst, 0.0, 1e-8, "symmetric top, Fehlberg 7(8) rows between its ~22 ms steps: max body-rate error, rad/s",
                   "Euler's equations, body-frame precession (It - Ix)/It p (Goldstein 5.6)");
}

TEST(FlightRigidBody, AsymmetricBodyMatchesJacobiEllipticSolution) {
  // Euler's equations for I1 < I2 < I3 with M^2 > 2 E I2 (rotation about the minor axis
  // family): Landau & Lifshitz, Mechanics, sec. 37, eqs. 37.10:
  //   w1 = A1 cn(tau), w2 = A2 sn(tau), w3 = A3 dn(tau), tau = t sqrt((I3-I2)(M^2-2EI1)/(I1I2I3)),
  //   k^2 = (I2-I1)(2EI3-M^2) / ((I3-I2)(M^2-2EI1)).
  const double i1 = 1.0, i2 = 2.0, i3 = 3.0, w1 = 1.0, w3 = 1.0;
  FlightConfig c = torque_free(i1, i2, i3, {w1, 0.0, w3}, 30.0);
  c.integrator.output_interval_s = 0.05;
  const FlightResult r = fly(c, kNoAero, kVacuum);
  const double e2 = i1 * w1 * w1 + i3 * w3 * w3;  // 2E
  const double m2 = i1 * i1 * w1 * w1 + i3 * i3 * w3 * w3;
  ASSERT_GT(m2, e2 * i2);
  const double a1 = std::sqrt((e2 * i3 - m2) / (i1 * (i3 - i1)));
  const double a2 = std::sqrt((e2 * i3 - m2) / (i2 * (i3 - i2)));
  const double a3 = std::sqrt((m2 - e2 * i1) / (i3 * (i3 - i1)));
  const double rate = std::sqrt((i3 - i2) * (m2 - e2 * i1) / (i1 * i2 * i3));
  const double k = std::sqrt((i2 - i1) * (e2 * i3 - m2) / ((i3 - i2) * (m2 - e2 * i1)));
  double worst = 0.0;
  for (const TrajectoryRow& row : r.rows) {
    double cn = 0.0, dn = 0.0;
    const double sn = boost::math::jacobi_elliptic(k, rate * row.time_s, &cn, &dn);
    worst = std::max({worst, std::abs(row.body_rates.x() - a1 * cn),
                      std::abs(row.body_rates.y() - a2 * sn),
                      std::abs(row.body_rates.z() - a3 * dn)});
  }
  EXPECT_VALIDATED(worst, 0.0, 1e-9, "asymmetric body: max body-rate error, rad/s (30 s)",
                   "Jacobi-elliptic solution, Landau & Lifshitz, Mechanics, sec. 37");
}

}  // namespace
}  // namespace spinfin::flight
