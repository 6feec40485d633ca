#pragma once
// Taylor-Maccoll: inviscid supersonic flow over a sharp circular cone at zero incidence with an
// attached conical shock, perfect gas.
//
// Valid range: free-stream Mach > 1, gamma > 1, 0 <= half-angle <= max_cone_half_angle(M).
// Beyond that the shock detaches: Status::detached, no NaN (flow fields left at free stream).
// Below ~0.3 deg the shock angle differs from the Mach angle by less than double precision can
// resolve (beta - mu ~ theta^4), so surface Cp has an absolute floor of ~4e-5 there; from 0.5 deg
// up Cp agrees with slender-body theory to 0.5%.
// Below kSlenderConeLimit (0.11 deg; and 0.1 sqrt(M^2 - 1)) the direct problem is answered by
// slender-cone theory instead: the shock is a Mach wave to double precision there and the
// conical ODE singular at it (the integration never ended for 1e-9 deg at some Mach numbers).
// A surface Mach below 1 (cones just under the detachment limit) is still an attached solution
// but is flagged Status::subsonic_surface. Every call terminates: an integration that cannot
// proceed (a shock within ~1e-15 rad of the Mach angle) gives Status::not_converged, never a hang.
// Mach numbers below kMinMach leave no room for the shock-angle search: std::invalid_argument.
//
// The conical ODE is written in the speed V/Vmax (Vmax = sqrt(2 h0)), integrated from the
// shock inward with Boost.Odeint's adaptive Dormand-Prince 5(4) stepper with dense output;
// the cone surface is the ray where the polar velocity component vanishes.
#include <vector>

#include "engine/core/status.hpp"
#include "engine/gas/perfect_gas.hpp"

namespace spinfin::gas {

struct ConeFlow {
  double half_angle = 0.0;                 // rad
  double shock_angle = 0.0;                // rad, from the axis
  double surface_mach = 0.0;
  double surface_pressure_ratio = 1.0;     // p_s / p_inf
  double surface_density_ratio = 1.0;      // rho_s / rho_inf
  double surface_temperature_ratio = 1.0;  // T_s / T_inf
  double surface_cp = 0.0;                 // (p_s - p_inf) / q_inf
  double surface_speed_ratio = 1.0;        // V_s / V_inf
  double stagnation_pressure_ratio = 1.0;  // p0 behind the shock / p0 free stream
  Status status = Status::ok;
};

inline constexpr double kSlenderConeLimit = 2e-3;  // rad

// One ray of the conical field between the cone surface and the shock.
struct ConeRay {
  double theta = 0.0;           // polar angle from the cone axis, rad
  double radial_velocity = 0.0;  // V_r / V_inf
  double polar_velocity = 0.0;   // V_theta / V_inf (negative: towards the body)
  double mach = 0.0;
  double pressure_ratio = 1.0;   // p / p_inf
  double density_ratio = 1.0;    // rho / rho_inf
};

// Cone half-angle and surface state for a given shock angle (the "inverse" problem, one ODE
// integration). shock_angle must lie in (asin(1/M), pi/2).
ConeFlow cone_from_shock_angle(double mach, double shock_angle, const PerfectGas& gas = {});

// Cone flow from Mach and half-angle (the "direct" problem): root of half_angle(beta) bracketed
// from the Mach angle upward, where half_angle(beta) rises monotonically to its maximum, so the
// weak (attached) solution is found without failing near the Mach angle.
ConeFlow taylor_maccoll(double mach, double half_angle, const PerfectGas& gas = {});

// Linearised (von Karman-Moore; Liepmann & Roshko sec. 9.11) slender cone:
// Cp = delta^2 (2 ln(2 / (sqrt(M^2 - 1) delta)) - 1), isentropic compression, shock at the Mach
// angle. Relative error O(delta^2, (M delta)^2): 1.1% at M 1.5, 1 deg; below kSlenderConeLimit,
// where taylor_maccoll() uses it, < 4% at Mach 100 of a Cp below 1e-5, far inside the direct
// solver's own absolute floor there (~4e-5).
ConeFlow slender_cone(double mach, double half_angle, const PerfectGas& gas = {});

// Largest cone half-angle with an attached shock at this Mach (maximum of half_angle(beta)).
double max_cone_half_angle(double mach, const PerfectGas& gas = {});

// Rays of the solved field, `count` >= 2 of them equally spaced from the surface to the shock.
std::vector<ConeRay> cone_rays(double mach, double half_angle, int count,
                               const PerfectGas& gas = {});

}  // namespace spinfin::gas
