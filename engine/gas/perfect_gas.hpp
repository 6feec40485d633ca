#pragma once
// Calorically perfect gas: the ratio of specific heats is the only property the gas-dynamic
// relations need (they divide by gamma - 1).
#include <stdexcept>
#include <string>

namespace spinfin::gas {

// Air below ~800 K: the default gas of every command, study kind and model.
inline constexpr double kAirGamma = 1.4;

struct PerfectGas {
  double gamma = kAirGamma;  // ratio of specific heats cp/cv
};

// The domain of the perfect-gas solvers (gas, body, fins), checked by require_valid and
// require_supersonic and declared by every command and study kind. Inside it every relation
// stays within double range: a sweep of shock, expansion, cone, crossflow and body over gamma
// 1.01-5/3 and Mach 1 + 1e-8 to 100 gives finite results (tests/engine/gas/test_gas_domain.cpp).
// Beyond it powers such as (1 + (gamma - 1)/2 M^2)^(gamma/(gamma - 1)) overflow (gamma 1.001 at
// Mach 100: results were NaN with status ok) or a leeward expansion underflows to vacuum
// (Mach 1000); the perfect gas itself stops describing air long before (dissociation ~ Mach 7).
inline constexpr double kMinGamma = 1.01;
inline constexpr double kMaxGamma = 5.0 / 3.0;
inline constexpr double kMaxMach = 100.0;
// The lowest free-stream Mach of the conical solvers (Taylor-Maccoll searches shock angles up to
// 1e-4 rad short of normal, so the Mach angle must be below that); shocks and expansions go to 1.
inline constexpr double kMinMach = 1.0 + 1e-8;

// Throws std::invalid_argument unless gamma is in [kMinGamma, kMaxGamma].
void require_valid(const PerfectGas& gas);

// Throws std::invalid_argument unless mach is in (1, kMaxMach] (`what` names the caller).
void require_supersonic(double mach, const char* what);

}  // namespace spinfin::gas
