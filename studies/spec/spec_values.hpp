#pragma once
// Before anything runs, every value a study can give a parameter is tried on the base document
// and checked by the kind (Evaluator::validate_base): a vehicle with bluntness 1.5, an unknown
// aerodynamic model or a misspelt new key is an exit-2 error naming the parameter's value
// (/parameters/2/values/1), not a column of error rows. Values whose path only exists together
// with another parameter (vehicle.fins[3].cant_deg next to a fin_count) are left to the rows.
#include <nlohmann/json.hpp>

#include "studies/spec/spec.hpp"

namespace spinfin::studies {

// `doc` is the study document as written (to tell a "values" list from a "range"). Returns the
// warnings of the values that are legal but unusual (Evaluator::unusual_inputs), each naming
// the value: "/parameters/0/values/2: with initial.cant_deg = 12: /base/initial/cant_deg: ...".
std::vector<std::string> check_parameter_values(const Study& study, const nlohmann::json& doc);

}  // namespace spinfin::studies
