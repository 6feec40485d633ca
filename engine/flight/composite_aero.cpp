#include "engine/flight/composite_aero.hpp"

#include <cmath>
#include <vector>

#include "engine/core/units.hpp"

namespace spinfin::flight {

AeroCoefficients CompositeAero::coefficients(const FlightCondition& c) const {
  const BodyCoefficients b = body_.body(c.mach, c.alpha_total);
  if (fins_ == nullptr) return assemble(c, b, nullptr, trim_moment(c.mach));
  const FinCoefficients f = fins_->fins(c.mach, c.alpha_total, c.roll_orientation, c.cant);
  return assemble(c, b, &f, trim_moment(c.mach));
}

void CompositeAero::turned_coefficients(std::span<const FlightCondition> turned,
                                        std::span<AeroCoefficients> out) const {
  if (turned.empty()) return;
  // Mach, alpha and cant are those of every turn: the body's incidence-plane loads and the
  // trim moment do not change, and the fins are asked once for all the turned rolls.
  const FlightCondition& c = turned.front();
  const BodyCoefficients b = body_.body(c.mach, c.alpha_total);
  const double cm0 = trim_moment(c.mach);
  if (fins_ == nullptr) {
    for (std::size_t k = 0; k < turned.size(); ++k) out[k] = assemble(turned[k], b, nullptr, cm0);
    return;
  }
  std::vector<double> phis(turned.size());
  for (std::size_t k = 0; k < turned.size(); ++k) phis[k] = turned[k].roll_orientation;
  std::vector<FinCoefficients> f(turned.size());
  fins_->fins_over_roll(c.mach, c.alpha_total, phis, c.cant, f);
  for (std::size_t k = 0; k < turned.size(); ++k) out[k] = assemble(turned[k], b, &f[k], cm0);
}

double CompositeAero::trim_moment(double mach) const {
  return trim_.trim_alpha != 0.0 ? -body_.stability(mach).pitching_slope * trim_.trim_alpha : 0.0;
}

AeroCoefficients CompositeAero::assemble(const FlightCondition& c, const BodyCoefficients& b,
                                         const FinCoefficients* f, double cm0) const {
  AeroCoefficients out;
  IncidencePlaneCoefficients ip;
  ip.axial = b.axial;
  ip.normal = b.normal;
  ip.pitching = b.pitching;
  const IncidencePlaneAxes axes = incidence_plane_axes(c.roll_orientation);  // once for body and fins
  add_incidence_plane_to_body(ip, axes, out);
  out.status = b.status;

  double fin_roll_damping = 0.0, fin_pitch_damping = 0.0;
  if (f != nullptr) {
    // The fins' roll-rate loads (per rad of the body roll rate's p_hat: the Magnus force and
    // moment out of the incidence plane, a normal force and pitching moment in it) join their
    // static loads: one rotation to body axes for all, applied whatever the damping overrides.
    IncidencePlaneCoefficients fin_ip = f->ip;
    if (c.speed_m_s > 0.0) {
      const double p_hat = c.body_rates.x() * c.reference_length_m / (2.0 * c.speed_m_s);
      fin_ip.side += f->magnus_side * p_hat;
      fin_ip.yawing += f->magnus_yawing * p_hat;
      fin_ip.normal += f->rate_normal * p_hat;
      fin_ip.pitching += f->rate_pitching * p_hat;
    }
    add_incidence_plane_to_body(fin_ip, axes, out);
    out.fin_roll = f->ip.roll;
    out.max_fin_normal = f->max_fin_normal;
    fin_roll_damping = f->roll_damping;
    fin_pitch_damping = f->pitch_damping;
    out.status = worse_status(out.status, f->status);  // the more severe (body's on a tie)
  }

  // Damping: rates made non-dimensional with d / (2V). Pitch damping acts on both transverse
  // rates (axisymmetric body: Cnr = Cmq; the fins' share is their two planes' mean,
  // engine/fins/fin_loads.hpp). Pitch: the override, else body + fins. Roll: the override, else
  // the fin model's C_lp (the body of revolution has no inviscid roll damping).
  out.roll_damping = damping_.roll.value_or(fin_roll_damping);
  out.pitch_damping = damping_.pitch.value_or(b.pitch_damping + fin_pitch_damping);
  if (c.speed_m_s > 0.0) {
    const double k = c.reference_length_m / (2.0 * c.speed_m_s);
    out.moment.x() += out.roll_damping * c.body_rates.x() * k;
    out.moment.y() += out.pitch_damping * c.body_rates.y() * k;
    out.moment.z() += out.pitch_damping * c.body_rates.z() * k;
  }

  // Body-fixed trim moment, sized so that alone it trims the non-spinning body at trim_alpha.
  if (trim_.trim_alpha != 0.0) {
    out.moment.y() += cm0 * trim_cos_;
    out.moment.z() += cm0 * trim_sin_;
  }
  return out;
}

void FinAero::fins_over_roll(double mach, double alpha_total, std::span<const double> phis, double cant,
                             std::span<FinCoefficients> out) const {
  for (std::size_t k = 0; k < phis.size(); ++k) out[k] = fins(mach, alpha_total, phis[k], cant);
}

StaticStability fin_static_slopes(const FinAero& fins, double mach) {
  constexpr double kFinSlopeStep = deg_to_rad(1.0);  // the fin tables' first alpha node
  double cn = 0.0, cm = 0.0;
  for (const double phi : {0.0, 0.5 * kPi}) {
    const FinCoefficients up = fins.fins(mach, kFinSlopeStep, phi, 0.0);
    const FinCoefficients zero = fins.fins(mach, 0.0, phi, 0.0);
    cn += 0.5 * (up.ip.normal - zero.ip.normal);
    cm += 0.5 * (up.ip.pitching - zero.ip.pitching);
  }
  return {cn / std::sin(kFinSlopeStep), cm / std::sin(kFinSlopeStep)};
}

StaticStability FinAero::static_slopes(double mach) const { return fin_static_slopes(*this, mach); }

// Body slopes plus the fin set's: the fins at the base add static stability (the paper's RVRTV
// flight data: "static stability was increased by about 20%" with fins), so a body-only omega_n
// would put the resonance metrics' p_crit too low. fly() calls it once per output row, not per
// right-hand side.
StaticStability CompositeAero::stability(double mach, double) const {
  StaticStability s = body_.stability(mach);
  if (fins_ == nullptr) return s;
  const StaticStability f = fins_->static_slopes(mach);
  s.normal_slope += f.normal_slope;
  s.pitching_slope += f.pitching_slope;
  return s;
}

BodyCoefficients LinearBodyAero::body(double, double alpha_total) const {
  const double s = std::sin(alpha_total);
  return {ca_, cna_ * s, cma_ * s, Status::ok};
}

FinCoefficients CantOnlyFinAero::fins(double, double, double, double cant) const {
  FinCoefficients f;
  f.ip.roll = cl_delta_ * cant;
  f.max_fin_normal = std::abs(cnf_delta_ * cant);
  return f;
}

LinearAero::LinearAero(const LinearAeroParameters& p)
    : body_(p.axial, p.normal_slope, p.pitching_slope),
      fins_(p.roll_per_cant, p.cn_fin_per_cant),
      composite_(body_, &fins_, p.damping, p.trim) {}

}  // namespace spinfin::flight
