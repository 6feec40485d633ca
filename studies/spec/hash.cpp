#include "studies/spec/hash.hpp"

#include <array>

namespace spinfin::studies {

std::uint64_t json_hash(const nlohmann::json& j) { return fnv1a64(j.dump()); }

std::string hash_text(std::uint64_t h) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string s = "fnv1a64:";
  for (int shift = 60; shift >= 0; shift -= 4) s += kHex[(h >> shift) & 0xfU];
  return s;
}

}  // namespace spinfin::studies
