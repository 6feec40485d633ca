#pragma once
// A worst case over the tolerance box ({"output", "min" | "max", "over": "worst_case"}; docs/
// optimize.md, "Worst case over the tolerance box"): every sample parameter has a bounded
// distribution (uniform, truncated_normal: [min, max]; choice: its values), and the design must
// pass the worst draw of the whole box, not of a sample set. A cutting-plane (scenario) loop:
// optimize over a scenario set, search the box for the design's worst draw, add it, again.
#include <cstdint>

namespace spinfin::studies {

struct WorstCaseSettings {
  std::uint64_t screen = 64;             // Latin-hypercube points of the box screened besides its corners
  std::uint64_t starts = 4;              // local searches from the worst screened points
  std::uint64_t local_evaluations = 30;  // flights per local search (NLopt LN_BOBYQA on the box)
  std::uint64_t max_iterations = 8;      // scenario-set rounds
  std::uint64_t seed = 1;                // of the screening points
};

}  // namespace spinfin::studies
