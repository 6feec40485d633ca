#pragma once
// FinAero over a fin aerodynamic table (engine/fins/aero_table.hpp), switchable between the
// full nonlinear fin model and the paper's cant-only linear model:
//   full       every coefficient of the table at (Mach, alpha, phi, cant);
//   cant_only  Cl = Cl_delta(Mach, alpha) * cant and no fin forces or other moments on the
//              trajectory; Cl_delta is precomputed on the table's (Mach, alpha) grid as
//              [<Cl(cant_max)> - <Cl(cant_min)>] / (cant_max - cant_min), <.> the average over
//              the table's uniform roll nodes, which removes the induced sin 2phi / cos 2phi
//              terms of eq. 2 and leaves the cant term; bilinear in (Mach, alpha) between grid
//              nodes, clamped at the edges like the table itself.
// Both modes report the table's peak single-fin normal force (the real fin load) and roll
// damping C_lp, pitch damping Cmq and Magnus side force and yaw moment (the rate derivatives
// of the fins act in the linear comparison too), and the
// status Status::outside_table when Mach is outside the table's Mach nodes or alpha above its
// top alpha node (coefficients clamped to the edge).
//
// A template so that engine/flight needs no fins header: `Table` provides
//   Loads lookup(double mach, double alpha, double roll, double cant) const;
//   const Grid& grid() const;   // Grid: vectors mach, alpha, cant; int roll_count
// and optionally Slice roll_slice(double mach, double alpha, double cant) const with
// Loads Slice::at(double roll) const (lookup at one (mach, alpha, cant) for many rolls);
// with Loads fields roll_moment, axial_force, normal_force, side_force, pitch_moment,
// yaw_moment, peak_fin_normal_force, roll_damping, pitch_damping, magnus_side_force,
// magnus_yaw_moment, roll_rate_normal_force, roll_rate_pitch_moment, status in the fins' non-rolling axes (e1 windward,
// e2 = x cross e1; side force along +e2, yaw moment along -e1). Here y_ip = -e2, z_ip = e1, so
// side force and yaw moment change sign (docs/flight-dynamics.md).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "engine/flight/composite_aero.hpp"

namespace spinfin::flight {

enum class FinModelMode { full, cant_only };

template <class Table>
class TableFinAero final : public FinAero {
 public:
  // `table` must outlive this object.
  TableFinAero(const Table& table, FinModelMode mode) : table_(table), mode_(mode) {
    if (mode_ == FinModelMode::cant_only) build_cant_slope();
    build_static_slopes();
  }

  // The fin slopes (fin_static_slopes: four lookups at the alpha, roll and cant nodes 0 / 1 deg,
  // 0 / 90 deg, 0) are linear in Mach between the table's Mach nodes and clamped beyond them,
  // like every lookup: so they are computed once per Mach node and interpolated, the same
  // values up to rounding at a twentieth of the cost (fly() asks for them on every row).
  StaticStability static_slopes(double mach) const override {
    if (node_slopes_.empty()) return fin_static_slopes(*this, mach);
    std::size_t i = 0;
    double u = 0.0;
    locate(table_.grid().mach, mach, i, u);
    const std::size_t i1 = std::min(i + 1, node_slopes_.size() - 1);
    const StaticStability& a = node_slopes_[i];
    const StaticStability& b = node_slopes_[i1];
    return {(1 - u) * a.normal_slope + u * b.normal_slope, (1 - u) * a.pitching_slope + u * b.pitching_slope};
  }

  FinCoefficients fins(double mach, double alpha, double phi, double cant) const override {
    return from_loads(table_.lookup(mach, alpha, phi, cant), mach, alpha, cant);
  }

  // A table with roll_slice(mach, alpha, cant) (AeroTable) interpolates Mach, alpha and cant
  // once and then only in roll for each phi; others call fins() for each.
  void fins_over_roll(double mach, double alpha, std::span<const double> phis, double cant,
                      std::span<FinCoefficients> out) const override {
    if constexpr (requires { table_.roll_slice(mach, alpha, cant).at(0.0); }) {
      const auto slice = table_.roll_slice(mach, alpha, cant);
      for (std::size_t k = 0; k < phis.size(); ++k) out[k] = from_loads(slice.at(phis[k]), mach, alpha, cant);
    } else {
      FinAero::fins_over_roll(mach, alpha, phis, cant, out);
    }
  }

  // Cl_delta(Mach, alpha) of the cant-only model (per rad); 0 in full mode.
  double cant_slope(double mach, double alpha) const {
    if (slope_.empty()) return 0.0;
    const auto& g = table_.grid();
    std::size_t i = 0, j = 0;
    double u = 0.0, v = 0.0;
    locate(g.mach, mach, i, u);
    locate(g.alpha, alpha, j, v);
    const std::size_t na = g.alpha.size();
    auto at = [&](std::size_t a, std::size_t b) { return slope_[a * na + b]; };
    const std::size_t i1 = std::min(i + 1, g.mach.size() - 1), j1 = std::min(j + 1, na - 1);
    return (1 - u) * ((1 - v) * at(i, j) + v * at(i, j1)) + u * ((1 - v) * at(i1, j) + v * at(i1, j1));
  }

 private:
  // Index of the cell holding x and the fraction within it; clamped to the grid.
  static void locate(const std::vector<double>& grid, double x, std::size_t& i, double& f) {
    if (grid.size() < 2 || x <= grid.front()) {
      i = 0;
      f = 0.0;
      return;
    }
    if (x >= grid.back()) {
      i = grid.size() - 1;
      f = 0.0;
      return;
    }
    i = static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), x) - grid.begin()) - 1;
    f = (x - grid[i]) / (grid[i + 1] - grid[i]);
  }

  // FinCoefficients from a lookup's loads at (mach, alpha, cant) (its phi is in the loads).
  template <class Loads>
  FinCoefficients from_loads(const Loads& l, double mach, double alpha, double cant) const {
    FinCoefficients f;
    f.max_fin_normal = l.peak_fin_normal_force;
    f.roll_damping = l.roll_damping;  // both modes: the fins damp roll whatever the roll moment model
    f.pitch_damping = l.pitch_damping;  // and pitch (their pitch-rate-induced incidence)
    f.magnus_side = -l.magnus_side_force;  // and their Magnus terms (rate derivatives like Clp)
    f.magnus_yawing = -l.magnus_yaw_moment;
    f.rate_normal = l.roll_rate_normal_force;  // in-plane: the frames agree (normal, pitching)
    f.rate_pitching = l.roll_rate_pitch_moment;
    f.status = clamped_lookup_status(l.status, mach, alpha, table_.grid().mach, table_.grid().alpha);
    if (mode_ == FinModelMode::cant_only) {
      f.ip.roll = cant_slope(mach, alpha) * cant;
      return f;
    }
    f.ip.roll = l.roll_moment;
    f.ip.axial = l.axial_force;
    f.ip.normal = l.normal_force;
    f.ip.side = -l.side_force;
    f.ip.pitching = l.pitch_moment;
    f.ip.yawing = -l.yaw_moment;
    return f;
  }

  void build_cant_slope() {
    const auto& g = table_.grid();
    const double c_lo = g.cant.front(), c_hi = g.cant.back();
    slope_.assign(g.mach.size() * g.alpha.size(), 0.0);
    if (!(c_hi > c_lo) || g.roll_count <= 0) return;
    for (std::size_t i = 0; i < g.mach.size(); ++i)
      for (std::size_t j = 0; j < g.alpha.size(); ++j) {
        double sum = 0.0;
        for (int k = 0; k < g.roll_count; ++k) {
          const double roll = 2.0 * std::numbers::pi * k / g.roll_count;
          sum += table_.lookup(g.mach[i], g.alpha[j], roll, c_hi).roll_moment -
                 table_.lookup(g.mach[i], g.alpha[j], roll, c_lo).roll_moment;
        }
        slope_[i * g.alpha.size() + j] = sum / g.roll_count / (c_hi - c_lo);
      }
  }

  void build_static_slopes() {
    for (const double m : table_.grid().mach) node_slopes_.push_back(fin_static_slopes(*this, m));
  }

  const Table& table_;
  FinModelMode mode_;
  std::vector<double> slope_;  // [mach][alpha], cant-only mode
  std::vector<StaticStability> node_slopes_;  // fin_static_slopes at each Mach node
};

}  // namespace spinfin::flight
