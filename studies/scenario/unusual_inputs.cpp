#include "studies/scenario/unusual_inputs.hpp"

#include <cmath>
#include <sstream>

#include "engine/core/units.hpp"

namespace spinfin::studies {

namespace {

std::string text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// "POINTER: value V is above LIMIT: WHY" when |value| > limit.
void above(std::vector<std::string>& out, const std::string& pointer, double value, double limit, const std::string& why) {
  if (std::abs(value) > limit)
    out.push_back(pointer + ": value " + text(value) + " is above " + text(limit) + ": " + why);
}

}  // namespace

std::vector<std::string> unusual_vehicle_inputs(const VehicleSpec& v, const std::string& where) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.fins.fins.size(); ++i) {
    const fins::Fin& f = v.fins.fins[i];
    const std::string fin = where + "/fins/" + std::to_string(i);
    above(out, fin + "/area_fraction", f.area_fraction, 0.05, "5 times the paper's 0.01 S per fin (Kryvoruka & Ashurst 1974)");
    above(out, fin + "/cant_deg", rad_to_deg(f.cant), 10.0, "beyond the paper's largest fin cant, 10 deg");
  }
  const double d = v.geometry.reference_length();
  const double y0 = v.mass.cg_offset_y_m ? *v.mass.cg_offset_y_m / d : v.mass.cg_offset_y_over_d.value_or(0.0);
  above(out, where + (v.mass.cg_offset_y_m ? "/cg_offset_y_m" : "/cg_offset_y_over_d"), v.mass.cg_offset_y_m ? *v.mass.cg_offset_y_m : y0,
        v.mass.cg_offset_y_m ? 0.02 * d : 0.02, "a lateral CG offset of 0.02 d, 10 times the paper's y0/d = 0.002");
  if (v.mass.trim_angle)
    above(out, where + "/trim_angle_deg", rad_to_deg(*v.mass.trim_angle), 3.0, "3 times the paper's 1 deg nonrolling trim");
  if (v.mass.principal_axis_tilt)
    above(out, where + "/principal_axis_tilt_deg", rad_to_deg(*v.mass.principal_axis_tilt), 1.0,
          "4 times the RVRTV's 0.25 deg (Kryvoruka & Ashurst 1974)");
  return out;
}

std::vector<std::string> unusual_scenario_inputs(const FlightScenario& s) {
  std::vector<std::string> out = s.vehicle ? unusual_vehicle_inputs(*s.vehicle, "/vehicle") : std::vector<std::string>{};
  above(out, "/initial/cant_deg", rad_to_deg(s.config.initial.cant), 10.0, "beyond the paper's largest fin cant, 10 deg");
  if (s.config.control.enabled)
    above(out, "/control/cant_limit_deg", rad_to_deg(s.config.control.cant_limit), 10.0,
          "beyond the paper's largest fin cant, 10 deg");
  const double trim = s.aero_model == "tables" ? s.tables.trim.trim_alpha : s.aero.trim.trim_alpha;
  if (!(s.vehicle && s.vehicle->mass.trim_angle))
    above(out, "/aero/trim_alpha_deg", rad_to_deg(trim), 3.0, "3 times the paper's 1 deg nonrolling trim");
  return out;
}

}  // namespace spinfin::studies
