#include "tools/fuzz/cli_mutator.hpp"

#include <array>
#include <cmath>

#include "engine/core/number_text.hpp"
#include "tools/fuzz/json_mutator.hpp"

namespace spinfin::fuzz {

namespace {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Every bit of the double reaches the command.
std::string number_text(double x) { return exact_number(x); }

std::string option_value(const NumericOption& o, std::mt19937_64& rng) {
  const double lo = o.lo, hi = std::isfinite(o.hi) ? o.hi : 1e12;
  switch (pick(rng, 10)) {
    case 0: case 1: case 2: return number_text(lo + (hi - lo) * uniform01(rng));
    case 3: return number_text(lo + std::pow(10.0, -1.0 - 15.0 * uniform01(rng)) * (hi - lo));   // just above lo
    case 4: return number_text(hi - std::pow(10.0, -1.0 - 15.0 * uniform01(rng)) * (hi - lo));   // just below hi
    case 5: return number_text(std::pow(10.0, -12.0 + 12.0 * uniform01(rng)) * (hi - lo) + lo);   // log-spread
    case 6: return number_text(pick(rng, 2) ? lo : hi);
    case 7: return number_text(1.0 + std::pow(10.0, -15.0 + 14.0 * uniform01(rng)));  // a hair past 1
    case 8: {  // outside the range
      static const std::array<double, 6> far{-1.0, 1e308, -1e308, 5e-324, 1e16, -0.0};
      return number_text(pick(rng, 2) ? far[pick(rng, far.size())] : hi * 1.5 + 1.0);
    }
    default: {
      static const std::array<const char*, 7> junk{"nan", "inf", "-inf", "1e999", "''", "abc", "0x1p-1074"};
      return junk[pick(rng, junk.size())];
    }
  }
}

}  // namespace

std::vector<CommandSeed> command_seeds(const std::string& source_dir) {
  const double kMachLo = 1.00000001, kGammaLo = 1.01, kGammaHi = 5.0 / 3.0;
  const std::string vehicles = source_dir + "/configs/vehicles/";
  return {
      {"shock", {{"--mach", kMachLo, 100}, {"--gamma", kGammaLo, kGammaHi}, {"--deflection", 0, 89.999999}}},
      {"expansion", {{"--mach", 1, 100}, {"--gamma", kGammaLo, kGammaHi}, {"--turn", 0, 180}}},
      {"cone", {{"--mach", kMachLo, 100}, {"--gamma", kGammaLo, kGammaHi}, {"--half-angle", 0, 89.999999}}},
      {"atmosphere", {{"--altitude-m", 0, 86000}}},
      {"crossflow",
       {{"--mach", kMachLo, 100}, {"--half-angle", 1e-6, 89.999999}, {"--bluntness", 0, 0.999999},
        {"--alpha", 0, 89.999999}, {"--gamma", kGammaLo, kGammaHi}, {"--decay-start-deg", 1e-6, 180}}},
      {"body",
       {{"--mach", kMachLo, 100}, {"--half-angle", 1e-6, 89.999999}, {"--bluntness", 0, 0.999999},
        {"--alpha", 0, 89.999999}, {"--gamma", kGammaLo, kGammaHi}}},
      {"fins --vehicle " + vehicles + "rvrtv.json",
       {{"--mach", kMachLo, 100}, {"--alpha", 0, 60}, {"--cant", -30, 30}, {"--roll", -360, 360}}},
      {"fins --vehicle " + vehicles + "paper-blunt-two-fin.json",
       {{"--mach", kMachLo, 100}, {"--alpha", 0, 60}, {"--cant", -30, 30}, {"--roll", -360, 360}}},
  };
}

std::string mutate_command(const CommandSeed& seed, std::mt19937_64& rng) {
  std::string args = seed.words;
  for (const NumericOption& o : seed.options) {
    // Now and then an option is left out: the required ones must be asked for, the others default.
    if (pick(rng, 12) == 0) continue;
    args += " " + o.name + " " + option_value(o, rng);
  }
  return args;
}

}  // namespace spinfin::fuzz
