#pragma once
// A worst-case optimization over the tolerance box (spec.worst_case; docs/optimize.md, "Worst
// case over the tolerance box"), a cutting-plane (scenario) loop:
//
//   round k: NLopt over the scenario set S_k (S_0: the sample design's draws), every worst-case
//     constraint its worst value over S_k; round 0 runs every start, later rounds one start from
//     the round before's design;
//   the inner search (worst_case_search.hpp) finds the design's worst draw of the whole box for
//     each worst-case constraint; a violating one joins S_{k+1}; none: the design passes the box.
//
// No feasible design over S_k: no design passes the box (S_k is part of it); the least violating
// one is reported with its worst draw. Exit status as a chance-constrained run's: 0 only when the
// design passes. history.csv's `stage` column is the round; best.json gains `worst_case`.
#include "studies/optimize/run_optimization.hpp"

namespace spinfin::studies {

OptimizeSummary run_worst_case_optimization(const OptimizationSpec& spec, const OptimizeOptions& options,
                                            OptimizeProgress& progress);

}  // namespace spinfin::studies
