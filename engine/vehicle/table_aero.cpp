#include "engine/vehicle/table_aero.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "engine/body/body_coefficients.hpp"
#include "engine/body/surface_flow.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/core/fnv1a.hpp"
#include "engine/core/parallel_build.hpp"
#include "engine/vehicle/body_table_file.hpp"
#include "spinfin/version.hpp"

namespace spinfin::vehicle {
namespace {

const std::vector<double>& body_mach_grid(const TableAeroOptions& o) {
  return o.body_mach.empty() ? o.fin_grid.mach : o.body_mach;
}
const std::vector<double>& body_alpha_grid(const TableAeroOptions& o) {
  return o.body_alpha.empty() ? o.fin_grid.alpha : o.body_alpha;
}

// The fin table's surface flow: the vehicle's windward model and entropy default, the options'
// Reynolds number.
FinModelOptions fin_model_options(const TableAeroOptions& o) {
  FinModelOptions m;
  m.reynolds_per_metre = o.reynolds_per_metre;
  return m;
}

// Body surface flow at one Mach node, its slice interpolated from the shared cone table.
body::SurfaceFlow body_flow(const Vehicle& vehicle, double mach) {
  const auto& cones = gas::shared_cone_table();
  return body::SurfaceFlow(vehicle.geometry, body::FreeStream{mach, cones->gas(), std::nullopt},
                           std::make_shared<const gas::ConeSlice>(cones->slice(mach)));
}

}  // namespace

flight::TabulatedBodyAero build_body_table(const Vehicle& vehicle, const TableAeroOptions& o, int threads) {
  const double x_ref = o.moment_reference_calibers;
  const std::vector<double>& mach = body_mach_grid(o);
  const std::vector<double>& alpha = body_alpha_grid(o);
  const std::size_t na = alpha.size();
  std::vector<flight::BodyCoefficients> nodes(mach.size() * na);
  std::vector<flight::StaticStability> slopes(mach.size());
  // One Mach node per task (a SurfaceFlow, its cone slice and small-angle derivatives, then every
  // alpha): the costly part of a process's set-up, which study threads waiting for this table
  // now share instead of idling (issue 15 item 4).
  parallel_build(static_cast<int>(mach.size()), threads, [&](int im) {
    const body::SurfaceFlow flow = body_flow(vehicle, mach[im]);
    const body::SmallAngleDerivatives small_angle = body::small_angle_derivatives(flow, x_ref);
    for (std::size_t ia = 0; ia < na; ++ia) {
      const body::BodyAerodynamics a = body::body_aerodynamics(flow, alpha[ia], x_ref, small_angle);
      const body::BodyCoefficients& c = a.at_alpha;
      nodes[im * na + ia] = flight::BodyCoefficients{c.ca, c.cn, c.cm, a.status, a.cmq};
    }
    slopes[im] = flight::StaticStability{small_angle.cn_alpha, small_angle.cm_alpha};
  });
  return flight::TabulatedBodyAero(mach, alpha, std::move(nodes), std::move(slopes));
}

std::uint64_t body_table_key(const Vehicle& vehicle, const TableAeroOptions& o) {
  std::ostringstream s;
  s << std::setprecision(17) << "spinfin " << kVersion << " body table " << kBodyTableRevision
    << "\ngamma " << gas::shared_cone_table()->gas().gamma << "\nhalf_angle " << vehicle.geometry.half_angle
    << " base_radius " << vehicle.geometry.base_radius << " bluntness " << vehicle.geometry.bluntness
    << " moment_reference " << o.moment_reference_calibers << "\nmach";
  for (double m : body_mach_grid(o)) s << ' ' << m;
  s << "\nalpha";
  for (double a : body_alpha_grid(o)) s << ' ' << a;
  return fnv1a64(s.str());
}

namespace {
void note_damaged(const TableAeroOptions& o, const std::string& path, const std::string& damage) {
  if (!damage.empty() && o.note) o.note("the cached table " + path + " was not used and is rebuilt: " + damage);
}
}  // namespace

flight::TabulatedBodyAero load_or_build_body_table(const Vehicle& vehicle, const TableAeroOptions& o, int threads,
                                                   bool* reused, std::string* cache_path) {
  if (reused) *reused = false;
  if (o.cache_dir.empty()) return build_body_table(vehicle, o, threads);
  std::filesystem::create_directories(o.cache_dir);
  const std::uint64_t key = body_table_key(vehicle, o);
  const std::string path = (std::filesystem::path(o.cache_dir) / body_table_file_name(key)).string();
  if (cache_path) *cache_path = path;
  remove_stale_temporaries(o.cache_dir, body_table_file_name(key) + ".");
  std::string damage;
  if (auto t = load_body_table(path, key, &damage)) {
    if (reused) *reused = true;
    return std::move(*t);
  }
  note_damaged(o, path, damage);
  flight::TabulatedBodyAero t = build_body_table(vehicle, o, threads);
  save_body_table(path, t, key);
  return t;
}

fins::AeroTable read_prebuilt_fin_table(const Vehicle& vehicle, const TableAeroOptions& o) {
  const std::string& path = o.fin_table_file;
  std::optional<fins::AeroTable> t = fins::AeroTable::read(path);
  if (!t)
    throw PrebuiltFinTableError("'" + path + "' is not a readable spinfin fin table (write one with `spinfin table "
                                "--vehicle V --out " + path + "`)");
  // The hash covers the fin set, the surface-flow model, the spinfin version and the grid: over the
  // file's own grid it matches exactly when the file was built for these fins.
  const std::uint64_t expected = fins::AeroTable::hash_of(fin_table_inputs(vehicle, fin_model_options(o)), t->grid());
  if (t->hash() != expected) {
    char text[80];
    std::snprintf(text, sizeof text, "its hash %016llx, these fins on its grid %016llx",
                  static_cast<unsigned long long>(t->hash()), static_cast<unsigned long long>(expected));
    // The usual cause besides another vehicle: the Reynolds number of the surface flow (a
    // scenario's default is rho V / mu at the launch point), so it is named.
    char reynolds[64] = "";
    if (o.reynolds_per_metre) std::snprintf(reynolds, sizeof reynolds, " --reynolds-per-m %.10g", *o.reynolds_per_metre);
    throw PrebuiltFinTableError("'" + path + "' was built for another fin set, fin model or spinfin version (" + text +
                                "); rebuild it with `spinfin table --vehicle V" + reynolds +
                                "` for this vehicle, or remove the key");
  }
  return std::move(*t);
}

fins::AeroTable build_fin_table(const Vehicle& vehicle, const TableAeroOptions& o, int threads, bool* reused,
                                std::string* cache_path) {
  if (!o.fin_table_file.empty()) {
    if (reused) *reused = true;
    if (cache_path) *cache_path = o.fin_table_file;
    return read_prebuilt_fin_table(vehicle, o);
  }
  const fins::TableInputs inputs = fin_table_inputs(vehicle, fin_model_options(o));
  if (o.cache_dir.empty()) return fins::AeroTable::build(inputs, o.fin_grid, threads);
  std::filesystem::create_directories(o.cache_dir);
  char name[64];
  std::snprintf(name, sizeof name, "fin-table-%016llx.bin",
                static_cast<unsigned long long>(fins::AeroTable::hash_of(inputs, o.fin_grid)));
  const std::string path = (std::filesystem::path(o.cache_dir) / name).string();
  if (cache_path) *cache_path = path;
  remove_stale_temporaries(o.cache_dir, std::string(name) + ".");
  std::string damage;
  fins::AeroTable t = fins::AeroTable::load_or_build(path, inputs, o.fin_grid, threads, reused, &damage);
  note_damaged(o, path, damage);
  return t;
}

std::uint64_t fin_table_key(const Vehicle& vehicle, const TableAeroOptions& o) {
  const std::uint64_t key = fins::AeroTable::hash_of(fin_table_inputs(vehicle, fin_model_options(o)), o.fin_grid);
  // A prebuilt file: one key per (file, fin set), so that each fin set is checked against it.
  return o.fin_table_file.empty() ? key : fnv1a64("prebuilt " + o.fin_table_file, key);
}

TableAero::TableAero(const Vehicle& vehicle, std::shared_ptr<const flight::TabulatedBodyAero> body,
                     std::shared_ptr<const fins::AeroTable> fin_table, const TableAeroOptions& o,
                     TableFile fin_file, TableFile body_file)
    : body_(std::move(body)),
      table_(o.with_fins ? std::move(fin_table) : nullptr),
      file_(std::move(fin_file)),
      body_file_(std::move(body_file)) {
  if (!body_) throw std::invalid_argument("TableAero: no body table");
  if (o.with_fins && !table_) throw std::invalid_argument("TableAero: fins requested but no fin table given");
  fins_ = table_ ? std::make_unique<flight::TableFinAero<fins::AeroTable>>(*table_, o.fins) : nullptr;
  composite_ = std::make_unique<flight::CompositeAero>(*body_, fins_.get(), o.damping, o.trim);
  if (!table_) return;
  vehicle_ = vehicle;
  fin_options_ = fin_model_options(o);
  swallowed_mach_ = table_->grid().mach;
  swallowed_.assign(swallowed_mach_.size(), 0.0);
  swallowed_once_ = std::make_unique<std::once_flag[]>(swallowed_mach_.size());
  // The lowest node now: inputs the entropy layer refuses are refused here, before any flight.
  if (!swallowed_mach_.empty()) (void)swallowed_at(0);
}

double TableAero::swallowed_at(std::size_t node) const {
  std::call_once(swallowed_once_[node], [&] {
    swallowed_[node] = vehicle::entropy_swallowed_fraction(vehicle_, fin_options_, swallowed_mach_[node]);
  });
  return swallowed_[node];
}

std::optional<double> TableAero::entropy_swallowed_fraction(double mach) const {
  if (swallowed_mach_.empty()) return std::nullopt;
  const std::vector<double>& m = swallowed_mach_;
  if (mach <= m.front() || m.size() == 1) return swallowed_at(0);
  if (mach >= m.back()) return swallowed_at(m.size() - 1);
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(m.begin(), m.end(), mach) - m.begin()) - 1;
  const double t = (mach - m[i]) / (m[i + 1] - m[i]);
  const double a = swallowed_at(i), b = swallowed_at(i + 1);
  return a + t * (b - a);
}

std::unique_ptr<TableAero> table_aero(const Vehicle& vehicle, const TableAeroOptions& o, TableStore* store,
                                      int threads) {
  if (store) {
    auto body = store->body_table(body_table_key(vehicle, o), [&] { return load_or_build_body_table(vehicle, o, threads); });
    std::shared_ptr<const fins::AeroTable> fin_table;
    if (o.with_fins)
      fin_table = store->fin_table(fin_table_key(vehicle, o), [&] { return build_fin_table(vehicle, o, threads); });
    return std::make_unique<TableAero>(vehicle, std::move(body), std::move(fin_table), o);
  }
  TableFile body_file, fin_file;
  auto body = std::make_shared<const flight::TabulatedBodyAero>(
      load_or_build_body_table(vehicle, o, threads, &body_file.reused, &body_file.path));
  std::shared_ptr<const fins::AeroTable> fin_table;
  if (o.with_fins)
    fin_table = std::make_shared<const fins::AeroTable>(build_fin_table(vehicle, o, threads, &fin_file.reused, &fin_file.path));
  return std::make_unique<TableAero>(vehicle, std::move(body), std::move(fin_table), o, std::move(fin_file),
                                     std::move(body_file));
}

}  // namespace spinfin::vehicle
