// From a parsed scenario to the flight's models: the tables' grids and Reynolds number (decided
// here, stored by parse_flight_scenario), the aerodynamic model (linear, or the engine's table
// aerodynamics with a study's cache as its table store) and the atmosphere.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/core/units.hpp"
#include "engine/flight/us1976_atmosphere.hpp"
#include "studies/run/shared_cache.hpp"
#include "studies/spec/notice.hpp"
#include "studies/scenario/scenario_readers.hpp"

namespace spinfin::studies {

using scenario_json::fail;
using nlohmann::json;

std::vector<double> geometric_grid(double lo, double hi, int n) {
  if (n <= 1 || !(hi > lo)) return {lo};
  std::vector<double> g(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    g[static_cast<std::size_t>(i)] = lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1));
  return g;
}

std::vector<double> default_alpha_grid(double alpha_max_rad) {
  static const double deg[] = {0, 1, 2, 4, 6, 9, 12, 16, 20, 25, 30, 40, 50, 60, 70, 80};
  const double top = std::min(alpha_max_rad, deg_to_rad(80.0));
  std::vector<double> g;
  for (double a : deg) {
    const double r = deg_to_rad(a);
    if (r < top - 1e-9) g.push_back(r);
  }
  g.push_back(top);
  return g;
}

std::vector<double> table_mach_grid(const FlightScenario& s, const flight::Atmosphere& atmosphere) {
  const flight::LaunchPoint& launch = s.config.initial.launch;
  const flight::AtmosphereSample air = atmosphere.sample(launch.altitude_m);
  const double m0 = launch.speed_m_s / air.speed_of_sound_m_s;
  auto num = [](double x, int digits) {
    std::ostringstream o;
    o.precision(digits);
    o << x;
    return o.str();
  };
  const std::string initial = "initial Mach " + num(m0, 4) + " (" + num(launch.speed_m_s, 6) +
                              " m/s, speed of sound " + num(air.speed_of_sound_m_s, 5) + " m/s at " +
                              num(launch.altitude_m, 6) + " m)";
  // The body and fin tables come from supersonic surface-flow and fin models.
  if (!(m0 > 1.0)) {
    const json v = launch.speed_m_s;
    fail("/initial/speed_m_s", "table aerodynamics need a supersonic initial Mach (> 1): " + initial, &v);
  }
  const double hi = s.mach_max.value_or(1.1 * m0);
  if (s.mach_min) {
    if (*s.mach_min >= hi) {
      const json v = *s.mach_min;
      fail("/aero/mach_min", "must be below the grid's top, mach_max = " + num(hi, 4) +
                                 (s.mach_max ? std::string() : " (default: 1.1 x the " + initial + ")"),
           &v);
    }
    return geometric_grid(*s.mach_min, hi, s.mach_nodes);
  }
  const double lo = std::min(1.5, 0.9 * hi);
  if (!(lo > 1.0)) {
    const json v = s.mach_max ? *s.mach_max : launch.speed_m_s;
    fail(s.mach_max ? "/aero/mach_max" : "/initial/speed_m_s",
         "table aerodynamics need a supersonic Mach grid: the default grid [" + num(lo, 4) + ", " + num(hi, 4) +
             "] (mach_min = min(1.5, 0.9 x mach_max), mach_max = 1.1 x the initial Mach; " + initial +
             ") has its lowest node at or below Mach 1: set /aero/mach_min",
         &v);
  }
  return geometric_grid(lo, hi, s.mach_nodes);
}

std::optional<double> scenario_json::initial_reynolds_per_metre(const FlightScenario& s,
                                                                const flight::Atmosphere& atmosphere) {
  const flight::LaunchPoint& launch = s.config.initial.launch;
  const flight::AtmosphereSample air = atmosphere.sample(launch.altitude_m);
  const double re = air.density_kg_m3 * launch.speed_m_s / flight::air_viscosity(air);
  if (!(re > 0.0)) return std::nullopt;
  return re;
}

namespace {

// A study's SharedCache as the engine's table store: one body table and one fin table per key
// for all samples.
class SharedTableStore final : public vehicle::TableStore {
 public:
  explicit SharedTableStore(SharedCache& cache) : cache_(cache) {}
  std::shared_ptr<const flight::TabulatedBodyAero> body_table(
      std::uint64_t key, const std::function<flight::TabulatedBodyAero()>& build) override {
    return cache_.get_or_build<flight::TabulatedBodyAero>(key, build);
  }
  std::shared_ptr<const fins::AeroTable> fin_table(std::uint64_t key,
                                                   const std::function<fins::AeroTable()>& build) override {
    return cache_.get_or_build<fins::AeroTable>(key, build);
  }

 private:
  SharedCache& cache_;
};

}  // namespace

std::unique_ptr<flight::AeroModel> make_aero(const FlightScenario& s, const std::string& cache_dir, int threads,
                                             SharedCache* shared) {
  if (s.aero_model != "tables") return std::make_unique<flight::LinearAero>(s.aero);
  vehicle::TableAeroOptions t = s.tables;
  if (t.cache_dir.empty()) t.cache_dir = cache_dir;
  if (!t.note) t.note = notice_once;
  try {
    if (!shared) return vehicle::table_aero(*s.vehicle, t, nullptr, threads);
    SharedTableStore store(*shared);
    return vehicle::table_aero(*s.vehicle, t, &store, threads);
  } catch (const vehicle::PrebuiltFinTableError& e) {
    throw std::invalid_argument(std::string("/aero/fin_table_file: ") + e.what());
  }
}

std::unique_ptr<flight::Atmosphere> make_atmosphere(const AtmosphereChoice& a) {
  if (a.model == "us1976") return std::make_unique<flight::Us1976Atmosphere>();
  if (a.model == "constant") return std::make_unique<flight::ConstantAtmosphere>(a.sea_level);
  return std::make_unique<flight::ExponentialAtmosphere>(
      a.sea_level.density_kg_m3, a.sea_level.pressure_Pa, a.scale_height_m,
      a.sea_level.speed_of_sound_m_s);
}

}  // namespace spinfin::studies
