#pragma once
// Raw little-endian (host layout) values and length-prefixed double vectors for the table files
// of the cache (fin tables, body tables): written whole through engine/core/atomic_file, read back
// with every length checked so a short or foreign file is refused, never half read. The file
// ends with the FNV-1a 64 of every byte before it (with_checksum / read_checksummed), so a table
// damaged on disk or edited by hand is told from one this code wrote and rebuilt, not used.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "engine/core/fnv1a.hpp"

namespace spinfin::binary {

template <class T>
void put(std::ostream& o, const T& x) {
  o.write(reinterpret_cast<const char*>(&x), sizeof(T));
}
template <class T>
bool get(std::istream& in, T& x) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(&x), sizeof(T)));
}

inline void put_vector(std::ostream& o, const std::vector<double>& v) {
  put(o, static_cast<std::uint64_t>(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
}
// False (v unspecified) when the file ends early or claims more than max_size values.
inline bool get_vector(std::istream& in, std::vector<double>& v, std::uint64_t max_size) {
  std::uint64_t n = 0;
  if (!get(in, n) || n > max_size) return false;
  v.resize(static_cast<std::size_t>(n));
  return static_cast<bool>(in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(double))));
}

// `bytes` followed by their FNV-1a 64 (8 bytes, host layout).
inline std::string with_checksum(std::string bytes) {
  const std::uint64_t sum = fnv1a64(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return bytes;
}

// The contents of `path` without their trailing checksum; nullopt when the file cannot be read
// (`why` left empty: a missing file is no damage), is larger than `max_bytes`, or its checksum
// does not match (`why` says so).
inline std::optional<std::string> read_checksummed(const std::string& path, std::uint64_t max_bytes, std::string* why) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  const std::streamoff size = in.tellg();
  if (size < static_cast<std::streamoff>(sizeof(std::uint64_t)) || static_cast<std::uint64_t>(size) > max_bytes) {
    if (why) *why = "its size (" + std::to_string(size) + " bytes) is not that of a table";
    return std::nullopt;
  }
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), size)) return std::nullopt;
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - sizeof stored, sizeof stored);
  bytes.resize(bytes.size() - sizeof stored);
  if (fnv1a64(bytes) != stored) {
    if (why) *why = "its checksum does not match its contents (damaged or edited)";
    return std::nullopt;
  }
  return bytes;
}

// Index of the first value of `v` that is not finite, or -1.
inline long first_non_finite(const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return static_cast<long>(i);
  return -1;
}

}  // namespace spinfin::binary
