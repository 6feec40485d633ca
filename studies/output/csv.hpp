#pragma once
// Deterministic CSV text: numbers in shortest round-trip form (std::to_chars; whole numbers
// below 1e15 as plain integers), so the same
// double always gives the same bytes on every machine and thread count; NaN and infinities are
// never written (an empty cell: the row's status says why).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/kinds/evaluator.hpp"

namespace spinfin::studies {

void append_number(std::string& out, double x);          // empty when not finite
void append_integer(std::string& out, std::uint64_t x);
void append_value(std::string& out, const nlohmann::json& v);  // parameter value (number/string/bool)
void append_text(std::string& out, std::string_view text);     // quoted when it holds , " or newline

// "a,b,c\n"
std::string csv_header(const std::vector<std::string>& columns);

// One row: sample index, parameter values, the selected outputs (`output_indices` into `outputs`,
// the evaluator's columns; boolean ones as true / false, status ones by name), status, message;
// ends in '\n'.
void append_row(std::string& out, std::uint64_t index, const std::vector<nlohmann::json>& values,
                const Row& row, const std::vector<OutputColumn>& outputs,
                const std::vector<std::size_t>& output_indices);

// A results.csv line back as a Row of `outputs` (the study's selected outputs, whose cells start at
// field `first_output`): numbers read back to the doubles written (shortest round-trip form),
// true / false as 1 / 0, status cells as status_value, empty cells NaN; the row status from the
// field after the outputs (`error` when it is no status name).
Row read_row(std::string_view line, std::size_t first_output, const std::vector<OutputColumn>& outputs);

// The fields of a CSV line as written (quotes kept), honouring quoted commas.
std::vector<std::string_view> csv_fields(std::string_view line);
// Field k (0-based) of a CSV line as written (quotes kept); empty when the line has fewer fields.
std::string_view csv_field(std::string_view line, std::size_t k);
// The text of a field as append_text wrote it (surrounding quotes removed, "" read as ").
std::string csv_unquote(std::string_view field);
// The sample index at the start of a CSV line (false if it does not start with one).
bool leading_index(std::string_view line, std::uint64_t& index);

}  // namespace spinfin::studies
