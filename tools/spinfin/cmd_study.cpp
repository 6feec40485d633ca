// `spinfin study STUDY.json --out DIR ...` and `spinfin merge DIR... --out DIR`: trade studies.
// The work is in studies/ (run_study, merge_outputs); this file only maps options onto it.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "studies/aggregate/outcome_trust.hpp"
#include "studies/output/merge.hpp"
#include "studies/output/output_dir.hpp"
#include "studies/run/distributed.hpp"
#include "studies/run/progress.hpp"
#include "studies/run/runner.hpp"
#include "studies/spec/notice.hpp"
#include "studies/spec/spec.hpp"
#include "tools/spinfin/cli_common.hpp"
#include "tools/spinfin/cli_options.hpp"
#include "tools/spinfin/provenance.hpp"
#include "tools/spinfin/run_answer.hpp"
#include "tools/spinfin/mpi_world.hpp"

namespace spinfin::cli {

namespace {

struct StudyOptions {
  std::string study_file;
  std::string out_dir;
  int threads = 0;
  bool resume = false;
  std::string shard = "0/1";
  bool quiet = false;
  double cache_cap_mb = static_cast<double>(studies::kDefaultCacheByteCap >> 20);
};

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out_dir;
};

}  // namespace

void register_study(CLI::App& app) {
  auto o = std::make_shared<StudyOptions>();
  CLI::App* cmd = app.add_subcommand(
      "study", "a trade study over grids or samples: DIR/results.csv, study.json, and summary.csv, sensitivity.csv "
               "where the design has them");
  as_file(cmd->add_option("STUDY", o->study_file, "study (JSON, docs/studies.md)"), true)->required();
  as_dir(cmd->add_option("--out", o->out_dir, "output folder (created; must be empty or hold this study with --resume)"))
      ->required();
  add_worker_threads(cmd, o->threads);
  cmd->add_flag("--resume", o->resume, "continue the study already in --out (refused if the study changed)");
  cmd->add_option("--shard", o->shard, "run only shard i of N (0-based, contiguous blocks), e.g. 3/64; join with `spinfin merge`")->type_name("I/N");
  add_quiet(cmd, o->quiet);
  cmd->add_option("--cache-cap-mb", o->cache_cap_mb,
                  "memory cap of the tables shared by the samples, MiB (default 512; 0 = no cap): above it the least "
                  "recently used are dropped and rebuilt when needed, with a note in study.json")
      ->check(number_in(0, 1e9, false, false, "MiB"));
  cmd->callback([o] {
    // Everything is validated before the output folder is looked at or anything runs.
    const RunRecord record("study", o->threads);
    const studies::Study study = studies::load_study(o->study_file);
    if (studies::notices_enabled())
      for (const std::string& n : study.notices) std::fprintf(stderr, "spinfin study: note: %s\n", n.c_str());
    if (studies::notices_enabled() && !o->quiet)
      for (const std::string& w : study.warnings) std::fprintf(stderr, "spinfin study: warning: %s\n", w.c_str());
    studies::RunOptions run;
    run.threads = o->threads;
    run.resume = o->resume;
    run.shard = studies::Shard::parse(o->shard);
    run.out_dir = o->out_dir;
    run.cache_byte_cap = static_cast<std::size_t>(o->cache_cap_mb * 1048576.0);
    // Under mpirun rank 0 writes the folder and reports; the other ranks only evaluate.
    studies::Channel* world = mpi_world();
    const bool reporting = mpi_rank() == 0;
    const bool outcomes = studies::UntrustedCounter(study.evaluator ? study.evaluator->outputs() : std::vector<studies::OutputColumn>{},
                                                    study.output_indices).counts_outcomes();
    auto progress = studies::make_stderr_progress(o->quiet || !reporting, outcomes);
    const studies::RunSummary s = world ? studies::run_study_distributed(study, run, *progress, *world)
                                        : studies::run_study(study, run, *progress);
    if (reporting) record.write(o->out_dir);
    if (!o->quiet && reporting) print_study_answer(o->out_dir, study, s, run.shard.sharded());
  });
}

void register_merge(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "join the shards of one study (`study --shard i/N`) into the output of a single run");
  as_dir(cmd->add_option("DIRS", o->dirs, "shard output folders (every shard i/N exactly once)"), true)->required();
  as_dir(cmd->add_option("--out", o->out_dir, "merged output folder"))->required();
  cmd->callback([o] {
    const RunRecord record("merge", 0);
    std::vector<std::filesystem::path> dirs(o->dirs.begin(), o->dirs.end());
    const auto s = studies::merge_outputs(dirs, o->out_dir);
    record.write(o->out_dir);
    std::cerr << o->out_dir << "/results.csv: " << s.rows << " rows from " << s.shards << " shards\n";
  });
}

}  // namespace spinfin::cli
