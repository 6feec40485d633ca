#pragma once
// Roll-resonance metrics of a trajectory. Definitions (the single reference, also written out in
// docs/resonance-metrics.md; studies and the optimizer use these and nothing else):
//
//  omega_n      natural pitch frequency of the non-spinning body, sqrt(-Cm_alpha,cg q S d / I_t),
//               Cm_alpha,cg = Cm_alpha,ref - (x_cg / d) CN_alpha (small-angle slopes at the
//               current Mach), I_t = mean transverse moment of inertia (I_yy + I_zz) / 2 in body
//               axes. 0 when statically unstable (Cm_alpha,cg >= 0).
//  p_crit       critical (resonant) spin of a spinning body with a body-fixed trim asymmetry,
//               omega_n / sqrt(1 - I_x / I_t) (linear tricyclic theory: the trim amplification
//               1 / |1 - (p / omega_n)^2 (1 - I_x / I_t) + i b p / omega_n| peaks there; Vaughn,
//               SC-M-67-2933, 1968). 0 when undefined (omega_n = 0 or I_x >= I_t).
//  in resonance |p| / p_crit within `band` of 1: | |p| / p_crit - 1 | < band (sign of spin
//               irrelevant: a body-fixed asymmetry resonates at +p_crit and -p_crit alike).
//               u = (|p| / p_crit - 1) / band is the position in the band (-1..1).
//  time_in_resonance_s   total time in resonance; each sample stands for half of each adjacent
//               sampling interval.
//  resonance cycles      over one unbroken in-resonance stretch, the number of pitch cycles
//               integral(omega_n / 2 pi) dt (reported; not the lock-in criterion).
//  lock_in_margin        min over the samples of a score: outside the band min(|u|, 1 / band)
//               (how close p / p_crit came to 1, >= 1); inside it w m + (1 - w) with the weight
//               w = (1 - u^2)^2 and the hold margin m = (|A - c| - h) / (|A - c| + h) in [-1, 1]
//               of the roll equation at p_crit (roll_balance.hpp): A = d p_crit / dt - drive is
//               the roll acceleration the orientation-dependent moments would have to supply to
//               keep the spin on p_crit, [c - h, c + h] the range they can supply. > 0: the drive
//               carries the spin through; < 0: near p_crit the orientation-dependent moments can
//               hold it there. lock_in = lock_in_margin < 0.
//  recovered    entered resonance, the last sample is out of it, alpha stayed below
//               alpha_divergence_limit, and alpha decayed: the largest alpha after the last
//               in-resonance sample within the final pitch period (2 pi / omega_n at the end) is
//               at most recovery_alpha_fraction x peak_alpha.
//  peak_alpha   largest total angle of attack sampled.
//  alpha_divergence      peak_alpha >= alpha_divergence_limit, or (alpha_growth_factor > 0 and
//               peak_alpha > alpha_growth_factor * reference alpha, the larger of the initial
//               total alpha and ResonanceOptions::reference_alpha, e.g. the trim angle); fly()
//               also sets it when the alpha-limit event stopped the flight.
//  max_fin_normal_force_N  largest single-fin normal force q S |CN_fin| sampled.
//  final_spin   body roll rate p at the last sample (rad/s; Hz = p / 2 pi).
//
// When each outcome was decided (the sample after which no later sample can change it):
//  lock_in true          the first sample whose score is < 0 (the capture).
//  lock_in false         the first sample after the last in-resonance sample (the spin left the
//                        band for good); the last sample when never in resonance or still in it.
//  alpha_divergence true the first sample past the limit or the growth criterion.
//  alpha_divergence false, recovered true, recovered false when alpha stayed below the limit
//                        the last sample (the whole flight says it).
//  recovered false when alpha passed the limit   the first sample at or past the limit.
// Peak values (peak_alpha, lock_in_margin, max_fin_normal_force) are decided at their own sample.
#include <cstddef>
#include <vector>


namespace spinfin::flight {

// The roll equation at p_crit for one sample (computed by roll_balance_at_critical_spin,
// roll_balance.hpp): the orientation-averaged roll acceleration and the range of its
// orientation-dependent rest, along the spin (positive increases |p|).
struct RollBalance {
  bool evaluated = false;
  double drive = 0.0;      // rad/s^2
  double hold_low = 0.0;   // rad/s^2, the smallest orientation-dependent part (<= 0)
  double hold_high = 0.0;  // rad/s^2, the largest (>= 0)
};

struct ResonanceOptions {
  double band = 0.1;
  double alpha_divergence_limit = 0.5235987755982988;  // 30 deg, rad
  double alpha_growth_factor = 0.0;                    // 0 = growth test off
  double reference_alpha = 0.0;  // for the growth test, e.g. the nonrolling trim angle, rad
  double recovery_alpha_fraction = 0.5;  // recovered: late alpha at most this x peak alpha
};

// What the metrics read from each trajectory sample.
struct ResonanceSample {
  double time_s = 0.0;
  double spin = 0.0;           // p, rad/s
  double omega_n = 0.0;        // rad/s
  double critical_spin = 0.0;  // rad/s
  double alpha_total = 0.0;    // rad
  double fin_normal_force_N = 0.0;
  RollBalance roll_balance;    // evaluated in the band (fly() does), else not
};

// The sample at which an outcome was decided (above), and its time.
struct Decision {
  std::size_t sample = 0;
  double time_s = 0.0;
};

struct ResonanceSummary {
  double peak_alpha = 0.0;  // rad
  double peak_alpha_time_s = 0.0;
  std::size_t peak_alpha_sample = 0;
  double time_in_resonance_s = 0.0;
  double longest_resonance_cycles = 0.0;
  bool lock_in = false;
  double lock_in_margin = 0.0;         // see above; finite
  double lock_in_margin_time_s = 0.0;  // the sample where the score is smallest
  std::size_t lock_in_margin_sample = 0;
  bool recovered = false;
  bool alpha_divergence = false;
  Decision lock_in_decided, alpha_divergence_decided, recovered_decided;
  double max_fin_normal_force_N = 0.0;
  double max_fin_normal_force_time_s = 0.0;
  std::size_t max_fin_normal_force_sample = 0;
  double final_spin_rad_s = 0.0;
  double final_spin_hz = 0.0;
};

double natural_pitch_frequency(double cm_alpha_cg, double dynamic_pressure, double area,
                               double length, double transverse_inertia);
double critical_spin(double omega_n, double axial_inertia, double transverse_inertia);
bool in_resonance(double spin, double critical, double band);

// The hold margin m of the roll equation at p_crit (above): `required` = d p_crit / dt along
// the spin, rad/s^2. 1 when nothing depends on the orientation (no hold).
double hold_margin(const RollBalance& balance, double required);

ResonanceSummary resonance_summary(const std::vector<ResonanceSample>& samples,
                                   const ResonanceOptions& options, double reference_alpha);

}  // namespace spinfin::flight
