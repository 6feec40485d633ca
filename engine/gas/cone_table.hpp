#pragma once
// Cached tangent-cone (Taylor-Maccoll) solutions: built once, immutable, shared read-only.
//
//   ConeSlice  one free-stream Mach, all attached cone angles 0..max: the fast path of the body
//              cross-flow (a distribution at one Mach needs only the cone-angle dependence).
//   ConeTable  a grid over (Mach, cone angle) for one gamma: the body's slices wherever the
//              free-stream Mach varies (flight, fin tables) and the fins' conical windward
//              face (its local surface Mach varies with roll, down to sonic). One process-wide
//              table for air, shared_cone_table(), serves both.
//
// Interpolation variable in cone angle: t = (2/pi) asin(sqrt(delta / delta_max(M))) in [0, 1]
// on a uniform grid. Near detachment the shock angle goes like sqrt(delta_max - delta), which
// is linear in (1 - t); near delta = 0 the slender-cone term delta^2 ln(delta) becomes t^4 ln t.
// So every stored quantity is smooth in t and 4-point (cubic) Lagrange interpolation works up
// to the attached limit. Mach direction (ConeTable only): uniform grid in ln(M - 1), cubic
// Lagrange as well. Stored: ln(p/p_inf), ln(rho/rho_inf), ln(p0 ratio), Ms/M, shock angle.
//
// Error bound (checked by tests/engine/gas/test_cone_table.cpp against direct taylor_maccoll()
// at off-grid points, delta >= 0.002 rad): ConeSlice (default 97 nodes) relative error
// < 2e-5 in pressure, density and surface Mach, < 5e-5 in the stagnation ratio, < 1e-6 rad in
// shock angle, 1.2 <= M <= 30, up to detachment; ConeTable (default 70 x 65 grid) < 1e-4
// relative and < 5e-6 rad for 1.2 <= M <= 60, and < 2e-4 relative (or 1e-6 of p_inf) in the
// pressure rise p/p_inf - 1 down to M 1.05 (the near-sonic rows the fins' windward face needs).
// Below 0.002 rad the nodes come from slender-cone theory (the direct solver is unreliable
// there; the pressure rise is < 1e-4 q).
//
// Outside the attached range (delta > delta_max): Status::detached and the documented fallback,
// modified Newtonian pressure Cp = Cp_max sin^2(delta) with Cp_max from the normal-shock pitot
// pressure, normal-shock entropy, shock angle pi/2 (never NaN). delta < 0 is clamped to 0 here:
// expansion of leeward rays is the body model's business (engine/body/surface_flow.hpp).
// A surface Mach below 1 (cones just under detachment) is flagged Status::subsonic_surface.
// A node where Taylor-Maccoll does not converge (found by fuzzing only just above sonic,
// M - 1 < 1e-7, below every table grid) holds the modified-Newtonian state and every lookup
// that touches it reports Status::not_converged.
#include <cstdint>
#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "engine/core/status.hpp"
#include "engine/gas/perfect_gas.hpp"

namespace spinfin::gas {

struct ConeState {
  double half_angle = 0.0;                 // rad, the cone angle looked up
  double shock_angle = 0.0;                // rad, from the axis
  double surface_mach = 0.0;
  double pressure_ratio = 1.0;             // p_s / p_inf
  double density_ratio = 1.0;              // rho_s / rho_inf
  double stagnation_pressure_ratio = 1.0;  // p0 behind the shock / p0 free stream
  Status status = Status::ok;
};

// Modified-Newtonian fallback used beyond detachment (and by the body's nose-cap model):
// p/p_inf for a surface inclined at `inclination` (rad) to a Mach `mach` free stream.
// Cp_max = (p02/p_inf - 1) / q_inf with p02 the pitot pressure behind a normal shock.
double modified_newtonian_pressure_ratio(double mach, double inclination, const PerfectGas& gas = {});

class ConeTable;

class ConeSlice {
 public:
  static constexpr int kDefaultAngleNodes = 97;

  // Builds the slice with `angle_nodes` Taylor-Maccoll solutions (10-40 ms at 97 nodes).
  explicit ConeSlice(double mach, const PerfectGas& gas = {}, int angle_nodes = kDefaultAngleNodes);

  double mach() const { return mach_; }
  const PerfectGas& gas() const { return gas_; }
  double max_half_angle() const { return max_half_angle_; }  // attached limit, rad

  // Interpolated tangent-cone state; see the header comment for range and fallbacks.
  ConeState at(double half_angle) const;

 private:
  friend class ConeTable;
  ConeSlice() = default;
  double mach_ = 0.0;
  PerfectGas gas_{};
  double max_half_angle_ = 0.0;
  bool touches_not_converged(int first) const;  // any of nodes first..first+3
  // Per node: {ln p, ln rho, ln p0ratio, Ms/M, beta}, nodes uniform in t.
  std::vector<double> values_;
  // Per node, 1 where Taylor-Maccoll did not converge (empty when every node did).
  std::vector<std::uint8_t> not_converged_;
  int nodes_ = 0;
};

// Grid of a ConeTable (outside the class so that `= {}` default arguments work). The default
// is the body's earlier Mach 1.2-30 grid (40 nodes, 0.1276 apart in ln(M - 1); node 24 is
// Mach 1.2, node 63 Mach 30) extended at the same spacing to the fins' range, from just above
// sonic to 63.
struct ConeTableGrid {
  double mach_min = 1.0093531387915482;  // 1 + 0.2 exp(-24 x 0.12760855749796343)
  double mach_max = 63.36144245241504;   // 1 + 29 exp(6 x 0.12760855749796343)
  int mach_nodes = 70;   // uniform in ln(M - 1)
  int angle_nodes = 65;  // uniform in t
};

class ConeTable {
 public:
  using Grid = ConeTableGrid;

  // The grid's Mach slices (angle_nodes Taylor-Maccoll solutions each, 5-30 ms) are built on
  // first use, each once (thread-safe), then read-only: a process pays only for the Mach range
  // it looks at (all 70 default slices: ~1 s CPU, mostly the near-sonic ones).
  explicit ConeTable(const PerfectGas& gas = {}, const Grid& grid = {});
  static std::shared_ptr<const ConeTable> build(const PerfectGas& gas = {}, const Grid& grid = {});

  const Grid& grid() const { return grid_; }
  const PerfectGas& gas() const { return gas_; }

  // Attached limit at this Mach (interpolated inside the grid, exact solve outside).
  double max_half_angle(double mach) const;

  // Interpolated state. Mach outside [mach_min, mach_max] but > 1: a direct taylor_maccoll()
  // solve (exact, ~36 us; up to ms just above sonic). Mach <= 1: modified Newtonian with
  // Status::subsonic_surface.
  ConeState at(double mach, double half_angle) const;
  // The fins' windward face: at(mach, half_angle).pressure_ratio to the bit, interpolating
  // that field alone, or nothing where the cone is detached (half_angle > max_half_angle).
  std::optional<double> attached_pressure_ratio(double mach, double half_angle) const;

  // The cone-angle slice at one Mach, interpolated in Mach (exact build outside the grid).
  ConeSlice slice(double mach) const;

 private:
  const ConeSlice& node(int i) const;  // Mach node i, built on first use
  // The four Mach nodes about a Mach inside the grid, their weights and the attached limit.
  struct Cell {
    std::array<const ConeSlice*, 4> nodes;
    std::array<double, 4> w;
    double max_half_angle;
  };
  Cell cell(double mach) const;
  template <int Fields>
  std::array<double, Fields> interpolate(const Cell& c, double angle) const;

  PerfectGas gas_{};
  Grid grid_{};
  std::unique_ptr<ConeSlice[]> slices_;      // one per Mach node; slice i written once,
  std::unique_ptr<std::once_flag[]> built_;  // under built_[i]
};

// The process-wide table for air (kAirGamma, default grid), shared read-only by the body
// models and the fins.
const std::shared_ptr<const ConeTable>& shared_cone_table();

}  // namespace spinfin::gas
