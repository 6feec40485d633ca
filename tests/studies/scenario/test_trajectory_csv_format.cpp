// The number text of trajectory.csv is a contract (plots, users' scripts and byte-for-byte
// comparisons of runs read it): every cell is printf's %.10g. Expected lines below were produced
// by Python's '%.10g' operator (the C printf format, an independent implementation) on the same
// doubles, so a change of precision, of fixed/scientific switching, of the -0 sign, of an empty
// cell or of a column's order fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "studies/scenario/flight_output.hpp"

namespace spinfin::studies {
namespace {

flight::TrajectoryRow awkward_row() {
  flight::TrajectoryRow w;
  w.time_s = 0.0;
  w.altitude_m = 123456.789012345;  // rounded to 10 significant digits
  w.downrange_m = 1e-7;             // two-digit exponent
  w.speed_m_s = 12345678901.5;      // 11 digits: scientific
  w.flight_path_angle = -0.3;       // radians -> degrees at the edge
  w.mach = 2.0 / 3.0;
  w.dynamic_pressure_Pa = 1e21;
  w.alpha_total = 0.05;
  w.roll_orientation = 3.0;
  w.body_rates = {12.5, -0.0, 1e-300};  // -0 keeps its sign; a subnormal-range degree value
  w.omega_n = 100.0;
  w.critical_spin = 1234567890.0;  // 10 digits: still fixed
  w.spin_over_omega_n = 0.0001;    // fixed down to 1e-4
  w.spin_over_critical = 1e-5;     // scientific below
  w.cant = 0.001;
  w.cant_command = -0.002;
  w.spin_command = 6.0;
  w.fin_roll_coefficient = -1.5e-3;
  w.fin_normal_force_N = 987.654321;
  w.reynolds_per_m = 2.5e6;
  w.roll_damping = -0.25;
  w.pitch_damping = -123.456789012;
  return w;
}

TEST(TrajectoryCsvFormat, CellsArePrintfTenSignificantDigits) {
  flight::FlightResult r;
  r.rows.push_back(awkward_row());  // linear aerodynamics (no entropy fraction), outside the band
  flight::TrajectoryRow w = awkward_row();
  w.time_s = 0.005;
  w.altitude_m = -0.0;
  w.status = Status::outside_table;
  w.entropy_swallowed_fraction = 0.375;
  w.roll_balance = {true, 1.0 / 3.0, -2e-9, 7.0};
  r.rows.push_back(w);

  const std::string csv = trajectory_csv(r);
  const std::size_t header_end = csv.find('\n');
  ASSERT_NE(header_end, std::string::npos);
  EXPECT_EQ(csv.substr(0, csv.find(',')), "time_s");
  EXPECT_EQ(csv.substr(header_end + 1),
            "0,123456.789,1e-07,1.23456789e+10,-17.18873385,0.6666666667,1e+21,2.864788976,171.8873385,"
            "716.1972439,-0,5.729577951e-299,1.989436789,100,1234567890,0.0001,1e-05,0.05729577951,"
            "-0.114591559,0.9549296586,-0.0015,987.654321,ok,15.91549431,2500000,,"
            "-0.25,-123.456789,,,\n"
            "0.005,-0,1e-07,1.23456789e+10,-17.18873385,0.6666666667,1e+21,2.864788976,171.8873385,"
            "716.1972439,-0,5.729577951e-299,1.989436789,100,1234567890,0.0001,1e-05,0.05729577951,"
            "-0.114591559,0.9549296586,-0.0015,987.654321,outside_table,15.91549431,"
            "2500000,0.375,-0.25,-123.456789,0.3333333333,-2e-09,7\n");

  // The stream overload writes the same text.
  std::ostringstream stream;
  write_trajectory_csv(stream, r);
  EXPECT_EQ(stream.str(), csv);

  // Every line has the header's number of cells (31 columns: no column twice under two names).
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);)
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 30) << line;
}

// The text is built in pieces of rows: it is each row's own line (a row formatted alone) in row
// order. A row lost, repeated or torn at a piece boundary, or a lost last piece, fails. (The
// file written while the flight runs: tests/studies/scenario/test_flight_output_stream.cpp.)
TEST(TrajectoryCsvFormat, PiecesAreTheRowsInOrder) {
  flight::FlightResult r;
  for (int k = 0; k < 1000; ++k) {  // several pieces and a partial last one
    flight::TrajectoryRow w = awkward_row();
    w.time_s = 0.005 * k;
    w.altitude_m = 80000.0 - 13.7 * k;
    w.mach = 20.0 - 1e-3 * k * k / 7.0;
    w.roll_balance = {k % 3 == 0, 0.1 * k, -1e-3 * k, 2.0};
    r.rows.push_back(w);
  }
  const std::string text = trajectory_csv(r);
  std::string expected(text.substr(0, text.find('\n') + 1));  // the header
  for (const flight::TrajectoryRow& w : r.rows) {
    flight::FlightResult one;
    one.rows = {w};
    const std::string alone = trajectory_csv(one);
    expected += alone.substr(alone.find('\n') + 1);
  }
  EXPECT_EQ(text, expected);
}

}  // namespace
}  // namespace spinfin::studies
