// `spinfin fins`: fin-set coefficients of a vehicle at one Mach, incidence, cant (and roll).
// `spinfin table`: the vehicle's aerodynamic table over Mach x alpha x roll x cant, to a file.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "engine/core/atomic_file.hpp"
#include "engine/core/units.hpp"
#include "engine/fins/aero_table.hpp"
#include "engine/fins/fits.hpp"
#include "engine/vehicle/vehicle.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/scenario/vehicle_json.hpp"
#include "studies/spec/limits.hpp"
#include "tools/spinfin/cli_options.hpp"
#include "tools/spinfin/fin_table_csv.hpp"

namespace spinfin::cli {
namespace {

vehicle::FinModelOptions model_options(const FinModelArgs& m) {
  vehicle::FinModelOptions o;
  if (!m.windward.empty()) o.windward = fins::windward_model_from_name(m.windward);
  o.entropy = *body::entropy_model_from_name(m.entropy);
  o.reynolds_per_metre = m.reynolds_per_m;
  return o;
}

fins::TableInputs inputs_from(const FinModelArgs& m) {
  return vehicle::fin_table_inputs(studies::load_vehicle(m.vehicle), model_options(m));
}


// "2,3,4", "0:24:1" (start:stop:step, stop included) or a mix "0:10:2,15,20".
std::vector<double> parse_values(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::stringstream items(text);
  std::string item;
  auto number = [&](const std::string& s) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || !std::isfinite(x))
      throw std::invalid_argument(option + ": '" + s + "' is not a number (syntax: 2,3,4 or start:stop:step)");
    return x;
  };
  while (std::getline(items, item, ',')) {
    const auto c1 = item.find(':');
    if (c1 == std::string::npos) {
      out.push_back(number(item));
      continue;
    }
    const auto c2 = item.find(':', c1 + 1);
    if (c2 == std::string::npos) throw std::invalid_argument(option + ": range '" + item + "' needs start:stop:step");
    const double a = number(item.substr(0, c1)), b = number(item.substr(c1 + 1, c2 - c1 - 1)), h = number(item.substr(c2 + 1));
    if (!(h > 0.0) || b < a) throw std::invalid_argument(option + ": range '" + item + "' needs step > 0 and stop >= start");
    // Counted before any value is made (a tiny step must not allocate gigabytes).
    const auto n = studies::points_in_range(a, b, h);
    const double count = n ? static_cast<double>(*n) + static_cast<double>(out.size()) : HUGE_VAL;
    if (auto why = studies::beyond_limit(count, studies::kMaxListValues, sizeof(double), "values"); !why.empty())
      throw std::invalid_argument(option + ": range '" + item + "' gives " + why);
    for (std::uint64_t k = 0; k < *n; ++k) out.push_back(a + static_cast<double>(k) * h);
  }
  if (out.empty()) throw std::invalid_argument(option + ": no values given");
  for (std::size_t i = 1; i < out.size(); ++i)
    if (!(out[i] > out[i - 1])) throw std::invalid_argument(option + ": values must be strictly increasing");
  return out;
}

struct FinsArgs {
  FinModelArgs model;
  double mach = 0.0, alpha_deg = 0.0, cant_deg = 0.0, roll_deg = 0.0;
};

// Each fin's geometry as the model uses it (planform-derived values included) and, at --roll,
// its local Mach and the 3-D/2-D normal-force ratio there (1 for an area-only fin or the 2-D models).
nlohmann::ordered_json fin_geometry(const fins::TableInputs& in, const fins::RollFlow& flow, double roll) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const fins::Fin& f : in.fins.fins) {
    nlohmann::ordered_json j;
    j["roll_deg"] = rad_to_deg(f.roll_position);
    j["area_fraction"] = f.area_fraction;
    j["roll_arm_calibers"] = f.roll_arm;
    j["axial_arm_calibers"] = f.axial_arm;
    j["station_calibers"] = f.station;
    const double local_mach = flow(fins::wrap_angle(roll + f.roll_position)).mach;
    double ratio = 1.0;
    if (f.planform) {
      const fins::Planform& p = f.planform->planform();
      j["planform"] = {{"root_chord_calibers", p.root_chord}, {"tip_chord_calibers", p.tip_chord},
                       {"span_calibers", p.span}, {"leading_edge_sweep_deg", rad_to_deg(p.sweep)},
                       {"root_radius_calibers", f.planform->root_radius()},
                       {"linear_theory_minimum_mach", f.planform->minimum_mach()}};
      if (in.options.windward == fins::WindwardModel::shock_expansion)
        ratio = f.planform->three_d(local_mach).integrals.normal / p.area();
    } else {
      j["planform"] = nullptr;
    }
    j["local_mach"] = number_or_null(local_mach);
    j["normal_force_ratio_3d"] = ratio;
    list.push_back(j);
  }
  return list;
}

}  // namespace

void register_fins(CLI::App& app) {
  auto o = std::make_shared<FinsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fins",
      "fin-set roll, pitch and yaw coefficients, damping and each fin's load at one Mach, incidence and cant (JSON; "
      "every field in docs/fins.md, \"What spinfin fins prints\")");
  add_fin_model(cmd, o->model);
  add_number(cmd, option::kFinMach, o->mach);
  add_number(cmd, option::kFinAlpha, o->alpha_deg);
  add_number(cmd, option::kFinCant, o->cant_deg);
  cmd->add_option("--roll", o->roll_deg, "vehicle roll orientation phi, deg (default 0)")->check(number_in(-360.0, 360.0, false, false, "roll in degrees"));
  cmd->callback([o] {
    const fins::TableInputs in = inputs_from(o->model);
    const double alpha = deg_to_rad(o->alpha_deg), cant = deg_to_rad(o->cant_deg), roll = deg_to_rad(o->roll_deg);
    const fins::RollFlow flow = in.flow.at(o->mach, alpha);
    constexpr int kSamples = fins::kRollSamples;
    const fins::RollSweep sweep = fins::roll_sweep(in.fins, flow, o->mach, cant, kSamples, in.options);
    Status worst = sweep.status;
    const fins::PairRoll& r = sweep.roll;
    const double clp = sweep.roll_damping, cmq = sweep.pitch_damping;
    const double cl_delta = fins::cant_coefficient(in.fins, flow, o->mach, cant, kSamples, in.options);
    std::size_t which = 0;
    for (std::size_t i = 0; i < in.fins.fins.size(); ++i)
      if (in.fins.fins[i].movable) {
        which = i;
        break;
      }
    nlohmann::ordered_json j;
    j["cl_cant"] = r.cl_cant;
    j["cl_phi1"] = r.cl_phi1;
    j["cl_phi2"] = r.cl_phi2;
    j["cl_fit_rms_residual"] = r.rms_residual;
    j["cl_delta_per_rad"] = number_or_null(cl_delta);
    j["cl_phi4"] = r.cl_phi4;
    j["cl_phi4_cos"] = r.cl_phi4_cos;
    j["clp_per_rad"] = number_or_null(clp);
    j["cmq_per_rad"] = number_or_null(cmq);
    j["cy_p_per_rad"] = number_or_null(sweep.magnus_side_force);
    j["cn_p_per_rad"] = number_or_null(sweep.magnus_yaw_moment);
    j["cn_normal_p_per_rad"] = number_or_null(sweep.roll_rate_normal_force);
    j["cm_p_per_rad"] = number_or_null(sweep.roll_rate_pitch_moment);
    if (!in.fins.fins.empty()) {
      const fins::Fin& f = in.fins.fins[which];
      const fins::FourierFit ff = fins::fit_one_fin(f, fins::effective_cant(f, cant), flow, o->mach, kSamples, in.options);
      j["fin_fourier"] = {{"fin", which}, {"A0", ff.a0}, {"A1", ff.a1}, {"A2", ff.a2}, {"B1", ff.b1}, {"B2", ff.b2}, {"rms_residual", ff.rms_residual}};
    } else {
      j["fin_fourier"] = nullptr;
    }
    const fins::FinSetLoads at = fins::fin_set_loads(in.fins, flow, o->mach, roll, cant, in.options);
    worst = worse_status(worst, at.status);
    j["cl_total"] = at.roll_moment;
    j["cn_yaw"] = at.yaw_moment;
    j["cm_pitch"] = at.pitch_moment;
    j["clp_at_roll_per_rad"] = number_or_null(at.roll_damping);
    j["cmq_at_roll_per_rad"] = number_or_null(at.pitch_damping);
    j["cy_p_at_roll_per_rad"] = number_or_null(at.magnus_side_force);
    j["cn_p_at_roll_per_rad"] = number_or_null(at.magnus_yaw_moment);
    j["cn_normal_p_at_roll_per_rad"] = number_or_null(at.roll_rate_normal_force);
    j["cm_p_at_roll_per_rad"] = number_or_null(at.roll_rate_pitch_moment);
    j["forces"] = {{"normal", at.normal_force}, {"side", at.side_force}, {"axial", at.axial_force},
                   {"peak_fin_normal", at.peak_fin_normal_force}};
    const body::LocalFlow f90 = flow(0.5 * kPi);
    j["crossflow_angle_at_90_deg"] = number_or_null(rad_to_deg(f90.crossflow_angle));
    j["windward"] = fins::windward_model_name(in.options.windward);
    j["fins"] = fin_geometry(in, flow, roll);
    j["entropy_swallowed_fraction"] = number_or_null(
        vehicle::entropy_swallowed_fraction(studies::load_vehicle(o->model.vehicle), model_options(o->model), o->mach));
    j["status"] = status_name(worst);
    print_json(j);
  });
}

namespace {
struct TableArgs {
  FinModelArgs model;
  std::string out;
  std::string csv;
  std::string mach = "2,3,4,5,6,8,10,12";
  std::string alpha = "0:24:1";
  std::string cant = "-8:8:2";
  double roll_step_deg = 360.0 / fins::TableGrid{}.roll_count;  // the engine's 5 deg
  int threads = 0;
  bool force = false;
};
}  // namespace

void register_table(CLI::App& app) {
  auto o = std::make_shared<TableArgs>();
  CLI::App* cmd = app.add_subcommand(
      "table",
      "build (or reuse) a vehicle's fin aerodynamic table into --out FILE and print its JSON summary (docs/fins.md, "
      "\"Aerodynamic table\")");
  cmd->footer(
      "A file whose hash matches the vehicle, grid, model options and code version is reused, not rebuilt; any other\n"
      "existing file is refused unless --force. The file is replaced whole (temporary file + rename).\n"
      "Value lists: comma-separated values and/or ranges start:stop:step (stop included), e.g.\n"
      "  --mach 2,3,4:10:2   --alpha 0:24:1   --cant -8:8:2 (degrees for alpha and cant).");
  add_fin_model(cmd, o->model);
  as_file(cmd->add_option("--out", o->out, "table file to write or reuse (an existing file that is not a spinfin table is refused)"))->required();
  cmd->add_flag("--force", o->force, "overwrite --out even when it is not a spinfin table (and --csv when it is not a fin-table CSV)");
  as_file(cmd->add_option("--csv", o->csv, "also write every node as CSV (mach, alpha_deg, cant_deg, roll_deg, coefficients, status); "
                                   "an existing file that is not such a CSV is refused unless --force"));
  cmd->add_option("--mach", o->mach, "Mach values (default 2,3,4,5,6,8,10,12)");
  cmd->add_option("--alpha", o->alpha, "total incidence values, deg (default 0:24:1)");
  cmd->add_option("--cant", o->cant, "control cant values of the movable fins, deg (default -8:8:2)");
  cmd->add_option("--roll-step", o->roll_step_deg, "roll spacing, deg, dividing 360 (default " + number_text(o->roll_step_deg) + ")")->check(number_in(0.0, 90.0, true, false, "roll spacing in degrees"));
  cmd->add_option("--threads", o->threads, "worker threads (default: all cores)")->check(CLI::Range(0, 1024));
  cmd->callback([o] {
    fins::TableGrid g;
    g.mach = parse_values(o->mach, "--mach");
    // Each value within the range `fins` allows for the same option.
    for (double m : g.mach)
      if (!option::kFinMach.allowed.contains(m))
        throw std::invalid_argument("--mach: value " + std::to_string(m) + " is not > 1 (" + option::kFinMach.allowed.why + ")");
    for (double a : parse_values(o->alpha, "--alpha")) {
      if (!option::kFinAlpha.allowed.contains(a))
        throw std::invalid_argument("--alpha: value " + std::to_string(a) + " deg is outside " + option::kFinAlpha.allowed.text());
      g.alpha.push_back(deg_to_rad(a));
    }
    for (double c : parse_values(o->cant, "--cant")) {
      if (!option::kFinCant.allowed.contains(c))
        throw std::invalid_argument("--cant: value " + std::to_string(c) + " deg is outside " + option::kFinCant.allowed.text());
      g.cant.push_back(deg_to_rad(c));
    }
    const double n = 360.0 / o->roll_step_deg;
    if (std::abs(n - std::round(n)) > 1e-9 || std::round(n) < 4)
      throw std::invalid_argument("--roll-step: " + std::to_string(o->roll_step_deg) + " deg does not divide 360 into >= 4 steps");
    const double nodes = static_cast<double>(g.mach.size() * g.alpha.size() * g.cant.size()) * std::round(n);
    if (auto why = studies::beyond_limit(nodes, HUGE_VAL, fins::AeroTable::kComponents * sizeof(double), "table nodes");
        !why.empty())
      throw std::invalid_argument("--mach, --alpha, --cant and --roll-step: " + why);
    g.roll_count = static_cast<int>(std::round(n));  // at most 1 GiB / 64 B of nodes: fits an int
    const fins::TableInputs in = inputs_from(o->model);
    // Both outputs are checked (writable, not in use) before the build, which can take minutes.
    const studies::OutputLock lock = studies::OutputLock::file(o->out);  // one writer per table file
    if (std::filesystem::exists(o->out) && !o->force && !fins::AeroTable::is_table_file(o->out))
      throw std::invalid_argument("--out " + o->out + " exists and is not a spinfin table; choose another file, "
                                  "or pass --force to overwrite it");
    std::optional<studies::OutputLock> csv_lock;
    if (!o->csv.empty()) {
      if (std::filesystem::weakly_canonical(o->csv) == std::filesystem::weakly_canonical(o->out))
        throw std::invalid_argument("--csv " + o->csv + ": the same file as --out");
      csv_lock.emplace(studies::OutputLock::file(o->csv, "--csv"));
      if (std::filesystem::exists(o->csv) && !o->force && !is_fin_table_csv(o->csv))
        throw std::invalid_argument("--csv " + o->csv + " exists and is not a spinfin fin-table CSV; choose another "
                                    "file, or pass --force to overwrite it");
    }
    const auto t0 = std::chrono::steady_clock::now();
    bool reused = false;
    std::string damage;
    const fins::AeroTable t = fins::AeroTable::load_or_build(o->out, in, g, o->threads, &reused, &damage);
    if (!damage.empty()) std::fprintf(stderr, "spinfin: note: %s was not used and is rebuilt: %s\n", o->out.c_str(), damage.c_str());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::map<std::string, std::size_t> counts;
    for (int im = 0; im < static_cast<int>(g.mach.size()); ++im)
      for (int ia = 0; ia < static_cast<int>(g.alpha.size()); ++ia)
        for (int ic = 0; ic < static_cast<int>(g.cant.size()); ++ic)
          for (int ir = 0; ir < g.roll_count; ++ir) ++counts[std::string(status_name(t.node(im, ia, ic, ir).status))];
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(t.hash()));
    nlohmann::ordered_json j;
    j["out"] = o->out;
    j["reused"] = reused;
    j["hash"] = hash;
    j["nodes"] = t.node_count();
    j["mach_count"] = g.mach.size();
    j["alpha_count"] = g.alpha.size();
    j["cant_count"] = g.cant.size();
    j["roll_count"] = g.roll_count;
    j["seconds"] = seconds;
    j["status_counts"] = counts;
    if (!o->csv.empty()) {
      write_file_atomically(o->csv, fin_table_csv(t));
      j["csv"] = o->csv;
    }
    print_json(j);
  });
}

}  // namespace spinfin::cli
