#include "studies/aggregate/aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "studies/aggregate/outcome_trust.hpp"

namespace spinfin::studies {

ProportionInterval wilson_interval(std::uint64_t successes, std::uint64_t trials, double z) {
  if (trials == 0 || successes > trials) throw std::invalid_argument("wilson_interval: needs 0 <= k <= n, n >= 1");
  const double n = static_cast<double>(trials), p = static_cast<double>(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  // At k = 0 (k = n) the lower (upper) end is exactly 0 (1); rounding must not move it past.
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half), successes == trials ? 1.0 : std::min(1.0, centre + half)};
}

double sorted_quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) throw std::invalid_argument("sorted_quantile: no values");
  const double h = static_cast<double>(sorted.size() - 1) * q;
  const std::size_t k = static_cast<std::size_t>(std::floor(h));
  if (k + 1 >= sorted.size()) return sorted.back();
  return sorted[k] + (h - static_cast<double>(k)) * (sorted[k + 1] - sorted[k]);
}

SampleStats aggregate_rows(const std::vector<Row>& rows, const std::vector<OutputColumn>& columns,
                         const AggregateOptions& options) {
  for (const double q : options.quantiles)
    if (!(q >= 0.0 && q <= 1.0)) throw std::invalid_argument("aggregate: quantile " + std::to_string(q) + " outside [0, 1]");
  std::optional<std::size_t> worst_column;
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].name == options.worst_output && columns[c].numeric()) worst_column = c;
  if (!options.worst_output.empty() && !worst_column)
    throw std::invalid_argument("aggregate: worst output '" + options.worst_output + "' is not a numeric column");

  SampleStats a;
  a.samples = rows.size();
  std::vector<std::vector<double>> values(columns.size());
  std::vector<std::uint64_t> yes(columns.size(), 0), yes_ok(columns.size(), 0), valued(columns.size(), 0),
      valued_ok(columns.size(), 0);
  const auto status_columns = decision_status_columns(columns);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& row = rows[r];
    if (!counts_in_aggregate(row.status)) continue;
    if (row.values.size() != columns.size()) throw std::invalid_argument("aggregate: a row has the wrong number of values");
    const bool ok = row.status == Status::ok;
    ++(ok ? a.ok : a.flagged);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double v = row.values[c];
      if (!std::isfinite(v)) continue;
      if (columns[c].numeric()) values[c].push_back(v);
      if (!columns[c].boolean) continue;
      const bool trusted = decided_ok(row, status_columns, c);
      ++valued[c];
      valued_ok[c] += trusted ? 1 : 0;
      if (v != 0.0) ++yes[c], yes_ok[c] += trusted ? 1 : 0;
    }
    if (worst_column) {
      const double v = row.values[*worst_column];
      const auto better_than = [&](double w) { return options.worst_is_max ? v > w : v < w; };
      if (std::isfinite(v) && (!a.worst || better_than(rows[*a.worst].values[*worst_column]))) a.worst = r;
    }
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].boolean) {
      OutcomeStats o;
      o.count = yes[c], o.count_ok = yes_ok[c], o.trials = valued[c], o.decided_ok = valued_ok[c];
      if (o.trials > 0)
        o.probability = static_cast<double>(o.count) / static_cast<double>(o.trials), o.interval = wilson_interval(o.count, o.trials);
      a.outcomes.push_back(o);
      continue;
    }
    if (!columns[c].numeric()) continue;
    NumberStats s;
    std::vector<double>& v = values[c];
    s.count = v.size();
    if (v.empty()) {
      s.quantiles.assign(options.quantiles.size(), kNoValue);
    } else {
      double sum = 0.0;  // in row order: the same bytes for any thread count or shard split
      for (const double x : v) sum += x;
      s.mean = sum / static_cast<double>(v.size());
      std::sort(v.begin(), v.end());
      s.min = v.front(), s.max = v.back();
      for (const double q : options.quantiles) s.quantiles.push_back(sorted_quantile(v, q));
    }
    a.numbers.push_back(std::move(s));
  }
  return a;
}

}  // namespace spinfin::studies
