#include "engine/gas/perfect_gas.hpp"

#include <cmath>

#include "engine/core/number_text.hpp"

namespace spinfin::gas {

void require_valid(const PerfectGas& gas) {
  if (!(gas.gamma >= kMinGamma && gas.gamma <= kMaxGamma))
    throw std::invalid_argument("gamma = " + exact_number(gas.gamma) + " is outside the perfect-gas solvers' range [1.01, 5/3]");
}

void require_supersonic(double mach, const char* what) {
  if (!std::isfinite(mach) || mach <= 1.0)
    throw std::invalid_argument(std::string(what) + ": Mach " + exact_number(mach) + " is not supersonic (> 1)");
  if (mach > kMaxMach)
    throw std::invalid_argument(std::string(what) + ": Mach " + exact_number(mach) + " is above " + exact_number(kMaxMach) +
                                ", the perfect-gas solvers' range");
}

}  // namespace spinfin::gas
