#pragma once
// Sobol' sensitivity indices of one output from the rows of a `sobol` design
// (studies/design/design.hpp): per base point j the output at A_j, B_j and A_B^(i)_j (A with
// parameter i taken from B).
//
//   V    = the variance of the 2N values f(A_j), f(B_j);
//   S_i  = (1/N) sum_j f(B_j) (f(A_B^(i)_j) - f(A_j)) / V         first order (Saltelli et al.
//          2010, Comput. Phys. Commun. 181, 259-270, Table 2 (b); Sobol' 2007);
//   ST_i = (1/(2N)) sum_j (f(A_j) - f(A_B^(i)_j))^2 / V            total (Jansen 1999, Comput.
//          Phys. Commun. 117, 35-43; Saltelli 2010 Table 2 (f)).
//
// Intervals: the 95% percentile bootstrap over base points (Archer, Saltelli & Sobol' 1997,
// J. Stat. Comput. Simul. 58, 99-120): `resamples` resamplings of the N blocks with
// replacement, each drawn from its own stream (seed, resample), so the intervals are the same
// bytes for any thread count or resume. A yes/no outcome enters as 0/1: its indices are those of
// the variance of the indicator. V = 0 (every row the same value, e.g. a lock-in that never
// happens): no index is defined (NaN).
#include <cstdint>
#include <vector>

namespace spinfin::studies {

struct SobolBlock {
  double a = 0.0, b = 0.0;
  std::vector<double> ab;  // one per parameter
};

struct SobolIndex {
  double first = 0.0, first_low = 0.0, first_high = 0.0;
  double total = 0.0, total_low = 0.0, total_high = 0.0;
};

inline constexpr int kSobolBootstrapResamples = 1000;
inline constexpr std::uint64_t kBootstrapDomain = 0x424f'4f54'5354ULL;  // "BOOTST"

// The point estimates alone (no interval), over `blocks` picked by `pick` (index list; empty:
// all blocks in order).
std::vector<SobolIndex> sobol_point_estimates(const std::vector<SobolBlock>& blocks,
                                              const std::vector<std::uint32_t>& pick = {});

// Estimates and bootstrap intervals, one per parameter (blocks[j].ab.size() of them).
std::vector<SobolIndex> sobol_indices(const std::vector<SobolBlock>& blocks, std::uint64_t seed,
                                      int resamples = kSobolBootstrapResamples);

}  // namespace spinfin::studies
