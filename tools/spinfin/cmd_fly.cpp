// `spinfin fly SCENARIO.json --out DIR`: one 6-DOF trajectory; writes DIR/trajectory.csv and
// DIR/summary.json and prints the summary. A bad scenario exits 2 naming the JSON pointer; a
// --out that is a file, cannot be created or is in use by another spinfin (folder lock,
// studies/output/output_lock.hpp) exits 2 before anything is computed. Both files are replaced
// together or not at all: a full disk exits 1 and leaves an earlier run's files intact.
// Table aerodynamics ("aero": {"model": "tables"}): the fin and body tables are cached in
// --cache-dir (default $XDG_CACHE_HOME/spinfin or ~/.cache/spinfin; each reused while the hash of
// its inputs matches).
// A non-empty --out holding another scenario's flight (or no flight) is refused unless --force. Progress on stderr: a line
// when tables are built and every 2 s of wall time during the trajectory. trajectory.csv is written
// while the trajectory runs (studies::FlightOutputStream).
#include <oneapi/tbb/task_arena.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "engine/flight/fly.hpp"
#include "engine/vehicle/table_aero.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/scenario/flight_output.hpp"
#include "studies/scenario/flight_scenario.hpp"
#include "studies/scenario/unusual_inputs.hpp"
#include "tools/spinfin/cli_common.hpp"
#include "tools/spinfin/cli_options.hpp"
#include "tools/spinfin/fly_run.hpp"
#include "tools/spinfin/provenance.hpp"

namespace spinfin::cli {

namespace {
struct FlyOptions : FlyRun {
  std::string scenario;
};
using Clock = std::chrono::steady_clock;
// The user's cache, not a folder of whatever directory fly runs in: $XDG_CACHE_HOME/spinfin, else
// ~/.cache/spinfin (XDG Base Directory Specification); neither set: in memory only.
std::string default_cache_dir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x != '\0') return (std::filesystem::path(x) / "spinfin").string();
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') return (std::filesystem::path(h) / ".cache" / "spinfin").string();
  return "";
}
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

// The flight's answer in words on stderr after its summary JSON (issue 29): "spinfin fly: locks
// in at 4.28 s (decided in valid flow; margin -0.589), alpha diverges at 4.82 s; peak alpha 8.86
// deg at 35.00 s; final spin 1.04 Hz; status ok".

std::string flight_answer_line(const nlohmann::ordered_json& s) {
  const auto number = [&](const char* key, const char* format) {
    if (!s.contains(key) || !s[key].is_number()) return std::string("?");
    char text[48];
    std::snprintf(text, sizeof text, format, s[key].get<double>());
    return std::string(text);
  };
  const auto validity = [&](const std::string& outcome) {
    const std::string status = s.value(outcome + "_status", std::string("ok"));
    return status == "ok" ? std::string("decided in valid flow") : "decided under " + status;
  };
  std::string line = "spinfin fly: ";
  line += s.value("lock_in", false) ? "locks in at " + number("lock_in_time_s", "%.2f") + " s" : std::string("no lock-in");
  line += " (" + validity("lock_in") + "; margin " + number("lock_in_margin", "%+.3f") + ")";
  if (s.value("alpha_divergence", false)) line += ", alpha diverges at " + number("alpha_divergence_time_s", "%.2f") + " s";
  if (s.value("recovered", false)) line += ", recovers";
  line += "; peak alpha " + number("peak_alpha_deg", "%.3g") + " deg at " + number("peak_alpha_time_s", "%.2f") + " s";
  line += "; final spin " + number("final_spin_hz", "%.3g") + " Hz; status " + s.value("status", std::string("?"));
  return line;
}

nlohmann::ordered_json fly_scenario(const studies::FlightScenario& s, const FlyRun& o) {
  const RunRecord record("fly", o.threads);
  if (!o.quiet)
    for (const std::string& w : studies::unusual_scenario_inputs(s))  // legal, but far from the checked cases
      std::fprintf(stderr, "spinfin fly: warning: %s\n", w.c_str());
  // The output folder before the flight, so a bad or busy --out costs nothing; held to the end.
  const std::filesystem::path dir(o.out_dir);
  const studies::OutputLock lock = studies::OutputLock::folder(dir);
  if (!o.force) studies::require_flight_folder(dir, s);
  const auto atmosphere = studies::make_atmosphere(s.atmosphere);
  const auto t0 = Clock::now();
  const auto aero = studies::make_aero(s, o.no_cache ? "" : (o.cache_dir.empty() ? default_cache_dir() : o.cache_dir), o.threads);
  if (const auto* t = dynamic_cast<const vehicle::TableAero*>(aero.get()); t && !o.quiet) {
    auto origin = [](const vehicle::TableFile& f) {
      return f.path.empty() ? std::string("in memory") : (f.reused ? "reused " : "built, saved ") + f.path;
    };
    std::fprintf(stderr, "spinfin fly: tables ready in %.2f s (body table %s; fin table %s)\n", seconds_since(t0),
                 origin(t->body_table_file()).c_str(), origin(t->fin_table_file()).c_str());
  }
  const auto t1 = Clock::now();
  double last = 0.0;
  const double t_end = s.config.stop.max_time_s;
  // trajectory.csv is formatted and written by the arena's other threads while the flight runs
  // (FlightOutputStream: the same bytes on any thread count); both files replace the folder's
  // together at the end.
  flight::FlightResult r;
  nlohmann::ordered_json summary;
  tbb::task_arena arena(o.threads > 0 ? o.threads : tbb::task_arena::automatic);
  arena.execute([&] {
    studies::FlightOutputStream out(dir);
    r = flight::fly(
        s.config, *aero, *atmosphere,
        [&](double t) {
          const double w = seconds_since(t1);
          if (o.quiet || w - last < 2.0) return;
          last = w;
          std::fprintf(stderr, "spinfin fly: t = %.2f / %.2f s simulated, %.1f s wall\n", t, t_end, w);
        },
        [&out](std::span<const flight::TrajectoryRow> rows) { out.add(rows); });
    summary = out.finish(r, s);
  });
  record.write(dir);
  return summary;
}

void register_fly(CLI::App& app) {
  auto o = std::make_shared<FlyOptions>();
  CLI::App* cmd = app.add_subcommand("fly", "one 6-DOF flight of a scenario: DIR/trajectory.csv, summary.json (lock-in, divergence, when and how validly decided)");
  as_file(cmd->add_option("SCENARIO", o->scenario, "flight scenario (JSON, configs/scenarios/README.md)"))->required();
  as_dir(cmd->add_option("--out", o->out_dir, "output folder (created if missing)"))->required();
  as_dir(cmd->add_option("--cache-dir", o->cache_dir,
                         "fin and body aerodynamic table cache for table aerodynamics (default $XDG_CACHE_HOME/spinfin, else ~/.cache/spinfin)"));
  cmd->add_flag("--no-cache", o->no_cache, "build the fin and body tables in memory only");
  cmd->add_flag("--force", o->force, "overwrite an --out folder that holds another scenario's flight (or other files)");
  cmd->add_option("--threads", o->threads,
                  "threads for building the aerodynamic tables and formatting trajectory.csv (default 0 = "
                  "all cores; the trajectory itself runs on one thread)")
      ->check(number_in(0, 1024, false, false, "thread count"));
  cmd->callback([o] {
    const nlohmann::ordered_json summary = fly_scenario(studies::load_flight_scenario(o->scenario), *o);
    print_json(summary);
    std::fprintf(stderr, "%s\n", flight_answer_line(summary).c_str());
  });
}

}  // namespace spinfin::cli
