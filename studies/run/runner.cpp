#include "studies/run/runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <chrono>
#include <cmath>
#include <string>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/info.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_pipeline.h>
#include <oneapi/tbb/task_arena.h>

#include "studies/aggregate/outcome_trust.hpp"
#include "studies/run/chunk_sizer.hpp"
#include "studies/output/csv.hpp"
#include "studies/design/design.hpp"
#include "studies/output/output_dir.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/output/most_likely_draws.hpp"
#include "studies/output/sensitivity_csv.hpp"
#include "studies/output/summary_csv.hpp"
#include "studies/design/random.hpp"

namespace spinfin::studies {

namespace {

int thread_count(int requested) {
  return requested > 0 ? requested : tbb::info::default_concurrency();
}

struct Chunk {
  std::uint64_t first = 0, count = 0, not_ok = 0;
  std::string text;
};

}  // namespace

std::optional<std::string> non_finite_output_under_ok(const Evaluator& evaluator, const Row& row) {
  if (row.status != Status::ok) return std::nullopt;
  const std::vector<OutputColumn> columns = evaluator.outputs();
  for (std::size_t k = 0; k < columns.size() && k < row.values.size(); ++k)
    if (!std::isfinite(row.values[k]) && !columns[k].optional) return columns[k].name;
  return std::nullopt;
}

Row evaluate_safely(const Evaluator& evaluator, const nlohmann::json& sample, SampleContext& ctx,
                    std::size_t output_count) {
  const auto failed = [&](std::string message) {
    Row r;
    r.values.assign(output_count, kNoValue);
    r.status = Status::error;
    r.message = std::move(message);
    return r;
  };
  try {
    Row r = evaluator.evaluate(sample, ctx);
    if (r.values.size() != output_count)
      return failed("evaluator returned " + std::to_string(r.values.size()) + " values, expected " +
                    std::to_string(output_count));
    if (const auto name = non_finite_output_under_ok(evaluator, r))
      return failed("non-finite value of output '" + *name + "' with status ok");
    return r;
  } catch (const std::exception& e) {
    return failed(e.what());
  } catch (...) {
    return failed("unknown exception");
  }
}

namespace {

// Samples [c.first, c.first + c.count) of the study, evaluated and formatted into c.text.
void evaluate_chunk(const Study& study, const Design& design, SharedCache& cache, Chunk& c) {
  const Evaluator& evaluator = *study.evaluator;
  const std::vector<OutputColumn> outputs = evaluator.outputs();
  const std::size_t output_count = outputs.size();
  const std::size_t parameter_count = study.sample_parameters().size();
  const UntrustedCounter untrusted(outputs, study.output_indices);
  for (std::uint64_t i = c.first; i < c.first + c.count; ++i) {
    std::vector<nlohmann::json> values;
    Row row;
    SampleContext ctx{i, design.stream_seed_of(i), cache};
    try {
      values = design.sample(i);
      row = evaluate_safely(evaluator, resolve_sample(study, values), ctx, output_count);
    } catch (const std::exception& e) {  // resolving the sample
      row.values.assign(output_count, kNoValue);
      row.status = Status::error;
      row.message = e.what();
      if (values.size() != parameter_count) values.assign(parameter_count, nullptr);
    }
    if (design.nested()) {  // the outer_sample and inner_sample cells come first
      const auto [outer, inner] = design.split(i);
      values.insert(values.begin(), {outer, inner});
    }
    c.not_ok += untrusted.count(row);
    append_row(c.text, i, values, row, outputs, study.output_indices);
  }
}

std::uint64_t nanoseconds_since(std::chrono::steady_clock::time_point start) {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

RunSummary run_samples(const Study& study, std::uint64_t first, std::uint64_t end, const RunOptions& options,
                       LineSink& sink, ProgressSink& progress) {
  const Design design(study);
  SharedCache cache(options.cache_byte_cap);
  return run_samples(study, design, cache, first, end, options, sink, progress);
}

RunSummary run_samples(const Study& study, const Design& design, SharedCache& cache, std::uint64_t first,
                       std::uint64_t end, const RunOptions& options, LineSink& sink, ProgressSink& progress) {
  RunSummary summary;
  summary.total = end - first;
  if (first >= end) return summary;
  const auto t0 = std::chrono::steady_clock::now();
  const int threads = thread_count(options.threads);
  // Cap: enough chunks per thread to balance uneven evaluation times in a small study; within
  // it the sizer aims at chunks of ~2 ms (studies/run/chunk_sizer.hpp).
  ChunkSizer chunks(options.chunk,
                    std::clamp<std::uint64_t>((end - first) / (static_cast<std::uint64_t>(threads) * 64), 1, 256));
  std::uint64_t next = first, done = 0;
  // A write error (full disk) must not leave the pipeline as an exception: oneTBB then drops the
  // chunks in flight without destroying them (a leak LeakSanitizer reports). The writer keeps the
  // error, the input stage stops cutting, the chunks in flight drain unwritten, and it is
  // rethrown once the pipeline is done.
  std::exception_ptr write_error;
  std::atomic<bool> stopping{false};

  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_pipeline(
        // Chunks in flight: a slow chunk holds back the in-order writer, and the other threads
        // keep evaluating only while tokens remain; 16 per thread rides out a chunk ~10x the mean.
        static_cast<std::size_t>(threads) * 16,
        tbb::make_filter<void, Chunk>(tbb::filter_mode::serial_in_order,
                                      [&](tbb::flow_control& fc) {
                                        Chunk c;
                                        if (next >= end || stopping.load(std::memory_order_relaxed) ||
                                            (options.cancel && options.cancel->load(std::memory_order_relaxed))) {
                                          fc.stop();
                                          return c;
                                        }
                                        c.first = next;
                                        c.count = chunks.next(end - next);
                                        next += c.count;
                                        return c;
                                      }) &
            tbb::make_filter<Chunk, Chunk>(tbb::filter_mode::parallel,
                                           [&](Chunk c) {
                                             const auto started = std::chrono::steady_clock::now();
                                             evaluate_chunk(study, design, cache, c);
                                             chunks.record(c.count, nanoseconds_since(started));
                                             return c;
                                           }) &
            tbb::make_filter<Chunk, void>(tbb::filter_mode::serial_in_order, [&](Chunk c) {
              if (write_error) return;
              try {
                sink.write(c.text, c.count);
              } catch (...) {
                write_error = std::current_exception();
                stopping.store(true, std::memory_order_relaxed);
                return;
              }
              done += c.count;
              summary.not_ok += c.not_ok;
              progress.update(done, summary.not_ok);
            }));
  });
  if (write_error) std::rethrow_exception(write_error);
  if (done < end - first)  // only a cancel stops the input stage early without a write error
    throw Interrupted("interrupted after " + std::to_string(done) + " of " + std::to_string(end - first) +
                      " rows; the rows written are kept, run again with resume to continue");
  summary.evaluated = done;
  summary.cache = cache.stats();
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

std::vector<Row> evaluate_batch(const Evaluator& evaluator, const std::vector<nlohmann::json>& samples,
                                SharedCache& cache, int threads, std::uint64_t seed, std::uint64_t first_index) {
  std::vector<Row> rows(samples.size());
  const std::size_t output_count = evaluator.outputs().size();
  tbb::task_arena arena(thread_count(threads));
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, samples.size()), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) {
        const std::uint64_t index = first_index + i;
        SampleContext ctx{index, stream_seed(seed, index, kSampleDomain), cache};
        rows[i] = evaluate_safely(evaluator, samples[i], ctx, output_count);
      }
    });
  });
  return rows;
}

RunSummary run_study(const Study& study, const RunOptions& options, ProgressSink& progress,
                     const RangeRunner& runner) {
  if (!study.evaluator) throw std::invalid_argument("kind '" + study.kind + "' is not available in this build");
  const Design design(study);
  const auto [first, end] = options.shard.slice(design.size());
  const OutputLock lock = OutputLock::folder(options.out_dir);  // one writer per folder, until the end
  OutputDir out(study, options.shard, design.size(), options.out_dir);
  const std::uint64_t next = out.prepare(options.resume);  // refuses other studies, truncates a partial line
  progress.start(end - first, next - first);
  // run_samples counts from where it starts; the sink shows progress of the whole slice.
  struct Offset final : ProgressSink {
    ProgressSink& inner;
    std::uint64_t offset, failed_before;
    Offset(ProgressSink& p, std::uint64_t o, std::uint64_t f) : inner(p), offset(o), failed_before(f) {}
    void update(std::uint64_t done, std::uint64_t failed) override { inner.update(offset + done, failed_before + failed); }
  } offset_progress(progress, next - first, out.resumed_not_ok());
  RunSummary s = runner ? runner(study, next, end, options, out, offset_progress)
                        : run_samples(study, next, end, options, out, offset_progress);
  s.total = end - first;
  s.resumed = next - first;
  s.not_ok += out.resumed_not_ok();  // the whole slice's count, as a single run would report
  s.counts_outcomes = UntrustedCounter(study.evaluator->outputs(), study.output_indices).counts_outcomes();
  if (design.nested() && !options.shard.sharded()) write_summary_csv(study, options.out_dir);  // merge does shards'
  if (study.design.type == DesignType::sobol && !options.shard.sharded()) write_sensitivity_csv(study, options.out_dir);
  if (has_most_likely_draws(study) && !options.shard.sharded()) write_most_likely_draws(study, options.out_dir);
  if (s.cache.evictions > 0) out.note_cache_evictions(s.cache);
  progress.finish(end - first, s.not_ok);
  return s;
}

}  // namespace spinfin::studies
