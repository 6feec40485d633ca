#include "studies/spec/limits.hpp"

#include <cmath>
#include <cstdio>

namespace spinfin::studies {

std::optional<std::uint64_t> points_in_range(double from, double to, double step) {
  if (!(std::isfinite(from) && std::isfinite(to) && std::isfinite(step) && step > 0.0 && to >= from)) return std::nullopt;
  // to - from may overflow (from -1e308 to 1e308) where the count does not: then in two parts.
  const double span_in_steps = std::isfinite(to - from) ? (to - from) / step : to / step - from / step;
  const double intervals = std::floor(span_in_steps + 1e-9);  // 1e-9: (1 - 0) / 0.1 = 9.999...
  if (!(intervals < 9007199254740992.0)) return std::nullopt;      // 2^53 (also catches inf)
  return static_cast<std::uint64_t>(intervals) + 1;
}

std::string byte_text(double bytes) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) bytes /= 1000.0, ++u;
  char buf[48];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return buf;
}

std::string beyond_limit(double count, double max_count, double bytes_each, const std::string& noun) {
  const double bytes = count * bytes_each;
  const bool too_many = count > max_count, too_big = bytes > kMaxTableBytes;
  if (!too_many && !too_big) return "";
  char n[32];
  std::snprintf(n, sizeof n, "%.15g", count);
  std::string why = std::string(n) + " " + noun;
  if (bytes_each > 0.0) why += " (about " + byte_text(bytes) + ")";
  if (too_many) {
    char m[32];
    std::snprintf(m, sizeof m, "%.15g", max_count);
    return why + ", more than the " + m + " allowed";
  }
  return why + ", more than the " + byte_text(kMaxTableBytes) + " one input may take";
}

}  // namespace spinfin::studies
