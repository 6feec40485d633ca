#include "tools/spinfin/optimize_answer.hpp"

#include <cstdio>

namespace spinfin::cli {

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
