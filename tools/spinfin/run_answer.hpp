#pragma once
// The lines `spinfin study` and `spinfin optimize` (and spinfin.study / spinfin.optimize from
// Python) end with on stderr: where the results are and what they hold, then the answer in words
// and units (studies/output/outcome_counts.hpp, studies/optimize/answer_text.hpp).
#include <string>

#include "studies/optimize/run_optimization.hpp"
#include "studies/run/runner.hpp"
#include "studies/spec/spec.hpp"

namespace spinfin::cli {

// "DIR/results.csv: N rows (...)", each outcome's count, and the most likely draws where the
// design has them (not for one shard of a study).
void print_study_answer(const std::string& out_dir, const studies::Study& study, const studies::RunSummary& s,
                        bool sharded);
void print_optimize_answer(const std::string& out_dir, const studies::OptimizeSummary& s);

}  // namespace spinfin::cli
