#pragma once
// US Standard Atmosphere 1976 (engine/atmosphere/us1976.hpp) as a flight Atmosphere, extended
// to the whole trajectory:
//  * 0 .. 86 km: the standard itself, its pressure from the Hermite table of
//    atmosphere::us1976_tabulated (within 1e-11 of eqs. 33a/33b; no pow per right-hand side).
//  * above 86 km: isothermal continuation of the 86 km state, p and rho ~ exp(-(z - 86 km) / H),
//    H = R* T_M(86 km) / (M0 g(86 km)) = 5.63 km; speed of sound held. At 100 km this gives
//    rho = 5.8e-7 kg/m3 against the standard's 5.60e-7 (Table I): +3%, where q is ~1e-4 of its
//    peak on a re-entry. Documented approximation, not the 1976 upper atmosphere. Viscosity
//    (a function of temperature only) held too.
//  * below 0 m: sea-level values (only reached inside the step that locates ground impact).
#include "engine/flight/atmosphere_model.hpp"

namespace spinfin::flight {

class Us1976Atmosphere final : public Atmosphere {
 public:
  Us1976Atmosphere();
  AtmosphereSample sample(double altitude_m) const override;
  double scale_height_above_top_m() const { return scale_height_; }

 private:
  AtmosphereSample top_;
  double scale_height_;
};

}  // namespace spinfin::flight
