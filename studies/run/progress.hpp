#pragma once
// Progress of a running study. The runner calls these from one thread at a time (its ordered
// output stage), so sinks need no locking. `failed` counts what cannot be trusted
// (RunSummary::not_ok): with yes/no outcomes, the outcomes not decided in valid flow; else the rows
// whose status is not ok. Never physical outcomes (lock-in, divergence are output columns).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace spinfin::studies {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  // `total` rows to produce in this run (shard slice), `done` of them already there (resume).
  virtual void start(std::uint64_t /*total*/, std::uint64_t /*done*/) {}
  virtual void update(std::uint64_t /*done*/, std::uint64_t /*failed*/) {}
  virtual void finish(std::uint64_t /*done*/, std::uint64_t /*failed*/) {}
};

// "m:ss" or "h:mm:ss" ("--:--" when unknown or negative), for elapsed times and ETAs.
std::string clock_text(double seconds);

// Silent (--quiet, library use).
class NullProgress final : public ProgressSink {};

// On a terminal: one redrawn line "[#####.....]  45%  4500/10000  1234/s  ETA 0:04" at most 10
// times a second. Otherwise: a plain line every `period` or at every 10% of the rows, whichever
// comes first but at most one a second, so logs of batch jobs stay short.
class StreamProgress final : public ProgressSink {
 public:
  // `outcomes`: `failed` counts outcomes decided outside the model (and says so), not rows not ok.
  StreamProgress(std::FILE* out, bool terminal, std::chrono::milliseconds period = std::chrono::seconds(5),
                 bool outcomes = false);
  void start(std::uint64_t total, std::uint64_t done) override;
  void update(std::uint64_t done, std::uint64_t failed) override;
  void finish(std::uint64_t done, std::uint64_t failed) override;

 private:
  void print(std::uint64_t done, std::uint64_t failed, bool final_line);
  std::FILE* out_;
  bool terminal_;
  std::chrono::milliseconds period_;
  bool outcomes_;
  std::uint64_t total_ = 0, resumed_ = 0, next_tenth_ = 0;
  std::chrono::steady_clock::time_point started_, last_;
};

// The sink the CLI uses: null when quiet, else StreamProgress on stderr (bar if it is a TTY).
std::unique_ptr<ProgressSink> make_stderr_progress(bool quiet, bool outcomes = false);

}  // namespace spinfin::studies
