#include "studies/optimize/run_worst_case.hpp"

#include <cmath>
#include <cstdio>

#include "studies/design/design.hpp"
#include "studies/optimize/answer_text.hpp"
#include "studies/optimize/best_design.hpp"
#include "studies/optimize/stages_observer.hpp"
#include "studies/optimize/study_problem.hpp"
#include "studies/optimize/worst_case_search.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/spec/hash.hpp"

namespace spinfin::studies {

namespace {

using Json = nlohmann::ordered_json;

Json draw_json(const OptimizationSpec& spec, const WorstDraw& w) {
  Json j = {{"margin", std::isfinite(w.margin) ? Json(w.margin) : Json(nullptr)}, {"found_by", w.found_by},
            {"parameters", Json::object()}, {"outputs", Json::object()}};
  for (std::size_t p = 0; p < spec.samples->parameters.size(); ++p)
    j["parameters"][spec.samples->parameters[p].column] = Json::parse(w.values[p].dump());
  const auto outputs = spec.evaluator->outputs();
  for (std::size_t k = 0; k < outputs.size(); ++k)
    j["outputs"][outputs[k].name] = std::isfinite(w.row.values[k]) ? Json(w.row.values[k]) : Json(nullptr);
  j["status"] = status_name(w.row.status);
  return j;
}

std::string values_text(const OptimizationSpec& spec, const WorstDraw& w) {
  std::string t;
  for (std::size_t p = 0; p < w.values.size(); ++p) {
    const std::string& name = spec.samples->parameters[p].column;
    t += (p ? ", " : "") + name + " = " + w.values[p].dump();
    if (const std::string u = unit_of(name); !u.empty()) t += " " + u;
  }
  return t;
}

}  // namespace

OptimizeSummary run_worst_case_optimization(const OptimizationSpec& spec, const OptimizeOptions& options,
                                            OptimizeProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const OutputLock lock = OutputLock::folder(options.out_dir);
  const WorstCaseSettings& wc = *spec.worst_case;
  const OptimizerSettings& s = spec.settings;
  SampleDraws scenarios;
  {
    const Design design(*spec.samples);
    for (std::uint64_t i = 0; i < design.size(); ++i) scenarios.values.push_back(design.sample(i));
  }
  const auto problem_of = [&](const SampleDraws& d) {
    SampleDraws w = d;
    w.weights.assign(w.values.size(), 1.0 / static_cast<double>(w.values.size()));
    w.tail.assign(w.values.size(), false);
    return std::make_shared<const StudyProblem>(spec, options.threads, options.batches,
                                                std::make_shared<const ChanceStage>(ChanceStage{w, 0}));
  };
  auto problem = problem_of(scenarios);
  HistoryLayout layout = history_layout(s, problem->metric_names(), "", spec.case_values);
  layout.stages = true;
  OptimizationFolder folder(options.out_dir, hash_text(spec.hash), layout);
  const std::vector<Record> earlier = folder.prepare(options.resume, optimization_record(spec, layout.columns(), nullptr));
  EvaluationCache cache, earlier_cache;
  for (const Record& r : earlier) {
    cache.insert(evaluation_key(r.case_index, stage_key(spec, r.stage), r.x), r.result);
    earlier_cache.insert(evaluation_key(r.case_index, stage_key(spec, r.stage), r.x), r.result);
  }
  progress.start((s.multistart.starts + wc.max_iterations - 1) * s.stop.max_evaluations, earlier.size());
  StagesObserver observer(spec, folder, earlier_cache, progress);

  Json rounds = Json::array();
  OptimizationTrace trace;
  std::optional<Record> best;
  std::vector<WorstDraw> worst;  // per worst-case constraint, of the last round's design
  std::uint64_t inner_flights = 0;
  bool feasible = false, passed = false;
  for (std::uint64_t round = 0; round < wc.max_iterations; ++round) {
    OptimizerSettings settings = s;
    if (best) {
      settings.multistart.starts = 1;
      for (std::size_t i = 0; i < best->x.size(); ++i) settings.variables[i].initial = best->x[i];
    }
    observer.begin_stage(round, settings.multistart.starts);
    trace = run_multistart(*problem, settings, cache, {options.threads, stage_key(spec, round)}, observer);
    best = best_record(trace, settings, 0);
    if (!best) break;
    feasible = best->assessment.feasible;
    const nlohmann::json candidate = candidate_document(spec, 0, best->x);
    worst.clear();
    Json r = {{"round", round}, {"scenarios", scenarios.values.size()}, {"feasible_over_scenarios", feasible},
              {"variables", Json::object()}, {"objective", best->assessment.objective}, {"worst", Json::array()}};
    for (std::size_t i = 0; i < best->x.size(); ++i) r["variables"][s.variables[i].name] = best->x[i];
    bool violated = false;
    for (const MetricBound& b : s.constraints) {
      if (!spec.terms[b.metric].worst_case) continue;
      const WorstCaseResult found = search_worst_draw(spec, candidate, b, options.threads);
      inner_flights += found.flights;
      worst.push_back(found.worst);
      Json wj = draw_json(spec, found.worst);
      wj["constraint"] = spec.terms[b.metric].column;
      wj["flights"] = found.flights;
      r["worst"].push_back(wj);
      const bool bad = !(found.worst.margin / b.scale >= -s.constraint_tolerance);
      if (bad) violated = true, scenarios.values.push_back(found.worst.values);
    }
    rounds.push_back(r);
    if (!feasible) break;  // no design passes even the scenarios: none passes the box
    if (!violated) {
      passed = true;
      break;
    }
    problem = problem_of(scenarios);
  }
  progress.finish(observer.done(), observer.replayed(), observer.best());

  std::string note;
  if (!best) note = "every evaluation failed (see the messages in history.csv)";
  else if (!feasible)
    note = "no design satisfies every constraint over the " + std::to_string(scenarios.values.size() - worst.size()) +
           " scenarios of round " + std::to_string(rounds.size() - 1) +
           " (part of the tolerance box), so none passes the box within the bounds: \"best\" is the least violating design, "
           "\"worst_draw\" its worst draw of the box";
  else if (!passed)
    note = "the worst-case loop ended after " + std::to_string(wc.max_iterations) + " rounds (worst_case.max_iterations) "
           "with the design still violated at its worst draw of the box";
  Json bestj = best_json(spec, *problem, trace, nullptr);
  Json wj = {{"passed", passed}, {"rounds", rounds}, {"worst_draw", Json::array()}, {"inner_flights", inner_flights},
             {"method", "cutting-plane loop: corners of the box and a Latin-hypercube screen, then LN_BOBYQA local "
                        "searches from the worst screened draws"}};
  for (const WorstDraw& w : worst) wj["worst_draw"].push_back(draw_json(spec, w));
  bestj["worst_case"] = wj;
  bestj["passed_worst_case"] = passed;
  if (!note.empty()) bestj["note"] = note;

  Json record = optimization_record(spec, layout.columns(), nullptr);
  record["complete"] = true;
  record["rounds"] = rounds;
  record["samples"] = Json::array();
  for (const auto& v : scenarios.values) record["samples"].push_back(draw_json(*spec.samples, v));
  folder.write_together(staged_run_files(spec, layout, observer.per_start(), bestj, record, trace, feasible));

  OptimizeSummary summary;
  summary.evaluations = observer.done();
  summary.replayed = observer.replayed();
  summary.feasible = feasible;
  summary.certified = passed;
  summary.verdict = passed ? "design passing the worst case of the box" : "design NOT passing the worst case of the box";
  if (best) summary.best_objective = best->assessment.objective;
  summary.answer = answer_lines(spec, best, nullptr);
  std::size_t k = 0;
  for (const MetricBound& b : s.constraints) {
    if (!spec.terms[b.metric].worst_case || k >= worst.size()) continue;
    const WorstDraw& w = worst[k++];
    char bound[32], margin[32];
    std::snprintf(bound, sizeof bound, "%g", b.bound);
    std::snprintf(margin, sizeof margin, "%.6g", w.margin);
    summary.answer.push_back("worst draw of the box for " + spec.terms[b.metric].output + (b.lower ? " >= " : " <= ") + bound +
                             ": margin " + (std::isfinite(w.margin) ? margin : "none") +
                             " at " + values_text(spec, w) + " (" + w.found_by + ")");
  }
  summary.answer.push_back(passed ? "worst case over the tolerance box: passed" : "worst case over the tolerance box: NOT passed");
  if (!note.empty()) summary.answer.push_back(note);
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace spinfin::studies
