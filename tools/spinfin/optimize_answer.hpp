#pragma once
// The lines `spinfin optimize` (and spinfin.optimize from Python) end with on stderr: where
// best.json is and what it holds, then the answer in words and units (studies/optimize/answer_text.hpp).
#include <string>

#include "studies/optimize/run_optimization.hpp"

namespace spinfin::cli {

void print_optimize_answer(const std::string& out_dir, const studies::OptimizeSummary& s);

}  // namespace spinfin::cli
