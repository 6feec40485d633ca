#pragma once
// The last lines `spinfin optimize` prints: the answer in words and units, not a bare number.
//
//   best design (feasible): 2 variables
//     fin_area_fraction_each = 0.01234 (vehicle.fins[*].area_fraction)
//     cant_deg = 5 deg (initial.cant_deg)
//   objective: fin_area_m2 = 0.004913 m^2, minimized
//   a draw fails when: lock_in is true, or max_fin_normal_force_N > 250 N
//   certificate: P(failure) <= 0.774 % at 95 % confidence (2 failures in 1000 fresh draws, exact
//     Clopper-Pearson bound); target 1 %: certified
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/optimize/multistart.hpp"
#include "studies/optimize/optimization_spec.hpp"

namespace spinfin::studies {

// The unit a column name ends in (_deg: deg, _m2: m^2, _N: N, _s: s, _hz: Hz, _m: m, ...), "" when none.
std::string unit_of(const std::string& column);

// Without chance constraints, after the objective:
//   constraints: min_lock_in_margin = 0.239 >= 0 (met), max_max_fin_normal_force_N = 154 N <= 200 N (met)
//   fresh set (32 draws the optimizer never saw): lock_in on 3 (9.38 %, 95 % Wilson 3.24-24.2 %)
// `certificate`: best.json's "certificate" of a chance-constrained run, or null; `fresh`: its
// "fresh_samples" (the fresh-set check of the best design), or null.
std::vector<std::string> answer_lines(const OptimizationSpec& spec, const std::optional<Record>& best,
                                      const nlohmann::ordered_json* certificate,
                                      const nlohmann::ordered_json* fresh = nullptr);

}  // namespace spinfin::studies
