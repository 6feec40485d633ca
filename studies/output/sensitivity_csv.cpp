#include "studies/output/sensitivity_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>

#include "engine/core/atomic_file.hpp"
#include "studies/aggregate/sobol_indices.hpp"
#include "studies/output/csv.hpp"
#include "studies/output/output_dir.hpp"
#include "studies/output/output_error.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;

std::vector<std::string> sensitivity_columns() {
  return {"output", "parameter", "first_order", "first_order_low", "first_order_high",
          "total", "total_low", "total_high", "base_points"};
}

namespace {

// An output cell read back: true / false as 1 / 0, a number as written, empty as NaN.
double cell_value(std::string_view cell, bool boolean) {
  if (boolean) return cell == "true" ? 1.0 : cell == "false" ? 0.0 : NAN;
  double v = NAN;
  if (!cell.empty()) std::from_chars(cell.data(), cell.data() + cell.size(), v);
  return v;
}

}  // namespace

void write_sensitivity_csv(const Study& study, const fs::path& dir) {
  if (study.design.type != DesignType::sobol || study.inner)
    throw std::invalid_argument("write_sensitivity_csv: the study is not a sobol design");
  const std::vector<OutputColumn> outputs = study.selected_outputs();
  const std::size_t params = study.parameters.size(), first_output = 1 + params, rows_per_block = params + 2;
  const fs::path csv = dir / kResultsFile;
  std::ifstream in(csv, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line) || line + "\n" != csv_header(study.columns()))
    throw OutputDirError(csv.string() + ": missing or not this study's results (header differs)");
  // values[output][sample]
  const std::uint64_t samples = study.design.samples * rows_per_block;
  std::vector<std::vector<double>> values(outputs.size(), std::vector<double>(samples));
  for (std::uint64_t i = 0; i < samples; ++i) {
    std::uint64_t index = 0;
    if (!std::getline(in, line) || in.eof() || !leading_index(line, index) || index != i)
      throw OutputDirError(csv.string() + ": incomplete or damaged at sample " + std::to_string(i) +
                           "; finish the run with --resume before computing its sensitivity indices");
    for (std::size_t k = 0; k < outputs.size(); ++k) values[k][i] = cell_value(csv_field(line, first_output + k), outputs[k].boolean);
  }
  AtomicFile file(dir / kSensitivityFile);
  file.write(csv_header(sensitivity_columns()));
  std::string text;
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    if (outputs[k].status) continue;  // a validity status (lock_in_status, ...) has no variance to split
    std::vector<SobolBlock> blocks;
    for (std::uint64_t j = 0; j < study.design.samples; ++j) {
      const double* f = &values[k][j * rows_per_block];
      if (std::any_of(f, f + rows_per_block, [](double v) { return std::isnan(v); })) continue;
      blocks.push_back({f[0], f[1], std::vector<double>(f + 2, f + rows_per_block)});
    }
    const std::vector<SobolIndex> indices = sobol_indices(blocks, study.design.seed);
    for (std::size_t p = 0; p < params; ++p) {
      text.clear();
      append_text(text, outputs[k].name);
      text += ',';
      append_text(text, study.parameters[p].column);
      const SobolIndex& s = indices.empty() ? SobolIndex{NAN, NAN, NAN, NAN, NAN, NAN} : indices[p];
      for (const double v : {s.first, s.first_low, s.first_high, s.total, s.total_low, s.total_high}) {
        text += ',';
        append_number(text, v);
      }
      text += ',';
      append_integer(text, blocks.size());
      text += '\n';
      file.write(text);
    }
  }
  file.commit();
}

}  // namespace spinfin::studies
