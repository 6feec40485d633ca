#include "engine/body/entropy_swallowing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/gas/isentropic.hpp"
#include "engine/gas/normal_shock.hpp"

namespace spinfin::body {
namespace {

// Klaimon's shock-shape correlation as quoted by Rotta (1966): ybar = 1.424 cos tc
// (xbar sqrt(c) / cos tc)^0.46, c = 2 - cos^2 tc.
constexpr double kShapeExponent = 0.46;
constexpr double kShapeScale = 1.424;

}  // namespace

EntropySwallowing::EntropySwallowing(const SphereCone& geometry, double mach, const gas::PerfectGas& gas,
                                     double cone_pressure_ratio, double cone_shock_angle)
    : geometry_(geometry), mach_(mach), gas_(gas), p_c_(cone_pressure_ratio) {
  gas::require_valid(gas);
  gas::require_supersonic(mach, "entropy swallowing");
  // A shock at the Mach angle is a Mach wave: a slender cone's (taylor_maccoll.hpp), lossless.
  if (!(cone_shock_angle >= std::asin(1.0 / mach) && cone_shock_angle < 0.5 * std::numbers::pi))
    throw std::invalid_argument("entropy swallowing: cone shock angle outside [Mach angle, 90 deg)");
  const double tc = geometry.half_angle, ct = std::cos(tc);
  const double c = 2.0 - ct * ct;
  const double p = 1.0 / kShapeExponent - 1.0;
  shape_a_ = kShapeExponent * std::sqrt(c) * std::pow(kShapeScale * ct, 1.0 / kShapeExponent) / ct;
  ybar_c_ = std::pow(shape_a_ / std::tan(cone_shock_angle), 1.0 / p);
  p0_inf_ = gas::stagnation_pressure_ratio(mach, gas);
  t0_inf_ = gas::stagnation_temperature_ratio(mach, gas);
  p0_normal_ = gas::normal_shock(mach, gas).stagnation_pressure_ratio;
  const double cone_normal_mach = mach * std::sin(cone_shock_angle);
  p0_cone_ = cone_normal_mach > 1.0 ? gas::normal_shock(cone_normal_mach, gas).stagnation_pressure_ratio : 1.0;
  const double st = std::sin(tc);
  scale_ = 3.0 / (2.0 * kBoundaryLayerEdgeStream * kBoundaryLayerEdgeStream * st * st);
  // Simpson panels of the cumulative mass-balance integral.
  const double h = ybar_c_ / kPanels;
  cumulative_[0] = 0.0;
  double left = integrand(0.0);
  for (int i = 0; i < kPanels; ++i) {
    const double right = integrand((i + 1) * h);
    cumulative_[i + 1] = cumulative_[i] + h / 6.0 * (left + 4.0 * integrand((i + 0.5) * h) + right);
    left = right;
  }
}

SwallowingPoint EntropySwallowing::streamline(double ybar) const {
  const double p = 1.0 / kShapeExponent - 1.0;
  const double sigma = ybar > 0.0 ? std::atan(shape_a_ * std::pow(ybar, -p)) : 0.5 * std::numbers::pi;
  SwallowingPoint s;
  const double mn = mach_ * std::sin(sigma);
  s.edge_stagnation_ratio = mn > 1.0 ? gas::normal_shock(mn, gas_).stagnation_pressure_ratio : 1.0;
  s.edge_stagnation_ratio = std::clamp(s.edge_stagnation_ratio, p0_normal_, p0_cone_);
  const double ratio = p_c_ / (p0_inf_ * s.edge_stagnation_ratio);
  s.edge_mach = ratio < 1.0 ? gas::mach_from_pressure_ratio(ratio, gas_) : 0.0;
  s.swallowed_fraction = std::min(1.0, (ybar / ybar_c_) * (ybar / ybar_c_));
  s.entropy_weight = std::log(s.edge_stagnation_ratio / p0_normal_) / std::log(p0_cone_ / p0_normal_);
  return s;
}

// ybar^3 / j with j = rho_e u_e mu_e / (rho V mu)_inf; with mu ~ T, rho_e mu_e = p_e (over the
// free-stream values), so j = (p_c / p_inf) (u_e / V_inf).
double EntropySwallowing::integrand(double ybar) const {
  const SwallowingPoint s = streamline(ybar);
  const double te = t0_inf_ / gas::stagnation_temperature_ratio(s.edge_mach, gas_);
  const double ue = s.edge_mach * std::sqrt(te) / mach_;
  return ybar * ybar * ybar / std::max(p_c_ * ue, 1e-300);
}

SwallowingPoint EntropySwallowing::at(double station, double reynolds_nose) const {
  const double rn = geometry_.nose_radius();
  if (!(rn > 0.0)) return {};  // sharp cone: no entropy layer
  if (!(reynolds_nose > 0.0)) throw std::invalid_argument("entropy swallowing: Reynolds number must be > 0");
  const double s = std::max(station, 0.0) / rn;
  const double target = s * s * s / (reynolds_nose * scale_);  // int_0^ybar_e ybar^3 / j
  if (target >= cumulative_[kPanels]) {
    SwallowingPoint out = streamline(ybar_c_);
    out.swallowed_fraction = 1.0;
    out.entropy_weight = 1.0;
    out.edge_stagnation_ratio = p0_cone_;
    return out;
  }
  // Panel, then the trapezoid-consistent quadratic inside it (the integrand is ~ linear there).
  const int i = static_cast<int>(std::upper_bound(cumulative_, cumulative_ + kPanels + 1, target) - cumulative_) - 1;
  const double h = ybar_c_ / kPanels, y0 = i * h;
  const double f0 = integrand(y0), f1 = integrand(y0 + h);
  const double r = target - cumulative_[i];
  const double a = 0.5 * (f1 - f0) / h;
  const double dy = std::abs(a) * h > 1e-12 * (f0 + f1) ? (-f0 + std::sqrt(std::max(f0 * f0 + 4.0 * a * r, 0.0))) / (2.0 * a)
                                                       : r / std::max(f0, 1e-300);
  return streamline(std::clamp(y0 + dy, 0.0, ybar_c_));
}

double EntropySwallowing::swallowing_length_coefficient() const { return std::cbrt(scale_ * cumulative_[kPanels]); }

}  // namespace spinfin::body
