#include "engine/flight/fly.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>
#include <string>

#include <boost/numeric/odeint.hpp>
// GCC 12 warns that copying Odeint's Cash-Karp and Fehlberg steppers reads their scratch arrays
// before they are set (they are written before every use): a false positive in Boost's code.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "engine/core/number_text.hpp"
#include "engine/core/root.hpp"
#include "engine/core/units.hpp"
#include "engine/flight/resonance_metrics.hpp"
#include "engine/flight/roll_balance.hpp"

namespace spinfin::flight {

namespace odeint = boost::numeric::odeint;

TrajectoryRow make_row(const FlightDynamics& dyn, const State& x, double t) {
  const FlightConfig& cfg = dyn.config();
  const Snapshot s = dyn.snapshot(x);
  TrajectoryRow row;
  const Eigen::Map<const Eigen::Vector3d> r(&x[state_index::position]);
  const Eigen::Map<const Eigen::Vector3d> v(&x[state_index::velocity]);
  row.time_s = t;
  row.altitude_m = s.altitude_m;
  row.downrange_m = downrange(cfg.earth, cfg.initial.launch, r, t);
  row.speed_m_s = s.condition.speed_m_s;
  row.flight_path_angle = flight_path_angle(cfg.earth, r, v);
  row.mach = s.condition.mach;
  row.dynamic_pressure_Pa = s.condition.dynamic_pressure_Pa;
  row.alpha_total = s.condition.alpha_total;
  row.roll_orientation = s.condition.roll_orientation;
  row.body_rates = s.condition.body_rates;
  row.position = r;
  row.velocity = v;
  row.attitude = {s.attitude.w(), s.attitude.x(), s.attitude.y(), s.attitude.z()};
  row.cant = x[state_index::cant];
  row.spin_command = commanded_spin(cfg.control, t);
  row.cant_command = cfg.control.enabled ? cant_command(cfg.control, t, row.body_rates.x())
                                         : row.cant;
  row.fin_roll_coefficient = s.coefficients.fin_roll;
  row.fin_normal_force_N =
      s.condition.dynamic_pressure_Pa * cfg.reference.area_m2 * s.coefficients.max_fin_normal;
  row.status = s.coefficients.status;
  row.reynolds_per_m = s.condition.reynolds_per_m;
  row.roll_damping = s.coefficients.roll_damping;
  row.pitch_damping = s.coefficients.pitch_damping;
  row.entropy_swallowed_fraction = dyn.aero().entropy_swallowed_fraction(row.mach);

  const double it = dyn.transverse_inertia();
  if (s.condition.dynamic_pressure_Pa > 0.0) {
    const StaticStability st = dyn.aero().stability(s.condition.mach, 0.0);
    const double cma_cg =
        st.pitching_slope - cfg.mass.cg_offset.x() / cfg.reference.length_m * st.normal_slope;
    row.omega_n = natural_pitch_frequency(cma_cg, s.condition.dynamic_pressure_Pa,
                                          cfg.reference.area_m2, cfg.reference.length_m, it);
  }
  row.critical_spin = critical_spin(row.omega_n, dyn.inertia()(0, 0), it);
  const double p = std::abs(row.body_rates.x());
  row.spin_over_omega_n = row.omega_n > 0.0 ? p / row.omega_n : 0.0;
  row.spin_over_critical = row.critical_spin > 0.0 ? p / row.critical_spin : 0.0;
  return row;
}

namespace {

struct EventValues {
  double floor, ceiling, alpha;
};

class Counted {
 public:
  Counted(const FlightDynamics& d, long& n) : d_(d), n_(n) {}
  void operator()(const State& x, State& dxdt, double t) const {
    ++n_;
    d_.rhs(x, dxdt, t);
  }

 private:
  const FlightDynamics& d_;
  long& n_;
};

// Kinematics only (no atmosphere or aerodynamics): called after every step and in root finding.
EventValues events(const FlightDynamics& d, const State& x) {
  const FlightConfig& c = d.config();
  const Eigen::Map<const Eigen::Vector3d> r(&x[state_index::position]);
  const Eigen::Map<const Eigen::Vector3d> v(&x[state_index::velocity]);
  const Eigen::Quaterniond q(x[state_index::attitude], x[state_index::attitude + 1],
                             x[state_index::attitude + 2], x[state_index::attitude + 3]);
  const Eigen::Vector3d v_body = q.normalized().conjugate() * air_velocity(c.earth, r, v);
  double alpha = 0.0, phi = 0.0;
  incidence(v_body, alpha, phi);
  const double h = altitude(c.earth, r);
  return {h - c.stop.altitude_floor_m, c.stop.altitude_ceiling_m - h, c.stop.alpha_limit - alpha};
}

// Pick the component of EventValues by index.
double component(const EventValues& e, int i) { return i == 0 ? e.floor : i == 1 ? e.ceiling : e.alpha; }

// The most severe aerodynamic status of the rows (the earliest met on a tie).
Status rows_status(const std::vector<TrajectoryRow>& rows) {
  Status worst = Status::ok;
  for (const TrajectoryRow& r : rows) worst = worse_status(worst, r.status);
  return worst;
}

std::string fixed(double x, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

// What made a flight's status non-ok and when, so that a flight flagged for a few rows is not
// read as failed: "leeward_expansion_limit in 237 of 9287 rows (t = 18.98-20.22 s);
// termination: ground_impact", one clause per non-ok row status (in order of first
// appearance), then the termination and any exception text. Physical outcomes (divergence,
// lock-in) are not validity and have their own fields.
std::string flight_message(const FlightResult& out, const std::string& error) {
  struct Span {
    Status status;
    std::size_t rows = 0;
    double first = 0.0, last = 0.0;
  };
  std::vector<Span> spans;
  for (const TrajectoryRow& r : out.rows) {
    if (r.status == Status::ok) continue;
    auto it = std::find_if(spans.begin(), spans.end(), [&](const Span& s) { return s.status == r.status; });
    if (it == spans.end()) it = spans.insert(spans.end(), Span{r.status, 0, r.time_s, r.time_s});
    ++it->rows;
    it->last = r.time_s;
  }
  std::string msg;
  auto add = [&msg](const std::string& clause) { msg += (msg.empty() ? "" : "; ") + clause; };
  for (const Span& s : spans)
    add(std::string(status_name(s.status)) + " in " + std::to_string(s.rows) + " of " +
        std::to_string(out.rows.size()) + " rows (t = " + fixed(s.first, 2) + "-" + fixed(s.last, 2) + " s)");
  add(std::string("termination: ") + termination_name(out.termination) + (error.empty() ? "" : ": " + error));
  return msg;
}


// Thrown inside fly() when the state or a row stops being finite.
struct NonFinite {};

bool finite_state(const State& x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

// Every number a trajectory row reports (the CSV columns) is finite.
bool finite_row(const TrajectoryRow& r) {
  const double values[] = {r.time_s, r.altitude_m, r.downrange_m, r.speed_m_s, r.flight_path_angle, r.mach,
                           r.dynamic_pressure_Pa, r.alpha_total, r.roll_orientation, r.body_rates.x(),
                           r.body_rates.y(), r.body_rates.z(), r.omega_n, r.critical_spin, r.spin_over_omega_n,
                           r.spin_over_critical, r.cant, r.cant_command, r.spin_command, r.fin_roll_coefficient,
                           r.fin_normal_force_N};
  return std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); });
}

}  // namespace

std::uint64_t step_budget(const IntegratorOptions& io, double max_time_s) {
  if (io.max_steps > 0) return io.max_steps;
  return static_cast<std::uint64_t>(std::min(1e6 + 100.0 * max_time_s / io.max_step_s, 1e15));
}

namespace {

// A controlled Runge-Kutta stepper (Cash-Karp, Fehlberg) with the interface of Odeint's dense
// output steppers (initialize, do_step, calc_state, current_state, current_time). Between the
// ends of the last step the state is the Hermite interpolant of the states and derivatives at
// the ends of the last two steps (quintic, error O(h^6) inside the step; the first step, with
// no step before it, cubic, O(h^4)): a cubic over the last step alone would be the accuracy
// limit of the rows at a high-order stepper's long steps. The end's derivative is the next
// step's first stage, so the interpolant costs no right-hand side.
template <class Controlled>
class HermiteDenseOutput {
 public:
  explicit HermiteDenseOutput(Controlled stepper) : stepper_(std::move(stepper)) {}

  void initialize(const State& x0, double t0, double dt0) {
    x1_ = x0;
    t1_ = t0;
    dt_ = dt0;
    have_derivative_ = false;
    have_previous_ = false;
  }
  template <class System>
  std::pair<double, double> do_step(System system) {
    if (!have_derivative_) system(x1_, f1_, t1_);
    have_previous_ = have_derivative_;
    have_derivative_ = true;
    xp_ = x0_, fp_ = f0_, tp_ = t0_;
    x0_ = x1_, f0_ = f1_, t0_ = t1_;
    double t = t0_;
    State x = x0_;
    constexpr int kMaxRejected = 500;  // as Odeint's own controlled steppers
    int rejected = 0;
    while (stepper_.try_step(system, x, f0_, t, dt_) == odeint::fail)
      if (++rejected == kMaxRejected)
        throw odeint::step_adjustment_error("Max number of iterations exceeded (500). A new step size was not found.");
    x1_ = x;
    t1_ = t;
    system(x1_, f1_, t1_);
    build_interpolant();
    return {t0_, t1_};
  }
  // The Newton form on the nodes t0, t0, t1, t1 (then tp, tp): x(t) = c0 + (t - t0) (c1 +
  // (t - t0) (c2 + (t - t1) (c3 + (t - t1) (c4 + (t - tp) c5)))).
  void calc_state(double t, State& x) const {
    const double a = t - t0_, b = t - t1_, e = t - tp_;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& c = coefficients_[i];
      x[i] = c[0] + a * (c[1] + a * (c[2] + b * (c[3] + b * (c[4] + e * c[5]))));
    }
  }
  const State& current_state() const { return x1_; }
  double current_time() const { return t1_; }

 private:
  // Divided differences on the confluent nodes (t0, t0, t1, t1, tp, tp), ordered so that the
  // cubic on the last step alone is the first four terms; without a previous step c4 = c5 = 0.
  void build_interpolant() {
    const double h = t1_ - t0_;
    const double ih = h > 0.0 ? 1.0 / h : 0.0;  // reciprocals once per step, not per component
    const bool two_steps = have_previous_ && t0_ > tp_ && h > 0.0;
    const double ig = two_steps ? 1.0 / (t0_ - tp_) : 0.0, igh = two_steps ? 1.0 / (t1_ - tp_) : 0.0;
    for (std::size_t i = 0; i < x1_.size(); ++i) {
      auto& c = coefficients_[i];
      const double s01 = h > 0.0 ? (x1_[i] - x0_[i]) * ih : f0_[i];  // x[t0, t1]
      const double d001 = (s01 - f0_[i]) * ih;                         // x[t0, t0, t1]
      const double d011 = (f1_[i] - s01) * ih;                         // x[t0, t1, t1]
      const double d0011 = (d011 - d001) * ih;                         // x[t0, t0, t1, t1]
      c = {x0_[i], f0_[i], d001, d0011, 0.0, 0.0};
      if (!two_steps) continue;
      // x[tp, t0], x[tp, tp, t0], x[tp, t0, t0], then up to x[tp, tp, t0, t0, t1, t1].
      const double sp0 = (x0_[i] - xp_[i]) * ig;
      const double dpp0 = (sp0 - fp_[i]) * ig;
      const double dp00 = (f0_[i] - sp0) * ig;
      const double dpp00 = (dp00 - dpp0) * ig;
      const double dp001 = (d001 - dp00) * igh;     // x[tp, t0, t0, t1]
      const double dpp001 = (dp001 - dpp00) * igh;  // x[tp, tp, t0, t0, t1]
      // Newton form on (t0, t0, t1, t1, tp, tp): c4 = x[tp, t0, t0, t1, t1], c5 the sixth.
      c[4] = (d0011 - dp001) * igh;
      c[5] = (c[4] - dpp001) * igh;
    }
  }

  Controlled stepper_;
  State xp_{}, fp_{}, x0_{}, f0_{}, x1_{}, f1_{};
  double tp_ = 0.0, t0_ = 0.0, t1_ = 0.0, dt_ = 0.0;
  bool have_derivative_ = false, have_previous_ = false;
  std::array<std::array<double, 6>, kStateSize> coefficients_{};
};

// The integration of one flight with `stepper` (rows, events, budgets); sets out.rows, steps,
// termination and message. `settle` is called after each step whose rows are finite.
template <class Stepper, class Settle>
void integrate(Stepper stepper, const FlightDynamics& dyn, const FlightProgress& progress, FlightResult& out,
               Settle&& settle) {
  const FlightConfig& cfg = dyn.config();
  const IntegratorOptions& io = cfg.integrator;
  State x = dyn.initial_state();
  Counted system(dyn, out.rhs_evaluations);
  const double t_end = cfg.stop.max_time_s;
  double t_stop = t_end;
  Termination why = Termination::time_limit;
  std::int64_t next_sample = 0;
  State xs{};

  auto sample_until = [&](double t_hi, bool include_hi) {
    for (;;) {
      const double ts = static_cast<double>(next_sample) * io.output_interval_s;
      if (ts > t_hi || (!include_hi && ts >= t_hi)) break;
      stepper.calc_state(ts, xs);
      out.rows.push_back(make_row(dyn, xs, ts));
      ++next_sample;
    }
  };

  if (io.output_interval_s > 0.0 && t_end > 0.0)
    out.rows.reserve(static_cast<std::size_t>(std::min(t_end / io.output_interval_s, 1e7)) + 2);
  const std::uint64_t max_steps = step_budget(io, t_end);
  const auto wall_start = std::chrono::steady_clock::now();
  // Stops the flight where it is (the rows so far are kept, plus one at the current time).
  auto stop_early = [&](Termination reason, const std::string& text) {
    why = reason;
    out.message = text + " at t = " + fixed(stepper.current_time(), 3) + " s of " + fixed(t_end, 3) + " s";
    if (reason != Termination::non_finite_state && out.rows.back().time_s < stepper.current_time())
      out.rows.push_back(make_row(dyn, stepper.current_state(), stepper.current_time()));
  };
  try {
    EventValues g_old = events(dyn, x);
    out.rows.push_back(make_row(dyn, x, 0.0));
    if (!finite_row(out.rows.back())) throw NonFinite{};
    next_sample = 1;
    stepper.initialize(x, 0.0, std::min(io.initial_step_s, io.max_step_s));
    bool done = t_end <= 0.0;
    while (!done) {
      if (static_cast<std::uint64_t>(out.steps) >= max_steps) {
        stop_early(Termination::step_budget, "the step budget of " + std::to_string(max_steps) +
                                                 " steps (integrator.max_steps) ran out");
        break;
      }
      if (out.steps % 256 == 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count() > io.max_wall_time_s) {
        stop_early(Termination::wall_time_budget, "the wall-time budget of " + short_number(io.max_wall_time_s) +
                                                      " s (integrator.max_wall_time_s) ran out");
        break;
      }
      const auto [t0, t1] = stepper.do_step(system);
      ++out.steps;
      if (!finite_state(stepper.current_state())) throw NonFinite{};
      if (progress) progress(t1);
      const EventValues g_new = events(dyn, stepper.current_state());
      // Earliest sign change among the events inside [t0, t1].
      double t_event = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i) {
        if (component(g_old, i) > 0.0 && component(g_new, i) <= 0.0) {
          auto f = [&](double t) {
            State xe{};
            stepper.calc_state(t, xe);
            return component(events(dyn, xe), i);
          };
          // The step's end is the event time should the search fail (the state there is finite).
          const Root root = bracketed_root(f, t0, t1, component(g_old, i), component(g_new, i), 48, 60);
          const double te = std::isnan(root.x) ? t1 : root.x;
          if (te < t_event) {
            t_event = te;
            why = i == 0 ? (cfg.stop.altitude_floor_m > 0.0 ? Termination::altitude_floor
                                                            : Termination::ground_impact)
                  : i == 1 ? Termination::altitude_ceiling
                           : Termination::alpha_limit;
          }
        }
      }
      if (t_event <= t_end && t_event <= t1) {
        t_stop = t_event;
        done = true;
      } else if (t1 >= t_end) {
        t_stop = t_end;
        why = Termination::time_limit;
        done = true;
      }
      sample_until(done ? t_stop : t1, !done);
      if (done) {
        stepper.calc_state(t_stop, xs);
        if (out.rows.empty() || out.rows.back().time_s < t_stop)
          out.rows.push_back(make_row(dyn, xs, t_stop));
      }
      if (!finite_row(out.rows.back())) throw NonFinite{};
      settle();
      g_old = g_new;
    }
  } catch (const NonFinite&) {
    // The rows so far are finite; the one that was not is dropped.
    while (!out.rows.empty() && !finite_row(out.rows.back())) out.rows.pop_back();
    why = Termination::non_finite_state;
    out.message = "the state became non-finite (an input beyond double range or a diverging model) after t = " +
                  fixed(out.rows.empty() ? 0.0 : out.rows.back().time_s, 3) + " s";
  } catch (const odeint::step_adjustment_error& e) {
    why = Termination::integrator_failure;
    out.message = e.what();
  } catch (const std::exception& e) {
    why = Termination::model_error;
    out.message = e.what();
  }
  out.termination = why;
}

}  // namespace

FlightResult fly(const FlightConfig& cfg, const AeroModel& aero, const Atmosphere& atmosphere,
                 const FlightProgress& progress, const RowSink& sink) {
  FlightResult out;
  const FlightDynamics dyn(cfg, aero, atmosphere);
  const IntegratorOptions& io = cfg.integrator;
  // The roll equation at p_crit for the lock-in margin (roll_balance.hpp), filled as the rows'
  // resonance stretches end; the rows it has settled go to the sink.
  RollBalanceFiller balance(dyn, cfg.resonance.band);
  std::string balance_error;
  std::size_t sent = 0;
  const auto settle = [&](bool complete) {
    std::size_t final_rows = complete ? out.rows.size() : sent;  // after a balance error: all at the end
    if (balance_error.empty()) {
      try {
        final_rows = balance.fill(out.rows, complete);
      } catch (const std::exception& e) {
        balance_error = std::string("roll balance at the critical spin: ") + e.what();
      }
    }
    if (final_rows <= sent) return;
    const std::span<const TrajectoryRow> settled(out.rows.data() + sent, final_rows - sent);
    sent = final_rows;  // before the call: rows are handed over once even if the sink throws
    if (sink) sink(settled);
  };
  const auto after_step = [&] { settle(false); };
  switch (io.method) {
    case IntegratorMethod::dopri5:
      integrate(odeint::make_dense_output(io.abs_tol, io.rel_tol, io.max_step_s, odeint::runge_kutta_dopri5<State>()),
                dyn, progress, out, after_step);
      break;
    case IntegratorMethod::cash_karp54:
      integrate(HermiteDenseOutput(odeint::make_controlled(io.abs_tol, io.rel_tol, io.max_step_s,
                                                           odeint::runge_kutta_cash_karp54<State>())),
                dyn, progress, out, after_step);
      break;
    case IntegratorMethod::fehlberg78:
      integrate(HermiteDenseOutput(odeint::make_controlled(io.abs_tol, io.rel_tol, io.max_step_s,
                                                           odeint::runge_kutta_fehlberg78<State>())),
                dyn, progress, out, after_step);
      break;
    case IntegratorMethod::bulirsch_stoer:
      integrate(odeint::bulirsch_stoer_dense_out<State>(io.abs_tol, io.rel_tol, 1.0, 1.0, io.max_step_s), dyn,
                progress, out, after_step);
      break;
  }
  settle(true);
  out.final_time_s = out.rows.empty() ? 0.0 : out.rows.back().time_s;

  std::vector<ResonanceSample> samples;
  samples.reserve(out.rows.size());
  for (const TrajectoryRow& r : out.rows)
    samples.push_back({r.time_s, r.body_rates.x(), r.omega_n, r.critical_spin, r.alpha_total,
                       r.fin_normal_force_N, r.roll_balance});
  out.summary = resonance_summary(samples, cfg.resonance,
                                  std::max(cfg.resonance.reference_alpha, cfg.initial.alpha_total));

  // Reaching the alpha limit is an outcome (the flight diverged), not a failure.
  if (out.termination == Termination::alpha_limit) out.summary.alpha_divergence = true;

  out.status = rows_status(out.rows);
  const Termination why = out.termination;
  if (why == Termination::integrator_failure || why == Termination::step_budget ||
      why == Termination::wall_time_budget || why == Termination::non_finite_state)
    out.status = Status::not_converged;
  if (why == Termination::model_error) out.status = Status::error;
  if (!balance_error.empty()) {
    out.status = Status::error;
    out.message += (out.message.empty() ? "" : "; ") + balance_error;
  }
  out.validity = outcome_validity(out.rows, out.summary, out.status, !balance_error.empty());
  if (out.status != Status::ok) out.message = flight_message(out, out.message);
  return out;
}

}  // namespace spinfin::flight
