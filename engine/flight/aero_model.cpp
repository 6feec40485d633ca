#include "engine/flight/aero_model.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/units.hpp"

namespace spinfin::flight {

FlightCondition turned_condition(const FlightCondition& c, double angle) {
  FlightCondition t = c;
  const double co = std::cos(angle), si = std::sin(angle);
  const Eigen::Vector3d& w = c.body_rates;
  t.body_rates = {w.x(), co * w.y() + si * w.z(), -si * w.y() + co * w.z()};  // Rx(angle)^T w
  if (c.alpha_total > 0.0 && c.alpha_total < kPi) t.roll_orientation = std::remainder(c.roll_orientation + angle, 2.0 * kPi);
  return t;
}

void AeroModel::turned_coefficients(std::span<const FlightCondition> turned, std::span<AeroCoefficients> out) const {
  for (std::size_t k = 0; k < turned.size(); ++k) out[k] = coefficients(turned[k]);
}

StaticStability AeroModel::stability(double mach, double alpha_total) const {
  constexpr double h = 1e-4;
  FlightCondition c;
  c.mach = mach;
  c.speed_m_s = 1.0;
  c.dynamic_pressure_Pa = 1.0;
  // At phi = 0 the incidence plane is the body x-z plane: CN = -CZ, Cm = body Cm.
  auto at = [&](double a) {
    c.alpha_total = a;
    return coefficients(c);
  };
  const double lo = std::max(alpha_total - h, 0.0);
  const double hi = alpha_total + h;
  const AeroCoefficients a = at(lo), b = at(hi);
  return {(-b.force.z() + a.force.z()) / (hi - lo), (b.moment.y() - a.moment.y()) / (hi - lo)};
}

}  // namespace spinfin::flight
