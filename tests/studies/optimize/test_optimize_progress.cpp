// The optimizer's progress line on stderr (issue 14 item 5): evaluations of the budget, the best
// feasible objective so far, elapsed time and an ETA by the budget at the rate of this run's own
// evaluations (replayed ones from a resumed history cost nothing and give no rate).
#include <algorithm>
#include <cstdio>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "studies/optimize/optimize_progress.hpp"

namespace spinfin::studies {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

template <class Calls>
std::string captured(bool terminal, Calls calls) {
  std::FILE* f = std::tmpfile();
  {
    StreamOptimizeProgress p(f, terminal, std::chrono::milliseconds(0));  // period 0: every update prints
    calls(p);
  }
  std::rewind(f);
  std::string text;
  for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) text += static_cast<char>(c);
  std::fclose(f);
  return text;
}

TEST(OptimizeProgress, LinesGiveTheBudgetTheBestFeasibleObjectiveAndAnEta) {
  const std::string t = captured(false, [](StreamOptimizeProgress& p) {
    p.start(80, 0);
    p.update(10, 0, std::nullopt);
    p.update(20, 0, 0.0036600004708112676);
    p.finish(65, 0, 0.0036600004708112676);
  });
  EXPECT_THAT(t, Not(HasSubstr("\r")));
  EXPECT_THAT(t, HasSubstr("optimize: 10/80 evaluations, best feasible objective none feasible yet, 0:00 elapsed, ETA "));
  EXPECT_THAT(t, HasSubstr("optimize: 20/80 evaluations, best feasible objective 0.00366, "));
  // The last line: what was done (a start may stop before its budget), no ETA.
  EXPECT_THAT(t, HasSubstr("optimize: done, 65/80 evaluations, best feasible objective 0.00366, 0:00 elapsed\n"));
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 3);
}

TEST(OptimizeProgress, ReplayedEvaluationsGiveNoRate) {
  const std::string t = captured(false, [](StreamOptimizeProgress& p) {
    p.start(100, 40);
    p.update(40, 40, 1.5);
  });
  EXPECT_THAT(t, HasSubstr("resuming: 40 evaluations of the earlier run are replayed from its history\n"));
  EXPECT_THAT(t, HasSubstr("optimize: 40/100 evaluations, best feasible objective 1.5, 0:00 elapsed\n"));
  EXPECT_THAT(t, Not(HasSubstr("ETA")));  // nothing computed yet: no rate to extrapolate
}

TEST(OptimizeProgress, TerminalsRedrawOneLine) {
  const std::string t = captured(true, [](StreamOptimizeProgress& p) {
    p.start(100, 0);
    p.update(1, 0, std::nullopt);  // within 100 ms of the start: not redrawn yet
    p.finish(100, 0, 1.5);
  });
  EXPECT_EQ(t, "\roptimize: done, 100/100 evaluations, best feasible objective 1.5, 0:00 elapsed\n");
}

}  // namespace
}  // namespace spinfin::studies
