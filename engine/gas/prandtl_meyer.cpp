#include "engine/gas/prandtl_meyer.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/core/root.hpp"
#include "engine/gas/isentropic.hpp"

namespace spinfin::gas {

double prandtl_meyer(double mach, const PerfectGas& gas) {
  if (!std::isfinite(mach) || mach < 1.0)
    throw std::invalid_argument("Prandtl-Meyer: Mach " + std::to_string(mach) + " is below 1");
  const double g = gas.gamma;
  const double k = std::sqrt((g + 1.0) / (g - 1.0));
  const double b = std::sqrt(mach * mach - 1.0);
  return k * std::atan(b / k) - std::atan(b);
}

double prandtl_meyer_max(const PerfectGas& gas) {
  return 0.5 * std::numbers::pi * (std::sqrt((gas.gamma + 1.0) / (gas.gamma - 1.0)) - 1.0);
}

double prandtl_meyer_inverse(double nu, const PerfectGas& gas) {
  require_valid(gas);
  const double nu_max = prandtl_meyer_max(gas);
  if (!std::isfinite(nu) || nu < 0.0 || nu >= nu_max)
    throw std::invalid_argument("Prandtl-Meyer inverse: nu " + std::to_string(nu) +
                                " rad is outside [0, " + std::to_string(nu_max) + ")");
  if (nu == 0.0) return 1.0;
  auto f = [&](double m) { return prandtl_meyer(m, gas) - nu; };
  // nu(M) is monotone: grow the upper end geometrically until it brackets the root. Inside
  // [0, nu_max) the root is finite (below ~1e10 for the expansion's cap at nu_max (1 - 1e-9));
  // 2^100 ends the growth whatever rounding does near nu_max.
  double lo = 1.0, hi = 2.0;
  for (int doubling = 0; doubling < 100 && f(hi) < 0.0; ++doubling) {
    lo = hi;
    hi *= 2.0;
  }
  return bracketed_root(f, lo, hi, 52, 200).x;
}

Expansion expansion(double mach, double turn, const PerfectGas& gas) {
  require_valid(gas);
  if (!std::isfinite(mach) || mach < 1.0)
    throw std::invalid_argument("expansion: Mach " + std::to_string(mach) + " is below 1");
  if (!std::isfinite(turn) || turn < 0.0)
    throw std::invalid_argument("expansion: turn " + std::to_string(turn) + " rad is not >= 0");
  Expansion result;
  const double nu2 = prandtl_meyer(mach, gas) + turn;
  // Keep a hair below nu_max so the inverse stays finite; the pressure there is ~1e-40 of p1.
  const double nu_cap = prandtl_meyer_max(gas) * (1.0 - 1e-9);
  if (nu2 >= nu_cap) {
    result.status = Status::vacuum_limit;
    result.downstream_mach = prandtl_meyer_inverse(nu_cap, gas);
    result.pressure_ratio = 0.0;
    return result;
  }
  result.downstream_mach = prandtl_meyer_inverse(nu2, gas);
  result.pressure_ratio = stagnation_pressure_ratio(mach, gas) /
                          stagnation_pressure_ratio(result.downstream_mach, gas);
  if (!std::isfinite(result.downstream_mach) || !std::isfinite(result.pressure_ratio))
    result.status = Status::not_converged;
  return result;
}

}  // namespace spinfin::gas
