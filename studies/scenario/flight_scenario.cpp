#include "studies/scenario/flight_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/core/units.hpp"
#include "engine/fins/fin_set.hpp"
#include "engine/flight/trajectory.hpp"
#include "studies/scenario/scenario_readers.hpp"
#include "studies/spec/file_kind.hpp"
#include "studies/spec/hash.hpp"
#include "studies/spec/json_file.hpp"
#include "studies/spec/limits.hpp"

namespace spinfin::studies {

namespace {

using namespace scenario_json;

void read_atmosphere(const json& j, FlightScenario& s) {
  Reader r(j, "/atmosphere");
  AtmosphereChoice& a = s.atmosphere;
  a.model = r.text("model", "us1976", {"us1976", "exponential", "constant"});
  a.sea_level.density_kg_m3 = r.number("density_kg_m3", 1.225, 0.0, kInf);
  a.sea_level.pressure_Pa = r.number("pressure_Pa", 101325.0, 0.0, kInf);
  a.sea_level.speed_of_sound_m_s = r.number("speed_of_sound_m_s", 300.0, 0.0, kInf, true);
  a.scale_height_m = r.number("scale_height_m", 7200.0, 0.0, kInf, true);
  r.finish();
}

void read_earth(const json& j, FlightScenario& s) {
  Reader r(j, "/earth");
  const std::string m =
      r.text("model", "flat", {"flat", "flat_inverse_square", "spherical_rotating"});
  flight::EarthOptions& e = s.config.earth;
  e.shape = m == "spherical_rotating" ? flight::EarthShape::spherical_rotating
                                      : flight::EarthShape::flat;
  e.flat_gravity = m == "flat_inverse_square" ? flight::FlatGravity::inverse_square
                                              : flight::FlatGravity::constant;
  e.g0_m_s2 = r.number("g0_m_s2", e.g0_m_s2, 0.0, 100.0);
  r.finish();
}

void read_initial(const json& j, FlightScenario& s) {
  Reader r(j, "/initial");
  flight::InitialState& i = s.config.initial;
  i.launch.altitude_m = r.required_number("altitude_m", -1e4, 1e7);
  i.launch.latitude = deg_to_rad(r.number("latitude_deg", 0.0, -90.0, 90.0));
  i.launch.longitude = deg_to_rad(r.number("longitude_deg", 0.0, -360.0, 360.0));
  // > 0: at rest the incidence has no direction (a flight at 0 m/s read alpha 92 deg at once).
  i.launch.speed_m_s = r.required_number("speed_m_s", 0.0, 1e5, true);
  i.launch.flight_path_angle = deg_to_rad(r.number("flight_path_angle_deg", 0.0, -90.0, 90.0));
  i.launch.heading = deg_to_rad(r.number("heading_deg", 0.0, -360.0, 360.0));
  i.alpha_total = deg_to_rad(r.number("alpha_total_deg", 0.0, 0.0, 180.0));
  i.roll_orientation = deg_to_rad(r.number("roll_orientation_deg", 0.0, -360.0, 360.0));
  // Bounded so the rates in rad/s stay finite (a spin of 1e308 Hz overflowed to inf).
  i.body_rates = {2.0 * kPi * r.number("spin_hz", 0.0, -1e6, 1e6), deg_to_rad(r.number("pitch_rate_deg_s", 0.0, -1e8, 1e8)),
                  deg_to_rad(r.number("yaw_rate_deg_s", 0.0, -1e8, 1e8))};
  i.cant = deg_to_rad(r.number("cant_deg", 0.0, -fins::kMaxCantDeg, fins::kMaxCantDeg));
  r.finish();
}

void read_control(const json& j, FlightScenario& s) {
  Reader r(j, "/control");
  flight::RollControl& c = s.config.control;
  c.enabled = r.boolean("enabled", true);
  c.gain_s = r.number("gain_s", 0.0, 0.0, kInf);
  c.cant_limit = deg_to_rad(r.number("cant_limit_deg", 10.0, 0.0, fins::kMaxCantDeg));
  c.cant_rate_limit = deg_to_rad(r.number("cant_rate_limit_deg_s", 1e6, 0.0, kInf, true));
  c.time_constant_s = r.number("time_constant_s", 0.02, 0.0, kInf, true);
  if (const json* sched = r.child("spin_schedule")) {
    if (!sched->is_array() || sched->empty())
      fail(r.at("spin_schedule"), "expected a non-empty array of {time_s, spin_hz}", sched);
    for (std::size_t k = 0; k < sched->size(); ++k) {
      Reader p((*sched)[k], r.at("spin_schedule") + "/" + std::to_string(k));
      const double t = p.required_number("time_s", 0.0, kInf);
      const double hz = p.required_number("spin_hz");
      p.finish();
      if (!c.schedule.empty() && t <= c.schedule.back().time_s)
        fail(p.at("time_s"), "times must increase", &(*sched)[k]["time_s"]);
      c.schedule.push_back({t, 2.0 * kPi * hz});
    }
  }
  r.finish();
}

void read_stop(const json& j, FlightScenario& s) {
  Reader r(j, "/stop");
  flight::StopConditions& st = s.config.stop;
  st.max_time_s = r.number("max_time_s", st.max_time_s, 0.0, 1e6, true);
  st.altitude_floor_m = r.number("altitude_floor_m", 0.0, -1e4, 1e7);
  st.altitude_ceiling_m = r.number("altitude_ceiling_m", kInf, -1e4, kInf);
  st.alpha_limit = deg_to_rad(r.number("alpha_limit_deg", 180.0, 0.0, 180.0, true));
  r.finish();
}

void read_integrator(const json& j, FlightScenario& s) {
  Reader r(j, "/integrator");
  flight::IntegratorOptions& io = s.config.integrator;
  const std::string method = r.text("method", "dopri5", {"dopri5", "cash_karp54", "fehlberg78", "bulirsch_stoer"});
  for (flight::IntegratorMethod m : flight::kIntegratorMethods)
    if (method == flight::integrator_method_name(m)) io.method = m;
  io.abs_tol = r.number("abs_tol", 1e-8, 0.0, 1.0, true);
  io.rel_tol = r.number("rel_tol", 1e-8, 0.0, 1.0, true);
  io.max_step_s = r.number("max_step_s", io.max_step_s, 0.0, 10.0, true);
  io.output_interval_s = r.number("output_interval_s", io.output_interval_s, 0.0, 100.0, true);
  io.max_steps = static_cast<std::uint64_t>(r.integer("max_steps", 0, 1, 1'000'000'000'000));  // 0: the default
  io.max_wall_time_s = r.number("max_wall_time_s", io.max_wall_time_s, 0.0, 1e7, true);
  r.finish();
}

void read_resonance(const json& j, FlightScenario& s) {
  Reader r(j, "/resonance");
  flight::ResonanceOptions& o = s.config.resonance;
  o.band = r.number("band", o.band, 0.0, 1.0, true);
  if (r.has("lock_in_cycles"))  // a time in resonance is not a capture (issue 13): say so, do not ignore it
    fail(r.at("lock_in_cycles"), "no longer used: lock_in is now lock_in_margin < 0, the roll equation at the "
                                 "critical spin (docs/resonance-metrics.md); remove the key");
  o.alpha_divergence_limit =
      deg_to_rad(r.number("alpha_divergence_limit_deg", 30.0, 0.0, 180.0, true));
  o.alpha_growth_factor = r.number("alpha_growth_factor", 0.0, 0.0, kInf);
  o.reference_alpha = deg_to_rad(r.number("reference_alpha_deg", 0.0, 0.0, 180.0));
  o.recovery_alpha_fraction = r.number("recovery_alpha_fraction", o.recovery_alpha_fraction, 0.0, 1.0, true);
  r.finish();
}

// What the flight will hold in memory, before anything is built: its trajectory rows (one per
// output_interval_s up to max_time_s) and the fin table's nodes.
void check_memory(const FlightScenario& s, bool tables) {
  const flight::IntegratorOptions& io = s.config.integrator;
  const double rows = std::floor(s.config.stop.max_time_s / io.output_interval_s) + 2;
  if (auto why = beyond_limit(rows, HUGE_VAL, sizeof(flight::TrajectoryRow), "trajectory rows"); !why.empty())
    fail("/integrator/output_interval_s", "a flight of up to /stop/max_time_s = " + json(s.config.stop.max_time_s).dump() +
                                              " s sampled every " + json(io.output_interval_s).dump() + " s: " + why);
  if (!tables || !s.tables.with_fins) return;
  const fins::TableGrid& g = s.tables.fin_grid;
  const double nodes = static_cast<double>(s.mach_nodes) * static_cast<double>(g.alpha.size()) *
                       g.cant.back() * static_cast<double>(g.roll_count);  // cant: still its node count here
  if (auto why = beyond_limit(nodes, HUGE_VAL, fins::AeroTable::kComponents * sizeof(double), "fin table nodes"); !why.empty())
    fail("/aero", "mach_nodes x alpha nodes x cant_nodes x roll_nodes: " + why + "; use fewer nodes");
}

// A start no flight can leave: it would stop at its first step, or fly where the stop conditions
// say it has already ended (underground for 60 s with status ok, before these checks).
void check_start_state(const FlightScenario& s) {
  const double h = s.config.initial.launch.altitude_m;
  const flight::StopConditions& st = s.config.stop;
  const auto metres = [](double x) { return json(x).dump() + " m"; };
  const json altitude = h, alpha = rad_to_deg(s.config.initial.alpha_total);
  if (h <= st.altitude_floor_m)
    fail("/initial/altitude_m", "the flight starts at or below its altitude floor /stop/altitude_floor_m = " +
                                    metres(st.altitude_floor_m) + ": it would end at once; start above the floor",
         &altitude);
  if (h >= st.altitude_ceiling_m)
    fail("/initial/altitude_m", "the flight starts at or above its altitude ceiling /stop/altitude_ceiling_m = " +
                                    metres(st.altitude_ceiling_m) + ": it would end at once",
         &altitude);
  if (s.config.initial.alpha_total >= st.alpha_limit)
    fail("/initial/alpha_total_deg", "the flight starts at or beyond its incidence limit /stop/alpha_limit_deg = " +
                                         json(rad_to_deg(st.alpha_limit)).dump() + ": it would end at once",
         &alpha);
}

// The least work the integrator settings ask for: steps of at most max_step_s over max_time_s.
void check_step_work(const FlightScenario& s) {
  constexpr double kMaxFlightSteps = 1e8;  // ~20 min of a table flight; the shipped ones take 1e3-1e4
  const double steps = s.config.stop.max_time_s / s.config.integrator.max_step_s;
  const json max_step = s.config.integrator.max_step_s;
  if (!(steps <= kMaxFlightSteps))
    fail("/integrator/max_step_s", "a flight of up to /stop/max_time_s = " + json(s.config.stop.max_time_s).dump() +
                                       " s in steps of at most this takes at least " + json(steps).dump() +
                                       " steps, more than the 1e8 one flight may take; raise max_step_s or shorten max_time_s",
         &max_step);
}

// Cants that change nothing or that the fins cannot take are refused with their key: an
// initial cant beyond the cant limit, and, on a table vehicle without a movable fin, a control
// cant (initial.cant_deg) or a roll control (on by default), which would act on no fin.
void check_cants(const json& j, const FlightScenario& s, bool tables) {
  const flight::RollControl& c = s.config.control;
  const double cant = s.config.initial.cant;
  const auto value = [&]() -> const json* { return &j.at("initial").at("cant_deg"); };
  if (std::abs(cant) > c.cant_limit * (1.0 + 1e-12))
    fail("/initial/cant_deg", "beyond /control/cant_limit_deg = " + json(rad_to_deg(c.cant_limit)).dump() +
                                  " (the movable fins cannot be canted past their limit)", value());
  if (!tables || !s.vehicle) return;
  const auto& fins = s.vehicle->fins.fins;
  if (std::any_of(fins.begin(), fins.end(), [](const fins::Fin& f) { return f.movable; })) return;
  if (cant != 0.0)
    fail("/initial/cant_deg", "the vehicle has no movable fin, so a cant of the movable fins changes nothing (mark "
                              "fins \"movable\": true, or give the fins their own cant_deg)", value());
  if (c.enabled)
    fail(j.contains("control") && j["control"].contains("enabled") ? "/control/enabled" : "/control",
         "the roll control is on (the default) but the vehicle has no movable fin to cant: set \"control\": "
         "{\"enabled\": false}, or mark fins \"movable\": true");
}

}  // namespace

FlightScenario parse_flight_scenario(const json& j, const std::string& base_dir) {
  FlightScenario s;
  s.config.integrator.abs_tol = 1e-8;
  s.config.integrator.rel_tol = 1e-8;
  Reader top(j, "");
  s.description = top.text("description", "");
  const json* vehicle = top.child("vehicle");
  if (vehicle == nullptr) fail("/vehicle", "required object is missing");
  const json* aero = top.child("aero");
  const bool tables = aero != nullptr && aero->is_object() && aero->contains("model") &&
                      (*aero)["model"] == "tables";
  const json* overrides = top.child("vehicle_overrides");
  if (overrides != nullptr && !tables) fail("/vehicle_overrides", "only with \"aero\": {\"model\": \"tables\"}");
  if (tables)
    read_vehicle_file(*vehicle, base_dir, overrides, s);
  else
    read_vehicle_inline(*vehicle, s);
  if (aero == nullptr) fail("/aero", "required object is missing");
  read_aero(*aero, base_dir, s);
  const json* initial = top.child("initial");
  if (initial == nullptr) fail("/initial", "required object is missing");
  read_initial(*initial, s);
  if (const json* x = top.child("atmosphere")) read_atmosphere(*x, s);
  if (const json* x = top.child("earth")) read_earth(*x, s);
  if (const json* x = top.child("control")) {
    read_control(*x, s);
  }
  if (const json* x = top.child("stop")) read_stop(*x, s);
  if (const json* x = top.child("integrator")) read_integrator(*x, s);
  if (const json* x = top.child("resonance")) read_resonance(*x, s);
  top.finish();
  check_start_state(s);
  check_step_work(s);
  check_cants(j, s, tables);
  check_memory(s, tables);
  if (tables) {  // the tables' options complete: bad grids fail here, before any table build
    complete_cant_grid(s);
    const auto atmosphere = make_atmosphere(s.atmosphere);
    s.tables.fin_grid.mach = table_mach_grid(s, *atmosphere);
    if (!s.tables.reynolds_per_metre) s.tables.reynolds_per_metre = initial_reynolds_per_metre(s, *atmosphere);
  }
  const double trim = tables ? s.tables.trim.trim_alpha : s.aero.trim.trim_alpha;
  if (s.config.resonance.reference_alpha == 0.0) s.config.resonance.reference_alpha = std::abs(trim);
  s.hash = fnv1a64(s.vehicle ? s.vehicle->canonical : std::string(), json_hash(j));
  return s;
}

FlightScenario load_flight_scenario(const std::string& path) {
  const json j = read_json_file(path, "");
  require_file_kind(j, FileKind::scenario, path);
  try {
    return parse_flight_scenario(j, std::filesystem::path(path).parent_path().string());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
}

}  // namespace spinfin::studies
