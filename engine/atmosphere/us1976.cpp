#include "engine/atmosphere/us1976.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

namespace spinfin::atmosphere {
namespace {

constexpr int kLayers = 7;

// Table 4 of the standard: base geopotential altitude H_b (m') and molecular-scale temperature
// gradient L_M,b (K/m') of each layer; the eighth base is the top, 84852 m' (86 km geometric).
constexpr std::array<double, kLayers + 1> kBaseAltitude = {0.0,     11000.0, 20000.0, 32000.0,
                                                           47000.0, 51000.0, 71000.0, 84852.0};
constexpr std::array<double, kLayers> kLapseRate = {-0.0065, 0.0, 0.0010, 0.0028,
                                                    0.0,     -0.0028, -0.0020};
constexpr double kSeaLevelTemperature = 288.15;  // K (Table 2)
constexpr double kSeaLevelPressure = 101325.0;   // Pa (Table 2)

// g0 M0 / R*, K/m': the hydrostatic constant of eqs. 33a/33b.
constexpr double kHydrostatic = kUs1976G0 * kUs1976MolarMass0 / kUs1976GasConstant;

// Base temperature and pressure of each layer, propagated once from sea level with the same
// layer formulas used per call, so the profile is continuous at every boundary by construction.
struct LayerBases {
  std::array<double, kLayers> temperature{};
  std::array<double, kLayers> pressure{};
  std::array<double, kLayers> exponent{};  // g0 M0 / (R* L): the power law of eq. 33a
};

LayerBases make_layer_bases() {
  LayerBases b;
  double t = kSeaLevelTemperature, p = kSeaLevelPressure;
  for (int i = 0; i < kLayers; ++i) {
    b.temperature[i] = t;
    b.pressure[i] = p;
    b.exponent[i] = kLapseRate[i] != 0.0 ? kHydrostatic / kLapseRate[i] : 0.0;
    const double dh = kBaseAltitude[i + 1] - kBaseAltitude[i];
    if (kLapseRate[i] == 0.0) {
      p *= std::exp(-kHydrostatic * dh / t);
    } else {
      const double t_top = t + kLapseRate[i] * dh;
      p *= std::pow(t / t_top, b.exponent[i]);
      t = t_top;
    }
  }
  return b;
}

const LayerBases& layer_bases() {
  static const LayerBases bases = make_layer_bases();
  return bases;
}

// Table 8: M/M0 from 80 to 86 km geometric in 0.5 km steps (1 below 80 km).
constexpr double kMolecularWeightStart = 80000.0;  // m, geometric
constexpr double kMolecularWeightStep = 500.0;     // m
constexpr std::array<double, 13> kMolecularWeightRatio = {
    1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
    0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579};

double molecular_weight_ratio(double z) {
  if (z <= kMolecularWeightStart) return 1.0;
  const double x = (z - kMolecularWeightStart) / kMolecularWeightStep;
  const int i = std::min(static_cast<int>(x), static_cast<int>(kMolecularWeightRatio.size()) - 2);
  const double f = x - i;
  return kMolecularWeightRatio[i] + f * (kMolecularWeightRatio[i + 1] - kMolecularWeightRatio[i]);
}

std::string shortest(double x) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), res.ptr);
}

}  // namespace

namespace {

void require_in_range(double altitude_m) {
  // Written so that NaN fails the test too.
  if (!(altitude_m >= kUs1976MinAltitude && altitude_m <= kUs1976MaxAltitude))
    throw std::out_of_range("US Standard Atmosphere 1976: altitude " + shortest(altitude_m) +
                            " m is outside the valid range [0, 86000] m (geometric)");
}

// The layer of geopotential altitude h (a base belongs to the layer below it) and T_M there.
// H(86000 m) = 84852.046 m', 5 cm above the tabulated top base 84852 m' (the standard's "86 km"
// is a rounded equivalence); the top layer's formula covers that sliver.
int layer_of(double h) {
  int i = 0;
  while (i < kLayers - 1 && h > kBaseAltitude[i + 1]) ++i;
  return i;
}
double molecular_temperature(int layer, double h) {
  return layer_bases().temperature[layer] + kLapseRate[layer] * (h - kBaseAltitude[layer]);
}

// Eqs. 33a / 33b.
double exact_pressure(int layer, double h, double t_molecular) {
  const LayerBases& b = layer_bases();
  const double dh = h - kBaseAltitude[layer];
  if (kLapseRate[layer] == 0.0) return b.pressure[layer] * std::exp(-kHydrostatic * dh / b.temperature[layer]);
  return b.pressure[layer] * std::pow(b.temperature[layer] / t_molecular, b.exponent[layer]);
}

// Everything but the pressure follows from T_M (and M/M0 above 80 km): eqs. 42, 50, 21, 51.
State state_at(double altitude_m, double t_molecular, double pressure) {
  State s;
  s.pressure = pressure;
  s.density = pressure * kUs1976MolarMass0 / (kUs1976GasConstant * t_molecular);         // eq. 42
  s.speed_of_sound = std::sqrt(kUs1976Gamma * kUs1976GasConstant * t_molecular / kUs1976MolarMass0);  // eq. 50
  s.temperature = t_molecular * molecular_weight_ratio(altitude_m);  // eq. 21
  s.viscosity = kSutherlandBeta * s.temperature * std::sqrt(s.temperature) /
                (s.temperature + kSutherlandS);  // eq. 51
  return s;
}

// Pressure and its geopotential slope dp/dH = -p g0 M0 / (R* T_M) (the hydrostatic equation)
// at nodes kPressureStep apart from sea level to past the top; every layer base is a node.
constexpr double kPressureStep = 25.0;  // m'
struct PressureTable {
  std::vector<double> pressure, slope;
};
const PressureTable& pressure_table() {
  static const PressureTable table = [] {
    PressureTable t;
    const int n = static_cast<int>(std::ceil(geopotential_altitude(kUs1976MaxAltitude) / kPressureStep)) + 2;
    for (int j = 0; j < n; ++j) {
      const double h = kPressureStep * j;
      const int layer = layer_of(h);
      const double tm = molecular_temperature(layer, h);
      const double p = exact_pressure(layer, h, tm);
      t.pressure.push_back(p);
      t.slope.push_back(-p * kHydrostatic / tm);
    }
    return t;
  }();
  return table;
}

}  // namespace

State us1976(double altitude_m) {
  require_in_range(altitude_m);
  const double h = geopotential_altitude(altitude_m);
  const int layer = layer_of(h);
  const double tm = molecular_temperature(layer, h);
  return state_at(altitude_m, tm, exact_pressure(layer, h, tm));
}

State us1976_tabulated(double altitude_m) {
  require_in_range(altitude_m);
  const double h = geopotential_altitude(altitude_m);
  const int layer = layer_of(h);
  const double tm = molecular_temperature(layer, h);
  const PressureTable& t = pressure_table();
  const std::size_t j = std::min(static_cast<std::size_t>(h / kPressureStep), t.pressure.size() - 2);
  const double u = h / kPressureStep - static_cast<double>(j), u2 = u * u, u3 = u2 * u;
  const double pressure = (2 * u3 - 3 * u2 + 1) * t.pressure[j] + (u3 - 2 * u2 + u) * kPressureStep * t.slope[j] +
                          (-2 * u3 + 3 * u2) * t.pressure[j + 1] + (u3 - u2) * kPressureStep * t.slope[j + 1];
  return state_at(altitude_m, tm, pressure);
}

}  // namespace spinfin::atmosphere
