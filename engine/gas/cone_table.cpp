#include "engine/gas/cone_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/gas/isentropic.hpp"
#include "engine/gas/normal_shock.hpp"
#include "engine/gas/taylor_maccoll.hpp"

namespace spinfin::gas {
namespace {

constexpr int kFields = 5;  // ln p, ln rho, ln p0ratio, Ms/M, beta
constexpr double kHalfPi = 0.5 * std::numbers::pi;

// Cone angle of grid coordinate t, and back.
// t = s^(2/3) with s = (2/pi) asin(sqrt(delta/max)): the stretch packs nodes towards small
// angles, where the slender-cone (M delta << 1) to hypersonic (M delta >> 1) change of
// character happens over delta ~ 1/M; near detachment s and t are still linear in each other.
double angle_of_t(double t, double max_angle) {
  const double s = std::sin(kHalfPi * t * std::sqrt(t));  // t^1.5
  return max_angle * s * s;
}
double t_of_angle(double angle, double max_angle) {
  const double s = std::asin(std::sqrt(std::clamp(angle / max_angle, 0.0, 1.0))) / kHalfPi;
  return std::cbrt(s * s);  // s^(1/1.5)
}

// 4-point Lagrange weights for fractional position x in a uniform grid of n nodes: first node
// index and weights.
struct Stencil {
  int first;
  std::array<double, 4> w;
};
Stencil stencil(double x, int n) {
  int i = static_cast<int>(std::floor(x));
  int first = std::clamp(i - 1, 0, n - 4);
  const double s = x - first;  // position relative to node `first`, in [0, 3]
  const double a = s, b = s - 1.0, c = s - 2.0, d = s - 3.0;
  return {first, {-b * c * d / 6.0, a * c * d / 2.0, -a * b * d / 2.0, a * b * c / 6.0}};
}

ConeState from_fields(const std::array<double, kFields>& f, double mach, double angle) {
  ConeState s;
  s.half_angle = angle;
  s.pressure_ratio = std::exp(f[0]);
  s.density_ratio = std::exp(f[1]);
  s.stagnation_pressure_ratio = std::exp(f[2]);
  s.surface_mach = f[3] * mach;
  s.shock_angle = f[4];
  s.status = s.surface_mach < 1.0 ? Status::subsonic_surface : Status::ok;
  return s;
}

ConeState newtonian_fallback(double mach, double angle, Status status, const PerfectGas& gas) {
  ConeState s;
  s.half_angle = angle;
  s.shock_angle = kHalfPi;
  s.pressure_ratio = modified_newtonian_pressure_ratio(mach, angle, gas);
  s.stagnation_pressure_ratio = mach > 1.0 ? normal_shock(mach, gas).stagnation_pressure_ratio : 1.0;
  const double p0 = s.stagnation_pressure_ratio * stagnation_pressure_ratio(mach, gas);
  const double ratio = s.pressure_ratio / p0;
  s.surface_mach = ratio < 1.0 ? mach_from_pressure_ratio(ratio, gas) : 0.0;
  const double t = stagnation_temperature_ratio(mach, gas) / stagnation_temperature_ratio(s.surface_mach, gas);
  s.density_ratio = s.pressure_ratio / t;
  s.status = status;
  return s;
}

ConeState exact(double mach, double angle, const PerfectGas& gas) {
  const ConeFlow f = taylor_maccoll(mach, angle, gas);
  if (f.status == Status::detached) return newtonian_fallback(mach, angle, Status::detached, gas);
  return {angle, f.shock_angle, f.surface_mach, f.surface_pressure_ratio, f.surface_density_ratio,
          f.stagnation_pressure_ratio, f.status};
}

// Step back from the attached limit until Taylor-Maccoll finds the attached solution; status
// not_converged when none is found (just above sonic, where the limit itself tends to zero).
ConeFlow solve_near_limit(double mach, double max_angle, const PerfectGas& gas) {
  ConeFlow f;
  for (double eps = 1e-12; eps < 1e-3; eps *= 10.0) {
    f = taylor_maccoll(mach, max_angle * (1.0 - eps), gas);
    if (f.status != Status::detached) return f;
  }
  f.status = Status::not_converged;
  return f;
}

std::array<double, kFields> fields_of(const ConeState& c) {
  return {std::log(c.pressure_ratio), std::log(c.density_ratio), std::log(c.stagnation_pressure_ratio),
          c.surface_mach, c.shock_angle};
}

}  // namespace

double modified_newtonian_pressure_ratio(double mach, double inclination, const PerfectGas& gas) {
  if (inclination <= 0.0) return 1.0;
  const double q_over_p = 0.5 * gas.gamma * mach * mach;
  // Pitot pressure over p_inf: behind a normal shock (Rayleigh pitot) for M > 1, isentropic else.
  const double pitot = mach > 1.0 ? normal_shock(mach, gas).stagnation_pressure_ratio *
                                        stagnation_pressure_ratio(mach, gas)
                                  : stagnation_pressure_ratio(mach, gas);
  const double cp_max = (pitot - 1.0) / q_over_p;
  const double s = std::sin(std::min(inclination, kHalfPi));
  return 1.0 + q_over_p * cp_max * s * s;
}

ConeSlice::ConeSlice(double mach, const PerfectGas& gas, int angle_nodes)
    : mach_(mach), gas_(gas), nodes_(angle_nodes) {
  require_valid(gas);
  require_supersonic(mach, "cone slice");
  if (angle_nodes < 8) throw std::invalid_argument("cone slice: at least 8 angle nodes");
  max_half_angle_ = max_cone_half_angle(mach, gas);
  values_.resize(static_cast<std::size_t>(kFields * nodes_));
  for (int i = 0; i < nodes_; ++i) {
    const double t = static_cast<double>(i) / (nodes_ - 1);
    const double angle = angle_of_t(t, max_half_angle_);
    // Below kSlenderConeLimit taylor_maccoll() answers with slender-cone theory: the direct
    // solver lost accuracy there (p/p_inf = 1.00063 for both 9.4e-6 and 7.5e-5 rad at M 14.49).
    const ConeFlow f = i == nodes_ - 1 ? solve_near_limit(mach, max_half_angle_, gas) : taylor_maccoll(mach, angle, gas);
    std::array<double, kFields> v{};
    if (f.status == Status::not_converged) {
      // Seen only just above sonic (M - 1 < 1e-7, outside every table grid): the node holds the
      // modified-Newtonian state, and every lookup that touches it says not_converged.
      v = fields_of(newtonian_fallback(mach, angle, Status::not_converged, gas));
      not_converged_.resize(static_cast<std::size_t>(nodes_), 0);
      not_converged_[static_cast<std::size_t>(i)] = 1;
    } else {
      v = {std::log(f.surface_pressure_ratio), std::log(f.surface_density_ratio), std::log(f.stagnation_pressure_ratio),
           f.surface_mach, f.shock_angle};
    }
    v[3] /= mach;  // stored as Ms / M
    std::copy(v.begin(), v.end(), values_.begin() + kFields * i);
  }
}

bool ConeSlice::touches_not_converged(int first) const {
  if (not_converged_.empty()) return false;
  for (int j = first; j < first + 4; ++j)
    if (not_converged_[static_cast<std::size_t>(j)]) return true;
  return false;
}

ConeState ConeSlice::at(double half_angle) const {
  const double angle = std::max(half_angle, 0.0);
  if (angle > max_half_angle_) return newtonian_fallback(mach_, angle, Status::detached, gas_);
  const double x = t_of_angle(angle, max_half_angle_) * (nodes_ - 1);
  const Stencil st = stencil(x, nodes_);
  std::array<double, kFields> f{};
  for (int j = 0; j < 4; ++j) {
    const double* v = &values_[static_cast<std::size_t>(kFields * (st.first + j))];
    for (int k = 0; k < kFields; ++k) f[static_cast<std::size_t>(k)] += st.w[static_cast<std::size_t>(j)] * v[k];
  }
  ConeState s = from_fields(f, mach_, angle);
  if (touches_not_converged(st.first)) s.status = worse_status(s.status, Status::not_converged);
  return s;
}

ConeTable::ConeTable(const PerfectGas& gas, const Grid& grid) : gas_(gas), grid_(grid) {
  require_valid(gas);
  if (!(grid.mach_min > 1.0 && grid.mach_max > grid.mach_min) || grid.mach_nodes < 4)
    throw std::invalid_argument("cone table: need 1 < mach_min < mach_max and >= 4 Mach nodes");
  if (grid.angle_nodes < 8) throw std::invalid_argument("cone table: at least 8 angle nodes");
  slices_.reset(new ConeSlice[static_cast<std::size_t>(grid.mach_nodes)]);
  built_ = std::make_unique<std::once_flag[]>(static_cast<std::size_t>(grid.mach_nodes));
}

const ConeSlice& ConeTable::node(int i) const {
  const auto k = static_cast<std::size_t>(i);
  std::call_once(built_[k], [&] {
    const double lo = std::log(grid_.mach_min - 1.0), hi = std::log(grid_.mach_max - 1.0);
    const double m = 1.0 + std::exp(lo + (hi - lo) * i / (grid_.mach_nodes - 1));
    slices_[k] = ConeSlice(m, gas_, grid_.angle_nodes);
  });
  return slices_[k];
}

std::shared_ptr<const ConeTable> ConeTable::build(const PerfectGas& gas, const Grid& grid) {
  return std::make_shared<const ConeTable>(gas, grid);
}

namespace {
bool inside(double mach, const ConeTable::Grid& g) { return mach >= g.mach_min && mach <= g.mach_max; }
double mach_coordinate(double mach, const ConeTable::Grid& g) {
  const double lo = std::log(g.mach_min - 1.0), hi = std::log(g.mach_max - 1.0);
  return (std::log(mach - 1.0) - lo) / (hi - lo) * (g.mach_nodes - 1);
}
}  // namespace

ConeTable::Cell ConeTable::cell(double mach) const {
  const Stencil sm = stencil(mach_coordinate(mach, grid_), grid_.mach_nodes);
  Cell c{{}, sm.w, 0.0};
  for (int j = 0; j < 4; ++j) {
    c.nodes[static_cast<std::size_t>(j)] = &node(sm.first + j);
    c.max_half_angle += sm.w[static_cast<std::size_t>(j)] * c.nodes[static_cast<std::size_t>(j)]->max_half_angle_;
  }
  return c;
}

double ConeTable::max_half_angle(double mach) const {
  if (!inside(mach, grid_)) return max_cone_half_angle(mach, gas_);
  return cell(mach).max_half_angle;
}

ConeSlice ConeTable::slice(double mach) const {
  if (!inside(mach, grid_)) return ConeSlice(mach, gas_, grid_.angle_nodes);
  const Stencil sm = stencil(mach_coordinate(mach, grid_), grid_.mach_nodes);
  ConeSlice s;
  s.mach_ = mach;
  s.gas_ = gas_;
  s.nodes_ = grid_.angle_nodes;
  s.values_.assign(static_cast<std::size_t>(kFields * grid_.angle_nodes), 0.0);
  for (int j = 0; j < 4; ++j) {
    const ConeSlice& n = node(sm.first + j);
    const double w = sm.w[static_cast<std::size_t>(j)];
    s.max_half_angle_ += w * n.max_half_angle_;
    // Ms/M and beta are interpolated as stored; ln p, ln rho scale smoothly with Mach too.
    for (std::size_t k = 0; k < s.values_.size(); ++k) s.values_[k] += w * n.values_[k];
    if (!n.not_converged_.empty()) {
      s.not_converged_.resize(static_cast<std::size_t>(s.nodes_), 0);
      for (std::size_t k = 0; k < n.not_converged_.size(); ++k) s.not_converged_[k] |= n.not_converged_[k];
    }
  }
  return s;
}

// The bicubic stencil of an attached state inside the grid; the first `Fields` of the kFields.
template <int Fields>
std::array<double, Fields> ConeTable::interpolate(const Cell& c, double angle) const {
  const Stencil sa = stencil(t_of_angle(angle, c.max_half_angle) * (grid_.angle_nodes - 1), grid_.angle_nodes);
  std::array<double, Fields> f{};
  for (int i = 0; i < 4; ++i) {
    const ConeSlice& n = *c.nodes[static_cast<std::size_t>(i)];
    for (int j = 0; j < 4; ++j) {
      const double w = c.w[static_cast<std::size_t>(i)] * sa.w[static_cast<std::size_t>(j)];
      const double* v = &n.values_[static_cast<std::size_t>(kFields * (sa.first + j))];
      for (int k = 0; k < Fields; ++k) f[static_cast<std::size_t>(k)] += w * v[k];
    }
  }
  return f;
}

ConeState ConeTable::at(double mach, double half_angle) const {
  if (!(mach > 1.0)) return newtonian_fallback(std::max(mach, 0.0), std::max(half_angle, 0.0),
                                               Status::subsonic_surface, gas_);
  if (!inside(mach, grid_)) return exact(mach, std::max(half_angle, 0.0), gas_);
  const double angle = std::max(half_angle, 0.0);
  const Cell c = cell(mach);
  if (angle > c.max_half_angle) return newtonian_fallback(mach, angle, Status::detached, gas_);
  ConeState s = from_fields(interpolate<kFields>(c, angle), mach, angle);
  for (const ConeSlice* n : c.nodes)
    if (!n->not_converged_.empty()) s.status = worse_status(s.status, Status::not_converged);
  return s;
}

std::optional<double> ConeTable::attached_pressure_ratio(double mach, double half_angle) const {
  const double angle = std::max(half_angle, 0.0);
  if (!(mach > 1.0) || !inside(mach, grid_)) {
    const ConeState s = at(mach, angle);
    if (s.status == Status::detached) return std::nullopt;
    return s.pressure_ratio;
  }
  const Cell c = cell(mach);
  if (angle > c.max_half_angle) return std::nullopt;
  return std::exp(interpolate<1>(c, angle)[0]);  // ln p is field 0
}

const std::shared_ptr<const ConeTable>& shared_cone_table() {
  static const std::shared_ptr<const ConeTable> table = ConeTable::build();
  return table;
}

}  // namespace spinfin::gas
