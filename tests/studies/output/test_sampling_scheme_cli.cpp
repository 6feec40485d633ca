// study.json records the sampling scheme (design.hpp kSamplingScheme); `study --resume` and
// `merge` refuse a folder drawn by another scheme (its rows and the new ones would be two sample
// sets under one study hash), and accept folders written before the scheme was recorded.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "studies/design/design.hpp"
#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;
using nlohmann::json;

const char* kMonteCarlo = R"({"kind": "cone", "base": {"half_angle_deg": 10},
  "design": {"type": "monte_carlo", "samples": 40, "seed": 7},
  "parameters": [{"path": "mach", "distribution": {"type": "uniform", "min": 2, "max": 6}}]})";

// Rewrites DIR/study.json with `edit` applied.
template <class Edit>
void edit_record(const std::string& dir, Edit edit) {
  json record = json::parse(slurp(dir + "/study.json"));
  edit(record);
  write_text(dir + "/study.json", record.dump(2) + "\n");
}

TEST(SamplingScheme, StudyJsonRecordsItAndResumeRefusesAnother) {
  TempDir dir("scheme-resume");
  write_text(dir.path() / "s.json", kMonteCarlo);
  ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --out " + (dir / "out")).exit_code, 0);
  EXPECT_EQ(json::parse(slurp(dir.path() / "out/study.json")).at("sampling_scheme"), studies::kSamplingScheme);
  const std::string rows = slurp(dir.path() / "out/results.csv");

  edit_record(dir / "out", [](json& record) { record["sampling_scheme"] = studies::kSamplingScheme + 1; });
  const auto r = run_cli("study " + (dir / "s.json") + " --quiet --resume --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("holds samples drawn by sampling scheme " + std::to_string(studies::kSamplingScheme + 1) +
                               ", this spinfin draws scheme " + std::to_string(studies::kSamplingScheme)));
  EXPECT_THAT(r.err, HasSubstr("would mix two sample sets"));
  EXPECT_EQ(slurp(dir.path() / "out/results.csv"), rows);  // untouched

  // A folder from before the scheme was recorded was drawn by scheme 1: it resumes.
  edit_record(dir / "out", [](json& record) { record.erase("sampling_scheme"); });
  const auto old = run_cli("study " + (dir / "s.json") + " --quiet --resume --out " + (dir / "out"));
  EXPECT_EQ(old.exit_code, studies::kSamplingScheme == 1 ? 0 : 2) << old.err;
}

TEST(SamplingScheme, MergeRefusesAShardOfAnotherScheme) {
  TempDir dir("scheme-merge");
  write_text(dir.path() / "s.json", kMonteCarlo);
  for (const std::string shard : {"0", "1"}) {
    const std::string args = "study " + (dir / "s.json") + " --quiet --shard " + shard + "/2 --out " + (dir / "p") + shard;
    ASSERT_EQ(run_cli(args).exit_code, 0);
  }
  edit_record(dir / "p1", [](json& record) { record["sampling_scheme"] = studies::kSamplingScheme + 1; });
  const auto r = run_cli("merge " + (dir / "p0") + " " + (dir / "p1") + " --out " + (dir / "m"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(dir / "p1"));
  EXPECT_THAT(r.err, HasSubstr("sampling scheme " + std::to_string(studies::kSamplingScheme + 1)));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "m"));
}

}  // namespace
}  // namespace spinfin::test
