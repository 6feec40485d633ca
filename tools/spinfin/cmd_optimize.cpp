// `spinfin optimize OPT.json --out DIR [--threads N] [--resume] [--quiet]`: NLopt over an
// optimization file (docs/optimize.md). The work is in studies/optimize (run_optimization);
// this file only maps options onto it.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "studies/optimize/run_optimization.hpp"
#include "studies/run/distributed.hpp"
#include "studies/spec/notice.hpp"
#include "tools/spinfin/cli_common.hpp"
#include "tools/spinfin/mpi_world.hpp"
#include "tools/spinfin/run_answer.hpp"
#include "tools/spinfin/cli_options.hpp"
#include "tools/spinfin/provenance.hpp"

namespace spinfin::cli {

namespace {
struct OptimizeCliOptions {
  std::string file;
  std::string out_dir;
  int threads = 0;
  bool resume = false;
  bool quiet = false;
};
}  // namespace

void register_optimize(CLI::App& app) {
  auto o = std::make_shared<OptimizeCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "optimize", "fin sizing with NLopt, chance constraints and a certificate: DIR/history.csv, best.json, "
                  "best-vehicle.json (exit 1: no feasible, certified or box-passing design)");
  as_file(cmd->add_option("OPT", o->file, "optimization (JSON, docs/optimize.md)"), true)->required();
  as_dir(cmd->add_option("--out", o->out_dir, "output folder (created; must be empty or hold this optimization with --resume)"))
      ->required();
  add_worker_threads(cmd, o->threads);
  cmd->add_flag("--resume", o->resume,
                "continue the optimization already in --out: its evaluations are replayed from history.csv, the "
                "result is the same as an uninterrupted run (refused if the file changed)");
  add_quiet(cmd, o->quiet);
  cmd->callback([o] {
    // Everything is validated before the output folder is looked at or anything runs.
    const RunRecord record("optimize", o->threads);
    const studies::OptimizationSpec spec = studies::load_optimization(o->file);
    if (studies::notices_enabled() && !o->quiet)
      for (const std::string& w : spec.warnings) std::fprintf(stderr, "spinfin optimize: warning: %s\n", w.c_str());
    studies::OptimizeOptions run;
    run.threads = o->threads;
    run.out_dir = o->out_dir;
    run.resume = o->resume;
    // Under mpirun rank 0 optimizes and writes DIR; each candidate's sample batch is spread over
    // the other ranks, which only evaluate (docs/optimize.md).
    studies::Channel* world = mpi_world();
    if (world && world->rank() != 0) {
      studies::serve_batches(*spec.evaluator, *world, o->threads, studies::kDefaultCacheByteCap);
      return;
    }
    std::optional<studies::DistributedBatches> batches;
    if (world) run.batches = batches.emplace(*world).runner();  // stopped when it goes out of scope
    auto progress = studies::make_stderr_optimize_progress(o->quiet);
    const studies::OptimizeSummary s = studies::run_optimization(spec, run, *progress);
    const bool answered = s.feasible && !(s.certified && !*s.certified);
    record.write(o->out_dir, answered ? 0 : 1);
    if (!o->quiet) {
      print_optimize_answer(o->out_dir, s);
    }
    // No feasible design, or a chance-constrained design without its certificate: not an answer.
    if (!s.feasible || (s.certified && !*s.certified)) throw CLI::RuntimeError(1);
  });
}

}  // namespace spinfin::cli
