#include "studies/optimize/run_optimization.hpp"

#include "studies/optimize/answer_text.hpp"
#include "studies/optimize/best_design.hpp"
#include "studies/optimize/optimization_folder.hpp"
#include "studies/optimize/run_chance.hpp"
#include "studies/optimize/run_tradeoff.hpp"
#include "studies/optimize/run_worst_case.hpp"
#include "studies/optimize/study_problem.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/spec/hash.hpp"

namespace spinfin::studies {

namespace {

using Clock = std::chrono::steady_clock;

// Collects the records per start (for the snapshots) and keeps the progress up to date.
class RunObserver final : public OptimizationObserver {
 public:
  RunObserver(const OptimizationSpec& spec, const OptimizationFolder& folder, const EvaluationCache& earlier,
              OptimizeProgress& progress)
      : spec_(spec), folder_(folder), earlier_(earlier), progress_(progress),
        per_start_(spec.settings.cases * spec.settings.multistart.starts), last_snapshot_(Clock::now()) {}

  void evaluated(const Record& r, bool from_cache) override {
    per_start_[r.case_index * spec_.settings.multistart.starts + r.start].push_back(r);
    ++done_;
    replayed_ += from_cache && earlier_.find(evaluation_key(r.case_index, spec_.sample_seed(), r.x)) ? 1 : 0;
    if (r.assessment.feasible) {
      const double f = r.assessment.objective;
      if (!best_ || (spec_.settings.objective.maximize ? f > *best_ : f < *best_)) best_ = f;
    }
    progress_.update(done_, replayed_, best_);
    // A crash loses at most about a second of evaluations (--resume recomputes them).
    if (Clock::now() - last_snapshot_ >= std::chrono::seconds(1)) {
      folder_.write_history(per_start_);
      last_snapshot_ = Clock::now();
    }
  }
  std::uint64_t done() const { return done_; }
  std::uint64_t replayed() const { return replayed_; }
  std::optional<double> best() const { return best_; }

 private:
  const OptimizationSpec& spec_;
  const OptimizationFolder& folder_;
  const EvaluationCache& earlier_;  // the evaluations of the run --resume continues
  OptimizeProgress& progress_;
  std::vector<std::vector<Record>> per_start_;
  Clock::time_point last_snapshot_;
  std::uint64_t done_ = 0, replayed_ = 0;
  std::optional<double> best_;
};

}  // namespace

OptimizeSummary run_optimization(const OptimizationSpec& spec, const OptimizeOptions& options, OptimizeProgress& progress) {
  if (spec.chance && !spec.chance->sweep.empty()) return run_tradeoff(spec, options, progress);
  if (spec.chance) return run_chance_optimization(spec, options, progress);
  if (spec.worst_case) return run_worst_case_optimization(spec, options, progress);
  const auto t0 = Clock::now();
  const OutputLock lock = OutputLock::folder(options.out_dir);  // one writer per folder, until the end
  const StudyProblem problem(spec, options.threads, options.batches);
  const HistoryLayout layout = history_layout(spec.settings, problem.metric_names(), spec.case_column(), spec.case_values);
  OptimizationFolder folder(options.out_dir, hash_text(spec.hash), layout);
  const std::vector<Record> earlier = folder.prepare(options.resume, optimization_record(spec, layout.columns(), nullptr));
  EvaluationCache cache, earlier_cache;
  for (const Record& r : earlier) {
    cache.insert(evaluation_key(r.case_index, spec.sample_seed(), r.x), r.result);
    earlier_cache.insert(evaluation_key(r.case_index, spec.sample_seed(), r.x), r.result);
  }

  const OptimizerSettings& s = spec.settings;
  progress.start(s.cases * s.multistart.starts * s.stop.max_evaluations, earlier.size());
  RunObserver observer(spec, folder, earlier_cache, progress);
  const OptimizationTrace trace = run_multistart(problem, s, cache, {options.threads, spec.sample_seed()}, observer);
  progress.finish(observer.done(), observer.replayed(), observer.best());

  const std::optional<FreshCheck> fresh = fresh_check(spec, trace, options.threads, options.batches);
  std::vector<std::pair<std::string, std::string>> files = {
      {kHistoryFile, history_text(layout, trace.records)},
      {kBestFile, best_json(spec, problem, trace, fresh ? &*fresh : nullptr).dump(2) + "\n"},
      {kOptimizationFile, optimization_record(spec, layout.columns(), &trace).dump(2) + "\n"}};
  for (auto& f : best_design_files(spec, trace)) files.push_back(std::move(f));
  if (fresh) files.emplace_back(kFreshSamplesFile, fresh->csv);
  folder.write_together(files);

  OptimizeSummary summary;
  summary.evaluations = observer.done();
  summary.replayed = observer.replayed();
  const std::optional<Record> best = overall_best(spec, trace);
  if (best) summary.feasible = best->assessment.feasible, summary.best_objective = best->assessment.objective;
  summary.answer = answer_lines(spec, best, nullptr, fresh ? &fresh->summary : nullptr);
  summary.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return summary;
}

}  // namespace spinfin::studies
