// trajectory.csv written while the flight runs (issue 15): fly()'s row sink hands each row over
// once, in order, soon after it is sampled (also inside a resonance stretch, whose roll balance
// is filled as its evaluations come), and FlightOutputStream writes the same bytes as the
// serial text of the whole flight, whatever the thread count and however the rows arrive.
// Second methods: the flight's own rows (FlightResult::rows), trajectory_csv of the result, and
// flight_summary_json.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include <oneapi/tbb/task_arena.h>
#include <unistd.h>

#include "engine/flight/fly.hpp"
#include "studies/scenario/flight_output.hpp"
#include "studies/scenario/flight_scenario.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::studies {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// linear-reentry-fixed-cant locks in: 6 s in resonance, the roll balance evaluated throughout.
FlightScenario locking_scenario() {
  return load_flight_scenario(test::source_path("configs/scenarios/linear-reentry-fixed-cant.json"));
}

TEST(FlightRowSink, EveryRowOnceInOrderSoonAfterItIsSampled) {
  const FlightScenario s = locking_scenario();
  const auto atmosphere = make_atmosphere(s.atmosphere);
  const auto aero = make_aero(s, "", 1);
  std::vector<flight::TrajectoryRow> sunk;
  double now = 0.0, worst_lag = 0.0;
  std::size_t calls = 0, calls_in_band = 0;
  const flight::FlightResult r = flight::fly(
      s.config, *aero, *atmosphere, [&](double t) { now = t; },
      [&](std::span<const flight::TrajectoryRow> rows) {
        ++calls;
        if (rows.back().roll_balance.evaluated) ++calls_in_band;
        worst_lag = std::max(worst_lag, now - rows.front().time_s);  // the row that waited longest
        sunk.insert(sunk.end(), rows.begin(), rows.end());
      });
  ASSERT_TRUE(r.summary.lock_in);
  ASSERT_EQ(sunk.size(), r.rows.size());
  flight::FlightResult copy;
  copy.rows = sunk;
  EXPECT_EQ(trajectory_csv(copy), trajectory_csv(r));  // every cell, roll balance included
  EXPECT_GT(calls, 1000u);  // about one per step, not one at the end
  // Inside the stretch rows wait at most one roll-balance interval (40 ms) and a step (10 ms).
  EXPECT_GT(calls_in_band, 100u);
  EXPECT_LT(worst_lag, 0.06);
}

TEST(FlightOutputStream, TheSameBytesOnAnyThreadCountAndAnyArrival) {
  const FlightScenario s = locking_scenario();
  const auto atmosphere = make_atmosphere(s.atmosphere);
  const auto aero = make_aero(s, "", 1);
  const flight::FlightResult r = flight::fly(s.config, *aero, *atmosphere);
  const std::string csv = trajectory_csv(r), summary = flight_summary_json(r, s).dump(2) + "\n";
  ASSERT_GT(r.rows.size(), 10000u);
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("spinfin_output_stream_" + std::to_string(::getpid()));
  for (const int threads : {1, 2, 4})
    for (const std::size_t chunk : {std::size_t{1}, std::size_t{37}, std::size_t{5000}, r.rows.size()}) {
      const std::filesystem::path dir = root / (std::to_string(threads) + "-" + std::to_string(chunk));
      std::filesystem::create_directories(dir);
      tbb::task_arena arena(threads);
      arena.execute([&] {
        FlightOutputStream out(dir);
        for (std::size_t k = 0; k < r.rows.size(); k += chunk)
          out.add(std::span<const flight::TrajectoryRow>(r.rows).subspan(k, std::min(chunk, r.rows.size() - k)));
        out.finish(r, s);
      });
      EXPECT_EQ(slurp(dir / "trajectory.csv"), csv) << threads << " threads, chunks of " << chunk;
      EXPECT_EQ(slurp(dir / "summary.json"), summary) << threads << " threads, chunks of " << chunk;
      for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".tmp");
    }
  std::filesystem::remove_all(root);
}

TEST(FlightOutputStream, UnfinishedLeavesTheFolderAsItWas) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("spinfin_output_unfinished_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::vector<flight::TrajectoryRow> rows(1000);  // five pieces, formatted while it is destroyed
  tbb::task_arena arena(2);
  arena.execute([&] {
    FlightOutputStream out(dir);
    for (std::size_t k = 0; k < rows.size(); k += 100)
      out.add(std::span<const flight::TrajectoryRow>(rows).subspan(k, 100));
  });  // e.g. the flight threw: no trajectory.csv, no temporary file
  EXPECT_TRUE(std::filesystem::is_empty(dir));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace spinfin::studies
