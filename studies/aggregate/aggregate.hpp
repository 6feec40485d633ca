#pragma once
// Aggregation of the rows of one outer point of a nested study over its inner sample set (and,
// for the optimizer, of one candidate design over the frozen inner set): per numeric output the
// mean, min, max and chosen quantiles; per yes/no outcome the count, the probability and its 95%
// Wilson score interval; the index of the worst sample.
//
// Which rows count: every flown row, i.e. every status but `error` and `not_converged` (no
// complete flight). Rows flagged by an aerodynamic status (`leeward_expansion_limit`,
// `outside_table`, ...) count, and are counted apart (`flagged`): a flag is most often met after
// the outcome that caused it (a locked-in flight whose incidence grows past the leeward expansion
// limit), so leaving flagged rows out would condition the probability on the outcome itself
// (measured on configs/studies/lock-in-probability.json: P(lock-in) over its ok rows alone is 1
// at most outer points where 40 of 48 rows are flagged). Per outcome, `decided_ok` counts the
// rows whose outcome was decided in valid flow (its own status, outcome_trust.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "studies/kinds/evaluator.hpp"

namespace spinfin::studies {

// z of the two-sided 95% normal interval, Phi^-1(0.975).
inline constexpr double kZ95 = 1.959963984540054;

struct ProportionInterval {
  double low = 0.0, high = 1.0;
};

// Wilson's score interval (E. B. Wilson, JASA 22, 1927) for k successes in n trials:
// (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), p = k/n. It stays inside [0, 1] and
// is not degenerate at k = 0 or k = n (where the normal interval collapses to a point).
// Requires n >= 1 and k <= n.
ProportionInterval wilson_interval(std::uint64_t successes, std::uint64_t trials, double z = kZ95);

// The q-quantile (q in [0, 1]) of sorted values by linear interpolation between order statistics
// (Hyndman & Fan 1996 definition 7, the default of R and numpy): h = (n - 1) q,
// x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]). Requires a non-empty sorted input.
double sorted_quantile(const std::vector<double>& sorted, double q);

struct AggregateOptions {
  std::vector<double> quantiles = {0.05, 0.5, 0.95};
  // The output that ranks samples for "the worst sample", and whether its largest value is the
  // worst (peak_alpha_deg) or its smallest (lock_in_margin). Empty: no worst sample.
  std::string worst_output;
  bool worst_is_max = true;
};

struct NumberStats {
  std::uint64_t count = 0;  // counted rows with a value
  double mean = kNoValue, min = kNoValue, max = kNoValue;
  std::vector<double> quantiles;  // AggregateOptions::quantiles order; NaN when count is 0
};

// Whether a row of this status counts (a flight computed to its end).
constexpr bool counts_in_aggregate(Status s) { return s != Status::error && s != Status::not_converged; }

struct OutcomeStats {
  std::uint64_t count = 0;       // counted rows where the outcome is true
  std::uint64_t count_ok = 0;    // of these, rows where it was decided in valid flow
  std::uint64_t trials = 0;      // counted rows with a value for the outcome
  std::uint64_t decided_ok = 0;  // of these, rows where it was decided in valid flow (true or false)
  double probability = kNoValue;
  ProportionInterval interval;  // meaningless when trials is 0
};

struct SampleStats {
  std::uint64_t samples = 0, ok = 0, flagged = 0;  // all rows; status ok; counted but not ok
  std::vector<NumberStats> numbers;    // per numeric column (OutputColumn::numeric), in column order
  std::vector<OutcomeStats> outcomes;  // per boolean column, in column order
  std::optional<std::uint64_t> worst;  // position in `rows` of the worst counted row (first on a tie)
};

// `columns` describes rows[k].values (same length and order): the evaluator's outputs for rows of
// evaluate_batch, the study's selected outputs for rows read back from results.csv.
// Throws std::invalid_argument when worst_output is not a numeric column or a quantile is
// outside [0, 1].
SampleStats aggregate_rows(const std::vector<Row>& rows, const std::vector<OutputColumn>& columns,
                         const AggregateOptions& options);

}  // namespace spinfin::studies
