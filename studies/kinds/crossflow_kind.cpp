// Evaluation kind `crossflow`: body::crossflow() of a sphere-cone at one station (the same
// computation as `spinfin crossflow`). The exact cone slice at (Mach, gamma) is the expensive
// part (97 Taylor-Maccoll solutions, 10-40 ms); it is built once per distinct (Mach, gamma) in
// the study's SharedCache and shared read-only by every sample at that Mach.
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/body/crossflow.hpp"
#include "engine/core/number_text.hpp"
#include "engine/core/units.hpp"
#include "engine/gas/cone_table.hpp"
#include "engine/gas/taylor_maccoll.hpp"
#include "studies/kinds/kinds.hpp"

namespace spinfin::studies {

namespace {

class CrossflowEvaluator final : public Evaluator {
 public:
  std::string kind() const override { return "crossflow"; }
  std::vector<InputSpec> inputs() const override {
    return {{"mach", "free-stream Mach number (> 1)", true, {}, true, NumberRange{gas::kMinMach, gas::kMaxMach, false, false, "supersonic free stream, within the perfect-gas solvers' range"}},
            {"half_angle_deg", "cone half-angle, deg (attached cone shock)", true, {}, true, NumberRange{0.0, 90.0, true, true, "cone half-angle in degrees"}},
            {"bluntness", "nose radius over base radius Rn/Rb, in [0, 1)", true, {}, true, NumberRange{0.0, 1.0, false, true, "Rn / Rb"}},
            {"alpha_deg", "total incidence, deg, in [0, 90)", true, {}, true, NumberRange{0.0, 90.0, false, true, "total incidence in degrees"}},
            {"entropy", "surface entropy model: \"sharp\", \"blunt\" or \"auto\"", false, std::string(body::entropy_model_name(body::kDefaultEntropyModel)), false, std::nullopt},
            {"step_deg", "roll step, deg, dividing 180", false, body::kDefaultRollStepDeg, true, NumberRange{body::kMinRollStepDeg, 180.0, false, false, "roll step in degrees (at least 0.01: 18000 roll nodes)"}},
            {"decay_start_deg", "roll angle from which w decays to 0 at 180 deg", false, body::kDefaultDecayStartDeg, true, NumberRange{0.0, 180.0, false, false, "roll angle in degrees"}},
            {"station_x_over_rn", "station: distance from the virtual apex over Rn (default: the base)", false, nullptr, true, NumberRange{0.0, kInfinity, true, true, "distance from the virtual apex over Rn"}},
            {"gamma", "ratio of specific heats", false, gas::kAirGamma, true, NumberRange{gas::kMinGamma, gas::kMaxGamma, false, false, "ratio of specific heats, within the perfect-gas solvers' range"}},
            {"reynolds_per_m", "free-stream unit Reynolds number, 1/m, for the auto entropy model (default: Re 1e6 on the base diameter)", false, nullptr, true, NumberRange{0.0, kInfinity, true, true, "unit Reynolds number"}},
            {"base_radius_m", "base radius, m (with reynolds_per_m)", false, body::SphereCone{}.base_radius, true, NumberRange{0.0, kInfinity, true, true, "base radius in metres"}}};
  }
  std::vector<OutputColumn> outputs() const override {
    return {{"max_crossflow_angle_deg", "max |delta_f| over the roll angles, deg"},
            {"roll_of_max_deg", "roll angle phi of that maximum (0 = windward), deg"},
            {"crossflow_angle_at_90_deg", "delta_f at phi = 90 deg, deg"},
            {"windward_pressure_ratio", "p / p_inf at phi = 0 (cosine fit)"},
            {"leeward_pressure_ratio", "p / p_inf at phi = 180 deg (cosine fit)"},
            {"windward_surface_mach", "surface Mach number at phi = 0"},
            {"leeward_surface_mach", "surface Mach number at phi = 180 deg"},
            {"entropy_swallowed_fraction", "fraction of the nose's entropy layer swallowed by the boundary layer at the station: 1 sharp, 0 blunt, the mass balance's for auto"}};
  }

  Row evaluate(const nlohmann::json& sample, SampleContext& ctx) const override {
    const double mach = number_input(sample, "mach");
    const double half_angle_deg = number_input(sample, "half_angle_deg");
    const double bluntness = number_input(sample, "bluntness");
    const double alpha_deg = number_input(sample, "alpha_deg");
    const double gamma = number_input(sample, "gamma", gas::kAirGamma);
    if (!(mach > 1.0)) throw std::invalid_argument("mach " + short_number(mach) + " is not > 1");
    if (!(bluntness >= 0.0 && bluntness < 1.0)) throw std::invalid_argument("bluntness " + short_number(bluntness) + " is outside [0, 1)");
    const gas::PerfectGas g{gamma};
    gas::require_valid(g);

    Row r;
    r.values.assign(outputs().size(), kNoValue);
    const double max_deg = rad_to_deg(gas::max_cone_half_angle(mach, g));
    if (!(half_angle_deg > 0.0 && half_angle_deg < max_deg)) {
      r.status = Status::detached;
      r.message = "half-angle " + short_number(half_angle_deg) + " deg outside (0, " + short_number(max_deg) +
                  ") deg: no attached cone shock at Mach " + short_number(mach);
      return r;
    }

    body::CrossflowOptions opt;  // the engine's defaults where the sample says nothing
    if (auto it = sample.find("entropy"); it != sample.end() && !it->is_null()) {
      if (!it->is_string()) throw std::invalid_argument("input 'entropy' must be \"sharp\", \"blunt\" or \"auto\"");
      const std::string entropy = it->get<std::string>();
      const auto model = body::entropy_model_from_name(entropy);
      if (!model) throw std::invalid_argument("input 'entropy': '" + entropy + "' is not sharp, blunt or auto");
      opt.entropy = *model;
    }
    const double step_deg = number_input(sample, "step_deg", body::kDefaultRollStepDeg);
    const double intervals = 180.0 / step_deg;
    if (!(step_deg > 0.0) || std::abs(intervals - std::round(intervals)) > 1e-9 * intervals)
      throw std::invalid_argument("step_deg " + short_number(step_deg) + " does not divide 180 deg");
    opt.step = deg_to_rad(step_deg);
    opt.decay_start = deg_to_rad(number_input(sample, "decay_start_deg", body::kDefaultDecayStartDeg));

    body::FreeStream fs{mach, g, std::nullopt};
    if (auto it = sample.find("reynolds_per_m"); it != sample.end() && !it->is_null())
      fs.reynolds_per_metre = number_input(sample, "reynolds_per_m");
    const body::SphereCone geometry = body::make_sphere_cone(deg_to_rad(half_angle_deg), bluntness,
                                                             number_input(sample, "base_radius_m", body::SphereCone{}.base_radius));
    // One slice per (Mach, gamma): every sample at this Mach shares it.
    const auto slice = ctx.cache.get_or_build<gas::ConeSlice>(
        cache_key("cone_slice", nlohmann::json::array({mach, gamma})), [&] { return gas::ConeSlice(mach, g); });
    const body::SurfaceFlow flow(geometry, fs, slice);

    if (auto it = sample.find("station_x_over_rn"); it != sample.end() && !it->is_null()) {
      const double x = number_input(sample, "station_x_over_rn");
      if (!(geometry.nose_radius() > 0.0)) throw std::invalid_argument("station_x_over_rn needs a blunt nose (bluntness > 0)");
      opt.station = geometry.station_from_x_over_rn(x);
    }
    const body::CrossflowDistribution d = body::crossflow(flow, deg_to_rad(alpha_deg), opt);
    const body::CrossflowNode& windward = d.nodes.front();
    const body::CrossflowNode& leeward = d.nodes.back();
    r.values = {rad_to_deg(d.max_crossflow_angle),
                std::round(rad_to_deg(d.max_crossflow_roll) * 1e9) / 1e9,  // a multiple of the step
                rad_to_deg(d.at(0.5 * kPi).crossflow_angle),
                windward.pressure_ratio,
                leeward.pressure_ratio,
                windward.mach,
                leeward.mach,
                d.entropy_swallowed_fraction};
    r.status = d.status;
    if (d.status != Status::ok)
      r.message = std::to_string(d.affected_rolls.size()) + " of " + std::to_string(d.nodes.size()) +
                  " roll nodes not ok, first at phi = " + short_number(rad_to_deg(d.affected_rolls.front())) + " deg";
    for (double& v : r.values)
      if (!std::isfinite(v)) v = kNoValue;
    return r;
  }
};

}  // namespace

std::unique_ptr<Evaluator> make_crossflow_evaluator() { return std::make_unique<CrossflowEvaluator>(); }

}  // namespace spinfin::studies
