#pragma once
// The aerodynamics interface of the flight engine.
//
// Conventions (docs/flight-dynamics.md draws them):
//  * Body axes: x forward along the aerodynamic (geometric) centreline, y and z complete a
//    right-handed set. The vehicle's roll rate p is about +x.
//  * A body ray at roll angle theta points along (0, -sin theta, cos theta): theta = 0 is body
//    +z and theta grows in the positive-roll sense (rotation about +x takes +y to +z).
//  * Total angle of attack alpha = angle between the body x axis and the air-relative velocity
//    (0..pi). The windward ray is the body ray the cross-flow comes from,
//    e_w = (0, v, w) / sqrt(v^2 + w^2) for air-relative body velocity (u, v, w).
//  * Aerodynamic roll orientation phi = atan2(v, w): the roll angle of the body reference ray
//    (theta = 0) measured from the windward ray. A fin mounted at body roll angle theta_i sits
//    at phi_i = theta_i + phi from the windward ray (the paper's convention: phi from the
//    windward ray of the total-angle-of-attack plane). dphi/dt = p for a non-coning body.
//  * Incidence-plane (aeroballistic) axes: x_ip = body x, z_ip = e_w (windward), y_ip =
//    e_w x x_ip. They equal body axes when phi = 0. Coefficients there: CA (axial, positive
//    rearward), CN (normal, positive towards leeward, i.e. along -z_ip), CY (side, along
//    +y_ip), Cl (roll, about +x), Cm (pitch, about +y_ip, positive increases alpha), Cn (about
//    +z_ip).
//  * Coefficients are based on reference area S and length d, moments about the aerodynamic
//    reference point (on the centreline at the vehicle's nominal moment-reference station).
//    The flight engine transfers them to the centre of mass, including its offset (y0, z0).
#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <span>

#include "engine/core/status.hpp"

namespace spinfin::flight {

struct FlightCondition {
  double mach = 0.0;
  double dynamic_pressure_Pa = 0.0;
  double speed_m_s = 0.0;           // air-relative speed
  double alpha_total = 0.0;         // rad, 0..pi
  double roll_orientation = 0.0;    // phi, rad, (-pi, pi]
  Eigen::Vector3d body_rates = Eigen::Vector3d::Zero();  // p, q, r in body axes, rad/s
  double cant = 0.0;                // movable-fin cant delta_c, rad
  double reference_length_m = 1.0;  // d, so models can form p d / (2 V)
  double reynolds_per_m = 0.0;      // free-stream unit Reynolds number rho V / mu, 1/m
};

// Body-axis coefficients about the aerodynamic reference point.
struct AeroCoefficients {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // CX, CY, CZ
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // Cl, Cm, Cn
  double fin_roll = 0.0;           // roll coefficient of the fins alone (reported, not re-added)
  double max_fin_normal = 0.0;     // largest |normal-force coefficient| of one fin, based on S
  double roll_damping = 0.0;       // C_lp applied here, per rad of p d / (2V) (reported)
  double pitch_damping = 0.0;      // Cmq + Cmalphadot applied here, per rad of q d / (2V) (reported)
  Status status = Status::ok;
};

// Static stability at a flight condition, for the natural pitch frequency (resonance metrics).
struct StaticStability {
  double normal_slope = 0.0;    // CN_alpha, per rad
  double pitching_slope = 0.0;  // Cm_alpha about the aerodynamic reference point, per rad
};

// The condition of the body turned about its own axis by `angle` with the air-relative velocity
// and the inertial angular velocity kept: roll orientation phi + angle (0 without cross-flow,
// alpha 0 or pi, as incidence() gives), body rates Rx(angle)^T (p, q, r). The roll balance at
// the critical spin turns each state through 36 such angles (engine/flight/roll_balance.hpp).
FlightCondition turned_condition(const FlightCondition& c, double angle);
// A turn with its cosine and sine, for sweeps that turn many states through the same angles.
struct RollTurn {
  double angle = 0.0, cos = 1.0, sin = 0.0;
};
RollTurn roll_turn(double angle);
FlightCondition turned_condition(const FlightCondition& c, const RollTurn& turn);

// Pure-virtual, const and thread-safe: one model may be shared by many trajectories at once.
class AeroModel {
 public:
  virtual ~AeroModel() = default;
  virtual AeroCoefficients coefficients(const FlightCondition& c) const = 0;
  // out[k] = coefficients(turned[k]) for conditions that differ only in roll orientation and
  // body rates: one flight condition with the body turned about its axis through several
  // angles (turned_condition; the roll balance's sweep). The default calls coefficients() for
  // each; a model whose parts do not all turn with the body (the body of revolution's
  // incidence-plane loads, a body-fixed trim moment) may evaluate those once, equal up to
  // rounding.
  virtual void turned_coefficients(std::span<const FlightCondition> turned, std::span<AeroCoefficients> out) const;
  // Default: central differences of the incidence-plane CN and Cm of coefficients() at phi = 0
  // with zero rates and cant (step 1e-4 rad). Models with analytic slopes override it.
  virtual StaticStability stability(double mach, double alpha_total) const;
  // Fraction of the nose's entropy layer swallowed by the boundary layer at the fin station
  // that the model's coefficients assume at this Mach (engine/body/entropy_swallowing.hpp), for
  // models built on the body's surface flow; nullopt for the others (linear coefficients).
  virtual std::optional<double> entropy_swallowed_fraction(double /*mach*/) const { return std::nullopt; }
};

// Incidence-plane coefficients -> body axes (both about the same point).
struct IncidencePlaneCoefficients {
  double axial = 0.0, side = 0.0, normal = 0.0;     // CA, CY, CN
  double roll = 0.0, pitching = 0.0, yawing = 0.0;  // Cl, Cm, Cn
};

// The incidence plane's unit vectors in body axes for roll orientation phi: the windward ray
// z_ip = (0, sin phi, cos phi) and y_ip = z_ip x x = (0, cos phi, -sin phi), from one sine and
// one cosine; a caller adding several parts in the same plane (body, fins) builds them once.
struct IncidencePlaneAxes {
  Eigen::Vector3d z_ip, y_ip;
};
inline IncidencePlaneAxes incidence_plane_axes(double phi) {
  const double s = std::sin(phi), c = std::cos(phi);
  return {{0.0, s, c}, {0.0, c, -s}};  // z_ip, y_ip
}

inline void add_incidence_plane_to_body(const IncidencePlaneCoefficients& ip, const IncidencePlaneAxes& axes,
                                        AeroCoefficients& body) {
  // Component by component, in the order the vector expression
  //   force += (-CA, 0, 0) + CY y_ip - CN z_ip,  moment += (Cl, 0, 0) + Cm y_ip + Cn z_ip
  // evaluates (the same bits), and inline with incidence_plane_axes: as vector temporaries in
  // a separate function, values stored in halves were read back whole (store-forwarding
  // stalls), which made this the hottest function of a table-aero flight (perf,
  // docs/performance.md).
  const double yx = axes.y_ip.x(), yy = axes.y_ip.y(), yz = axes.y_ip.z();
  const double zx = axes.z_ip.x(), zy = axes.z_ip.y(), zz = axes.z_ip.z();
  const double fx = -ip.axial + ip.side * yx - ip.normal * zx;
  const double fy = 0.0 + ip.side * yy - ip.normal * zy;
  const double fz = 0.0 + ip.side * yz - ip.normal * zz;
  const double mx = ip.roll + ip.pitching * yx + ip.yawing * zx;
  const double my = 0.0 + ip.pitching * yy + ip.yawing * zy;
  const double mz = 0.0 + ip.pitching * yz + ip.yawing * zz;
  body.force.x() += fx;
  body.force.y() += fy;
  body.force.z() += fz;
  body.moment.x() += mx;
  body.moment.y() += my;
  body.moment.z() += mz;
}

}  // namespace spinfin::flight
