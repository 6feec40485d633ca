// Bounded memory (issue 13 item 7): the shared cache's byte cap drops the least recently used
// tables (a caller still holding one keeps it), rebuilds them when asked again, and the rows do
// not change; a study over the initial cant of a control-off table scenario sizes the fin
// table's cant grid to the study's cant range, so every sampled cant flies on one table.
#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/units.hpp"
#include "studies/run/runner.hpp"
#include "studies/run/shared_cache.hpp"
#include "studies/scenario/flight_scenario.hpp"
#include "studies/spec/spec.hpp"
#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;

struct Blob {
  std::vector<char> data;
  std::size_t bytes() const { return data.size(); }
};

TEST(StudiesBoundedCache, ByteCapDropsTheLeastRecentlyUsedAndRebuildsOnDemand) {
  SharedCache cache(250);  // room for two 100-byte blobs
  int builds = 0;
  const auto get = [&](int key) {
    return cache.get_or_build<Blob>(static_cast<std::uint64_t>(key), [&] {
      ++builds;
      return Blob{std::vector<char>(100, static_cast<char>(key))};
    });
  };
  const auto held = get(1);
  get(2);
  get(1);  // 1 is now more recent than 2
  EXPECT_EQ(builds, 2);
  get(3);  // 300 bytes > 250: the least recently used (2) goes
  CacheStats s = cache.stats();
  EXPECT_EQ(s.evictions, 1u);
  EXPECT_EQ(s.bytes, 200u);
  EXPECT_EQ(s.peak_bytes, 300u);
  EXPECT_EQ(s.byte_cap, 250u);
  get(1);
  EXPECT_EQ(builds, 3) << "1 was kept";
  get(2);
  EXPECT_EQ(builds, 4) << "2 was dropped and is built again";
  EXPECT_EQ(cache.stats().evictions, 2u);  // and 3 (least recent now) went for it
  get(1);
  EXPECT_EQ(cache.stats().evictions, 2u);
  EXPECT_EQ(held->data.front(), 1) << "a table held by a caller lives on whatever the cache drops";
  // One object larger than the cap stays (it is the one being used); the others go.
  SharedCache tiny(10);
  tiny.get_or_build<Blob>(1, [] { return Blob{std::vector<char>(100)}; });
  tiny.get_or_build<Blob>(2, [] { return Blob{std::vector<char>(100)}; });
  EXPECT_EQ(tiny.stats().evictions, 1u);
  EXPECT_EQ(tiny.size(), 1u);
  // No cap: nothing is dropped; objects without bytes() count their own size.
  SharedCache open(0);
  for (int k = 0; k < 100; ++k) open.get_or_build<int>(static_cast<std::uint64_t>(k), [k] { return k; });
  EXPECT_EQ(open.stats().evictions, 0u);
  EXPECT_EQ(open.stats().bytes, 100 * sizeof(int));
}

// The paper's blunt cone with the control off (its cant limit 8 deg), small table grids.
json cant_study(const json& cant_parameter) {
  return {{"kind", "trajectory"},
          {"base", test::source_path("configs/scenarios/paper-blunt-fixed-cant.json")},
          {"parameters", {cant_parameter}},
          {"design", {{"type", "monte_carlo"}, {"samples", 6}, {"seed", 5}}}};
}

TEST(StudiesBoundedCache, ACantStudySizesTheFinTableToItsCantRange) {
  const json uniform = {{"path", "initial.cant_deg"}, {"distribution", {{"type", "uniform"}, {"min", 0.5}, {"max", 6}}}};
  const Study s = parse_study(cant_study(uniform));
  EXPECT_EQ(s.base["aero"]["cant_max_deg"], 6.0) << "control off: the study's range, not each sample's cant";
  // Every sample's scenario then has the same cant grid: [-6, 6] deg in the scenario's 5 nodes.
  const FlightScenario a = parse_flight_scenario(resolve_sample(s, {0.7}));
  const FlightScenario b = parse_flight_scenario(resolve_sample(s, {5.9}));
  EXPECT_EQ(a.tables.fin_grid.cant, b.tables.fin_grid.cant);
  EXPECT_DOUBLE_EQ(a.tables.fin_grid.cant.back(), deg_to_rad(6.0));
  EXPECT_EQ(a.tables.fin_grid.cant.size(), 5u);
  // A normal reaches |mean| + 6 std; a list its largest |value|; a range below the base's own
  // grid (initial cant 1 deg) keeps the base's.
  const json normal = {{"path", "initial.cant_deg"}, {"distribution", {{"type", "normal"}, {"mean", 2}, {"std", 0.5}}}};
  EXPECT_EQ(parse_study(cant_study(normal)).base["aero"]["cant_max_deg"], 5.0);
  json list = cant_study({{"path", "initial.cant_deg"}, {"values", {-7, 2}}});
  list["design"] = {{"type", "grid"}};
  EXPECT_EQ(parse_study(list).base["aero"]["cant_max_deg"], 7.0);
  const json small = {{"path", "initial.cant_deg"}, {"distribution", {{"type", "uniform"}, {"min", 0.1}, {"max", 0.5}}}};
  EXPECT_EQ(parse_study(cant_study(small)).base["aero"]["cant_max_deg"], 1.0);
  // A study that does not vary the cant, or a scenario that names its grid, is left alone.
  const json trim = {{"path", "vehicle.trim_angle_deg"}, {"distribution", {{"type", "uniform"}, {"min", 0}, {"max", 1}}}};
  EXPECT_FALSE(parse_study(cant_study(trim)).base["aero"].contains("cant_max_deg"));
  // The resolved study (study.json) parses back to itself: `spinfin sample` and merge rebuild it.
  EXPECT_EQ(parse_study(s.resolved).hash, s.hash);
}

TEST(StudiesBoundedCache, SampledCantsFlyOnOneFinTable) {
  json doc = cant_study({{"path", "initial.cant_deg"}, {"distribution", {{"type", "uniform"}, {"min", 0.5}, {"max", 6}}}});
  // Small grids and a short flight: the test counts tables, not physics.
  json base = parse_study(doc).base;
  base["aero"].erase("cant_max_deg");
  base["aero"].update({{"mach_nodes", 2}, {"roll_nodes", 8}, {"alpha_max_deg", 10.0}});
  base["stop"]["max_time_s"] = 0.5;
  doc["base"] = base;
  const Study s = parse_study(doc);
  struct Discard final : LineSink {
    void write(std::string_view, std::uint64_t) override {}
  } sink;
  NullProgress progress;
  const RunSummary r = run_samples(s, 0, 6, RunOptions{}, sink, progress);
  // Six cants, one body table and one fin table (before: a fin table per sampled cant). The
  // shared surface-flow and cone inputs are built once per vehicle too.
  const RunSummary one = run_samples(s, 0, 1, RunOptions{}, sink, progress);
  EXPECT_EQ(r.cache.builds, one.cache.builds);
  EXPECT_EQ(r.cache.peak_bytes, one.cache.peak_bytes);
  EXPECT_GT(r.cache.peak_bytes, 10000u) << "the tables report their size";
}

TEST(StudiesBoundedCache, CappedRunsWriteTheSameRowsAndANoteInStudyJson) {
  test::TempDir dir("bounded-cache");
  // Four vehicles (bluntness) x two incidences: a surface-flow model per vehicle in the cache.
  test::write_text(dir.path() / "s.json", R"({"kind": "fins", "base": {"mach": 8, "alpha_deg": 2,
    "vehicle": {"half_angle_deg": 10, "base_radius_m": 0.2, "bluntness": 0.1, "cg_from_nose_calibers": 1.2,
                "fins": [{"roll_deg": 0, "movable": true, "area_fraction": 0.01, "roll_arm_calibers": 0.5}]}},
    "parameters": [{"path": "vehicle.bluntness", "values": [0.05, 0.1, 0.2, 0.25]}, {"path": "alpha_deg", "values": [2, 4]}]})");
  ASSERT_EQ(test::run_cli("study " + (dir / "s.json") + " --quiet --threads 1 --out " + (dir / "open")).exit_code, 0);
  const auto capped = test::run_cli("study " + (dir / "s.json") + " --quiet --threads 2 --cache-cap-mb 1e-6 --out " + (dir / "capped"));
  ASSERT_EQ(capped.exit_code, 0) << capped.err;
  EXPECT_EQ(test::slurp(dir.path() / "capped/results.csv"), test::slurp(dir.path() / "open/results.csv"));
  const json open = json::parse(test::slurp(dir.path() / "open/study.json"));
  const json note = json::parse(test::slurp(dir.path() / "capped/study.json"));
  EXPECT_FALSE(open.contains("cache")) << "no note when nothing was dropped";
  ASSERT_TRUE(note.contains("cache"));
  EXPECT_GT(note["cache"]["evictions"].get<int>(), 0);
  EXPECT_EQ(note["cache"]["byte_cap"], 1);
  EXPECT_THAT(note["cache"]["note"].get<std::string>(), ::testing::HasSubstr("byte cap"));
  EXPECT_EQ(note["study_hash"], open["study_hash"]);
  // A capped folder resumes as its own study.
  EXPECT_EQ(test::run_cli("study " + (dir / "s.json") + " --quiet --resume --out " + (dir / "capped")).exit_code, 0);
}

}  // namespace
}  // namespace spinfin::studies
