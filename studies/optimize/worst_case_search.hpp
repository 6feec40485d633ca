#pragma once
// The inner search of the worst-case loop: the draw of the tolerance box at which a design's
// margin (value - min, or max - value, of one worst-case constraint) is smallest.
//
//   1. screening, in one parallel batch: every corner of the box's continuous parameters (at most
//      2^10; a choice parameter takes its values in turn) and `screen` Latin-hypercube points;
//   2. local searches from the `starts` lowest screened draws: NLopt LN_BOBYQA (Powell 2009) on the
//      continuous parameters scaled to [0, 1] (choices held), `local_evaluations` flights each,
//      the starts in parallel.
//
// The lowest margin met anywhere is the answer, with how it was found. The margin of a
// trajectory is often a step (capture is a bifurcation), where a local search does little: the
// corners and the screen carry most of the search. Deterministic: seeded screen, BOBYQA has no
// randomness, every start's flights in its own slot.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/optimize/optimization_spec.hpp"
#include "studies/run/runner.hpp"

namespace spinfin::studies {

struct WorstDraw {
  std::vector<nlohmann::json> values;  // the sample parameters' values
  Row row;
  double margin = 0.0;                 // NaN when the flight gave no value
  std::string found_by;                // "corner 5", "screen point 12", "local search from corner 5 (30 flights)"
};

struct WorstCaseResult {
  WorstDraw worst;
  std::uint64_t flights = 0;
};

// The worst draw of the box for the design `candidate` (a candidate document) and constraint `b`.
WorstCaseResult search_worst_draw(const OptimizationSpec& spec, const nlohmann::json& candidate, const MetricBound& b,
                                  int threads);

}  // namespace spinfin::studies
