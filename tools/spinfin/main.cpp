// spinfin command line: a thin dispatcher. Each subcommand lives in its own cmd_*.cpp.
#include <iostream>
#include <stdexcept>
#include <string>

#include "spinfin/version.hpp"
#include "tools/spinfin/cli_common.hpp"

namespace {

// Every error of every command is printed here: one line on stderr (some CLI11 messages span
// several), at most kMaxErrorLine characters however long the offending input was.
constexpr std::size_t kMaxErrorLine = 1000;

void report(const std::string& message) {
  std::string line = message.substr(0, kMaxErrorLine + 1);
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  if (message.size() > kMaxErrorLine)
    line = line.substr(0, kMaxErrorLine) + "... (" + std::to_string(message.size() - kMaxErrorLine) + " more characters)";
  while (!line.empty() && line.back() == ' ') line.pop_back();
  std::cerr << "spinfin: error: " << line << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  using namespace spinfin::cli;
  CLI::App app{"spinfin: aerodynamics and flight dynamics of spin-finned re-entry vehicles"};
  app.set_version_flag("--version", std::string("spinfin ") + spinfin::kVersion);
  app.require_subcommand(1);
  for (Registration reg : {register_shock, register_expansion, register_cone, register_atmosphere,
                           register_report, register_plot, register_crossflow, register_body,
                           register_study, register_merge, register_optimize, register_fly, register_sample,
                           register_fins, register_table})
    reg(app);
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
