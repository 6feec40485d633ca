// `spinfin shock`, `spinfin expansion`, `spinfin cone`: single gas-dynamic solutions as JSON.
#include <cmath>
#include <memory>

#include "engine/core/units.hpp"
#include "engine/gas/oblique_shock.hpp"
#include "engine/gas/prandtl_meyer.hpp"
#include "engine/gas/taylor_maccoll.hpp"
#include "tools/spinfin/cli_options.hpp"

namespace spinfin::cli {
namespace {

struct GasOptions {
  double mach = 0.0;
  double angle_deg = 0.0;
  double gamma = gas::kAirGamma;
};

}  // namespace

void register_shock(CLI::App& app) {
  auto o = std::make_shared<GasOptions>();
  CLI::App* cmd = app.add_subcommand("shock", "weak attached oblique shock on a wedge (JSON)");
  add_number(cmd, option::kMach, o->mach);
  add_number(cmd, option::kGasGamma, o->gamma);
  cmd->add_option("--deflection", o->angle_deg, "flow deflection (wedge half-angle), deg, in [0, 90)")
      ->required()
      ->check(number_in(0.0, 90.0, false, true, "wedge deflection in degrees"));
  cmd->callback([o] {
    const gas::PerfectGas g{o->gamma};
    const gas::ObliqueShock s = gas::oblique_shock(o->mach, deg_to_rad(o->angle_deg), g);
    nlohmann::ordered_json j;
    const bool attached = s.status != Status::detached;
    // Detached: the flow behind a detached shock is not an oblique-shock state; report nulls.
    auto value = [&](double x) { return attached ? number_or_null(x) : nlohmann::ordered_json(); };
    j["shock_angle_deg"] = value(rad_to_deg(s.shock_angle));
    j["pressure_ratio"] = value(s.jump.pressure_ratio);
    j["density_ratio"] = value(s.jump.density_ratio);
    j["temperature_ratio"] = value(s.jump.temperature_ratio);
    j["downstream_mach"] = value(s.jump.downstream_mach);
    j["stagnation_pressure_ratio"] = value(s.jump.stagnation_pressure_ratio);
    j["max_deflection_deg"] = rad_to_deg(s.max_deflection);
    j["status"] = status_name(s.status);
    print_json(j);
  });
}

void register_expansion(CLI::App& app) {
  auto o = std::make_shared<GasOptions>();
  CLI::App* cmd = app.add_subcommand("expansion", "Prandtl-Meyer expansion through a turn (JSON)");
  cmd->add_option("--mach", o->mach, "upstream Mach number (>= 1)")
      ->required()
      ->check(number_in(1.0, gas::kMaxMach, false, false, "Prandtl-Meyer flow is supersonic, within the perfect-gas solvers' range"));
  add_number(cmd, option::kGasGamma, o->gamma);
  cmd->add_option("--turn", o->angle_deg, "expansion turn angle, deg, >= 0")
      ->required()
      ->check(number_in(0.0, 180.0, false, false, "turn angle in degrees"));
  cmd->callback([o] {
    const gas::Expansion e = gas::expansion(o->mach, deg_to_rad(o->angle_deg), gas::PerfectGas{o->gamma});
    print_json({{"downstream_mach", number_or_null(e.downstream_mach)},
                {"pressure_ratio", e.pressure_ratio},
                {"status", status_name(e.status)}});
  });
}

void register_cone(CLI::App& app) {
  auto o = std::make_shared<GasOptions>();
  CLI::App* cmd = app.add_subcommand("cone", "Taylor-Maccoll flow over a sharp cone at zero incidence (JSON)");
  add_number(cmd, option::kMach, o->mach);
  add_number(cmd, option::kGasGamma, o->gamma);
  add_number(cmd, option::kConeHalfAngle, o->angle_deg);
  cmd->callback([o] {
    const gas::PerfectGas g{o->gamma};
    const gas::ConeFlow c = gas::taylor_maccoll(o->mach, deg_to_rad(o->angle_deg), g);
    const bool attached = c.status != Status::detached;
    auto value = [&](double x) { return attached ? number_or_null(x) : nlohmann::ordered_json(); };
    nlohmann::ordered_json j;
    j["shock_angle_deg"] = value(rad_to_deg(c.shock_angle));
    j["surface_mach"] = value(c.surface_mach);
    j["surface_pressure_ratio"] = value(c.surface_pressure_ratio);
    j["surface_density_ratio"] = value(c.surface_density_ratio);
    j["surface_cp"] = value(c.surface_cp);
    j["max_half_angle_deg"] = rad_to_deg(gas::max_cone_half_angle(o->mach, g));
    j["status"] = status_name(c.status);
    print_json(j);
  });
}

}  // namespace spinfin::cli
