// summary.csv of a nested trajectory study from a results.csv written by hand: each outcome is
// trusted by its own status column (lock_in_status, ...), not by the row's status; the status
// columns are read back by name and not summarised as numbers.
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "studies/output/csv.hpp"
#include "studies/output/summary_csv.hpp"
#include "studies/spec/spec.hpp"
#include "tests/studies/study_test_support.hpp"

namespace spinfin::studies {
namespace {

using test::TempDir;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

TEST(StudiesSummaryCsv, OutcomesAreTrustedByTheirOwnStatus) {
  TempDir dir("summary-csv");
  // One outer point (trim 1 deg), four inner draws of the initial spin; only lock_in, the margin
  // and lock_in's status written (in the kind's order).
  const std::string scenario = std::string(SPINFIN_SOURCE_DIR) + "/configs/scenarios/linear-reentry-demo.json";
  test::write_text(dir.path() / "s.json", R"({"kind": "trajectory", "base": ")" + scenario + R"(",
    "parameters": [{"path": "aero.trim_alpha_deg", "values": [1]}],
    "outputs": ["lock_in", "lock_in_status", "lock_in_margin"],
    "design": {"type": "grid", "inner": {"type": "grid", "parameters": [{"path": "initial.spin_hz", "values": [1, 2, 3, 4]}],
      "worst": {"output": "lock_in_margin", "sense": "min"}}}})");
  const Study study = load_study(dir.path() / "s.json");
  ASSERT_EQ(study.columns(), (std::vector<std::string>{"sample", "outer_sample", "inner_sample", "trim_alpha_deg", "spin_hz",
                                                       "lock_in", "lock_in_margin", "lock_in_status", "status", "message"}));
  // Rows: captured in valid flow, flagged later; captured under the flag; passed in valid flow;
  // an error (no flight, not counted).
  const std::string rows = csv_header(study.columns()) +
                           "0,0,0,1,1,true,-0.5,ok,leeward_expansion_limit,later\n"
                           "1,0,1,1,2,true,-0.3,leeward_expansion_limit,leeward_expansion_limit,early\n"
                           "2,0,2,1,3,false,0.4,ok,ok,\n"
                           "3,0,3,1,4,,,,error,threw\n";
  test::write_text(dir.path() / "results.csv", rows);
  write_summary_csv(study, dir.path());
  std::istringstream in(test::slurp(dir.path() / "summary.csv"));
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  const auto h = split(header), v = split(line);
  std::map<std::string, std::string> cell;
  for (std::size_t k = 0; k < h.size() && k < v.size(); ++k) cell[h[k]] = v[k];
  EXPECT_EQ(cell["ok_samples"], "1");
  EXPECT_EQ(cell["flagged_samples"], "2");
  EXPECT_EQ(cell["lock_in_count"], "2");
  EXPECT_EQ(cell["lock_in_count_ok"], "1");        // sample 0: captured before its flag
  EXPECT_EQ(cell["lock_in_decided_ok"], "2");      // samples 0 and 2
  EXPECT_EQ(cell["lock_in_decided_not_ok"], "1");  // sample 1
  EXPECT_NEAR(std::stod(cell["lock_in_probability"]), 2.0 / 3.0, 1e-15);
  EXPECT_EQ(cell["worst_inner_sample"], "0");  // the smallest counted margin
  for (const std::string& c : h) EXPECT_EQ(c.find("lock_in_status"), std::string::npos) << c << ": a status is no number";
}

}  // namespace
}  // namespace spinfin::studies
