#pragma once
// The most likely of a set of draws in which an outcome happened (issue 28): the one nearest the
// nominal in standard-normal space, each parameter mapped through its own distribution
// (Distribution::standard_normal; the design point of reliability analysis, Hasofer & Lind
// 1974, among the draws at hand). Used by a study's most-likely-draws.json and by the
// optimizer's best.json (the best design's sample set, a certificate's fresh draws).
#include <cstddef>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/spec/spec.hpp"

namespace spinfin::studies {

// Sum of z^2 of one draw's values (`sigma` gets each z), or NaN when a parameter has no
// distribution or a value lies outside it.
double standard_normal_distance_sq(const std::vector<Parameter>& params, const std::vector<nlohmann::json>& values,
                                   std::vector<double>& sigma);

// {"index", "distance_sigma", "draws_with_outcome", "parameters": {column: {"value", "sigma"}}}
// of the draw nearest the origin among those with `happened[i]`, or null when none happened.
nlohmann::json most_likely_draw_json(const std::vector<Parameter>& params, const std::vector<std::vector<nlohmann::json>>& values,
                                     const std::vector<bool>& happened);

}  // namespace spinfin::studies
