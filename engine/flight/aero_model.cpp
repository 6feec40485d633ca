#include "engine/flight/aero_model.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/units.hpp"

namespace spinfin::flight {

RollTurn roll_turn(double angle) { return {angle, std::cos(angle), std::sin(angle)}; }

FlightCondition turned_condition(const FlightCondition& c, double angle) { return turned_condition(c, roll_turn(angle)); }

FlightCondition turned_condition(const FlightCondition& c, const RollTurn& turn) {
  FlightCondition t = c;
  const double co = turn.cos, si = turn.sin;
  const Eigen::Vector3d& w = c.body_rates;
  t.body_rates = {w.x(), co * w.y() + si * w.z(), -si * w.y() + co * w.z()};  // Rx(angle)^T w
  if (c.alpha_total > 0.0 && c.alpha_total < kPi) {
    // phi + angle into (-pi, pi]: for a sum in (-pi, 3pi) (phi from incidence(), a turn of one
    // revolution or less) subtracting 2 pi once is exact (Sterbenz) and is what std::remainder
    // returns, at a fraction of its cost (the roll balance turns ~20,000 times a flight).
    const double sum = c.roll_orientation + turn.angle;
    t.roll_orientation = sum > -kPi && sum < 3.0 * kPi ? (sum > kPi ? sum - 2.0 * kPi : sum)
                                                         : std::remainder(sum, 2.0 * kPi);
  }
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
