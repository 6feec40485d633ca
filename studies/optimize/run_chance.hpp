#pragma once
// A chance-constrained optimization (spec.chance; docs/optimize.md, "Chance constraints"), the
// loop around the optimizer that run_optimization hands it to:
//
//   stage s = 0, 1, ...: the first n_s draws of the sample design (chance_draws.hpp), the same
//     for every candidate; NLopt on the smoothed quantiles (study_problem.hpp) at the round's
//     level; stage 0 runs every start of the file, each later stage one start warm-started at
//     the best design of the stage before (its least infeasible one when none was feasible: only
//     the last stage decides), its initial step sqrt(n_before / n) of the one before;
//   certificate: the last stage's best design over a fresh set (certificate.hpp); certified ->
//     done; else, while attempts and fresh flights remain, a new round: a stage on twice the draws
//     at half the level, warm-started, and a certificate on the next fresh set.
//
// history.csv has a leading `stage` column; each stage's evaluations are cached under their own
// key, so --resume replays every stage, and the certificates are flown again (same seeds, same
// rows). best.json gains `certificate` and `stages`; certificate-samples.csv holds the last
// certificate's fresh rows.
#include "studies/optimize/run_optimization.hpp"

namespace spinfin::studies {

OptimizeSummary run_chance_optimization(const OptimizationSpec& spec, const OptimizeOptions& options, OptimizeProgress& progress);

}  // namespace spinfin::studies
