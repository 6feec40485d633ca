#pragma once
// The sample sets of a chance-constrained run: the first n draws of one Monte Carlo design (draw i
// from its own stream, as a study's monte_carlo design draws it, so a larger set contains the
// smaller: common random numbers across stages), optionally stratified on one input, each draw
// with its weight (sum 1; 1/n without stratification).
//
// Stratified, draw i lies in the tail stratum when floor((i + 1) f) > floor(i f) (f the tail
// fraction: every prefix of n draws holds floor(n f) tail draws), and its stratified input's
// uniform u becomes tail_from + (1 - tail_from) u there, tail_from u in the body. Weights: the
// stratum's probability over its count (Cochran 1977, Sampling Techniques, ch. 5), so a weighted
// sum estimates an expectation under the original distributions without bias.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/optimize/chance_settings.hpp"
#include "studies/spec/spec.hpp"

namespace spinfin::studies {

struct SampleDraws {
  std::vector<std::vector<nlohmann::json>> values;  // per draw, the parameters' values
  std::vector<double> weights;                      // per draw, summing to 1
  std::vector<bool> tail;                           // per draw: in the tail stratum (all false unstratified)
};

// The first n draws of `samples` (a monte_carlo design: its parameters and seed).
SampleDraws chance_draws(const Study& samples, const std::optional<Stratification>& stratify, std::uint64_t n);

// Plain Monte Carlo: n draws of the same parameters from `seed` (the certificate's fresh sets).
SampleDraws fresh_draws(const Study& samples, std::uint64_t seed, std::uint64_t n);

}  // namespace spinfin::studies
