#pragma once
// What both history observers (one run, a run in stages) count of the evaluations as they come:
// how many, how many were replays of the run --resume continues, the best feasible objective so
// far; it keeps the progress display up to date and writes a history snapshot at most once a
// second, so that a crash loses at most about a second of evaluations (--resume recomputes them).
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "studies/optimize/multistart.hpp"
#include "studies/optimize/optimization_folder.hpp"
#include "studies/optimize/optimize_progress.hpp"

namespace spinfin::studies {

class EvaluationTally {
 public:
  EvaluationTally(const OptimizationFolder& folder, OptimizeProgress& progress, bool maximize)
      : folder_(folder), progress_(progress), maximize_(maximize), last_snapshot_(Clock::now()) {}

  // One evaluation `r` (already stored in `per_start`), a replay when `replayed`.
  void count(const Record& r, bool replayed, const std::vector<std::vector<Record>>& per_start) {
    ++done_;
    replayed_ += replayed ? 1 : 0;
    if (r.assessment.feasible) {
      const double f = r.assessment.objective;
      if (!best_ || (maximize_ ? f > *best_ : f < *best_)) best_ = f;
    }
    progress_.update(done_, replayed_, best_);
    if (Clock::now() - last_snapshot_ >= std::chrono::seconds(1)) {
      folder_.write_history(per_start);
      last_snapshot_ = Clock::now();
    }
  }
  std::uint64_t done() const { return done_; }
  std::uint64_t replayed() const { return replayed_; }
  std::optional<double> best() const { return best_; }

 private:
  using Clock = std::chrono::steady_clock;
  const OptimizationFolder& folder_;
  OptimizeProgress& progress_;
  bool maximize_;
  Clock::time_point last_snapshot_;
  std::uint64_t done_ = 0, replayed_ = 0;
  std::optional<double> best_;
};

}  // namespace spinfin::studies
