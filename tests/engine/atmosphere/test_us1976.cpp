// U.S. Standard Atmosphere 1976 against its own printed tables and defining equations.
// Source: NOAA/NASA/USAF, "U.S. Standard Atmosphere, 1976", NOAA-S/T 76-1562 (NASA-TM-X-74335),
// U.S. Government Printing Office, Washington D.C., October 1976.
//  - Table I (geometric-altitude pages, document pp. 53-68): T (K), P (mb), rho (kg/m^3).
//  - Table III (document pp. 101-115): speed of sound and dynamic viscosity; it stops at 85.5 km.
//  - Part 1: Table 2 (constants), Table 4 (layers), Table 8 (M/M0, 80-86 km), eqs. 18-51.
// The printed tables were generated from the defining equations with the arithmetic of 1976 and
// differ from them by up to one unit in the last printed digit (e.g. 10 km: the equations give
// P = 264.999 mb, printed 2.6499e2), so pressures and densities are checked to one unit in the
// last printed digit (5 significant figures, 4 at 86 km) and temperatures to 0.001 K.
// The printed values were read from transcriptions of the page scans that give page numbers
// (nrdptel/hpr-sim validation/fixtures/atmosphere/ussa76-table-i.json and
// pandorobo11/aerophysics tests/reference_data/standard_atmosphere/official_1976.csv, which agree
// row for row), and every row below also agrees with our own evaluation of the defining
// equations in a separate script to the printed precision.
// Between 80 and 85.5 km the printed T is the molecular-scale temperature T_M (the tables leave
// out M/M0 there); at 86 km it is the kinetic T of the upper-atmosphere model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <limits>
#include <string>

#include "engine/atmosphere/us1976.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::atmosphere {
namespace {

// One unit in the last of `digits` significant figures of `printed`.
double last_digit_unit(double printed, int digits) {
  return std::pow(10.0, std::floor(std::log10(std::abs(printed))) - (digits - 1));
}

std::string at(const char* quantity, double z) {
  return std::string(quantity) + " at z = " + std::to_string(static_cast<int>(z)) + " m";
}

std::string reference(const char* table, int page) {
  return std::string("US Standard Atmosphere 1976 (NOAA-S/T 76-1562) ") + table + ", p. " +
         std::to_string(page);
}

void expect_printed(double actual, double printed, int digits, const std::string& quantity,
                    const std::string& ref) {
  EXPECT_VALIDATED(actual, printed, last_digit_unit(printed, digits), quantity, ref);
}

struct TableRow {
  double z;       // geometric altitude, m
  double t;       // K (printed to 3 decimals); NaN where not compared
  double p_mb;    // mb as printed (1 mb = 100 Pa)
  double rho;     // kg/m^3
  int rho_digits; // significant figures printed for rho
  int page;       // document page of Table I
};

constexpr double kNotCompared = std::numeric_limits<double>::quiet_NaN();

// Table I, geometric altitude. Rows span all seven layers of Table 4 (layer bases at 0, 11, 20,
// 32, 47, 51, 71 km' geopotential). Last field: document page.
const TableRow kTableI[] = {
    {0.0, 288.150, 1.01325e3, 1.2250e0, 5, 53},
    {1000.0, 281.651, 8.9876e2, 1.1117e0, 5, 53},
    {5000.0, 255.676, 5.4048e2, 7.3643e-1, 5, 55},
    {10000.0, 223.252, 2.6499e2, 4.1351e-1, 5, 57},
    {11000.0, 216.774, 2.2699e2, 3.6480e-1, 5, 59},
    {15000.0, 216.650, 1.2111e2, 1.9476e-1, 5, 59},
    {20000.0, 216.650, 5.5293e1, 8.8910e-2, 5, 61},
    {25000.0, 221.552, 2.5492e1, 4.0084e-2, 5, 61},
    {30000.0, 226.509, 1.1970e1, 1.8410e-2, 5, 63},
    {32000.0, 228.490, 8.8906e0, 1.3555e-2, 5, 63},
    {36000.0, 239.282, 4.9852e0, 7.2579e-3, 5, 63},
    {40000.0, 250.350, 2.8714e0, 3.9957e-3, 5, 65},
    {45000.0, 264.164, 1.4910e0, 1.9663e-3, 5, 65},
    {47000.0, 269.684, 1.1585e0, 1.4965e-3, 5, 65},  // just above the 47 km' base
    {47400.0, 270.650, 1.1022e0, 1.4187e-3, 5, 65},  // isothermal layer 47-51 km'
    {50000.0, 270.650, 7.9779e-1, 1.0269e-3, 5, 65},
    {51000.0, 270.650, 7.0458e-1, 9.0690e-4, 5, 65},  // still in the 47-51 km' layer
    {55000.0, 260.771, 4.2525e-1, 5.6810e-4, 5, 65},
    {60000.0, 247.021, 2.1958e-1, 3.0968e-4, 5, 67},
    {65000.0, 233.292, 1.0929e-1, 1.6321e-4, 5, 67},
    {70000.0, 219.585, 5.2209e-2, 8.2829e-5, 5, 67},
    {71000.0, 216.846, 4.4795e-2, 7.1966e-5, 5, 67},  // just below the 71 km' base
    {75000.0, 208.399, 2.3881e-2, 3.9921e-5, 5, 67},
    {80000.0, 198.639, 1.0524e-2, 1.8458e-5, 5, 67},  // M/M0 = 1 here, T = T_M
    // 85 km: printed T = 188.893 K is T_M (see the header); the kinetic T = T_M * 0.999694
    // (Table 8) = 188.835 K. T is checked at 86 km instead; P and rho do not depend on M/M0.
    {85000.0, kNotCompared, 4.4568e-3, 8.2196e-6, 5, 67},
    {86000.0, 186.87, 3.7338e-3, 6.958e-6, 4, 68},  // T printed to 2 decimals
};

TEST(Us1976, TableIGeometricAltitudes) {
  for (const TableRow& row : kTableI) {
    const State s = us1976(row.z);
    if (!std::isnan(row.t)) {
      const double t_resolution = row.z == 86000.0 ? 0.005 : 0.001;
      EXPECT_VALIDATED(s.temperature, row.t, t_resolution, at("T, K", row.z),
                       reference("Table I", row.page));
    }
    expect_printed(s.pressure, row.p_mb * 100.0, 5, at("P, Pa", row.z), reference("Table I", row.page));
    expect_printed(s.density, row.rho, row.rho_digits, at("rho, kg/m3", row.z),
                   reference("Table I", row.page));
  }
}

TEST(Us1976, TableIIISpeedOfSoundAndViscosity) {
  // Table III, geometric altitude: speed of sound printed to 0.01 m/s, dynamic viscosity to
  // 5 significant figures. Last field: document page.
  struct Row {
    double z, a, mu;
    int page;
  };
  const Row rows[] = {
      {0.0, 340.29, 1.7894e-5, 101},
      {5000.0, 320.55, 1.6282e-5, 103},
      {11000.0, 295.15, 1.4223e-5, 107},
      {20000.0, 295.07, 1.4216e-5, 109},
      {25000.0, 298.39, 1.4484e-5, 109},
      {32000.0, 303.02, 1.4859e-5, 111},
      {47000.0, 329.21, 1.6989e-5, 113},
      {51000.0, 329.80, 1.7037e-5, 113},
      {60000.0, 315.07, 1.5837e-5, 115},
      {71000.0, 295.20, 1.4227e-5, 115},
      {80000.0, 282.54, 1.3208e-5, 115},
  };
  for (const Row& r : rows) {
    const State s = us1976(r.z);
    EXPECT_VALIDATED(s.speed_of_sound, r.a, 0.01, at("speed of sound, m/s", r.z),
                     reference("Table III", r.page));
    expect_printed(s.viscosity, r.mu, 5, at("viscosity, Pa s", r.z), reference("Table III", r.page));
  }
  // Table 2 defining values, exactly.
  const State s0 = us1976(0.0);
  EXPECT_DOUBLE_EQ(s0.temperature, 288.15);
  EXPECT_DOUBLE_EQ(s0.pressure, 101325.0);
}

// Speed of sound and viscosity at altitude, by an independent second route: the defining
// equations (eq. 50: C = sqrt(gamma R* T_M / M0); eq. 51: mu = beta T^1.5 / (T + S)) applied
// to the printed Table I temperature (below 80 km T = T_M).
TEST(Us1976, SpeedOfSoundAndViscosityFromTableTemperature) {
  int evaluated = 0;
  for (const TableRow& row : kTableI) {
    if (std::isnan(row.t) || row.z > 80000.0) continue;
    ++evaluated;
    const State s = us1976(row.z);
    const double a = std::sqrt(1.4 * 8314.32 / 28.9644 * row.t);
    const double mu = 1.458e-6 * std::pow(row.t, 1.5) / (row.t + 110.4);
    // 0.001 K in T moves a by 2e-6 relative and mu by 4e-6.
    EXPECT_NEAR(s.speed_of_sound, a, 1e-5 * a) << row.z;
    EXPECT_NEAR(s.viscosity, mu, 1e-5 * mu) << row.z;
  }
  EXPECT_EQ(evaluated, 24);  // the 26 rows but 85 km (T not compared) and 86 km (above 80 km)
}

TEST(Us1976, MolecularWeightCorrectionAbove80km) {
  // At 86 km, T_M = 186.946 K (Table 4 layer 6: 214.65 K - 2.0 K/km' * (84.852 - 71) km'),
  // M/M0 = 0.999579 (Table 8), so the kinetic T = 186.867 K (eq. 21; Table I prints 186.87).
  // The speed of sound uses T_M: sqrt(1.4 * 287.0531 * 186.946) = 274.10 m/s (eq. 50; Table III
  // stops at 85.5 km; fluids 1.3.1 ATMOSPHERE_1976 gives 274.096 m/s, a software cross-check).
  const State s = us1976(86000.0);
  EXPECT_VALIDATED(s.temperature, 186.946 * 0.999579, 0.001, "T, K at z = 86000 m",
                   "US 1976 Table 4 T_M and Table 8 M/M0 (eq. 21)");
  EXPECT_VALIDATED(s.speed_of_sound, 274.10, 0.005, "speed of sound, m/s at z = 86000 m",
                   "US 1976 eq. 50 with T_M = 186.946 K");
  // The size of the correction quoted in the header: 0.042 % in T at 86 km.
  EXPECT_NEAR(1.0 - s.temperature / (s.speed_of_sound * s.speed_of_sound / (1.4 * 8314.32 / 28.9644)),
              1.0 - 0.999579, 1e-9);
  // Table 8 at 83 km: M/M0 = 0.999870; T_M from layer 6 by eq. 18.
  const double h83 = geopotential_altitude(83000.0);
  const double tm83 = 214.65 - 0.0020 * (h83 - 71000.0);
  EXPECT_NEAR(us1976(83000.0).temperature, tm83 * 0.999870, 1e-9);
}

// The geometric altitude of a geopotential altitude (inverse of eq. 18).
double geometric_of(double h) { return kUs1976EarthRadius * h / (kUs1976EarthRadius - h); }

TEST(Us1976, ContinuousAtLayerBoundaries) {
  // Table 4 bases, m'. Both sides evaluated 1 mm apart must agree to the change a 1 mm step
  // can make (dp/p = rho g dz / p ~ 2e-7, dT ~ 1e-5 K).
  for (double hb : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
    const double zb = geometric_of(hb);
    const State below = us1976(zb - 0.0005), above = us1976(zb + 0.0005);
    EXPECT_NEAR(below.temperature, above.temperature, 1e-5) << hb;
    EXPECT_NEAR(below.pressure, above.pressure, 1e-6 * below.pressure) << hb;
    EXPECT_NEAR(below.density, above.density, 1e-6 * below.density) << hb;
    EXPECT_NEAR(below.speed_of_sound, above.speed_of_sound, 1e-6 * below.speed_of_sound) << hb;
    EXPECT_NEAR(below.viscosity, above.viscosity, 1e-6 * below.viscosity) << hb;
  }
  // The M/M0 table joins at 80 km without a step.
  EXPECT_NEAR(us1976(79999.9995).temperature, us1976(80000.0005).temperature, 1e-5);
}

TEST(Us1976, LapseRatesOfTable4) {
  // Within each layer T_M is linear in geopotential altitude with the Table 4 gradient
  // (below 80 km T = T_M). Slope measured across the middle of each layer.
  const double base[] = {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0};
  const double top[] = {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 79000.0};
  const double lapse[] = {-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3};
  for (int i = 0; i < 7; ++i) {
    const double h1 = base[i] + 0.25 * (top[i] - base[i]), h2 = base[i] + 0.75 * (top[i] - base[i]);
    const double slope =
        (us1976(geometric_of(h2)).temperature - us1976(geometric_of(h1)).temperature) / (h2 - h1);
    EXPECT_NEAR(slope, lapse[i], 1e-9) << "layer " << i;
  }
}

TEST(Us1976, HydrostaticEquilibrium) {
  // The standard's defining law: dP/dz = -rho g(z), g = g0 (r0 / (r0 + z))^2 (eqs. 17, 31).
  // Central difference over 2 m: truncation error ~ (1 m)^2 / H_scale^2 ~ 1e-8.
  for (double z : {500.0, 8000.0, 15000.0, 26000.0, 40000.0, 49000.0, 60000.0, 75000.0, 84000.0}) {
    const double dpdz = (us1976(z + 1.0).pressure - us1976(z - 1.0).pressure) / 2.0;
    const double g = kUs1976G0 * std::pow(kUs1976EarthRadius / (kUs1976EarthRadius + z), 2);
    const State s = us1976(z);
    EXPECT_NEAR(dpdz, -s.density * g, 1e-6 * s.density * g) << z;
  }
}

TEST(Us1976, OutsideTheRangeThrowsNamingValueAndRange) {
  EXPECT_NO_THROW(us1976(0.0));
  EXPECT_NO_THROW(us1976(86000.0));
  for (double z : {-0.001, -1000.0, 86000.001, 1.0e6, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(us1976(z), std::out_of_range) << z;
  }
  try {
    us1976(90000.0);
    FAIL() << "no exception";
  } catch (const std::out_of_range& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("90000"), std::string::npos) << what;
    EXPECT_NE(what.find("[0, 86000]"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace spinfin::atmosphere

namespace spinfin::atmosphere {
namespace {

// us1976_tabulated (the flight's atmosphere: pressure from a Hermite table) against us1976 (the
// standard's formulas, the second method): pressure and density within 1e-11 relative over the
// whole range, densest around the layer bases (nodes) and between nodes; speed of sound,
// temperature and viscosity the same bits; the same range check. A table without the
// hydrostatic slopes (linear between 25 m' nodes) would be off by ~1e-6, a node off by one
// by ~3e-3.
TEST(Us1976, TabulatedPressureIsTheStandardsToOnePartIn1e11) {
  std::vector<double> z;
  for (int k = 0; k <= 86000; k += 7) z.push_back(k + 0.37 * (k % 5));
  for (const double h : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0})
    for (const double d : {-1e-3, 0.0, 1e-3, 12.5})
      z.push_back(std::min(86000.0, kUs1976EarthRadius * (h + d) / (kUs1976EarthRadius - (h + d))));
  z.push_back(0.0);
  z.push_back(86000.0);
  double worst_p = 0.0, worst_rho = 0.0;
  for (const double x : z) {
    const State a = us1976(x), b = us1976_tabulated(x);
    worst_p = std::max(worst_p, std::abs(b.pressure / a.pressure - 1.0));
    worst_rho = std::max(worst_rho, std::abs(b.density / a.density - 1.0));
    ASSERT_EQ(b.speed_of_sound, a.speed_of_sound) << x;
    ASSERT_EQ(b.temperature, a.temperature) << x;
    ASSERT_EQ(b.viscosity, a.viscosity) << x;
  }
  EXPECT_LT(worst_p, 1e-11);
  EXPECT_LT(worst_rho, 1e-11);
  EXPECT_THROW(us1976_tabulated(86000.5), std::out_of_range);
  EXPECT_THROW(us1976_tabulated(-1.0), std::out_of_range);
}

}  // namespace
}  // namespace spinfin::atmosphere
