#pragma once
// Values a vehicle or scenario may hold but that lie well outside the cases the models were
// checked on: each is said as a warning ("POINTER: value V is above U: reason (source)"), never
// refused (docs/studies.md, "Unusual values"). The rules, each against the paper's own case
// (Kryvoruka & Ashurst 1974, J. Spacecraft 11(3); RVRTV and the blunt 10 deg cone):
//   fin area_fraction above 0.05 (5 x the paper's 0.01 S per fin);
//   |lateral CG offset| above 0.02 d (10 x the paper's y0/d = 0.002);
//   trim angle above 3 deg (3 x the paper's 1 deg nonrolling trim);
//   principal-axis tilt above 1 deg (4 x the RVRTV's 0.25 deg);
//   a cant (a fin's own, the initial one, the cant limit) above 10 deg (the paper's largest fin
//   cant, its Mach 10 coefficient case, docs/fins.md).
#include <string>
#include <vector>

#include "studies/scenario/flight_scenario.hpp"
#include "studies/scenario/vehicle_json.hpp"

namespace spinfin::studies {

// `where`: the JSON pointer of the vehicle description ("/vehicle", "/base/vehicle").
std::vector<std::string> unusual_vehicle_inputs(const VehicleSpec& v, const std::string& where);
// The scenario's own values and, with table aerodynamics, its vehicle's (at /vehicle).
std::vector<std::string> unusual_scenario_inputs(const FlightScenario& s);

}  // namespace spinfin::studies
