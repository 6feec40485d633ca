#pragma once
// DIR/provenance.json: who wrote an output folder, where and how long. One entry per run of
// `study`, `optimize`, `fly` or `merge` into DIR (a resumed run adds one): the command line, the
// UTC start and end, the wall time, the machine (host name, cores), the threads asked for and the
// spinfin version. It is kept apart from the results, which stay byte-identical whatever the
// machine, the clock or the thread count; `spinfin report DIR` shows it.
#include <chrono>
#include <filesystem>
#include <string>

namespace spinfin::cli {

inline constexpr const char* kProvenanceFile = "provenance.json";

// main's argv, shell-quoted, for the records; "" until set (in process, e.g. from Python).
void set_command_line(int argc, char** argv);
const std::string& command_line();

class RunRecord {
 public:
  // Started now; `command`: the subcommand (what is recorded when no command line was set).
  RunRecord(std::string command, int threads);
  // Appends this run to DIR/provenance.json (replaced atomically; an unreadable one starts anew).
  void write(const std::filesystem::path& dir, int exit_code = 0) const;

 private:
  std::string command_;
  int threads_;
  std::chrono::system_clock::time_point started_;
  std::chrono::steady_clock::time_point clock_;
};

}  // namespace spinfin::cli
