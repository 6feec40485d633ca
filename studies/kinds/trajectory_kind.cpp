// Evaluation kind `trajectory`: the base document IS a flight scenario (inline, or a file via
// the study's "base": "file.json"; format configs/scenarios/README.md), parsed by
// parse_flight_scenario and flown by fly_scenario, the same path as `spinfin fly`. Parameters
// are scenario paths such as aero.trim_alpha_deg, vehicle.cg_offset_y_m, initial.spin_hz.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "engine/core/units.hpp"
#include "engine/fins/fin_set.hpp"
#include "studies/kinds/kinds.hpp"
#include "studies/scenario/scenario_flight.hpp"
#include "studies/scenario/unusual_inputs.hpp"
#include "studies/spec/spec_error.hpp"
#include "studies/spec/spec_reader.hpp"

namespace spinfin::studies {

namespace {

OutputColumn status_column(const char* name, const char* description) {
  OutputColumn c{name, description};
  c.status = true;
  return c;
}

class TrajectoryEvaluator final : public Evaluator {
 public:
  std::string kind() const override { return "trajectory"; }
  std::vector<InputSpec> inputs() const override {
    return {{"vehicle", "scenario vehicle: mass, inertias, CG offset, reference area/length", true, {}, false, std::nullopt},
            {"aero", "aerodynamic model", true, {}, false, std::nullopt},
            {"initial", "entry state", true, {}, false, std::nullopt}};
  }
  bool strict_inputs() const override { return false; }
  // A vehicle file named by the scenario (relative to the scenario file) is inlined and its
  // vehicle_overrides merged in, so the study's samples need no file and vehicle fields such as
  // vehicle.cg_from_nose_calibers or vehicle.fins[*].cant_deg become parameter paths.
  void prepare_base(nlohmann::json& base, const std::filesystem::path& dir) const override {
    if (!base.contains("vehicle") || !base["vehicle"].is_string()) return;
    const std::filesystem::path file = dir / base["vehicle"].get<std::string>();
    nlohmann::json vehicle = read_json_file(file, "/base/vehicle");
    if (!vehicle.is_object()) throw SpecError("/base/vehicle", "the vehicle file '" + file.string() + "' holds no object");
    if (base.contains("vehicle_overrides")) {
      if (!base["vehicle_overrides"].is_object())
        throw SpecError("/base/vehicle_overrides", "must be an object", &base["vehicle_overrides"]);
      vehicle.merge_patch(base["vehicle_overrides"]);
      base.erase("vehicle_overrides");
    }
    base["vehicle"] = std::move(vehicle);
  }
  // Fin tables are keyed by their grids, and a scenario's cant grid spans its control's cant
  // limit or, with the control off, its own initial cant: a study over initial.cant_deg would
  // build one table per sampled cant (issue 13: 337 MB at row 294 of a 400-sample Monte Carlo).
  // The study's cant range is known before the run, so the base's table grid is set to span it
  // (aero.cant_max_deg, unless the scenario names one): one table per fin geometry.
  void prepare_for_parameters(nlohmann::json& base, const std::vector<ParameterReach>& reach) const override {
    double cant = 0.0;
    bool varies = false;
    for (const ParameterReach& r : reach)
      if (r.path == "initial.cant_deg") cant = std::max(cant, r.max_abs), varies = true;
    if (!varies || !base.contains("aero") || !base["aero"].is_object() || base["aero"].contains("cant_max_deg")) return;
    double grid_top = 0.0;  // what the base scenario alone spans (control limit, initial cant, 1 deg)
    try {
      const FlightScenario s = parse_flight_scenario(base);
      if (s.aero_model != "tables") return;
      grid_top = rad_to_deg(s.tables.fin_grid.cant.back());
    } catch (const std::exception&) {
      return;  // validate_base reports what is wrong with the base
    }
    base["aero"]["cant_max_deg"] = std::min(fins::kMaxCantDeg, std::max(grid_top, cant));
  }

  void validate_base(const nlohmann::json& base) const override {
    try {
      (void)parse_flight_scenario(base);
    } catch (const std::invalid_argument& e) {
      throw SpecError("/base", std::string("not a valid flight scenario: ") + e.what());
    }
  }
  std::vector<std::string> unusual_inputs(const nlohmann::json& base) const override {
    try {
      return unusual_scenario_inputs(parse_flight_scenario(base));
    } catch (const std::exception&) {
      return {};  // validate_base says what is wrong
    }
  }
  // What the flight reads: not its description, and with the roll control off (the fixed-cant
  // fins keep their initial cant) not the control's command, gain and actuator; its cant limit
  // still bounds the initial cant and spans the tables' cant grid, so it stays.
  nlohmann::json resolved_inputs(const nlohmann::json& sample) const override {
    nlohmann::json r = sample;
    r.erase("description");
    if (r.contains("control") && r["control"].is_object() && r["control"].contains("enabled") &&
        r["control"]["enabled"] == false)
      for (const char* key : {"gain_s", "cant_rate_limit_deg_s", "time_constant_s", "spin_schedule"})
        r["control"].erase(key);
    return r;
  }
  // Outcomes (lock_in, alpha_divergence, recovered) are their own columns, true / false; the
  // row status says only whether the numbers can be trusted (docs/resonance-metrics.md).
  std::vector<OutputColumn> outputs() const override {
    return {{"peak_alpha_deg", "peak total incidence, deg"},
            {"time_in_resonance_s", "time with spin within the band of the critical spin, s"},
            {"lock_in", "the spin was captured at the critical spin (lock_in_margin < 0)", true},
            {"alpha_divergence", "the incidence diverged (limit or growth criterion, or the alpha-limit stop)", true},
            {"final_spin_hz", "spin rate at the end, Hz"},
            {"max_fin_normal_force_N", "peak normal force on one fin, N"},
            {"final_time_s", "flight time to the stop condition, s"},
            {"entropy_swallowed_fraction", "entropy-layer fraction swallowed at the fin station that the fin table assumes at the row of peak incidence (empty: linear aerodynamics)", false, true},
            {"recovered", "entered resonance, left it, and alpha decayed", true},
            {"lock_in_margin", "> 0: the roll drive carries the spin through resonance, < 0: captured "
                               "(docs/resonance-metrics.md)"},
            // When each outcome and peak was decided, and the validity of the flight up to then
            // (docs/resonance-metrics.md, "Validity per outcome"); `status` is the whole flight's.
            {"lock_in_time_s", "time the lock-in was decided: the capture, or the spin leaving the band for good, s"},
            status_column("lock_in_status", "validity of the flight up to lock_in_time_s"),
            {"alpha_divergence_time_s", "time alpha_divergence was decided: the first row past the criterion, else the end, s"},
            status_column("alpha_divergence_status", "validity of the flight up to alpha_divergence_time_s"),
            {"recovered_time_s", "time recovered was decided: the first row past the divergence limit, else the end, s"},
            status_column("recovered_status", "validity of the flight up to recovered_time_s"),
            {"peak_alpha_time_s", "time of the peak incidence, s"},
            status_column("peak_alpha_status", "validity of the flight up to peak_alpha_time_s"),
            {"lock_in_margin_time_s", "time of the smallest lock-in score, s"},
            status_column("lock_in_margin_status", "validity of the flight up to lock_in_margin_time_s"),
            {"max_fin_normal_force_time_s", "time of the peak fin normal force, s"},
            status_column("max_fin_normal_force_status", "validity of the flight up to max_fin_normal_force_time_s")};
  }

  Row evaluate(const nlohmann::json& sample, SampleContext& ctx) const override {
    const FlightScenario s = parse_flight_scenario(sample);
    const flight::FlightResult f = fly_scenario(s, &ctx.cache);  // tables shared across samples
    const flight::ResonanceSummary& m = f.summary;
    // The swallowed fraction at the row of peak incidence (the first one on a tie).
    const auto peak = std::max_element(f.rows.begin(), f.rows.end(), [](const auto& a, const auto& b) {
      return a.alpha_total < b.alpha_total;
    });
    const double swallowed = peak != f.rows.end() && peak->entropy_swallowed_fraction ? *peak->entropy_swallowed_fraction : kNoValue;
    Row r;
    const flight::OutcomeValidity& v = f.validity;
    r.values = {rad_to_deg(m.peak_alpha), m.time_in_resonance_s, m.lock_in ? 1.0 : 0.0,
                m.alpha_divergence ? 1.0 : 0.0, m.final_spin_hz, m.max_fin_normal_force_N, f.final_time_s,
                swallowed, m.recovered ? 1.0 : 0.0, m.lock_in_margin,
                m.lock_in_decided.time_s, status_value(v.lock_in),
                m.alpha_divergence_decided.time_s, status_value(v.alpha_divergence),
                m.recovered_decided.time_s, status_value(v.recovered),
                m.peak_alpha_time_s, status_value(v.peak_alpha),
                m.lock_in_margin_time_s, status_value(v.lock_in_margin),
                m.max_fin_normal_force_time_s, status_value(v.max_fin_normal_force)};
    for (double& x : r.values)
      if (!std::isfinite(x)) x = kNoValue;
    r.status = f.status;
    r.message = f.message;
    return r;
  }
};

}  // namespace

std::unique_ptr<Evaluator> make_trajectory_evaluator() { return std::make_unique<TrajectoryEvaluator>(); }

}  // namespace spinfin::studies
