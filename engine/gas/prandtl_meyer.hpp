#pragma once
// Prandtl-Meyer expansion of a perfect gas.
// nu(M) is defined for M >= 1 and rises monotonically from 0 to
// nu_max = (pi/2) (sqrt((g+1)/(g-1)) - 1) as M -> infinity (about 130.45 deg for g = 1.4).
#include "engine/core/status.hpp"
#include "engine/gas/perfect_gas.hpp"

namespace spinfin::gas {

double prandtl_meyer(double mach, const PerfectGas& gas = {});  // nu, rad; throws for M < 1
double prandtl_meyer_max(const PerfectGas& gas = {});           // nu at M = infinity, rad

// Inverse: the Mach number whose nu equals `nu` in [0, nu_max). Solved with TOMS 748 on a
// bracket grown geometrically in M, to a relative tolerance of ~1e-15 in M; NaN should the
// search fail (expansion() then says not_converged).
double prandtl_meyer_inverse(double nu, const PerfectGas& gas = {});

struct Expansion {
  double downstream_mach = 1.0;
  double pressure_ratio = 1.0;  // p2/p1, 0 at the vacuum limit
  Status status = Status::ok;   // ok, or vacuum_limit when the turn exceeds nu_max - nu(M1)
};

// Expansion of a flow at Mach `mach` >= 1 through a turn `turn` >= 0 (rad). Beyond the vacuum
// limit the pressure ratio is floored at 0 and downstream Mach reported as infinity is avoided:
// the status says vacuum_limit and downstream_mach is the largest finite value reached.
Expansion expansion(double mach, double turn, const PerfectGas& gas = {});

}  // namespace spinfin::gas
