#pragma once
// fly(): one trajectory, a pure function of its inputs (no I/O, no shared mutable state, so many
// may run at once on one AeroModel and Atmosphere).
//
// Integration: Boost.Odeint's stepper of IntegratorOptions::method (default runge_kutta_dopri5)
// with error control and dense output (IntegratorOptions tolerances and maximum step). Events are located by root finding (TOMS 748)
// on the dense-output interpolant inside the step where they change sign:
//   altitude through the floor (ground impact at 0) or through the ceiling, total alpha reaching
//   the limit; the time limit ends the last step exactly. Rows are sampled at fixed
//   output_interval_s plus one row at the end.
// Budgets (IntegratorOptions::max_steps, max_wall_time_s) and a state or row that is not finite
// end the flight early with status not_converged and the reason in the message: every flight
// terminates, and no number it reports is NaN or infinite.
#include <functional>
#include <span>

#include "engine/flight/aero_model.hpp"
#include "engine/flight/atmosphere_model.hpp"
#include "engine/flight/flight_config.hpp"
#include "engine/flight/flight_dynamics.hpp"
#include "engine/flight/trajectory.hpp"

namespace spinfin::flight {

// progress (optional): called after every accepted step with the simulated time (e.g. for a
// periodic line on stderr in a CLI); must be cheap.
using FlightProgress = std::function<void(double time_s)>;
// sink (optional): the rows in order, each once, as they become final during the flight (their
// roll balance filled: a resonance stretch's rows when it ends), so that a caller can write them
// while the flight goes on; the result still holds them all. Called on fly()'s thread; it must
// not throw (an exception during the integration ends the flight as a model error, one at its
// end leaves fly()).
using RowSink = std::function<void(std::span<const TrajectoryRow> rows)>;
FlightResult fly(const FlightConfig& config, const AeroModel& aero, const Atmosphere& atmosphere,
                 const FlightProgress& progress = {}, const RowSink& sink = {});

// The step budget of a flight: io.max_steps, or by default 10^6 + 100 max_time_s / max_step_s.
std::uint64_t step_budget(const IntegratorOptions& io, double max_time_s);

// The trajectory row for one state (also used by tests and tools).
TrajectoryRow make_row(const FlightDynamics& dynamics, const State& x, double t);

}  // namespace spinfin::flight
