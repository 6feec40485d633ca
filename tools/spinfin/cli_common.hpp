#pragma once
// Shared pieces of the command line: option validators whose messages name the allowed range,
// JSON printing, and the error convention (one line on stderr, exit code 2).
#include <CLI/CLI.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace spinfin::cli {

inline constexpr int kUsageError = 2;
inline constexpr double kInf = HUGE_VAL;

// The interval a number must lie in, and why: [min, max], or open at an end when `open_*`.
struct Allowed {
  double min = 0.0;
  double max = 0.0;
  bool open_min = false;
  bool open_max = false;
  std::string why;

  bool contains(double x) const;
  std::string text() const;  // "(1, inf)", "[0, 60]"
};

// A number as the help texts and range messages show it: "1.4", "120", "inf".
std::string number_text(double x);

// A finite number within `allowed`: the message reads
// "value X is outside the allowed range (1, inf): <why>".
CLI::Validator number_in(const Allowed& allowed);
inline CLI::Validator number_in(double min, double max, bool open_min, bool open_max,
                                const std::string& why) {
  return number_in(Allowed{min, max, open_min, open_max, why});
}

// A JSON number; printed as null where it is not finite (JSON has no NaN).
nlohmann::ordered_json number_or_null(double x);

// Prints `j` to stdout (2-space indent). Non-finite numbers are written as null, never NaN; one
// under "status": "ok" turns the status into "error" with a "message" naming its pointer.
void print_json(const nlohmann::ordered_json& j);

// Where print_json sends the document instead of stdout while set (the Python module takes the
// one-point commands' results this way); null: stdout. Not thread-safe: one command at a time.
using JsonSink = void (*)(const nlohmann::ordered_json& j, void* context);
void set_json_sink(JsonSink sink, void* context);

// An error message as the command line prints it after "spinfin: error: ": one line (newlines
// become spaces), at most 1000 characters however long the offending input was.
std::string error_line(const std::string& message);

// Each subcommand registers itself; `run` holds what happens when it was chosen.
using Registration = void (*)(CLI::App& app);
void register_shock(CLI::App& app);
void register_expansion(CLI::App& app);
void register_cone(CLI::App& app);
void register_atmosphere(CLI::App& app);
void register_report(CLI::App& app);
void register_plot(CLI::App& app);
void register_crossflow(CLI::App& app);
void register_body(CLI::App& app);
void register_study(CLI::App& app);
void register_merge(CLI::App& app);
void register_optimize(CLI::App& app);  // cmd_optimize.cpp
void register_fly(CLI::App& app);
void register_sample(CLI::App& app);  // cmd_sample.cpp
void register_fins(CLI::App& app);   // cmd_fins.cpp
void register_table(CLI::App& app);  // cmd_fins.cpp

}  // namespace spinfin::cli
