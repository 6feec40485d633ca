#include "studies/optimize/clopper_pearson.hpp"

#include <cmath>
#include <stdexcept>

#include <boost/math/distributions/beta.hpp>

namespace spinfin::studies {

double clopper_pearson_upper(std::uint64_t failures, std::uint64_t trials, double confidence) {
  if (trials == 0 || failures > trials || !(confidence > 0 && confidence < 1))
    throw std::invalid_argument("clopper_pearson_upper: needs n >= 1, k <= n and a confidence in (0, 1)");
  if (failures == trials) return 1.0;
  const boost::math::beta_distribution<double> b(static_cast<double>(failures) + 1, static_cast<double>(trials - failures));
  return boost::math::quantile(b, confidence);
}

std::uint64_t certifiable_trials(double planned, double target, double confidence, std::uint64_t max_trials) {
  if (!(target > 0 && target < 1) || planned < 0) throw std::invalid_argument("certifiable_trials: target outside (0, 1)");
  // With no failure the bound is 1 - (1 - c)^(1/n): nothing smaller than this n can certify.
  const double n0 = std::ceil(std::log(1 - confidence) / std::log1p(-target));
  for (std::uint64_t n = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(n0) - 1); n <= max_trials; ++n) {
    const auto k = static_cast<std::uint64_t>(std::ceil(static_cast<double>(n) * planned - 1e-12));
    if (k < n && clopper_pearson_upper(k, n, confidence) <= target) return n;
  }
  return 0;
}

}  // namespace spinfin::studies
