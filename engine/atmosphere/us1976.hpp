#pragma once
// U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, NASA-TM-X-74335), lower part: the seven
// geopotential layers of Table 4 from sea level to 84.852 km' geopotential = 86 km geometric.
//
// Valid range: geometric altitude 0 <= z <= 86000 m. Outside it (or NaN) us1976() throws
// std::out_of_range naming the value and the range; no extrapolation, no silent NaN.
//
// Cost: no allocation, no iteration; one pow/exp (us1976_tabulated: a table), one sqrt and a few divisions per call
// (see BM_Atmosphere in tools/bench/bench_atmosphere.cpp). Safe to call from a 6-DOF RHS and
// from several threads at once (the only shared data are constants built once).
#include <stdexcept>

namespace spinfin::atmosphere {

inline constexpr double kUs1976MinAltitude = 0.0;      // m, geometric
inline constexpr double kUs1976MaxAltitude = 86000.0;  // m, geometric (= 84852.0 m' geopotential)

// Defining constants of the 1976 standard (Part 1, Table 2 and section 1.2).
inline constexpr double kUs1976EarthRadius = 6356766.0;  // r0, m: geometric -> geopotential
inline constexpr double kUs1976G0 = 9.80665;             // g0, m/s^2
inline constexpr double kUs1976GasConstant = 8314.32;    // R*, J/(kmol K)
inline constexpr double kUs1976MolarMass0 = 28.9644;     // M0, kg/kmol (sea-level air)
inline constexpr double kUs1976Gamma = 1.40;             // ratio of specific heats
inline constexpr double kSutherlandBeta = 1.458e-6;      // beta, kg/(s m K^1/2)
inline constexpr double kSutherlandS = 110.4;            // S, K

struct State {
  double temperature = 0.0;     // K, kinetic temperature T (= T_M * M/M0, see below)
  double pressure = 0.0;        // Pa
  double density = 0.0;         // kg/m^3
  double speed_of_sound = 0.0;  // m/s
  double viscosity = 0.0;       // Pa s, dynamic (Sutherland, from the kinetic temperature)
};

// The standard atmosphere at geometric altitude `altitude_m`.
//
// Pressure follows from hydrostatics in the molecular-scale temperature T_M, which is linear in
// geopotential altitude within each layer (eqs. 33a/33b). Density rho = p M0 / (R* T_M)
// (eq. 42) and speed of sound sqrt(gamma R* T_M / M0) (eq. 50) need T_M only. Between 80 and
// 86 km the mean molecular weight M drops below M0 (dissociation of O2); the standard gives
// M/M0 in Table 8 (1.000000 at 80 km ... 0.999579 at 86 km) and the kinetic temperature is
// T = T_M M/M0 (eq. 21). We apply it (linear interpolation in Table 8, 0.5 km steps), so the
// reported temperature is the kinetic one: at 86 km T = 186.867 K while T_M = 186.946 K, a
// 0.042 % (0.079 K) difference; it enters the viscosity (eq. 51) only, by at most 0.037 %.
// Note for table comparisons: Table I prints T_M in its T column from 80 to 85.5 km (it leaves
// out M/M0 there), so our kinetic T is below the printed value there by up to 0.036 %.
// Throws std::out_of_range outside [0, 86000] m.
State us1976(double altitude_m);

// us1976 with the pressure of eqs. 33a/33b from a cubic Hermite table in geopotential altitude
// (nodes 25 m' apart, every layer base a node, slopes from the hydrostatic equation dp/dH =
// -p g0 M0 / (R* T_M)): no pow or exp per call, for the flight's right-hand side. Pressure and
// density within 1e-11 (relative) of us1976, the rest the same bits
// (tests/engine/atmosphere/test_us1976.cpp). The same range and errors.
State us1976_tabulated(double altitude_m);

// Geopotential altitude H (m') of geometric altitude z (m): H = r0 z / (r0 + z) (eq. 18).
constexpr double geopotential_altitude(double geometric_m) {
  return kUs1976EarthRadius * geometric_m / (kUs1976EarthRadius + geometric_m);
}

}  // namespace spinfin::atmosphere
