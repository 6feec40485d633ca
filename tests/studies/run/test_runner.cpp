// The scheduler: ordered, thread-count-independent rows; failures captured per row; the batch
// API; the shared cache builds each key once.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <thread>

#include <oneapi/tbb/parallel_for.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/units.hpp"
#include "engine/gas/taylor_maccoll.hpp"
#include "studies/output/csv.hpp"
#include "studies/run/runner.hpp"
#include "studies/run/shared_cache.hpp"
#include "studies/spec/spec.hpp"
#include "tests/studies/study_test_support.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;

struct StringSink final : LineSink {
  std::string text;
  std::uint64_t rows = 0, writes = 0;
  void write(std::string_view lines, std::uint64_t n) override { text.append(lines), rows += n, ++writes; }
};

Study sleep_study(int n, double fail_below) {
  test::enable_test_evaluators();
  return parse_study({{"kind", "sleep"},
                      {"base", {{"fail_below", fail_below}}},
                      {"parameters", {{{"path", "x"}, {"range", {{"from", 0}, {"to", n - 1}, {"step", 1}}}}}}});
}

std::string run_to_string(const Study& s, int threads, std::uint64_t chunk = 0) {
  StringSink sink;
  NullProgress p;
  RunOptions o;
  o.threads = threads;
  o.chunk = chunk;
  run_samples(s, 0, 2000, o, sink, p);
  return sink.text;
}

TEST(StudiesRunner, RowsAreInIndexOrderAndIndependentOfThreadsAndChunks) {
  const Study s = sleep_study(2000, 100.0);  // samples x < 100 throw: failures interleaved with rows
  const std::string one = run_to_string(s, 1);
  EXPECT_EQ(run_to_string(s, 2), one);
  EXPECT_EQ(run_to_string(s, 8), one);
  EXPECT_EQ(run_to_string(s, 2, 1), one);
  EXPECT_EQ(run_to_string(s, 3, 7), one);
  // Row k is sample k with x = k, x_squared = k^2 and x_above = k > 0 (the evaluator's definition).
  std::size_t pos = 0, k = 0;
  while (pos < one.size()) {
    const std::size_t eol = one.find('\n', pos);
    const std::string line = one.substr(pos, eol - pos);
    const std::string head = std::to_string(k) + "," + std::to_string(k) + ",";
    if (k < 100) EXPECT_EQ(line, head + ",,error,\"x below fail_below, as requested\"");  // message quoted: it has a comma
    else EXPECT_EQ(line, head + std::to_string(k * k) + ",true,ok,");
    pos = eol + 1, ++k;
  }
  EXPECT_EQ(k, 2000u);
}

TEST(StudiesRunner, ResumeCountsTheFailuresOfTheEarlierRunToo) {
  // 300 samples, x < 100 fail: a run, a cut to its first 150 rows (a crash), a resume, and a
  // resume of the complete folder all report the same 100 rows that are not ok.
  const Study s = sleep_study(300, 100.0);
  test::TempDir dir("runner-resume-count");
  RunOptions o;
  o.out_dir = dir.path() / "out";
  NullProgress p;
  EXPECT_EQ(run_study(s, o, p).not_ok, 100u);
  const std::filesystem::path csv = o.out_dir / "results.csv";
  std::ifstream in(csv);
  std::string text, line;
  for (int k = 0; k <= 150 && std::getline(in, line); ++k) text += line + "\n";  // header + 150 rows
  in.close();
  test::write_text(csv, text);
  o.resume = true;
  const RunSummary partial = run_study(s, o, p);
  EXPECT_EQ(partial.resumed, 150u);
  EXPECT_EQ(partial.evaluated, 150u);
  EXPECT_EQ(partial.not_ok, 100u);
  const RunSummary complete = run_study(s, o, p);
  EXPECT_EQ(complete.evaluated, 0u);
  EXPECT_EQ(complete.not_ok, 100u);
}

// The cancel hook (the Python module's Ctrl-C): set from the progress sink after the first
// rows, the run stops early with Interrupted, results.csv is a prefix of the complete run's, and
// a resume gives the uninterrupted run's bytes.
TEST(StudiesRunner, CancelStopsWithAPrefixThatResumesToTheSameBytes) {
  const Study s = sleep_study(2000, 100.0);
  test::TempDir dir("runner-cancel");
  RunOptions whole;
  whole.out_dir = dir.path() / "whole";
  whole.threads = 2;
  NullProgress quiet;
  run_study(s, whole, quiet);
  const std::string expected = test::slurp(whole.out_dir / "results.csv");

  std::atomic<bool> cancel{false};
  struct CancelAfterFirstRows final : ProgressSink {
    std::atomic<bool>& flag;
    explicit CancelAfterFirstRows(std::atomic<bool>& f) : flag(f) {}
    void update(std::uint64_t done, std::uint64_t) override {
      if (done > 0) flag.store(true);
    }
  } canceller(cancel);
  RunOptions cut = whole;
  cut.out_dir = dir.path() / "cut";
  cut.chunk = 10;  // many chunks, so the cancel lands well before the end
  cut.cancel = &cancel;
  EXPECT_THROW(run_study(s, cut, canceller), Interrupted);
  const std::string prefix = test::slurp(cut.out_dir / "results.csv");
  ASSERT_LT(prefix.size(), expected.size());
  ASSERT_GT(prefix.size(), expected.find('\n') + 1);  // rows beyond the header were kept
  EXPECT_EQ(expected.substr(0, prefix.size()), prefix);
  EXPECT_EQ(prefix.back(), '\n');  // whole lines only

  cut.cancel = nullptr;
  cut.resume = true;
  const RunSummary resumed = run_study(s, cut, quiet);
  EXPECT_GT(resumed.resumed, 0u);
  EXPECT_EQ(test::slurp(cut.out_dir / "results.csv"), expected);
}

TEST(StudiesRunner, CsvFieldHonoursQuotes) {
  EXPECT_EQ(csv_field("3,a,\"x, \"\"y\"\"\",ok,", 2), "\"x, \"\"y\"\"\"");
  EXPECT_EQ(csv_field("3,a,\"x, y\",ok,", 3), "ok");
  EXPECT_EQ(csv_field("3,a", 5), "");
}

TEST(StudiesRunner, FailuresAreCountedNotFatal) {
  const Study s = sleep_study(2000, 100.0);
  StringSink sink;
  NullProgress p;
  const RunSummary r = run_samples(s, 0, 2000, {}, sink, p);
  EXPECT_EQ(r.evaluated, 2000u);
  EXPECT_EQ(r.not_ok, 100u);  // x = 0..99 are below fail_below
  EXPECT_EQ(sink.rows, 2000u);
}

TEST(StudiesRunner, BatchApiReturnsRowsInOrderWithPhysicsStatuses) {
  const Study s = parse_study(json::parse(R"({"kind": "cone",
    "parameters": [{"path": "mach", "values": [7]}, {"path": "half_angle_deg", "values": [10]}]})"));
  std::vector<json> samples;
  for (double h : {10.0, 20.0, 60.0}) samples.push_back({{"mach", 7.0}, {"half_angle_deg", h}});
  samples.push_back({{"mach", 0.5}, {"half_angle_deg", 10.0}});  // subsonic: the engine throws
  SharedCache cache;
  const auto rows = evaluate_batch(*s.evaluator, samples, cache, 2);
  ASSERT_EQ(rows.size(), 4u);
  // Independent check: the same engine call made directly (the batch must not alter results).
  const gas::ConeFlow direct = gas::taylor_maccoll(7.0, deg_to_rad(20.0));
  EXPECT_EQ(rows[1].values[0], rad_to_deg(direct.shock_angle));
  EXPECT_EQ(rows[0].status, Status::ok);
  EXPECT_EQ(rows[2].status, Status::detached);  // 60 deg is above the Mach 7 detachment angle (~57 deg, NACA 1135 chart 5)
  EXPECT_EQ(rows[3].status, Status::error);
  EXPECT_FALSE(rows[3].message.empty());
}

TEST(StudiesRunner, SharedCacheBuildsEachKeyOnceUnderContention) {
  SharedCache cache;
  std::atomic<int> builds{0};
  std::atomic<long> sum{0};
  tbb::parallel_for(0, 4000, [&](int i) {
    const std::uint64_t key = cache_key("table", json{{"geometry", i % 4}});
    auto t = cache.get_or_build<int>(key, [&] {
      ++builds;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      return i % 4;
    });
    sum += *t;
  });
  EXPECT_EQ(builds.load(), 4);                   // one build per distinct geometry
  EXPECT_EQ(sum.load(), 1000L * (0 + 1 + 2 + 3));  // every caller saw its own geometry's value
  EXPECT_EQ(cache.size(), 4u);
}

TEST(StudiesRunner, SharedCacheRetriesAfterAFailedBuild) {
  SharedCache cache;
  EXPECT_THROW(cache.get_or_build<int>(1, []() -> int { throw std::runtime_error("no"); }), std::runtime_error);
  EXPECT_EQ(*cache.get_or_build<int>(1, [] { return 5; }), 5);
}

TEST(StudiesRunner, CsvNumbersAreShortestRoundTripAndNeverNan) {
  std::string s;
  append_number(s, 0.1);
  s += '|';
  append_number(s, std::numeric_limits<double>::infinity());
  s += '|';
  append_number(s, -0.0);
  s += '|';
  append_number(s, 1.0 / 3.0);
  s += '|';
  append_number(s, 1e6);
  s += '|';
  append_number(s, 2.5e-7);
  s += '|';
  append_number(s, 1e300);
  // Shortest text that parses back to the same double; integral values below 1e15 as integers.
  EXPECT_EQ(s, "0.1||0|0.3333333333333333|1000000|2.5e-07|1e+300");
}

}  // namespace
}  // namespace spinfin::studies
