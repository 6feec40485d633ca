#pragma once
// The roll equation at the critical spin: can the roll-orientation-dependent moments hold the
// spin at p_crit against the rest of the roll moment? (the steady-state trim view of lock-in,
// Price, "Sources, Mechanisms and Control of Roll Resonance Phenomena for Sounding Rockets",
// AIAA 67-1324: lock-in persists while the orientation-dependent roll moment can balance the
// roll drive; docs/resonance-metrics.md turns it into lock_in_margin).
//
// For a trajectory state the body is given, in thought, the spin sign(p) p_crit and the cant the
// roll control would command at that spin (the actual cant with control off), then turned about
// its own axis through `orientations` equally spaced angles, with the air-relative velocity (so
// the total angle of attack), the position and the inertial angular velocity kept. The roll
// acceleration dp/dt of each (the full rate equation: aerodynamic moments about the centre of
// mass, including its lateral offset, and the products of inertia) splits into
//   drive  its mean over the orientations: cant roll, roll damping at p_crit, the mean of the
//          induced roll, the control's response to the spin being p_crit;
//   hold   the orientation-dependent rest (CG offset x normal force, the fins' induced sin 2phi
//          and cos 2phi roll, products of inertia), of which [hold_low, hold_high] is the
//          range over the sampled orientations.
// Signs along the spin: positive increases |p|.
#include "engine/flight/flight_dynamics.hpp"
#include "engine/flight/resonance_metrics.hpp"  // RollBalance
#include "engine/flight/trajectory.hpp"

namespace spinfin::flight {

// 36 orientations (10 deg, the roll step of the default fin table) put the sampled range within
// 0.3% of that of 72 on the shipped scenarios' margins; the fins' induced roll has harmonics up to
// the 4th and the tables are piecewise linear in roll, so fewer under-sample it (12: up to 0.1 off
// in lock_in_margin for paper-two-fin-nonlinear).
inline constexpr int kRollBalanceOrientations = 36;
// Evaluated every 40 ms inside a resonance stretch, interpolated between: the margins of the
// shipped scenarios and of the RVRTV cant sweep are the same to 1e-3 as evaluating every 5 ms row.
inline constexpr double kRollBalanceInterval_s = 0.04;

RollBalance roll_balance_at_critical_spin(const FlightDynamics& dynamics, const State& x, double t,
                                          double critical_spin,
                                          int orientations = kRollBalanceOrientations);

// Fills TrajectoryRow::roll_balance of the rows in the resonance band (| |p| / p_crit - 1 | <
// band) from the state each row holds, as the rows arrive during the flight. In each unbroken
// in-band stretch it is evaluated at the first and last rows and at rows `interval_s` apart
// between, and interpolated linearly in time in between (the balance follows the flight
// condition and alpha, slow beside the sampling). fill(rows, false) fills what the rows so far
// decide and returns how many rows from the front are final (out of band, or with their roll
// balance filled: in a stretch that goes on, up to its last evaluated row); fill(rows, true), at
// the end of the flight, fills the rest. The same numbers however the rows arrive.
class RollBalanceFiller {
 public:
  RollBalanceFiller(const FlightDynamics& dynamics, double band, double interval_s = kRollBalanceInterval_s,
                    int orientations = kRollBalanceOrientations);
  std::size_t fill(std::vector<TrajectoryRow>& rows, bool complete);

 private:
  const FlightDynamics& dynamics_;
  double band_, interval_s_;
  std::vector<RollTurn> turns_;
  std::size_t next_ = 0;   // the next row to look at
  std::size_t final_ = 0;  // rows before it are final
  std::size_t last_ = 0;   // the stretch's last evaluated row
  bool in_stretch_ = false;
};

// The state a trajectory row was sampled from.
State row_state(const TrajectoryRow& row);

// The state turned by `angle` about the body x axis, with the inertial angular velocity kept
// (the body rates' q, r rotate into the new axes; p unchanged).
State rolled_about_body_axis(const State& x, double angle);

}  // namespace spinfin::flight
