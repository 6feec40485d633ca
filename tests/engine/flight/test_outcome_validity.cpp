// When each outcome of a flight was decided (resonance_summary's decisions) and the validity of
// the flight up to then (outcome_validity), on synthetic histories whose decision times follow
// from their construction (docs/resonance-metrics.md, "Validity per outcome").
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "engine/core/units.hpp"
#include "engine/flight/outcome_validity.hpp"
#include "engine/flight/resonance_metrics.hpp"
#include "engine/flight/trajectory.hpp"

namespace spinfin::flight {
namespace {

// As test_resonance_metrics.cpp: sampled every 1 ms over [0, t_end], omega_n 20 rad/s, the same
// roll balance (drive, hold range +-hold) at every in-band sample.
std::vector<ResonanceSample> history(double t_end, const std::function<double(double)>& spin,
                                     const std::function<double(double)>& critical,
                                     const std::function<double(double)>& alpha, double drive = 0.0,
                                     double hold = 0.0) {
  std::vector<ResonanceSample> s;
  for (int k = 0; 1e-3 * k <= t_end + 1e-12; ++k) {
    const double t = 1e-3 * k;
    ResonanceSample x{t, spin(t), 20.0, critical(t), alpha(t), 100.0 * t, {}};
    if (in_resonance(x.spin, x.critical_spin, 0.1)) x.roll_balance = {true, drive, -hold, hold};
    s.push_back(x);
  }
  return s;
}

const auto kFalling = [](double t) { return 60.0 - 5.0 * t; };  // p_crit, rad/s
const auto kFlat = [](double) { return 0.02; };

TEST(FlightOutcomeDecision, CaptureIsTheFirstNegativeScore) {
  // The spin ratio |p| / p_crit rises 0.8 -> 1 over the first second and is held on p_crit after;
  // the balance (drive +5, p_crit falling 5 rad/s^2, hold +-20) has m = -1/3 (test_resonance_
  // metrics.cpp). The score w m + (1 - w), w = (1 - u^2)^2, is negative once w > 3/4:
  // |u| < sqrt(1 - sqrt(3)/2) = 0.366025, ratio > 0.9633975, t > 0.8169873 s. The capture is the
  // first 1 ms sample past it (the margin's minimum comes later, at the band centre).
  const auto ratio = [](double t) { return t < 1.0 ? 0.8 + 0.2 * t : 1.0; };
  const auto s = history(3.0, [&](double t) { return ratio(t) * kFalling(t); }, kFalling, kFlat, 5.0, 20.0);
  const ResonanceSummary r = resonance_summary(s, {}, 0.02);
  ASSERT_TRUE(r.lock_in);
  EXPECT_NEAR(r.lock_in_decided.time_s, 0.817, 1e-9);
  EXPECT_EQ(r.lock_in_decided.sample, 817u);
  EXPECT_GE(r.lock_in_margin_time_s, 1.0);  // the smallest score: held at the centre, later
}

TEST(FlightOutcomeDecision, PassIsDecidedWhenTheSpinLeavesTheBandForGood) {
  // p = p_crit (0.5 + t / 10): in the band for 4 < t < 6 only (|ratio - 1| < 0.1), nothing holds
  // it: no lock-in, decided at the first sample out of the band after its last visit, t = 6.000.
  const double pc = 25.0;
  const auto ramp = [&](double t) { return pc * (0.5 + t / 10.0); };
  const ResonanceSummary r = resonance_summary(history(10.0, ramp, [&](double) { return pc; }, kFlat), {}, 0.02);
  ASSERT_FALSE(r.lock_in);
  EXPECT_NEAR(r.lock_in_decided.time_s, 6.0, 1e-9);
  // Two visits (0.5 < t < ... as TwoSeparateVisits): the last exit decides, not the first.
  const auto twice = [&](double t) { return pc * (t < 2.0 ? 1.0 : t < 4.0 ? 2.0 : t < 5.0 ? 1.0 : 2.0); };
  EXPECT_NEAR(resonance_summary(history(8.0, twice, [&](double) { return pc; }, kFlat), {}, 0.02).lock_in_decided.time_s,
              5.0, 1e-9);
  // Never in the band, or in it at the end: the whole flight says it (the last sample).
  const auto far = [&](double) { return 0.5 * pc; };
  EXPECT_NEAR(resonance_summary(history(8.0, far, [&](double) { return pc; }, kFlat), {}, 0.02).lock_in_decided.time_s,
              8.0, 1e-9);
  const auto late = [&](double t) { return t < 7.0 ? 0.5 * pc : pc; };
  EXPECT_NEAR(resonance_summary(history(8.0, late, [&](double) { return pc; }, kFlat), {}, 0.02).lock_in_decided.time_s,
              8.0, 1e-9);
}

TEST(FlightOutcomeDecision, DivergenceAndRecoveryDecisions) {
  // alpha = 2 t + 0.0005 deg (no crossing falls on a sample): past the 30 deg limit from
  // t = 14.99975 s (the first sample 15.000 s), past the growth criterion (3 x 1 deg) from
  // t = 1.49975 s (the first sample 1.500 s).
  const auto alpha = [](double t) { return deg_to_rad(2.0 * t + 0.0005); };
  const auto slow = [](double) { return 1.0; };
  const auto pc = [](double) { return 10.0; };
  ResonanceOptions o;
  ResonanceSummary r = resonance_summary(history(20.0, slow, pc, alpha), o, deg_to_rad(1.0));
  ASSERT_TRUE(r.alpha_divergence);
  EXPECT_NEAR(r.alpha_divergence_decided.time_s, 15.0, 1e-9);
  EXPECT_NEAR(r.recovered_decided.time_s, 15.0, 1e-9);  // a tumble is no recovery, whatever follows
  EXPECT_NEAR(r.peak_alpha_time_s, 20.0, 1e-9);
  o.alpha_growth_factor = 3.0;
  r = resonance_summary(history(20.0, slow, pc, alpha), o, deg_to_rad(1.0));
  EXPECT_NEAR(r.alpha_divergence_decided.time_s, 1.5, 1e-9);
  // Below the limit: neither diverged nor recovered, both decided by the whole flight.
  r = resonance_summary(history(10.0, slow, pc, alpha), ResonanceOptions{}, deg_to_rad(1.0));
  EXPECT_FALSE(r.alpha_divergence);
  EXPECT_NEAR(r.alpha_divergence_decided.time_s, 10.0, 1e-9);
  EXPECT_NEAR(r.recovered_decided.time_s, 10.0, 1e-9);
  // The peak fin force (100 t N in history()) at the end, the largest alpha at its own time.
  EXPECT_NEAR(r.max_fin_normal_force_time_s, 10.0, 1e-9);
  const auto hump = [](double t) { return deg_to_rad(t < 3.0 ? t : 6.0 - t); };
  EXPECT_NEAR(resonance_summary(history(5.0, slow, pc, hump), {}, 0.0).peak_alpha_time_s, 3.0, 1e-9);
}

// Rows 0..n-1 all ok but for `flags` (row index -> status).
std::vector<TrajectoryRow> rows(std::size_t n, const std::vector<std::pair<std::size_t, Status>>& flags) {
  std::vector<TrajectoryRow> r(n);
  for (std::size_t k = 0; k < n; ++k) r[k].time_s = 0.1 * static_cast<double>(k);
  for (const auto& [k, s] : flags) r[k].status = s;
  return r;
}

ResonanceSummary decided_at(std::size_t lock_in, std::size_t divergence, std::size_t recovered, std::size_t peak) {
  ResonanceSummary s;
  s.lock_in_decided.sample = lock_in;
  s.alpha_divergence_decided.sample = divergence;
  s.recovered_decided.sample = recovered;
  s.peak_alpha_sample = peak;
  s.lock_in_margin_sample = peak;
  s.max_fin_normal_force_sample = peak;
  return s;
}

TEST(FlightOutcomeValidity, AFlagBeforeTheDecisionMarksItAFlagAfterDoesNot) {
  // 10 rows, leeward_expansion_limit at row 6 only: the flight is flagged; a lock-in decided at
  // row 3 was decided in valid flow, one decided at row 6 (the flag's own row) or 8 was not.
  const auto r = rows(10, {{6, Status::leeward_expansion_limit}});
  const OutcomeValidity v = outcome_validity(r, decided_at(3, 6, 8, 5), Status::leeward_expansion_limit);
  EXPECT_EQ(v.lock_in, Status::ok);
  EXPECT_EQ(v.alpha_divergence, Status::leeward_expansion_limit);
  EXPECT_EQ(v.recovered, Status::leeward_expansion_limit);  // the flag is over by row 8: it still counts
  EXPECT_EQ(v.peak_alpha, Status::ok);
  EXPECT_EQ(v.lock_in_margin, Status::ok);
  EXPECT_EQ(v.max_fin_normal_force, Status::ok);
}

TEST(FlightOutcomeValidity, TheMostSevereFlagUntilTheDecisionTheEarliestOnATie) {
  // vacuum_limit (severity 1) at 1, outside_table (4) at 2, subsonic_surface (3) at 4, detached and
  // planform_limit (both 2) at 7 and 8: up to 1 vacuum_limit, up to 3 outside_table; from 7 on,
  // with no worse flag, the tie between detached and planform_limit goes to the earlier.
  const auto r = rows(12, {{1, Status::vacuum_limit}, {2, Status::outside_table}, {4, Status::subsonic_surface}});
  EXPECT_EQ(status_up_to(r, 0, Status::outside_table), Status::ok);
  EXPECT_EQ(status_up_to(r, 1, Status::outside_table), Status::vacuum_limit);
  EXPECT_EQ(status_up_to(r, 3, Status::outside_table), Status::outside_table);
  const auto tie = rows(12, {{7, Status::detached}, {8, Status::planform_limit}});
  EXPECT_EQ(status_up_to(tie, 9, Status::detached), Status::detached);
}

TEST(FlightOutcomeValidity, DecidedAtTheEndTakesTheFlightStatus) {
  // Every row ok, but the flight did not converge (a budget ran out) or a model threw at the end:
  // an outcome decided by the whole flight is not trusted, one decided before is.
  const auto r = rows(10, {});
  const OutcomeValidity v = outcome_validity(r, decided_at(2, 9, 9, 9), Status::not_converged);
  EXPECT_EQ(v.lock_in, Status::ok);
  EXPECT_EQ(v.alpha_divergence, Status::not_converged);
  EXPECT_EQ(v.recovered, Status::not_converged);
  EXPECT_EQ(v.peak_alpha, Status::not_converged);
  // The roll balance behind the lock-in score failed: lock-in and its margin are errors, the
  // incidence outcomes do not depend on it.
  const OutcomeValidity e = outcome_validity(r, decided_at(2, 4, 4, 4), Status::error, true);
  EXPECT_EQ(e.lock_in, Status::error);
  EXPECT_EQ(e.lock_in_margin, Status::error);
  EXPECT_EQ(e.alpha_divergence, Status::ok);
}

}  // namespace
}  // namespace spinfin::flight
