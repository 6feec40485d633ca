// Golden random designs (issue 11): the first samples of Monte Carlo, Latin-hypercube and sobol designs
// for fixed seeds, committed in tests/data/golden-designs.json. Every other design test checks
// properties (bounds, strata, moments) that a per-sample seed off by one, a changed stream
// domain or another permutation draw would still pass; this one pins the values themselves,
// bit for bit. A deliberate change of the draws is a new sampling scheme: bump kSamplingScheme
// (design.hpp) and rewrite the file with SPINFIN_WRITE_GOLDEN_DESIGNS=1 ./spinfin_tests
// --gtest_filter='GoldenDesigns*' (the test then fails once, saying so).
#include <cstdlib>
#include <fstream>
#include <tuple>

#include <gtest/gtest.h>

#include "studies/design/design.hpp"
#include "studies/spec/spec.hpp"
#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;

const std::string kGoldenFile = "tests/data/golden-designs.json";
constexpr std::uint64_t kFirst = 8;

// The designs pinned: every distribution type, the three random designs, two seeds.
std::vector<std::pair<std::string, json>> pinned_studies() {
  const json continuous = json::array(
      {{{"path", "mach"}, {"distribution", {{"type", "normal"}, {"mean", 6.0}, {"std", 1.0}}}},
       {{"path", "half_angle_deg"}, {"distribution", {{"type", "uniform"}, {"min", 5.0}, {"max", 30.0}}}},
       {{"path", "gamma"},
        {"distribution", {{"type", "truncated_normal"}, {"mean", 1.3}, {"std", 0.1}, {"min", 1.2}, {"max", 1.4}}}}});
  const json discrete = json::array(
      {{{"path", "mach"}, {"distribution", {{"type", "choice"}, {"values", {2, 3, 5}}, {"weights", {1, 2, 1}}}}},
       {{"path", "half_angle_deg"}, {"distribution", {{"type", "uniform"}, {"min", 5.0}, {"max", 30.0}}}}});
  std::vector<std::pair<std::string, json>> out;
  for (const char* type : {"monte_carlo", "latin_hypercube", "sobol"})
    for (const auto& [name, params, seed] :
         {std::tuple{"continuous", continuous, 2026}, std::tuple{"discrete", discrete, 1}})
      out.emplace_back(std::string(type) + " " + name,
                       json{{"kind", "cone"},
                            {"base", {{"mach", 5.0}, {"half_angle_deg", 10.0}}},
                            {"parameters", params},
                            {"design", {{"type", type}, {"samples", 64}, {"seed", seed}}}});
  return out;
}

// What the pinned designs draw today: the first kFirst samples, the last one, and the stream
// seeds (handed to evaluators) of the first four.
json current_draws() {
  json designs = json::array();
  for (const auto& [name, doc] : pinned_studies()) {
    const Design d(parse_study(doc));
    json first = json::array(), seeds = json::array();
    for (std::uint64_t i = 0; i < kFirst; ++i) first.push_back(d.sample(i));
    for (std::uint64_t i = 0; i < 4; ++i) seeds.push_back(d.stream_seed_of(i));
    designs.push_back({{"name", name}, {"study", doc}, {"first_samples", first},
                       {"last_sample", d.sample(d.size() - 1)}, {"stream_seeds", seeds}});
  }
  return {{"about", "First samples of random designs for fixed seeds; written by "
                    "tests/studies/design/test_golden_designs.cpp, do not edit by hand"},
          {"sampling_scheme", kSamplingScheme},
          {"designs", designs}};
}

TEST(GoldenDesigns, TheDrawsOfFixedSeedsAreTheCommittedOnes) {
  const json now = current_draws();
  if (std::getenv("SPINFIN_WRITE_GOLDEN_DESIGNS") != nullptr) {
    std::ofstream(test::source_path(kGoldenFile)) << now.dump(1) << '\n';
    FAIL() << "rewrote " << kGoldenFile << " (sampling scheme " << kSamplingScheme << "): review and commit it";
  }
  const json golden = json::parse(test::slurp(test::source_path(kGoldenFile)));
  ASSERT_EQ(golden.at("sampling_scheme"), kSamplingScheme)
      << "the committed draws are of another sampling scheme: regenerate them (see the top of this file)";
  ASSERT_EQ(golden.at("designs").size(), now["designs"].size());
  int compared = 0;
  for (std::size_t k = 0; k < now["designs"].size(); ++k) {
    const json& g = golden["designs"][k];
    const json& n = now["designs"][k];
    ASSERT_EQ(g.at("study"), n["study"]) << n["name"];
    for (const char* field : {"first_samples", "last_sample", "stream_seeds"}) {
      // Exact: JSON keeps every double to the last bit (shortest round-trip text).
      EXPECT_EQ(g.at(field), n[field]) << n["name"] << " " << field
                                       << " changed: a new sampling scheme (bump kSamplingScheme)";
      ++compared;
    }
  }
  EXPECT_EQ(compared, 6 * 3);  // six designs, three fields each
}

TEST(GoldenDesigns, TheyDifferBetweenSamplesAndSeeds) {
  // The committed values are draws, not constants: within a design and across seeds they move.
  const json now = current_draws();
  for (const json& d : now["designs"]) EXPECT_NE(d["first_samples"][0], d["first_samples"][1]) << d["name"];
  EXPECT_NE(now["designs"][0]["first_samples"], now["designs"][2]["first_samples"]);  // MC vs LHS
}

}  // namespace
}  // namespace spinfin::studies
