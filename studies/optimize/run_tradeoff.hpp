#pragma once
// The area-risk trade curve (chance.sweep: probability targets, largest first): one
// chance-constrained run per target, every chance constraint's probability_max set to it (an
// epsilon-constraint sweep), each in DIR/target-<target>/ with all its files, then
//
//   DIR/tradeoff.csv   target, certified, <variables>, objective, upper_bound, failures,
//                      fresh_samples, max_<output> (each numeric chance-constrained output's peak
//                      over the certificate's fresh draws), note
//   DIR/tradeoff.json  the sweep's hash, targets, and "complete"
//
// A target no design reaches under the other constraints is a row with certified false and the
// reason: the curve shows where the risk is out of reach. --resume resumes each target's folder.
#include "studies/optimize/run_optimization.hpp"

namespace spinfin::studies {

inline constexpr const char* kTradeoffFile = "tradeoff.csv";
inline constexpr const char* kTradeoffRecordFile = "tradeoff.json";

OptimizeSummary run_tradeoff(const OptimizationSpec& spec, const OptimizeOptions& options, OptimizeProgress& progress);

}  // namespace spinfin::studies
