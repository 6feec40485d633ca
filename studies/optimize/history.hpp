#pragma once
// DIR/history.csv: every evaluation of every start, in (case, start, evaluation) order.
//
//   [stage,] [case,] start, evaluation, <variables>, objective, <the other metrics>, max_violation,
//   feasible, status, message
//
// Numbers in the shortest form that reads back to the same double (studies/output/csv.hpp), so
// the file is also the evaluation cache of --resume: read_history gives back each row's case,
// start, design vector (bit for bit) and Evaluation, and formatting them again gives the same
// bytes.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/optimize/multistart.hpp"

namespace spinfin::studies {

inline constexpr const char* kHistoryFile = "history.csv";

struct HistoryLayout {
  bool stages = false;                   // a chance-constrained run: the stage of each row first
  std::string case_column;               // "" without cases
  std::vector<std::string> case_texts;   // each case's value as the column shows it
  std::vector<std::string> variables;
  std::vector<std::string> metrics;      // Problem::metric_names()
  std::size_t objective_metric = 0;      // written as `objective`, not under its own name
  std::vector<std::string> columns() const;
};

HistoryLayout history_layout(const OptimizerSettings& settings, const std::vector<std::string>& metrics,
                             const std::string& case_column, const std::vector<nlohmann::json>& case_values);

void append_history_row(std::string& out, const HistoryLayout& layout, const Record& r);
// Header and every record of `per_start` (the trace's order: case-major, then start).
std::string history_text(const HistoryLayout& layout, const std::vector<std::vector<Record>>& per_start);

// The records of a history.csv written with `layout` (complete lines only). Throws
// OutputDirError naming the file and the row when the header or a row does not fit.
std::vector<Record> read_history(const std::string& text, const std::string& file, const HistoryLayout& layout);

}  // namespace spinfin::studies
