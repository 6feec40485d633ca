#pragma once
// study.json's "column_units": per column of results.csv its role (what the column is) and the
// unit its name carries (every column name ends in its unit: docs/names.md), so a reader need not
// parse names. Roles: "index" (sample, outer_sample, inner_sample), "input" (a parameter),
// "output", "outcome" (a yes/no output: true / false), "status" (status, message, and the
// validity of an outcome at its decision: lock_in_status, ...).
#include <string>

#include <nlohmann/json.hpp>

#include "studies/spec/spec.hpp"

namespace spinfin::studies {

// The unit a column name ends in: "deg", "m/s", "1/rad", "Hz", ...; "-" for a coefficient, ratio,
// fraction, Mach number or count (no unit suffix); "" for text (status, message, categorical
// parameters are still "-": their values name things).
std::string unit_of_column(const std::string& name);

// [{"name", "role", "unit"}, ...] in results.csv order (Study::columns()).
nlohmann::ordered_json column_units(const Study& study);

}  // namespace spinfin::studies
