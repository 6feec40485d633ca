#include "tools/spinfin/run_answer.hpp"

#include <cstdio>
#include <filesystem>

#include "studies/output/most_likely_draws.hpp"
#include "studies/output/outcome_counts.hpp"
#include "studies/spec/json_file.hpp"

namespace spinfin::cli {

void print_study_answer(const std::string& out_dir, const studies::Study& study, const studies::RunSummary& s,
                        bool sharded) {
  std::fprintf(stderr, "%s/results.csv: %llu rows", out_dir.c_str(), static_cast<unsigned long long>(s.total));
  if (s.resumed) std::fprintf(stderr, " (%llu from the earlier run)", static_cast<unsigned long long>(s.resumed));
  if (s.not_ok)
    std::fprintf(stderr, ", %llu%s", static_cast<unsigned long long>(s.not_ok),
                 s.counts_outcomes ? " outcomes decided outside the model" : " with a status other than ok");
  std::fprintf(stderr, "\n");
  // The answer in words: how often each outcome happened, and how much of it in valid flow.
  if (const std::string answer = studies::outcome_answer_line(study, out_dir); !answer.empty())
    std::fprintf(stderr, "%s\n", answer.c_str());
  if (studies::has_most_likely_draws(study) && !sharded)
    for (const std::string& line : studies::most_likely_draw_lines(
             studies::read_ordered_json_file(std::filesystem::path(out_dir) / studies::kMostLikelyDrawsFile, "")))
      std::fprintf(stderr, "%s\n", line.c_str());
}

void print_optimize_answer(const std::string& out_dir, const studies::OptimizeSummary& s) {
  std::fprintf(stderr, "%s/best.json: %s, objective %.9g; %llu evaluations", out_dir.c_str(),
               !s.feasible ? "no feasible design (the least infeasible one)"
               : !s.verdict.empty() ? s.verdict.c_str()
                                    : "best feasible design",
               s.best_objective, static_cast<unsigned long long>(s.evaluations));
  if (s.replayed) std::fprintf(stderr, " (%llu replayed from the earlier run)", static_cast<unsigned long long>(s.replayed));
  std::fprintf(stderr, " in %.1f s\n", s.seconds);
  for (const std::string& line : s.answer) std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace spinfin::cli
