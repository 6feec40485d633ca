#include "tools/fuzz/campaign.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "tools/fuzz/cli_mutator.hpp"
#include "tools/fuzz/json_mutator.hpp"
#include "tools/fuzz/readers.hpp"
#include "tools/fuzz/verdict.hpp"

namespace spinfin::fuzz {

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.flush()) throw std::runtime_error("cannot write " + p.string());
}

void tally(Tally& t, Verdict v) {
  (v == Verdict::accepted ? t.accepted : v == Verdict::rejected ? t.rejected : t.failed) += 1;
}

// Aborts the process when one input runs longer than the timeout (a hang is a failure, and the
// input is already on disk for the report). Reader inputs run in this process, so nothing else
// could stop an endless loop.
class Watchdog {
 public:
  explicit Watchdog(double timeout_s) : timeout_(timeout_s), thread_([this] { watch(); }) {}
  ~Watchdog() {
    {
      std::lock_guard lock(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void start(std::string what) {
    std::lock_guard lock(m_);
    what_ = std::move(what);
    started_ = std::chrono::steady_clock::now();
    running_ = true;
  }
  void done() {
    std::lock_guard lock(m_);
    running_ = false;
  }

 private:
  void watch() {
    std::unique_lock lock(m_);
    while (!stop_) {
      cv_.wait_for(lock, std::chrono::milliseconds(200));
      if (running_ && std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count() > timeout_) {
        std::cerr << "spinfin_fuzz: FAILED (hang, > " << timeout_ << " s): " << what_ << std::endl;
        std::_Exit(3);
      }
    }
  }
  double timeout_;
  std::mutex m_;
  std::condition_variable cv_;
  bool stop_ = false, running_ = false;
  std::string what_;
  std::chrono::steady_clock::time_point started_;
  std::thread thread_;
};

struct Seed {
  fs::path copy;  // the seed file in the scratch copy of configs/
  nlohmann::ordered_json doc;
  std::function<void(const fs::path&)> read;
};

// configs/ copied to the scratch folder (mutants sit beside their seed, so relative references
// resolve as they do for the real files), with every JSON file a reader takes.
std::vector<Seed> load_seeds(const CampaignOptions& o) {
  const fs::path configs = o.work_dir / "configs";
  fs::remove_all(configs);
  fs::copy(o.source_dir / "configs", configs, fs::copy_options::recursive);
  std::vector<Seed> seeds;
  for (const auto& entry : fs::recursive_directory_iterator(configs)) {
    if (entry.path().extension() != ".json") continue;
    auto read = reader_for(entry.path());
    if (!read) continue;
    seeds.push_back({entry.path(), nlohmann::ordered_json::parse(slurp(entry.path())), std::move(*read)});
  }
  // Directory order is not portable; the campaign must be.
  std::sort(seeds.begin(), seeds.end(), [](const Seed& a, const Seed& b) { return a.copy < b.copy; });
  // Links a "$file" may name (json_mutator.cpp): one to itself (ELOOP) and one to a device. A
  // reader must refuse both with one line; no reader follows a link into a write.
  for (const Seed& seed : seeds) {
    std::error_code ec;
    fs::create_symlink("link-loop.json", seed.copy.parent_path() / "link-loop.json", ec);
    fs::create_symlink("/dev/zero", seed.copy.parent_path() / "link-to-zero.json", ec);
  }
  if (seeds.empty()) throw std::runtime_error("no seed files under " + (o.source_dir / "configs").string());
  return seeds;
}

void save_reproducer(const CampaignOptions& o, const std::string& name, const std::string& text, const std::string& note) {
  const fs::path dir = o.work_dir / "reproducers";
  fs::create_directories(dir);
  write_file(dir / name, text);
  write_file(dir / (name + ".txt"), note + "\n");
}

void fuzz_readers(const CampaignOptions& o, Tally& t) {
  const std::vector<Seed> seeds = load_seeds(o);
  std::mt19937_64 rng(o.seed);
  Watchdog watchdog(o.input_timeout_s);
  for (std::uint64_t i = 0; i < o.reader_inputs; ++i) {
    const Seed& seed = seeds[i % seeds.size()];  // round robin: every seed its share
    const Mutant m = mutate_json(seed.doc, rng);
    const fs::path input = seed.copy.parent_path() / "fuzz-input.json";
    write_file(input, m.text);
    std::string edits;
    for (const auto& e : m.edits) edits += (edits.empty() ? "" : "; ") + e.substr(0, 120);
    const std::string what = "reader input " + std::to_string(i) + " from " + seed.copy.filename().string() + " (" + edits + "), " + input.string();
    watchdog.start(what);
    const Outcome r = judge_reader([&] { seed.read(input); });
    watchdog.done();
    tally(t, r.verdict);
    if (r.verdict == Verdict::failed) {
      std::cerr << "spinfin_fuzz: FAILED " << what << ": " << r.detail << "\n";
      save_reproducer(o, "reader-" + std::to_string(i) + ".json", m.text, what + "\n" + r.detail);
    } else if (o.verbose) {
      std::cerr << (r.verdict == Verdict::accepted ? "accepted " : "rejected ") << what << ": " << r.detail.substr(0, 200) << "\n";
    }
  }
}

void fuzz_commands(const CampaignOptions& o, Tally& t) {
  const std::vector<CommandSeed> seeds = command_seeds(o.source_dir.string());
  std::mt19937_64 rng(o.seed ^ 0x434c49ULL);  // "CLI": its own stream, independent of the reader count
  const fs::path out = o.work_dir / "stdout.txt", err = o.work_dir / "stderr.txt";
  // coreutils' timeout: a hung command is killed and reported (exit 137), not waited for.
  const std::string timeout = "timeout -s KILL " + std::to_string(static_cast<int>(o.input_timeout_s)) + " ";
  for (std::uint64_t i = 0; i < o.commands; ++i) {
    const std::string args = mutate_command(seeds[i % seeds.size()], rng);
    const std::string shell = timeout + o.executable.string() + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
    const int status = std::system(shell.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    const Outcome r = judge_command(code, slurp(out), slurp(err));
    tally(t, r.verdict);
    if (r.verdict == Verdict::failed) {
      std::cerr << "spinfin_fuzz: FAILED spinfin " << args << ": " << r.detail << "\n";
      save_reproducer(o, "command-" + std::to_string(i) + ".sh", "spinfin " + args + "\n", r.detail);
    } else if (o.verbose) {
      std::cerr << (r.verdict == Verdict::accepted ? "ok      " : "refused ") << args << ": " << r.detail.substr(0, 200) << "\n";
    }
  }
}

}  // namespace

CampaignResult run_campaign(const CampaignOptions& o) {
  fs::create_directories(o.work_dir);
  fs::remove_all(o.work_dir / "reproducers");
  CampaignResult r;
  fuzz_readers(o, r.readers);
  fuzz_commands(o, r.commands);
  return r;
}

}  // namespace spinfin::fuzz
