// The README's "What to run next" (issue 29): every command of its table is run, as written, on
// reduced copies where the full run takes minutes (fewer draws, a looser certificate target: the
// same files and the same kind of answer), into a scratch folder instead of results/; each
// answer is checked in the files it names. A command added to or changed in the table is run too.
#include <cstdio>
#include <filesystem>
#include <fstream>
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
  // Every `...` span that starts with "spinfin " (no std::regex: GCC 12 warns inside <regex> at -O1).
  std::vector<std::string> commands;
  for (std::size_t open = section.find('`'); open != std::string::npos;) {
    const std::size_t close = section.find('`', open + 1);
    if (close == std::string::npos) break;
    const std::string code = section.substr(open + 1, close - open - 1);
    if (code.rfind("spinfin ", 0) == 0) commands.push_back(code);
    open = section.find('`', close + 1);
  }
  return commands;
}

// `text` with every `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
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
    command = replaced(command, "results/", scratch);
    for (const char* kind : {"configs/studies/", "configs/optimize/"}) {
      const std::size_t at = command.find(kind);
      if (at == std::string::npos) continue;
      const std::size_t end = command.find(' ', at);
      const std::string file = command.substr(at, end - at);
      command.replace(at, file.size(), reduced_copy(dir, file));
    }
    std::string configs = " ";
    configs += source_path("configs/");
    command = replaced(command, " configs/", configs);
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
      EXPECT_THAT(r.err, HasSubstr("lock_in in "));
      EXPECT_THAT(r.err, HasSubstr(" flights ("));
      EXPECT_THAT(r.err, HasSubstr(" decided in valid flow)"));
      ++answered;
    }
  }
  EXPECT_EQ(answered, static_cast<int>(commands.size()));
}

}  // namespace
}  // namespace spinfin::test
