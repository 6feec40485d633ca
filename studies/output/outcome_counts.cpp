#include "studies/output/outcome_counts.hpp"

#include <cmath>
#include <fstream>

#include "studies/aggregate/outcome_trust.hpp"
#include "studies/output/csv.hpp"
#include "studies/output/output_dir.hpp"

namespace spinfin::studies {

std::string outcome_answer_line(const Study& study, const std::filesystem::path& dir) {
  const std::vector<OutputColumn> outputs = study.selected_outputs();
  std::vector<std::size_t> outcomes;
  for (std::size_t k = 0; k < outputs.size(); ++k)
    if (outputs[k].boolean) outcomes.push_back(k);
  if (outcomes.empty()) return "";
  const auto status_columns = decision_status_columns(outputs);
  const std::size_t first_output = study.columns().size() - 2 - outputs.size();  // ..., outputs, status, message
  std::vector<std::uint64_t> yes(outputs.size()), valued(outputs.size()), trusted(outputs.size());
  std::ifstream in(dir / kResultsFile, std::ios::binary);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    const Row row = read_row(line, first_output, outputs);
    for (const std::size_t k : outcomes) {
      if (std::isnan(row.values[k])) continue;
      ++valued[k];
      if (row.values[k] < 0.5) continue;
      ++yes[k];
      trusted[k] += decided_ok(row, status_columns, k) ? 1 : 0;
    }
  }
  const std::string rows = study.kind == "trajectory" ? " flights" : " rows";
  std::string text;
  for (const std::size_t k : outcomes) {
    if (!text.empty()) text += "; ";
    text += outputs[k].name + " in " + std::to_string(yes[k]) + " of " + std::to_string(valued[k]) +
            (text.empty() ? rows : std::string()) + " (" + std::to_string(trusted[k]) + " decided in valid flow)";
  }
  return text;
}

}  // namespace spinfin::studies
