#pragma once
// A body table (flight::TabulatedBodyAero) as a file of the table cache, beside the fin tables:
// binary, host layout, headed by the key of everything that produced it (table_aero.hpp's
// body_table_key: geometry, moment reference, grids, gas, body-model revision, spinfin version).
// A file whose key differs, or that is short, foreign or malformed, is not read; saving replaces
// the file whole or not at all (engine/core/atomic_file), so concurrent flights never read half a
// table. The doubles are stored bit for bit: a table read back gives the same coefficients.
#include <cstdint>
#include <optional>
#include <string>

#include "engine/flight/tabulated_body_aero.hpp"

namespace spinfin::vehicle {

// The file's name in a cache folder: body-table-<key as 16 hex digits>.bin.
std::string body_table_file_name(std::uint64_t key);

void save_body_table(const std::string& path, const flight::TabulatedBodyAero& table, std::uint64_t key);
// The table in `path` if it is a body table file with this key; nullopt otherwise. A file with
// this key whose checksum does not match, or that holds a non-finite value, is damaged:
// `damage` says why (else left empty).
std::optional<flight::TabulatedBodyAero> load_body_table(const std::string& path, std::uint64_t key,
                                                         std::string* damage = nullptr);

}  // namespace spinfin::vehicle
