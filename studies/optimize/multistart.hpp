#pragma once
// The optimizer proper: every case x every start, each start one nlopt::opt driven to its
// stopping rule, the starts in parallel on a tbb::task_arena.
//
// Determinism: NLopt itself is sequential and deterministic given its inputs and its random
// generator, which is thread-local and otherwise seeded from the clock: each start calls
// nlopt::srand(seed of the start) in its own task right before optimize(), and the problem's
// own parallel work runs isolated (tbb::this_task_arena::isolate), so a thread waiting inside
// one start's evaluation never picks up another start (whose srand would reseed the waiting
// start's generator). A start's path then depends only on the settings and the metrics, never
// on the thread count or on which start finished first; the records are kept per start.
//
// NLopt works on the unit cube (each variable scaled by its bounds, so one x tolerance and one
// initial step fit every variable); the Problem sees x in the variables' own units.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "studies/optimize/evaluation_cache.hpp"
#include "studies/optimize/problem.hpp"
#include "studies/optimize/settings.hpp"

namespace spinfin::studies {

// One objective call of one start: a history row.
struct Record {
  std::uint64_t stage = 0;  // a chance-constrained run's sample-set stage (run_chance.hpp); 0 otherwise
  std::size_t case_index = 0;
  std::uint64_t start = 0;
  std::uint64_t evaluation = 0;  // index within the start, from 0
  std::vector<double> x;         // the variables' units
  Evaluation result;
  Assessment assessment;
};

struct StartSummary {
  std::size_t case_index = 0;
  std::uint64_t start = 0;
  std::uint64_t nlopt_seed = 0;  // given to nlopt::srand before optimize()
  std::vector<double> initial;   // x0, the variables' units
  std::string result;            // NLopt's return code in lower case ("xtol_reached", ...), or "max_time_s"
  std::uint64_t evaluations = 0;
};

struct OptimizationTrace {
  std::vector<StartSummary> starts;          // case-major: case c, start k at c * starts + k
  std::vector<std::vector<Record>> records;  // per start, in the same order
};

// Told of each record as it is made (from the start's thread; calls are serialised by the
// driver), e.g. for progress and for snapshots of the history.
class OptimizationObserver {
 public:
  virtual ~OptimizationObserver() = default;
  virtual void evaluated(const Record& /*r*/, bool /*from_cache*/) {}
};

struct MultistartOptions {
  int threads = 0;                // 0: all hardware threads
  std::uint64_t sample_seed = 0;  // of the problem's sample set: part of every cache key
};

// The start point of start k (the variables' initial values for k = 0, else a uniform draw
// from the start's own stream, independent of the number of starts) and its NLopt seed.
std::vector<double> start_point(const OptimizerSettings& s, std::uint64_t start);
std::uint64_t nlopt_seed(const OptimizerSettings& s, std::uint64_t start);

OptimizationTrace run_multistart(const Problem& problem, const OptimizerSettings& settings, EvaluationCache& cache,
                                 const MultistartOptions& options, OptimizationObserver& observer);

// The best feasible record of case `case_index` (lowest objective, or highest when maximizing;
// ties to the earliest start and evaluation), else the least infeasible one that has values;
// nullopt when every evaluation failed.
std::optional<Record> best_record(const OptimizationTrace& trace, const OptimizerSettings& settings,
                                  std::size_t case_index);
// True when `a` is better than `b` in that order.
bool better_record(const Record& a, const Record& b, const OptimizerSettings& settings);

}  // namespace spinfin::studies
