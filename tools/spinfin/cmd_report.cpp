// `spinfin report` and `spinfin plot`: pages and figures drawn by the Python scripts in
// tools/report/ (the paper's figures fed with numbers from this very executable, which the
// scripts run; a folder's report and pictures from the folder's files).
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "tools/spinfin/cli_common.hpp"
#include "tools/spinfin/cli_options.hpp"

namespace spinfin::cli {
namespace {

namespace fs = std::filesystem;

// Debian's interpreter carries python3-matplotlib; a python3 earlier on PATH may not.
std::string python() { return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3"; }

fs::path scripts_dir() {
  if (const char* home = std::getenv("SPINFIN_HOME")) return fs::path(home) / "tools" / "report";
  return fs::path(SPINFIN_SOURCE_DIR) / "tools" / "report";
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

[[noreturn]] void run_script(const std::string& script, const std::vector<std::string>& args) {
  std::string command = python() + " " + quoted((scripts_dir() / script).string());
  for (const auto& a : args) command += " " + quoted(a);
  const int status = std::system(command.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  throw CLI::RuntimeError(code);
}

}  // namespace

void register_report(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto quick = std::make_shared<bool>(false);
  auto paper = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "report", "one self-contained HTML page of a study, optimization or flight folder (DIR/report.html); "
                "without DIR (or with --paper) the paper's figures as PNG files");
  as_dir(cmd->add_option("DIR", *dir, "study, nested study, optimization or flight output folder"));
  cmd->add_option("--out", *out, "with DIR: the HTML file (default DIR/report.html); "
                                 "paper figures: the output folder (default results/paper)")
      ->type_name("FILE|DIR");
  cmd->add_flag("--paper", *paper, "the figures of Kryvoruka & Ashurst 1974 (what `spinfin report` does without DIR)");
  cmd->add_flag("--quick", *quick, "paper figures at reduced resolution (fast; used by the tests)");
  cmd->callback([dir, out, quick, paper] {
    if (!dir->empty()) {
      if (*paper) {
        std::string message = "--paper: draws the paper's figures and takes no DIR (given: ";
        message += *dir;
        throw std::invalid_argument(message + ")");
      }
      if (*quick) throw std::invalid_argument("--quick: applies to the paper's figures (--paper), not to a report of DIR");
      std::vector<std::string> args{*dir};
      if (!out->empty()) args.insert(args.end(), {"--out", *out});
      run_script("html_report.py", args);
    }
    std::vector<std::string> args{"--spinfin", fs::canonical("/proc/self/exe").string(), "--out",
                                  out->empty() ? std::string("results/paper") : *out};
    if (*quick) args.push_back("--quick");
    run_script("report.py", args);
  });
}

void register_plot(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  // --output, --x, --y, --color, --facet: passed to plot_study.py, which knows the folder's columns
  // and refuses a column that is not there (exit 2, naming the option and the columns allowed).
  const std::vector<std::pair<std::string, std::string>> columns{
      {"--output", "output column to draw (default: every numeric output; heat maps lead with the outcome "
                   "lock_in, or the fin lock-in margin cl_phi1/cl_cant, else the first output)"},
      {"--x", "column on the horizontal axis"},
      {"--y", "column on the vertical axis; with --x, two parameters give a heat map (of --color)"},
      {"--color", "column that colours the picture: one series per value, a colour scale, or the heat map's value"},
      {"--facet", "column (or COL1,COL2) with one panel per value"}};
  auto values = std::make_shared<std::vector<std::string>>(columns.size());
  CLI::App* cmd = app.add_subcommand("plot", "the picture that answers a study's, optimization's or flight's question: DIR/plot.png");
  as_dir(cmd->add_option("DIR", *dir, "study, optimization or flight output folder"), true)->required();
  as_file(cmd->add_option("--out", *out, "image file (default DIR/plot.png; further figures FILE-<name>.png)"));
  for (std::size_t k = 0; k < columns.size(); ++k)
    cmd->add_option(columns[k].first, (*values)[k], columns[k].second)->type_name("COLUMN");
  cmd->callback([dir, out, values, columns] {
    std::vector<std::string> args{*dir};
    if (!out->empty()) args.insert(args.end(), {"--out", *out});
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (!(*values)[k].empty()) args.insert(args.end(), {columns[k].first, (*values)[k]});
    run_script("plot_study.py", args);
  });
}

}  // namespace spinfin::cli
