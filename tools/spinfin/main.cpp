// spinfin command line: a thin dispatcher. Each subcommand lives in its own cmd_*.cpp.
#include <iostream>
#include <stdexcept>
#include <string>

#include "spinfin/version.hpp"
#include "tools/spinfin/cli_common.hpp"
#include "tools/spinfin/mpi_world.hpp"
#include "tools/spinfin/provenance.hpp"

namespace {

// Every error of every command is printed here: one line on stderr (some CLI11 messages span
// several), at most 1000 characters however long the offending input was (error_line).
void report(const std::string& message) {
  if (spinfin::cli::mpi_rank() != 0) return;  // in an MPI job every rank meets the same error: rank 0 says it
  std::cerr << "spinfin: error: " << spinfin::cli::error_line(message) << '\n';
}

// Under mpirun, the commands that spread their work over the ranks; any other would run R times.
bool runs_distributed(int argc, char** argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  return command == "study" || command == "optimize" || command == "--help" || command == "-h" || command == "--version";
}

int run(int argc, char** argv) {
  using namespace spinfin::cli;
  set_command_line(argc, argv);  // for the output folders' provenance.json
  CLI::App app{"spinfin: will this fin set lock into roll resonance? Aerodynamics and flight dynamics of spin-finned re-entry vehicles", "spinfin"};
  app.set_version_flag("--version", std::string("spinfin ") + spinfin::kVersion);
  app.require_subcommand(1);
  app.footer("spinfin COMMAND --help for a command's options; README.md and docs/commands.md for the details.");
  // Listed in the order of the work: fly, study, optimize, look at the answer; then the one-point
  // models the flights are built from.
  constexpr const char* kWorkflow = "Flights, studies, optimizations and their pictures";
  constexpr const char* kOnePoint = "One-point aerodynamics, gas dynamics and atmosphere (JSON)";
  for (Registration reg : {register_fly, register_study, register_optimize, register_plot, register_report,
                           register_sample, register_merge})
    reg(app);
  for (CLI::App* sub : app.get_subcommands({})) sub->group(kWorkflow);
  for (Registration reg : {register_fins, register_table, register_crossflow, register_body, register_cone,
                           register_shock, register_expansion, register_atmosphere})
    reg(app);
  for (CLI::App* sub : app.get_subcommands({}))
    if (sub->get_group() != kWorkflow) sub->group(kOnePoint);
  if (argc == 1) {  // `spinfin` alone: what it can do, not an error
    std::cout << app.help();
    return 0;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {  // a subcommand chose its exit code and reported
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    // CLI11 reports an unknown first word only as "A subcommand is required": name it.
    if (app.get_subcommands().empty() && argc > 1)
      report(std::string(argv[1][0] == '-' ? "unknown option '" : "unknown subcommand '") +
             argv[1] + "' (see spinfin --help)");
    else
      report(e.what());
    return kUsageError;
  } catch (const std::invalid_argument& e) {
    report(e.what());
    return kUsageError;
  } catch (const std::exception& e) {
    report(e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const spinfin::cli::MpiSession mpi(argc, argv);
    const spinfin::studies::Channel* world = spinfin::cli::mpi_world();
    if (world && world->size() > 1 && !runs_distributed(argc, argv)) {
      report(std::string("under mpirun only `spinfin study` and `spinfin optimize` spread over the ranks; run `spinfin ") +
             (argc > 1 ? argv[1] : "") + "` as one process (" + std::to_string(world->size()) + " ranks were started)");
      return spinfin::cli::kUsageError;
    }
    return run(argc, argv);
  } catch (const std::invalid_argument& e) {  // started by a launcher without MPI support
    report(e.what());
    return spinfin::cli::kUsageError;
  }
}
