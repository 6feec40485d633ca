// The Reynolds number in flights (issue 12 item 5): every trajectory row carries the flight's
// rho V / mu, and the fin table's surface flow is built for the initial state's value (or the
// scenario's /aero/reynolds_per_m); the row's entropy_swallowed_fraction is what that table
// assumes at the row's Mach (engine/body/entropy_swallowing.hpp), empty for linear aerodynamics.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/atmosphere/us1976.hpp"
#include "engine/vehicle/vehicle.hpp"
#include "studies/scenario/flight_output.hpp"
#include "studies/scenario/scenario_flight.hpp"
#include "studies/scenario/flight_scenario.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::studies {
namespace {

using nlohmann::json;

// paper-four-fin.json (blunt, eta 0.25, from 80 km at 6000 m/s) with a small table, 1 s, and
// the default Reynolds number.
json four_fin_scenario() {
  std::ifstream in(test::source_path("configs/scenarios/paper-four-fin.json"));
  json s = json::parse(in);
  s["vehicle"] = test::source_path("configs/vehicles/paper-blunt-four-fin.json");
  s["aero"].update({{"mach_nodes", 2}, {"roll_nodes", 8}, {"cant_nodes", 3}, {"alpha_max_deg", 6.0}});
  s["stop"]["max_time_s"] = 1.0;
  s["aero"].erase("reynolds_per_m");  // the default: the initial state's
  return s;
}

double us1976_reynolds(const flight::TrajectoryRow& r) {
  const atmosphere::State a = atmosphere::us1976(r.altitude_m);
  return a.density * r.speed_m_s / a.viscosity;
}

// The swallowed fraction the table assumes at `mach`: linear between its two Mach nodes.
double table_fraction(const FlightScenario& s, double reynolds, double mach, const std::vector<double>& nodes) {
  vehicle::FinModelOptions o;
  o.reynolds_per_metre = reynolds;
  const double f0 = vehicle::entropy_swallowed_fraction(*s.vehicle, o, nodes.front());
  const double f1 = vehicle::entropy_swallowed_fraction(*s.vehicle, o, nodes.back());
  return f0 + (mach - nodes.front()) / (nodes.back() - nodes.front()) * (f1 - f0);
}

// The cell of `column` in the first row of the flight's trajectory.csv.
std::string first_row_cell(const flight::FlightResult& f, const std::string& column) {
  std::ostringstream csv;
  write_trajectory_csv(csv, f);
  std::istringstream lines(csv.str());
  std::string header, row;
  std::getline(lines, header);
  std::getline(lines, row);
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::istringstream in(line + ",");
    for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
    return cells;
  };
  const std::vector<std::string> names = split(header), cells = split(row);
  EXPECT_EQ(names.size(), cells.size());
  const auto it = std::find(names.begin(), names.end(), column);
  EXPECT_NE(it, names.end()) << column;
  return it == names.end() ? "?" : cells.at(static_cast<std::size_t>(it - names.begin()));
}

TEST(FlightReynolds, RowsCarryTheFlightsReynoldsNumberAndTheTablesSwallowedFraction) {
  const FlightScenario s = parse_flight_scenario(four_fin_scenario());
  const flight::FlightResult f = fly_scenario(s);
  ASSERT_GT(f.rows.size(), 10u);
  for (const flight::TrajectoryRow& r : f.rows) EXPECT_NEAR(r.reynolds_per_m / us1976_reynolds(r), 1.0, 1e-9);
  // 80 km, 6000 m/s: rho 1.846e-5 kg/m3, mu 1.321e-5 Pa s (US 1976): ~8.4e3 per metre.
  const double re0 = f.rows.front().reynolds_per_m;
  EXPECT_NEAR(re0, 8.4e3, 0.2e3);
  const std::vector<double> nodes = table_mach_grid(s, *make_atmosphere(s.atmosphere));
  for (const flight::TrajectoryRow& r : {f.rows.front(), f.rows.back()}) {
    ASSERT_TRUE(r.entropy_swallowed_fraction.has_value());
    EXPECT_NEAR(*r.entropy_swallowed_fraction, table_fraction(s, re0, r.mach, nodes), 1e-12);
  }
  // The blunt nose (Rn 0.05 m) at Re_Rn ~ 420 has swallowed most of its layer by the base.
  EXPECT_GT(*f.rows.front().entropy_swallowed_fraction, 0.5);
  // The CSV prints both.
  EXPECT_NEAR(std::stod(first_row_cell(f, "reynolds_per_m")) / f.rows.front().reynolds_per_m, 1.0, 1e-9);  // 10 digits
  EXPECT_NEAR(std::stod(first_row_cell(f, "entropy_swallowed_fraction")), *f.rows.front().entropy_swallowed_fraction, 1e-9);
}

TEST(FlightReynolds, ScenarioReynoldsNumberSetsTheTablesEntropy) {
  // A Reynolds number of the descent's dense phase (1e7 per m) swallows far less of the layer:
  // the fin table is another one (other surface entropy), and the flight follows it.
  json j = four_fin_scenario();
  j["aero"]["reynolds_per_m"] = 1e7;
  const FlightScenario dense = parse_flight_scenario(j);
  const FlightScenario initial = parse_flight_scenario(four_fin_scenario());
  const flight::FlightResult a = fly_scenario(dense), b = fly_scenario(initial);
  EXPECT_LT(*a.rows.front().entropy_swallowed_fraction, 0.1);
  EXPECT_LT(*a.rows.front().entropy_swallowed_fraction, *b.rows.front().entropy_swallowed_fraction);
  EXPECT_NE(a.rows.back().fin_roll_coefficient, b.rows.back().fin_roll_coefficient);
  // The flight's own Reynolds number is the same in both (it is the air's, not the table's).
  EXPECT_EQ(a.rows.front().reynolds_per_m, b.rows.front().reynolds_per_m);
  j["aero"]["reynolds_per_m"] = -1.0;
  EXPECT_THROW(parse_flight_scenario(j), std::exception);
}

TEST(FlightReynolds, LinearAerodynamicsLeaveTheFractionEmpty) {
  std::ifstream in(test::source_path("configs/scenarios/linear-reentry-demo.json"));
  json j = json::parse(in);
  j["stop"]["max_time_s"] = 0.2;
  const flight::FlightResult f = fly_scenario(parse_flight_scenario(j));
  ASSERT_FALSE(f.rows.empty());
  EXPECT_FALSE(f.rows.front().entropy_swallowed_fraction.has_value());
  EXPECT_GT(f.rows.front().reynolds_per_m, 0.0);
  EXPECT_EQ(first_row_cell(f, "entropy_swallowed_fraction"), "");
}

}  // namespace
}  // namespace spinfin::studies
