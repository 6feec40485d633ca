#include "studies/optimize/run_chance.hpp"

#include <chrono>
#include <cmath>

#include "studies/design/random.hpp"
#include "studies/optimize/answer_text.hpp"
#include "studies/optimize/best_design.hpp"
#include "studies/optimize/certificate.hpp"
#include "studies/optimize/optimization_folder.hpp"
#include "studies/optimize/stages_observer.hpp"
#include "studies/optimize/study_problem.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/spec/hash.hpp"

namespace spinfin::studies {

namespace {

using Clock = std::chrono::steady_clock;
using Json = nlohmann::ordered_json;

struct StageResult {
  std::uint64_t stage = 0, round = 0, samples = 0;
  std::shared_ptr<const StudyProblem> problem;
  std::shared_ptr<const ChanceStage> draws;
  OptimizationTrace trace;
  std::optional<Record> best;
};

Json stage_json(const OptimizationSpec& spec, const StageResult& s) {
  Json j = {{"stage", s.stage}, {"round", s.round}, {"samples", s.samples}, {"levels", Json::object()}, {"starts", Json::array()}};
  for (const Term& t : spec.terms)
    if (t.chance) j["levels"][t.column] = spec.chance->level(*t.chance, s.round);
  for (const StartSummary& st : s.trace.starts) j["starts"].push_back({{"start", st.start}, {"result", st.result}, {"evaluations", st.evaluations}});
  j["best_evaluation"] = s.best ? Json(s.best->evaluation) : Json(nullptr);
  j["best_feasible"] = s.best && s.best->assessment.feasible;
  if (s.best) {
    j["best_variables"] = Json::object();
    for (std::size_t i = 0; i < s.best->x.size(); ++i) j["best_variables"][spec.settings.variables[i].name] = s.best->x[i];
    j["best_objective"] = s.best->assessment.objective;
  }
  return j;
}

// The planned failure probability of the design for sizing a fresh set: its weighted failure
// estimate on the stage's draws (the sum over the chance constraints: a bound of the union),
// at least the level it was optimized to.
double planned_probability(const OptimizationSpec& spec, const StageResult& s) {
  const auto names = s.problem->metric_names();
  double p = 0.0, level = 1.0;
  for (const Term& t : spec.terms) {
    if (!t.chance) continue;
    level = std::min(level, spec.chance->level(*t.chance, s.round));
    for (std::size_t m = 0; m < names.size(); ++m)
      if (names[m] == "p_" + t.output) p += s.best->result.metrics[m];
  }
  return std::max(p, level);
}

}  // namespace

OptimizeSummary run_chance_optimization(const OptimizationSpec& spec, const OptimizeOptions& options, OptimizeProgress& progress) {
  const auto t0 = Clock::now();
  const OutputLock lock = OutputLock::folder(options.out_dir);
  const ChanceSettings& chance = *spec.chance;
  const auto make_stage = [&](std::uint64_t stage, std::uint64_t round, std::uint64_t n) {
    StageResult s;
    s.stage = stage, s.round = round, s.samples = n;
    s.draws = std::make_shared<const ChanceStage>(ChanceStage{chance_draws(*spec.samples, chance.stratify, n), round});
    s.problem = std::make_shared<const StudyProblem>(spec, options.threads, options.batches, s.draws);
    return s;
  };
  StageResult current = make_stage(0, 0, chance.stages.front());
  HistoryLayout layout = history_layout(spec.settings, current.problem->metric_names(), "", spec.case_values);
  layout.stages = true;
  OptimizationFolder folder(options.out_dir, hash_text(spec.hash), layout);
  Json record = optimization_record(spec, layout.columns(), nullptr);
  const std::vector<Record> earlier = folder.prepare(options.resume, record);
  EvaluationCache cache, earlier_cache;
  for (const Record& r : earlier) {
    cache.insert(evaluation_key(r.case_index, stage_key(spec, r.stage), r.x), r.result);
    earlier_cache.insert(evaluation_key(r.case_index, stage_key(spec, r.stage), r.x), r.result);
  }
  const OptimizerSettings& s = spec.settings;
  const std::uint64_t planned_stages = chance.stages.size() + chance.certificate.max_attempts - 1;
  progress.start((s.multistart.starts + planned_stages - 1) * s.stop.max_evaluations, earlier.size());
  StagesObserver observer(spec, folder, earlier_cache, progress);

  std::vector<StageResult> stages;
  std::vector<CertificateAttempt> attempts;
  std::uint64_t fresh_flights = 0;
  std::string outcome;
  double step = s.algorithm.initial_step;
  const auto run_stage = [&](StageResult st, const std::vector<double>* warm) {
    OptimizerSettings settings = s;
    if (warm) {
      // One start from the last optimum, its first step shrunk with the sampling error the
      // optimum moved by: sqrt(n_before / n) of the step before.
      settings.multistart.starts = 1;
      for (std::size_t i = 0; i < warm->size(); ++i) settings.variables[i].initial = (*warm)[i];
      step *= std::sqrt(static_cast<double>(stages.back().samples) / static_cast<double>(st.samples));
      settings.algorithm.initial_step = step;
    }
    observer.begin_stage(st.stage, settings.multistart.starts);
    st.trace = run_multistart(*st.problem, settings, cache, {options.threads, stage_key(spec, st.stage)}, observer);
    st.best = best_record(st.trace, settings, 0);
    stages.push_back(std::move(st));
    return stages.back().best && stages.back().best->assessment.feasible;
  };
  // An earlier stage only warm-starts the next: a design it finds infeasible (a small set at a
  // small level is its worst case) hands on its least infeasible one; the last stage decides.
  bool feasible = run_stage(current, nullptr);
  for (std::size_t k = 1; stages.back().best && k < chance.stages.size(); ++k)
    feasible = run_stage(make_stage(k, 0, chance.stages[k]), &stages.back().best->x);
  while (feasible) {
    const StageResult& last = stages.back();
    const std::uint64_t attempt = attempts.size();
    const std::uint64_t budget = chance.certificate.max_samples - fresh_flights;
    const std::uint64_t n = certificate_samples(chance, attempt, planned_probability(spec, last), budget);
    if (n == 0) {
      outcome = "the fresh-flight budget (certificate.max_samples " + std::to_string(chance.certificate.max_samples) +
                ") cannot hold another certificate";
      break;
    }
    attempts.push_back(certify(spec, last.best->x, attempt, n, options.threads, options.batches));
    fresh_flights += n;
    if (attempts.back().certified) break;
    if (attempts.size() >= chance.certificate.max_attempts) {
      outcome = "all " + std::to_string(chance.certificate.max_attempts) + " certificate attempts failed";
      break;
    }
    const std::uint64_t round = attempts.size();
    feasible = run_stage(make_stage(last.stage + 1, round, last.samples * 2), &last.best->x);
  }
  progress.finish(observer.done(), observer.replayed(), observer.best());

  const StageResult& final_stage = stages.back();
  OptimizationTrace trace = final_stage.trace;
  Json best = best_json(spec, *final_stage.problem, trace, nullptr);
  const bool certified = !attempts.empty() && attempts.back().certified && feasible;
  Json certificate = nullptr;
  if (!feasible) {
    outcome = "no design meets the chance constraints on the " + std::to_string(final_stage.samples) + " draws of stage " +
              std::to_string(final_stage.stage) + ": the least infeasible one is reported, nothing is certified";
  } else if (!attempts.empty()) {
    const CertificateAttempt& a = attempts.back();
    certificate = Json{{"target", chance.target}, {"confidence", chance.confidence}, {"fresh_samples", a.samples},
                       {"failures", a.failures}, {"upper_bound", a.upper_bound}, {"method", "clopper_pearson"},
                       {"certified", a.certified}};
    certificate["confidence_per_attempt"] = chance.attempt_confidence();
    certificate["seed"] = a.seed;
    certificate["failures_by_constraint"] = Json::object();
    std::size_t k = 0;
    for (const Term& t : spec.terms)
      if (t.chance) certificate["failures_by_constraint"][t.output] = a.failures_by_constraint[k++];
    certificate["fresh_max"] = Json::object();  // the peak of each numeric chance-constrained output over the fresh draws
    for (const Term& t : spec.terms)
      if (t.chance && !t.chance->boolean) certificate["fresh_max"][t.output] = a.output_max[t.chance->indicator];
    certificate["worst_fresh_sample"] = a.worst;
    certificate["most_likely_lock_in"] = a.most_likely_lock_in;  // null when no fresh draw locks in
    certificate["rows"] = kCertificateSamplesFile;
    certificate["attempts"] = Json::array();
    for (const auto& at : attempts) certificate["attempts"].push_back(at.json());
    certificate["fresh_flights"] = fresh_flights;
    certificate["max_samples"] = chance.certificate.max_samples;
  }
  best["certificate"] = certificate;
  best["certified"] = certified;
  if (!outcome.empty()) best["note"] = outcome;
  best["stages"] = Json::array();
  for (const StageResult& st : stages) best["stages"].push_back(stage_json(spec, st));

  record = optimization_record(spec, layout.columns(), nullptr);
  record["complete"] = true;
  record["stages"] = best["stages"];
  record["samples"] = Json::array();
  const ChanceStage& draws = *final_stage.draws;
  for (std::size_t i = 0; i < draws.draws.values.size(); ++i) {
    Json sample = draw_json(*spec.samples, draws.draws.values[i]);
    sample["weight"] = draws.draws.weights[i];
    record["samples"].push_back(std::move(sample));
  }
  auto files = staged_run_files(spec, layout, observer.per_start(), best, record, trace, feasible);
  if (!attempts.empty()) files.emplace_back(kCertificateSamplesFile, attempts.back().csv);
  if (const auto fresh = fresh_check(spec, trace, options.threads, options.batches)) files.emplace_back(kFreshSamplesFile, fresh->csv);
  folder.write_together(files);

  OptimizeSummary summary;
  summary.evaluations = observer.done();
  summary.replayed = observer.replayed();
  summary.feasible = feasible;
  summary.certified = certified;
  summary.verdict = !feasible ? "" : certified ? "certified design" : "design NOT certified";
  if (final_stage.best) summary.best_objective = final_stage.best->assessment.objective;
  summary.answer = answer_lines(spec, final_stage.best, certificate.is_null() ? nullptr : &certificate);
  if (!outcome.empty()) summary.answer.push_back(outcome);
  summary.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return summary;
}

}  // namespace spinfin::studies
