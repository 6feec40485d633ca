// The README's "What to run next" (issue 29): every command of its table is run, as written, on
// reduced copies where the full run takes minutes (fewer draws, a looser certificate target: the
// same files and the same kind of answer), into a scratch folder instead of results/; each
// answer is checked in the files it names. A command added to or changed in the table is run too.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

// The `spinfin ...` commands of the README's "What to run next" table, in order.
std::vector<std::string> next_commands() {
  const std::string readme = slurp(source_path("README.md"));
  const auto start = readme.find("## What to run next");
  const auto end = readme.find("\n## ", start + 1);
  EXPECT_NE(start, std::string::npos);
  const std::string section = readme.substr(start, end - start);
  std::vector<std::string> commands;
  const std::regex code("`(spinfin [^`]+)`");
  for (std::sregex_iterator it(section.begin(), section.end(), code), stop; it != stop; ++it) commands.push_back((*it)[1]);
  return commands;
}

// A copy of a configs/ study or optimization with its base made absolute and its size reduced.
std::string reduced_copy(const TempDir& dir, const std::string& relative) {
  json doc = json::parse(slurp(source_path(relative)));
  if (doc.contains("base") && doc["base"].is_string())
    doc["base"] = (fs::path(source_path(relative)).parent_path() / doc["base"].get<std::string>()).lexically_normal().string();
  if (doc.contains("design") && doc["design"].value("type", "") == "sobol") doc["design"]["samples"] = 8;
  if (doc.contains("chance")) {  // the certified sizing at a 20 % target: 0 of 40 fresh draws certify it
    for (json& c : doc["constraints"])
      if (c.contains("probability_max")) c["probability_max"] = 0.2;
    doc["samples"]["design"]["samples"] = 16;
    doc["chance"]["stages"] = json::array({16});
    doc["chance"]["certificate"]["samples"] = 40;
    doc["chance"]["certificate"]["max_samples"] = 120;
    doc["stop"]["max_evaluations"] = 3;
  }
  const std::string copy = dir / fs::path(relative).filename().string();
  write_text(copy, doc.dump());
  return copy;
}

TEST(ReadmeNext, EveryCommandRunsAndStatesItsAnswer) {
  TempDir dir("readme-next");
  const std::vector<std::string> commands = next_commands();
  ASSERT_GE(commands.size(), 6u) << "the table lost its commands";
  int answered = 0;
  for (std::string command : commands) {
    // results/NAME -> the scratch folder; configs/... studies and optimizations -> reduced copies.
    std::string scratch = dir.path().string();
    scratch += '/';
    command = std::regex_replace(command, std::regex("results/"), scratch);
    std::smatch m;
    if (std::regex_search(command, m, std::regex("configs/(studies|optimize)/[^ ]+\\.json")))
      command.replace(static_cast<std::size_t>(m.position(0)), static_cast<std::size_t>(m.length(0)), reduced_copy(dir, m.str(0)));
    std::string configs = " ";
    configs += source_path("configs/");
    command = std::regex_replace(command, std::regex(" configs/"), configs);
    const std::string args = command.substr(std::string("spinfin ").size());
    std::string line = args;
    if (args.rfind("study", 0) == 0 || args.rfind("optimize", 0) == 0) line += " --threads 2";
    const auto r = run_cli(line);
    ASSERT_EQ(r.exit_code, 0) << command << "\n" << r.err;
    const std::string out = args.substr(args.rfind(' ') + 1);
    if (args.rfind("fly", 0) == 0) {
      const json summary = json::parse(slurp(fs::path(out) / "summary.json"));
      EXPECT_TRUE(summary["lock_in"].get<bool>()) << "the README says the uncontrolled RVRTV locks in";
      EXPECT_EQ(summary["lock_in_status"], "ok");
      // The answer in words on the terminal, from the same summary.
      char at[32];
      std::snprintf(at, sizeof at, "%.2f s", summary["lock_in_time_s"].get<double>());
      EXPECT_THAT(r.err, HasSubstr(std::string("spinfin fly: locks in at ") + at));
      ++answered;
    } else if (args.rfind("plot", 0) == 0) {
      EXPECT_TRUE(fs::exists(fs::path(args.substr(5)) / "plot.png")) << command;
      ++answered;
    } else if (args.find("lock-in-sensitivity") != std::string::npos) {
      EXPECT_TRUE(fs::exists(fs::path(out) / "sensitivity.csv"));
      const json draws = json::parse(slurp(fs::path(out) / "most-likely-draws.json"));
      EXPECT_TRUE(draws.contains("lock_in"));
      ++answered;
    } else if (args.rfind("optimize", 0) == 0) {
      const json best = json::parse(slurp(fs::path(out) / "best.json"));
      EXPECT_TRUE(best["certificate"]["certified"].get<bool>()) << r.err;
      EXPECT_TRUE(best["certificate"].contains("most_likely_lock_in"));  // null when no fresh draw locks in
      EXPECT_THAT(r.err, HasSubstr("certified"));
      EXPECT_TRUE(fs::exists(fs::path(out) / "best-vehicle.json"));
      ++answered;
    } else if (args.rfind("study", 0) == 0) {
      EXPECT_TRUE(fs::exists(fs::path(out) / "results.csv"));
      EXPECT_THAT(r.err, ::testing::ContainsRegex("lock_in in [0-9]+ of [0-9]+ flights \\([0-9]+ decided in valid flow\\)"));
      ++answered;
    }
  }
  EXPECT_EQ(answered, static_cast<int>(commands.size()));
}

}  // namespace
}  // namespace spinfin::test
