#pragma once
// append_g10: the bytes printf("%.10g", x) prints (what an ostream at precision 10 printed for
// trajectory.csv), without printf. Costs several times less than std::to_chars with a precision,
// which formats through Ryu's printf path: trajectory.csv's 400,000 numbers were half of a
// `spinfin fly` process (docs/performance.md). Exact: the ten digits come from the double's
// 53-bit mantissa times a 64-bit power of ten in 128-bit integers, whose error (<= 2^-64
// relative) is far below the rounding decision; a value too close to a tie, outside
// 1e-18..1e27, zero or not finite goes through std::to_chars (printf's %.*g by the standard).
#include <string>

namespace spinfin::studies {

void append_g10(std::string& out, double x);

// The same bytes written at `p`, which has room for kG10MaxChars (the bytes past the returned
// end up to p + kG10MaxChars may be overwritten with scratch); returns their end (for writers
// that fill a buffer of many numbers, trajectory.csv's rows).
inline constexpr int kG10MaxChars = 32;  // the longest %.10g text ("-1.234567891e-300") fits
char* write_g10(char* p, double x);

}  // namespace spinfin::studies
