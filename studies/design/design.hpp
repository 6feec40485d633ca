#pragma once
// A study's design expanded lazily into samples: sample(i) gives the parameter values of sample
// i from i alone (plus small precomputed tables), so a 10^6-sample grid needs no 10^6-row table
// and a sample's values never depend on the thread, shard or resume point that asks for it.
//
//   grid            full factorial, the last parameter varying fastest (row-major order)
//   zip             sample i takes the i-th value of every parameter (equal-length lists)
//   one_at_a_time   sample 0 is the centre (every parameter at its nominal); then each
//                   parameter in turn takes each of its values != nominal, the others nominal
//   latin_hypercube N samples; per dimension the N equal-probability strata are each hit once
//                   (a random permutation per dimension), jittered uniformly inside the stratum,
//                   mapped through the distribution's inverse CDF
//   monte_carlo     N independent draws; sample i uses its own stream (seed, i)
#include <cstdint>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/spec/spec.hpp"

namespace spinfin::studies {

// The sampling scheme: everything that maps (study, seed, index) to a sample's values (the
// design orders above, random.hpp's SplitMix64 seeding and stream domains, mt19937_64, the
// 53-bit uniforms, the Lemire draw of the LHS permutations, the inverse CDFs). Recorded in
// study.json; resume and merge refuse a folder drawn by another scheme, since its rows would mix
// two sample sets. The first samples of each random design are committed as test data
// (tests/data/golden-designs.json): a change to any of the above fails that test, and must come
// with a new scheme number and regenerated draws. Folders written before the number was
// recorded were drawn by scheme 1.
inline constexpr int kSamplingScheme = 1;

// Stream domains (random.hpp stream_seed): values of a sample, LHS permutation of a dimension.
inline constexpr std::uint64_t kSampleDomain = 0x5a4d'504c'4553ULL;  // "SAMPLES"
inline constexpr std::uint64_t kLhsDomain = 0x4c48'5350'4552ULL;     // "LHSPER"

class Design {
 public:
  explicit Design(const Study& study);
  std::uint64_t size() const { return size_; }
  std::vector<nlohmann::json> sample(std::uint64_t index) const;
  // Seed of sample i's own stream (also handed to the evaluator via SampleContext).
  std::uint64_t stream_seed_of(std::uint64_t index) const;

 private:
  std::vector<Parameter> params_;  // copies: a Design may outlive the Study it came from
  DesignSpec spec_;
  std::uint64_t size_ = 0;
  std::vector<std::vector<std::uint32_t>> lhs_strata_;         // [dimension][sample] -> stratum
  std::vector<std::pair<std::size_t, std::size_t>> oat_steps_;  // sample-1 -> (parameter, value)
};

}  // namespace spinfin::studies
