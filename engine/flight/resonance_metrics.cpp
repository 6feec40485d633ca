#include "engine/flight/resonance_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace spinfin::flight {

double natural_pitch_frequency(double cm_alpha_cg, double dynamic_pressure, double area,
                               double length, double transverse_inertia) {
  const double w2 = -cm_alpha_cg * dynamic_pressure * area * length / transverse_inertia;
  return w2 > 0.0 ? std::sqrt(w2) : 0.0;
}

double critical_spin(double omega_n, double axial_inertia, double transverse_inertia) {
  const double f = 1.0 - axial_inertia / transverse_inertia;
  return (omega_n > 0.0 && f > 0.0) ? omega_n / std::sqrt(f) : 0.0;
}

bool in_resonance(double spin, double critical, double band) {
  return critical > 0.0 && std::abs(std::abs(spin) / critical - 1.0) < band;
}

double hold_margin(const RollBalance& b, double required) {
  const double centre = 0.5 * (b.hold_high + b.hold_low);
  const double half_range = 0.5 * (b.hold_high - b.hold_low);
  if (!b.evaluated || !(half_range > 0.0)) return 1.0;
  const double need = std::abs(required - b.drive - centre);
  return (need - half_range) / (need + half_range);
}

namespace {

// d p_crit / dt at sample k: central difference, one-sided at the ends and next to samples
// without a critical spin.
double critical_spin_rate(const std::vector<ResonanceSample>& s, std::size_t k) {
  const auto usable = [&](std::size_t j) { return j < s.size() && s[j].critical_spin > 0.0; };
  const std::size_t lo = k > 0 && usable(k - 1) ? k - 1 : k;
  const std::size_t hi = usable(k + 1) ? k + 1 : k;
  const double dt = s[hi].time_s - s[lo].time_s;
  return dt > 0.0 ? (s[hi].critical_spin - s[lo].critical_spin) / dt : 0.0;
}

// The lock-in score of sample k (docs/resonance-metrics.md, lock_in_margin); +inf without p_crit.
double lock_in_score(const std::vector<ResonanceSample>& s, std::size_t k, double band) {
  const ResonanceSample& x = s[k];
  if (!(x.critical_spin > 0.0)) return std::numeric_limits<double>::infinity();
  const double u = (std::abs(x.spin) / x.critical_spin - 1.0) / band;
  if (std::abs(u) >= 1.0) return std::min(std::abs(u), 1.0 / band);
  const double w = (1.0 - u * u) * (1.0 - u * u);
  return w * hold_margin(x.roll_balance, critical_spin_rate(s, k)) + (1.0 - w);
}

// recovered: in resonance at some sample, not at the last, alpha never past the divergence limit,
// and alpha decayed after the resonance.
bool recovered(const std::vector<ResonanceSample>& s, const ResonanceOptions& o, double peak_alpha) {
  if (peak_alpha >= o.alpha_divergence_limit) return false;  // a tumble is no recovery, whatever follows
  std::size_t last_in = s.size();
  for (std::size_t k = 0; k < s.size(); ++k)
    if (in_resonance(s[k].spin, s[k].critical_spin, o.band)) last_in = k;
  if (last_in >= s.size() - 1) return false;  // never entered, or still in resonance at the end
  const ResonanceSample& end = s.back();
  const double period = end.omega_n > 0.0 ? 2.0 * std::numbers::pi / end.omega_n : 0.0;
  const double from = std::max(s[last_in].time_s, end.time_s - period);
  double late = 0.0;
  for (std::size_t k = last_in + 1; k < s.size(); ++k)
    if (s[k].time_s >= from) late = std::max(late, s[k].alpha_total);
  return late <= o.recovery_alpha_fraction * peak_alpha;
}

}  // namespace

ResonanceSummary resonance_summary(const std::vector<ResonanceSample>& s,
                                   const ResonanceOptions& o, double reference_alpha) {
  ResonanceSummary r;
  r.lock_in_margin = 1.0 / o.band;  // no sample with a critical spin: as far as the score goes
  if (s.empty()) return r;
  const std::size_t none = s.size();
  std::size_t capture = none, last_in = none, past_limit = none, diverged = none;
  const bool growth = o.alpha_growth_factor > 0.0;
  double stretch = 0.0;  // pitch cycles in the current unbroken in-resonance stretch
  for (std::size_t k = 0; k < s.size(); ++k) {
    const ResonanceSample& x = s[k];
    if (x.alpha_total > r.peak_alpha) {
      r.peak_alpha = x.alpha_total;
      r.peak_alpha_time_s = x.time_s;
      r.peak_alpha_sample = k;
    }
    if (past_limit == none && x.alpha_total >= o.alpha_divergence_limit) past_limit = k;
    if (diverged == none && (x.alpha_total >= o.alpha_divergence_limit ||
                             (growth && x.alpha_total > o.alpha_growth_factor * reference_alpha)))
      diverged = k;
    if (x.fin_normal_force_N > r.max_fin_normal_force_N) {
      r.max_fin_normal_force_N = x.fin_normal_force_N;
      r.max_fin_normal_force_time_s = x.time_s;
      r.max_fin_normal_force_sample = k;
    }
    const double score = lock_in_score(s, k, o.band);
    if (score < r.lock_in_margin) {
      r.lock_in_margin = score;
      r.lock_in_margin_time_s = x.time_s;
      r.lock_in_margin_sample = k;
    }
    if (capture == none && score < 0.0) capture = k;
    const bool in = in_resonance(x.spin, x.critical_spin, o.band);
    if (in) last_in = k;
    // Half of each adjacent interval belongs to this sample.
    const double before = k > 0 ? 0.5 * (x.time_s - s[k - 1].time_s) : 0.0;
    const double after = k + 1 < s.size() ? 0.5 * (s[k + 1].time_s - x.time_s) : 0.0;
    if (in) {
      r.time_in_resonance_s += before + after;
      stretch += x.omega_n / (2.0 * std::numbers::pi) * (before + after);
      r.longest_resonance_cycles = std::max(r.longest_resonance_cycles, stretch);
    } else {
      stretch = 0.0;
    }
  }
  r.lock_in = r.lock_in_margin < 0.0;
  r.recovered = recovered(s, o, r.peak_alpha);
  r.alpha_divergence = diverged != none;
  const std::size_t end = s.size() - 1;
  const auto at = [&](std::size_t k) { return Decision{k, s[k].time_s}; };
  // A pass is decided when the spin leaves the band for good: the sample after the last one in it.
  r.lock_in_decided = at(r.lock_in ? capture : (last_in < end ? last_in + 1 : end));
  r.alpha_divergence_decided = at(r.alpha_divergence ? diverged : end);
  r.recovered_decided = at(!r.recovered && past_limit != none ? past_limit : end);
  r.final_spin_rad_s = s.back().spin;
  r.final_spin_hz = s.back().spin / (2.0 * std::numbers::pi);
  return r;
}

}  // namespace spinfin::flight
