#include "tools/spinfin/provenance.hpp"

#include <unistd.h>

#include <ctime>
#include <fstream>
#include <sstream>
#include <thread>
#include <utility>

#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "spinfin/version.hpp"

namespace spinfin::cli {

namespace {

std::string& stored_command_line() {
  static std::string line;
  return line;
}

// A word as a POSIX shell reads it back: bare when it holds only safe characters.
std::string shell_quoted(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=/.,:@%") ==
                           std::string::npos)
    return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string utc(std::chrono::system_clock::time_point t) {
  const std::time_t s = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "";
  return buf;
}

// The earlier runs' entries, or none when the file is missing or not ours.
nlohmann::ordered_json earlier_runs(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return nlohmann::ordered_json::array();
  std::stringstream text;
  text << in.rdbuf();
  const auto j = nlohmann::ordered_json::parse(text.str(), nullptr, false);
  if (j.is_object() && j.contains("runs") && j["runs"].is_array()) return j["runs"];
  return nlohmann::ordered_json::array();
}

}  // namespace

void set_command_line(int argc, char** argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    if (i > 0) line += ' ';
    line += shell_quoted(i == 0 ? std::string("spinfin") : std::string(argv[i]));
  }
  stored_command_line() = std::move(line);
}

const std::string& command_line() { return stored_command_line(); }

RunRecord::RunRecord(std::string command, int threads)
    : command_(std::move(command)), threads_(threads), started_(std::chrono::system_clock::now()),
      clock_(std::chrono::steady_clock::now()) {}

void RunRecord::write(const std::filesystem::path& dir, int exit_code) const {
  const auto finished = std::chrono::system_clock::now();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_).count();
  nlohmann::ordered_json run;
  run["command"] = command_line().empty() ? "spinfin " + command_ + " (in process)" : command_line();
  run["started_utc"] = utc(started_);
  run["finished_utc"] = utc(finished);
  run["wall_s"] = static_cast<double>(static_cast<long long>(wall * 1000.0 + 0.5)) / 1000.0;
  run["host"] = host_name();
  run["cores"] = std::thread::hardware_concurrency();
  run["threads"] = threads_;  // as asked: 0 = all cores
  run["exit_code"] = exit_code;
  run["spinfin_version"] = kVersion;
  const std::filesystem::path file = dir / kProvenanceFile;
  nlohmann::ordered_json record;
  record["runs"] = earlier_runs(file);
  record["runs"].push_back(std::move(run));
  write_file_atomically(file, record.dump(2) + "\n");
}

}  // namespace spinfin::cli
