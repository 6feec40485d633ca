#include "engine/flight/us1976_atmosphere.hpp"

#include <algorithm>
#include <cmath>

#include "engine/atmosphere/us1976.hpp"

namespace spinfin::flight {

namespace {
AtmosphereSample from(const atmosphere::State& s) {
  return {s.density, s.pressure, s.speed_of_sound, s.viscosity};
}
}  // namespace

Us1976Atmosphere::Us1976Atmosphere()
    : top_(from(atmosphere::us1976(atmosphere::kUs1976MaxAltitude))) {
  // Hydrostatic scale height from the top state: H = p / (rho g) with g at 86 km (inverse square
  // from r0 of the standard) - equal to R* T_M / (M0 g) since p = rho R* T_M / M0.
  const double r0 = atmosphere::kUs1976EarthRadius;
  const double f = r0 / (r0 + atmosphere::kUs1976MaxAltitude);
  const double g = atmosphere::kUs1976G0 * f * f;
  scale_height_ = top_.pressure_Pa / (top_.density_kg_m3 * g);
}

AtmosphereSample Us1976Atmosphere::sample(double altitude_m) const {
  if (altitude_m > atmosphere::kUs1976MaxAltitude) {
    const double e = std::exp(-(altitude_m - atmosphere::kUs1976MaxAltitude) / scale_height_);
    return {top_.density_kg_m3 * e, top_.pressure_Pa * e, top_.speed_of_sound_m_s, top_.viscosity_Pa_s};
  }
  return from(atmosphere::us1976_tabulated(std::max(altitude_m, atmosphere::kUs1976MinAltitude)));
}

}  // namespace spinfin::flight
