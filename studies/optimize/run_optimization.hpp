#pragma once
// The library entry point behind `spinfin optimize OPT.json --out DIR`: locks DIR, checks it
// (optimization_folder.hpp), fills the evaluation cache from an earlier run's history with
// --resume, runs every case and start (multistart.hpp) on the problem of the file
// (study_problem.hpp) with progress, snapshots history.csv while running, and writes the
// end-of-run files together.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "studies/optimize/optimization_spec.hpp"
#include "studies/optimize/optimize_progress.hpp"
#include "studies/run/runner.hpp"

namespace spinfin::studies {

struct OptimizeOptions {
  int threads = 0;  // 0: all hardware threads; results do not depend on it
  std::filesystem::path out_dir;
  bool resume = false;
  // Evaluates each candidate's sample batch (and the fresh check's): empty, evaluate_batch on this
  // process; under MPI, DistributedBatches (studies/run/distributed.hpp). Changes no number.
  BatchRunner batches;
};

struct OptimizeSummary {
  std::uint64_t evaluations = 0;  // history rows
  std::uint64_t replayed = 0;     // of them taken from the earlier run (--resume)
  bool feasible = false;          // a feasible design was found
  double best_objective = NAN;    // its objective (or the least infeasible one's)
  double seconds = 0.0;
  std::optional<bool> certified;  // a chance-constrained (worst-case) run: whether its design was certified (passed the box)
  std::string verdict;            // one phrase for the final line ("certified design", ...); "" : by `feasible`
  std::vector<std::string> answer;  // the design in words and units, the certificate (answer_text.hpp)
};

OptimizeSummary run_optimization(const OptimizationSpec& spec, const OptimizeOptions& options, OptimizeProgress& progress);

}  // namespace spinfin::studies
