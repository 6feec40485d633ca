// BM_StudyThroughputTables (issue 15 item 4): trajectories per second per core of a
// dispersion.json-like Monte Carlo on table aerodynamics: configs/scenarios/paper-blunt-fixed-cant.json
// (the paper's blunt cone, full nonlinear fin tables, control off, 60 s re-entry) with the
// asymmetries of configs/studies/dispersion.json: trim angle 1 +- 0.3 deg (truncated 0-2), trim
// plane roll uniform, CG offset 0.0024 +- 0.001 calibers, initial spin 3 +- 0.2 Hz; 16 samples,
// seed 2026. The tables are built once outside the timed loop (a study's shared cache after its
// first sample); each iteration flies the 16 samples on one thread through the study runner's
// batch entry (evaluate_batch), so items_per_second = trajectories / s / core.
// The scenario's integrator is what it ships (Fehlberg 7(8), tolerance 1e-6, 0.2 s step cap, the
// choice of docs/performance.md's integrator comparison); /1 is the same study on the setting
// it shipped before (Dormand-Prince 5(4), tolerance 1e-7, 0.01 s cap), for comparison.
// Reads the scenario relative to this source file: run from a build of this tree.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/design/design.hpp"
#include "studies/run/runner.hpp"
#include "studies/spec/spec.hpp"

namespace {

namespace st = spinfin::studies;
using nlohmann::json;

constexpr int kSamples = 16;

st::Study dispersion_on_tables(bool former_dopri5) {
  const std::filesystem::path dir = std::filesystem::path(__FILE__).parent_path() / "../../configs/scenarios";
  json base = json::parse(std::ifstream(dir / "paper-blunt-fixed-cant.json"));
  if (former_dopri5)
    base["integrator"].update({{"method", "dopri5"}, {"max_step_s", 0.01}, {"rel_tol", 1e-7}, {"abs_tol", 1e-7}});
  const json doc = {
      {"kind", "trajectory"},
      {"base", base},
      {"parameters",
       {{{"path", "vehicle.trim_angle_deg"},
         {"distribution", {{"type", "truncated_normal"}, {"mean", 1.0}, {"std", 0.3}, {"min", 0.0}, {"max", 2.0}}}},
        {{"path", "aero.trim_plane_roll_deg"}, {"distribution", {{"type", "uniform"}, {"min", 0.0}, {"max", 360.0}}}},
        {{"path", "vehicle.cg_offset_y_over_d"},
         {"distribution", {{"type", "normal"}, {"mean", 0.0024}, {"std", 0.001}}}},
        {{"path", "initial.spin_hz"}, {"distribution", {{"type", "normal"}, {"mean", 3.0}, {"std", 0.2}}}}}},
      {"design", {{"type", "monte_carlo"}, {"samples", kSamples}, {"seed", 2026}}}};
  st::ParseOptions options;
  options.base_dir = dir;  // the scenario's vehicle file is relative to it
  return st::parse_study(doc, options);
}

void BM_StudyThroughputTables(benchmark::State& state) {
  const st::Study study = dispersion_on_tables(state.range(0) == 1);
  const st::Design design(study);
  std::vector<json> samples;
  for (std::uint64_t i = 0; i < design.size(); ++i) samples.push_back(st::resolve_sample(study, design.sample(i)));
  st::SharedCache cache;
  (void)st::evaluate_batch(*study.evaluator, {samples.front()}, cache, 1);  // builds the tables
  std::size_t not_ok = 0;
  for (auto _ : state) {
    const std::vector<st::Row> rows = st::evaluate_batch(*study.evaluator, samples, cache, 1);
    not_ok = 0;
    for (const st::Row& r : rows) not_ok += r.status == spinfin::Status::ok ? 0 : 1;
    benchmark::DoNotOptimize(rows.data());
  }
  state.SetItemsProcessed(state.iterations() * kSamples);  // trajectories
  state.counters["not_ok"] = static_cast<double>(not_ok);
  state.SetLabel(state.range(0) == 1 ? "paper-blunt-fixed-cant x dispersion asymmetries, 1 thread, former dopri5 1e-7"
                                     : "paper-blunt-fixed-cant x dispersion asymmetries, 1 thread");
}
BENCHMARK(BM_StudyThroughputTables)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
