#include "studies/aggregate/sobol_indices.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "studies/design/random.hpp"

namespace spinfin::studies {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The p-quantile of sorted values, linear between order statistics (Hyndman & Fan type 7).
double sorted_quantile(const std::vector<double>& v, double p) {
  if (v.empty()) return kNaN;
  const double at = p * static_cast<double>(v.size() - 1);
  const std::size_t k = static_cast<std::size_t>(std::floor(at));
  if (k + 1 >= v.size()) return v.back();
  return v[k] + (at - static_cast<double>(k)) * (v[k + 1] - v[k]);
}

}  // namespace

std::vector<SobolIndex> sobol_point_estimates(const std::vector<SobolBlock>& blocks, const std::vector<std::uint32_t>& pick) {
  const std::size_t n = pick.empty() ? blocks.size() : pick.size();
  const std::size_t d = blocks.empty() ? 0 : blocks.front().ab.size();
  std::vector<SobolIndex> out(d, SobolIndex{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN});
  if (n == 0) return out;
  const auto block = [&](std::size_t j) -> const SobolBlock& { return blocks[pick.empty() ? j : pick[j]]; };
  double sum = 0.0, sum_sq = 0.0;  // of f(A) and f(B), shifted by the first value against cancellation
  const double shift = block(0).a;
  for (std::size_t j = 0; j < n; ++j)
    for (const double f : {block(j).a, block(j).b}) sum += f - shift, sum_sq += (f - shift) * (f - shift);
  const double count = 2.0 * static_cast<double>(n);
  const double variance = sum_sq / count - (sum / count) * (sum / count);
  if (!(variance > 0.0)) return out;
  for (std::size_t i = 0; i < d; ++i) {
    double first = 0.0, total = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      const SobolBlock& b = block(j);
      first += b.b * (b.ab[i] - b.a);
      total += (b.a - b.ab[i]) * (b.a - b.ab[i]);
    }
    out[i].first = first / static_cast<double>(n) / variance;
    out[i].total = total / (2.0 * static_cast<double>(n)) / variance;
  }
  return out;
}

std::vector<SobolIndex> sobol_indices(const std::vector<SobolBlock>& blocks, std::uint64_t seed, int resamples) {
  std::vector<SobolIndex> out = sobol_point_estimates(blocks);
  const std::size_t d = out.size(), n = blocks.size();
  if (n < 2 || std::isnan(out.empty() ? kNaN : out.front().first)) return out;
  std::vector<std::vector<double>> first(d), total(d);
  std::vector<std::uint32_t> pick(n);
  for (int r = 0; r < resamples; ++r) {
    Stream s(stream_seed(seed, static_cast<std::uint64_t>(r), kBootstrapDomain));
    for (auto& p : pick) p = static_cast<std::uint32_t>(s.below(n));
    const std::vector<SobolIndex> e = sobol_point_estimates(blocks, pick);
    for (std::size_t i = 0; i < d; ++i) {
      if (std::isnan(e[i].first)) continue;  // a resample without variance says nothing
      first[i].push_back(e[i].first);
      total[i].push_back(e[i].total);
    }
  }
  for (std::size_t i = 0; i < d; ++i) {
    std::sort(first[i].begin(), first[i].end());
    std::sort(total[i].begin(), total[i].end());
    out[i].first_low = sorted_quantile(first[i], 0.025), out[i].first_high = sorted_quantile(first[i], 0.975);
    out[i].total_low = sorted_quantile(total[i], 0.025), out[i].total_high = sorted_quantile(total[i], 0.975);
  }
  return out;
}

}  // namespace spinfin::studies
