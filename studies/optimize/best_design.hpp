#pragma once
// The end-of-run documents: best.json (the best feasible design of each case and overall: its
// variables, objective, constraints, metrics, and over the sample set how many samples locked in
// with the Wilson interval of that probability, and the worst sample's row), best-vehicle.json
// and best-scenario.json (the design as files spinfin reads again), and the starts' part of
// optimization.json.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/optimize/history.hpp"
#include "studies/optimize/multistart.hpp"
#include "studies/optimize/study_problem.hpp"

namespace spinfin::studies {

inline constexpr const char* kFreshSamplesFile = "fresh-samples.csv";

// The best feasible design flown over the fresh sample set (samples.fresh_design: the same
// parameters, another seed): DIR/fresh-samples.csv (the rows a study of that set on the best
// design writes) and its summary (how many locked in, with the Wilson interval).
struct FreshCheck {
  std::string csv;
  nlohmann::ordered_json summary;
};
std::optional<FreshCheck> fresh_check(const OptimizationSpec& spec, const OptimizationTrace& trace, int threads,
                                      const BatchRunner& batches = {});

// One draw of the sample set as optimization.json records it: {column: value} per parameter.
nlohmann::ordered_json draw_json(const Study& set, const std::vector<nlohmann::json>& values);

// The files a run in stages (chance constraints, worst case) writes at its end: history.csv,
// best.json, optimization.json and, with a feasible design, best-vehicle.json / best-scenario.json.
std::vector<std::pair<std::string, std::string>> staged_run_files(const OptimizationSpec& spec, const HistoryLayout& layout,
                                                                  const std::vector<std::vector<Record>>& per_start,
                                                                  const nlohmann::ordered_json& best,
                                                                  const nlohmann::ordered_json& record,
                                                                  const OptimizationTrace& trace, bool feasible);

// best.json; with `fresh`, its "fresh_samples" and whether the fresh set's lock-in probability
// lies within the Wilson interval of the optimized set's.
nlohmann::ordered_json best_json(const OptimizationSpec& spec, const StudyProblem& problem, const OptimizationTrace& trace,
                                 const FreshCheck* fresh = nullptr);

// (file name, text) of best-vehicle.json and best-scenario.json for the overall best design;
// empty when there is no feasible design or the kind's documents are not vehicles / scenarios.
std::vector<std::pair<std::string, std::string>> best_design_files(const OptimizationSpec& spec,
                                                                   const OptimizationTrace& trace);

// optimization.json: version, hash, the resolved optimization, the history columns, each start's
// seeds, the sample set's seed and its frozen draws; with `trace`, how each start ended and
// "complete": true.
nlohmann::ordered_json optimization_record(const OptimizationSpec& spec, const std::vector<std::string>& columns,
                                           const OptimizationTrace* trace);

// The overall best record (best of the cases' bests), if any evaluation has values.
std::optional<Record> overall_best(const OptimizationSpec& spec, const OptimizationTrace& trace);

}  // namespace spinfin::studies
