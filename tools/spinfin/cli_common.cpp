#include "tools/spinfin/cli_common.hpp"

#include <charconv>
#include <iostream>
#include <sstream>

namespace spinfin::cli {

std::string number_text(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];  // the shortest text that reads back to x: 1.00000001, not 1
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

bool Allowed::contains(double x) const {
  const bool below = open_min ? x <= min : x < min;
  const bool above = open_max ? x >= max : x > max;
  return !below && !above;
}

std::string Allowed::text() const {
  return std::string(open_min ? "(" : "[") + number_text(min) + ", " + number_text(max) + (open_max ? ")" : "]");
}

CLI::Validator number_in(const Allowed& allowed) {
  const std::string range = allowed.text();
  return CLI::Validator(
      [allowed, range](std::string& text) -> std::string {
        double value = 0.0;
        const char* begin = text.data();
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(begin, end, value);
        if (ec != std::errc() || ptr != end || !std::isfinite(value))
          return "value '" + text + "' is not a finite number; allowed range " + range + ": " + allowed.why;
        if (!allowed.contains(value))
          return "value " + text + " is outside the allowed range " + range + ": " + allowed.why;
        return {};
      },
      range);
}

// A non-finite double stays a number here (dump() prints it as null) so that print_json can
// still tell a NaN from an intentional null.
nlohmann::ordered_json number_or_null(double x) { return nlohmann::ordered_json(x); }

namespace {
// The JSON pointer of the first number in `j` that is not finite, or "" when there is none.
std::string first_non_finite(const nlohmann::ordered_json& j, const std::string& at) {
  if (j.is_number_float() && !std::isfinite(j.get<double>())) return at.empty() ? "/" : at;
  if (j.is_object())
    for (const auto& [key, value] : j.items())
      if (auto p = first_non_finite(value, at + "/" + key); !p.empty()) return p;
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i)
      if (auto p = first_non_finite(j[i], at + "/" + std::to_string(i)); !p.empty()) return p;
  return "";
}

JsonSink g_json_sink = nullptr;
void* g_json_sink_context = nullptr;

void emit_json(const nlohmann::ordered_json& j) {
  if (g_json_sink) {
    g_json_sink(j, g_json_sink_context);
    return;
  }
  std::cout << j.dump(2) << '\n';
}
}  // namespace

void set_json_sink(JsonSink sink, void* context) {
  g_json_sink = sink;
  g_json_sink_context = context;
}

void print_json(const nlohmann::ordered_json& j) {
  // The last guard of every one-point command: a number that is not finite under status ok
  // would be an untrustworthy number reported as trustworthy, so the status says error and why.
  if (j.is_object() && j.value("status", "") == "ok") {
    if (const std::string where = first_non_finite(j, ""); !where.empty()) {
      nlohmann::ordered_json flagged = j;
      flagged["status"] = "error";
      flagged["message"] = "non-finite value at " + where + " with status ok: a numerical failure inside the "
                           "model's range (please report the command)";
      emit_json(flagged);
      return;
    }
  }
  emit_json(j);
}

std::string error_line(const std::string& message) {
  constexpr std::size_t kMaxErrorLine = 1000;
  std::string line = message.substr(0, kMaxErrorLine + 1);
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  if (message.size() > kMaxErrorLine) {
    line = line.substr(0, kMaxErrorLine);
    line += "... (";
    line += std::to_string(message.size() - kMaxErrorLine);
    line += " more characters)";
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

}  // namespace spinfin::cli
