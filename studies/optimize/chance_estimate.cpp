#include "studies/optimize/chance_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "studies/design/random.hpp"

namespace spinfin::studies {

double chance_bandwidth(const std::vector<double>& m, const std::vector<double>& w, std::uint64_t n) {
  double mean = 0.0, var = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) mean += w[i] * m[i];
  for (std::size_t i = 0; i < m.size(); ++i) var += w[i] * (m[i] - mean) * (m[i] - mean);
  return std::sqrt(var) * std::cbrt(1.0 / static_cast<double>(n));
}

double smoothed_quantile(const std::vector<double>& m, const std::vector<double>& w, double level, double h) {
  if (!(h > 0)) {
    std::vector<std::size_t> order(m.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return m[a] < m[b]; });
    double cumulative = 0.0;
    for (const std::size_t i : order)
      if ((cumulative += w[i]) >= level) return m[i];
    return m[order.back()];
  }
  const auto F = [&](double t) {
    double s = 0.0;
    for (std::size_t i = 0; i < m.size(); ++i) s += w[i] * normal_cdf((t - m[i]) / h);
    return s;
  };
  const auto [lo_it, hi_it] = std::minmax_element(m.begin(), m.end());
  // F_h(min m - 40 h) < Phi(-40) and F_h(max m + 40 h) > 1 - Phi(-40): the level lies between.
  double lo = *lo_it - 40 * h, hi = *hi_it + 40 * h;
  for (int k = 0; k < 200 && hi - lo > 0; ++k) {  // bisection to the last bit: the same answer on every machine
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (F(mid) < level ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace spinfin::studies
