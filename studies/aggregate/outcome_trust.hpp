#pragma once
// Whether a yes/no outcome of a row was decided in valid flow. A kind may give outcome X a status
// column X_status (the trajectory kind: lock_in_status, alpha_divergence_status,
// recovered_status: the validity of the flight up to the moment the outcome was decided,
// docs/resonance-metrics.md); the outcome is trusted when that status is ok. Without one (or when
// a study's `outputs` leave it out) the row's own status stands for it. Used by summary.csv, the
// study's terminal line and the optimizer.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "studies/kinds/evaluator.hpp"

namespace spinfin::studies {

// Per column of `columns`: for a yes/no outcome, the index of its status column (its name +
// "_status", a status column), else none.
std::vector<std::optional<std::size_t>> decision_status_columns(const std::vector<OutputColumn>& columns);

// The validity under which `row` decided outcome `outcome` (an index into `columns`, which
// describes row.values): its status column's value when `status_columns[outcome]` names one and
// the cell holds a status, else the row's status.
Status decision_status(const Row& row, const std::vector<std::optional<std::size_t>>& status_columns,
                       std::size_t outcome);

// decision_status(...) == ok: the outcome was decided in valid flow.
bool decided_ok(const Row& row, const std::vector<std::optional<std::size_t>>& status_columns, std::size_t outcome);

}  // namespace spinfin::studies

namespace spinfin::studies {

// What a study's run reports as untrusted, row by row (its progress and terminal line): when the
// selected outputs hold yes/no outcomes, the number of them a row did not decide in valid flow
// (decision_status not ok; every selected outcome of a row without a complete flight, status
// `error` or `not_converged`); otherwise 1 for a row whose status is not ok.
class UntrustedCounter {
 public:
  // `columns` describes a row's values, `selected` the columns the study writes (indices into it).
  UntrustedCounter(const std::vector<OutputColumn>& columns, const std::vector<std::size_t>& selected);
  bool counts_outcomes() const { return !outcomes_.empty(); }
  std::uint64_t count(const Row& row) const;

 private:
  std::vector<std::size_t> outcomes_;  // selected yes/no columns
  std::vector<std::optional<std::size_t>> status_columns_;  // selected status columns only
};

}  // namespace spinfin::studies
