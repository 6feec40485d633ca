#pragma once
// The flight's aerodynamics of a finned sphere-cone from tables, assembled in one place:
//   body table  engine/body's surface-flow coefficients about the moment reference over a Mach x
//               alpha grid -> flight::TabulatedBodyAero (optionally through the same folder of
//               table files, body_table_file.hpp);
//   fin table   engine/fins' AeroTable over Mach x alpha x roll x cant (optionally through a
//               folder of table files), read by flight::TableFinAero (full nonlinear or
//               cant-only linear);
//   composite   flight::CompositeAero with the damping derivatives and the trim asymmetry.
// Flights that share tables (a study's samples) hand in a TableStore; the keys are decided here.
// Built once before the trajectory (tens to hundreds of ms), then read-only (thread-safe).
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/fins/aero_table.hpp"
#include "engine/flight/composite_aero.hpp"
#include "engine/flight/table_fin_aero.hpp"
#include "engine/flight/tabulated_body_aero.hpp"
#include "engine/vehicle/vehicle.hpp"

namespace spinfin::vehicle {

// Bump when the body's pressure model or its table changes so stale body table files are rebuilt
// (the spinfin version is in the key too). 2: node statuses combined with leeward_expansion_limit
// as mild as vacuum_limit (status_severity, issue 27).
inline constexpr int kBodyTableRevision = 2;

struct TableAeroOptions {
  // Axial station of the moment reference (the mass centre), calibers aft of the nose tip: the
  // body's moments are taken about it (the fins' axial arms are measured from it too).
  double moment_reference_calibers = 0.0;
  flight::FinModelMode fins = flight::FinModelMode::full;
  bool with_fins = true;             // false: bare body (fins table not built)
  fins::TableGrid fin_grid;          // Mach, alpha (rad), cant (rad), roll_count
  std::vector<double> body_mach;     // body table grid; empty = fin_grid.mach
  std::vector<double> body_alpha;    // rad; empty = fin_grid.alpha
  flight::DampingDerivatives damping;
  flight::TrimAsymmetry trim;
  std::string cache_dir;             // folder of fin and body table files; empty = no file
  // A prebuilt fin table file (`spinfin table --out`), used on its own grid instead of building
  // one (fin_grid and cache_dir then play no part in the fins): refused (PrebuiltFinTableError)
  // unless it was built for this fin set, fin model options and spinfin version.
  std::string fin_table_file;
  // Free-stream unit Reynolds number of the fin table's surface flow (the `auto` entropy
  // model's entropy-layer swallowing; vehicle lengths in metres). Unset: Re 1e6 on the base
  // diameter.
  std::optional<double> reynolds_per_metre;
  // Told when a cached table file was found damaged and rebuilt (its path and why); the
  // command line says it on stderr. Unset: rebuilt silently.
  std::function<void(const std::string&)> note;
};

// Where tables shared between flights live (a study's cache): asked by key, handed the build
// for a key it does not hold yet. Equal keys, equal tables.
class TableStore {
 public:
  virtual ~TableStore() = default;
  virtual std::shared_ptr<const flight::TabulatedBodyAero> body_table(
      std::uint64_t key, const std::function<flight::TabulatedBodyAero()>& build) = 0;
  virtual std::shared_ptr<const fins::AeroTable> fin_table(std::uint64_t key,
                                                           const std::function<fins::AeroTable()>& build) = 0;
};

// Where a flight's table came from: its file (empty: none, built in memory or shared) and
// whether that file was current (read, not built).
struct TableFile {
  std::string path;
  bool reused = false;
};
using FinTableFile = TableFile;

class TableAero final : public flight::AeroModel {
 public:
  // Over tables built before (shared, read-only); `fin_table` is null when !options.with_fins.
  TableAero(const Vehicle& vehicle, std::shared_ptr<const flight::TabulatedBodyAero> body,
            std::shared_ptr<const fins::AeroTable> fin_table, const TableAeroOptions& options,
            TableFile fin_file = {}, TableFile body_file = {});
  TableAero(const TableAero&) = delete;
  TableAero& operator=(const TableAero&) = delete;

  flight::AeroCoefficients coefficients(const flight::FlightCondition& c) const override {
    return composite_->coefficients(c);
  }
  void turned_coefficients(std::span<const flight::FlightCondition> turned,
                           std::span<flight::AeroCoefficients> out) const override {
    composite_->turned_coefficients(turned, out);
  }
  flight::StaticStability stability(double mach, double alpha_total) const override {
    return composite_->stability(mach, alpha_total);
  }
  // The fin table's: at its Mach nodes for its Reynolds number, linear between (as the table).
  std::optional<double> entropy_swallowed_fraction(double mach) const override;
  const fins::AeroTable* fin_table() const { return table_.get(); }
  const TableFile& fin_table_file() const { return file_; }
  const TableFile& body_table_file() const { return body_file_; }

 private:
  std::shared_ptr<const flight::TabulatedBodyAero> body_;
  std::shared_ptr<const fins::AeroTable> table_;
  std::unique_ptr<flight::TableFinAero<fins::AeroTable>> fins_;
  std::unique_ptr<flight::CompositeAero> composite_;
  // The fin table's entropy-swallowed fraction at its Mach nodes (empty without fins), each
  // computed on first use (one Taylor-Maccoll solution, ~0.04 ms: half of a cached table flight's
  // set-up when computed for all nodes, of which a short flight reads a few). Thread-safe.
  double swallowed_at(std::size_t node) const;
  Vehicle vehicle_;
  FinModelOptions fin_options_;
  std::vector<double> swallowed_mach_;
  mutable std::vector<double> swallowed_;
  std::unique_ptr<std::once_flag[]> swallowed_once_;
  TableFile file_, body_file_;
};

// The one entry: body table, fin table (unless !options.with_fins) and composite. With a store
// the tables come from it (built there by the first flight that needs them); without one they
// are built for this flight, the fin table through options.cache_dir's files when set.
// `threads` builds the tables (0 = all cores).
std::unique_ptr<TableAero> table_aero(const Vehicle& vehicle, const TableAeroOptions& options,
                                      TableStore* store = nullptr, int threads = 0);

// The parts, for benchmarks and tests. The body table over options.body_mach x
// options.body_alpha (default: the fin grid's), built; load_or_build_body_table reads it from
// options.cache_dir's file body-table-<key>.bin when current and builds and saves it otherwise
// (no cache_dir: built). The fin table through options.cache_dir's files when set (*reused: the
// file was current; *cache_path: its name). Keys: equal keys, equal tables; the fin table's is
// its content hash (fins::AeroTable::hash_of, also its file name); the body table's covers the
// geometry, moment reference, both grids, the gas, kBodyTableRevision and the spinfin version
// (the body's coefficients are pressure integrals: the entropy model and Reynolds number, which
// change only the fins' surface state, do not enter them).
// `threads` builds the body table's Mach nodes in parallel as the fin table's (0 = all cores, or
// the caller's arena inside a study).
flight::TabulatedBodyAero build_body_table(const Vehicle& vehicle, const TableAeroOptions& options, int threads = 0);
flight::TabulatedBodyAero load_or_build_body_table(const Vehicle& vehicle, const TableAeroOptions& options,
                                                   int threads = 0, bool* reused = nullptr,
                                                   std::string* cache_path = nullptr);
std::uint64_t body_table_key(const Vehicle& vehicle, const TableAeroOptions& options);
// With options.fin_table_file, the fin table is that file (read_prebuilt_fin_table; *reused true).
fins::AeroTable build_fin_table(const Vehicle& vehicle, const TableAeroOptions& options, int threads = 0,
                                bool* reused = nullptr, std::string* cache_path = nullptr);
std::uint64_t fin_table_key(const Vehicle& vehicle, const TableAeroOptions& options);

// A prebuilt fin table that is not a readable table file, or whose stored hash differs from
// fins::AeroTable::hash_of(this vehicle's fin inputs, the file's own grid).
struct PrebuiltFinTableError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};
fins::AeroTable read_prebuilt_fin_table(const Vehicle& vehicle, const TableAeroOptions& options);

}  // namespace spinfin::vehicle
