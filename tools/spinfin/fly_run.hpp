#pragma once
// One flight of a scenario into an output folder, as `spinfin fly` runs it (cmd_fly.cpp); the
// Python module's spinfin.fly runs the same function.
#include <string>

#include <nlohmann/json.hpp>

#include "studies/scenario/flight_scenario.hpp"

namespace spinfin::cli {

struct FlyRun {
  std::string out_dir;
  std::string cache_dir;  // empty: $XDG_CACHE_HOME/spinfin, else ~/.cache/spinfin
  bool no_cache = false;
  bool force = false;
  int threads = 0;
  bool quiet = false;  // no warnings and progress lines on stderr
};

// Locks and checks out_dir, builds the aerodynamics, flies, writes trajectory.csv and
// summary.json together; returns the summary. Bad input or a busy folder: std::invalid_argument
// before anything is computed.
nlohmann::ordered_json fly_scenario(const studies::FlightScenario& s, const FlyRun& run);

// The flight's answer in words, as `spinfin fly` prints it on stderr after the summary.
std::string flight_answer_line(const nlohmann::ordered_json& summary);

}  // namespace spinfin::cli
