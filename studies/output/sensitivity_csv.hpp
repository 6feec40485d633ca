#pragma once
// DIR/sensitivity.csv of a `sobol` study: the first-order and total Sobol' indices of every
// selected output (numeric, and yes/no outcomes as 0/1) for every parameter
// (studies/aggregate/sobol_indices.hpp), one row per output x parameter:
//
//   output, parameter, first_order, first_order_low, first_order_high, total, total_low,
//   total_high (95% bootstrap intervals over the base points), base_points (the base points
//   whose d + 2 rows all hold a value of this output; a row without one, e.g. a failed flight,
//   drops its base point for that output).
//
// Computed from results.csv itself (whose numbers read back to the same doubles), with the
// bootstrap seeded by the study's seed: the same bytes for any thread count, after a resume, and
// from merged shards. Empty cells: no variance (every row the same value) or no base point.
#include <filesystem>
#include <string>
#include <vector>

#include "studies/spec/spec.hpp"

namespace spinfin::studies {

inline constexpr const char* kSensitivityFile = "sensitivity.csv";

std::vector<std::string> sensitivity_columns();

// Reads DIR/results.csv (the complete results of `study`, a sobol design) and replaces
// DIR/sensitivity.csv whole. Throws OutputDirError when results.csv is missing, incomplete or
// not this study's.
void write_sensitivity_csv(const Study& study, const std::filesystem::path& dir);

}  // namespace spinfin::studies
