#pragma once
// Command lines for the one-point commands with their numeric options drawn where the solvers
// broke before (issue 11): inside the accepted range but next to its bounds, tiny and huge
// magnitudes, values a hair past 1, and a share of values outside the range, non-numeric or
// non-finite, which must be refused with exit 2.
#include <random>
#include <string>
#include <vector>

namespace spinfin::fuzz {

struct NumericOption {
  std::string name;  // "--mach"
  double lo, hi;     // the range the command accepts
};

struct CommandSeed {
  std::string words;  // "cone", or "fins --vehicle configs/vehicles/rvrtv.json"
  std::vector<NumericOption> options;
};

// The one-point commands and their documented ranges (spinfin CMD --help); vehicle paths are
// relative to `source_dir`.
std::vector<CommandSeed> command_seeds(const std::string& source_dir);

// The argument string (shell-quoted) of one mutated command line.
std::string mutate_command(const CommandSeed& seed, std::mt19937_64& rng);

}  // namespace spinfin::fuzz
