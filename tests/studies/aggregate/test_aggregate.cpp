// Aggregation over an inner sample set: Wilson intervals against published values and their
// closed forms, quantiles against their definition, and which rows count.
#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "studies/aggregate/aggregate.hpp"
#include "studies/aggregate/outcome_trust.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::studies {
namespace {

constexpr double kNewcombe = 5e-5;  // the table's four decimals

TEST(StudiesAggregate, WilsonIntervalMatchesNewcombesTable) {
  // R. G. Newcombe, "Two-sided confidence intervals for the single proportion: comparison of seven
  // methods", Statistics in Medicine 17 (1998) 857-872, Table I, method 3 (Wilson score, no
  // continuity correction), 95%: (a) 81/263, (b) 15/148, (c) 0/20, (d) 1/29.
  const char* ref = "Newcombe, Stat. Med. 17 (1998) 857, Table I, method 3 (Wilson score)";
  struct Case { std::uint64_t k, n; double low, high; };
  for (const Case c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611},
                       Case{1, 29, 0.0061, 0.1718}}) {
    const ProportionInterval w = wilson_interval(c.k, c.n);
    const std::string q = std::to_string(c.k) + "/" + std::to_string(c.n);
    EXPECT_VALIDATED(w.low, c.low, kNewcombe, "Wilson 95% lower bound, " + q, ref);
    EXPECT_VALIDATED(w.high, c.high, kNewcombe, "Wilson 95% upper bound, " + q, ref);
  }
}

TEST(StudiesAggregate, WilsonIntervalClosedFormsAtTheEnds) {
  // k = 0: (0, z^2/(n + z^2)); k = n: (n/(n + z^2), 1); the interval of k/n mirrors that of
  // (n-k)/n about 1/2 (Wilson 1927: the score interval is symmetric under success <-> failure).
  const double z2 = kZ95 * kZ95;
  for (const std::uint64_t n : {1u, 7u, 64u, 1000u}) {
    const double nd = static_cast<double>(n);
    const ProportionInterval none = wilson_interval(0, n), all = wilson_interval(n, n);
    EXPECT_EQ(none.low, 0.0);
    EXPECT_VALIDATED(none.high, z2 / (nd + z2), 1e-15, "Wilson upper bound at k = 0, n = " + std::to_string(n),
                     "closed form z^2/(n + z^2) (E. B. Wilson, JASA 22, 1927)");
    EXPECT_VALIDATED(all.low, nd / (nd + z2), 1e-15, "Wilson lower bound at k = n, n = " + std::to_string(n),
                     "closed form n/(n + z^2)");
    EXPECT_EQ(all.high, 1.0);
    for (std::uint64_t k = 0; k <= n; k += std::max<std::uint64_t>(1, n / 5)) {
      const ProportionInterval a = wilson_interval(k, n), b = wilson_interval(n - k, n);
      EXPECT_NEAR(a.low, 1.0 - b.high, 1e-14) << k << "/" << n;
      EXPECT_LE(a.low, static_cast<double>(k) / nd);
      EXPECT_GE(a.high, static_cast<double>(k) / nd);
    }
  }
  EXPECT_THROW(wilson_interval(0, 0), std::invalid_argument);
  EXPECT_THROW(wilson_interval(3, 2), std::invalid_argument);
}

TEST(StudiesAggregate, QuantilesInterpolateBetweenOrderStatistics) {
  // Hyndman & Fan (1996) definition 7 (R's and numpy's default): quantile(1:4, 0.25) = 1.75.
  const std::vector<double> x = {1, 2, 3, 4};
  EXPECT_VALIDATED(sorted_quantile(x, 0.25), 1.75, 1e-15, "type-7 quantile of 1..4 at 0.25",
                   "Hyndman & Fan, Am. Stat. 50 (1996) 361, definition 7; R quantile(1:4, 0.25)");
  EXPECT_EQ(sorted_quantile(x, 0.0), 1.0);
  EXPECT_EQ(sorted_quantile(x, 1.0), 4.0);
  EXPECT_EQ(sorted_quantile(x, 0.5), 2.5);
  EXPECT_EQ(sorted_quantile({5.0}, 0.3), 5.0);
}

Row row(std::vector<double> v, Status s = Status::ok) { return Row{std::move(v), s, {}}; }

TEST(StudiesAggregate, FlownRowsCountFlaggedOnesApartAndTheWorstIsFoundByItsOutput) {
  const std::vector<OutputColumn> columns = {{"margin", ""}, {"lock_in", "", true}};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Row 2 is flagged (outside_table): it counts, apart. Row 5 threw and row 6 did not converge:
  // no complete flight, so neither its huge negative margin nor its lock-in may count.
  const std::vector<Row> rows = {row({0.5, 0}), row({-0.2, 1}), row({-9.0, 1}, Status::outside_table),
                                 row({0.1, 0}), row({-0.2, 1}), row({nan, nan}, Status::error),
                                 row({-20.0, 1}, Status::not_converged)};
  AggregateOptions o;
  o.quantiles = {0.5};
  o.worst_output = "margin";
  o.worst_is_max = false;
  const SampleStats a = aggregate_rows(rows, columns, o);
  EXPECT_EQ(a.samples, 7u);
  EXPECT_EQ(a.ok, 4u);
  EXPECT_EQ(a.flagged, 1u);
  ASSERT_EQ(a.numbers.size(), 1u);
  EXPECT_EQ(a.numbers[0].count, 5u);
  EXPECT_DOUBLE_EQ(a.numbers[0].mean, (0.5 - 0.2 - 9.0 + 0.1 - 0.2) / 5);
  EXPECT_EQ(a.numbers[0].min, -9.0);
  EXPECT_EQ(a.numbers[0].max, 0.5);
  EXPECT_EQ(a.numbers[0].quantiles[0], -0.2);  // the middle of -9, -0.2, -0.2, 0.1, 0.5
  ASSERT_EQ(a.outcomes.size(), 1u);
  EXPECT_EQ(a.outcomes[0].count, 3u);
  EXPECT_EQ(a.outcomes[0].count_ok, 2u);
  EXPECT_EQ(a.outcomes[0].trials, 5u);
  EXPECT_EQ(a.outcomes[0].probability, 0.6);
  EXPECT_EQ(a.outcomes[0].interval.low, wilson_interval(3, 5).low);
  EXPECT_EQ(a.outcomes[0].interval.high, wilson_interval(3, 5).high);
  ASSERT_TRUE(a.worst.has_value());
  EXPECT_EQ(*a.worst, 2u);  // the smallest counted margin, not the unconverged row 6
  o.worst_is_max = true;
  EXPECT_EQ(*aggregate_rows(rows, columns, o).worst, 0u);
  // Ties go to the first row: among rows 1 and 4 (both -0.2) without row 2.
  o.worst_is_max = false;
  EXPECT_EQ(*aggregate_rows({rows[0], rows[1], rows[3], rows[4]}, columns, o).worst, 1u);
  // No flown row: no values, no probability, no worst sample.
  const SampleStats none = aggregate_rows({rows[5], rows[6]}, columns, o);
  EXPECT_EQ(none.ok + none.flagged, 0u);
  EXPECT_TRUE(std::isnan(none.numbers[0].mean));
  EXPECT_TRUE(std::isnan(none.outcomes[0].probability));
  EXPECT_FALSE(none.worst.has_value());
  o.worst_output = "lock_in";  // a yes/no column ranks nothing
  EXPECT_THROW(aggregate_rows(rows, columns, o), std::invalid_argument);
}

}  // namespace
OutputColumn status_output(const char* name) {
  OutputColumn c{name, ""};
  c.status = true;
  return c;
}

TEST(StudiesAggregate, AnOutcomeIsTrustedByItsOwnStatusNotTheRows) {
  // lock_in with its status column, alpha_divergence without one (the row's status stands for
  // it). Rows: (0) locked in before the flight was flagged, the row flagged later
  // (leeward_expansion_limit); (1) locked in while flagged; (2) passed in valid flow, row ok;
  // (3) passed, decided outside the model though the row is ok (cannot happen in fly(), but
  // the column, not the row, decides); (4) an error row: not flown, not counted.
  const std::vector<OutputColumn> columns = {{"lock_in", "", true}, status_output("lock_in_status"),
                                             {"alpha_divergence", "", true}, {"margin", ""}};
  const double ok = status_value(Status::ok), lel = status_value(Status::leeward_expansion_limit);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Row> rows = {row({1, ok, 1, -0.5}, Status::leeward_expansion_limit),
                                 row({1, lel, 1, -0.4}, Status::leeward_expansion_limit), row({0, ok, 0, 0.3}),
                                 row({0, status_value(Status::outside_table), 0, 0.2}),
                                 row({nan, nan, nan, nan}, Status::error)};
  AggregateOptions o;
  o.quantiles = {0.5};
  const SampleStats a = aggregate_rows(rows, columns, o);
  ASSERT_EQ(a.outcomes.size(), 2u);
  EXPECT_EQ(a.outcomes[0].count, 2u);
  EXPECT_EQ(a.outcomes[0].count_ok, 1u);    // row 0 only: its lock-in was decided in valid flow
  EXPECT_EQ(a.outcomes[0].trials, 4u);
  EXPECT_EQ(a.outcomes[0].decided_ok, 2u);  // rows 0 and 2
  EXPECT_EQ(a.outcomes[1].count_ok, 0u);    // no status column: the rows' status (both flagged)
  EXPECT_EQ(a.outcomes[1].decided_ok, 2u);  // rows 2 and 3
  ASSERT_EQ(a.numbers.size(), 1u);          // the status column is no number
  EXPECT_EQ(a.numbers[0].count, 4u);
  o.worst_output = "lock_in_status";  // nor may it rank the worst sample
  EXPECT_THROW(aggregate_rows(rows, columns, o), std::invalid_argument);
}

TEST(StudiesAggregate, UntrustedCounterCountsOutcomesOrRows) {
  const std::vector<OutputColumn> columns = {{"lock_in", "", true}, status_output("lock_in_status"),
                                             {"recovered", "", true}, status_output("recovered_status"), {"margin", ""}};
  const double ok = status_value(Status::ok), lel = status_value(Status::leeward_expansion_limit);
  const Row flagged_late = row({1, ok, 0, lel, -0.5}, Status::leeward_expansion_limit);
  const Row error = row({kNoValue, kNoValue, kNoValue, kNoValue, kNoValue}, Status::error);
  const UntrustedCounter all(columns, {0, 1, 2, 3, 4});
  EXPECT_TRUE(all.counts_outcomes());
  EXPECT_EQ(all.count(flagged_late), 1u);  // recovered was decided outside the model, lock_in not
  EXPECT_EQ(all.count(error), 2u);         // no flight: neither outcome decided in valid flow
  EXPECT_EQ(all.count(row({0, ok, 0, ok, 1})), 0u);
  // recovered_status not written: the row's status stands for recovered.
  const UntrustedCounter without(columns, {0, 1, 2, 4});
  EXPECT_EQ(without.count(row({1, ok, 0, ok, -0.5}, Status::leeward_expansion_limit)), 1u);
  // No yes/no outcome written: rows whose status is not ok.
  const UntrustedCounter rows_only(columns, {4});
  EXPECT_FALSE(rows_only.counts_outcomes());
  EXPECT_EQ(rows_only.count(flagged_late), 1u);
  EXPECT_EQ(rows_only.count(row({0, ok, 0, ok, 1})), 0u);
}

}  // namespace spinfin::studies
