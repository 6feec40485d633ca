#pragma once
// Shared set-ups for the flight tests: a vacuum / constant-air flight with no gravity, and the
// Prony extraction of two complex exponentials from a sampled angle history.
#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "engine/core/units.hpp"
#include "engine/flight/atmosphere_model.hpp"
#include "engine/flight/fly.hpp"

namespace spinfin::flight::test {

// Flat Earth, no gravity, level flight north at `speed`, altitude 10 km; tight tolerances.
inline FlightConfig quiet_flight(double speed, double duration) {
  FlightConfig c;
  c.earth.g0_m_s2 = 0.0;
  c.initial.launch.altitude_m = 10000.0;
  c.initial.launch.speed_m_s = speed;
  c.stop.max_time_s = duration;
  c.stop.altitude_floor_m = -1e12;  // never
  c.integrator.abs_tol = 1e-12;
  c.integrator.rel_tol = 1e-12;
  c.integrator.output_interval_s = 0.005;
  return c;
}

// A 100 kg body (I_x 1, I_t 10 kg m^2, d 0.5 m) in that flight at 1500 m/s for 20 s, through
// small_body_air (q = 112.5 kPa, Mach 5).
inline FlightConfig small_body_flight() {
  FlightConfig c = quiet_flight(1500.0, 20.0);
  c.mass.mass_kg = 100.0;
  c.mass.axial_inertia = 1.0;
  c.mass.transverse_inertia_y = c.mass.transverse_inertia_z = 10.0;
  c.reference = {kPi * 0.0625, 0.5};
  return c;
}
inline const ConstantAtmosphere small_body_air({0.1, 20000.0, 300.0});

// Complex angle of attack in the non-rolling (inertial) frame for flight near the inertial x
// axis: zeta = (e - v/|v|)_y + i (e - v/|v|)_z, e the nose direction (first order in angles).
inline std::complex<double> aoa_zeta(const TrajectoryRow& r) {
  const Eigen::Quaterniond q(r.attitude[0], r.attitude[1], r.attitude[2], r.attitude[3]);
  const Eigen::Vector3d e = q * Eigen::Vector3d::UnitX() - r.velocity.normalized();
  return {e.y(), e.z()};
}

// Prony's method for two modes: least-squares z_{n+2} = a z_{n+1} + b z_n, roots of
// s^2 - a s - b = 0 give exp(lambda_k dt). Returns lambda_k = decay + i frequency (1/s).
inline std::array<std::complex<double>, 2> prony2(const std::vector<std::complex<double>>& z,
                                                   double dt) {
  const Eigen::Index n = static_cast<Eigen::Index>(z.size()) - 2;
  Eigen::MatrixXcd a(n, 2);
  Eigen::VectorXcd b(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    a(k, 0) = z[static_cast<std::size_t>(k + 1)];
    a(k, 1) = z[static_cast<std::size_t>(k)];
    b(k) = z[static_cast<std::size_t>(k + 2)];
  }
  const Eigen::VectorXcd c = a.colPivHouseholderQr().solve(b);
  const std::complex<double> disc = std::sqrt(c(0) * c(0) + 4.0 * c(1));
  const std::complex<double> s1 = 0.5 * (c(0) + disc), s2 = 0.5 * (c(0) - disc);
  return {std::log(s1) / dt, std::log(s2) / dt};
}

}  // namespace spinfin::flight::test
