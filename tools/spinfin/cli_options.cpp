#include "tools/spinfin/cli_options.hpp"

#include <cmath>

namespace spinfin::cli {

CLI::Option* add_number(CLI::App* cmd, const NumberOption& o, double& value) {
  CLI::Option* opt = cmd->add_option(o.name, value, o.help);
  if (o.required) opt->required();
  return opt->check(number_in(o.allowed));
}

CLI::Option* add_choice(CLI::App* cmd, const ChoiceOption& o, std::string& value) {
  return cmd->add_option(o.name, value, o.help)->check(CLI::IsMember(o.choices));
}

void add_worker_threads(CLI::App* cmd, int& threads) {
  cmd->add_option("--threads", threads, "worker threads (default 0: all cores); results do not depend on it")
      ->check(number_in(0, 1024, false, false, "a thread count, 0 for all cores"));
}

void add_quiet(CLI::App* cmd, bool& quiet) { cmd->add_flag("--quiet", quiet, "no progress on stderr"); }

void add_sphere_cone(CLI::App* cmd, SphereConeArgs& a) {
  add_number(cmd, option::kMach, a.mach);
  add_number(cmd, option::kBodyHalfAngle, a.half_angle_deg);
  add_number(cmd, option::kBluntness, a.bluntness);
  add_number(cmd, option::kBodyAlpha, a.alpha_deg);
  add_number(cmd, option::kBodyGamma, a.gamma);
}

CLI::Option* as_file(CLI::Option* o, bool must_exist) {
  if (must_exist) {
    CLI::Validator exists = CLI::ExistingFile;
    o->check(exists.description(""));  // "FILE", not "TEXT:FILE"
  }
  return o->type_name("FILE");
}

CLI::Option* as_dir(CLI::Option* o, bool must_exist) {
  if (must_exist) {
    CLI::Validator exists = CLI::ExistingDirectory;
    o->check(exists.description(""));
  }
  return o->type_name("DIR");
}

void add_fin_model(CLI::App* cmd, FinModelArgs& a) {
  as_file(cmd->add_option("--vehicle", a.vehicle, "vehicle description (JSON, configs/vehicles/README.md)"))->required();
  add_choice(cmd, option::kWindward, a.windward);
  add_choice(cmd, option::kFinModelEntropy, a.entropy);
  cmd->add_option("--reynolds-per-m", a.reynolds_per_m,
                  "free-stream unit Reynolds number, 1/m, for the auto entropy model (vehicle lengths in metres; "
                  "default: Re 1e6 on the base diameter)")
      ->check(number_in(0.0, HUGE_VAL, true, true, "unit Reynolds number"));
}

}  // namespace spinfin::cli
