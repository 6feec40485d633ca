// The shipped paper scenarios (configs/scenarios/paper-*.json, rvrtv-*.json) with table
// aerodynamics: what the vehicle file resolves to, and the table model checked against a second
// evaluation of the same physics, and the paper's flight outcomes (Kryvoruka & Ashurst 1974):
// two-fin - the cant-only linear fin model controls lock-in, the full nonlinear model's induced
// roll sustains resonance and alpha diverges; four-fin ~ the linear case; RVRTV - without control
// the spin locks in and alpha amplifies, with control it recovers from resonance. Each scenario is
// flown once per test run (tables ~1-2 s + trajectory < 1 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/body/body_coefficients.hpp"
#include "engine/core/units.hpp"
#include "engine/flight/fly.hpp"
#include "engine/flight/us1976_atmosphere.hpp"
#include "studies/scenario/flight_scenario.hpp"

namespace spinfin::studies {
namespace {

std::string scenario(const std::string& name) {
  return std::string(SPINFIN_SOURCE_DIR) + "/configs/scenarios/" + name;
}

TEST(PaperScenarios, VehicleFileGivesMassAndReference) {
  for (const char* name : {"paper-two-fin-linear.json", "paper-two-fin-nonlinear.json",
                           "paper-four-fin.json"}) {
    const FlightScenario s = load_flight_scenario(scenario(name));
    ASSERT_TRUE(s.vehicle.has_value()) << name;
    // configs/vehicles/paper-blunt-*.json: Rb = 0.2 m, 95 kg, Ix 1.14, Iy 5.15 kg m^2, y0/d = 0.002.
    EXPECT_DOUBLE_EQ(s.config.reference.length_m, 0.4) << name;              // d = 2 Rb
    EXPECT_NEAR(s.config.reference.area_m2, kPi * 0.04, 1e-12) << name;      // S = pi Rb^2
    EXPECT_DOUBLE_EQ(s.config.mass.mass_kg, 95.0);
    EXPECT_DOUBLE_EQ(s.config.mass.axial_inertia, 1.14);
    EXPECT_DOUBLE_EQ(s.config.mass.transverse_inertia_y, 5.15);
    EXPECT_NEAR(s.config.mass.cg_offset.y(), 0.002 * 0.4, 1e-15);            // y0 = 0.002 d
    EXPECT_NEAR(s.tables.trim.trim_alpha, deg_to_rad(1.0), 1e-15);           // vehicle trim_angle_deg
    // configs/vehicles/README.md: CG at 1.2 calibers (1.457 is statically unstable there).
    EXPECT_DOUBLE_EQ(*s.vehicle->mass.cg_from_nose_calibers, 1.2);
  }
  const FlightScenario l = load_flight_scenario(scenario("paper-two-fin-linear.json"));
  const FlightScenario n = load_flight_scenario(scenario("paper-two-fin-nonlinear.json"));
  EXPECT_EQ(l.tables.fins, flight::FinModelMode::cant_only);
  EXPECT_EQ(n.tables.fins, flight::FinModelMode::full);
  for (const char* name : {"rvrtv-uncontrolled.json", "rvrtv-controlled.json"}) {
    const FlightScenario s = load_flight_scenario(scenario(name));
    // Kryvoruka & Ashurst 1974: RVRTV principal-axis tilt 0.25 deg, CG offset 0.100 in.
    EXPECT_NEAR(s.config.mass.tilt_pitch, deg_to_rad(0.25), 1e-15) << name;
    EXPECT_NEAR(s.config.mass.cg_offset.y(), 0.100 * 0.0254, 1e-15) << name;
  }
}

// `vehicle_overrides` is merge-patched over the vehicle file (RFC 7386): the feature trade studies
// use, no longer needed by the shipped scenarios. Patched back to the 65%-of-length CG (1.457
// calibers), the blunt cone is statically unstable, the reason the vehicle files use 1.2
// (configs/vehicles/README.md): engine/body gives Cm_alpha +0.06 per rad at Mach 15 about 1.457
// and -0.41 about 1.2.
TEST(PaperScenarios, VehicleOverridesPatchTheVehicleFile) {
  std::ifstream in(scenario("paper-two-fin-linear.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  j["vehicle_overrides"] = {{"cg_from_nose_calibers", 1.457}, {"mass_kg", 100.0}};
  const std::string dir = std::string(SPINFIN_SOURCE_DIR) + "/configs/scenarios";
  const FlightScenario s = parse_flight_scenario(j, dir);
  ASSERT_TRUE(s.vehicle.has_value());
  EXPECT_DOUBLE_EQ(*s.vehicle->mass.cg_from_nose_calibers, 1.457);
  EXPECT_DOUBLE_EQ(s.config.mass.mass_kg, 100.0);
  EXPECT_DOUBLE_EQ(s.config.mass.axial_inertia, 1.14);  // not patched: the file's value
  // The fins' axial arm follows the patched CG (vehicle format: station - cg_from_nose_calibers).
  const fins::Fin& fin = s.vehicle->fins.fins[0];
  EXPECT_NEAR(fin.axial_arm, fin.station - 1.457, 1e-12);
  const auto cones = gas::shared_cone_table();
  body::SurfaceFlow flow(s.vehicle->geometry, body::FreeStream{15.0, cones->gas(), std::nullopt},
                         std::make_shared<const gas::ConeSlice>(cones->slice(15.0)));
  EXPECT_GT(body::small_angle_derivatives(flow, 1.457).cm_alpha, 0.0);
  EXPECT_LT(body::small_angle_derivatives(flow, 1.2).cm_alpha, 0.0);
  j["vehicle_overrides"] = 3;
  EXPECT_THROW(parse_flight_scenario(j, dir), std::invalid_argument);
}

// The table model's pitch stiffness equals engine/body's own slope at a grid Mach (second
// evaluation of the same integration, no interpolation at a node), and the body CN at a grid
// node equals body_coefficients there.
TEST(PaperScenarios, TableAeroMatchesBodyModelAtNodes) {
  FlightScenario s = load_flight_scenario(scenario("paper-two-fin-linear.json"));
  const flight::Us1976Atmosphere atmosphere;
  s.mach_nodes = 2;  // small tables: Mach 1.5 and 1.1 x the entry Mach
  s.tables.fin_grid.mach = table_mach_grid(s, atmosphere);
  s.tables.fin_grid.alpha = {0.0, deg_to_rad(5.0), deg_to_rad(10.0)};
  s.tables.fin_grid.roll_count = 12;
  s.tables.fin_grid.cant = {deg_to_rad(-5.0), deg_to_rad(5.0)};
  const auto aero = make_aero(s, "", 2);
  const double mach = 1.5;  // the grid's lower node (scenario mach_min)
  const auto cones = gas::shared_cone_table();  // the slice the table used
  body::SurfaceFlow flow(s.vehicle->geometry, body::FreeStream{mach, cones->gas(), std::nullopt},
                         std::make_shared<const gas::ConeSlice>(cones->slice(mach)));
  const body::SmallAngleDerivatives ref = body::small_angle_derivatives(flow, 1.2);
  const flight::StaticStability st = aero->stability(mach, 0.0);
  EXPECT_NEAR(st.pitching_slope, ref.cm_alpha, 1e-9 * std::abs(ref.cm_alpha));
  EXPECT_NEAR(st.normal_slope, ref.cn_alpha, 1e-9 * std::abs(ref.cn_alpha));
  EXPECT_LT(st.pitching_slope, 0.0);  // statically stable about the 1.2-caliber CG
}

// A flown scenario with the model it flew (kept for the theory checks).
struct Flown {
  FlightScenario scenario;
  std::unique_ptr<flight::AeroModel> aero;
  flight::FlightResult result;
};

const flight::Us1976Atmosphere& us1976() {
  static const flight::Us1976Atmosphere atmosphere;
  return atmosphere;
}

// Each scenario flown once per test run (the two-fin linear and RVRTV uncontrolled flights serve
// two tests each).
const Flown& flown(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Flown>> cache;
  std::unique_ptr<Flown>& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<Flown>();
    slot->scenario = load_flight_scenario(scenario(name));
    slot->aero = make_aero(slot->scenario, "", 2);
    slot->result = flight::fly(slot->scenario.config, *slot->aero, us1976());
  }
  return *slot;
}

// Paper, two-fin blunt cone: "the linear roll moment due to fin cant alone" lets the roll control
// hold the spin through first resonance; with the full nonlinear fin moments the spin locks to
// the pitch frequency and alpha diverges. Criteria (resonance metrics, docs/resonance-metrics.md):
// linear - no lock-in, alpha below the 30 deg divergence limit, spin at the 3 Hz command at
// impact; nonlinear - lock-in, alpha divergence, and a peak alpha well above the linear one.
// Found 2026-12-13: linear peak 14.0 deg, 1.1 s in resonance, 3.06 Hz at impact; nonlinear
// peak 71 deg, 14.3 s in resonance (22.7 cycles), final spin 1.1 Hz. 2026-12-14, omega_n with the
// fins' stiffness (docs/resonance-metrics.md): nonlinear 12.8 s in resonance (19.0 cycles), the rest
// unchanged. 2026-12-14, tables covering the flights (Mach grid from 1.5 instead of 4, 9 nodes;
// the nonlinear alpha grid to 80 deg instead of 40, which its divergence passes at 23 s): linear
// peak 13.99 deg, 1.125 s in resonance, 3.04 Hz at impact; nonlinear peak 70.6 deg at 36.5 s
// (alpha past 30 deg at 21.7 s, Mach 19), 6.8 s in resonance (longest stretch 25.3 cycles),
// 0.93 Hz at 60 s.
// 2026-12-15, lock-in as capture (docs/resonance-metrics.md): linear lock_in_margin +0.44 (the
// controller's cant at p_crit outweighs the CG-offset hold), recovered (alpha 14 deg at the
// passage, decayed by impact); nonlinear margin -0.92 (its minimum at 33.5 s, alpha near its
// 57 deg peak, where the induced roll holds the spin; -0.84 at 23 s with the typed damping), not recovered (tumbling at the end). Status is validity only:
// the nonlinear flight's is leeward_expansion_limit (a few rows), not a divergence.
TEST(PaperScenarios, TwoFinLinearControlsLockInNonlinearDiverges) {
  const flight::FlightResult& lin = flown("paper-two-fin-linear.json").result;
  const flight::FlightResult& non = flown("paper-two-fin-nonlinear.json").result;
  EXPECT_FALSE(lin.summary.lock_in);
  EXPECT_GT(lin.summary.lock_in_margin, 0.2);
  EXPECT_FALSE(lin.summary.alpha_divergence);
  EXPECT_TRUE(lin.summary.recovered);
  EXPECT_LT(rad_to_deg(lin.summary.peak_alpha), 30.0);
  EXPECT_NEAR(lin.summary.final_spin_hz, 3.0, 0.15);  // the spin command
  EXPECT_EQ(lin.termination, flight::Termination::ground_impact);
  EXPECT_TRUE(non.summary.lock_in);
  EXPECT_LT(non.summary.lock_in_margin, -0.5);
  EXPECT_TRUE(non.summary.alpha_divergence);
  EXPECT_FALSE(non.summary.recovered);  // diverged: alpha did not decay
  EXPECT_GT(non.summary.peak_alpha, 3.0 * lin.summary.peak_alpha);
  EXPECT_GT(non.summary.time_in_resonance_s, 5.0 * lin.summary.time_in_resonance_s);
  // The divergence is an outcome, never the status (which says whether the numbers hold).
  EXPECT_EQ(non.message.find("alpha_divergence"), std::string::npos) << non.message;
  RecordProperty("linear_lock_in_margin", std::to_string(lin.summary.lock_in_margin));
  RecordProperty("nonlinear_lock_in_margin", std::to_string(non.summary.lock_in_margin));
}

// Validity per outcome (docs/resonance-metrics.md): each outcome has the status of the flight up
// to the moment it was decided. Measured 2026-12-25: the nonlinear two-fin flight meets the
// leeward flags at 19.42 s (alpha 12.0 deg, Mach 19.1) and is captured at 19.76 s: its lock-in
// was decided under them. The linear two-fin flight's spin leaves the band for good at
// 19.085 s, before its first flag (19.36 s, near its 14 deg peak at 19.86 s): its pass was
// decided in valid flow while the whole flight's status is leeward_expansion_limit. RVRTV
// uncontrolled is ok throughout (captured at 4.28 s).
TEST(PaperScenarios, EachOutcomeCarriesTheValidityOfTheFlightUntilItWasDecided) {
  const auto first_flag = [](const flight::FlightResult& r) {
    return std::find_if(r.rows.begin(), r.rows.end(), [](const auto& w) { return w.status != Status::ok; });
  };
  const flight::FlightResult& non = flown("paper-two-fin-nonlinear.json").result;
  ASSERT_TRUE(non.summary.lock_in);
  const auto non_flag = first_flag(non);
  ASSERT_NE(non_flag, non.rows.end());
  EXPECT_LT(non_flag->time_s, non.summary.lock_in_decided.time_s);
  EXPECT_NEAR(non.summary.lock_in_decided.time_s, 19.76, 0.3);
  // The mild leeward flags (vacuum_limit, leeward_expansion_limit) alone until the capture: the
  // first of them; the peak (30.82 s) comes after the fins' shock detaches (30.66 s).
  EXPECT_EQ(non.validity.lock_in, non_flag->status);
  EXPECT_EQ(non.validity.peak_alpha, Status::detached);
  EXPECT_EQ(non.status, Status::outside_table) << non.message;  // below its table's Mach grid from 45.6 s

  const flight::FlightResult& lin = flown("paper-two-fin-linear.json").result;
  ASSERT_FALSE(lin.summary.lock_in);
  ASSERT_NE(lin.status, Status::ok) << lin.message;
  ASSERT_NE(first_flag(lin), lin.rows.end());
  EXPECT_LT(lin.summary.lock_in_decided.time_s, first_flag(lin)->time_s);
  EXPECT_NEAR(lin.summary.lock_in_decided.time_s, 19.085, 0.3);
  EXPECT_EQ(lin.validity.lock_in, Status::ok);
  EXPECT_EQ(lin.validity.lock_in_margin, Status::ok);  // its smallest score, 18.49 s, before the flag too
  EXPECT_EQ(lin.validity.peak_alpha, lin.status);        // 19.86 s, inside the flagged stretch
  EXPECT_EQ(lin.validity.alpha_divergence, lin.status);  // needs the whole flight

  const flight::FlightResult& rv = flown("rvrtv-uncontrolled.json").result;
  ASSERT_TRUE(rv.summary.lock_in);
  EXPECT_NEAR(rv.summary.lock_in_decided.time_s, 4.28, 0.3);
  for (const Status s : {rv.validity.lock_in, rv.validity.alpha_divergence, rv.validity.recovered,
                         rv.validity.peak_alpha, rv.validity.lock_in_margin, rv.validity.max_fin_normal_force})
    EXPECT_EQ(s, Status::ok);
}

// A capture in valid flow followed by the flag: the blunt cone of configs/studies/lock-in-
// probability.json (paper-blunt-fixed-cant.json) at 6 deg cant with one of its asymmetry draws
// (sample 194, rounded: trim 0.228 deg, y0/d 0.00163, tilt 0.175 deg). Measured 2026-12-25: captured
// at 21.11 s with every row ok, the leeward flags (vacuum_limit, leeward_expansion_limit) from
// 24.05 s as alpha grows to its 18.3 deg peak: lock_in_status ok, peak_alpha_status and the
// flight's status flagged.
TEST(PaperScenarios, ACaptureBeforeTheFlagIsTrusted) {
  std::ifstream in(scenario("paper-blunt-fixed-cant.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  j["initial"]["cant_deg"] = 6.0;
  j["vehicle_overrides"] = {{"trim_angle_deg", 0.228}, {"cg_offset_y_over_d", 0.00163}, {"principal_axis_tilt_deg", 0.175}};
  const FlightScenario s = parse_flight_scenario(j, std::string(SPINFIN_SOURCE_DIR) + "/configs/scenarios");
  const auto aero = make_aero(s, "", 2);
  const flight::FlightResult r = flight::fly(s.config, *aero, us1976());
  ASSERT_TRUE(r.summary.lock_in);
  EXPECT_NEAR(r.summary.lock_in_decided.time_s, 21.11, 0.3);
  const auto flag = std::find_if(r.rows.begin(), r.rows.end(), [](const auto& w) { return w.status != Status::ok; });
  ASSERT_NE(flag, r.rows.end());
  EXPECT_GT(flag->time_s, r.summary.lock_in_decided.time_s + 1.0) << flag->time_s;
  EXPECT_NE(r.status, Status::ok) << r.message;
  EXPECT_EQ(r.validity.lock_in, Status::ok);
  EXPECT_NE(r.validity.peak_alpha, Status::ok);
}

// Paper, four-fin system: "The results of the trajectory simulation for the four-fin system
// closely agree with those presented in Fig. 8 for the case of linear roll moment coefficient due
// to fin cant only". The four-fin scenario flies the full nonlinear fin model (the fixed pair
// removes most of the induced sin 2phi roll). Criteria: no lock-in, no alpha divergence, the
// 3 Hz command at impact, peak alpha within 10% and time in resonance within 50% of the linear
// two-fin flight's. Found 2026-12-14: peak 13.65 deg vs 13.99 deg, 1.15 s vs 1.13 s in
// resonance, 3.04 Hz vs 3.06 Hz at impact; with the Mach grid from 1.5 (the flight's lowest Mach
// is 2.67): 13.65 deg vs 13.99 deg, 1.15 s vs 1.125 s, 3.02 Hz vs 3.04 Hz.
TEST(PaperScenarios, FourFinCloselyAgreesWithLinear) {
  const flight::FlightResult& lin = flown("paper-two-fin-linear.json").result;
  const flight::FlightResult& four = flown("paper-four-fin.json").result;
  EXPECT_FALSE(four.summary.lock_in);
  EXPECT_GT(four.summary.lock_in_margin, 0.2);  // 2026-12-15: +0.46 (linear two-fin +0.46)
  EXPECT_TRUE(four.summary.recovered);
  EXPECT_FALSE(four.summary.alpha_divergence);
  EXPECT_NEAR(four.summary.final_spin_hz, 3.0, 0.15);  // the spin command
  EXPECT_EQ(four.termination, flight::Termination::ground_impact);
  EXPECT_NEAR(four.summary.peak_alpha, lin.summary.peak_alpha, 0.1 * lin.summary.peak_alpha);
  EXPECT_NEAR(four.summary.time_in_resonance_s / lin.summary.time_in_resonance_s, 1.0, 0.5);
}

// The tables cover the flights they are flown on (out-of-range lookups clamp, flagged
// outside_table): every row of the controlled flights lies inside the Mach grid
// (table_mach_grid) and below the top alpha node; the diverging nonlinear two-fin flight is
// inside through its peak alpha (36.5 s; alpha past 30 deg at Mach 19, 21.7 s), then tumbles
// below Mach 1.5 towards subsonic speed, which no supersonic table covers, and is flagged from
// there on (41.4 s). A flight whose
// status is only a few flagged rows says so in its message (what, how many rows, when).
TEST(PaperScenarios, FlightsStayInsideTheirTables) {
  for (const char* name : {"paper-two-fin-linear.json", "paper-four-fin.json", "rvrtv-uncontrolled.json",
                           "rvrtv-controlled.json", "paper-two-fin-nonlinear.json"}) {
    const Flown& f = flown(name);
    const std::vector<double> grid = table_mach_grid(f.scenario, us1976());
    const double alpha_top = f.scenario.tables.fin_grid.alpha.back();
    const bool tumbles = std::string(name) == "paper-two-fin-nonlinear.json";
    const double inside_until = tumbles ? f.result.summary.peak_alpha_time_s : HUGE_VAL;
    for (const flight::TrajectoryRow& w : f.result.rows) {
      const bool inside = w.mach >= grid.front() && w.mach <= grid.back() && w.alpha_total <= alpha_top;
      EXPECT_EQ(w.status == Status::outside_table, !inside) << name << " t = " << w.time_s;
      if (w.time_s <= inside_until) {
        EXPECT_TRUE(inside) << name << " t = " << w.time_s << " Mach " << w.mach;
      }
    }
  }
  const flight::FlightResult& four = flown("paper-four-fin.json").result;
  ASSERT_NE(four.status, Status::ok);
  EXPECT_NE(four.message.find(std::string(status_name(four.status)) + " in "), std::string::npos) << four.message;
  EXPECT_NE(four.message.find("termination: ground_impact"), std::string::npos) << four.message;
}

// Quasi-steady linear (tricyclic) response of the spinning vehicle to its two body-fixed
// asymmetries at a trajectory row, for spin p: the principal-axis tilt eps (product of inertia
// Ixz = (It - Ix) sin eps cos eps, forcing Ixz p^2) and the lateral CG offset y0 (trim
// alpha_t = y0 CA / (d |Cm_alpha|), forcing K alpha_t); they act in perpendicular body planes, so
// their magnitudes add in quadrature. Response |F| / |K + nu D - (It - Ix) p^2 + i p (D + (It -
// Ix) nu)| from It s^2 + (It nu + D - i Ix p) s + (K + nu D - i Ix p nu) at s = i p
// (tests/engine/flight/test_linear_theory.cpp; Murphy, BRL R-1216, in time form), with
// K = It omega_n^2 (the row's omega_n, body + fins), D = -(Cmq + Cmalphadot) q S d^2 / (2V)
// (the row's, from the body table),
// nu = q S (CN_alpha - CA) / (m V).
double tricyclic_alpha(const Flown& f, const flight::TrajectoryRow& row, double p) {
  const flight::FlightConfig& c = f.scenario.config;
  const double it = 0.5 * (c.mass.transverse_inertia_y + c.mass.transverse_inertia_z);
  const double ix = c.mass.axial_inertia;
  const double area = c.reference.area_m2, d = c.reference.length_m;
  const double v = row.speed_m_s, q = row.dynamic_pressure_Pa;
  flight::FlightCondition zero_alpha;
  zero_alpha.mach = row.mach;
  zero_alpha.dynamic_pressure_Pa = q;
  zero_alpha.speed_m_s = v;
  zero_alpha.reference_length_m = d;
  const double ca = -f.aero->coefficients(zero_alpha).force.x();
  const double cn_alpha = f.aero->stability(row.mach, 0.0).normal_slope;
  const double k = it * row.omega_n * row.omega_n;
  const double cm_alpha = -k / (q * area * d);
  const double damping = -row.pitch_damping * q * area * d * d / (2.0 * v);  // as applied (body table)
  const double nu = q * area * (cn_alpha - ca) / (c.mass.mass_kg * v);
  const double eps = c.mass.tilt_pitch;
  const double ixz = (it - ix) * std::sin(eps) * std::cos(eps);
  const double trim = std::hypot(c.mass.cg_offset.y(), c.mass.cg_offset.z()) * ca / (d * std::abs(cm_alpha));
  const std::complex<double> den(k + nu * damping - (it - ix) * p * p, p * (damping + (it - ix) * nu));
  return std::hypot(ixz * p * p, k * trim) / std::abs(den);
}

const flight::TrajectoryRow& row_at(const flight::FlightResult& r, double t) {
  return *std::min_element(r.rows.begin(), r.rows.end(), [t](const auto& a, const auto& b) {
    return std::abs(a.time_s - t) < std::abs(b.time_s - t);
  });
}

bool in_band(const flight::TrajectoryRow& row, double band) {
  return row.critical_spin > 0.0 && std::abs(std::abs(row.spin_over_critical) - 1.0) < band;
}

// Paper, RVRTV without roll control (Fig. 11): "The spin rate locks in to the vehicle natural
// pitch frequency (pcrit), thus exhibiting sustained roll resonance. The total angle of attack
// characteristically amplifies during this time and reaches values in excess of 60 deg."
// Criteria: lock-in lasting to the end of the flight (in resonance at the last sample and for
// 90% of the time after the first entry); alpha amplified more than tenfold over its launch
// value (0.5 deg), flagged by the scenario's alpha-growth criterion (5x). Second method: the
// locked-in alpha is the tricyclic resonant response (mean over 12-22 s, lock-in established,
// within 15%: quasi-steady, the response lags the slowly changing flight condition). That same
// theory bounds the response by the damping, which is why the paper's > 60 deg is NOT reproduced
// (configs/scenarios/README.md): the peak stays below the linear peak response at the final
// state. Found 2026-12-14: in resonance from 4.3 s to the end (35 s, 74 cycles, p/p_crit
// 0.96-1.00), peak 9.0 deg at 35 s; mean alpha 12-22 s / theory = 0.96; linear peak 12.4 deg.
// Found 2026-12-15 with the first-order (Stone) body slopes: in resonance from 3.9 s to the end
// (68 cycles, p/p_crit 0.90-1.02), peak 8.70 deg at 35 s.
// Found 2026-12-15 with the models' damping (Cmq + Cmalphadot -1.76 to -1.82 from the body table,
// Clp -0.019 to -0.042 from the fin table): in resonance from 3.9 s to the end (68 cycles), peak
// 9.22 deg at 35 s; mean alpha 12-22 s / theory = 0.90; linear peak at the end 14.3 deg.
// 2026-12-15, lock-in as capture: lock_in_margin -0.60 (the CG offset's roll moment holds the
// spin on p_crit against the 1 deg cant), not recovered; status ok (alpha_divergence was the
// status before: it is the growth outcome).
TEST(PaperScenarios, RvrtvUncontrolledLocksInAndAlphaAmplifies) {
  const Flown& f = flown("rvrtv-uncontrolled.json");
  const flight::FlightResult& r = f.result;
  const double band = f.scenario.config.resonance.band;
  EXPECT_TRUE(r.summary.lock_in);
  EXPECT_LT(r.summary.lock_in_margin, -0.3);
  EXPECT_FALSE(r.summary.recovered);
  EXPECT_EQ(r.status, Status::ok) << r.message;
  EXPECT_GT(r.summary.longest_resonance_cycles, 50.0);
  const flight::TrajectoryRow& last = r.rows.back();
  EXPECT_TRUE(in_band(last, band)) << last.spin_over_critical;
  const auto entry = std::find_if(r.rows.begin(), r.rows.end(), [band](const auto& w) { return in_band(w, band); });
  ASSERT_NE(entry, r.rows.end());
  EXPECT_GT(r.summary.time_in_resonance_s, 0.9 * (last.time_s - entry->time_s));
  EXPECT_TRUE(r.summary.alpha_divergence);
  EXPECT_GT(r.summary.peak_alpha, 10.0 * f.scenario.config.initial.alpha_total);
  double simulated = 0.0, theory = 0.0;
  for (const flight::TrajectoryRow& w : r.rows)
    if (w.time_s >= 12.0 && w.time_s <= 22.0) {
      simulated += w.alpha_total;
      theory += tricyclic_alpha(f, w, std::abs(w.body_rates.x()));
    }
  EXPECT_NEAR(simulated / theory, 1.0, 0.15);
  RecordProperty("locked_in_alpha_over_tricyclic_12_22s", std::to_string(simulated / theory));
  double bound = 0.0;
  for (double x = 0.8; x < 1.2; x += 0.001)
    bound = std::max(bound, tricyclic_alpha(f, last, x * last.critical_spin));
  EXPECT_LT(r.summary.peak_alpha, bound) << rad_to_deg(bound);
  RecordProperty("linear_peak_alpha_deg_at_end", std::to_string(rad_to_deg(bound)));
}

// Paper, RVRTV with the fin roll control (Fig. 12): "launched at a spin rate below the control
// system design value, resulting in an initial spin-up into resonance. A spin-down phase from
// T ~ 1.0 to 3.2 sec indicates that the vehicle was in resonance ... the angle of attack
// exhibited a divergence during this time. Due to the action of the fin roll-control system, the
// vehicle recovers from the resonance instability at T = 3.5 sec, causing the angle of attack to
// converge." Criteria: resonance entered within the first 1.5 s and left for good between 2.5
// and 4.5 s; the spin falls while in it (1.0 s -> the exit) and alpha grows over it (2.5x or more);
// afterwards the spin reaches the design value (within 10%: the proportional loop's steady
// error) and stays out of resonance, and alpha converges (last second below a quarter of the
// peak, and below a quarter of the uncontrolled flight's alpha at the same time, 10 s).
// Found 2026-12-14 (tangent-cone body slopes): in resonance 0.57-3.64 s (3.07 s, 22 cycles),
// spin 8.91 Hz at 1 s -> 7.49 Hz at 3.5 s, alpha 1.0 deg at entry -> 3.68 deg peak at 3.29 s ->
// 0.34 deg at 10 s (uncontrolled: 4.2 deg); final spin 8.63 Hz, design 9 Hz.
// Found 2026-12-15 with the first-order (Stone) body slopes (omega_n 14-18% lower at Mach 3-5,
// issue 12): in resonance 0.41-2.65 s, spin 8.67 Hz at 1 s -> 7.71 Hz at the exit (8.52 Hz at
// 3.5 s: the recovery is 0.9 s earlier than the paper's 3.5 s), alpha peak 3.61 deg at 2.38 s ->
// 0.31 deg at 10 s; final spin 8.66 Hz.
// Found 2026-12-15 with the models' damping: in resonance 0.42-2.85 s, alpha peak 4.18 deg at
// 2.62 s -> 0.31 deg at 10 s; final spin 8.64 Hz.
// Outcomes (2026-12-15): captured (lock_in_margin -0.68 at 0.7 s: the spin is dragged down with
// p_crit), alpha_divergence by the growth criterion, and recovered; status ok.
TEST(PaperScenarios, RvrtvControlledRecoversFromResonance) {
  const Flown& f = flown("rvrtv-controlled.json");
  const flight::FlightResult& r = f.result;
  const double band = f.scenario.config.resonance.band;
  EXPECT_TRUE(r.summary.lock_in);
  EXPECT_LT(r.summary.lock_in_margin, -0.3);
  EXPECT_TRUE(r.summary.recovered);
  EXPECT_TRUE(r.summary.alpha_divergence);  // the paper's "divergence" during the resonance
  EXPECT_EQ(r.status, Status::ok) << r.message;
  const auto entry = std::find_if(r.rows.begin(), r.rows.end(), [band](const auto& w) { return in_band(w, band); });
  ASSERT_NE(entry, r.rows.end());
  const auto exit = std::find_if(r.rows.rbegin(), r.rows.rend(), [band](const auto& w) { return in_band(w, band); });
  EXPECT_LT(entry->time_s, 1.5);
  EXPECT_GT(exit->time_s, 2.5);
  EXPECT_LT(exit->time_s, 4.5);
  EXPECT_GT(r.summary.time_in_resonance_s, 0.9 * (exit->time_s - entry->time_s));  // one stretch
  const double hz = 1.0 / (2.0 * kPi);
  EXPECT_GT((row_at(r, 1.0).body_rates.x() - exit->body_rates.x()) * hz, 0.5);  // spin-down in resonance
  RecordProperty("resonance_exit_s", std::to_string(exit->time_s));  // paper: 3.5 s
  EXPECT_GT(r.summary.peak_alpha, 2.5 * entry->alpha_total);                            // alpha grows
  EXPECT_GT(r.summary.peak_alpha_time_s, entry->time_s);
  EXPECT_LT(r.summary.peak_alpha_time_s, exit->time_s + 0.5);
  const double design_hz = f.scenario.config.control.schedule.back().spin_rad_s * hz;
  EXPECT_NEAR(r.summary.final_spin_hz, design_hz, 0.1 * design_hz);
  double late_alpha = 0.0;
  for (const flight::TrajectoryRow& w : r.rows) {
    if (w.time_s > exit->time_s + 1.0) {
      EXPECT_GT(std::abs(w.spin_over_critical), 1.0 + band) << w.time_s;
    }
    if (w.time_s > r.rows.back().time_s - 1.0) late_alpha = std::max(late_alpha, w.alpha_total);
  }
  EXPECT_LT(late_alpha, 0.25 * r.summary.peak_alpha);
  const flight::FlightResult& uncontrolled = flown("rvrtv-uncontrolled.json").result;
  EXPECT_LT(r.rows.back().alpha_total, 0.25 * row_at(uncontrolled, r.rows.back().time_s).alpha_total);
}

// configs/scenarios/rvrtv-uncontrolled.json with JSON overrides, flown with table aerodynamics.
Flown rvrtv_uncontrolled_with(const nlohmann::json& patch) {
  std::ifstream in(scenario("rvrtv-uncontrolled.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  j.merge_patch(patch);
  Flown f;
  f.scenario = parse_flight_scenario(j, std::string(SPINFIN_SOURCE_DIR) + "/configs/scenarios");
  f.aero = make_aero(f.scenario, "", 2);
  f.result = flight::fly(f.scenario.config, *f.aero, us1976());
  return f;
}

// RVRTV uncontrolled flown at other cants on one fin table spanning +-5 deg (cant_max_deg; the
// scenario's own table spans only its 1 deg with the control off).
struct RvrtvCantSweep {
  Flown base = rvrtv_uncontrolled_with({{"aero", {{"cant_max_deg", 5.0}}}});
  flight::FlightResult at(double cant_deg) const {
    flight::FlightConfig c = base.scenario.config;
    c.initial.cant = deg_to_rad(cant_deg);
    return flight::fly(c, *base.aero, us1976());
  }
};

// Issue 13, capture not slowness: near the lock-in boundary the spin passes through the falling
// p_crit slowly. Found by bisection between 1 deg (captured) and 3 deg (passes) to 0.01 deg: the
// passing end lingers in the band for more pitch cycles in one stretch than the former
// criterion's 5 (which called it lock-in), then runs on above p_crit. Here: not captured,
// lock_in_margin > 0, recovered; the captured end: lock_in, margin < 0. (Issue 13 named RVRTV at
// 3 deg: spin to 16 Hz, peak alpha 2.5 deg, 1.2 s and 5.1 cycles in the band with the
// tangent-cone body slopes; with the first-order slopes of issue 12 the boundary moved from 2.94
// to 2.6 deg and 3 deg passes in 0.4 s.) Found 2026-12-15 (planform fins, the models' damping):
// boundary 2.805-2.813 deg; at 2.813 deg 9.8 cycles in the band, margin +0.24, 12.9 Hz at the end.
// With the fins' Magnus terms (2026-12-24): boundary 2.766-2.773 deg; at 2.773 deg 10.9 cycles,
// margin +0.24, 12.6 Hz at the end.
TEST(PaperScenarios, RvrtvSlowPassageNearTheLockInBoundaryIsNotALockIn) {
  const RvrtvCantSweep sweep;
  double captured = 1.0, passes = 3.0;
  ASSERT_TRUE(sweep.at(captured).summary.lock_in);
  ASSERT_FALSE(sweep.at(passes).summary.lock_in);
  while (passes - captured > 0.01) {
    const double mid = 0.5 * (captured + passes);
    (sweep.at(mid).summary.lock_in ? captured : passes) = mid;
  }
  const flight::FlightResult slow = sweep.at(passes), held = sweep.at(captured);
  EXPECT_GE(slow.summary.longest_resonance_cycles, 5.0);  // the former criterion's lock-in
  EXPECT_FALSE(slow.summary.lock_in);
  EXPECT_GT(slow.summary.lock_in_margin, 0.1);
  EXPECT_TRUE(slow.summary.recovered);
  EXPECT_GT(slow.rows.back().spin_over_critical, 1.1);  // ran on above p_crit: a passage
  EXPECT_EQ(slow.status, Status::ok) << slow.message;
  EXPECT_TRUE(held.summary.lock_in);
  EXPECT_LT(held.summary.lock_in_margin, -0.1);
  EXPECT_FALSE(held.summary.recovered);
  RecordProperty("lock_in_boundary_cant_deg", std::to_string(captured) + " - " + std::to_string(passes));
  RecordProperty("slow_passage_cycles", std::to_string(slow.summary.longest_resonance_cycles));
  RecordProperty("slow_passage_lock_in_margin", std::to_string(slow.summary.lock_in_margin));
  RecordProperty("slow_passage_final_spin_hz", std::to_string(slow.summary.final_spin_hz));
}

// lock_in_margin across the lock-in boundary of a 1-D cant sweep (issue 13 item 3): RVRTV
// uncontrolled at 1 ... 5 deg cant on one table; the first locks in, the last passes, so the
// boundary lies inside. The margin rises with the cant (the cant drive grows against the same
// holding moments) and is < 0 exactly where the flight is captured. Found 2026-12-15: -0.59,
// -0.48, -0.44 | +0.29, +0.49, +0.59 at 1, 2, 2.5 | 3, 4, 5 deg. At the boundary it jumps: a
// captured flight stays on p_crit to the end and its alpha grows to 9-10 deg, deepening the
// hold, while one just past it leaves at alpha 2.5 deg (docs/resonance-metrics.md).
TEST(PaperScenarios, LockInMarginRisesWithCantAcrossTheLockInBoundary) {
  const RvrtvCantSweep sweep;
  const std::vector<double> cants = {1.0, 2.0, 2.5, 3.0, 4.0, 5.0};
  std::vector<double> margin;
  std::vector<bool> locked;
  for (const double cant : cants) {
    const flight::FlightResult r = sweep.at(cant);
    ASSERT_EQ(r.status, Status::ok) << cant << " deg: " << r.message;
    margin.push_back(r.summary.lock_in_margin);
    locked.push_back(r.summary.lock_in);
    EXPECT_EQ(r.summary.lock_in, r.summary.lock_in_margin < 0.0) << cant;
    RecordProperty("lock_in_margin_at_" + std::to_string(cant) + "_deg", std::to_string(r.summary.lock_in_margin));
  }
  EXPECT_TRUE(locked.front()) << "the sweep must start captured";
  EXPECT_FALSE(locked.back()) << "and end passing";
  for (std::size_t k = 1; k < cants.size(); ++k)
    EXPECT_GT(margin[k], margin[k - 1]) << cants[k - 1] << " -> " << cants[k] << " deg";
}

}  // namespace
}  // namespace spinfin::studies
