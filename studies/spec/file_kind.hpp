#pragma once
// Which kind of spinfin input a JSON document is, told apart by the keys only that kind has at
// its top level, so that a command given the wrong kind of file names what it was given and
// which command takes it ("'rvrtv.json' is a vehicle description, not a flight scenario: ...")
// instead of a missing key of its own format.
//
//   study          "kind" and "parameters"              (docs/studies.md)       spinfin study
//   optimization   "kind", "variables" and "objective"  (docs/optimize.md)      spinfin optimize
//   scenario       "initial" and "aero", no "kind"      (configs/scenarios/)    spinfin fly
//   vehicle        "half_angle_deg" and "fins", no "initial", no "kind"
//                                                       (configs/vehicles/)     spinfin fins / table --vehicle
#include <string>

#include <nlohmann/json.hpp>

namespace spinfin::studies {

enum class FileKind { unknown, study, optimization, scenario, vehicle };

FileKind file_kind(const nlohmann::json& doc);

// Throws SpecError at "/" when `doc` is recognisably another kind than `expected` (an unknown
// document is left to the expected kind's parser): "'FILE' is a vehicle description, not a
// flight scenario: spinfin fly takes a scenario (configs/scenarios/README.md); a vehicle is
// named by a scenario's \"vehicle\" or given to spinfin fins --vehicle".
void require_file_kind(const nlohmann::json& doc, FileKind expected, const std::string& file);

}  // namespace spinfin::studies
