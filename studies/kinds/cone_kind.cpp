// Evaluation kind `cone`: Taylor-Maccoll sharp-cone flow at zero incidence (engine/gas/taylor_maccoll).
#include "studies/kinds/kinds.hpp"

#include "engine/core/units.hpp"
#include "engine/gas/perfect_gas.hpp"
#include "engine/gas/taylor_maccoll.hpp"

namespace spinfin::studies {

namespace {

class ConeEvaluator final : public Evaluator {
 public:
  std::string kind() const override { return "cone"; }
  std::vector<InputSpec> inputs() const override {
    return {{"mach", "free-stream Mach number (> 1)", true, {}, true, NumberRange{gas::kMinMach, gas::kMaxMach, false, false, "supersonic free stream, within the perfect-gas solvers' range"}},
            {"half_angle_deg", "cone half-angle, deg", true, {}, true, NumberRange{0.0, 90.0, true, true, "cone half-angle in degrees"}},
            {"gamma", "ratio of specific heats", false, gas::kAirGamma, true, NumberRange{gas::kMinGamma, gas::kMaxGamma, false, false, "ratio of specific heats, within the perfect-gas solvers' range"}}};
  }
  std::vector<OutputColumn> outputs() const override {
    return {{"shock_angle_deg", "conical shock angle from the axis, deg"},
            {"surface_pressure_ratio", "p_surface / p_inf"},
            {"surface_mach", "Mach number on the cone surface"},
            {"surface_density_ratio", "rho_surface / rho_inf"},
            {"surface_temperature_ratio", "T_surface / T_inf"},
            {"surface_cp", "surface pressure coefficient"}};
  }
  Row evaluate(const nlohmann::json& sample, SampleContext&) const override {
    const double mach = number_input(sample, "mach");
    const double half_angle = deg_to_rad(number_input(sample, "half_angle_deg"));
    const gas::PerfectGas g{number_input(sample, "gamma", gas::kAirGamma)};
    const gas::ConeFlow c = gas::taylor_maccoll(mach, half_angle, g);
    Row r;
    r.status = c.status;
    if (c.status == Status::detached) {  // no attached conical flow: no values, only the status
      r.values.assign(outputs().size(), kNoValue);
      r.message = "half-angle above the detachment limit at this Mach";
      return r;
    }
    r.values = {rad_to_deg(c.shock_angle), c.surface_pressure_ratio, c.surface_mach,
                c.surface_density_ratio, c.surface_temperature_ratio, c.surface_cp};
    return r;
  }
};

}  // namespace

std::unique_ptr<Evaluator> make_cone_evaluator() { return std::make_unique<ConeEvaluator>(); }

}  // namespace spinfin::studies
