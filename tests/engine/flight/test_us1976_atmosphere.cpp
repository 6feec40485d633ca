// The US 1976 adapter for flight: the standard inside its range, a continuous, documented
// extension outside it.
#include <gtest/gtest.h>

#include "engine/atmosphere/us1976.hpp"
#include "engine/flight/us1976_atmosphere.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::flight {
namespace {

TEST(FlightUs1976Atmosphere, StandardInsideExtensionOutside) {
  const Us1976Atmosphere air;
  // Inside 0..86 km it is the engine's US 1976 with the tabulated pressure: those bits, and the
  // standard's formulas to 1e-11 (tests/engine/atmosphere/test_us1976.cpp).
  const atmosphere::State t = atmosphere::us1976_tabulated(30000.0), s = atmosphere::us1976(30000.0);
  EXPECT_EQ(air.sample(30000.0).density_kg_m3, t.density);
  EXPECT_EQ(air.sample(30000.0).pressure_Pa, t.pressure);
  EXPECT_NEAR(air.sample(30000.0).density_kg_m3, s.density, 1e-11 * s.density);
  EXPECT_EQ(air.sample(30000.0).speed_of_sound_m_s, s.speed_of_sound);
  // Continuous at the top (86 km) and below ground (sea level held).
  EXPECT_NEAR(air.sample(86000.0 + 1e-6).density_kg_m3 / air.sample(86000.0).density_kg_m3, 1.0,
              1e-9);
  EXPECT_DOUBLE_EQ(air.sample(-5.0).pressure_Pa, atmosphere::us1976(0.0).pressure);
  // Scale height R* T_M / (M0 g): 8314.32 * 186.946 / (28.9644 * 9.5396) = 5625 m (US 1976
  // Table 2 constants, T_M(86 km) from Table 4, g from the inverse-square law with r0).
  EXPECT_NEAR(air.scale_height_above_top_m(), 5625.0, 5.0);
  // At 100 km the standard (Table I) gives rho = 5.604e-7 kg/m3; the isothermal
  // extension is within its documented +5%.
  EXPECT_VALIDATED(air.sample(100000.0).density_kg_m3, 5.604e-7, 0.05 * 5.604e-7,
                   "rho at 100 km, isothermal extension above 86 km",
                   "US Standard Atmosphere 1976 Table I");
}

TEST(FlightUs1976Atmosphere, ViscosityForTheReynoldsNumber) {
  // The adapter carries the standard's viscosity (eq. 51), held above 86 km (temperature held).
  const Us1976Atmosphere air;
  EXPECT_DOUBLE_EQ(air_viscosity(air.sample(30000.0)), atmosphere::us1976(30000.0).viscosity);
  EXPECT_DOUBLE_EQ(air_viscosity(air.sample(120000.0)), atmosphere::us1976(86000.0).viscosity);
  // Models without a temperature: Sutherland at T = a^2 / (gamma R). Sea level, a = 340.294 m/s
  // (T = 288.15 K): mu = 1.7894e-5 Pa s.
  const AtmosphereSample sea{1.225, 101325.0, 340.294};
  EXPECT_VALIDATED(air_viscosity(sea), 1.7894e-5, 2e-4 * 1.7894e-5, "sea-level viscosity from the speed of sound (Sutherland)",
                   "US Standard Atmosphere 1976 Table I (sea level)");
  // 20 km, a = 295.07 m/s (T = 216.65 K): 1.4216e-5 Pa s.
  EXPECT_VALIDATED(air_viscosity(AtmosphereSample{0.08891, 5474.9, 295.07}), 1.4216e-5, 2e-4 * 1.4216e-5,
                   "20 km viscosity from the speed of sound (Sutherland)", "US Standard Atmosphere 1976 Table I (20 km)");
  const AtmosphereSample given{1.0, 1e5, 300.0, 2e-5};
  EXPECT_EQ(air_viscosity(given), 2e-5);
}

}  // namespace
}  // namespace spinfin::flight
