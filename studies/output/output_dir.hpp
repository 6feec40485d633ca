#pragma once
// The output folder of a study run: DIR/study.json (the resolved study, its hash, the spinfin
// version, the sampling scheme, the shard) and DIR/results.csv (header, then one line per sample in index order).
//
// prepare() decides, before anything is written, whether DIR may be used:
//   - missing or empty DIR (scratch files aside: the lock, stale *.tmp): a fresh run;
//   - DIR of the same study, sampling scheme and shard with --resume: continue after the last complete row
//     (a partial last line left by a crash is cut off first);
//   - anything else (another study, another sampling scheme, another shard, not a spinfin folder, or the same study
//     without --resume) is refused with OutputDirError saying how to proceed; nothing is touched.
// study.json is written through a temporary file and a rename, so it is never half-written;
// results.csv is appended and flushed chunk by chunk, so a crash loses at most the rows in flight,
// and a write error (full disk) stops the run with WriteError, the rows before it intact.
// The caller holds the folder's OutputLock (run_study does).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "studies/output/output_error.hpp"
#include "studies/run/runner.hpp"

namespace spinfin::studies {

inline constexpr const char* kStudyFile = "study.json";
inline constexpr const char* kResultsFile = "results.csv";

// The study.json document of a run of `study` (shard omitted when unsharded).
nlohmann::ordered_json study_record(const Study& study, const Shard& shard, std::uint64_t total);

// Throws OutputDirError unless the study.json `record` of folder `dir` names this spinfin's
// sampling scheme (design.hpp kSamplingScheme; absent: 1, written before it was recorded);
// `remedy` says what to do instead.
void require_sampling_scheme(const nlohmann::json& record, const std::string& dir, const std::string& remedy);

class OutputDir final : public LineSink {
 public:
  OutputDir(const Study& study, const Shard& shard, std::uint64_t total, std::filesystem::path dir);
  ~OutputDir() override;
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Validates DIR (see above) and opens results.csv; returns the next sample index to run.
  std::uint64_t prepare(bool resume);
  void write(std::string_view lines, std::uint64_t rows) override;
  // What the runner counts as untrusted (UntrustedCounter, outcome_trust.hpp) in the rows already
  // in results.csv when prepare() resumed it.
  std::uint64_t resumed_not_ok() const { return resumed_not_ok_; }
  // Rewrites study.json with a "cache" note: the run's shared cache went over its byte cap and
  // dropped tables (rebuilt when needed: the rows are the same, the run slower).
  void note_cache_evictions(const CacheStats& cache) const;

 private:
  std::uint64_t resume_point(const std::filesystem::path& csv);
  const Study& study_;
  Shard shard_;
  std::uint64_t total_;
  std::filesystem::path dir_;
  std::FILE* csv_ = nullptr;
  std::uint64_t resumed_not_ok_ = 0;
};

}  // namespace spinfin::studies
