// DIR/provenance.json (tools/spinfin/provenance.hpp): each run of study / fly / merge into a
// folder adds one entry saying the command line, when, how long, on which machine and with how
// many threads; the results themselves stay byte-identical whatever the machine or thread count.
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

std::string host() {
  char buf[256] = {};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

void expect_run(const json& run, const std::string& command_part, int threads) {
  EXPECT_NE(run["command"].get<std::string>().find(command_part), std::string::npos) << run.dump();
  EXPECT_EQ(run["command"].get<std::string>().rfind("spinfin ", 0), 0u) << run.dump();
  EXPECT_EQ(run["host"], host());
  EXPECT_GE(run["cores"].get<int>(), 1);
  EXPECT_EQ(run["threads"], threads);
  EXPECT_EQ(run["exit_code"], 0);
  EXPECT_EQ(run["spinfin_version"], "0.1.0");
  // ISO 8601 UTC, in order (they compare as text), and a wall time no longer than the span.
  const std::string started = run["started_utc"], finished = run["finished_utc"];
  ASSERT_EQ(started.size(), 20u) << started;
  EXPECT_EQ(started.back(), 'Z');
  EXPECT_LE(started, finished);
  EXPECT_GE(run["wall_s"].get<double>(), 0.0);
  EXPECT_LT(run["wall_s"].get<double>(), 600.0);
}

TEST(CliProvenance, EachRunIntoAFolderAddsOneEntryAndTheResultsDoNotDependOnIt) {
  TempDir dir("provenance");
  const std::string study = source_path("configs/studies/default.json");
  ASSERT_EQ(run_cli("study " + study + " --quiet --threads 1 --out " + (dir / "a")).exit_code, 0);
  ASSERT_EQ(run_cli("study " + study + " --quiet --threads 2 --out " + (dir / "b")).exit_code, 0);
  const json a = json::parse(slurp(dir.path() / "a/provenance.json"));
  ASSERT_EQ(a["runs"].size(), 1u) << a.dump(1);
  expect_run(a["runs"][0], "study " + study + " --quiet --threads 1 --out " + (dir / "a"), 1);
  EXPECT_EQ(json::parse(slurp(dir.path() / "b/provenance.json"))["runs"][0]["threads"], 2);
  for (const char* f : {"results.csv", "study.json"}) EXPECT_EQ(slurp(dir.path() / "a" / f), slurp(dir.path() / "b" / f)) << f;

  // A resumed run adds its entry after the first.
  ASSERT_EQ(run_cli("study " + study + " --quiet --resume --out " + (dir / "a")).exit_code, 0);
  const json resumed = json::parse(slurp(dir.path() / "a/provenance.json"));
  ASSERT_EQ(resumed["runs"].size(), 2u);
  EXPECT_EQ(resumed["runs"][0], a["runs"][0]);
  expect_run(resumed["runs"][1], "--resume", 0);

  // A damaged file is started anew, not a failed run.
  write_text(dir.path() / "b/provenance.json", "{not json");
  ASSERT_EQ(run_cli("study " + study + " --quiet --resume --out " + (dir / "b")).exit_code, 0);
  EXPECT_EQ(json::parse(slurp(dir.path() / "b/provenance.json"))["runs"].size(), 1u);

  // The folder's report shows the runs.
  ASSERT_EQ(run_cli("report " + (dir / "a") + " --out " + (dir / "a.html")).exit_code, 0);
  const std::string page = slurp(dir.path() / "a.html");
  EXPECT_NE(page.find("Runs (provenance.json)"), std::string::npos);
  EXPECT_NE(page.find(resumed["runs"][1]["started_utc"].get<std::string>()), std::string::npos);
  EXPECT_NE(page.find("<td>" + host() + "</td>"), std::string::npos);

  // A flight records its own.
  ASSERT_EQ(run_cli("fly " + source_path("configs/scenarios/linear-reentry-demo.json") + " --out " + (dir / "fly")).exit_code, 0);
  expect_run(json::parse(slurp(dir.path() / "fly/provenance.json"))["runs"][0], "fly ", 0);
}

}  // namespace
}  // namespace spinfin::test
