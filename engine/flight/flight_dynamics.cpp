#include "engine/flight/flight_dynamics.hpp"

#include <cmath>
#include <vector>

namespace spinfin::flight {

void incidence(const Eigen::Vector3d& v_body, double& alpha_total, double& roll_orientation) {
  // sqrt of the sum, not std::hypot: air-relative speeds are far from overflow, and hypot's
  // care for it was 3% of a table-aero flight (perf).
  const double cross = std::sqrt(v_body.y() * v_body.y() + v_body.z() * v_body.z());
  alpha_total = std::atan2(cross, v_body.x());
  roll_orientation = cross > 0.0 ? std::atan2(v_body.y(), v_body.z()) : 0.0;
}

Eigen::Quaterniond attitude_from_incidence(const EarthOptions& e, const Eigen::Vector3d& r,
                                           const Eigen::Vector3d& v_air, double alpha_total,
                                           double roll_orientation) {
  // Velocity frame: x along the air-relative velocity, z towards local down (perpendicular part).
  const Eigen::Matrix3d ned = local_ned(e, r);
  const Eigen::Vector3d x = v_air.norm() > 0.0 ? v_air.normalized() : Eigen::Vector3d(ned.col(0));
  Eigen::Vector3d z = ned.col(2) - ned.col(2).dot(x) * x;
  if (z.norm() < 1e-9) z = ned.col(0) - ned.col(0).dot(x) * x;  // vertical flight: use north
  z.normalize();
  Eigen::Matrix3d vframe;
  vframe.col(0) = x;
  vframe.col(1) = z.cross(x);
  vframe.col(2) = z;
  // Air velocity direction in body axes for (alpha, phi); the body is turned in the incidence
  // plane only (no roll about the velocity beyond phi).
  const Eigen::Vector3d u(std::cos(alpha_total), std::sin(alpha_total) * std::sin(roll_orientation),
                          std::sin(alpha_total) * std::cos(roll_orientation));
  const Eigen::Quaterniond body_to_vframe =
      Eigen::Quaterniond::FromTwoVectors(u, Eigen::Vector3d::UnitX());
  return (Eigen::Quaterniond(vframe) * body_to_vframe).normalized();
}

FlightDynamics::FlightDynamics(const FlightConfig& config, const AeroModel& aero,
                               const Atmosphere& atmosphere)
    : config_(config), aero_(aero), atmosphere_(atmosphere),
      inertia_(inertia_tensor(config.mass)), inertia_inverse_(inertia_.inverse()) {}

State FlightDynamics::initial_state() const {
  Eigen::Vector3d r, v;
  launch_state(config_.earth, config_.initial.launch, r, v);
  const Eigen::Quaterniond q =
      attitude_from_incidence(config_.earth, r, air_velocity(config_.earth, r, v),
                              config_.initial.alpha_total, config_.initial.roll_orientation);
  State x{};
  for (int i = 0; i < 3; ++i) {
    x[state_index::position + i] = r[i];
    x[state_index::velocity + i] = v[i];
    x[state_index::rates + i] = config_.initial.body_rates[i];
  }
  x[state_index::attitude + 0] = q.w();
  x[state_index::attitude + 1] = q.x();
  x[state_index::attitude + 2] = q.y();
  x[state_index::attitude + 3] = q.z();
  x[state_index::cant] = config_.initial.cant;
  return x;
}

Snapshot FlightDynamics::snapshot(const State& x) const {
  Snapshot s;
  const Eigen::Map<const Eigen::Vector3d> r(&x[state_index::position]);
  const Eigen::Map<const Eigen::Vector3d> v(&x[state_index::velocity]);
  const Eigen::Map<const Eigen::Vector3d> w(&x[state_index::rates]);
  s.attitude = Eigen::Quaterniond(x[state_index::attitude], x[state_index::attitude + 1],
                                  x[state_index::attitude + 2], x[state_index::attitude + 3])
                   .normalized();
  s.altitude_m = altitude(config_.earth, r);
  s.air = atmosphere_.sample(s.altitude_m);

  const Eigen::Vector3d v_body =
      s.attitude.conjugate() * air_velocity(config_.earth, r, v);
  FlightCondition& c = s.condition;
  c.speed_m_s = v_body.norm();
  incidence(v_body, c.alpha_total, c.roll_orientation);
  c.mach = c.speed_m_s / s.air.speed_of_sound_m_s;
  c.dynamic_pressure_Pa = 0.5 * s.air.density_kg_m3 * c.speed_m_s * c.speed_m_s;
  c.body_rates = w;
  c.cant = x[state_index::cant];
  c.reference_length_m = config_.reference.length_m;
  c.reynolds_per_m = s.air.density_kg_m3 > 0.0 ? s.air.density_kg_m3 * c.speed_m_s / air_viscosity(s.air) : 0.0;

  add_aerodynamics(s);
  return s;
}

void FlightDynamics::add_aerodynamics(Snapshot& s) const {
  if (s.condition.dynamic_pressure_Pa > 0.0) apply_coefficients(s, aero_.coefficients(s.condition));
}

void FlightDynamics::apply_coefficients(Snapshot& s, const AeroCoefficients& c) const {
  s.coefficients = c;
  const double qs = s.condition.dynamic_pressure_Pa * config_.reference.area_m2;
  s.force_body = qs * s.coefficients.force;
  s.moment_cg = qs * config_.reference.length_m * s.coefficients.moment - config_.mass.cg_offset.cross(s.force_body);
}

Eigen::Vector3d FlightDynamics::rolled_angular_acceleration(const Snapshot& s, double angle) const {
  Snapshot turned = s;
  turned.condition = turned_condition(s.condition, angle);
  add_aerodynamics(turned);
  return angular_acceleration(turned);
}

void FlightDynamics::rolled_angular_accelerations(const Snapshot& s, std::span<const RollTurn> turns,
                                                  std::span<Eigen::Vector3d> out) const {
  std::vector<FlightCondition> turned(turns.size());
  for (std::size_t k = 0; k < turns.size(); ++k) turned[k] = turned_condition(s.condition, turns[k]);
  const bool loaded = s.condition.dynamic_pressure_Pa > 0.0;
  std::vector<AeroCoefficients> coefficients(loaded ? turns.size() : 0);
  if (loaded) aero_.turned_coefficients(turned, coefficients);
  Snapshot at = s;
  for (std::size_t k = 0; k < turns.size(); ++k) {
    at.condition = turned[k];
    if (loaded) apply_coefficients(at, coefficients[k]);
    out[k] = angular_acceleration(at);
  }
}

Eigen::Vector3d FlightDynamics::angular_acceleration(const Snapshot& s) const {
  const Eigen::Vector3d& w = s.condition.body_rates;
  return inertia_inverse_ * (s.moment_cg - w.cross(inertia_ * w));
}

Eigen::Vector3d FlightDynamics::angular_acceleration(const State& x) const { return angular_acceleration(snapshot(x)); }

void FlightDynamics::rhs(const State& x, State& dxdt, double t) const {
  const Snapshot s = snapshot(x);
  const Eigen::Map<const Eigen::Vector3d> r(&x[state_index::position]);
  const Eigen::Map<const Eigen::Vector3d> w(&x[state_index::rates]);

  const Eigen::Vector3d accel =
      s.attitude * s.force_body / config_.mass.mass_kg + gravity(config_.earth, r);
  const Eigen::Vector3d wdot = angular_acceleration(s);

  // Quaternion kinematics on the raw (un-normalised) state plus a norm-restoring term.
  const double qw = x[state_index::attitude], qx = x[state_index::attitude + 1],
               qy = x[state_index::attitude + 2], qz = x[state_index::attitude + 3];
  const double k = 1.0 * (1.0 - (qw * qw + qx * qx + qy * qy + qz * qz));
  dxdt[state_index::attitude + 0] = 0.5 * (-qx * w.x() - qy * w.y() - qz * w.z()) + k * qw;
  dxdt[state_index::attitude + 1] = 0.5 * (qw * w.x() + qy * w.z() - qz * w.y()) + k * qx;
  dxdt[state_index::attitude + 2] = 0.5 * (qw * w.y() + qz * w.x() - qx * w.z()) + k * qy;
  dxdt[state_index::attitude + 3] = 0.5 * (qw * w.z() + qx * w.y() - qy * w.x()) + k * qz;

  for (int i = 0; i < 3; ++i) {
    dxdt[state_index::position + i] = x[state_index::velocity + i];
    dxdt[state_index::velocity + i] = accel[i];
    dxdt[state_index::rates + i] = wdot[i];
  }
  dxdt[state_index::cant] = cant_rate(config_.control, t, w.x(), x[state_index::cant]);
}

}  // namespace spinfin::flight
