#include "tests/support/run_cli.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace spinfin::test {

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CliResult run_shell(const std::string& prefix, const std::string& args) {
  return run_command(prefix + std::string(SPINFIN_EXE) + " " + args);
}
}  // namespace

CliResult run_command(const std::string& command) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("spinfin-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / "out.txt", err = dir / "err.txt";
  const std::string full = command + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int status = std::system(full.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

CliResult run_cli(const std::string& args) { return run_shell("", args); }

CliResult run_cli_with_file_limit(const std::string& args, int max_file_kib) {
  // dash (Debian's /bin/sh) counts ulimit -f in 512-byte blocks.
  return run_shell("trap '' XFSZ; ulimit -f " + std::to_string(2 * max_file_kib) + "; exec ", args);
}

std::string source_path(const std::string& relative) {
  return (std::filesystem::path(SPINFIN_SOURCE_DIR) / relative).string();
}

}  // namespace spinfin::test
