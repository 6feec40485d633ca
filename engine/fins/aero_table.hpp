#pragma once
// Aerodynamic table of one vehicle's fin set over Mach x total incidence alpha x vehicle roll
// phi x movable (control) cant, for the 6-DOF integrator.
//
// Contents per node: the FinSetLoads coefficients (fin_loads.hpp: roll, axial, normal, side,
// pitch, yaw, peak fin normal force, roll damping C_lp, pitch damping, the Magnus side force
// and yaw moment and the in-plane roll-rate normal force and pitching moment per rad of p_hat;
// non-rolling axes) and the worst panel
// status.
// Build: every (Mach, alpha) pair constructs the body's surface flow once (the costly part)
// and loops over cant and roll; pairs run in parallel with oneTBB in an arena of `threads`.
// File: binary, little-endian host layout, with a 64-bit FNV-1a hash of everything that
// produced it (vehicle description text, fin set, grid, panel options, surface-flow model
// identity, spinfin version and kFinModelRevision); load_or_build reuses a file whose hash
// matches and rebuilds otherwise.
//
// Interpolation: multilinear in (Mach, alpha, cant) on the given (possibly non-uniform) grids
// and linear, periodic in roll on a uniform grid over 360 deg: 16 nodes per lookup
// (lookup_smooth_roll: cubic in roll, C1 in roll, 32 nodes). The result
// is continuous (C0) in all four variables, piecewise smooth between grid lines, so adaptive
// ODE steppers see at most kinks on grid planes, never jumps. Outside the Mach/alpha/cant
// ranges the argument is clamped to the edge (documented, no extrapolation). The status of a
// lookup is the worst of its 16 nodes. Error against direct evaluation: tests/engine/fins/
// test_aero_table.cpp bounds it (see docs/fins.md for the figures).
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/fins/fin_loads.hpp"

namespace spinfin::fins {

// Bump when the fin or table physics changes so stale table files are rebuilt.
// 2: roll damping, planforms, shock_expansion; 3: the conical windward face reads the shared
// tangent-cone table (gas::ConeTable); 4: the fins' pitch damping (FinSetLoads::pitch_damping);
// 5: the fins' Magnus side force and yaw moment (FinSetLoads::magnus_*); 6: the in-plane
// roll-rate normal force and pitching moment (FinSetLoads::roll_rate_*); 7: the statuses of a node
// combined with leeward_expansion_limit as mild as vacuum_limit (status_severity, issue 27).
inline constexpr int kFinModelRevision = 7;

// The body's surface flow for one free-stream Mach and incidence (rad).
struct SurfaceFlowModel {
  std::string identity;  // describes the model and its options; part of the table hash
  std::function<RollFlow(double mach, double alpha)> at;
};

struct TableGrid {
  std::vector<double> mach;   // increasing, >= 1 value
  std::vector<double> alpha;  // rad, increasing
  std::vector<double> cant;   // control cant of the movable fins, rad, increasing
  int roll_count = 72;        // uniform roll nodes over [0, 2 pi): 72 = 5 deg (73 with the
                              // periodic end point)
};

struct TableInputs {
  std::string vehicle_identity;  // e.g. the canonical vehicle description; hashed
  FinSet fins;
  SurfaceFlowModel flow;
  PanelOptions options;  // windward model and gas (the cone table pointer is not hashed)
};

template <int N>
struct RollStencil;  // roll nodes and weights of one lookup (aero_table.cpp)

// The table at one (Mach, alpha, cant), interpolated there once at every roll node: a sweep
// over roll at a fixed flight condition (the roll balance turns the body through 36
// orientations at each of its evaluations) then costs one two-node roll interpolation per roll
// instead of a 16-node lookup. at() equals AeroTable::lookup up to rounding: the same weights,
// summed in another order, and the same status (the worst node that carries weight).
class AeroTableRollSlice {
 public:
  FinSetLoads at(double roll) const;

 private:
  friend class AeroTable;
  std::vector<double> nodes_;  // [roll node][component], the status rank last
};

class AeroTable {
 public:
  static constexpr int kComponents = 14;  // 13 coefficients + status rank (as a double)

  static AeroTable build(const TableInputs& inputs, const TableGrid& grid, int threads = 0);
  // Reads `path` if its hash equals `expected_hash`; nullopt when missing, stale or damaged.
  // A file of this format and hash whose content checksum does not match, or that holds a
  // non-finite value or an unknown status, is damaged: `damage` says why (else left empty).
  static std::optional<AeroTable> load(const std::string& path, std::uint64_t expected_hash,
                                       std::string* damage = nullptr);
  // Reads `path` whatever its hash (hash() is the one stored: what built it), when
  // `expected_hash` is null; nullopt when missing or damaged. A prebuilt table is checked by
  // comparing hash() with hash_of(inputs, its own grid()).
  static std::optional<AeroTable> read(const std::string& path, const std::uint64_t* expected_hash = nullptr,
                                       std::string* damage = nullptr);
  // Replaces `path` whole or not at all (engine/core/atomic_file.hpp); WriteError on failure.
  void save(const std::string& path) const;
  // True when `path` starts like a table file of this format (any version or hash).
  static bool is_table_file(const std::string& path);
  // Loads `path` when current, else builds and saves it. `reused` reports which happened;
  // `rebuilt_because` why a current but damaged file was not used (else left empty).
  static AeroTable load_or_build(const std::string& path, const TableInputs& inputs,
                                 const TableGrid& grid, int threads = 0, bool* reused = nullptr,
                                 std::string* rebuilt_because = nullptr);

  static std::uint64_t hash_of(const TableInputs& inputs, const TableGrid& grid);

  // Coefficients at free-stream Mach, total incidence alpha (rad), vehicle roll orientation
  // `roll` (rad, from the windward ray: fin i at psi = roll + roll_position_i, any value) and
  // movable-fin control cant (rad). Non-rolling axes, as FinSetLoads (fin_loads.hpp).
  FinSetLoads lookup(double mach, double alpha, double roll, double cant) const;
  // The same with cubic (Catmull-Rom, periodic) interpolation in roll, multilinear in the rest:
  // continuous first derivative in roll, the variable a spinning vehicle sweeps fastest, for
  // integrators that dislike kinks. About twice the cost of lookup() (32 nodes).
  FinSetLoads lookup_smooth_roll(double mach, double alpha, double roll, double cant) const;
  // lookup() for many rolls at one (Mach, alpha, cant): AeroTableRollSlice::at(roll).
  AeroTableRollSlice roll_slice(double mach, double alpha, double cant) const;

  std::uint64_t hash() const { return hash_; }
  const TableGrid& grid() const { return grid_; }
  std::size_t node_count() const { return data_.size() / kComponents; }
  // Memory held (the nodes and the grid), for caches with a byte cap.
  std::size_t bytes() const {
    return sizeof(*this) + data_.capacity() * sizeof(double) +
           (grid_.mach.capacity() + grid_.alpha.capacity() + grid_.cant.capacity()) * sizeof(double);
  }
  // Stored node (for tests and export), indices into the grid vectors and roll nodes.
  FinSetLoads node(int mach, int alpha, int cant, int roll) const;

 private:
  std::size_t offset(int im, int ia, int ic, int ir) const;
  struct Corners;
  Corners corners(double mach, double alpha, double cant) const;
  template <int N>
  FinSetLoads interpolate(double mach, double alpha, double cant, RollStencil<N> roll) const;
  TableGrid grid_;
  std::uint64_t hash_ = 0;
  std::vector<double> data_;  // [mach][alpha][cant][roll][component]
};

}  // namespace spinfin::fins
