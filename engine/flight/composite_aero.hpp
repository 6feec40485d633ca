#pragma once
// CompositeAero: the AeroModel the flight engine flies, assembled from parts that other modules
// supply:
//   body  (BodyAero)  incidence-plane CA, CN, Cm of the sphere-cone as functions of (Mach, alpha)
//                     - from engine/body (surface-flow model or its tables);
//   fins  (FinAero)   incidence-plane forces and moments of the whole fin set as functions of
//                     (Mach, alpha, phi, movable cant) - from engine/fins tables, either the full
//                     nonlinear model or the cant-only linear one (the paper's comparison);
//   damping           pitch damping Cmq + Cmalphadot and roll damping Clp (per rad, rates made
//                     non-dimensional with d / (2V)), and the fins' other roll-rate loads:
//                     Magnus side force and yaw moment, in-plane normal force and pitching
//                     moment (FinCoefficients::magnus_*, rate_*, per rad of p d / (2V));
//   trim asymmetry    a body-fixed pitching moment that alone gives a nonrolling trim angle.
// Linear stand-ins for body and fins are here too (LinearBodyAero, CantOnlyFinAero) and
// LinearAero bundles them into one owning object.
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "engine/flight/aero_model.hpp"

namespace spinfin::flight {

// Status of a lookup in a table over Mach x alpha nodes that clamps at its edges: a condition
// the table does not cover (Mach outside its nodes, alpha above the top node) gets
// Status::outside_table, which outranks what the edge nodes say about themselves (it wins the
// tie of worse_status); otherwise `nodes`, the status of the interpolated nodes.
inline Status clamped_lookup_status(Status nodes, double mach, double alpha, const std::vector<double>& mach_nodes,
                                    const std::vector<double>& alpha_nodes) {
  const bool outside = (!mach_nodes.empty() && (mach < mach_nodes.front() || mach > mach_nodes.back())) ||
                       (!alpha_nodes.empty() && alpha > alpha_nodes.back());
  return outside ? worse_status(Status::outside_table, nodes) : nodes;
}

struct BodyCoefficients {
  double axial = 0.0;     // CA
  double normal = 0.0;    // CN
  double pitching = 0.0;  // Cm about the aerodynamic reference point
  Status status = Status::ok;
  // Cmq + Cmalphadot of the body at this (Mach, alpha), per rad of q d / (2V), about the same
  // point (engine/body pitch damping); used unless DampingDerivatives::pitch overrides it.
  double pitch_damping = 0.0;
};

class BodyAero {
 public:
  virtual ~BodyAero() = default;
  virtual BodyCoefficients body(double mach, double alpha_total) const = 0;
  // Small-angle slopes CN_alpha, Cm_alpha at this Mach (alpha -> 0): natural pitch frequency and
  // the trim-asymmetry moment are sized with them.
  virtual StaticStability stability(double mach) const = 0;
};

struct FinCoefficients {
  IncidencePlaneCoefficients ip;  // whole fin set, incidence-plane axes, about the reference point
  double max_fin_normal = 0.0;    // largest |CN| of one fin (based on S), for fin-load metrics
  double roll_damping = 0.0;      // C_lp of the fin set here, per rad of p d / (2V) (the fin model's)
  double pitch_damping = 0.0;     // Cmq of the fin set here (pitch-rate-induced incidence), per rad
                                  // of q d / (2V), the mean of the two transverse planes
  // The fins' Magnus terms, incidence-plane axes, per rad of p_hat = p d / (2V): CY along y_ip
  // (on q S) and Cn about z_ip (on q S d, about the reference point); CompositeAero multiplies
  // them by the body roll rate's p_hat. Cn > 0 pushes the nose to +y_ip, the way the incidence
  // plane turns when a spin p > 0 is locked in: destabilising. The fins' own Cn here is negative
  // for the shipped vehicles: it opposes that coning (engine/fins/fin_loads.hpp).
  double magnus_side = 0.0;
  double magnus_yawing = 0.0;
  // The in-plane part of the same roll-rate loads, per rad of p_hat: CN along -z_ip and Cm about
  // y_ip (engine/fins/fin_loads.hpp: zero for uncanted mirror-image fins, not with cant).
  double rate_normal = 0.0;
  double rate_pitching = 0.0;
  Status status = Status::ok;
};

class FinAero {
 public:
  virtual ~FinAero() = default;
  virtual FinCoefficients fins(double mach, double alpha_total, double phi, double cant) const = 0;
  // out[k] = fins(mach, alpha_total, phis[k], cant) up to rounding (a table interpolates its
  // Mach, alpha and cant once for all rolls); the default calls fins() for each.
  virtual void fins_over_roll(double mach, double alpha_total, std::span<const double> phis, double cant,
                              std::span<FinCoefficients> out) const;
  // The fin set's share of the small-angle slopes CN_alpha, Cm_alpha at this Mach
  // (fin_static_slopes below); a model may answer from a precomputation.
  virtual StaticStability static_slopes(double mach) const;
};

// Fin slopes from four fins() calls: secant from alpha = 0 to kFinSlopeStep at zero cant,
// averaged over phi = 0 and 90 deg (a pair's normal force varies as a + b cos 2phi + c sin 2phi:
// the two orientations give exactly a; a cruciform set's linear normal force does not depend on
// phi). A cant-only fin model has no fin forces and gives zero.
StaticStability fin_static_slopes(const FinAero& fins, double mach);

// Damping derivatives (estimates and their sources in docs/flight-dynamics.md; cone pitch damping
// from Tobak & Wehrend, NACA TN 3788, or the AGARD calibration-model data). Roll damping: the fin
// model computes it (FinCoefficients::roll_damping, engine/fins/fin_load.hpp); `roll`, when set,
// overrides it (a typed-in Clp, e.g. strip theory -2 N_fins CN_alpha,fin (r_cp / d)^2).
struct DampingDerivatives {
  // Cmq + Cmalphadot, per rad (negative = damping), applied to q and r. Unset: the body model's
  // BodyCoefficients::pitch_damping plus the fins' FinCoefficients::pitch_damping at the
  // flight's Mach and alpha (and roll and cant, for the fins).
  std::optional<double> pitch;
  std::optional<double> roll;  // Clp override, per rad (negative = damping); unset: the fins'
};

// Body-fixed aerodynamic asymmetry: a pitching moment Cm0 = -Cm_alpha(M) * trim_alpha about the
// axis (0, cos theta_t, sin theta_t) (the y_ip of the windward ray theta_t), so that with no spin
// the vehicle trims at `trim_alpha` with its windward ray at body roll angle theta_t.
struct TrimAsymmetry {
  double trim_alpha = 0.0;       // nonrolling trim angle, rad
  double trim_plane_roll = 0.0;  // theta_t, body roll angle of the trim windward ray, rad
};

class CompositeAero final : public AeroModel {
 public:
  // Parts are held by reference and must outlive this object; fins may be null (bare body).
  CompositeAero(const BodyAero& body, const FinAero* fins, DampingDerivatives damping,
                TrimAsymmetry trim)
      : body_(body), fins_(fins), damping_(damping), trim_(trim),
        trim_cos_(std::cos(trim.trim_plane_roll)), trim_sin_(std::sin(trim.trim_plane_roll)) {}
  AeroCoefficients coefficients(const FlightCondition& c) const override;
  // The body's incidence-plane loads and the trim moment once, the fins over the turned rolls
  // (FinAero::fins_over_roll).
  void turned_coefficients(std::span<const FlightCondition> turned,
                           std::span<AeroCoefficients> out) const override;
  // Small-angle CN_alpha, Cm_alpha of body + fin set (fins: roll-averaged secant over 1 deg at
  // zero cant). The trim-asymmetry moment stays sized with the body's slope alone.
  StaticStability stability(double mach, double alpha_total) const override;

 private:
  const BodyAero& body_;
  const FinAero* fins_;
  DampingDerivatives damping_;
  TrimAsymmetry trim_;
  double trim_cos_, trim_sin_;  // of trim_.trim_plane_roll: constant, not recomputed per call

  // The trim asymmetry's Cm0 at this Mach (0 without a trim angle).
  double trim_moment(double mach) const;
  // coefficients() from its parts' answers at condition c: the body's b, the fins' f (null
  // without fins), the trim moment cm0.
  AeroCoefficients assemble(const FlightCondition& c, const BodyCoefficients& b, const FinCoefficients* f,
                            double cm0) const;
};

// CA constant, CN = CN_alpha sin(alpha), Cm = Cm_alpha sin(alpha): linear in the cross-flow.
class LinearBodyAero final : public BodyAero {
 public:
  LinearBodyAero(double axial, double normal_slope, double pitching_slope)
      : ca_(axial), cna_(normal_slope), cma_(pitching_slope) {}
  BodyCoefficients body(double mach, double alpha_total) const override;
  StaticStability stability(double) const override { return {cna_, cma_}; }

 private:
  double ca_, cna_, cma_;
};

// The paper's "linear roll moment due to fin cant alone": Cl = Cl_delta * delta_c, no induced
// (roll-orientation) terms and no fin normal force on the trajectory; the per-fin normal force
// CN_fin = cn_fin_per_cant * delta_c is reported for fin-load metrics only.
class CantOnlyFinAero final : public FinAero {
 public:
  CantOnlyFinAero(double roll_per_cant, double cn_fin_per_cant)
      : cl_delta_(roll_per_cant), cnf_delta_(cn_fin_per_cant) {}
  FinCoefficients fins(double mach, double alpha_total, double phi, double cant) const override;

 private:
  double cl_delta_, cnf_delta_;
};

struct LinearAeroParameters {
  double axial = 0.0;           // CA
  double normal_slope = 0.0;    // CN_alpha, per rad
  double pitching_slope = 0.0;  // Cm_alpha, per rad
  DampingDerivatives damping;
  TrimAsymmetry trim;
  double roll_per_cant = 0.0;    // Cl_delta, per rad
  double cn_fin_per_cant = 0.0;  // per-fin CN per rad of cant (fin-load metric only)
};

// Owning bundle: LinearBodyAero + CantOnlyFinAero + damping + trim asymmetry.
class LinearAero final : public AeroModel {
 public:
  explicit LinearAero(const LinearAeroParameters& p);
  LinearAero(const LinearAero&) = delete;  // composite_ refers to the members
  LinearAero& operator=(const LinearAero&) = delete;
  AeroCoefficients coefficients(const FlightCondition& c) const override {
    return composite_.coefficients(c);
  }
  void turned_coefficients(std::span<const FlightCondition> turned,
                           std::span<AeroCoefficients> out) const override {
    composite_.turned_coefficients(turned, out);
  }
  StaticStability stability(double mach, double alpha_total) const override {
    return composite_.stability(mach, alpha_total);
  }

 private:
  LinearBodyAero body_;
  CantOnlyFinAero fins_;
  CompositeAero composite_;
};

}  // namespace spinfin::flight
