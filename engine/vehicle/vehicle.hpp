#pragma once
// A finned sphere-cone as the aerodynamic models see it, and what the fin models need from it:
// the fins' inputs (fin set, the body's surface flow at the fin station, panel options) for
// tables and single-point evaluations, and the entropy-layer state those inputs assume.
// Plain structs: vehicle files are read into them once (studies/scenario/vehicle_json).
#include <optional>

#include "engine/body/entropy_model.hpp"
#include "engine/body/sphere_cone.hpp"
#include "engine/fins/aero_table.hpp"
#include "engine/fins/fin_panel.hpp"
#include "engine/fins/fin_set.hpp"

namespace spinfin::vehicle {

struct Vehicle {
  body::SphereCone geometry;  // base_radius in metres
  fins::FinSet fins;          // station and axial arm resolved (never < 0 / missing); planform
                              // fins carry their PlanformLoading (area, arms derived)
  fins::WindwardModel windward = fins::WindwardModel::shock_expansion;  // the vehicle's fin model
};

// How the fins' surface flow and panels are computed.
struct FinModelOptions {
  std::optional<fins::WindwardModel> windward;  // overrides the vehicle's windward model
  body::EntropyModel entropy = body::kDefaultEntropyModel;
  std::optional<double> reynolds_per_metre;  // free stream, for the `auto` entropy model
};

// The fin engine's inputs for this vehicle: its fins, the body's surface flow at their station
// (slices from gas::shared_cone_table()) and the panel options.
fins::TableInputs fin_table_inputs(const Vehicle& vehicle, const FinModelOptions& options = {});

// Fraction of the nose's entropy layer the boundary layer has swallowed at the fin station at
// this Mach, for the options' entropy model and Reynolds number (engine/body/entropy_swallowing;
// 1 sharp, 0 blunt): what the fin coefficients of that model assume.
double entropy_swallowed_fraction(const Vehicle& vehicle, const FinModelOptions& options, double mach);

}  // namespace spinfin::vehicle
