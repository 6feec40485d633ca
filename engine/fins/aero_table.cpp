#include "engine/fins/aero_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "engine/core/atomic_file.hpp"
#include "engine/core/binary_io.hpp"
#include "engine/core/parallel_build.hpp"
#include "engine/core/fnv1a.hpp"
#include "engine/core/units.hpp"
#include "spinfin/version.hpp"

namespace spinfin::fins {
namespace {

// 2: roll damping added; 3: pitch damping; 4: the Magnus side force and yaw moment; 5: the
// in-plane roll-rate normal force and pitching moment.
// Format 6: format 5 (14 values per node) with the content checksum at the end (binary_io.hpp).
constexpr char kMagic[8] = {'S', 'P', 'F', 'N', 'T', 'A', 'B', '6'};

// Status stored as rank * 16 + enumerator so the max over nodes is the worst status.
double encode(Status s) { return status_severity(s) * 16.0 + static_cast<double>(static_cast<int>(s)); }
Status decode(double v) { return static_cast<Status>(static_cast<int>(v) % 16); }

void require_grid(const std::vector<double>& v, const char* name) {
  if (v.empty()) throw std::invalid_argument(std::string("aero table: grid '") + name + "' is empty");
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) throw std::invalid_argument(std::string("aero table: grid '") + name + "' has a non-finite value");
    if (i > 0 && !(v[i] > v[i - 1]))
      throw std::invalid_argument(std::string("aero table: grid '") + name + "' is not strictly increasing");
  }
}

// Cell index and weight on a sorted grid, clamped to its ends.
struct Cell {
  int i;
  double w;
};
inline Cell cell(const std::vector<double>& g, double x) {
  const int n = static_cast<int>(g.size());
  if (n == 1) return {0, 0.0};
  if (!(x > g.front())) return {0, 0.0};  // also catches NaN: clamped, never out of range
  if (x >= g.back()) return {n - 2, 1.0};
  // Uniform grids (the usual case) land on the cell directly; the guess is corrected by at
  // most a step either way, so non-uniform grids stay exact.
  int i = static_cast<int>((x - g.front()) / (g.back() - g.front()) * (n - 1));
  i = std::clamp(i, 0, n - 2);
  while (i > 0 && x < g[i]) --i;
  while (i < n - 2 && x >= g[i + 1]) ++i;
  return {i, (x - g[i]) / (g[i + 1] - g[i])};
}

FinSetLoads unpack(const double* v) {
  FinSetLoads l;
  l.roll_moment = v[0];
  l.axial_force = v[1];
  l.normal_force = v[2];
  l.side_force = v[3];
  l.pitch_moment = v[4];
  l.yaw_moment = v[5];
  l.peak_fin_normal_force = v[6];
  l.roll_damping = v[7];
  l.pitch_damping = v[8];
  l.magnus_side_force = v[9];
  l.magnus_yaw_moment = v[10];
  l.roll_rate_normal_force = v[11];
  l.roll_rate_pitch_moment = v[12];
  l.status = decode(v[13]);
  return l;
}

using binary::get;
using binary::get_vector;
using binary::put;
using binary::put_vector;

}  // namespace

std::uint64_t AeroTable::hash_of(const TableInputs& in, const TableGrid& g) {
  std::ostringstream s;
  s << std::setprecision(17) << "spinfin " << kVersion << " fin-model " << kFinModelRevision << '\n'
    << "vehicle " << in.vehicle_identity << '\n'
    << "flow " << in.flow.identity << '\n'
    << "windward " << windward_model_name(in.options.windward) << " gamma " << in.options.gas.gamma << '\n';
  for (const Fin& f : in.fins.fins) {
    s << "fin " << f.roll_position << ' ' << f.cant << ' ' << f.movable << ' ' << f.area_fraction << ' '
      << f.station << ' ' << f.roll_arm << ' ' << f.axial_arm;
    if (f.planform) {
      const Planform& p = f.planform->planform();
      s << " planform " << p.root_chord << ' ' << p.tip_chord << ' ' << p.span << ' ' << p.sweep << ' '
        << f.planform->root_radius();
    }
    s << '\n';
  }
  auto list = [&](const char* name, const std::vector<double>& v) {
    s << name;
    for (double x : v) s << ' ' << x;
    s << '\n';
  };
  list("mach", g.mach);
  list("alpha", g.alpha);
  list("cant", g.cant);
  s << "roll " << g.roll_count << '\n';
  // The basis is FNV's offset basis 14695981039346656037 with its last digit lost, as the table
  // hash has always been computed: kept so that existing table files and printed hashes stay.
  return fnv1a64(s.str(), 1469598103934665603ULL);
}

std::size_t AeroTable::offset(int im, int ia, int ic, int ir) const {
  const std::size_t na = grid_.alpha.size(), nc = grid_.cant.size(), nr = static_cast<std::size_t>(grid_.roll_count);
  return (((static_cast<std::size_t>(im) * na + ia) * nc + ic) * nr + ir) * kComponents;
}

AeroTable AeroTable::build(const TableInputs& inputs, const TableGrid& grid, int threads) {
  require_grid(grid.mach, "mach");
  require_grid(grid.alpha, "alpha");
  require_grid(grid.cant, "cant");
  if (grid.roll_count < 4) throw std::invalid_argument("aero table: roll_count must be >= 4");
  if (!inputs.flow.at) throw std::invalid_argument("aero table: no surface-flow model given");
  AeroTable t;
  t.grid_ = grid;
  t.hash_ = hash_of(inputs, grid);
  const int nm = static_cast<int>(grid.mach.size()), na = static_cast<int>(grid.alpha.size());
  const int nc = static_cast<int>(grid.cant.size()), nr = grid.roll_count;
  t.data_.assign(static_cast<std::size_t>(nm) * na * nc * nr * kComponents, 0.0);
  // (The conical windward face reads gas::shared_cone_table(); its Mach slices are built on
  // first use, each once, by whichever worker needs it first.)
  parallel_build(nm * na, threads, [&](int k) {
    const int im = k / na, ia = k % na;
    const RollFlow flow = inputs.flow.at(grid.mach[im], grid.alpha[ia]);
    for (int ic = 0; ic < nc; ++ic)
      for (int ir = 0; ir < nr; ++ir) {
        const double phi = 2.0 * kPi * ir / nr;
        const FinSetLoads l = fin_set_loads(inputs.fins, flow, grid.mach[im], phi, grid.cant[ic], inputs.options);
        double* v = &t.data_[t.offset(im, ia, ic, ir)];
        v[0] = l.roll_moment;
        v[1] = l.axial_force;
        v[2] = l.normal_force;
        v[3] = l.side_force;
        v[4] = l.pitch_moment;
        v[5] = l.yaw_moment;
        v[6] = l.peak_fin_normal_force;
        v[7] = l.roll_damping;
        v[8] = l.pitch_damping;
        v[9] = l.magnus_side_force;
        v[10] = l.magnus_yaw_moment;
        v[11] = l.roll_rate_normal_force;
        v[12] = l.roll_rate_pitch_moment;
        v[13] = encode(l.status);
      }
  });
  return t;
}

FinSetLoads AeroTable::node(int im, int ia, int ic, int ir) const {
  return unpack(&data_[offset(im, ia, ic, ir)]);
}

// Roll nodes and weights of one lookup: N = 2 (linear) or 4 (Catmull-Rom), periodic in roll.
template <int N>
struct RollStencil {
  std::size_t offset[N];  // node index x kComponents
  double weight[N];
};

namespace {

// Position on the uniform periodic roll grid: node r0 below `roll` and the fraction t past it.
std::pair<std::size_t, double> roll_position(double roll, std::size_t nr) {
  double turns = roll * (1.0 / (2.0 * kPi));
  turns -= std::floor(turns);  // in [0, 1)
  const double rs = turns * static_cast<double>(nr);
  std::size_t r0 = static_cast<std::size_t>(rs);
  const double t = rs - static_cast<double>(r0);
  if (r0 >= nr) r0 = 0;  // turns rounded up to 1
  return {r0, t};
}

RollStencil<2> linear_roll(double roll, std::size_t nr) {
  const auto [r0, t] = roll_position(roll, nr);
  const std::size_t r1 = r0 + 1 == nr ? 0 : r0 + 1;
  return {{r0 * AeroTable::kComponents, r1 * AeroTable::kComponents}, {1.0 - t, t}};
}

// Catmull-Rom weights on nodes r0-1, r0, r0+1, r0+2 (periodic): C1, exact for quadratics.
RollStencil<4> catmull_rom_roll(double roll, std::size_t nr) {
  const auto [r0, t] = roll_position(roll, nr);
  const double t2 = t * t, t3 = t2 * t;
  RollStencil<4> s{{}, {0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
                        0.5 * (-3.0 * t3 + 4.0 * t2 + t), 0.5 * (t3 - t2)}};
  for (std::size_t k = 0; k < 4; ++k) s.offset[k] = ((r0 + nr + k - 1) % nr) * AeroTable::kComponents;
  return s;
}

}  // namespace

// The 8 corners of the (Mach, alpha, cant) cell around a point: offsets of their roll-0 nodes
// and multilinear weights (a one-node axis has stride 0 to its weightless second corner, so no
// index leaves the table).
struct AeroTable::Corners {
  std::size_t offset[8];
  double weight[8];
};

AeroTable::Corners AeroTable::corners(double mach, double alpha, double cant) const {
  const Cell cm = cell(grid_.mach, mach), ca = cell(grid_.alpha, alpha), cc = cell(grid_.cant, cant);
  // Strides of the [mach][alpha][cant][roll][component] layout.
  const std::size_t nr = static_cast<std::size_t>(grid_.roll_count);
  const std::size_t sc = nr * kComponents, sa = grid_.cant.size() * sc, sm = grid_.alpha.size() * sa;
  const std::size_t dm = grid_.mach.size() > 1 ? sm : 0, da = grid_.alpha.size() > 1 ? sa : 0,
                    dc = grid_.cant.size() > 1 ? sc : 0;
  const std::size_t base = static_cast<std::size_t>(cm.i) * sm + static_cast<std::size_t>(ca.i) * sa +
                           static_cast<std::size_t>(cc.i) * sc;
  const double wm[2] = {1.0 - cm.w, cm.w}, wa[2] = {1.0 - ca.w, ca.w}, wc[2] = {1.0 - cc.w, cc.w};
  Corners k;
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) {
        const int i = 4 * a + 2 * b + c;
        k.weight[i] = wm[a] * wa[b] * wc[c];
        k.offset[i] = base + (a ? dm : 0) + (b ? da : 0) + (c ? dc : 0);
      }
  return k;
}

// Multilinear in Mach, alpha and cant (8 corners) times the roll stencil; the status is the
// worst node that carries weight.
template <int N>
FinSetLoads AeroTable::interpolate(double mach, double alpha, double cant, RollStencil<N> roll) const {
  const Corners k = corners(mach, alpha, cant);
  double acc[kComponents] = {};
  double worst = 0.0;
  const double* d = data_.data();
  for (int i = 0; i < 8; ++i) {
    const double w3 = k.weight[i];
    if (w3 == 0.0) continue;
    for (int r = 0; r < N; ++r) {
      const double* p = d + k.offset[i] + roll.offset[r];
      const double w = w3 * roll.weight[r];
      for (int q = 0; q < kComponents - 1; ++q) acc[q] += w * p[q];
      if (w != 0.0) worst = std::max(worst, p[kComponents - 1]);
    }
  }
  acc[kComponents - 1] = worst;
  return unpack(acc);
}

FinSetLoads AeroTable::lookup(double mach, double alpha, double roll, double cant) const {
  return interpolate(mach, alpha, cant, linear_roll(roll, static_cast<std::size_t>(grid_.roll_count)));
}

AeroTableRollSlice AeroTable::roll_slice(double mach, double alpha, double cant) const {
  // A corner's roll nodes are contiguous ([roll][component]): one weighted pass per corner.
  const std::size_t n = static_cast<std::size_t>(grid_.roll_count) * kComponents;
  const Corners k = corners(mach, alpha, cant);
  AeroTableRollSlice slice;
  slice.nodes_.assign(n, 0.0);
  double* acc = slice.nodes_.data();
  std::vector<double> worst(static_cast<std::size_t>(grid_.roll_count), 0.0);
  for (int i = 0; i < 8; ++i) {
    const double w3 = k.weight[i];
    if (w3 == 0.0) continue;
    const double* p = data_.data() + k.offset[i];
    for (std::size_t j = 0; j < n; ++j) acc[j] += w3 * p[j];
    for (std::size_t r = 0; r < worst.size(); ++r) worst[r] = std::max(worst[r], p[r * kComponents + kComponents - 1]);
  }
  for (std::size_t r = 0; r < worst.size(); ++r) acc[r * kComponents + kComponents - 1] = worst[r];
  return slice;
}

FinSetLoads AeroTableRollSlice::at(double roll) const {
  constexpr std::size_t kC = AeroTable::kComponents;
  const RollStencil<2> s = linear_roll(roll, nodes_.size() / kC);
  double acc[kC];
  const double* p0 = &nodes_[s.offset[0]];
  const double* p1 = &nodes_[s.offset[1]];
  for (std::size_t q = 0; q + 1 < kC; ++q) acc[q] = s.weight[0] * p0[q] + s.weight[1] * p1[q];
  double worst = 0.0;
  if (s.weight[0] != 0.0) worst = p0[kC - 1];
  if (s.weight[1] != 0.0) worst = std::max(worst, p1[kC - 1]);
  acc[kC - 1] = worst;
  return unpack(acc);
}

FinSetLoads AeroTable::lookup_smooth_roll(double mach, double alpha, double roll, double cant) const {
  return interpolate(mach, alpha, cant, catmull_rom_roll(roll, static_cast<std::size_t>(grid_.roll_count)));
}

void AeroTable::save(const std::string& path) const {
  std::ostringstream o(std::ios::binary);
  o.write(kMagic, sizeof kMagic);
  put(o, hash_);
  put(o, static_cast<std::int32_t>(grid_.roll_count));
  put_vector(o, grid_.mach);
  put_vector(o, grid_.alpha);
  put_vector(o, grid_.cant);
  put_vector(o, data_);
  // A reader (another flight's cache lookup) never sees half a table.
  write_file_atomically(path, binary::with_checksum(std::move(o).str()));
}

bool AeroTable::is_table_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[sizeof kMagic];
  return in.read(magic, sizeof magic) && std::memcmp(magic, kMagic, sizeof kMagic) == 0;
}

std::optional<AeroTable> AeroTable::load(const std::string& path, std::uint64_t expected_hash, std::string* damage) {
  return read(path, &expected_hash, damage);
}

std::optional<AeroTable> AeroTable::read(const std::string& path, const std::uint64_t* expected_hash, std::string* damage) {
  {  // magic and hash first: a stale or foreign file is told without reading it whole
    std::ifstream head(path, std::ios::binary);
    char magic[sizeof kMagic];
    std::uint64_t hash = 0;
    if (!head.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0 || !get(head, hash) ||
        (expected_hash && hash != *expected_hash))
      return std::nullopt;
  }
  const std::optional<std::string> bytes = binary::read_checksummed(path, std::uint64_t{1} << 40, damage);
  if (!bytes) return std::nullopt;
  std::istringstream in(*bytes, std::ios::binary);
  in.ignore(sizeof kMagic);
  AeroTable t;
  std::int32_t nr = 0;
  const auto damaged = [&](const std::string& why) -> std::optional<AeroTable> {
    if (damage) *damage = why;
    return std::nullopt;
  };
  if (!get(in, t.hash_) || !get(in, nr) || nr < 4) return damaged("its roll grid is malformed");
  t.grid_.roll_count = nr;
  constexpr std::uint64_t kMax = 1ull << 32;
  if (!get_vector(in, t.grid_.mach, kMax) || !get_vector(in, t.grid_.alpha, kMax) ||
      !get_vector(in, t.grid_.cant, kMax) || !get_vector(in, t.data_, kMax))
    return damaged("it ends early");
  const std::size_t expected = t.grid_.mach.size() * t.grid_.alpha.size() * t.grid_.cant.size() *
                               static_cast<std::size_t>(nr) * kComponents;
  if (t.data_.size() != expected || t.grid_.mach.empty() || t.grid_.alpha.empty() || t.grid_.cant.empty())
    return damaged("its node count does not match its grid");
  for (const std::vector<double>* v : {&t.grid_.mach, &t.grid_.alpha, &t.grid_.cant, &t.data_})
    if (const long i = binary::first_non_finite(*v); i >= 0)
      return damaged("it holds a value that is not finite (entry " + std::to_string(i) + ")");
  for (std::size_t i = kComponents - 1; i < t.data_.size(); i += kComponents) {
    const double code = t.data_[i];
    const bool known = code >= 0.0 && code < 16.0 * 16.0 && code == std::floor(code) &&
                       static_cast<int>(code) % 16 < static_cast<int>(all_statuses.size()) && encode(decode(code)) == code;
    if (!known) return damaged("it holds an unknown status at node " + std::to_string(i / kComponents));
  }
  for (const auto& [grid, name] : {std::pair{&t.grid_.mach, "mach"}, {&t.grid_.alpha, "alpha"}, {&t.grid_.cant, "cant"}})
    for (std::size_t i = 1; i < grid->size(); ++i)
      if (!((*grid)[i] > (*grid)[i - 1])) return damaged(std::string("its ") + name + " grid is not increasing");
  return t;
}

AeroTable AeroTable::load_or_build(const std::string& path, const TableInputs& inputs, const TableGrid& grid,
                                   int threads, bool* reused, std::string* rebuilt_because) {
  std::string damage;
  if (auto t = load(path, hash_of(inputs, grid), &damage)) {
    if (reused) *reused = true;
    return std::move(*t);
  }
  if (rebuilt_because) *rebuilt_because = damage;
  AeroTable t = build(inputs, grid, threads);
  t.save(path);
  if (reused) *reused = false;
  return t;
}

}  // namespace spinfin::fins
