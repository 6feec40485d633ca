#pragma once
// The options several subcommands share, each defined once (name, help line, allowed range and
// the reason a value outside it is refused), and the blocks the commands build from them: the
// sphere-cone in its free stream (crossflow, body) and the fin model of a vehicle (fins,
// table). Where two commands word or bound an option differently (a sharp cone allows a zero
// half-angle, a sphere-cone body does not; the fin model stops at 60 deg incidence), both
// definitions stand side by side here.
#include <optional>
#include <string>
#include <vector>

#include "engine/body/crossflow.hpp"
#include "engine/fins/fin_set.hpp"
#include "engine/gas/perfect_gas.hpp"
#include "tools/spinfin/cli_common.hpp"

namespace spinfin::cli {

struct NumberOption {
  std::string name;  // "--mach"
  std::string help;
  Allowed allowed;
  bool required = false;
};

struct ChoiceOption {
  std::string name;
  std::string help;
  std::vector<std::string> choices;  // in the order --help lists them
};

// Adds `o` to `cmd`, bound to `value` and checked against its range or choices.
CLI::Option* add_number(CLI::App* cmd, const NumberOption& o, double& value);
CLI::Option* add_choice(CLI::App* cmd, const ChoiceOption& o, std::string& value);
// --threads (0: all cores; results do not depend on it) and --quiet of the commands that run
// many evaluations (study, optimize).
void add_worker_threads(CLI::App* cmd, int& threads);
void add_quiet(CLI::App* cmd, bool& quiet);
// The help's names for paths, the same in every command: FILE for a file, DIR for a folder. With
// `must_exist` the path is checked (CLI11's ExistingFile / ExistingDirectory, named FILE / DIR).
CLI::Option* as_file(CLI::Option* o, bool must_exist = false);
CLI::Option* as_dir(CLI::Option* o, bool must_exist = false);

namespace option {

// Free stream.
// The perfect-gas solvers' range (engine/gas/perfect_gas.hpp).
inline const Allowed kSupersonic{gas::kMinMach, gas::kMaxMach, false, false, "supersonic flow, within the perfect-gas solvers' range"};
inline const Allowed kGamma{gas::kMinGamma, gas::kMaxGamma, false, false, "perfect gas within the solvers' range: 1.01 <= gamma <= 5/3"};
inline const NumberOption kMach{"--mach", "free-stream Mach number (> 1)", kSupersonic, true};
inline const NumberOption kGasGamma{
    "--gamma", "ratio of specific heats (1.01 to 5/3, default " + number_text(gas::kAirGamma) + ")", kGamma};
inline const NumberOption kBodyGamma{"--gamma", "ratio of specific heats (default " + number_text(gas::kAirGamma) + ")",
                                     kGamma};

// Geometry and incidence.
inline const NumberOption kConeHalfAngle{"--half-angle", "cone half-angle, deg, in [0, 90)",
                                         {0.0, 90.0, false, true, "cone half-angle in degrees"}, true};
inline const NumberOption kBodyHalfAngle{"--half-angle", "cone half-angle, deg",
                                         {0.0, 90.0, true, true, "cone half-angle in degrees"}, true};
inline const NumberOption kBluntness{"--bluntness", "nose radius over base radius Rn/Rb, in [0, 1)",
                                     {0.0, 1.0, false, true, "bluntness Rn/Rb"}, true};
inline const NumberOption kBodyAlpha{"--alpha", "total angle of attack, deg, in [0, 90)",
                                     {0.0, 90.0, false, true, "total incidence in degrees"}, true};

// Fin model (`fins` checks these one at a time, `table` each value of its lists).
inline const NumberOption kFinMach{"--mach", "free-stream Mach number (> 1)",
                                   {gas::kMinMach, gas::kMaxMach, false, false, "supersonic free stream, within the perfect-gas solvers' range"}, true};
inline const NumberOption kFinAlpha{"--alpha", "total angle of attack, deg, in [0, 60]",
                                    {0.0, 60.0, false, false, "total incidence in degrees"}, true};
inline const NumberOption kFinCant{"--cant", "control cant of the movable fins, deg (default 0)",
                                   {-fins::kMaxCantDeg, fins::kMaxCantDeg, false, false, "control cant in degrees, the range the fin model covers"}};

// The body's surface entropy model: names and default ("auto") are the engine's (engine/body/entropy_model.hpp).
inline std::string entropy_name(body::EntropyModel m) { return std::string(body::entropy_model_name(m)); }
inline const ChoiceOption kBodyEntropy{
    "--entropy",
    "surface entropy model: sharp, blunt or auto (default " +
        entropy_name(body::kDefaultEntropyModel) + ")",
    {entropy_name(body::EntropyModel::sharp), entropy_name(body::EntropyModel::blunt),
     entropy_name(body::EntropyModel::automatic)}};
inline const ChoiceOption kFinModelEntropy{
    "--entropy",
    "surface entropy model of the body: auto, sharp or blunt (default " +
        entropy_name(body::kDefaultEntropyModel) + ")",
    {entropy_name(body::EntropyModel::automatic), entropy_name(body::EntropyModel::sharp),
     entropy_name(body::EntropyModel::blunt)}};
inline const ChoiceOption kWindward{
    "--windward",
    "fin windward face: shock_expansion (planar shock, 3-D planform correction; the default for a vehicle without "
    "fin_model), wedge (planar, 2-D strips) or conical (the paper's Taylor-Maccoll reading); default: the vehicle's fin_model",
    {"shock_expansion", "wedge", "conical"}};

}  // namespace option

// --mach --half-angle --bluntness --alpha --gamma: a sphere-cone at incidence in a perfect gas.
struct SphereConeArgs {
  double mach = 0.0;
  double half_angle_deg = 0.0;
  double bluntness = 0.0;
  double alpha_deg = 0.0;
  double gamma = gas::kAirGamma;
};
void add_sphere_cone(CLI::App* cmd, SphereConeArgs& a);

// --vehicle --windward --entropy: the fin model of a vehicle file.
struct FinModelArgs {
  std::string vehicle;
  std::string windward;  // "" = the vehicle's choice
  std::string entropy = option::entropy_name(body::kDefaultEntropyModel);
  std::optional<double> reynolds_per_m;  // for the auto entropy model; unset: Re_d = 1e6
};
void add_fin_model(CLI::App* cmd, FinModelArgs& a);

}  // namespace spinfin::cli
