#include "engine/gas/perfect_gas.hpp"

#include <cmath>
#include <cstdio>

namespace spinfin::gas {

namespace {
std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
}  // namespace

void require_valid(const PerfectGas& gas) {
  if (!(gas.gamma >= kMinGamma && gas.gamma <= kMaxGamma))
    throw std::invalid_argument("gamma = " + number(gas.gamma) + " is outside the perfect-gas solvers' range [1.01, 5/3]");
}

void require_supersonic(double mach, const char* what) {
  if (!std::isfinite(mach) || mach <= 1.0)
    throw std::invalid_argument(std::string(what) + ": Mach " + number(mach) + " is not supersonic (> 1)");
  if (mach > kMaxMach)
    throw std::invalid_argument(std::string(what) + ": Mach " + number(mach) + " is above " + number(kMaxMach) +
                                ", the perfect-gas solvers' range");
}

}  // namespace spinfin::gas
