// BM_FlyProcess (issue 15 item 5): what one `spinfin fly SCENARIO --out DIR` does after parsing its
// command line, in process: load the scenario, set up the atmosphere and aerodynamics, fly while
// writing trajectory.csv, then summary.json (atomically, as the CLI does) into a temporary
// folder; process_ms against fly_ms, a bare fly() of the same scenario. Beside
// BM_Trajectory / BM_TrajectoryTables (integration only) it shows what the rest of the process
// costs. Table aerodynamics read the fin and body tables from a cache folder warmed before the
// timed loop (as a second `spinfin fly` with the default --cache-dir). Paths from this source
// file: run from a build of this tree.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <span>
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

// One fly process on `name`, as the CLI does it (trajectory.csv streamed while the flight runs,
// studies::FlightOutputStream, in the default arena); the counters say what it flew.
void fly_process(benchmark::State& state, const char* name) {
  const fs::path out = fs::temp_directory_path() / ("spinfin_bench_fly_" + std::to_string(::getpid()));
  const fs::path cache = out / "cache";
  fs::create_directories(out);
  using clock = std::chrono::steady_clock;
  const auto seconds = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  // Wall time summed over the iterations: the whole process; its set-up (scenario, atmosphere,
  // tables); its outputs' tail after the flight (the last pieces, summary.json, the fsyncs and
  // renames); and the same scenario's bare fly() (no output) timed alone in each iteration, the
  // measure of the target process <= 2 x fly().
  double fly_s = 0.0, process_s = 0.0, setup_s = 0.0, write_s = 0.0;
  spinfin::flight::FlightResult r;
  auto once = [&] {
    const auto start = clock::now();
    const spinfin::studies::FlightScenario s = spinfin::studies::load_flight_scenario(scenario_path(name).string());
    const auto atmosphere = spinfin::studies::make_atmosphere(s.atmosphere);
    const auto aero = spinfin::studies::make_aero(s, cache.string(), 1);
    const auto fly_start = clock::now();
    spinfin::studies::FlightOutputStream stream(out);
    r = spinfin::flight::fly(s.config, *aero, *atmosphere, {},
                             [&stream](std::span<const spinfin::flight::TrajectoryRow> rows) { stream.add(rows); });
    const auto tail_start = clock::now();
    stream.finish(r, s);
    const auto end = clock::now();
    setup_s += seconds(start, fly_start);
    write_s += seconds(tail_start, end);
    process_s += seconds(start, end);
    const auto bare_start = clock::now();
    const spinfin::flight::FlightResult bare = spinfin::flight::fly(s.config, *aero, *atmosphere);
    fly_s += seconds(bare_start, clock::now());
    benchmark::DoNotOptimize(bare.summary.peak_alpha);
  };
  once();  // warms the table cache
  fly_s = process_s = setup_s = write_s = 0.0;
  for (auto _ : state) {  // an iteration's time is the process and the bare flight: read process_ms
    once();
    benchmark::DoNotOptimize(r.summary.peak_alpha);
  }
  state.counters["process_ms"] = benchmark::Counter(1e3 * process_s, benchmark::Counter::kAvgIterations);
  state.counters["fly_ms"] = benchmark::Counter(1e3 * fly_s, benchmark::Counter::kAvgIterations);
  state.counters["setup_ms"] = benchmark::Counter(1e3 * setup_s, benchmark::Counter::kAvgIterations);
  state.counters["write_tail_ms"] = benchmark::Counter(1e3 * write_s, benchmark::Counter::kAvgIterations);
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

// BM_FlyProcessScenario/NAME: the same for every shipped scenario (the target is on all of them).
const bool kEveryScenario = [] {
  for (const char* name : {"linear-reentry-demo.json", "linear-reentry-fixed-cant.json", "paper-blunt-fixed-cant.json",
                           "paper-four-fin.json", "paper-two-fin-linear.json", "paper-two-fin-nonlinear.json",
                           "rvrtv-controlled.json", "rvrtv-uncontrolled.json"})
    benchmark::RegisterBenchmark((std::string("BM_FlyProcessScenario/") + name).c_str(),
                                 [name](benchmark::State& state) { fly_process(state, name); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(5);
  return true;
}();

}  // namespace
