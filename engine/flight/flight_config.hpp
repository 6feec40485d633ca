#pragma once
// Everything one trajectory needs besides the aerodynamic and atmosphere models: plain structs
// that a JSON scenario layer (studies/) fills. SI units and radians throughout.
#include <cstdint>
#include <limits>

#include <Eigen/Core>

#include "engine/flight/earth_model.hpp"
#include "engine/flight/mass_properties.hpp"
#include "engine/flight/resonance_metrics.hpp"
#include "engine/flight/roll_control.hpp"

namespace spinfin::flight {

struct ReferenceGeometry {
  double area_m2 = 1.0;   // S = pi Rb^2
  double length_m = 1.0;  // d = 2 Rb
};

struct InitialState {
  LaunchPoint launch;  // position and Earth-relative velocity
  // Attitude relative to the air-relative velocity: total angle of attack and the aerodynamic
  // roll orientation phi (body reference ray theta = 0 measured from the windward ray). At
  // alpha = 0, phi = 0 puts body +z in the vertical plane of the velocity, pointing down-range
  // "down" (the local-down direction perpendicular to the velocity).
  double alpha_total = 0.0;
  double roll_orientation = 0.0;
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();  // p, q, r, rad/s
  double cant = 0.0;                                     // movable-fin cant, rad
};

struct StopConditions {
  double max_time_s = 60.0;
  double altitude_floor_m = 0.0;  // stop when descending through it (0 = ground impact)
  double altitude_ceiling_m = std::numeric_limits<double>::infinity();  // stop when rising through
  double alpha_limit = 3.14159;   // stop when total alpha reaches it, rad (default: never)
};

// Boost.Odeint stepper of a flight, all with error control and a dense output for rows and
// events: dopri5 = Dormand-Prince 5(4) (its own 4th-order interpolant); cash_karp54 = Cash-Karp
// 5(4) and fehlberg78 = Runge-Kutta-Fehlberg 7(8) (a quintic Hermite interpolant from the states
// and derivatives at the ends of the last two steps); bulirsch_stoer = Bulirsch-Stoer extrapolation (its
// own dense output). docs/performance.md compares them on the shipped scenarios.
enum class IntegratorMethod { dopri5, cash_karp54, fehlberg78, bulirsch_stoer };
inline constexpr IntegratorMethod kIntegratorMethods[] = {IntegratorMethod::dopri5, IntegratorMethod::cash_karp54,
                                                          IntegratorMethod::fehlberg78, IntegratorMethod::bulirsch_stoer};
// The scenario's integrator.method names.
constexpr const char* integrator_method_name(IntegratorMethod m) {
  switch (m) {
    case IntegratorMethod::dopri5: return "dopri5";
    case IntegratorMethod::cash_karp54: return "cash_karp54";
    case IntegratorMethod::fehlberg78: return "fehlberg78";
    case IntegratorMethod::bulirsch_stoer: return "bulirsch_stoer";
  }
  return "dopri5";
}

struct IntegratorOptions {
  IntegratorMethod method = IntegratorMethod::dopri5;
  double abs_tol = 1e-9;         // on every state component (m, m/s, -, rad/s, rad)
  double rel_tol = 1e-9;
  double max_step_s = 0.01;      // upper bound on the adaptive step
  double initial_step_s = 1e-4;
  double output_interval_s = 0.005;  // trajectory sampling (rows); events add a final row
  // Budgets, so that no input makes one flight run forever (a tolerance of 1e-300, a spin of
  // 1e6 Hz, a destabilising damping): when one runs out the flight stops with status
  // not_converged and the reason. Defaults never bite a sane flight (the paper's take ~10^4
  // steps and ~1 s): max_steps 0 means 10^6 + 100 max_time_s / max_step_s.
  std::uint64_t max_steps = 0;
  double max_wall_time_s = 600.0;  // wall-clock seconds of integration (machine dependent)
};


struct FlightConfig {
  MassProperties mass;
  ReferenceGeometry reference;
  EarthOptions earth;
  InitialState initial;
  RollControl control;
  StopConditions stop;
  IntegratorOptions integrator;
  ResonanceOptions resonance;
};

}  // namespace spinfin::flight
