#pragma once
// Writing one flight: trajectory.csv (angles in degrees, every column named with its unit) and
// the summary JSON (keys listed in docs/resonance-metrics.md; never NaN).
#include <filesystem>
#include <memory>
#include <ostream>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/flight/trajectory.hpp"
#include "studies/scenario/flight_scenario.hpp"

namespace spinfin::studies {

// The text of trajectory.csv: header, then one line per row, numbers as printf's %.10g.
std::string trajectory_csv(const flight::FlightResult& r);
void write_trajectory_csv(std::ostream& out, const flight::FlightResult& r);
nlohmann::ordered_json flight_summary_json(const flight::FlightResult& r);
// Where the damping came from: roll_damping_per_rad / pitch_damping_per_rad (the scenario's
// override, null when the models supply it), *_source ("override", "fin_table" / "body_and_fin_tables",
// "linear_input") and the range the applied value took over the rows (clp_per_rad_range,
// cmq_per_rad_range).
nlohmann::ordered_json damping_summary_json(const FlightScenario& s, const flight::FlightResult& r);
// The summary with "damping" (damping_summary_json) added: what `spinfin fly` writes.
nlohmann::ordered_json flight_summary_json(const flight::FlightResult& r, const FlightScenario& s);
// DIR/trajectory.csv and DIR/summary.json, replaced together (engine/core/atomic_file.hpp): a
// write error (full disk) throws WriteError and leaves both files of an earlier run as they were.
// Throws OutputDirError (exit 2) unless `dir` is missing, empty (lock and temporary files aside)
// or holds the flight of this same scenario (summary.json's scenario_hash): `fly` does not mix a
// new flight into another scenario's folder unless told to (--force).
void require_flight_folder(const std::filesystem::path& dir, const FlightScenario& s);
void write_flight_outputs(const std::filesystem::path& dir, const flight::FlightResult& r, const FlightScenario& s);

// The same files written while the flight runs: fly()'s row sink hands each settled run of rows
// to add(), which copies them; pieces of rows are formatted by tasks of the caller's arena
// (beside the flight, and in parallel with each other) and appended to trajectory.csv's
// temporary file in order, so the bytes are write_flight_outputs' whatever the thread count.
// The constructor opens trajectory.csv's temporary file (WriteError if it cannot, before any
// flight); finish() writes summary.json, replaces both files together and returns the summary
// written (the first write error, e.g. a full disk, thrown as WriteError there); destroyed
// unfinished, it leaves the folder as it was. Construct it, add() and finish() inside the arena
// the formatting should use.
class FlightOutputStream {
 public:
  explicit FlightOutputStream(const std::filesystem::path& dir);
  ~FlightOutputStream();
  FlightOutputStream(const FlightOutputStream&) = delete;
  FlightOutputStream& operator=(const FlightOutputStream&) = delete;
  void add(std::span<const flight::TrajectoryRow> rows) noexcept;  // errors wait for finish()
  nlohmann::ordered_json finish(const flight::FlightResult& r, const FlightScenario& s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace spinfin::studies
