// Study engine benchmarks (issue 6 target: per-evaluation scheduling + writing overhead < 5 us).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "studies/output/output_dir.hpp"
#include "studies/run/distributed.hpp"
#include "studies/run/runner.hpp"
#include "studies/run/thread_channel.hpp"
#include "studies/spec/spec.hpp"

namespace {

using nlohmann::json;
namespace st = spinfin::studies;

// A study of the test-only trivial evaluator (x -> x^2, no sleep): all the time measured is the
// engine's own per-sample work (design value, sample document, task scheduling, safe evaluation,
// CSV formatting, ordered write + flush).
st::Study trivial_study(std::int64_t samples) {
  ::setenv("SPINFIN_TEST_EVALUATORS", "1", 1);
  return st::parse_study({{"kind", "sleep"},
                          {"parameters", {{{"path", "x"}, {"range", {{"from", 0}, {"to", samples - 1}, {"step", 1}}}}}}});
}

// Whole `run_study` of `rows` rows into a real output folder (results.csv on disk), timed per row.
void time_run_study(benchmark::State& state, const st::Study& study, int threads, std::int64_t rows) {
  const auto dir = std::filesystem::temp_directory_path() / ("spinfin-bench-" + std::to_string(::getpid()));
  st::NullProgress quiet;
  st::RunOptions o;
  o.threads = threads;
  o.out_dir = dir;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(dir);
    state.ResumeTiming();
    benchmark::DoNotOptimize(st::run_study(study, o, quiet));
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * rows);  // time per row = 1 / items_per_second
}

// The engine's own overhead per evaluation (the trivial evaluator).
void BM_StudyOverhead(benchmark::State& state) {
  time_run_study(state, trivial_study(state.range(0)), static_cast<int>(state.range(1)), state.range(0));
}
BENCHMARK(BM_StudyOverhead)->Args({100000, 1})->Args({100000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

// The random designs' own cost (issue 28): a whole run_study of the Ishigami function (about
// 50 ns an evaluation) over 5 parameters, 140,000 rows, as Monte Carlo (arg 0) or as a sobol
// design of 20,000 base points (arg 1, the same row count): the difference per row is what the
// Sobol' points cost against per-row streams; sensitivity.csv (1000 bootstrap resamples) is
// included in the sobol run.
void BM_StudyOverheadRandomDesign(benchmark::State& state) {
  const bool sobol = state.range(0) == 1;
  json params = json::array();
  for (const char* p : {"x1", "x2", "x3", "a", "b"})
    params.push_back({{"path", p}, {"distribution", {{"type", "uniform"}, {"min", -3.14}, {"max", 3.14}}}});
  const st::Study study = st::parse_study({{"kind", "ishigami"}, {"parameters", params},
                                           {"design", {{"type", sobol ? "sobol" : "monte_carlo"},
                                                       {"samples", sobol ? 20000 : 140000}, {"seed", 1}}}});
  time_run_study(state, study, 1, 140000);
}
BENCHMARK(BM_StudyOverheadRandomDesign)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The batch API an optimizer uses: evaluate prepared sample documents, rows in memory.
void BM_EvaluateBatch(benchmark::State& state) {
  const st::Study study = trivial_study(1);
  std::vector<json> samples;
  for (int i = 0; i < 1000; ++i) samples.push_back({{"x", i}});
  st::SharedCache cache;
  for (auto _ : state) benchmark::DoNotOptimize(st::evaluate_batch(*study.evaluator, samples, cache, 2));
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_EvaluateBatch)->UseRealTime();

// The distributed runner (issue 16) on R in-process ranks (threads; rank 0 the master, R - 1
// workers of one thread each), trivial evaluations: the master-worker scheduling overhead per
// sample is the time per item of R = 2 (one worker) minus BM_StudyOverhead/100000/1's. Over MPI
// the exchange adds the messages' latency per chunk (tools/bench/mpi_scale.sh).
void BM_DistributedStudyOverhead(benchmark::State& state) {
  const std::int64_t n = 100000;
  const int ranks = static_cast<int>(state.range(0));
  const st::Study study = trivial_study(n);
  const auto dir = std::filesystem::temp_directory_path() / ("spinfin-bench-mpi-" + std::to_string(::getpid()));
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(dir);
    state.ResumeTiming();
    st::ThreadHub hub(ranks);
    std::vector<std::thread> pool;
    for (int r = 0; r < ranks; ++r)
      pool.emplace_back([&, r] {
        st::ThreadChannel channel(hub, r);
        st::RunOptions o;
        o.threads = 1;
        o.out_dir = dir;
        st::NullProgress quiet;
        benchmark::DoNotOptimize(st::run_study_distributed(study, o, quiet, channel));
      });
    for (auto& t : pool) t.join();
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_DistributedStudyOverhead)->Arg(2)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
