#pragma once
// Running studies: the library entry points behind `spinfin study`.
//
//   run_study      a whole study (or one shard of it) into an output folder, with resume
//   run_samples    samples [first, end) of a study, CSV lines handed to a LineSink in order
//   evaluate_batch a vector of sample documents, rows returned in memory (for optimizers)
//
// Evaluations fan out over a tbb::task_arena of the requested size through a
// tbb::parallel_pipeline: a serial stage cuts the index range into chunks, a parallel stage
// evaluates and formats them, and a serial in-order stage writes them, so rows leave in
// sample-index order as soon as their prefix is complete and at most a few chunks per thread are
// in memory (memory flat in study size). An exception or a non-ok status of one evaluation is
// captured in its row and never stops the study.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/kinds/evaluator.hpp"
#include "studies/run/progress.hpp"
#include "studies/output/shard.hpp"
#include "studies/spec/spec.hpp"

#include "studies/run/shared_cache.hpp"

namespace spinfin::studies {

class Design;

struct RunOptions {
  int threads = 0;               // 0: all hardware threads
  std::uint64_t chunk = 0;       // samples per task; 0: adaptive, ~2 ms of work (studies/run/chunk_sizer.hpp)
  std::filesystem::path out_dir; // run_study only
  bool resume = false;           // run_study only
  Shard shard;                   // run_study only
  // Cap of the shared cache of built inputs (tables); least recently used ones are dropped above
  // it and rebuilt when needed again (shared_cache.hpp). 0: no cap.
  std::size_t cache_byte_cap = kDefaultCacheByteCap;
  // Set (from any thread) to stop early: no new chunk is started, the chunks in flight are
  // written, and run_samples / run_study throw Interrupted. The rows written stay a valid prefix
  // of results.csv, so a run with resume continues from there (the Python module's Ctrl-C).
  const std::atomic<bool>* cancel = nullptr;
};

// A run stopped through RunOptions::cancel before its last row.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunSummary {
  std::uint64_t total = 0;      // rows of this run's slice
  std::uint64_t resumed = 0;    // rows already present when it started
  std::uint64_t evaluated = 0;  // rows evaluated now
  // Untrusted results (UntrustedCounter, studies/aggregate/outcome_trust.hpp): with yes/no
  // outcomes selected, outcomes not decided in valid flow; else rows whose status is not ok
  // (run_study: resumed rows included).
  std::uint64_t not_ok = 0;
  bool counts_outcomes = false;  // which of the two not_ok counts
  double seconds = 0.0;
  CacheStats cache;             // the shared cache at the end of the run
};

class LineSink {
 public:
  virtual ~LineSink() = default;
  // Complete CSV lines of `rows` consecutive samples, in index order.
  virtual void write(std::string_view lines, std::uint64_t rows) = 0;
};

// The first output of `row` that must have a value but is not finite while the row's status is
// ok (a non-finite number posing as trusted), or none.
std::optional<std::string> non_finite_output_under_ok(const Evaluator& evaluator, const Row& row);

// Evaluates one sample document safely: exceptions become status error with their message, a
// wrong number of values or a non-finite value with status ok becomes an error too.
Row evaluate_safely(const Evaluator& evaluator, const nlohmann::json& sample, SampleContext& ctx,
                    std::size_t output_count);

RunSummary run_samples(const Study& study, std::uint64_t first, std::uint64_t end, const RunOptions& options,
                       LineSink& sink, ProgressSink& progress);

// The same with a design and a cache that outlive the call: a worker that evaluates many ranges
// of one study (studies/run/distributed.hpp) keeps its tables from one range to the next.
RunSummary run_samples(const Study& study, const Design& design, SharedCache& cache, std::uint64_t first,
                       std::uint64_t end, const RunOptions& options, LineSink& sink, ProgressSink& progress);

// What evaluates samples [first, end) of a study into the sink, in index order: run_samples on
// this process's threads, or a master handing the range out to other processes.
using RangeRunner = std::function<RunSummary(const Study&, std::uint64_t first, std::uint64_t end,
                                             const RunOptions&, LineSink&, ProgressSink&)>;

// A whole study (or shard) into options.out_dir: lock, resume point, rows, summary.csv.
// `runner` evaluates the rows still missing (default: run_samples).
RunSummary run_study(const Study& study, const RunOptions& options, ProgressSink& progress,
                     const RangeRunner& runner = {});

// What evaluates a batch of resolved sample documents into rows, as evaluate_batch does: the
// optimizer calls one for each candidate's sample set (evaluate_batch itself by default, or
// DistributedBatches spreading the batch over MPI ranks, distributed.hpp).
using BatchRunner = std::function<std::vector<Row>(const Evaluator&, const std::vector<nlohmann::json>& samples,
                                                   SharedCache& cache, int threads, std::uint64_t seed,
                                                   std::uint64_t first_index)>;

// Rows of `samples` (resolved sample documents, e.g. from resolve_sample), in order, evaluated
// in parallel. `cache` persists across calls so tables built for one batch serve the next.
// Sample i gets SampleContext{first_index + i, stream_seed(seed, first_index + i)}.
std::vector<Row> evaluate_batch(const Evaluator& evaluator, const std::vector<nlohmann::json>& samples,
                                SharedCache& cache, int threads = 0, std::uint64_t seed = 1,
                                std::uint64_t first_index = 0);

}  // namespace spinfin::studies
