#include "engine/gas/yawed_cone.hpp"

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <numbers>

#include "engine/gas/taylor_maccoll.hpp"

// Derivation (body axes, spherical r, theta, phi; conical: no r-dependence; velocities over
// V_inf, density over rho_inf, so p_inf = 1 / (gamma M^2) and q_inf = 1/2). Steady Euler:
//   continuity   2 rho u + (1/sin th) d(rho v sin th)/dth + (1/sin th) d(rho w)/dphi = 0
//   r momentum   v u_th + (w/sin th) u_phi - v^2 - w^2 = 0
//   th momentum  v v_th + (w/sin th) v_phi + u v - w^2 cot th = -p_th / rho
//   phi momentum v w_th + (w/sin th) w_phi + u w + v w cot th = -p_phi / (rho sin th)
//   entropy      v s_th + (w/sin th) s_phi = 0,  p = C exp(s/cv) rho^gamma
// Order 0 (Taylor-Maccoll, isentropic): u0' = v0 and, from th momentum and continuity with
// rho0' = rho0 p0' / (gamma p0),
//   [rho0 v0, 1; rho0, rho0 v0/(gamma p0)] [v0'; p0'] = [-rho0 u0 v0; -(2 rho0 u0 + rho0 v0 cot th)].
// Order 1 (coefficients of alpha cos phi, alpha sin phi); sigma1 = s1/cv is constant (v0 s1' = 0),
// rho1 = rho0 (p1/p0 - sigma1) / gamma:
//   u1' = v1
//   w1' = (p1 / (rho0 sin th) - u0 w1 - v0 w1 cot th) / v0
//   the same 2x2 matrix times [v1'; p1'] = [R_th; R_c],
//   R_th = -rho0 (v1 v0' + u0 v1 + u1 v0) + rho1 p0' / rho0
//   R_c  = -(2 rho0 u1 + 2 rho1 u0 + rho0' v1 + v0 (rho0' (p1/p0 - sigma1) - rho0 p1 p0'/p0^2) / gamma
//           + rho1 v0' + (rho0 v1 + rho1 v0) cot th + rho0 w1 / sin th).
// The matrix determinant rho0 (v0^2/a0^2 - 1) is non-zero between shock and body (v0 < a0).
// Free stream in body axes, first order: u = cos th - alpha sin th cos phi,
// v = -sin th - alpha cos th cos phi, w = alpha sin phi. Shock theta_s0 + alpha eps cos phi:
// normal Mach Mn = M (sin th_s + alpha (1 + eps) cos th_s cos phi); u and the tangential
// component t = e_phi + O(alpha) are continuous; Rankine-Hugoniot for the normal component;
// values moved from the displaced shock to th_s0 with -eps f0'(th_s0):
//   u1 = -(1 + eps) sin th_s - eps v0
//   v1 = -(1 + eps) cos th_s (k + Mn k'(Mn)) - eps v0'      (k = rho_inf / rho_2)
//   w1 = 1 + eps - eps k
//   p1 = p_inf 4 gamma Mn Mn1 / (gamma + 1) - eps p0',  Mn1 = (1 + eps) M cos th_s
//   sigma1 = (P'/P + gamma k'/k) Mn1,  P = p_2 / p_inf.
// Near the wall v0 ~ -2 u0 (th - th_c), so w1 = p1/(rho0 u0 sin th_c) + C sqrt(th - th_c): the
// integration variable tau = sqrt(th - th_c) makes every unknown smooth.

namespace spinfin::gas {
namespace {

namespace odeint = boost::numeric::odeint;

constexpr int kZero = 3;   // u0, v0, p0
constexpr int kFirst = 4;  // u1, v1, w1, p1
using State = std::array<double, kZero + 2 * kFirst>;  // order 0, order 1 with eps = 0 and eps = 1

constexpr double kTolerance = 1e-11;
// Stop short of the wall at th - th_c = kWallGap (th_s - th_c): v1 and p1 have bounded slopes
// there, so the error is of that relative size.
constexpr double kWallGap = 1e-8;
constexpr int kMaxSteps = 20000;  // accepted + rejected; ~200 are typical
// Below this half-angle the shock is a Mach wave to double precision (Taylor-Maccoll puts it
// within 1e-15 rad of the Mach angle at 0.1 deg, M 3): the normal Mach is 1 there and the
// 2x2 system is singular at the shock. Slender-body theory instead (CN_alpha = 2, the wall
// cross-flow of a circle in potential cross-flow, w1 = 2); the first-order solution approaches
// it to 0.1% at 0.1 deg.
constexpr double kSlenderLimit = kSlenderConeLimit;  // taylor_maccoll.hpp

struct ShockJump1 {
  double k, dk;    // rho_inf / rho_2 and its Mn-derivative
  double p, dp;    // p_2 / p_inf and its Mn-derivative
};

ShockJump1 jump(double mn, double gamma) {
  const double gp = gamma + 1.0, gm = gamma - 1.0;
  return {gm / gp + 2.0 / (gp * mn * mn), -4.0 / (gp * mn * mn * mn),
          1.0 + 2.0 * gamma / gp * (mn * mn - 1.0), 4.0 * gamma * mn / gp};
}

struct Rhs {
  double gamma, theta_c, rho_s, p_s;  // isentropic field: rho0 = rho_s (p0/p_s)^(1/gamma)
  std::array<double, 2> sigma1;       // per first-order set

  void operator()(const State& y, State& dy, double tau) const {
    const double th = theta_c + tau * tau, dth = 2.0 * tau;  // d theta / d tau
    const double st = std::sin(th), cot = std::cos(th) / st;
    const double u0 = y[0], v0 = y[1], p0 = y[2];
    const double rho0 = rho_s * std::pow(p0 / p_s, 1.0 / gamma);
    const double a = rho0 * v0, c = rho0, d = rho0 * v0 / (gamma * p0);
    const double det = a * d - c;
    auto solve = [&](double r_th, double r_c, double& dv, double& dp) {
      dv = (r_th * d - r_c) / det;
      dp = (a * r_c - c * r_th) / det;
    };
    double dv0 = 0.0, dp0 = 0.0;
    solve(-rho0 * u0 * v0, -(2.0 * rho0 * u0 + rho0 * v0 * cot), dv0, dp0);
    const double drho0 = rho0 * dp0 / (gamma * p0);
    dy[0] = dth * v0;
    dy[1] = dth * dv0;
    dy[2] = dth * dp0;
    for (int set = 0; set < 2; ++set) {
      const int o = kZero + set * kFirst;
      const double u1 = y[o], v1 = y[o + 1], w1 = y[o + 2], p1 = y[o + 3];
      const double s1 = sigma1[static_cast<std::size_t>(set)];
      const double rel = p1 / p0 - s1;
      const double rho1 = rho0 * rel / gamma;
      const double r_th = -rho0 * (v1 * dv0 + u0 * v1 + u1 * v0) + rho1 * dp0 / rho0;
      const double r_c = -(2.0 * rho0 * u1 + 2.0 * rho1 * u0 + drho0 * v1 +
                           v0 * (drho0 * rel - rho0 * p1 * dp0 / (p0 * p0)) / gamma + rho1 * dv0 +
                           (rho0 * v1 + rho1 * v0) * cot + rho0 * w1 / st);
      double dv1 = 0.0, dp1 = 0.0;
      solve(r_th, r_c, dv1, dp1);
      dy[o] = dth * v1;
      dy[o + 1] = dth * dv1;
      dy[o + 2] = dth * (p1 / (rho0 * st) - u0 * w1 - v0 * w1 * cot) / v0;
      dy[o + 3] = dth * dp1;
    }
  }
};

}  // namespace

YawedCone yawed_cone(double mach, double half_angle, const PerfectGas& gas) {
  YawedCone out;
  out.half_angle = half_angle;
  const double limit = max_cone_half_angle(mach, gas);  // validates mach and gamma
  const ConeFlow tm = taylor_maccoll(mach, half_angle, gas);
  if (tm.status == Status::detached || half_angle > kYawedConeMaxAngleFraction * limit) {
    out.status = Status::detached;
    return out;
  }
  if (half_angle < kSlenderLimit) {
    out.shock_angle = std::asin(1.0 / mach);
    out.pressure_derivative = 4.0 * std::tan(half_angle);
    out.normal_force_slope = half_angle > 0.0 ? 2.0 : 0.0;
    out.crossflow_velocity = half_angle > 0.0 ? 2.0 : 0.0;
    out.surface_speed_ratio = tm.surface_speed_ratio;
    return out;
  }
  const double g = gas.gamma, ts = tm.shock_angle;
  const double p_inf = 1.0 / (g * mach * mach);
  const double mn = mach * std::sin(ts), mn1 = mach * std::cos(ts);  // Mn1 per (1 + eps)
  const ShockJump1 j = jump(mn, g);
  Rhs rhs{g, half_angle, 1.0 / j.k, p_inf * j.p, {0.0, 0.0}};

  State y{};
  y[0] = std::cos(ts);
  y[1] = -std::sin(ts) * j.k;
  y[2] = p_inf * j.p;
  // Zero-order slopes just behind the shock (for the shift to th_s0): evaluate the RHS once
  // with both first-order sets zero, at tau0, and undo the d theta / d tau factor.
  const double tau0 = std::sqrt(ts - half_angle);
  State dy{};
  rhs(y, dy, tau0);
  const double dv0 = dy[1] / (2.0 * tau0), dp0 = dy[2] / (2.0 * tau0), v0 = y[1];
  const double dsigma = (j.dp / j.p + g * j.dk / j.k) * mn1;
  for (int set = 0; set < 2; ++set) {
    const double eps = set;  // 0 and 1: the solution is affine in eps
    const int o = kZero + set * kFirst;
    y[o] = -(1.0 + eps) * std::sin(ts) - eps * v0;
    y[o + 1] = -(1.0 + eps) * std::cos(ts) * (j.k + mn * j.dk) - eps * dv0;
    y[o + 2] = 1.0 + eps - eps * j.k;
    y[o + 3] = p_inf * j.dp * (1.0 + eps) * mn1 - eps * dp0;
    rhs.sigma1[static_cast<std::size_t>(set)] = dsigma * (1.0 + eps);
  }

  // Adaptive Dormand-Prince steps from the shock to the wall, capped (no silent hang).
  const double tau_end = tau0 * std::sqrt(kWallGap);
  auto stepper = odeint::make_controlled(kTolerance, kTolerance, odeint::runge_kutta_dopri5<State>());
  double tau = tau0, dtau = -0.01 * tau0;
  int attempts = 0;
  while (tau > tau_end && attempts++ < kMaxSteps) {
    if (tau + dtau < tau_end) dtau = tau_end - tau;
    stepper.try_step(rhs, y, tau, dtau);  // advances tau on success, adapts dtau either way
  }
  if (tau > tau_end) {
    out.status = Status::not_converged;
    return out;
  }

  const int a = kZero, b = kZero + kFirst;
  const double eps = -y[a + 1] / (y[b + 1] - y[a + 1]);  // wall tangency v1(th_c) = 0
  const double p1 = y[a + 3] + eps * (y[b + 3] - y[a + 3]);
  out.shock_angle = ts;
  out.shock_displacement = eps;
  out.pressure_derivative = 2.0 * p1;  // over q_inf = 1/2
  out.normal_force_slope = out.pressure_derivative / (2.0 * std::tan(half_angle));
  out.surface_speed_ratio = y[0];
  out.crossflow_velocity = y[a + 2] + eps * (y[b + 2] - y[a + 2]);
  if (tm.status != Status::ok && out.status == Status::ok) out.status = tm.status;  // subsonic_surface
  return out;
}

}  // namespace spinfin::gas
