#pragma once
// A fin set on a sphere-cone: plain data, no JSON. Angles in radians, lengths in calibers
// (units of the base diameter d = 2 Rb) unless stated.
//
// Frame and sign convention (used by every fin routine):
//
//            e2 (= ex x e1)                Looking from the base forward (x, the body axis,
//             ^                            points out of the page, towards the nose):
//             |   fin at psi               psi is the angle of a point on the body surface,
//             |  /  e_psi (towards +psi)   measured from the windward ray e1 of the total
//             | /  /                       incidence plane, right-handed about +x.
//      -------+-------> e1 (windward ray)  A fin at body-fixed position phi_i sits at
//             |                            psi_i = phi + phi_i, phi = vehicle roll orientation.
//
// * The local surface flow runs aft (towards -x) with cross-flow w along +e_psi; its angle
//   delta_f = atan(w/u) is the body model's LocalFlow::crossflow_angle (> 0 on 0 < psi < pi,
//   from the windward towards the leeward ray).
// * Positive cant delta moves the fin's trailing edge towards -e_psi. Then the flow meets the
//   chord at alpha_fin = delta + delta_f (they add), and positive alpha_fin pushes the fin
//   towards +e_psi, which is a positive rolling moment about +x (e_r x e_psi = e_x). In
//   undisturbed axial flow a positive cant therefore gives a positive rolling moment.
// * The plate normal is n = e_psi cos(delta) - e_x sin(delta): the normal force has a
//   tangential part (roll, side force) and an axial part (drag, positive for delta > 0 and a
//   positive normal force).
#include <memory>
#include <vector>

#include "engine/fins/planform_loading.hpp"

namespace spinfin::fins {

struct Fin {
  double roll_position = 0.0;  // phi_i, rad, body-fixed position of the fin root
  double cant = 0.0;           // rad; for a movable fin the fixed cant, control delta_c added
  bool movable = false;        // member of the movable control pair: cant = cant + delta_c
  double area_fraction = 0.01; // planform area / base area S = pi Rb^2 (paper: 0.01)
  double station = -1.0;       // axial station of the fin centre of pressure, calibers from
                               // the nose tip; < 0 means at the base (the paper's case)
  double roll_arm = 0.5;       // radius of the centre of pressure from the axis, calibers
                               // (paper: "fin lever arm equal to the base radius" = 0.5 d)
  double axial_arm = 0.0;      // distance from the centre of pressure to the moment
                               // reference point (mass centre), calibers, positive when the
                               // fin is aft of it (the paper's l in eqs. 6-8)
  // Optional planform (fin_load.hpp). Null: the fin is its area alone, loaded at its centre of
  // pressure (area_fraction, roll_arm). Set (with_planform): area_fraction and roll_arm are the
  // planform's area / S and area-centroid radius, and the loads integrate over its strips.
  std::shared_ptr<const PlanformLoading> planform;
};

// `fin` given the planform `loading`: area_fraction = area / S (S = pi / 4 square calibers)
// and roll_arm = root radius + spanwise area centroid, from the planform. Station and axial
// arm are left to the caller (they need the body and the mass centre).
Fin with_planform(Fin fin, std::shared_ptr<const PlanformLoading> loading);

struct FinSet {
  std::vector<Fin> fins;
};

// What the fin model covers (docs/fins.md, "What the fin model covers"); vehicle and scenario
// files outside it are refused. Cant of a fin (its fixed cant, a control cant, the cant limit),
// deg: the windward face is an attached oblique shock, whose largest deflection is 34 deg at the
// lowest surface Mach of the shipped flights (about 3), and the fin's incidence is its cant plus
// the cross-flow angle; `spinfin fins --cant` has the same range.
inline constexpr double kMaxCantDeg = 30.0;
// Size of a fin: the body's surface flow at the fin's station is applied over the whole fin, so
// the fin must stay near the surface. Its span (a planform's span from the surface) at most the
// base radius, 0.5 calibers; an area-only fin at most the area of a square of that side,
// 1/pi of S = pi Rb^2 (the paper's fins: 0.01 S). The shock layer at the base of a 10 deg cone is
// 1.26 / 0.31 / 0.13 base radii thick at Mach 3 / 8 / 20 (Taylor-Maccoll shock angles 21.7 /
// 13.0 / 11.3 deg, `spinfin cone`): beyond one base radius a fin is mostly outside it.
inline constexpr double kMaxSpanCalibers = 0.5;
inline constexpr double kMaxAreaFraction = 0.3183098861837907;  // 1 / pi

// Cant of fin `fin` when the movable pair is at control cant `control_cant` (rad).
inline double effective_cant(const Fin& fin, double control_cant) {
  return fin.movable ? fin.cant + control_cant : fin.cant;
}

// N fins evenly spaced from `first_position`, all with the same cant and geometry of
// `prototype` (its roll_position is ignored).
FinSet evenly_spaced(int count, const Fin& prototype, double first_position = 0.0);

// Two opposed movable fins at first_position and first_position + pi (the paper's pair).
FinSet two_fin(const Fin& prototype, double first_position = 0.0);

// The paper's four-fin system: the movable pair at first_position, first_position + pi and a
// fixed pair 90 deg away with cant `fixed_cant` (paper: 0).
FinSet four_fin(const Fin& prototype, double first_position = 0.0, double fixed_cant = 0.0);

}  // namespace spinfin::fins
