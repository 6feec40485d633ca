// spinfin_integrators (issue 15 item 3): the integrator comparison of docs/performance.md,
// reproducible. For each scenario (default: every configs/scenarios/*.json) it flies a tight
// reference (Dormand-Prince 5(4) at abs = rel tolerance 1e-12, cross-checked by Bulirsch-Stoer at
// 1e-12), then every stepper x tolerance x maximum step of the grid below, and prints one
// Markdown row per flight: the work (accepted steps, right-hand sides: deterministic, independent
// of the machine's load) and the deviation of the summary's peak alpha, time in resonance and
// final spin from the reference. "ok" = all three within 0.1% of the reference (time in
// resonance: or within one output interval, the resolution of that metric, which counts sampled
// rows).
//
//   spinfin_integrators [--cache-dir DIR] [SCENARIO.json ...]
//
// Without scenarios it also flies the NESC check case (atmospheric case 2, the tumbling brick:
// deviation of the body rates from the check case's own rows).
//
// Table scenarios build their tables once (into DIR when given) and reuse them for every flight.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/units.hpp"
#include "engine/flight/composite_aero.hpp"
#include "engine/flight/fly.hpp"
#include "studies/scenario/flight_scenario.hpp"
#include "tests/support/nesc_check_case.hpp"

namespace {

using spinfin::flight::FlightResult;
using spinfin::flight::IntegratorMethod;
namespace fs = std::filesystem;

struct Setting {
  IntegratorMethod method;
  double tol;         // abs = rel
  double max_step_s;
};

FlightResult fly_with(spinfin::studies::FlightScenario s, const spinfin::flight::AeroModel& aero,
                      const spinfin::flight::Atmosphere& atmosphere, const Setting& setting) {
  auto& io = s.config.integrator;
  io.method = setting.method;
  io.abs_tol = io.rel_tol = setting.tol;
  io.max_step_s = setting.max_step_s;
  return spinfin::flight::fly(s.config, aero, atmosphere);
}

double relative(double x, double ref) {
  if (x == ref) return 0.0;
  return std::abs(x - ref) / std::max(std::abs(ref), 1e-300);
}

struct Deviation {
  double peak_alpha, resonance_s, resonance_rel, final_spin;
  bool ok;
};

Deviation deviation(const FlightResult& r, const FlightResult& ref, double row_interval_s) {
  Deviation d{};
  d.peak_alpha = relative(r.summary.peak_alpha, ref.summary.peak_alpha);
  d.resonance_s = std::abs(r.summary.time_in_resonance_s - ref.summary.time_in_resonance_s);
  d.resonance_rel = ref.summary.time_in_resonance_s > 0.0 ? d.resonance_s / ref.summary.time_in_resonance_s : 0.0;
  d.final_spin = relative(r.summary.final_spin_rad_s, ref.summary.final_spin_rad_s);
  const bool resonance_ok = d.resonance_rel <= 1e-3 || d.resonance_s <= row_interval_s * (1 + 1e-9);
  d.ok = d.peak_alpha <= 1e-3 && d.final_spin <= 1e-3 && resonance_ok && r.termination == ref.termination &&
         r.summary.lock_in == ref.summary.lock_in && r.summary.alpha_divergence == ref.summary.alpha_divergence;
  return d;
}

void compare(const std::string& path, const std::string& cache_dir) {
  const spinfin::studies::FlightScenario s = spinfin::studies::load_flight_scenario(path);
  const auto atmosphere = spinfin::studies::make_atmosphere(s.atmosphere);
  const auto aero = spinfin::studies::make_aero(s, cache_dir, 0);
  const std::string name = fs::path(path).stem().string();
  // The reference and every setting of the grid name their step cap: the scenario's own is only
  // how the shipped row is recognised.
  const FlightResult ref = fly_with(s, *aero, *atmosphere, {IntegratorMethod::dopri5, 1e-12, 0.01});
  const FlightResult check = fly_with(s, *aero, *atmosphere, {IntegratorMethod::bulirsch_stoer, 1e-12, 0.01});
  const double dt_row = s.config.integrator.output_interval_s;
  const Deviation spread = deviation(check, ref, dt_row);
  std::printf("| %s | reference dopri5 1e-12 | %.3g | %ld | %ld | peak alpha %.6f deg, time in resonance %.3f s, "
              "final spin %.6f Hz, %s | Bulirsch-Stoer 1e-12: %.1e / %.1e / %.1e |\n",
              name.c_str(), 0.01, ref.steps, ref.rhs_evaluations,
              spinfin::rad_to_deg(ref.summary.peak_alpha), ref.summary.time_in_resonance_s, ref.summary.final_spin_hz,
              spinfin::flight::termination_name(ref.termination), spread.peak_alpha, spread.resonance_rel,
              spread.final_spin);
  std::fflush(stdout);
  const spinfin::flight::IntegratorOptions& shipped_io = s.config.integrator;
  std::vector<Setting> grid;
  for (IntegratorMethod m : spinfin::flight::kIntegratorMethods)
    for (double tol : {1e-6, 1e-7, 1e-8, 1e-9, 1e-10})
      for (double h : {0.01, 0.05, 0.2}) grid.push_back({m, tol, h});
  for (const Setting& g : grid) {
    const FlightResult r = fly_with(s, *aero, *atmosphere, g);
    const Deviation d = deviation(r, ref, dt_row);
    const bool shipped = g.method == shipped_io.method && g.tol == shipped_io.rel_tol && g.max_step_s == shipped_io.max_step_s;
    std::printf("| %s | %s %.0e%s | %.3g | %ld | %ld | %.1e | %.4f s (%.1e) | %.1e | %s |\n", name.c_str(),
                spinfin::flight::integrator_method_name(g.method), g.tol, shipped ? " (shipped)" : "",
                g.max_step_s, r.steps, r.rhs_evaluations,
                d.peak_alpha, d.resonance_s, d.resonance_rel, d.final_spin, d.ok ? "ok" : "**no**");
    std::fflush(stdout);
  }
}

// The NESC tumbling brick (tests/support/nesc_check_case.hpp): the largest deviation of the body
// rates from the check case's rows, deg/s; "ok" within the test's 1e-5 deg/s.
void compare_nesc_brick() {
  const spinfin::flight::ConstantAtmosphere vacuum({0.0, 0.0, 300.0});
  const spinfin::flight::LinearAero no_aero(spinfin::flight::LinearAeroParameters{});
  auto deviation_deg_s = [&](const FlightResult& r) {
    double worst = 0.0;
    for (const spinfin::test::BrickRates& ref : spinfin::test::kNescBrickRates) {
      const auto& w = r.rows.at(static_cast<std::size_t>(ref.t / 5.0 + 0.5)).body_rates;
      for (auto [x, y] : {std::pair{w.x(), ref.p}, {w.y(), ref.q}, {w.z(), ref.r}})
        worst = std::max(worst, std::abs(spinfin::rad_to_deg(x) - y));
    }
    return worst;
  };
  const spinfin::flight::FlightConfig base = spinfin::test::nesc_brick_config();
  for (IntegratorMethod m : spinfin::flight::kIntegratorMethods)
    for (double tol : {1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11})
      for (double h : {0.0, 0.05, 0.2}) {
        spinfin::flight::FlightConfig c = base;
        c.integrator.method = m;
        c.integrator.abs_tol = c.integrator.rel_tol = tol;
        if (h > 0.0) c.integrator.max_step_s = h;
        const FlightResult r = spinfin::flight::fly(c, no_aero, vacuum);
        const double d = deviation_deg_s(r);
        const bool shipped = m == IntegratorMethod::dopri5 && tol == base.integrator.rel_tol && h == 0.0;
        std::printf("| nesc-atmos-02 brick | %s %.0e%s | %.3g | %ld | %ld | body rates: %.1e deg/s from the check case | | | %s |\n",
                    spinfin::flight::integrator_method_name(m), tol, shipped ? " (test)" : "",
                    h > 0.0 ? h : base.integrator.max_step_s, r.steps, r.rhs_evaluations, d, d <= 1e-5 ? "ok" : "**no**");
      }
}

}  // namespace

int main(int argc, char** argv) {
  std::string cache_dir;
  std::vector<std::string> scenarios;
  bool nesc = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cache-dir" && i + 1 < argc) cache_dir = argv[++i];
    else if (a == "-h" || a == "--help") {
      std::puts("usage: spinfin_integrators [--cache-dir DIR] [SCENARIO.json ...] (default: configs/scenarios/*.json)");
      return 0;
    } else scenarios.push_back(a);
  }
  if (scenarios.empty()) {
    nesc = true;
    for (const auto& e : fs::directory_iterator(fs::path(SPINFIN_SOURCE_DIR) / "configs/scenarios"))
      if (e.path().extension() == ".json") scenarios.push_back(e.path().string());
    std::sort(scenarios.begin(), scenarios.end());
  }
  std::puts("| scenario | stepper, tolerance | max step, s | steps | RHS | peak alpha dev | time in resonance dev | "
            "final spin dev | within 0.1% |");
  std::puts("|---|---|---|---|---|---|---|---|---|");
  try {
    for (const std::string& p : scenarios) compare(p, cache_dir);
    if (nesc) compare_nesc_brick();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spinfin_integrators: %s\n", e.what());
    return 1;
  }
  return 0;
}
