#pragma once
// Fingerprints of a resolved study (resume and merge refuse outputs of a different study) and
// keys of shared caches: FNV-1a 64 (engine/core/fnv1a.hpp) of canonical JSON.
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/core/fnv1a.hpp"

namespace spinfin::studies {

using spinfin::fnv1a64;  // engine/core/fnv1a.hpp

// Hash of the canonical dump of `j` (nlohmann::json keeps object keys sorted, numbers are
// written in shortest round-trip form, so equal documents give equal bytes).
std::uint64_t json_hash(const nlohmann::json& j);

// "fnv1a64:" followed by 16 lowercase hex digits.
std::string hash_text(std::uint64_t h);

}  // namespace spinfin::studies
