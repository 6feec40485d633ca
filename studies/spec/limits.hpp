#pragma once
// Bounds on the work and memory one input may ask for, checked before anything is allocated or
// run. Every refusal reads the same way, from here: what was asked, what it would cost, the
// limit ("100000001 values (about 1.6 GB), more than the 10000000 allowed"), so a typo in a
// step or a count is one clear line (exit 2), not minutes of swapping or std::bad_alloc.
#include <cstdint>
#include <optional>
#include <string>

namespace spinfin::studies {

inline constexpr std::uint64_t kMaxListValues = 10'000'000;         // one parameter's or CLI option's list
inline constexpr std::uint64_t kMaxSamples = 1'000'000'000'000;     // one study (a grid, a Monte Carlo design)
inline constexpr double kMaxTableBytes = 1024.0 * 1024.0 * 1024.0;  // one in-memory table or design: 1 GiB
// Dimensions of the Sobol' sequence (boost::random::sobol, Joe & Kuo direction numbers): a sobol
// design of d parameters uses 2 d (its matrices A and B).
inline constexpr int kMaxSobolDimensions = 3667;

// The number of points from, from + step, ... up to `to` (the end included when the step divides
// the span to within 1e-9 of a step), or nullopt when step <= 0, to < from, or the count is
// beyond 2^53 (so converting it to an integer is exact and defined).
std::optional<std::uint64_t> points_in_range(double from, double to, double step);

// "940 B", "12 MB", "1.8 GB" (decimal units).
std::string byte_text(double bytes);

// "" when `count` items of `bytes_each` fit both `max_count` and kMaxTableBytes (bytes_each 0:
// the count alone); else the reason, e.g. "100000001 values (about 1.6 GB), more than the
// 10000000 allowed" (numbers in %.15g). `noun` is plural ("values", "samples", "nodes").
std::string beyond_limit(double count, double max_count, double bytes_each, const std::string& noun);

}  // namespace spinfin::studies
