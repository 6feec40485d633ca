#pragma once
// The answer line a study's run ends with (issue 29): for each yes/no outcome of results.csv,
// how many rows it is true in, of how many that hold a value, and how many of those were decided
// in valid flow (studies/aggregate/outcome_trust.hpp), e.g.
//   "lock_in in 59 of 108 flights (59 decided in valid flow); alpha_divergence in 31 of 108 (...)".
// A nested study counts every row (summary.csv splits them per outer point).
#include <filesystem>
#include <string>

#include "studies/spec/spec.hpp"

namespace spinfin::studies {

// "" when the study has no yes/no outcome. Reads DIR/results.csv (complete) once.
std::string outcome_answer_line(const Study& study, const std::filesystem::path& dir);

}  // namespace spinfin::studies
