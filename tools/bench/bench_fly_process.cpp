// BM_FlyProcess (issue 15 item 5): what one `spinfin fly SCENARIO --out DIR` does after parsing its
// command line, in process: load the scenario, set up the atmosphere and aerodynamics, fly, write
// trajectory.csv + summary.json (atomically, as the CLI does) into a temporary folder. Beside
// BM_Trajectory / BM_TrajectoryTables (integration only) it shows what the rest of the process
// costs. Table aerodynamics read the fin and body tables from a cache folder warmed before the
// timed loop (as a second `spinfin fly` with the default --cache-dir). Paths from this source
// file: run from a build of this tree.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "engine/flight/fly.hpp"
#include "studies/scenario/flight_output.hpp"
#include "studies/scenario/flight_scenario.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scenario_path(const char* name) {
  return fs::path(__FILE__).parent_path() / "../../configs/scenarios" / name;
}

// One fly process on `name`; the counters say what it flew.
void fly_process(benchmark::State& state, const char* name) {
  const fs::path out = fs::temp_directory_path() / ("spinfin_bench_fly_" + std::to_string(::getpid()));
  const fs::path cache = out / "cache";
  fs::create_directories(out);
  using clock = std::chrono::steady_clock;
  // Wall time of the whole process, of fly() alone, of the set-up before it (scenario, atmosphere,
  // tables) and of the outputs after it, summed over the iterations.
  double fly_s = 0.0, process_s = 0.0, setup_s = 0.0, write_s = 0.0;
  auto once = [&] {
    const auto start = clock::now();
    const spinfin::studies::FlightScenario s = spinfin::studies::load_flight_scenario(scenario_path(name).string());
    const auto atmosphere = spinfin::studies::make_atmosphere(s.atmosphere);
    const auto aero = spinfin::studies::make_aero(s, cache.string(), 1);
    const auto fly_start = clock::now();
    const spinfin::flight::FlightResult r = spinfin::flight::fly(s.config, *aero, *atmosphere);
    const auto write_start = clock::now();
    spinfin::studies::write_flight_outputs(out, r, s);
    const auto end = clock::now();
    setup_s += std::chrono::duration<double>(fly_start - start).count();
    fly_s += std::chrono::duration<double>(write_start - fly_start).count();
    write_s += std::chrono::duration<double>(end - write_start).count();
    process_s += std::chrono::duration<double>(end - start).count();
    return r;
  };
  spinfin::flight::FlightResult r = once();  // warms the table cache
  fly_s = process_s = setup_s = write_s = 0.0;
  for (auto _ : state) {
    r = once();
    benchmark::DoNotOptimize(r.summary.peak_alpha);
  }
  // The same scenario's fly() (integration, rows, roll balance) timed inside each process: the
  // issue-15 target is process <= 2 x fly.
  state.counters["fly_ms"] = benchmark::Counter(1e3 * fly_s, benchmark::Counter::kAvgIterations);
  state.counters["setup_ms"] = benchmark::Counter(1e3 * setup_s, benchmark::Counter::kAvgIterations);
  state.counters["write_ms"] = benchmark::Counter(1e3 * write_s, benchmark::Counter::kAvgIterations);
  state.counters["process_per_fly"] = fly_s > 0.0 ? process_s / fly_s : 0.0;
  state.counters["rows"] = static_cast<double>(r.rows.size());
  state.counters["rhs"] = static_cast<double>(r.rhs_evaluations);
  state.SetLabel(name);
  fs::remove_all(out);
}

void BM_FlyProcess(benchmark::State& state) { fly_process(state, "linear-reentry-demo.json"); }
BENCHMARK(BM_FlyProcess)->Unit(benchmark::kMillisecond);

void BM_FlyProcessTables(benchmark::State& state) { fly_process(state, "paper-blunt-fixed-cant.json"); }
BENCHMARK(BM_FlyProcessTables)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
