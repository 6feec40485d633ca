// The "aero" object of a scenario: linear coefficients, or the tables model's fin mode, damping,
// trim and grids.
#include <filesystem>

#include "engine/core/units.hpp"
#include "engine/fins/fin_set.hpp"
#include "studies/scenario/scenario_readers.hpp"

namespace spinfin::studies::scenario_json {

namespace {

void read_aero_tables(Reader& r, const std::string& base_dir, FlightScenario& s) {
  vehicle::TableAeroOptions& t = s.tables;
  const std::string fins = r.text("fins", "nonlinear", {"nonlinear", "cant_only", "none"});
  t.with_fins = fins != "none";
  t.fins = fins == "cant_only" ? flight::FinModelMode::cant_only : flight::FinModelMode::full;
  // Damping comes from the models (body table Cmq + Cmalphadot, fin table Clp, per Mach and
  // alpha); a typed value overrides it (reported in summary.json).
  if (r.has("pitch_damping_per_rad")) t.damping.pitch = r.number("pitch_damping_per_rad", 0.0);
  if (r.has("roll_damping_per_rad")) t.damping.roll = r.number("roll_damping_per_rad", 0.0);
  const double trim_default = s.vehicle->mass.trim_angle ? rad_to_deg(*s.vehicle->mass.trim_angle) : 0.0;
  t.trim.trim_alpha = deg_to_rad(r.number("trim_alpha_deg", trim_default, -90.0, 90.0));
  t.trim.trim_plane_roll = deg_to_rad(r.number("trim_plane_roll_deg", 0.0, -360.0, 360.0));
  if (r.has("mach_min")) s.mach_min = r.number("mach_min", 1.5, 1.0, 100.0, true);
  if (r.has("mach_max")) s.mach_max = r.number("mach_max", 20.0, 1.0, 100.0, true);
  if (s.mach_min && s.mach_max && *s.mach_min >= *s.mach_max) {
    const json v = *s.mach_min;
    fail(r.at("mach_min"), "must be below mach_max (" + json(*s.mach_max).dump() + "): the Mach grid is [mach_min, mach_max]", &v);
  }
  // Two nodes at least: one node would be a constant-Mach table, clamped everywhere else.
  s.mach_nodes = static_cast<int>(r.integer("mach_nodes", 6, 2, 64));
  t.fin_grid.alpha = default_alpha_grid(deg_to_rad(r.number("alpha_max_deg", 40.0, 0.0, 80.0, true)));
  t.fin_grid.roll_count = static_cast<int>(r.integer("roll_nodes", 36, 4, 720));
  // Cant grid: the control's range unless given (read after /control, see parse_flight_scenario).
  if (r.has("cant_max_deg")) t.fin_grid.cant = {deg_to_rad(r.number("cant_max_deg", 0.0, 0.0, fins::kMaxCantDeg, true))};
  t.fin_grid.cant.push_back(static_cast<double>(r.integer("cant_nodes", 5, 2, 64)));  // completed later
  if (r.has("reynolds_per_m")) t.reynolds_per_metre = r.number("reynolds_per_m", 1e6, 0.0, 1e12, true);
  const std::string cache = r.text("cache_dir", "");
  if (!cache.empty()) t.cache_dir = (std::filesystem::path(base_dir) / cache).string();
  // A prebuilt fin table (`spinfin table --out FILE`), relative to the scenario: its hash is
  // checked against the vehicle's fins when the tables are made (make_aero).
  const std::string prebuilt = r.text("fin_table_file", "");
  if (!prebuilt.empty()) {
    t.fin_table_file = (std::filesystem::path(base_dir) / prebuilt).string();
    if (!std::filesystem::is_regular_file(t.fin_table_file)) {
      const json v = prebuilt;
      fail(r.at("fin_table_file"), "no such file: '" + t.fin_table_file + "' (write it with `spinfin table --vehicle V --out FILE`)", &v);
    }
  }
  r.finish();
}

}  // namespace

void read_aero(const json& j, const std::string& base_dir, FlightScenario& s) {
  Reader r(j, "/aero");
  s.aero_model = r.text("model", "linear", {"linear", "tables"});
  if (s.aero_model == "tables") return read_aero_tables(r, base_dir, s);
  flight::LinearAeroParameters& a = s.aero;
  a.axial = r.number("axial_coefficient", 0.0);
  a.normal_slope = r.number("normal_force_slope_per_rad", 0.0);
  a.pitching_slope = r.required_number("pitching_moment_slope_per_rad");
  a.damping.pitch = r.number("pitch_damping_per_rad", 0.0);
  a.damping.roll = r.number("roll_damping_per_rad", 0.0);
  a.trim.trim_alpha = deg_to_rad(r.number("trim_alpha_deg", 0.0, -90.0, 90.0));
  a.trim.trim_plane_roll = deg_to_rad(r.number("trim_plane_roll_deg", 0.0, -360.0, 360.0));
  a.roll_per_cant = r.number("roll_per_cant_per_rad", 0.0);
  a.cn_fin_per_cant = r.number("fin_normal_per_cant_per_rad", 0.0);
  r.finish();
}

// Tables: the cant grid spans +-max(cant limit of the control, |initial cant|) in cant_nodes.
void complete_cant_grid(FlightScenario& s) {
  std::vector<double>& c = s.tables.fin_grid.cant;
  const int n = static_cast<int>(c.back());
  double top = c.size() == 2 ? c.front() : 0.0;
  if (top == 0.0)
    top = std::max({s.config.control.enabled ? s.config.control.cant_limit : 0.0,
                    std::abs(s.config.initial.cant), deg_to_rad(1.0)});
  c.clear();
  for (int i = 0; i < n; ++i) c.push_back(-top + 2.0 * top * i / (n - 1));
}

}  // namespace spinfin::studies::scenario_json
