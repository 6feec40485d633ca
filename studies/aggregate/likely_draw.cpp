#include "studies/aggregate/likely_draw.hpp"

#include <cmath>
#include <limits>

namespace spinfin::studies {

double standard_normal_distance_sq(const std::vector<Parameter>& params, const std::vector<nlohmann::json>& values,
                                   std::vector<double>& sigma) {
  sigma.assign(params.size(), std::numeric_limits<double>::quiet_NaN());
  double sq = 0.0;
  for (std::size_t p = 0; p < params.size(); ++p) {
    if (!params[p].distribution) return std::numeric_limits<double>::quiet_NaN();
    sigma[p] = params[p].distribution->standard_normal(values[p]);
    sq += sigma[p] * sigma[p];
  }
  return sq;
}

nlohmann::json most_likely_draw_json(const std::vector<Parameter>& params, const std::vector<std::vector<nlohmann::json>>& values,
                                     const std::vector<bool>& happened) {
  std::optional<std::size_t> best;
  double best_sq = std::numeric_limits<double>::infinity();
  std::vector<double> sigma, best_sigma;
  std::size_t count = 0;
  for (std::size_t i = 0; i < values.size() && i < happened.size(); ++i) {
    if (!happened[i]) continue;
    ++count;
    const double sq = standard_normal_distance_sq(params, values[i], sigma);
    if (std::isfinite(sq) && sq < best_sq) best = i, best_sq = sq, best_sigma = sigma;
  }
  if (!best) return nullptr;
  nlohmann::json p = nlohmann::json::object();
  for (std::size_t k = 0; k < params.size(); ++k)
    p[params[k].column] = {{"value", values[*best][k]}, {"sigma", best_sigma[k]}};
  return {{"index", *best}, {"distance_sigma", std::sqrt(best_sq)}, {"draws_with_outcome", count}, {"parameters", p}};
}

}  // namespace spinfin::studies
