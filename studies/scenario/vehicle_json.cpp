#include "studies/scenario/vehicle_json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "engine/core/units.hpp"
#include "studies/scenario/fin_layout.hpp"
#include "studies/spec/file_kind.hpp"
#include "studies/spec/json_file.hpp"
#include "studies/spec/notice.hpp"
#include "studies/spec/spec_error.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// A JSON object with a fixed set of allowed keys, read with its path for messages.
class Object {
 public:
  Object(const json& j, std::string path, const std::string& where, std::initializer_list<const char*> keys)
      : j_(j), path_(std::move(path)), where_(where), keys_(keys.begin(), keys.end()) {
    if (!j_.is_object()) fail(path_, "expected an object");
    for (const auto& [key, value] : j_.items()) {
      (void)value;
      if (std::find(keys_.begin(), keys_.end(), key) != keys_.end()) continue;
      fail(at(excerpt(key)), "unknown key (did you mean '" + closest(key, keys_) + "'?)");
    }
  }

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw std::invalid_argument(visible(where_ + ": " + path + ": " + what));
  }
  std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  bool has(const char* key) const { return j_.contains(key); }
  const json& raw(const char* key) const { return j_.at(key); }

  double number(const char* key, double min, double max, std::optional<double> fallback = std::nullopt) const {
    if (!has(key)) {
      if (fallback) return *fallback;
      fail(at(key), "required number is missing");
    }
    const json& v = j_.at(key);
    if (!v.is_number()) fail(at(key), "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < min || x > max)
      fail(at(key), "value " + fmt(x) + " is outside the allowed range [" + fmt(min) + ", " + fmt(max) + "]");
    return x;
  }
  std::optional<double> optional_number(const char* key, double min, double max) const {
    if (!has(key)) return std::nullopt;
    return number(key, min, max);
  }
  bool boolean(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    if (!j_.at(key).is_boolean()) fail(at(key), "expected true or false");
    return j_.at(key).get<bool>();
  }
  std::string string(const char* key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    if (!j_.at(key).is_string()) fail(at(key), "expected a string");
    return j_.at(key).get<std::string>();
  }

 private:
  const json& j_;
  std::string path_;
  const std::string& where_;
  std::vector<std::string> keys_;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double length_calibers(const body::SphereCone& g) { return g.length() / g.reference_length(); }

VehicleSpec parse_vehicle(const json& j, const std::string& where) {
  const Object top(j, "", where,
                   {"name", "description", "notes", "half_angle_deg", "base_radius_m", "bluntness", "fins",
                    "fin_model", "mass_kg", "roll_inertia_kg_m2", "pitch_inertia_kg_m2",
                    "principal_axis_tilt_deg", "cg_offset_y_m", "cg_offset_m", "cg_offset_y_over_d", "cg_from_nose_calibers",
                    "trim_angle_deg"});
  VehicleSpec v;
  v.name = top.string("name", "");
  v.description = top.string("description", "");
  v.geometry = body::make_sphere_cone(deg_to_rad(top.number("half_angle_deg", 1.0, 60.0)),
                                      top.number("bluntness", 0.0, 0.9), top.number("base_radius_m", 1e-4, 100.0));

  // Mass properties and asymmetries: optional, passed through to the 6-DOF model.
  v.mass.mass_kg = top.optional_number("mass_kg", 1e-6, kInf);
  v.mass.ix_kg_m2 = top.optional_number("roll_inertia_kg_m2", 1e-12, kInf);
  v.mass.iy_kg_m2 = top.optional_number("pitch_inertia_kg_m2", 1e-12, kInf);
  if (auto t = top.optional_number("principal_axis_tilt_deg", -90.0, 90.0)) v.mass.principal_axis_tilt = deg_to_rad(*t);
  // cg_offset_y_m, as the scenario's inline vehicle names it (docs/names.md); the old key
  // cg_offset_m is still read, with a notice.
  if (top.has("cg_offset_m") && top.has("cg_offset_y_m")) top.fail("cg_offset_m", "give cg_offset_y_m only (cg_offset_m is its old name)");
  v.mass.cg_offset_y_m = top.optional_number("cg_offset_y_m", -100.0, 100.0);
  if (top.has("cg_offset_m")) {
    v.mass.cg_offset_y_m = top.optional_number("cg_offset_m", -100.0, 100.0);
    notice_once("vehicle key 'cg_offset_m' is now 'cg_offset_y_m' (the lateral mass-centre offset, m)");
  }
  v.mass.cg_offset_y_over_d = top.optional_number("cg_offset_y_over_d", -1.0, 1.0);
  v.mass.cg_from_nose_calibers = top.optional_number("cg_from_nose_calibers", 0.0, 100.0);
  if (auto t = top.optional_number("trim_angle_deg", -90.0, 90.0)) v.mass.trim_angle = deg_to_rad(*t);
  if (top.has("fin_model")) {
    const Object fm(top.raw("fin_model"), "fin_model", where, {"windward"});
    const std::string w = fm.string("windward", "shock_expansion");
    if (const auto m = fins::windward_model_from_name(w)) v.windward = *m;
    else fm.fail("fin_model.windward", "'" + w + "' is not one of 'shock_expansion', 'wedge', 'conical'");
  }

  if (!top.has("fins")) top.fail("fins", "required array is missing (use [] for a bare body)");
  const json& fins = top.raw("fins");
  if (!fins.is_array()) top.fail("fins", "expected an array of fin objects");
  if (fins.size() > static_cast<std::size_t>(kMaxFins))
    top.fail("fins", std::to_string(fins.size()) + " fins, more than the " + std::to_string(kMaxFins) +
                         " a vehicle may carry (a study's fin_count has the same limit)");
  const double length = length_calibers(v.geometry);
  std::vector<std::shared_ptr<const fins::PlanformLoading>> planforms;  // one per distinct planform
  for (std::size_t i = 0; i < fins.size(); ++i) {
    const std::string path = "fins[" + std::to_string(i) + "]";
    const Object f(fins[i], path, where,
                   {"roll_deg", "cant_deg", "movable", "area_fraction", "station", "roll_arm_calibers",
                    "axial_arm_calibers", "root_chord_calibers", "tip_chord_calibers", "span_calibers",
                    "leading_edge_sweep_deg"});
    fins::Fin fin;
    fin.roll_position = deg_to_rad(f.number("roll_deg", -360.0, 360.0));
    fin.cant = deg_to_rad(f.number("cant_deg", -fins::kMaxCantDeg, fins::kMaxCantDeg, 0.0));
    fin.movable = f.boolean("movable", false);
    // "station": "base" (default) or calibers from the nose tip: the fin's centre of pressure
    // for an area-only fin, the root trailing edge for a planform.
    double station = length;
    if (f.has("station") && f.raw("station").is_string()) {
      if (f.raw("station").get<std::string>() != "base")
        f.fail(f.at("station"), "expected \"base\" or a number of calibers from the nose tip");
    } else {
      station = f.number("station", 0.0, length, length);
    }
    if (f.has("root_chord_calibers") || f.has("span_calibers") || f.has("tip_chord_calibers") ||
        f.has("leading_edge_sweep_deg")) {
      for (const char* derived : {"area_fraction", "roll_arm_calibers", "axial_arm_calibers"})
        if (f.has(derived)) f.fail(f.at(derived), "derived from the planform keys: give one or the other");
      fins::Planform pf;
      pf.root_chord = f.number("root_chord_calibers", 1e-6, 100.0);
      pf.tip_chord = f.number("tip_chord_calibers", 0.0, 100.0, pf.root_chord);
      pf.span = f.number("span_calibers", 1e-6, fins::kMaxSpanCalibers);
      pf.sweep = deg_to_rad(f.number("leading_edge_sweep_deg", 0.0, 79.9, 0.0));
      // Surface flow and arms at the area centroid; chords taken along the axis (cos theta_c ~ 1).
      const double leading_edge = station - pf.root_chord;
      fin.station = leading_edge + pf.centroid_chord();
      if (leading_edge < 0.0 || fin.station > length)
        f.fail(f.at("root_chord_calibers"), "the planform (root leading edge " + fmt(leading_edge) +
                                                ", centroid " + fmt(fin.station) + " calibers from the nose tip) is not on the body [0, " +
                                                fmt(length) + "]");
      const double d = v.geometry.reference_length();
      const double x_cone = (fin.station * d + v.geometry.apex_to_nose_tip()) / std::cos(v.geometry.half_angle);
      if (x_cone < v.geometry.tangency_station())
        f.fail(f.at("root_chord_calibers"), "the planform's centroid lies on the nose cap, not on the cone");
      const double root_radius = v.geometry.radius_at(x_cone) / d;
      std::shared_ptr<const fins::PlanformLoading> loading;
      for (const auto& known : planforms) {
        const fins::Planform& q = known->planform();
        if (q.root_chord == pf.root_chord && q.tip_chord == pf.tip_chord && q.span == pf.span &&
            q.sweep == pf.sweep && known->root_radius() == root_radius)
          loading = known;
      }
      if (!loading) {
        loading = std::make_shared<const fins::PlanformLoading>(pf, root_radius);
        planforms.push_back(loading);
      }
      fin = fins::with_planform(fin, loading);
      if (!v.mass.cg_from_nose_calibers)
        f.fail(f.at("root_chord_calibers"), "a planform fin needs cg_from_nose_calibers (its axial arm is derived)");
      fin.axial_arm = fin.station - *v.mass.cg_from_nose_calibers;
      v.fins.fins.push_back(fin);
      continue;
    }
    fin.station = station;
    fin.area_fraction = f.number("area_fraction", 0.0, fins::kMaxAreaFraction, 0.01);
    fin.roll_arm = f.number("roll_arm_calibers", 0.0, 10.0, 0.5);
    if (f.has("axial_arm_calibers")) {
      fin.axial_arm = f.number("axial_arm_calibers", -100.0, 100.0);
    } else if (v.mass.cg_from_nose_calibers) {
      fin.axial_arm = fin.station - *v.mass.cg_from_nose_calibers;
    } else {
      f.fail(f.at("axial_arm_calibers"), "missing, and no cg_from_nose_calibers to derive it from");
    }
    v.fins.fins.push_back(fin);
  }
  // The surface flow is evaluated at one station (engine/fins/body_surface_flow.hpp): said here,
  // with the fin's path, rather than by the engine when the table is built.
  for (std::size_t i = 1; i < v.fins.fins.size(); ++i)
    if (std::abs(v.fins.fins[i].station - v.fins.fins[0].station) > 1e-9 * length)
      top.fail("fins[" + std::to_string(i) + "].station",
               "this fin's centre (" + fmt(v.fins.fins[i].station) + " calibers from the nose tip) is not at fins[0]'s (" +
                   fmt(v.fins.fins[0].station) + "): fins at different axial stations are not supported (the surface "
                   "flow is evaluated at one station)");
  // Two fins at one roll position would be one fin of twice the area, computed as two.
  for (std::size_t i = 0; i < v.fins.fins.size(); ++i)
    for (std::size_t k = 0; k < i; ++k) {
      const double apart = std::remainder(v.fins.fins[i].roll_position - v.fins.fins[k].roll_position, 2.0 * kPi);
      if (std::abs(apart) < 1e-9)
        top.fail("fins[" + std::to_string(i) + "].roll_deg",
                 "value " + fmt(rad_to_deg(v.fins.fins[i].roll_position)) + " is the roll position of fins[" +
                     std::to_string(k) + "]: two fins cannot share one");
    }
  v.canonical = j.dump();
  return v;
}

VehicleSpec load_vehicle(const std::string& path) {
  const json j = read_json_file(path, "");
  require_file_kind(j, FileKind::vehicle, path);
  return parse_vehicle(j, path);
}

}  // namespace spinfin::studies
