// Evaluation kind `shock`: weak oblique shock on a wedge (engine/gas/oblique_shock).
#include "studies/kinds/kinds.hpp"

#include "engine/core/units.hpp"
#include "engine/gas/perfect_gas.hpp"
#include "engine/gas/oblique_shock.hpp"

namespace spinfin::studies {

namespace {

class ShockEvaluator final : public Evaluator {
 public:
  std::string kind() const override { return "shock"; }
  std::vector<InputSpec> inputs() const override {
    return {{"mach", "upstream Mach number (> 1)", true, {}, true, NumberRange{gas::kMinMach, gas::kMaxMach, false, false, "supersonic free stream, within the perfect-gas solvers' range"}},
            {"deflection_deg", "flow deflection (wedge half-angle), deg", true, {}, true, NumberRange{0.0, 90.0, false, true, "flow deflection in degrees"}},
            {"gamma", "ratio of specific heats", false, gas::kAirGamma, true, NumberRange{gas::kMinGamma, gas::kMaxGamma, false, false, "ratio of specific heats, within the perfect-gas solvers' range"}}};
  }
  std::vector<OutputColumn> outputs() const override {
    return {{"shock_angle_deg", "shock angle from the upstream flow, deg"},
            {"pressure_ratio", "p2 / p1"},
            {"density_ratio", "rho2 / rho1"},
            {"temperature_ratio", "T2 / T1"},
            {"downstream_mach", "Mach number behind the shock"},
            {"stagnation_pressure_ratio", "p02 / p01"},
            {"max_deflection_deg", "detachment deflection at this Mach, deg"}};
  }
  Row evaluate(const nlohmann::json& sample, SampleContext&) const override {
    const double mach = number_input(sample, "mach");
    const double deflection = deg_to_rad(number_input(sample, "deflection_deg"));
    const gas::ObliqueShock s =
        gas::oblique_shock(mach, deflection, gas::PerfectGas{number_input(sample, "gamma", gas::kAirGamma)});
    Row r;
    r.status = s.status;
    if (s.status == Status::detached) {
      r.values.assign(outputs().size(), kNoValue);
      r.values.back() = rad_to_deg(s.max_deflection);
      r.message = "deflection above the detachment limit at this Mach";
      return r;
    }
    r.values = {rad_to_deg(s.shock_angle),     s.jump.pressure_ratio,  s.jump.density_ratio,
                s.jump.temperature_ratio,      s.jump.downstream_mach, s.jump.stagnation_pressure_ratio,
                rad_to_deg(s.max_deflection)};
    return r;
  }
};

}  // namespace

std::unique_ptr<Evaluator> make_shock_evaluator() { return std::make_unique<ShockEvaluator>(); }

}  // namespace spinfin::studies
