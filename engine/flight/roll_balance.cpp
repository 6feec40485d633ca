#include "engine/flight/roll_balance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace spinfin::flight {

State rolled_about_body_axis(const State& x, double angle) {
  State y = x;
  const Eigen::Quaterniond q(x[state_index::attitude], x[state_index::attitude + 1],
                             x[state_index::attitude + 2], x[state_index::attitude + 3]);
  // New body axes = old ones turned by `angle` about x: body -> inertial is q * Rx(angle).
  const Eigen::Quaterniond turned = q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
  y[state_index::attitude + 0] = turned.w();
  y[state_index::attitude + 1] = turned.x();
  y[state_index::attitude + 2] = turned.y();
  y[state_index::attitude + 3] = turned.z();
  // The same inertial angular velocity in the new axes: Rx(angle)^T w.
  const double c = std::cos(angle), s = std::sin(angle);
  const double wq = x[state_index::rates + 1], wr = x[state_index::rates + 2];
  y[state_index::rates + 1] = c * wq + s * wr;
  y[state_index::rates + 2] = -s * wq + c * wr;
  return y;
}

namespace {

// The orientations' equally spaced turns, with their cosines and sines: built once per flight.
std::vector<RollTurn> equal_turns(int orientations) {
  std::vector<RollTurn> turns;
  for (int j = 0; j < orientations; ++j) turns.push_back(roll_turn(2.0 * std::numbers::pi * j / orientations));
  return turns;
}

RollBalance balance(const FlightDynamics& dyn, const State& x, double t, double critical_spin,
                    const std::vector<RollTurn>& turns) {
  RollBalance out;
  if (!(critical_spin > 0.0) || turns.size() < 3) return out;
  const double sign = x[state_index::rates] < 0.0 ? -1.0 : 1.0;
  State at = x;
  at[state_index::rates] = sign * critical_spin;
  const RollControl& control = dyn.config().control;
  if (control.enabled) at[state_index::cant] = cant_command(control, t, sign * critical_spin);
  const std::size_t n = turns.size();
  std::vector<Eigen::Vector3d> wdot(n);
  dyn.rolled_angular_accelerations(dyn.snapshot(at), turns, wdot);  // the air data are those of every turn
  double mean = 0.0;  // dp/dt along the spin, sign * wdot.x(), over the turns
  for (const Eigen::Vector3d& a : wdot) mean += sign * a.x() / static_cast<double>(n);
  out.evaluated = true;
  out.drive = mean;
  for (const Eigen::Vector3d& a : wdot) {
    out.hold_low = std::min(out.hold_low, sign * a.x() - mean);
    out.hold_high = std::max(out.hold_high, sign * a.x() - mean);
  }
  return out;
}

}  // namespace

RollBalance roll_balance_at_critical_spin(const FlightDynamics& dyn, const State& x, double t,
                                          double critical_spin, int orientations) {
  if (orientations < 3) return {};
  return balance(dyn, x, t, critical_spin, equal_turns(orientations));
}

State row_state(const TrajectoryRow& row) {
  State x{};
  for (int i = 0; i < 3; ++i) {
    x[state_index::position + i] = row.position[i];
    x[state_index::velocity + i] = row.velocity[i];
    x[state_index::rates + i] = row.body_rates[i];
  }
  for (int i = 0; i < 4; ++i) x[state_index::attitude + i] = row.attitude[i];
  x[state_index::cant] = row.cant;
  return x;
}

RollBalanceFiller::RollBalanceFiller(const FlightDynamics& dynamics, double band, double interval_s, int orientations)
    : dynamics_(dynamics), band_(band), interval_s_(interval_s),
      turns_(orientations < 3 ? std::vector<RollTurn>{} : equal_turns(orientations)) {}

// Row by row: in an unbroken in-band stretch [a, b] the balance is
// evaluated at a, at every row at least interval_s after the last evaluated one, and at b, and
// linear in time between. Whether a row is b is known once the next row is in (or the flight
// has ended); a row evaluated for the interval is evaluated whatever comes after it, so rows up
// to the last evaluated one are final while the stretch goes on.
std::size_t RollBalanceFiller::fill(std::vector<TrajectoryRow>& rows, bool complete) {
  const auto in_band = [&](std::size_t k) {
    return in_resonance(rows[k].body_rates.x(), rows[k].critical_spin, band_);
  };
  const auto evaluate = [&](std::size_t k) {
    rows[k].roll_balance = balance(dynamics_, row_state(rows[k]), rows[k].time_s, rows[k].critical_spin, turns_);
  };
  while (next_ < rows.size()) {
    const std::size_t k = next_;
    if (!in_stretch_) {
      if (in_band(k)) {
        in_stretch_ = true;
        evaluate(k);
        last_ = k;
      }
      final_ = next_ = k + 1;
      continue;
    }
    if (!in_band(k)) {  // the stretch ended at k - 1, which was evaluated
      in_stretch_ = false;
      continue;
    }
    if (rows[k].time_s - rows[last_].time_s < interval_s_) {
      if (k + 1 == rows.size() && !complete) break;  // is k the stretch's last row? not known yet
      const bool stretch_end = k + 1 == rows.size() || !in_band(k + 1);
      if (!stretch_end) {
        next_ = k + 1;  // interpolated once the next evaluated row is known
        continue;
      }
    }
    evaluate(k);
    const RollBalance& p = rows[last_].roll_balance;
    const RollBalance& q = rows[k].roll_balance;
    for (std::size_t j = last_ + 1; j < k; ++j) {  // linear in time between evaluated rows
      const double f = (rows[j].time_s - rows[last_].time_s) / (rows[k].time_s - rows[last_].time_s);
      RollBalance& r = rows[j].roll_balance;
      r.evaluated = true;
      r.drive = p.drive + f * (q.drive - p.drive);
      r.hold_low = p.hold_low + f * (q.hold_low - p.hold_low);
      r.hold_high = p.hold_high + f * (q.hold_high - p.hold_high);
    }
    last_ = k;
    final_ = next_ = k + 1;
  }
  return final_;
}

}  // namespace spinfin::flight
