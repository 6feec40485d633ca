#include "engine/gas/taylor_maccoll.hpp"

#include <algorithm>
#include <array>
#include <boost/math/tools/minima.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/core/number_text.hpp"
#include "engine/core/root.hpp"
#include "engine/gas/isentropic.hpp"
#include "engine/gas/normal_shock.hpp"

namespace spinfin::gas {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 2>;  // {V_r, V_theta} / Vmax

constexpr double kOdeTolerance = 1e-10;
// Steps of one inward integration: 10-130 for every attached cone (M 1.05-60, gamma 1.1-5/3).
// The conical ODE is singular at a shock so weak that the flow behind it is sonic (beta within
// ~1e-15 rad of the Mach angle): there the stepper would shrink its step forever, so the
// integration gives up and the solution is reported not_converged.
constexpr int kMaxOdeSteps = 10000;
constexpr int kMaxBracketSteps = 200;  // widening or narrowing the shock-angle bracket
struct IntegrationFailed : std::runtime_error {  // a std::exception, should one ever escape
  IntegrationFailed() : std::runtime_error("Taylor-Maccoll: the conical integration did not reach the cone") {}
};

// Taylor-Maccoll equation as a first-order system (Anderson, Modern Compressible Flow,
// eq. 10.15, speeds over Vmax), written in s = ln(theta): steps in s are relative steps in
// theta, so the integration approaches the axis without ever stepping across it.
struct TaylorMaccollRhs {
  double k;  // (gamma - 1) / 2
  void operator()(const State& v, State& dv, double s) const {
    const double theta = std::exp(s);
    const double vr = v[0], vt = v[1];
    const double a2 = k * (1.0 - vr * vr - vt * vt);  // (a / Vmax)^2
    dv[0] = theta * vt;
    dv[1] = theta * (vt * vt * vr - a2 * (2.0 * vr + vt / std::tan(theta))) / (a2 - vt * vt);
  }
};

struct ShockState {
  State velocity;             // just behind the shock, over Vmax
  double stagnation_ratio;    // p02/p01
};

ShockState behind_shock(double mach, double beta, const PerfectGas& gas) {
  const double v_inf = speed_ratio_from_mach(mach, gas);
  const double mn = mach * std::sin(beta);
  const ShockJump jump = mn > 1.0 ? normal_shock(mn, gas) : ShockJump{};
  return {{v_inf * std::cos(beta), -v_inf * std::sin(beta) / jump.density_ratio},
          jump.stagnation_pressure_ratio};
}

struct Surface {
  double theta;
  double speed;  // V_s / Vmax
};

// Integrates inward from the shock until V_theta = 0; returns the cone ray. The zero is
// located on the dense-output interpolant with TOMS 748.
template <class Observer>
Surface integrate_to_surface(const State& start, double beta, const PerfectGas& gas,
                             Observer&& observe) {
  auto stepper = odeint::make_dense_output(kOdeTolerance, kOdeTolerance,
                                           odeint::runge_kutta_dopri5<State>());
  const TaylorMaccollRhs rhs{0.5 * (gas.gamma - 1.0)};
  stepper.initialize(start, std::log(beta), -0.02);
  State x{};
  for (int step = 0;; ++step) {
    if (step == kMaxOdeSteps) throw IntegrationFailed{};
    const auto [s_old, s_new] = stepper.do_step(rhs);
    observe(stepper, std::exp(s_old), std::exp(s_new));
    if (stepper.current_state()[1] >= 0.0) {
      auto vt = [&](double s) {
        stepper.calc_state(s, x);
        return x[1];
      };
      const Root root = bracketed_root(vt, s_new, s_old, 48, 60);
      if (!root.converged) throw IntegrationFailed{};
      const double s = root.x;
      stepper.calc_state(s, x);
      return {std::exp(s), x[0]};
    }
    if (s_new < std::log(1e-9)) return {0.0, stepper.current_state()[0]};  // no cone: Mach wave
  }
}

Surface surface_for_shock(double mach, double beta, const PerfectGas& gas) {
  return integrate_to_surface(behind_shock(mach, beta, gas).velocity, beta, gas,
                              [](auto&, double, double) {});
}

double cone_angle_for_shock(double mach, double beta, const PerfectGas& gas) {
  return surface_for_shock(mach, beta, gas).theta;
}

ConeFlow surface_state(double mach, double beta, const Surface& s, double p0_ratio,
                       const PerfectGas& gas) {
  ConeFlow flow;
  flow.half_angle = s.theta;
  flow.shock_angle = beta;
  flow.stagnation_pressure_ratio = p0_ratio;
  flow.surface_mach = mach_from_speed_ratio(s.speed, gas);
  flow.surface_speed_ratio = s.speed / speed_ratio_from_mach(mach, gas);
  // Total enthalpy is constant; entropy (p0) is constant behind a conical shock.
  flow.surface_pressure_ratio = p0_ratio * stagnation_pressure_ratio(mach, gas) /
                                stagnation_pressure_ratio(flow.surface_mach, gas);
  flow.surface_density_ratio = p0_ratio * stagnation_density_ratio(mach, gas) /
                               stagnation_density_ratio(flow.surface_mach, gas);
  flow.surface_temperature_ratio = stagnation_temperature_ratio(mach, gas) /
                                   stagnation_temperature_ratio(flow.surface_mach, gas);
  flow.surface_cp = 2.0 / (gas.gamma * mach * mach) * (flow.surface_pressure_ratio - 1.0);
  flow.status = flow.surface_mach < 1.0 ? Status::subsonic_surface : Status::ok;
  return flow;
}

// Mach numbers whose Mach angle leaves room below the shock-angle ceiling (kMinMach).
void require_cone_mach(double mach) {
  require_supersonic(mach, "Taylor-Maccoll");
  if (!(mach >= kMinMach)) {
    throw std::invalid_argument("Taylor-Maccoll: Mach 1 + " + short_number(mach - 1.0) +
                                " is closer to 1 than the solver resolves (it needs Mach >= 1 + 1e-8)");
  }
}

void require_inputs(double mach, double half_angle, const PerfectGas& gas) {
  require_valid(gas);
  require_cone_mach(mach);
  if (!std::isfinite(half_angle) || half_angle < 0.0 || half_angle >= 0.5 * std::numbers::pi)
    throw std::invalid_argument("Taylor-Maccoll: half-angle " + std::to_string(half_angle) +
                                " rad is outside [0, pi/2)");
}

struct ConeMaximum {
  double shock_angle;
  double half_angle;
};

ConeMaximum find_cone_maximum(double mach, double lo, double hi, const PerfectGas& gas) {
  // An integration fails only for a shock within ~1e-15 rad of the Mach angle, whose cone is a
  // Mach wave (angle 0) to double precision; the maximum lies far from there.
  auto negative = [&](double beta) {
    try {
      return -cone_angle_for_shock(mach, beta, gas);
    } catch (const IntegrationFailed&) {
      return 0.0;
    }
  };
  std::uintmax_t iterations = 200;  // golden-section steps alone would take ~60 for 40 bits
  const auto [beta, value] = boost::math::tools::brent_find_minima(negative, lo, hi, 40, iterations);
  return {beta, -value};
}

// Upper limit of the shock-angle search: past it the post-shock flow carries almost no radial
// speed and the conical solution degenerates.
constexpr double kShockAngleCeiling = 0.5 * std::numbers::pi - 1e-4;

// The answer when the integration or the shock-angle search gave up: the inputs, no surface
// values (NaN: nothing that could pass for a solution), not_converged.
ConeFlow not_converged(double half_angle, double shock_angle) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  ConeFlow flow{half_angle, shock_angle, kNone, kNone, kNone, kNone, kNone, kNone, kNone, Status::not_converged};
  return flow;
}

// The direct problem inside the solver's domain (taylor_maccoll() handles the limits).
ConeFlow solve_direct(double mach, double half_angle, double mu, const PerfectGas& gas) {
  // First guess from the hypersonic small-angle relation of Rasmussen (Hypersonic Flow, 1994,
  // eq. 5.37): (sin beta / sin theta)^2 = (g + 1)/2 + 1/(M sin theta)^2.
  const double st = std::sin(half_angle);
  const double guess_sin = st * std::sqrt(0.5 * (gas.gamma + 1.0) + 1.0 / (mach * mach * st * st));
  double hi = guess_sin < 1.0 ? std::asin(guess_sin) : kShockAngleCeiling;
  hi = std::clamp(hi, mu + 1e-9, kShockAngleCeiling);

  // Bracket around the guess by scaling (beta - mu): shrink while f >= 0 (towards the Mach
  // angle, where f = -half_angle < 0 is known), grow while f < 0. If the cone angle starts to
  // fall while growing we are past the maximum: locate it and decide detachment.
  auto f = [&](double beta) { return cone_angle_for_shock(mach, beta, gas) - half_angle; };
  auto scaled = [&](double beta, double factor) {
    return std::min(mu + factor * (beta - mu), kShockAngleCeiling);
  };
  double lo = 0.0, f_lo = 0.0;
  double f_hi = f(hi);
  if (f_hi >= 0.0) {
    lo = scaled(hi, 0.98);
    f_lo = f(lo);
    // (beta - mu) shrinks by 0.8 a step: below 1e-15 rad (f = -half_angle) in < 160 steps.
    for (int step = 0; f_lo >= 0.0; ++step) {
      if (step == kMaxBracketSteps) return not_converged(half_angle, std::numeric_limits<double>::quiet_NaN());
      hi = lo;
      f_hi = f_lo;
      lo = scaled(lo, 0.8);
      f_lo = lo - mu < 1e-15 ? -half_angle : f(lo);
    }
  } else {
    lo = hi;
    f_lo = f_hi;
    hi = scaled(lo, 1.02);
    f_hi = f(hi);
    double factor = 1.02;
    // The factor grows by 1.5 a step: at the ceiling within ~20 steps.
    for (int step = 0; f_hi < 0.0; ++step) {
      if (step == kMaxBracketSteps) return not_converged(half_angle, std::numeric_limits<double>::quiet_NaN());
      if (f_hi < f_lo || hi == kShockAngleCeiling) {
        const ConeMaximum peak = find_cone_maximum(mach, std::max(mu + 1e-9, lo - 0.5 * (hi - lo)), hi, gas);
        if (peak.half_angle < half_angle) {
          ConeFlow detached;
          detached.half_angle = half_angle;
          detached.shock_angle = 0.5 * std::numbers::pi;
          detached.status = Status::detached;
          return detached;
        }
        if (peak.shock_angle < lo) {  // the peak lies below lo: rebracket from the Mach angle
          lo = mu;
          f_lo = -half_angle;
        }
        hi = peak.shock_angle;
        f_hi = peak.half_angle - half_angle;
        break;
      }
      factor *= 1.5;
      lo = hi;
      f_lo = f_hi;
      hi = scaled(lo, factor);
      f_hi = f(hi);
    }
  }
  const Root root = bracketed_root(f, lo, hi, f_lo, f_hi, 40, 60);
  if (!root.converged) return not_converged(half_angle, root.x);
  const double beta = root.x;
  const ShockState shock = behind_shock(mach, beta, gas);
  const Surface s = surface_for_shock(mach, beta, gas);
  ConeFlow flow = surface_state(mach, beta, s, shock.stagnation_ratio, gas);
  flow.half_angle = half_angle;  // report the requested angle; s.theta matches it to ~1e-13
  return flow;
}


}  // namespace

ConeFlow cone_from_shock_angle(double mach, double shock_angle, const PerfectGas& gas) {
  require_valid(gas);
  require_cone_mach(mach);
  const double mu = std::asin(1.0 / mach);
  if (!(shock_angle > mu && shock_angle < 0.5 * std::numbers::pi))
    throw std::invalid_argument("Taylor-Maccoll: shock angle " + std::to_string(shock_angle) +
                                " rad is outside (Mach angle, pi/2)");
  const ShockState shock = behind_shock(mach, shock_angle, gas);
  try {
    const Surface s = integrate_to_surface(shock.velocity, shock_angle, gas, [](auto&, double, double) {});
    return surface_state(mach, shock_angle, s, shock.stagnation_ratio, gas);
  } catch (const IntegrationFailed&) {
    return not_converged(std::numeric_limits<double>::quiet_NaN(), shock_angle);
  }
}

ConeFlow slender_cone(double mach, double half_angle, const PerfectGas& gas) {
  ConeFlow f;
  f.half_angle = half_angle;
  f.shock_angle = std::asin(1.0 / mach);
  const double b = std::sqrt(mach * mach - 1.0);
  const double cp = half_angle > 0.0 ? half_angle * half_angle * (2.0 * std::log(2.0 / (b * half_angle)) - 1.0) : 0.0;
  f.surface_cp = cp;
  f.surface_pressure_ratio = 1.0 + 0.5 * gas.gamma * mach * mach * cp;
  f.stagnation_pressure_ratio = 1.0;  // isentropic to this order
  f.surface_mach = mach_from_pressure_ratio(f.surface_pressure_ratio / stagnation_pressure_ratio(mach, gas), gas);
  f.surface_density_ratio = std::pow(f.surface_pressure_ratio, 1.0 / gas.gamma);
  f.surface_temperature_ratio = stagnation_temperature_ratio(mach, gas) / stagnation_temperature_ratio(f.surface_mach, gas);
  f.surface_speed_ratio = f.surface_mach / mach * std::sqrt(f.surface_temperature_ratio);
  return f;
}

double max_cone_half_angle(double mach, const PerfectGas& gas) {
  require_valid(gas);
  require_cone_mach(mach);
  const double mu = std::asin(1.0 / mach);
  return find_cone_maximum(mach, mu + 1e-9, kShockAngleCeiling, gas).half_angle;
}

ConeFlow taylor_maccoll(double mach, double half_angle, const PerfectGas& gas) {
  require_inputs(mach, half_angle, gas);
  const double mu = std::asin(1.0 / mach);
  if (half_angle == 0.0) {
    ConeFlow flow;
    flow.shock_angle = mu;
    flow.surface_mach = mach;
    return flow;
  }
  // Slender enough that the shock is a Mach wave to double precision (and the integration near
  // it singular), thick enough relative to sqrt(M^2 - 1) for linear theory to hold.
  if (half_angle < kSlenderConeLimit && half_angle < 0.1 * std::sqrt(mach * mach - 1.0))
    return slender_cone(mach, half_angle, gas);
  try {
    return solve_direct(mach, half_angle, mu, gas);
  } catch (const IntegrationFailed&) {
    return not_converged(half_angle, std::numeric_limits<double>::quiet_NaN());
  }
}


std::vector<ConeRay> cone_rays(double mach, double half_angle, int count, const PerfectGas& gas) {
  if (count < 2) throw std::invalid_argument("cone_rays: count must be >= 2");
  const ConeFlow flow = taylor_maccoll(mach, half_angle, gas);
  if (flow.status == Status::detached) return {};
  const ShockState shock = behind_shock(mach, flow.shock_angle, gas);
  const double v_inf = speed_ratio_from_mach(mach, gas);
  const double p0_inf_over_p = stagnation_pressure_ratio(mach, gas);
  const double rho0_inf_over_rho = stagnation_density_ratio(mach, gas);

  std::vector<double> thetas(count);
  for (int i = 0; i < count; ++i)
    thetas[i] = half_angle + (flow.shock_angle - half_angle) * i / (count - 1);
  std::vector<ConeRay> rays(count);
  std::vector<bool> filled(count, false);
  State x{};
  auto fill = [&](auto& stepper, double t_old, double t_new) {
    for (int i = 0; i < count; ++i) {
      if (filled[i] || thetas[i] > t_old || thetas[i] < t_new) continue;
      stepper.calc_state(std::log(thetas[i]), x);
      const double speed = std::hypot(x[0], x[1]);
      ConeRay& ray = rays[i];
      ray.theta = thetas[i];
      ray.radial_velocity = x[0] / v_inf;
      ray.polar_velocity = x[1] / v_inf;
      ray.mach = mach_from_speed_ratio(speed, gas);
      ray.pressure_ratio = shock.stagnation_ratio * p0_inf_over_p / stagnation_pressure_ratio(ray.mach, gas);
      ray.density_ratio = shock.stagnation_ratio * rho0_inf_over_rho / stagnation_density_ratio(ray.mach, gas);
      filled[i] = true;
    }
  };
  integrate_to_surface(shock.velocity, flow.shock_angle, gas, fill);
  // The surface ray itself (the integration may stop a hair before reaching it).
  rays.front() = {half_angle, flow.surface_speed_ratio, 0.0, flow.surface_mach,
                  flow.surface_pressure_ratio, flow.surface_density_ratio};
  return rays;
}

}  // namespace spinfin::gas
