#pragma once
// Rigid-body six-degree-of-freedom equations of motion (about the centre of mass):
//   dr/dt = v                        (inertial frame of the Earth model)
//   dv/dt = R F_b / m + g(r)         (R: body -> inertial rotation from the quaternion)
//   dq/dt = q (x) (0, w) / 2 + k (1 - |q|^2) q   (the second term keeps |q| at 1; R uses q/|q|)
//   dw/dt = I^-1 (M_cg - w x I w)    (full inertia tensor with products of inertia)
//   d(delta)/dt = roll-control actuator (roll_control.hpp)
// Aerodynamic forces come from the AeroModel about the aerodynamic reference point and are
// moved to the centre of mass: M_cg = M_ref - r_cg x F (r_cg = MassProperties::cg_offset).
// The flight condition uses the centre-of-mass air-relative velocity (the small velocity of the
// reference point relative to it, w x r_cg, is neglected).
#include <array>
#include <span>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/flight/aero_model.hpp"
#include "engine/flight/atmosphere_model.hpp"
#include "engine/flight/flight_config.hpp"

namespace spinfin::flight {

inline constexpr std::size_t kStateSize = 14;
using State = std::array<double, kStateSize>;
// Layout: [0,3) position, [3,6) velocity, [6,10) quaternion w x y z, [10,13) body rates,
// [13] movable cant.
namespace state_index {
inline constexpr std::size_t position = 0, velocity = 3, attitude = 6, rates = 10, cant = 13;
}

// Everything derived from one state: what the right-hand side and a trajectory row need.
struct Snapshot {
  double altitude_m = 0.0;
  AtmosphereSample air;
  FlightCondition condition;
  AeroCoefficients coefficients;
  Eigen::Vector3d force_body = Eigen::Vector3d::Zero();   // N, aerodynamic
  Eigen::Vector3d moment_cg = Eigen::Vector3d::Zero();    // N m, about the centre of mass
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // normalised, body -> inertial
};

class FlightDynamics {
 public:
  // Models are held by reference and must outlive this object; all calls are const.
  FlightDynamics(const FlightConfig& config, const AeroModel& aero, const Atmosphere& atmosphere);

  State initial_state() const;
  Snapshot snapshot(const State& x) const;
  void rhs(const State& x, State& dxdt, double t) const;
  // dw/dt of the state (body axes, rad/s^2): the rate equation of rhs() alone.
  Eigen::Vector3d angular_acceleration(const State& x) const;
  // dw/dt of the state x of `s` = snapshot(x) turned by `angle` about the body x axis
  // (rolled_about_body_axis, roll_balance.hpp): the turn changes neither the position, the air
  // data, the speed nor the total incidence, only the roll orientation (phi + angle) and the
  // body components of the rates, so only the aerodynamics is evaluated again. Equal to
  // angular_acceleration(rolled_about_body_axis(x, angle)) up to rounding
  // (tests/engine/flight/test_roll_balance.cpp).
  Eigen::Vector3d rolled_angular_acceleration(const Snapshot& s, double angle) const;
  // out[k] = rolled_angular_acceleration(s, turns[k].angle) up to rounding, from one
  // AeroModel::turned_coefficients sweep (which shares what the turn does not change): what the
  // roll balance uses, turning each state it evaluates 36 times.
  void rolled_angular_accelerations(const Snapshot& s, std::span<const RollTurn> turns,
                                    std::span<Eigen::Vector3d> out) const;
  void operator()(const State& x, State& dxdt, double t) const { rhs(x, dxdt, t); }

  const FlightConfig& config() const { return config_; }
  const AeroModel& aero() const { return aero_; }
  const Eigen::Matrix3d& inertia() const { return inertia_; }
  double transverse_inertia() const { return 0.5 * (inertia_(1, 1) + inertia_(2, 2)); }

 private:
  // I^-1 (M_cg - w x I w) with the snapshot's moment and body rates.
  Eigen::Vector3d angular_acceleration(const Snapshot& s) const;
  // s.coefficients, s.force_body and s.moment_cg from s.condition (nothing when q = 0).
  void add_aerodynamics(Snapshot& s) const;
  // s.coefficients = c, and the force and moment about the centre of mass they give at s's q.
  void apply_coefficients(Snapshot& s, const AeroCoefficients& c) const;
  const FlightConfig& config_;
  const AeroModel& aero_;
  const Atmosphere& atmosphere_;
  Eigen::Matrix3d inertia_;
  Eigen::Matrix3d inertia_inverse_;
};

// Total angle of attack and roll orientation from the air-relative velocity in body axes.
void incidence(const Eigen::Vector3d& v_body, double& alpha_total, double& roll_orientation);
// Body -> inertial attitude for a total alpha and roll orientation relative to the air-relative
// velocity (inertial) at position r (see InitialState for the convention).
Eigen::Quaterniond attitude_from_incidence(const EarthOptions& e, const Eigen::Vector3d& r,
                                           const Eigen::Vector3d& v_air, double alpha_total,
                                           double roll_orientation);

}  // namespace spinfin::flight
