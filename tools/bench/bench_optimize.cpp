// Optimizer benchmarks (issue 14 targets): configs/optimize/fin-sizing.json (two variables x 16
// asymmetry samples on RVRTV) on 2 threads, and its evaluation throughput (trajectories per
// second) against a plain batch of the same trajectories through the study runner, within 10%.
// Reads the file relative to this source file: run from a build of this tree. One iteration
// each (an optimization is a minute): repeat the command to see the spread.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <optional>

#include "studies/design/design.hpp"
#include "studies/optimize/multistart.hpp"
#include "studies/optimize/optimization_spec.hpp"
#include "studies/optimize/study_problem.hpp"
#include "studies/run/runner.hpp"

namespace {

namespace st = spinfin::studies;

constexpr int kThreads = 2;

const st::OptimizationSpec& fin_sizing() {
  static const st::OptimizationSpec spec = st::load_optimization(
      std::filesystem::path(__FILE__).parent_path() / "../../configs/optimize/fin-sizing.json");
  return spec;
}

// The whole optimization as `spinfin optimize --threads 2` runs it, without the output files.
st::OptimizationTrace optimize_fin_sizing(st::EvaluationCache& cache) {
  const st::OptimizationSpec& spec = fin_sizing();
  const st::StudyProblem problem(spec, kThreads);
  st::OptimizationObserver quiet;
  return st::run_multistart(problem, spec.settings, cache, {kThreads, spec.sample_seed()}, quiet);
}

// The trace of the last BM_OptimizeFinSizing, so the study benchmark replays its candidates
// without optimizing again (computed here when that benchmark was filtered out).
std::optional<st::OptimizationTrace>& last_trace() {
  static std::optional<st::OptimizationTrace> trace;
  return trace;
}

void BM_OptimizeFinSizing(benchmark::State& state) {
  const st::OptimizationSpec& spec = fin_sizing();
  std::uint64_t evaluations = 0, computed = 0;
  for (auto _ : state) {
    st::EvaluationCache cache;
    last_trace() = optimize_fin_sizing(cache);
    evaluations = 0;
    for (const auto& r : last_trace()->records) evaluations += r.size();
    computed = cache.size();  // distinct candidates: a point NLopt revisits costs nothing
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["candidates_computed"] = static_cast<double>(computed);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(computed * spec.sample_count()));
  state.SetLabel("items: trajectories computed");
}
BENCHMARK(BM_OptimizeFinSizing)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

// The same trajectories (every distinct candidate the optimization computed x the 16 samples)
// as one batch through the study runner: what a plain study of them costs, table builds included.
void BM_StudyFinSizingTrajectories(benchmark::State& state) {
  const st::OptimizationSpec& spec = fin_sizing();
  if (!last_trace()) {
    st::EvaluationCache cache;
    last_trace() = optimize_fin_sizing(cache);
  }
  const st::Design design(*spec.samples);
  std::vector<nlohmann::json> docs;
  st::EvaluationCache seen;
  for (const auto& records : last_trace()->records)
    for (const auto& r : records) {
      const auto key = st::evaluation_key(r.case_index, 0, r.x);
      if (seen.find(key)) continue;
      seen.insert(key, r.result);
      const nlohmann::json candidate = st::candidate_document(spec, r.case_index, r.x);
      for (std::uint64_t i = 0; i < design.size(); ++i) docs.push_back(st::resolve_sample(*spec.samples, design.sample(i), candidate));
    }
  for (auto _ : state) {
    st::SharedCache tables;
    benchmark::DoNotOptimize(st::evaluate_batch(*spec.evaluator, docs, tables, kThreads, spec.sample_seed()));
  }
  state.counters["candidates"] = static_cast<double>(seen.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(docs.size()));
  state.SetLabel("items: trajectories");
}
BENCHMARK(BM_StudyFinSizingTrajectories)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
