// `spinfin plot DIR` on a real `spinfin optimize` folder (two starts of the constrained
// Rosenbrock problem, test-only kind): the design space (every evaluation over x, y, the best
// design, the constraint boundary) beside the convergence of each start, the constraint violation
// and the design variables - counted as pixels of each start's colour and of the red crosses of
// the infeasible evaluations, and read off the figure objects (tools/report/figure_facts.py,
// tools/report/optimization_figure.py, optimization_space.py).
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/png.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

// matplotlib's default cycle: start 0, start 1; red marks infeasible evaluations.
const char* const kStart0 = "#1f77b4";
const char* const kStart1 = "#ff7f0e";
const char* const kInfeasible = "#d62728";

TEST(CliPlotOptimization, DrawsEachStartsConvergenceViolationAndVariables) {
  enable_test_evaluators();
  TempDir dir("plot-opt");
  write_text(dir.path() / "o.json", R"({"name": "rosenbrock-disk", "kind": "rosenbrock", "base": {"x": 0, "y": 0},
    "variables": [{"path": "x", "min": -2, "max": 2, "initial": -1.2}, {"path": "y", "min": -2, "max": 2, "initial": 1}],
    "objective": {"minimize": "rosenbrock"}, "constraints": [{"output": "disk", "max": 1}],
    "stop": {"max_evaluations": 120}, "multistart": {"starts": 2, "seed": 3}})");
  ASSERT_EQ(run_cli("optimize " + (dir / "o.json") + " --quiet --out " + (dir / "opt")).exit_code, 0);
  const std::string history = slurp(dir.path() / "opt/history.csv");
  ASSERT_NE(history.find(",false,ok,"), std::string::npos) << "the run has no infeasible evaluation to draw";

  const CliResult r = run_cli("plot " + (dir / "opt"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, (dir / "opt/plot.png") + "\n");
  const PngImage png = read_png(dir.path() / "opt/plot.png");
  ASSERT_GT(png.width, 100u);
  // The design space on the left, four panels (objective, violation, x, y) stacked on the right.
  EXPECT_GT(png.width, png.height);
  for (const auto& [what, colour, least] : {std::tuple{"start 0", kStart0, 1500u}, std::tuple{"start 1", kStart1, 1500u},
                                            std::tuple{"infeasible crosses", kInfeasible, 30u}}) {
    const std::size_t n = pixels_of_colour(png, colour);
    EXPECT_GT(n, least) << what << " (" << colour << ") is not drawn: " << n << " pixels";
    RecordProperty(std::string("pixels_") + what, std::to_string(n));
  }

  // The design space: every evaluation at its (x, y), feasible or not as history.csv says, the
  // best design where best.json puts it, the disk's boundary (evaluations on both sides of it).
  const CliResult facts_run = run_command("/usr/bin/python3 " + source_path("tools/report/figure_facts.py") + " " + (dir / "opt"));
  ASSERT_EQ(facts_run.exit_code, 0) << facts_run.err;
  const auto space = nlohmann::json::parse(facts_run.out)[0]["panels"][0];
  EXPECT_EQ(space["title"], "design space: best design feasible") << space["title"];
  const auto& series = space["series"];
  std::size_t feasible = 0, rows = 0;
  for (std::size_t at = history.find(",true,ok,"); at != std::string::npos; at = history.find(",true,ok,", at + 1)) ++feasible;
  for (char c : history) rows += c == '\n';
  ASSERT_TRUE(series.contains("feasible evaluation")) << space.dump();
  EXPECT_EQ(series["feasible evaluation"][0].size(), feasible);
  EXPECT_EQ(series["feasible evaluation"][0].size() + series["infeasible evaluation"][0].size(), rows - 1);
  EXPECT_TRUE(series.contains("constraint boundary (interpolated)")) << space.dump();
  const auto best = nlohmann::json::parse(slurp(dir.path() / "opt/best.json"))["best"]["variables"];
  EXPECT_EQ(series["best design"][0][0], best["x"]);
  EXPECT_EQ(series["best design"][1][0], best["y"]);
}

}  // namespace
}  // namespace spinfin::test
