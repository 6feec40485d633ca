// The roll equation at the critical spin (roll_balance.hpp) against its closed form for a body
// whose only roll-orientation-dependent moment is the lateral CG offset: the mean roll
// acceleration is the cant roll plus roll damping at p_crit over Ix, and the orientation-
// dependent part spans +-y0 |F_t| / Ix with |F_t| = q S CN_alpha sin(alpha) (the CG-offset roll
// moment of Price's steady-state trim theory, AIAA 67-1324: L = -(r_cg x F)_x = -y0 F_z);
// with the roll control on, the cant is the one commanded at p_crit. Also: turning the state
// about the body axis keeps the incidence and the inertial angular velocity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/core/units.hpp"
#include "engine/flight/composite_aero.hpp"
#include "engine/flight/fly.hpp"
#include "engine/flight/roll_balance.hpp"
#include "flight_test_support.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::flight {
namespace {

constexpr double kRho = 0.1, kSpeed = 1500.0, kD = 0.5, kIx = 1.0, kIt = 10.0;
const double kArea = kPi * 0.25 * kD * kD;
const double kQ = 0.5 * kRho * kSpeed * kSpeed;
const ConstantAtmosphere kAir({kRho, 20000.0, 300.0});
constexpr double kCnAlpha = 2.0, kClDelta = 0.02, kClp = -0.01, kY0 = 0.002;

FlightConfig offset_body(double alpha, double spin, double cant) {
  FlightConfig c = test::quiet_flight(kSpeed, 1.0);
  c.mass.mass_kg = 100.0;
  c.mass.axial_inertia = kIx;
  c.mass.transverse_inertia_y = c.mass.transverse_inertia_z = kIt;
  c.mass.cg_offset = {0.0, kY0, 0.0};
  c.reference = {kArea, kD};
  c.initial.alpha_total = alpha;
  c.initial.roll_orientation = 0.4;
  c.initial.body_rates = {spin, 0.0, 0.0};
  c.initial.cant = cant;
  return c;
}

LinearAeroParameters offset_aero() {
  LinearAeroParameters a;
  a.normal_slope = kCnAlpha;
  a.pitching_slope = -0.2;
  a.damping = {-5.0, kClp};
  a.roll_per_cant = kClDelta;
  return a;
}

TEST(FlightRollBalance, CgOffsetHoldAndCantDriveMatchTheRollEquation) {
  const double alpha = deg_to_rad(4.0), cant = deg_to_rad(1.0), pc = 30.0;
  const FlightConfig c = offset_body(alpha, 25.0, cant);  // actual spin 25, evaluated at 30 rad/s
  const LinearAero aero(offset_aero());
  const FlightDynamics dyn(c, aero, kAir);
  const RollBalance b = roll_balance_at_critical_spin(dyn, dyn.initial_state(), 0.0, pc);
  ASSERT_TRUE(b.evaluated);
  const double drive = kQ * kArea * kD * (kClDelta * cant + kClp * pc * kD / (2.0 * kSpeed)) / kIx;
  const double hold = kY0 * kQ * kArea * kCnAlpha * std::sin(alpha) / kIx;
  EXPECT_VALIDATED(b.drive, drive, 1e-9 * std::abs(drive), "roll drive at p_crit, rad/s^2",
                   "q S d (Cl_delta delta + Cl_p p_crit d / 2V) / Ix");
  // 36 orientations 10 deg apart: the sampled extreme of a cosine is within 1 - cos(5 deg).
  EXPECT_VALIDATED(b.hold_high, hold, 4e-3 * hold, "CG-offset hold (max), rad/s^2",
                   "Price AIAA 67-1324 trim theory: y0 q S CN_alpha sin(alpha) / Ix");
  EXPECT_VALIDATED(-b.hold_low, hold, 4e-3 * hold, "CG-offset hold (min), rad/s^2",
                   "Price AIAA 67-1324 trim theory: y0 q S CN_alpha sin(alpha) / Ix");
  // Without the offset nothing depends on the orientation.
  FlightConfig centred = c;
  centred.mass.cg_offset.setZero();
  const FlightDynamics dyn0(centred, aero, kAir);
  const RollBalance b0 = roll_balance_at_critical_spin(dyn0, dyn0.initial_state(), 0.0, pc);
  EXPECT_NEAR(b0.hold_high - b0.hold_low, 0.0, 1e-9 * hold);
  EXPECT_NEAR(b0.drive, drive, 1e-9 * std::abs(drive));
  // Spinning the other way the balance is told along the spin: the same numbers with the cant
  // reversed (a cant that spins the body negative drives |p| up).
  FlightConfig reversed = offset_body(alpha, -25.0, -cant);
  const FlightDynamics dyn_r(reversed, aero, kAir);
  const RollBalance br = roll_balance_at_critical_spin(dyn_r, dyn_r.initial_state(), 0.0, pc);
  EXPECT_NEAR(br.drive, drive, 1e-9 * std::abs(drive));
  EXPECT_NEAR(br.hold_high, b.hold_high, 1e-2 * hold);
}

TEST(FlightRollBalance, ControlledCantIsTheCommandAtTheCriticalSpin) {
  // Command 3 Hz, gain K: at p = p_crit the cant would be K (p_cmd - p_crit), whatever it is now.
  FlightConfig c = offset_body(deg_to_rad(2.0), 18.0, deg_to_rad(3.0));
  c.control.enabled = true;
  c.control.schedule = {{0.0, 2.0 * kPi * 3.0}};
  c.control.gain_s = 0.02;
  c.control.cant_limit = deg_to_rad(10.0);
  const double pc = 2.0 * kPi * 3.3;
  const LinearAero aero(offset_aero());
  const FlightDynamics dyn(c, aero, kAir);
  const RollBalance b = roll_balance_at_critical_spin(dyn, dyn.initial_state(), 0.0, pc);
  const double cant = 0.02 * (2.0 * kPi * 3.0 - pc);
  const double drive = kQ * kArea * kD * (kClDelta * cant + kClp * pc * kD / (2.0 * kSpeed)) / kIx;
  EXPECT_NEAR(b.drive, drive, 1e-9 * std::abs(drive));
  EXPECT_LT(b.drive, 0.0);  // the controller pulls a spin above its command back down
}

TEST(FlightRollBalance, TurningAboutTheBodyAxisKeepsIncidenceAndInertialRates) {
  FlightConfig c = offset_body(deg_to_rad(5.0), 25.0, 0.0);
  c.initial.body_rates = {25.0, 0.3, -0.7};
  const LinearAero aero(offset_aero());
  const FlightDynamics dyn(c, aero, kAir);
  const State x = dyn.initial_state();
  const State y = rolled_about_body_axis(x, 0.9);
  const Snapshot sx = dyn.snapshot(x), sy = dyn.snapshot(y);
  EXPECT_NEAR(sy.condition.alpha_total, sx.condition.alpha_total, 1e-12);
  // The body reference ray turns with the axes: its roll orientation from the windward ray grows
  // by the angle.
  EXPECT_NEAR(std::remainder(sy.condition.roll_orientation - sx.condition.roll_orientation - 0.9, 2 * kPi), 0.0, 1e-12);
  const Eigen::Vector3d wx(&x[state_index::rates]), wy(&y[state_index::rates]);
  EXPECT_NEAR(((sy.attitude * wy) - (sx.attitude * wx)).norm(), 0.0, 1e-12);
  EXPECT_EQ(y[state_index::rates], x[state_index::rates]);  // p unchanged
}

// turned_condition wraps phi + angle into (-pi, pi] by one exact subtraction where it can; the
// second method is std::remainder, bit for bit, over phi in (-pi, pi] (its ends included) and
// turns of one revolution, and through the remainder fallback for turns beyond it.
TEST(FlightRollBalance, TurnedRollOrientationIsTheRemainderBitForBit) {
  FlightCondition c;
  c.alpha_total = 0.2;
  int compared = 0;
  for (int i = 0; i <= 400; ++i) {
    c.roll_orientation = i == 0 ? std::nextafter(-kPi, 0.0) : i == 400 ? kPi : -kPi + 2.0 * kPi * i / 400.0;
    for (int j = -40; j <= 140; ++j) {
      const double angle = 2.0 * kPi * j / 100.0;  // -0.4 ... 1.4 revolutions
      EXPECT_EQ(turned_condition(c, angle).roll_orientation, std::remainder(c.roll_orientation + angle, 2.0 * kPi))
          << c.roll_orientation << " " << angle;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 401 * 181);
  c.alpha_total = 0.0;  // no cross-flow: the orientation stays 0 whatever the turn
  c.roll_orientation = 0.0;
  EXPECT_EQ(turned_condition(c, 1.0).roll_orientation, 0.0);
}

// The roll balance's rule written out as the batch (add_roll_balance) it was before the rows
// were filled as they arrive: in each unbroken in-band stretch, evaluated at its first row, at rows interval_s
// after the last evaluated one and at its last row; linear in time between.
void batch_roll_balance(const FlightDynamics& d, double band, std::vector<TrajectoryRow>& rows, double interval_s) {
  const auto in_band = [&](std::size_t k) { return in_resonance(rows[k].body_rates.x(), rows[k].critical_spin, band); };
  const auto evaluate = [&](std::size_t k) {
    rows[k].roll_balance = roll_balance_at_critical_spin(d, row_state(rows[k]), rows[k].time_s, rows[k].critical_spin);
  };
  for (std::size_t a = 0; a < rows.size();) {
    if (!in_band(a)) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 < rows.size() && in_band(b + 1)) ++b;
    std::size_t last = a;
    evaluate(a);
    for (std::size_t k = a + 1; k <= b; ++k) {
      if (rows[k].time_s - rows[last].time_s < interval_s && k != b) continue;
      evaluate(k);
      for (std::size_t j = last + 1; j < k; ++j) {
        const double f = (rows[j].time_s - rows[last].time_s) / (rows[k].time_s - rows[last].time_s);
        RollBalance& r = rows[j].roll_balance;
        r = {true, rows[last].roll_balance.drive + f * (rows[k].roll_balance.drive - rows[last].roll_balance.drive),
             rows[last].roll_balance.hold_low + f * (rows[k].roll_balance.hold_low - rows[last].roll_balance.hold_low),
             rows[last].roll_balance.hold_high + f * (rows[k].roll_balance.hold_high - rows[last].roll_balance.hold_high)};
      }
      last = k;
    }
    a = b + 1;
  }
}

// RollBalanceFiller fed rows one at a time, in chunks or all at once gives the batch rule's
// numbers bit for bit, and never calls a row final that a later row changes; the band pattern
// has stretches at the start and the end, of one row, shorter than the 40 ms interval and long.
TEST(FlightRollBalance, FilledAsRowsArriveIsTheBatchRule) {
  FlightConfig c = offset_body(deg_to_rad(6.0), 25.0, deg_to_rad(1.5));
  c.stop.max_time_s = 2.0;
  c.integrator.output_interval_s = 0.005;
  const LinearAero aero(offset_aero());
  const FlightDynamics d(c, aero, kAir);
  const FlightResult flown = fly(c, aero, kAir);
  std::vector<TrajectoryRow> rows = flown.rows;
  ASSERT_GT(rows.size(), 390u);
  // In band (critical spin = |p|) or not (2 |p|), stretch by stretch: {length, in band}.
  const std::vector<std::pair<std::size_t, bool>> pattern = {{3, true}, {4, false}, {1, true}, {2, false}, {5, true},
                                                            {1, false}, {30, true}, {9, false}, {1000, true}};
  std::size_t k = 0;
  for (const auto& [length, band] : pattern)
    for (std::size_t i = 0; i < length && k < rows.size(); ++i, ++k) {
      rows[k].critical_spin = (band ? 1.0 : 2.0) * std::abs(rows[k].body_rates.x());
      rows[k].roll_balance = {};
    }
  std::vector<TrajectoryRow> reference = rows;
  batch_roll_balance(d, 0.1, reference, kRollBalanceInterval_s);
  const auto same = [](const RollBalance& a, const RollBalance& b) {
    return a.evaluated == b.evaluated && a.drive == b.drive && a.hold_low == b.hold_low && a.hold_high == b.hold_high;
  };
  for (const std::size_t chunk : {std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{50}, rows.size()}) {
    RollBalanceFiller filler(d, 0.1);
    std::vector<TrajectoryRow> arriving;
    std::size_t settled = 0, settled_in_last_stretch = 0;
    for (std::size_t i = 0; i < rows.size(); i += chunk) {
      arriving.insert(arriving.end(), rows.begin() + static_cast<std::ptrdiff_t>(i),
                      rows.begin() + static_cast<std::ptrdiff_t>(std::min(rows.size(), i + chunk)));
      const std::size_t now = filler.fill(arriving, false);
      EXPECT_GE(now, settled);
      settled = now;
      for (std::size_t j = 0; j < settled; ++j)
        ASSERT_TRUE(same(arriving[j].roll_balance, reference[j].roll_balance)) << "chunk " << chunk << " row " << j;
      if (i + chunk < rows.size()) settled_in_last_stretch = std::max(settled_in_last_stretch, settled);
    }
    EXPECT_EQ(filler.fill(arriving, true), rows.size());
    for (std::size_t j = 0; j < rows.size(); ++j)
      ASSERT_TRUE(same(arriving[j].roll_balance, reference[j].roll_balance)) << "chunk " << chunk << " row " << j;
    // The last stretch (from row 55 to the end) is handed over while it goes on.
    if (chunk < rows.size()) {
      EXPECT_GT(settled_in_last_stretch, 100u) << chunk;
    }
  }
  std::size_t evaluated = 0;
  for (const TrajectoryRow& r : reference) evaluated += r.roll_balance.evaluated ? 1 : 0;
  EXPECT_EQ(evaluated, rows.size() - 16);  // every in-band row, none of the 16 outside
}

// The roll balance's shortcut (FlightDynamics::rolled_angular_acceleration: the snapshot's air
// data kept, only phi and the rates turned) against the second method, the full state turned
// (rolled_about_body_axis) and its own snapshot: same rate equation to rounding, with every
// orientation-dependent term present (CG offset in y and z, trim asymmetry, products of inertia,
// transverse rates, damping). A shortcut that turned phi the wrong way, forgot the rates or the
// alpha = 0 case would be off by the hold (percent of the acceleration).
TEST(FlightRollBalance, TurningTheSnapshotIsTurningTheState) {
  FlightConfig c = offset_body(deg_to_rad(6.0), 25.0, deg_to_rad(1.5));
  c.initial.body_rates = {25.0, 0.8, -1.1};
  c.mass.cg_offset = {0.01, kY0, -0.003};
  c.mass.transverse_inertia_z = 12.0;  // unequal transverse moments and a tilt: products of inertia
  c.mass.tilt_pitch = 0.01;
  c.mass.tilt_yaw = -0.02;
  LinearAeroParameters p = offset_aero();
  p.trim = {deg_to_rad(1.0), deg_to_rad(40.0)};
  const LinearAero aero(p);
  for (const double alpha : {0.0, deg_to_rad(6.0)}) {
    FlightConfig ca = c;
    ca.initial.alpha_total = alpha;
    const FlightDynamics d(ca, aero, kAir);
    const State x = d.initial_state();
    const Snapshot s = d.snapshot(x);
    double spread = 0.0;
    const Eigen::Vector3d at0 = d.angular_acceleration(x);
    const std::vector<double> angles = {0.0, 0.3, 1.7, 3.1, 4.4, 6.0};
    std::vector<RollTurn> turns;
    for (const double a : angles) turns.push_back(roll_turn(a));
    std::vector<Eigen::Vector3d> sweep(angles.size());
    d.rolled_angular_accelerations(s, turns, sweep);  // the roll balance's one-sweep path
    for (std::size_t k = 0; k < angles.size(); ++k) {
      const double angle = angles[k];
      const Eigen::Vector3d full = d.angular_acceleration(rolled_about_body_axis(x, angle));
      const Eigen::Vector3d fast = d.rolled_angular_acceleration(s, angle);
      EXPECT_NEAR((fast - full).norm(), 0.0, 1e-12 * full.norm()) << alpha << " " << angle;
      EXPECT_NEAR((sweep[k] - full).norm(), 0.0, 1e-12 * full.norm()) << alpha << " " << angle;
      spread = std::max(spread, std::abs(full.x() - at0.x()));
    }
    EXPECT_GT(spread, 1e-3 * std::abs(at0.x())) << alpha;  // the roll term does depend on the turn
  }
}

}  // namespace
}  // namespace spinfin::flight
