#include "studies/optimize/chance_draws.hpp"

#include <cmath>

#include "studies/design/design.hpp"
#include "studies/design/random.hpp"

namespace spinfin::studies {

namespace {

bool in_tail(std::uint64_t i, double fraction) {
  return std::floor(static_cast<double>(i + 1) * fraction) > std::floor(static_cast<double>(i) * fraction);
}

SampleDraws draw(const Study& samples, std::uint64_t seed, const std::optional<Stratification>& stratify, std::uint64_t n) {
  SampleDraws d;
  const auto& params = samples.parameters;
  std::uint64_t tail_count = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    Stream s(stream_seed(seed, i, kSampleDomain));  // the stream of draw i of a monte_carlo design
    std::vector<nlohmann::json> v(params.size());
    const bool tail = stratify && in_tail(i, stratify->tail_fraction);
    for (std::size_t p = 0; p < params.size(); ++p) {
      double u = s.uniform01();
      if (stratify && p == stratify->parameter) {
        const double a = stratify->tail_from;
        u = tail ? a + (1 - a) * u : a * u;
        u = std::fmin(u, 0x1.fffffffffffffp-1);
      }
      v[p] = params[p].distribution->draw(u);
    }
    tail_count += tail ? 1 : 0;
    d.values.push_back(std::move(v));
    d.tail.push_back(tail);
  }
  const double body_w = stratify ? stratify->tail_from / static_cast<double>(n - tail_count) : 1.0 / static_cast<double>(n);
  const double tail_w = stratify && tail_count ? (1 - stratify->tail_from) / static_cast<double>(tail_count) : 0.0;
  for (const bool t : d.tail) d.weights.push_back(t ? tail_w : body_w);
  return d;
}

}  // namespace

SampleDraws chance_draws(const Study& samples, const std::optional<Stratification>& stratify, std::uint64_t n) {
  return draw(samples, samples.design.seed, stratify, n);
}

SampleDraws fresh_draws(const Study& samples, std::uint64_t seed, std::uint64_t n) {
  return draw(samples, seed, std::nullopt, n);
}

}  // namespace spinfin::studies
