// Flights with the models' damping (issue 12, the switch-over): a tables scenario without
// roll_damping_per_rad / pitch_damping_per_rad flies the fin table's C_lp and the body table's
// Cmq + Cmalphadot at each row's Mach and incidence; a typed value is an override; summary.json
// says which ("damping": value or null, source, the range applied over the rows).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <string>

#include "engine/flight/fly.hpp"
#include "engine/flight/table_fin_aero.hpp"
#include "engine/vehicle/table_aero.hpp"
#include "studies/scenario/flight_output.hpp"
#include "studies/scenario/flight_scenario.hpp"
#include "studies/scenario/scenario_flight.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;

json scenario_file(const std::string& name) {
  std::ifstream in(test::source_path("configs/scenarios/" + name + ".json"));
  json s = json::parse(in);
  if (s["vehicle"].is_string())
    s["vehicle"] = test::source_path("configs/scenarios/" + s["vehicle"].get<std::string>());
  return s;
}

// paper-four-fin with a small table, 2 s.
json small_four_fin() {
  json s = scenario_file("paper-four-fin");
  s["aero"].update({{"mach_nodes", 2}, {"roll_nodes", 8}, {"cant_nodes", 3}, {"alpha_max_deg", 6.0}});
  s["stop"]["max_time_s"] = 2.0;
  return s;
}

TEST(FlightDamping, ShippedTableScenariosFlyTheModelsDamping) {
  for (const char* name : {"paper-blunt-fixed-cant", "paper-four-fin", "paper-two-fin-linear", "paper-two-fin-nonlinear",
                           "rvrtv-controlled", "rvrtv-uncontrolled"}) {
    SCOPED_TRACE(name);
    const FlightScenario s = parse_flight_scenario(scenario_file(name));
    ASSERT_EQ(s.aero_model, "tables");
    EXPECT_FALSE(s.tables.damping.roll.has_value());
    EXPECT_FALSE(s.tables.damping.pitch.has_value());
  }
}

TEST(FlightDamping, RowsApplyTheFinTablesClpAndTheBodyTablesCmq) {
  const FlightScenario s = parse_flight_scenario(small_four_fin());
  const auto atmosphere = make_atmosphere(s.atmosphere);
  const auto aero = make_aero(s);
  const auto* tables = dynamic_cast<const vehicle::TableAero*>(aero.get());
  ASSERT_NE(tables, nullptr);
  const flight::FlightResult f = flight::fly(s.config, *aero, *atmosphere);
  ASSERT_GT(f.rows.size(), 10u);
  // Independent look-ups: the fin table through its own TableFinAero, the body table rebuilt.
  const vehicle::TableAeroOptions& t = s.tables;
  const flight::TabulatedBodyAero body = vehicle::build_body_table(*s.vehicle, t);
  const flight::TableFinAero<fins::AeroTable> fins(*tables->fin_table(), t.fins);
  for (const flight::TrajectoryRow& r : {f.rows[1], f.rows[f.rows.size() / 2], f.rows.back()}) {
    const flight::FinCoefficients fc = fins.fins(r.mach, r.alpha_total, r.roll_orientation, r.cant);
    EXPECT_LT(fc.pitch_damping, 0.0);  // the fins' share: stabilising, and included
    EXPECT_DOUBLE_EQ(r.pitch_damping, body.body(r.mach, r.alpha_total).pitch_damping + fc.pitch_damping);
    EXPECT_DOUBLE_EQ(r.roll_damping, fc.roll_damping);
  }
  // The blunt four-fin vehicle at Mach ~21: Cmq + Cmalphadot about the CG near -1.7 per rad
  // (docs/body.md), four fins' Clp near -0.011 (docs/fins.md).
  EXPECT_LT(f.rows.front().pitch_damping, -1.0);
  EXPECT_GT(f.rows.front().pitch_damping, -3.0);
  EXPECT_LT(f.rows.front().roll_damping, -0.005);
  EXPECT_GT(f.rows.front().roll_damping, -0.03);

  const json d = damping_summary_json(s, f);
  EXPECT_TRUE(d["roll_damping_per_rad"].is_null());
  EXPECT_EQ(d["roll_damping_source"], "fin_table");
  EXPECT_EQ(d["pitch_damping_source"], "body_and_fin_tables");
  double lo = 0.0, hi = -1e9;
  for (const flight::TrajectoryRow& r : f.rows) {
    lo = std::min(lo, r.pitch_damping);
    hi = std::max(hi, r.pitch_damping);
  }
  EXPECT_EQ(d["cmq_per_rad_range"][0].get<double>(), lo);
  EXPECT_EQ(d["cmq_per_rad_range"][1].get<double>(), hi);
  EXPECT_LT(lo, hi);  // it follows Mach and alpha
}

TEST(FlightDamping, TypedValuesAreOverridesAndReported) {
  json j = small_four_fin();
  j["aero"]["roll_damping_per_rad"] = -0.02;
  j["aero"]["pitch_damping_per_rad"] = -2.5;
  const FlightScenario s = parse_flight_scenario(j);
  const flight::FlightResult f = fly_scenario(s);
  for (const flight::TrajectoryRow& r : f.rows) {
    EXPECT_EQ(r.roll_damping, -0.02);
    EXPECT_EQ(r.pitch_damping, -2.5);
  }
  const json d = flight_summary_json(f, s)["damping"];
  EXPECT_EQ(d["roll_damping_per_rad"], -0.02);
  EXPECT_EQ(d["roll_damping_source"], "override");
  EXPECT_EQ(d["pitch_damping_per_rad"], -2.5);
  EXPECT_EQ(d["pitch_damping_source"], "override");
  EXPECT_EQ(d["clp_per_rad_range"], json::array({-0.02, -0.02}));
  // The linear model's damping are its inputs.
  json lin = scenario_file("linear-reentry-demo");
  lin["stop"]["max_time_s"] = 0.2;
  const FlightScenario ls = parse_flight_scenario(lin);
  const json ld = damping_summary_json(ls, fly_scenario(ls));
  EXPECT_EQ(ld["roll_damping_source"], "linear_input");
  EXPECT_EQ(ld["pitch_damping_per_rad"], -2.0);
}

}  // namespace
}  // namespace spinfin::studies
