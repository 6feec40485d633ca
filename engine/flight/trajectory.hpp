#pragma once
// One sampled row of a trajectory (what `spinfin fly` writes to trajectory.csv) and the result of
// fly(). Units are SI/radians here; the CSV edge converts angles to degrees.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/core/status.hpp"
#include "engine/flight/outcome_validity.hpp"
#include "engine/flight/resonance_metrics.hpp"

namespace spinfin::flight {

struct TrajectoryRow {
  double time_s = 0.0;
  double altitude_m = 0.0;
  double downrange_m = 0.0;
  double speed_m_s = 0.0;  // air-relative
  double flight_path_angle = 0.0;
  double mach = 0.0;
  double dynamic_pressure_Pa = 0.0;
  double alpha_total = 0.0;
  double roll_orientation = 0.0;  // phi
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();
  double omega_n = 0.0;        // natural pitch frequency, rad/s (0 if statically unstable)
  double critical_spin = 0.0;  // p_crit, rad/s (0 if none)
  double spin_over_omega_n = 0.0;
  double spin_over_critical = 0.0;
  double cant = 0.0;
  double cant_command = 0.0;
  double spin_command = 0.0;
  double fin_roll_coefficient = 0.0;
  double fin_normal_force_N = 0.0;  // largest single-fin normal force
  double reynolds_per_m = 0.0;      // free-stream rho V / mu, 1/m
  double roll_damping = 0.0;        // C_lp the aerodynamics applied, per rad of p d / (2V)
  double pitch_damping = 0.0;       // Cmq + Cmalphadot applied, per rad of q d / (2V)
  std::optional<double> entropy_swallowed_fraction;  // AeroModel::entropy_swallowed_fraction(mach)
  RollBalance roll_balance;  // the roll equation at p_crit (roll_balance.hpp); in the band only
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // inertial frame of the Earth model
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector4d attitude = Eigen::Vector4d(1, 0, 0, 0);  // body->inertial quaternion w,x,y,z
  Status status = Status::ok;  // aerodynamic model status at this point
};

// step_budget / wall_time_budget: IntegratorOptions::max_steps / max_wall_time_s ran out;
// non_finite_state: the state left the doubles (an overflowing input or a diverging model).
enum class Termination { time_limit, ground_impact, altitude_floor, altitude_ceiling, alpha_limit,
                         integrator_failure, model_error, step_budget, wall_time_budget, non_finite_state };

constexpr const char* termination_name(Termination t) {
  switch (t) {
    case Termination::time_limit: return "time_limit";
    case Termination::ground_impact: return "ground_impact";
    case Termination::altitude_floor: return "altitude_floor";
    case Termination::altitude_ceiling: return "altitude_ceiling";
    case Termination::alpha_limit: return "alpha_limit";
    case Termination::integrator_failure: return "integrator_failure";
    case Termination::model_error: return "model_error";
    case Termination::step_budget: return "step_budget";
    case Termination::wall_time_budget: return "wall_time_budget";
    case Termination::non_finite_state: return "non_finite_state";
  }
  return "model_error";
}

struct FlightResult {
  std::vector<TrajectoryRow> rows;
  ResonanceSummary summary;
  Termination termination = Termination::time_limit;
  // Whether the numbers can be trusted, never a physical outcome (those are in `summary`):
  // not_converged (integrator gave up, a step or wall-time budget ran out, the state became
  // non-finite); error (a model threw); otherwise the most severe aerodynamic row status
  // (status_severity, the earliest on a tie), ok when none. docs/resonance-metrics.md.
  Status status = Status::ok;
  // The status of the flight up to the moment each outcome was decided (outcome_validity.hpp).
  OutcomeValidity validity;
  // Empty when ok; otherwise which row statuses, in how many rows and when, then
  // "termination: <name>" (and the exception text of a model error).
  std::string message;
  double final_time_s = 0.0;
  long steps = 0;
  long rhs_evaluations = 0;
};

}  // namespace spinfin::flight
