#pragma once
// The history of a run in stages (a chance-constrained run's sample-set stages, the worst-case
// loop's scenario rounds): every stage's records in one history.csv (stage-major, the `stage`
// column first), a snapshot at most once a second, the progress; each stage's evaluations are
// cached under their own key (stage_key), so --resume replays every stage.
#include <optional>
#include <vector>

#include "studies/design/random.hpp"
#include "studies/optimize/evaluation_tally.hpp"
#include "studies/optimize/multistart.hpp"
#include "studies/optimize/optimization_folder.hpp"
#include "studies/optimize/optimization_spec.hpp"
#include "studies/optimize/optimize_progress.hpp"

namespace spinfin::studies {

inline constexpr std::uint64_t kStageDomain = 0x5354'4147'4553ULL;  // "STAGES": the cache key of a stage's evaluations

inline std::uint64_t stage_key(const OptimizationSpec& spec, std::uint64_t stage) { return stream_seed(spec.sample_seed(), stage, kStageDomain); }

// Every stage's records in one history (stage-major), snapshots once a second, and the progress.
class StagesObserver final : public OptimizationObserver {
 public:
  StagesObserver(const OptimizationSpec& spec, const OptimizationFolder& folder, const EvaluationCache& earlier,
                 OptimizeProgress& progress)
      : spec_(spec), earlier_(earlier), tally_(folder, progress, spec.settings.objective.maximize) {}

  void begin_stage(std::uint64_t stage, std::uint64_t starts) {
    stage_ = stage, first_slot_ = per_start_.size();
    per_start_.resize(per_start_.size() + starts);
  }
  void evaluated(const Record& r, bool from_cache) override {
    Record copy = r;
    copy.stage = stage_;
    per_start_[first_slot_ + r.start].push_back(copy);
    tally_.count(r, from_cache && earlier_.find(evaluation_key(r.case_index, stage_key(spec_, stage_), r.x)), per_start_);
  }
  const std::vector<std::vector<Record>>& per_start() const { return per_start_; }
  std::uint64_t done() const { return tally_.done(); }
  std::uint64_t replayed() const { return tally_.replayed(); }
  std::optional<double> best() const { return tally_.best(); }

 private:
  const OptimizationSpec& spec_;
  const EvaluationCache& earlier_;
  std::vector<std::vector<Record>> per_start_;
  std::uint64_t stage_ = 0;
  std::size_t first_slot_ = 0;
  EvaluationTally tally_;
};

}  // namespace spinfin::studies
