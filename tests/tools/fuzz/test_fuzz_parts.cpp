// The fuzz driver's parts (tools/fuzz): a driver that never mutates, always mutates the same way
// or judges every outcome "fine" would run green forever, so each is checked here.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <stdexcept>

#include "tools/fuzz/cli_mutator.hpp"
#include "tools/fuzz/json_mutator.hpp"
#include "tools/fuzz/verdict.hpp"

namespace spinfin::fuzz {
namespace {

const nlohmann::ordered_json kSeed = nlohmann::ordered_json::parse(R"({
  "kind": "cone", "base": {"mach": 6, "half_angle_deg": 10},
  "parameters": [{"path": "mach", "values": [2, 4, 8]}], "design": {"type": "grid"}})");

TEST(JsonMutator, SameSeedSameMutantsAndTheyDiffer) {
  std::mt19937_64 a(5), b(5), c(6);
  std::set<std::string> texts;
  for (int i = 0; i < 200; ++i) {
    const Mutant ma = mutate_json(kSeed, a), mb = mutate_json(kSeed, b);
    EXPECT_EQ(ma.text, mb.text) << i;  // deterministic
    EXPECT_FALSE(ma.edits.empty());
    texts.insert(ma.text);
  }
  EXPECT_GT(texts.size(), 150u) << "the mutants repeat: the generator does not reach the mutator";
  EXPECT_NE(mutate_json(kSeed, c).text, mutate_json(kSeed, a).text);
}

TEST(JsonMutator, ReachesEveryKindOfDamage) {
  // Each kind that broke a reader in issue 11 must come up within a few hundred mutants.
  std::mt19937_64 rng(1);
  bool deep = false, huge_number = false, file_ref = false, long_string = false, torn = false, removed = false;
  for (int i = 0; i < 600; ++i) {
    const Mutant m = mutate_json(kSeed, rng);
    deep |= m.text.find("[[[[[[[[[[") != std::string::npos || m.text.find(R"({"a":{"a":{"a":)") != std::string::npos;
    huge_number |= m.text.find("1e+308") != std::string::npos || m.text.find("18446744073709551615") != std::string::npos;
    file_ref |= m.text.find("\"$file\"") != std::string::npos;
    long_string |= m.text.size() > 60000;
    for (const auto& e : m.edits) {
      torn |= e.rfind("text cut", 0) == 0 || e.rfind("1e999", 0) == 0;
      removed |= e.find("removed") != std::string::npos;
    }
  }
  EXPECT_TRUE(deep);
  EXPECT_TRUE(huge_number);
  EXPECT_TRUE(file_ref);
  EXPECT_TRUE(long_string);
  EXPECT_TRUE(torn);
  EXPECT_TRUE(removed);
}

TEST(CliMutator, DrawsInsideNearTheBoundsAndOutside) {
  const NumericOption mach{"--mach", 1.00000001, 100};
  const CommandSeed seed{"cone", {mach}};
  std::mt19937_64 rng(3);
  int inside = 0, outside = 0, junk = 0, near_lo = 0;
  for (int i = 0; i < 400; ++i) {
    const std::string args = mutate_command(seed, rng);
    const auto at = args.find("--mach ");
    if (at == std::string::npos) continue;
    const std::string v = args.substr(at + 7);
    try {
      std::size_t used = 0;
      const double x = std::stod(v, &used);
      if (used != v.size()) { ++junk; continue; }
      (x >= mach.lo && x <= mach.hi ? inside : outside) += 1;
      near_lo += x >= mach.lo && x < mach.lo + 1e-3;
    } catch (const std::exception&) {
      ++junk;
    }
  }
  EXPECT_GT(inside, 200);
  EXPECT_GT(outside, 10);
  EXPECT_GT(junk, 10);
  EXPECT_GT(near_lo, 10) << "values next to the lower bound (where Taylor-Maccoll hung) are not drawn";
}

TEST(Verdict, ReaderOutcomes) {
  EXPECT_EQ(judge_reader([] {}).verdict, Verdict::accepted);
  EXPECT_EQ(judge_reader([] { throw std::invalid_argument("/mach: 0 is not in [1, 100]"); }).verdict, Verdict::rejected);
  // The exit-1 class of issue 11: library exceptions that are not input errors.
  EXPECT_EQ(judge_reader([] { throw std::out_of_range("vector"); }).verdict, Verdict::failed);
  EXPECT_EQ(judge_reader([] { throw std::bad_alloc(); }).verdict, Verdict::failed);
  EXPECT_EQ(judge_reader([] { throw 3; }).verdict, Verdict::failed);
  EXPECT_EQ(judge_reader([] { throw std::invalid_argument(""); }).verdict, Verdict::failed);
}

TEST(Verdict, CommandOutcomes) {
  EXPECT_EQ(judge_command(0, R"({"mach": 2, "status": "ok"})", "").verdict, Verdict::accepted);
  EXPECT_EQ(judge_command(2, "", "spinfin: error: --mach: 0 is not in [1, 100]\n").verdict, Verdict::rejected);
  // A null (NaN printed by nlohmann) under status ok: the expansion bug of issue 11.
  EXPECT_EQ(judge_command(0, R"({"pressure_ratio": null, "status": "ok"})", "").verdict, Verdict::failed);
  EXPECT_EQ(judge_command(0, R"({"pressure_ratio": null, "status": "vacuum_limit"})", "").verdict, Verdict::accepted);
  EXPECT_EQ(judge_command(0, R"({"rows": [{"x": 1}, {"x": null}]})", "").verdict, Verdict::failed);
  // `fins` prints "planform": null for a fin without a planform: absent, not non-finite.
  EXPECT_EQ(judge_command(0, R"({"fins": [{"planform": null}], "status": "ok"})", "").verdict, Verdict::accepted);
  EXPECT_EQ(judge_command(0, R"({"fins": [{"local_mach": null}], "status": "ok"})", "").verdict, Verdict::failed);
  EXPECT_EQ(judge_command(1, "", "spinfin: error: toms748: a and b out of order\n").verdict, Verdict::failed);
  EXPECT_EQ(judge_command(137, "", "").verdict, Verdict::failed);  // killed by the timeout: a hang
  EXPECT_EQ(judge_command(2, "{}", "spinfin: error: x\n").verdict, Verdict::failed);
  EXPECT_EQ(judge_command(2, "", "spinfin: error: x\nmore\n").verdict, Verdict::failed);
  EXPECT_EQ(judge_command(2, "", "spinfin: error: " + std::string(5000, 'k') + "\n").verdict, Verdict::failed);
  EXPECT_EQ(judge_command(0, "not json", "").verdict, Verdict::failed);
}

}  // namespace
}  // namespace spinfin::fuzz
