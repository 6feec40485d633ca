#include "studies/output/summary_csv.hpp"

#include <fstream>

#include "engine/core/atomic_file.hpp"
#include "studies/design/design.hpp"
#include "studies/output/csv.hpp"
#include "studies/output/output_dir.hpp"
#include "studies/output/output_error.hpp"
#include "studies/spec/spec_design.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;

std::vector<std::string> summary_columns(const Study& study) {
  std::vector<std::string> c = {"outer_sample"};
  for (const auto& p : study.parameters) c.push_back(p.column);
  c.insert(c.end(), {"inner_samples", "ok_samples", "flagged_samples"});
  const AggregateOptions& o = study.inner->summary;
  for (const OutputColumn& out : study.selected_outputs()) {
    if (out.boolean) {
      for (const char* s : {"_count", "_count_ok", "_decided_ok", "_decided_not_ok", "_probability", "_probability_low",
                            "_probability_high"})
        c.push_back(out.name + s);
      continue;
    }
    if (!out.numeric()) continue;
    for (const char* s : {"mean_", "min_", "max_"}) c.push_back(s + out.name);
    for (const double q : o.quantiles) c.push_back(quantile_name(q) + "_" + out.name);
  }
  if (!o.worst_output.empty()) c.insert(c.end(), {"worst_sample", "worst_inner_sample"});
  return c;
}

void append_summary_row(std::string& out, const Study& study, std::uint64_t outer, std::uint64_t first_sample,
                        const std::vector<std::string>& outer_cells, const SampleStats& a) {
  append_integer(out, outer);
  for (const std::string& cell : outer_cells) out += ',' + cell;
  out += ',';
  append_integer(out, a.samples);
  out += ',';
  append_integer(out, a.ok);
  out += ',';
  append_integer(out, a.flagged);
  std::size_t number = 0, outcome = 0;
  const auto cell = [&](double v) {
    out += ',';
    append_number(out, v);  // empty when NaN: no ok row to say it
  };
  for (const OutputColumn& column : study.selected_outputs()) {
    if (column.boolean) {
      const OutcomeStats& s = a.outcomes[outcome++];
      out += ',';
      append_integer(out, s.count);
      out += ',';
      append_integer(out, s.count_ok);
      out += ',';
      append_integer(out, s.decided_ok);
      out += ',';
      append_integer(out, s.trials - s.decided_ok);
      cell(s.probability);
      cell(s.trials > 0 ? s.interval.low : kNoValue);
      cell(s.trials > 0 ? s.interval.high : kNoValue);
      continue;
    }
    if (!column.numeric()) continue;
    const NumberStats& s = a.numbers[number++];
    cell(s.mean), cell(s.min), cell(s.max);
    for (const double q : s.quantiles) cell(q);
  }
  if (!study.inner->summary.worst_output.empty()) {
    out += ',';
    if (a.worst) append_integer(out, first_sample + *a.worst);
    out += ',';
    if (a.worst) append_integer(out, *a.worst);
  }
  out += '\n';
}


void write_summary_csv(const Study& study, const fs::path& dir) {
  if (!study.inner) throw std::invalid_argument("write_summary_csv: the study is not nested");
  const Design design(study);
  const std::vector<OutputColumn> outputs = study.selected_outputs();
  const std::size_t first_param = 3, outer_params = study.parameters.size();
  const std::size_t first_output = first_param + study.sample_parameters().size();
  const fs::path csv = dir / kResultsFile;
  std::ifstream in(csv, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line) || line + "\n" != csv_header(study.columns()))
    throw OutputDirError(csv.string() + ": missing or not this study's results (header differs)");
  AtomicFile file(dir / kSummaryFile);
  file.write(csv_header(summary_columns(study)));
  std::vector<Row> rows;
  std::vector<std::string> outer_cells;
  std::string text;
  for (std::uint64_t outer = 0; outer < design.outer_size(); ++outer) {
    rows.clear();
    outer_cells.clear();
    const std::uint64_t first = outer * design.inner_size();
    for (std::uint64_t j = 0; j < design.inner_size(); ++j) {
      std::uint64_t index = 0;
      if (!std::getline(in, line) || in.eof() || !leading_index(line, index) || index != first + j)
        throw OutputDirError(csv.string() + ": incomplete or damaged at sample " + std::to_string(first + j) +
                             "; finish the run with --resume before summarising it");
      if (j == 0)
        for (std::size_t k = 0; k < outer_params; ++k) outer_cells.emplace_back(csv_field(line, first_param + k));
      rows.push_back(read_row(line, first_output, outputs));
    }
    text.clear();
    append_summary_row(text, study, outer, first, outer_cells, aggregate_rows(rows, outputs, study.inner->summary));
    file.write(text);
  }
  file.commit();
}

}  // namespace spinfin::studies
