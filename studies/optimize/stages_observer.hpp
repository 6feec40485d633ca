#pragma once
// The history of a run in stages (a chance-constrained run's sample-set stages, the worst-case
// loop's scenario rounds): every stage's records in one history.csv (stage-major, the `stage`
// column first), a snapshot at most once a second, the progress; each stage's evaluations are
// cached under their own key (stage_key), so --resume replays every stage.
#include <chrono>
#include <optional>
#include <vector>

#include "studies/design/random.hpp"
#include "studies/optimize/multistart.hpp"
#include "studies/optimize/optimization_folder.hpp"
#include "studies/optimize/optimization_spec.hpp"
#include "studies/optimize/optimize_progress.hpp"

namespace spinfin::studies {

inline constexpr std::uint64_t kStageDomain = 0x5354'4147'4553ULL;  // "STAGES": the cache key of a stage's evaluations

inline std::uint64_t stage_key(const OptimizationSpec& spec, std::uint64_t stage) { return stream_seed(spec.sample_seed(), stage, kStageDomain); }

using StageClock = std::chrono::steady_clock;

// Every stage's records in one history (stage-major), snapshots once a second, and the progress.
class StagesObserver final : public OptimizationObserver {
 public:
  StagesObserver(const OptimizationSpec& spec, const OptimizationFolder& folder, const EvaluationCache& earlier,
                 OptimizeProgress& progress)
      : spec_(spec), folder_(folder), earlier_(earlier), progress_(progress), last_snapshot_(StageClock::now()) {}

  void begin_stage(std::uint64_t stage, std::uint64_t starts) {
    stage_ = stage, first_slot_ = per_start_.size();
    per_start_.resize(per_start_.size() + starts);
  }
  void evaluated(const Record& r, bool from_cache) override {
    Record copy = r;
    copy.stage = stage_;
    per_start_[first_slot_ + r.start].push_back(copy);
    ++done_;
    replayed_ += from_cache && earlier_.find(evaluation_key(r.case_index, stage_key(spec_, stage_), r.x)) ? 1 : 0;
    if (r.assessment.feasible) {
      const double f = r.assessment.objective;
      if (!best_ || (spec_.settings.objective.maximize ? f > *best_ : f < *best_)) best_ = f;
    }
    progress_.update(done_, replayed_, best_);
    if (StageClock::now() - last_snapshot_ >= std::chrono::seconds(1)) {
      folder_.write_history(per_start_);
      last_snapshot_ = StageClock::now();
    }
  }
  const std::vector<std::vector<Record>>& per_start() const { return per_start_; }
  std::uint64_t done() const { return done_; }
  std::uint64_t replayed() const { return replayed_; }
  std::optional<double> best() const { return best_; }

 private:
  const OptimizationSpec& spec_;
  const OptimizationFolder& folder_;
  const EvaluationCache& earlier_;
  OptimizeProgress& progress_;
  std::vector<std::vector<Record>> per_start_;
  std::uint64_t stage_ = 0;
  std::size_t first_slot_ = 0;
  StageClock::time_point last_snapshot_;
  std::uint64_t done_ = 0, replayed_ = 0;
  std::optional<double> best_;
};

}  // namespace spinfin::studies
