// Evaluation kind `fins`: fin-set coefficients of a flat vehicle document at one Mach, incidence,
// control cant and roll (the same computation as `spinfin fins`). The vehicle is parsed by
// studies/vehicle_json (so a study's fin_count / fin_layout parameters, which regenerate
// vehicle.fins, are seen here as ordinary fins). Shared, built once: the tangent-cone table
// (process-wide, gas::shared_cone_table, for the body slices and the fins) and, through the
// study's SharedCache, the body surface-flow model of each distinct vehicle (keyed by its
// canonical JSON and entropy model).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/core/number_text.hpp"
#include "engine/core/status.hpp"
#include "engine/core/units.hpp"
#include "engine/fins/fin_set.hpp"
#include "engine/fins/fits.hpp"
#include "studies/kinds/kinds.hpp"
#include "studies/spec/spec_error.hpp"
#include "studies/scenario/vehicle_json.hpp"

namespace spinfin::studies {

namespace {

using fins::kRollSamples;  // as `spinfin fins`

body::EntropyModel entropy_of(const nlohmann::json& sample) {
  auto it = sample.find("entropy");
  if (it == sample.end() || it->is_null()) return body::kDefaultEntropyModel;
  const auto m = it->is_string() ? body::entropy_model_from_name(it->get<std::string>()) : std::nullopt;
  if (!m) throw std::invalid_argument("input 'entropy' must be \"sharp\", \"blunt\" or \"auto\"");
  return *m;
}

class FinsEvaluator final : public Evaluator {
 public:
  std::string kind() const override { return "fins"; }
  std::vector<InputSpec> inputs() const override {
    return {{"mach", "free-stream Mach number (> 1)", true, {}, true, NumberRange{gas::kMinMach, gas::kMaxMach, false, false, "supersonic free stream, within the perfect-gas solvers' range"}},
            {"alpha_deg", "total incidence, deg, in [0, 60]", true, {}, true, NumberRange{0.0, 60.0, false, false, "total incidence in degrees"}},
            {"cant_deg", "control cant of the movable fins, deg (default 0)", false, 0.0, true, NumberRange{-fins::kMaxCantDeg, fins::kMaxCantDeg, false, false, "control cant in degrees, the range the fin model covers"}},
            {"roll_deg", "vehicle roll orientation phi for cn_yaw / cm_pitch, deg (default 0)", false, 0.0, true, NumberRange{-360.0, 360.0, false, false, "roll in degrees"}},
            {"entropy", "body surface entropy model: \"sharp\", \"blunt\" or \"auto\"", false, std::string(body::entropy_model_name(body::kDefaultEntropyModel)), false, std::nullopt},
            {"reynolds_per_m", "free-stream unit Reynolds number, 1/m, for the auto entropy model (default: Re 1e6 on the base diameter)", false, nullptr, true, NumberRange{0.0, kInfinity, true, true, "unit Reynolds number"}},
            {"vehicle", "flat vehicle document (configs/vehicles/README.md)", true, {}, false, std::nullopt}};
  }
  bool strict_inputs() const override { return false; }
  void validate_base(const nlohmann::json& base) const override {
    check_input_ranges(base);
    for (const char* key : {"mach", "alpha_deg", "vehicle"})
      if (!base.contains(key)) throw SpecError("/base", std::string("kind 'fins' needs '") + key + "' in the base");
    for (auto it = base.begin(); it != base.end(); ++it) {
      bool known = false;
      for (const auto& in : inputs()) known = known || in.key == it.key();
      if (!known) {
        std::vector<std::string> names;
        for (const auto& in : inputs()) names.push_back(in.key);
        throw SpecError("/base/" + it.key(), unknown_key_reason(it.key(), names));
      }
    }
    try {
      (void)parse_vehicle(base.at("vehicle"), "vehicle");
    } catch (const std::invalid_argument& e) {
      throw SpecError("/base/vehicle", e.what());
    }
  }
  std::vector<OutputColumn> outputs() const override {
    return {{"cl_cant", "roll-mean rolling-moment coefficient (eq. 2: Cl_delta * delta), on q S d"},
            {"cl_delta_per_rad", "d cl_cant / d cant of the movable fins (all fins when none is movable), per rad"},
            {"cl_phi1", "induced roll, sin 2phi amplitude (eq. 2)"},
            {"cl_phi2", "induced roll, cos 2phi amplitude (eq. 2)"},
            {"induced_to_cant_ratio", "|cl_phi1| / |cl_cant|: > 1 means the induced roll can stop the spin (lock-in); empty without cant roll", false, true},
            {"cl_fit_rms_residual", "rms of Cl(phi) minus the three-term fit"},
            {"cn_yaw", "yawing moment at roll_deg (out of the incidence plane), on q S d"},
            {"cm_pitch", "pitching moment at roll_deg (positive raises alpha), on q S d"},
            {"max_fin_normal_coefficient", "max over fins and roll orientations of one fin's |C_N|, on q S"},
            {"clp_per_rad", "roll damping C_lp = dC_l/dp_hat, p_hat = p d / (2V), per rad, mean over the roll orientations"},
            {"cl_phi4", "sin 4phi amplitude of the rolling moment (kept by four fins at zero cant)"},
            {"entropy_swallowed_fraction", "share of the nose's entropy layer swallowed by the boundary layer at the fin station (1 sharp, 0 blunt)"},
            {"cmq_per_rad", "the fins' pitch damping C_mq = dC_m/dq_hat, q_hat = q d / (2V), per rad, about the moment reference, mean over the roll orientations (the flights add it to the body's)"},
            {"cy_p_per_rad", "the fins' Magnus side force dC_Y/dp_hat (axes of cn_yaw), per rad, mean over the roll orientations"},
            {"cn_p_per_rad", "the fins' Magnus yawing moment dC_n/dp_hat (axes of cn_yaw), per rad, about the moment reference, mean over the roll orientations"},
            {"cn_normal_p_per_rad", "the in-plane part of the fins' roll-rate load: normal force dC_N/dp_hat, per rad, mean over the roll orientations (zero for uncanted fins)"},
            {"cm_p_per_rad", "the in-plane part of the fins' roll-rate load: pitching moment dC_m/dp_hat (axes of cm_pitch), per rad, about the moment reference, mean over the roll orientations"}};
  }

  Row evaluate(const nlohmann::json& sample, SampleContext& ctx) const override {
    const double mach = number_input(sample, "mach");
    const double alpha_deg = number_input(sample, "alpha_deg");
    const double cant_deg = number_input(sample, "cant_deg", 0.0);
    const double roll_deg = number_input(sample, "roll_deg", 0.0);
    if (!(mach > 1.0)) throw std::invalid_argument("mach " + short_number(mach) + " is not > 1");
    if (!(alpha_deg >= 0.0 && alpha_deg <= 60.0)) throw std::invalid_argument("alpha_deg " + short_number(alpha_deg) + " is outside [0, 60]");
    if (!sample.contains("vehicle")) throw std::invalid_argument("input 'vehicle' is missing");
    const body::EntropyModel entropy = entropy_of(sample);
    const VehicleSpec vehicle = parse_vehicle(sample.at("vehicle"), "vehicle");
    vehicle::FinModelOptions model;
    model.entropy = entropy;
    if (auto it = sample.find("reynolds_per_m"); it != sample.end() && !it->is_null())
      model.reynolds_per_metre = number_input(sample, "reynolds_per_m");
    const auto in = ctx.cache.get_or_build<fins::TableInputs>(
        cache_key("fin_table_inputs", {vehicle.canonical, body::entropy_model_name(entropy),
                                       model.reynolds_per_metre ? *model.reynolds_per_metre : -1.0}),
        [&] { return vehicle::fin_table_inputs(vehicle, model); });

    const double alpha = deg_to_rad(alpha_deg), cant = deg_to_rad(cant_deg);
    const fins::RollFlow flow = in->flow.at(mach, alpha);
    const fins::RollSweep sweep = fins::roll_sweep(in->fins, flow, mach, cant, kRollSamples, in->options);
    Status worst = sweep.status;
    const fins::PairRoll& r = sweep.roll;
    const std::vector<double>& cl = sweep.roll_moment;
    // Cl_delta with respect to the movable fins' cant; a set without movable fins is treated as
    // all-movable, so the derivative is that of a common cant change about the fins' own cants.
    fins::FinSet deriv_set = in->fins;
    const bool any_movable = std::any_of(deriv_set.fins.begin(), deriv_set.fins.end(), [](const fins::Fin& f) { return f.movable; });
    if (!any_movable)
      for (fins::Fin& f : deriv_set.fins) f.movable = true;
    const double h = deg_to_rad(0.5);
    const double up = fins::roll_coefficients(deriv_set, flow, mach, cant + h, kRollSamples, in->options).cl_cant;
    const double down = fins::roll_coefficients(deriv_set, flow, mach, cant - h, kRollSamples, in->options).cl_cant;
    const double cl_delta_per_rad = (up - down) / (2.0 * h);
    const fins::FinSetLoads at = fins::fin_set_loads(in->fins, flow, mach, deg_to_rad(roll_deg), cant, in->options);
    worst = worse_status(worst, at.status);

    Row row;
    // No cant roll (zero cant, or equal and opposite cants): the ratio is undefined, not a
    // round-off quotient; "no cant roll" = the mean below 1e-9 of the largest |Cl(phi)|.
    double scale = 0.0;
    for (double c : cl) scale = std::max(scale, std::abs(c));
    const bool no_cant_roll = !(std::abs(r.cl_cant) > 1e-9 * scale);
    const double ratio = no_cant_roll ? kNoValue : std::abs(r.cl_phi1) / std::abs(r.cl_cant);
    row.values = {r.cl_cant, cl_delta_per_rad, r.cl_phi1, r.cl_phi2, ratio, r.rms_residual,
                  at.yaw_moment, at.pitch_moment, sweep.peak_fin_normal_force, sweep.roll_damping, r.cl_phi4,
                  vehicle::entropy_swallowed_fraction(vehicle, model, mach), sweep.pitch_damping,
                  sweep.magnus_side_force, sweep.magnus_yaw_moment, sweep.roll_rate_normal_force,
                  sweep.roll_rate_pitch_moment};
    for (double& v : row.values)
      if (!std::isfinite(v)) v = kNoValue;
    row.status = worst;
    if (worst != Status::ok) row.message = "worst fin panel status over the roll orientations";
    else if (no_cant_roll) row.message = "zero cant roll: induced_to_cant_ratio undefined";
    return row;
  }
};

}  // namespace

std::unique_ptr<Evaluator> make_fins_evaluator() { return std::make_unique<FinsEvaluator>(); }

}  // namespace spinfin::studies
