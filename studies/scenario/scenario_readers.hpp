#pragma once
// The parts of parse_flight_scenario (flight_scenario.cpp), one concept per file: the vehicle
// (scenario_vehicle.cpp: inline mass properties for the linear model, a vehicle file or
// description for the tables model), the aerodynamics and the cant grid of the tables
// (scenario_aero.cpp), the tables' Reynolds number (scenario_models.cpp). Errors:
// std::invalid_argument naming the JSON pointer.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "studies/scenario/flight_scenario.hpp"
#include "studies/scenario/object_reader.hpp"

namespace spinfin::studies::scenario_json {

// Linear model: "vehicle" holds the mass properties and reference dimensions inline.
void read_vehicle_inline(const json& j, FlightScenario& s);
// Tables model: the vehicle file (path relative to base_dir) or an inline description;
// `overrides` (the scenario's "vehicle_overrides") is merge-patched over it (RFC 7386).
void read_vehicle_file(const json& j, const std::string& base_dir, const json* overrides, FlightScenario& s);
// "aero": the linear coefficients, or the tables' options and grids (needs s.vehicle first).
void read_aero(const json& j, const std::string& base_dir, FlightScenario& s);
// Tables: the cant grid spans +-max(cant limit of the control, |initial cant|) in cant_nodes
// (read after /control).
void complete_cant_grid(FlightScenario& s);
// Tables: rho V / mu at the launch point, the Reynolds number of the fin table's surface flow
// unless the scenario gives /aero/reynolds_per_m (one per table; the trajectory CSV prints the
// flight's own beside the swallowed fraction the table used). Vacuum (a constant zero-density
// test atmosphere): unset, the surface flow's default.
std::optional<double> initial_reynolds_per_metre(const FlightScenario& s, const flight::Atmosphere& atmosphere);

}  // namespace spinfin::studies::scenario_json
