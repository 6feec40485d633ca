#pragma once
// DIR/summary.csv of a nested study: one row per outer point, aggregating its inner rows
// (studies/aggregate/aggregate.hpp). Columns:
//
//   outer_sample, the outer parameters (as in results.csv), inner_samples, ok_samples,
//   flagged_samples (counted rows whose status is not ok),
//   per numeric output X: mean_X, min_X, max_X, <quantile>_X (q05_X, q50_X, q95_X, ...),
//   per yes/no outcome X: X_count, X_count_ok (true and decided in valid flow), X_decided_ok,
//     X_decided_not_ok (rows with a value whose X was / was not decided in valid flow: X's own
//     status, studies/aggregate/outcome_trust.hpp), X_probability, X_probability_low,
//     X_probability_high (the 95% Wilson interval); status outputs (X_status) are not summarised,
//   worst_sample, worst_inner_sample (the worst counted row by the inner set's `worst` output;
//     the global sample index is what `spinfin sample DIR --index I` takes).
//
// Which rows count: aggregate.hpp (every flown row; `error` and `not_converged` rows do not).
// Cells without a value are empty. summary.csv is computed from results.csv itself, whose
// numbers read back to the same doubles, so it is the same bytes for any thread count, after a
// resume, and from a merged sharded run.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "studies/aggregate/aggregate.hpp"
#include "studies/spec/spec.hpp"

namespace spinfin::studies {

inline constexpr const char* kSummaryFile = "summary.csv";

std::vector<std::string> summary_columns(const Study& study);

// One summary.csv line (ending in '\n') for outer point `outer` whose first inner row is sample
// `first_sample`: `outer_cells` are the outer parameters' CSV cells as written in results.csv.
void append_summary_row(std::string& out, const Study& study, std::uint64_t outer, std::uint64_t first_sample,
                        const std::vector<std::string>& outer_cells, const SampleStats& aggregate);

// Reads DIR/results.csv (the complete results of `study`, a nested study) one outer point at a
// time and replaces DIR/summary.csv whole (temporary file, fsync, rename). Throws OutputDirError
// when results.csv is missing, incomplete or not this study's.
void write_summary_csv(const Study& study, const std::filesystem::path& dir);

}  // namespace spinfin::studies
