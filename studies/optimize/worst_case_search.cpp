#include "studies/optimize/worst_case_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <nlopt.hpp>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include "studies/design/random.hpp"

namespace spinfin::studies {

namespace {

constexpr std::uint64_t kScreenDomain = 0x5343'5245'454eULL;  // "SCREEN"
constexpr std::size_t kMaxCornerDimensions = 10;

struct Box {
  const Study& set;
  std::vector<std::size_t> continuous;  // parameter indices with [min, max]
  // The values of a point: u in [0, 1] per continuous parameter, a choice index per choice one.
  std::vector<nlohmann::json> values(const std::vector<double>& u, std::uint64_t choice_pick) const {
    std::vector<nlohmann::json> v(set.parameters.size());
    std::size_t c = 0;
    for (std::size_t p = 0; p < v.size(); ++p) {
      const Distribution& d = *set.parameters[p].distribution;
      if (d.type == DistributionType::choice) {
        v[p] = d.choices[(choice_pick + p) % d.choices.size()];
      } else {
        v[p] = d.min + (d.max - d.min) * std::clamp(u[c++], 0.0, 1.0);
      }
    }
    return v;
  }
};

double margin_of(const Term& t, const MetricBound& b, const Row& r) {
  const double v = r.values[t.output_index];
  if (!std::isfinite(v)) return NAN;
  return b.lower ? v - b.bound : b.bound - v;
}

bool lower(double a, double b) { return std::isfinite(a) && (!std::isfinite(b) || a < b); }

// One local search: flights of single draws, the lowest margin met kept.
struct LocalSearch {
  const OptimizationSpec& spec;
  const Study& set;
  const Box& box;
  const Term& term;
  const MetricBound& bound;
  const nlohmann::json& candidate;
  std::uint64_t pick;
  std::uint64_t seed;
  SharedCache& tables;  // the search's: every draw of one design shares its tables
  WorstDraw best;
  std::uint64_t flights = 0;

  static double objective(unsigned n, const double* u, double*, void* data) {
    auto& s = *static_cast<LocalSearch*>(data);
    const std::vector<nlohmann::json> values = s.box.values(std::vector<double>(u, u + n), s.pick);
    const Row r = evaluate_batch(*s.spec.evaluator, {resolve_sample(s.set, values, s.candidate)}, s.tables, 1, s.seed, 0).front();
    ++s.flights;
    const double m = margin_of(s.term, s.bound, r);
    if (lower(m, s.best.margin)) s.best = {values, r, m, ""};
    return std::isfinite(m) ? m : 1e6;
  }
};

}  // namespace

WorstCaseResult search_worst_draw(const OptimizationSpec& spec, const nlohmann::json& candidate, const MetricBound& b,
                                  int threads) {
  const WorstCaseSettings& w = *spec.worst_case;
  const Study& set = *spec.samples;
  const Term& term = spec.terms[b.metric];
  Box box{set, {}};
  for (std::size_t p = 0; p < set.parameters.size(); ++p)
    if (set.parameters[p].distribution->type != DistributionType::choice) box.continuous.push_back(p);
  const std::size_t d = box.continuous.size();

  // 1. Corners and a Latin-hypercube screen, one batch.
  struct Point {
    std::vector<double> u;
    std::uint64_t pick = 0;
    std::string name;
  };
  std::vector<Point> points;
  if (d <= kMaxCornerDimensions)
    for (std::uint64_t k = 0; k < (std::uint64_t{1} << d); ++k) {
      Point pt{std::vector<double>(d), k, "corner " + std::to_string(k)};
      for (std::size_t i = 0; i < d; ++i) pt.u[i] = (k >> i) & 1 ? 1.0 : 0.0;
      points.push_back(std::move(pt));
    }
  std::vector<std::vector<std::uint64_t>> perm(d, std::vector<std::uint64_t>(w.screen));
  for (std::size_t i = 0; i < d; ++i) {
    std::iota(perm[i].begin(), perm[i].end(), std::uint64_t{0});
    Stream s(stream_seed(w.seed, i, kScreenDomain ^ 1));
    for (std::uint64_t k = w.screen; k-- > 1;) std::swap(perm[i][k], perm[i][s.below(k + 1)]);
  }
  for (std::uint64_t k = 0; k < w.screen; ++k) {
    Stream s(stream_seed(w.seed, k, kScreenDomain));
    Point pt{std::vector<double>(d), s.below(1u << 20), "screen point " + std::to_string(k)};
    for (std::size_t i = 0; i < d; ++i) pt.u[i] = (static_cast<double>(perm[i][k]) + s.uniform01()) / static_cast<double>(w.screen);
    points.push_back(std::move(pt));
  }
  std::vector<nlohmann::json> docs;
  for (const Point& pt : points) docs.push_back(resolve_sample(set, box.values(pt.u, pt.pick), candidate));
  SharedCache tables;
  const std::vector<Row> rows = evaluate_batch(*spec.evaluator, docs, tables, threads, w.seed, 0);
  WorstCaseResult result;
  result.flights = rows.size();
  std::vector<std::size_t> order(rows.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> margins(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) margins[i] = margin_of(term, b, rows[i]);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return lower(margins[a], margins[c]); });
  result.worst = {box.values(points[order[0]].u, points[order[0]].pick), rows[order[0]], margins[order[0]], points[order[0]].name};

  // 2. Local searches from the lowest screened draws, in parallel, each its own slot.
  const std::size_t starts = d == 0 ? 0 : std::min<std::size_t>(w.starts, order.size());
  std::vector<LocalSearch> searches;
  for (std::size_t k = 0; k < starts; ++k) {
    const Point& from = points[order[k]];
    searches.push_back(LocalSearch{spec, set, box, term, b, candidate, from.pick, w.seed, tables,
                                   WorstDraw{box.values(from.u, from.pick), rows[order[k]], margins[order[k]], ""}, 0});
  }
  tbb::task_arena arena(threads > 0 ? threads : tbb::this_task_arena::max_concurrency());
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, starts, [&](std::size_t k) {
      const Point& from = points[order[k]];
      LocalSearch& ls = searches[k];
      if (w.local_evaluations > 0) {
        nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(d));
        opt.set_lower_bounds(0.0);
        opt.set_upper_bounds(1.0);
        opt.set_maxeval(static_cast<int>(w.local_evaluations));
        opt.set_initial_step(0.1);
        opt.set_xtol_abs(1e-4);
        opt.set_min_objective(LocalSearch::objective, &ls);
        std::vector<double> u = from.u;
        double f = 0.0;
        try {
          opt.optimize(u, f);
        } catch (const std::exception&) {
          // a stopped or round-off-limited search keeps the lowest margin it met
        }
      }
      ls.best.found_by = "local search from " + from.name + " (" + std::to_string(ls.flights) + " flights)";
    });
  });
  for (const LocalSearch& ls : searches) {
    result.flights += ls.flights;
    if (lower(ls.best.margin, result.worst.margin)) result.worst = ls.best;
  }
  return result;
}

}  // namespace spinfin::studies
