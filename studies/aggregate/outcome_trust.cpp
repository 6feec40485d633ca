#include "studies/aggregate/outcome_trust.hpp"

#include <algorithm>

namespace spinfin::studies {

std::vector<std::optional<std::size_t>> decision_status_columns(const std::vector<OutputColumn>& columns) {
  std::vector<std::optional<std::size_t>> out(columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (!columns[c].boolean) continue;
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k].status && columns[k].name == columns[c].name + "_status") out[c] = k;
  }
  return out;
}

Status decision_status(const Row& row, const std::vector<std::optional<std::size_t>>& status_columns,
                       std::size_t outcome) {
  if (outcome < status_columns.size() && status_columns[outcome] && *status_columns[outcome] < row.values.size())
    if (const auto s = status_of_value(row.values[*status_columns[outcome]])) return *s;
  return row.status;
}

bool decided_ok(const Row& row, const std::vector<std::optional<std::size_t>>& status_columns, std::size_t outcome) {
  return decision_status(row, status_columns, outcome) == Status::ok;
}

}  // namespace spinfin::studies

namespace spinfin::studies {

UntrustedCounter::UntrustedCounter(const std::vector<OutputColumn>& columns, const std::vector<std::size_t>& selected)
    : status_columns_(decision_status_columns(columns)) {
  const auto chosen = [&](std::size_t k) { return std::find(selected.begin(), selected.end(), k) != selected.end(); };
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (!chosen(k)) status_columns_[k].reset();
    if (columns[k].boolean && chosen(k)) outcomes_.push_back(k);
    if (status_columns_[k] && !chosen(*status_columns_[k])) status_columns_[k].reset();  // not written: the row's
  }
}

std::uint64_t UntrustedCounter::count(const Row& row) const {
  if (outcomes_.empty()) return row.status == Status::ok ? 0 : 1;
  if (row.status == Status::error || row.status == Status::not_converged) return outcomes_.size();
  std::uint64_t n = 0;
  for (const std::size_t k : outcomes_) n += decided_ok(row, status_columns_, k) ? 0 : 1;
  return n;
}

}  // namespace spinfin::studies
