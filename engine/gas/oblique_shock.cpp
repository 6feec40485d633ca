#include "engine/gas/oblique_shock.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/core/root.hpp"

namespace spinfin::gas {

double deflection_from_shock_angle(double mach, double shock_angle, const PerfectGas& gas) {
  const double m2 = mach * mach;
  const double s = std::sin(shock_angle);
  const double num = 2.0 / std::tan(shock_angle) * (m2 * s * s - 1.0);
  const double den = m2 * (gas.gamma + std::cos(2.0 * shock_angle)) + 2.0;
  return std::atan(num / den);
}

double shock_angle_at_max_deflection(double mach, const PerfectGas& gas) {
  const double g = gas.gamma;
  const double m2 = mach * mach;
  const double root = std::sqrt((g + 1.0) * ((g + 1.0) * m2 * m2 + 8.0 * (g - 1.0) * m2 + 16.0));
  const double sin2 = ((g + 1.0) * m2 - 4.0 + root) / (4.0 * g * m2);
  return std::asin(std::sqrt(sin2));
}

double max_deflection(double mach, const PerfectGas& gas) {
  require_valid(gas);
  require_supersonic(mach, "max deflection");
  return deflection_from_shock_angle(mach, shock_angle_at_max_deflection(mach, gas), gas);
}

namespace {

ShockJump oblique_jump(double mach, double beta, double theta, const PerfectGas& gas) {
  const double mn1 = mach * std::sin(beta);
  ShockJump jump = mn1 > 1.0 ? normal_shock(mn1, gas) : ShockJump{};
  if (mn1 <= 1.0) jump.downstream_mach = mn1;  // Mach wave: no jump
  jump.downstream_mach = jump.downstream_mach / std::sin(beta - theta);
  return jump;
}

}  // namespace

ObliqueShock oblique_shock(double mach, double deflection, const PerfectGas& gas) {
  require_valid(gas);
  require_supersonic(mach, "oblique shock");
  if (!std::isfinite(deflection) || deflection < 0.0)
    throw std::invalid_argument("oblique shock: deflection " + std::to_string(deflection) +
                                " rad is not >= 0");
  ObliqueShock result;
  const double beta_max = shock_angle_at_max_deflection(mach, gas);
  result.max_deflection = deflection_from_shock_angle(mach, beta_max, gas);
  const double mach_angle = std::asin(1.0 / mach);

  if (deflection > result.max_deflection) {
    // Documented fallback: normal shock (the bow shock on the stagnation streamline).
    result.status = Status::detached;
    result.shock_angle = 0.5 * std::numbers::pi;
    result.jump = normal_shock(mach, gas);
    return result;
  }
  if (deflection == 0.0) {
    result.shock_angle = mach_angle;
    result.jump = oblique_jump(mach, mach_angle, 0.0, gas);
    return result;
  }
  // theta(beta) - deflection changes sign on [mach_angle, beta_max]: negative at the Mach angle
  // (theta = 0), non-negative at beta_max. TOMS 748 converges superlinearly on this bracket.
  auto f = [&](double beta) { return deflection_from_shock_angle(mach, beta, gas) - deflection; };
  const Root beta = bracketed_root(f, mach_angle, beta_max, -deflection, result.max_deflection - deflection, 50, 100);
  result.shock_angle = beta.x;
  if (!beta.converged) result.status = Status::not_converged;
  result.jump = oblique_jump(mach, result.shock_angle, deflection, gas);
  return result;
}

}  // namespace spinfin::gas
