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
//   sobol           the Saltelli scheme of Sobol' indices: N base points of a Sobol' sequence in
//                   2 d dimensions (boost::random::sobol, Joe & Kuo direction numbers, the point
//                   j + 1: the sequence's zero point skipped, each dimension scrambled by a random
//                   digital shift of the seed), its first d coordinates the matrix A, the last d
//                   B. Base point j gives the d + 2 consecutive samples j (d + 2) + r: r = 0 is A_j,
//                   r = 1 is B_j, r = 2 + i is A_j with parameter i taken from B_j (A_B^(i)).
//
// Nested (Study::inner): sample i is outer point i / M at inner sample i % M (M inner samples),
// so the rows of one outer point are consecutive. The inner set is its own SampleSet with its
// own stream domains: its draws depend on the inner seed and index only, the same for every
// outer point (common random numbers), and never coincide with outer draws of the same seed.
#include <cstdint>
#include <memory>
#include <optional>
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

// Stream domains (random.hpp stream_seed): values of a sample, LHS permutation of a dimension;
// the inner set of a nested design uses them xor kInnerDomain.
inline constexpr std::uint64_t kSampleDomain = 0x5a4d'504c'4553ULL;  // "SAMPLES"
inline constexpr std::uint64_t kLhsDomain = 0x4c48'5350'4552ULL;     // "LHSPER"
inline constexpr std::uint64_t kInnerDomain = 0x494e'4e45'5200ULL;   // "INNER"
inline constexpr std::uint64_t kSobolDomain = 0x534f'424f'4c00ULL;   // "SOBOL": the digital shifts

// The samples of one parameter list under one design spec (one level of a design).
class SampleSet {
 public:
  SampleSet(std::vector<Parameter> params, const DesignSpec& spec, std::uint64_t domain_salt = 0);
  std::uint64_t size() const { return size_; }
  std::vector<nlohmann::json> sample(std::uint64_t index) const;
  std::uint64_t stream_seed_of(std::uint64_t index) const;

 private:
  std::vector<Parameter> params_;  // copies: a SampleSet may outlive the Study it came from
  DesignSpec spec_;
  std::uint64_t salt_ = 0;
  std::uint64_t size_ = 0;
  std::vector<std::vector<std::uint32_t>> lhs_strata_;         // [dimension][sample] -> stratum
  std::vector<std::pair<std::size_t, std::size_t>> oat_steps_;  // sample-1 -> (parameter, value)
  struct SobolPoints;                                           // sobol: the sequence and its shifts
  std::shared_ptr<const SobolPoints> sobol_;
};

// sobol designs: which matrix row r (0 <= r < d + 2) of a base point takes parameter i from.
inline bool sobol_row_takes_b(std::uint64_t row, std::size_t parameter) { return row == 1 || row == 2 + parameter; }

class Design {
 public:
  explicit Design(const Study& study);
  std::uint64_t size() const { return outer_.size() * inner_size(); }
  // Values of every sample parameter (Study::sample_parameters order: outer, then inner).
  std::vector<nlohmann::json> sample(std::uint64_t index) const;
  // Seed of sample i's own stream (also handed to the evaluator via SampleContext): the inner
  // sample's when nested, so any randomness of the evaluation is common to the outer points too.
  std::uint64_t stream_seed_of(std::uint64_t index) const;

  bool nested() const { return inner_.has_value(); }
  std::uint64_t outer_size() const { return outer_.size(); }
  std::uint64_t inner_size() const { return inner_ ? inner_->size() : 1; }
  // (outer point, inner sample) of sample i; (i, 0) when not nested.
  std::pair<std::uint64_t, std::uint64_t> split(std::uint64_t index) const {
    return {index / inner_size(), index % inner_size()};
  }
  const SampleSet& outer() const { return outer_; }
  const std::optional<SampleSet>& inner() const { return inner_; }

 private:
  SampleSet outer_;
  std::optional<SampleSet> inner_;
};

// The documents of one outer point of a nested study over its frozen inner set: `outer_doc` (the
// base with the outer values applied, or any candidate design of an optimizer) with each inner
// sample applied (fin layouts first), in inner index order. Throws std::invalid_argument when the
// study is not nested or an inner path does not exist in `outer_doc`.
std::vector<nlohmann::json> inner_documents(const Study& study, const nlohmann::json& outer_doc);

}  // namespace spinfin::studies
