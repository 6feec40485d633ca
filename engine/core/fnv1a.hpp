#pragma once
// FNV-1a 64-bit (Fowler, Noll, Vo): a small, fully specified hash that fingerprints the inputs of
// cached tables (fin table files, shared body tables) and, in studies/, resolved studies. Not
// cryptographic: it guards against accidents (an edited input), not adversaries.
#include <cstdint>
#include <string_view>

namespace spinfin {

inline constexpr std::uint64_t kFnv1a64Basis = 0xcbf29ce484222325ULL;

// `basis` chains hashes: fnv1a64(b, fnv1a64(a)) is the hash of a followed by b.
inline std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t basis = kFnv1a64Basis) {
  constexpr std::uint64_t kPrime = 0x100000001b3ULL;
  std::uint64_t h = basis;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= kPrime;
  }
  return h;
}

}  // namespace spinfin
