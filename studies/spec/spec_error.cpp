#include "studies/spec/spec_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace spinfin::studies {

namespace {
std::string message(const std::string& pointer, const std::string& reason,
                    const nlohmann::json* value) {
  std::string m = (pointer.empty() ? std::string("/") : pointer) + ": " + reason;
  if (value != nullptr) m += " (value: " + short_dump(*value) + ")";
  return m;
}
}  // namespace

SpecError::SpecError(std::string pointer, std::string reason, const nlohmann::json* value)
    : std::invalid_argument(message(visible(pointer), visible(reason), value)),
      pointer_(visible(pointer)),
      reason_(visible(reason)) {}

SpecError relocated(const SpecError& e, const std::string& pointer) {
  // what() is "<pointer>: <reason>[ (value: ...)]": keep everything after the reason too.
  const std::string what = e.what();
  const std::size_t reason_end = (e.pointer().empty() ? 1 : e.pointer().size()) + 2 + e.reason().size();
  return SpecError(pointer, e.reason() + (reason_end < what.size() ? what.substr(reason_end) : std::string()));
}

std::string excerpt(std::string_view text, std::size_t max_chars) {
  return text.size() <= max_chars ? std::string(text) : std::string(text.substr(0, max_chars)) + "...";
}

namespace {
bool has_non_finite(const nlohmann::json& j) {
  if (j.is_number_float()) return !std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const auto& v : j)
      if (has_non_finite(v)) return true;
  return false;
}
// A copy whose non-finite numbers are marker strings, turned into bare inf / -inf / nan below.
nlohmann::json marked(const nlohmann::json& j) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    return std::isnan(j.get<double>()) ? "\x01nan\x01" : j.get<double>() > 0 ? "\x01inf\x01" : "\x01-inf\x01";
  if (!j.is_structured()) return j;
  nlohmann::json copy = j;
  for (auto& v : copy) v = marked(v);
  return copy;
}
}  // namespace

std::string visible(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
      continue;
    }
    char escape[8];
    std::snprintf(escape, sizeof escape, "\\u%04x", u);
    out += escape;
  }
  return out;
}

std::string short_dump(const nlohmann::json& j, std::size_t max_chars) {
  std::string s;
  if (has_non_finite(j)) {
    s = marked(j).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    for (const char* word : {"nan", "-inf", "inf"})
      for (std::size_t at; (at = s.find(std::string("\"\\u0001") + word + "\\u0001\"")) != std::string::npos;)
        s.replace(at, std::strlen(word) + 14, word);
  } else {
    s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }
  if (s.size() > max_chars) s = s.substr(0, max_chars) + "...";
  return s;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Optimal string alignment (Damerau-Levenshtein without repeated edits of a substring): a
  // swapped pair of letters, the commonest typo ("rnage"), costs 1, not 2.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string closest(std::string_view word, const std::vector<std::string>& candidates) {
  // Bounded, so a 64 KiB key or a base with a million keys costs microseconds, not minutes:
  // words are compared by their first kMatchChars characters (keys are far shorter), and at
  // most kMatchCandidates candidates are scanned.
  constexpr std::size_t kMatchChars = 64, kMatchCandidates = 10'000;
  const std::string_view w = word.substr(0, kMatchChars);
  std::string best;
  std::size_t best_distance = SIZE_MAX;
  for (std::size_t i = 0; i < candidates.size() && i < kMatchCandidates; ++i) {
    const std::size_t d = edit_distance(w, std::string_view(candidates[i]).substr(0, kMatchChars));
    if (d < best_distance) best_distance = d, best = candidates[i];
  }
  return best;
}

std::string unknown_key_reason(std::string_view key, const std::vector<std::string>& valid) {
  std::string r = "unknown key '" + excerpt(key) + "'";
  if (valid.empty()) return r + " (no keys are allowed here)";
  r += " (closest valid key: '" + closest(key, valid) + "'; valid keys:";
  for (std::size_t i = 0; i < valid.size(); ++i) r += (i ? ", " : " ") + valid[i];
  return r + ")";
}

}  // namespace spinfin::studies
