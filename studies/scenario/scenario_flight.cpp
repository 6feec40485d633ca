#include "studies/scenario/scenario_flight.hpp"

#include "engine/flight/fly.hpp"

namespace spinfin::studies {

flight::FlightResult fly_scenario(const FlightScenario& s, SharedCache* shared) {
  const auto atmosphere = make_atmosphere(s.atmosphere);
  const auto aero = make_aero(s, "", 0, shared);
  return flight::fly(s.config, *aero, *atmosphere);
}

}  // namespace spinfin::studies
