#include "studies/optimize/history.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "studies/output/csv.hpp"
#include "studies/output/output_error.hpp"

namespace spinfin::studies {

namespace {

bool read_number(std::string_view field, double& x) {
  if (field.empty()) {
    x = NAN;
    return true;
  }
  const auto r = std::from_chars(field.data(), field.data() + field.size(), x);
  return r.ec == std::errc() && r.ptr == field.data() + field.size();
}

bool read_index(std::string_view field, std::uint64_t& v) {
  const auto r = std::from_chars(field.data(), field.data() + field.size(), v);
  return r.ec == std::errc() && r.ptr == field.data() + field.size();
}

// Metric columns in the order they are written: the objective first (as `objective`), then the others.
std::vector<std::size_t> metric_order(const HistoryLayout& layout) {
  std::vector<std::size_t> order = {layout.objective_metric};
  for (std::size_t k = 0; k < layout.metrics.size(); ++k)
    if (k != layout.objective_metric) order.push_back(k);
  return order;
}

}  // namespace

std::vector<std::string> HistoryLayout::columns() const {
  std::vector<std::string> c;
  if (stages) c.push_back("stage");
  if (!case_column.empty()) c.push_back(case_column);
  c.insert(c.end(), {"start", "evaluation"});
  c.insert(c.end(), variables.begin(), variables.end());
  for (const std::size_t k : metric_order(*this)) c.push_back(k == objective_metric ? "objective" : metrics[k]);
  c.insert(c.end(), {"max_violation", "feasible", "status", "message"});
  return c;
}

HistoryLayout history_layout(const OptimizerSettings& settings, const std::vector<std::string>& metrics,
                             const std::string& case_column, const std::vector<nlohmann::json>& case_values) {
  HistoryLayout h;
  h.case_column = case_column;
  for (const auto& v : case_values) {
    std::string text;
    append_value(text, v);
    h.case_texts.push_back(text);
  }
  for (const auto& v : settings.variables) h.variables.push_back(v.name);
  h.metrics = metrics;
  h.objective_metric = settings.objective.metric;
  return h;
}

void append_history_row(std::string& out, const HistoryLayout& layout, const Record& r) {
  if (layout.stages) append_integer(out, r.stage), out += ',';
  if (!layout.case_column.empty()) out += layout.case_texts[r.case_index], out += ',';
  append_integer(out, r.start);
  out += ',';
  append_integer(out, r.evaluation);
  for (const double x : r.x) out += ',', append_number(out, x);
  for (const std::size_t k : metric_order(layout)) out += ',', append_number(out, k < r.result.metrics.size() ? r.result.metrics[k] : NAN);
  out += ',';
  if (!r.assessment.failed) append_number(out, r.assessment.max_violation);
  out += r.assessment.feasible ? ",true," : ",false,";
  out.append(status_name(r.result.status));
  out += ',';
  append_text(out, r.result.message);
  out += '\n';
}

std::string history_text(const HistoryLayout& layout, const std::vector<std::vector<Record>>& per_start) {
  std::string text = csv_header(layout.columns());
  for (const auto& records : per_start)
    for (const Record& r : records) append_history_row(text, layout, r);
  return text;
}

std::vector<Record> read_history(const std::string& text, const std::string& file, const HistoryLayout& layout) {
  const std::string header = csv_header(layout.columns());
  if (text.rfind(header, 0) != 0)
    throw OutputDirError(file + ": the header does not match this optimization; delete the folder to start over");
  const std::size_t width = layout.columns().size();
  std::vector<Record> records;
  std::size_t at = header.size(), row = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) break;  // a partial last line
    const std::string_view line(text.data() + at, end - at);
    at = end + 1, ++row;
    const auto damaged = [&](const std::string& why) {
      return OutputDirError(file + ": row " + std::to_string(row) + " " + why + "; delete the folder to start over");
    };
    const std::vector<std::string_view> f = csv_fields(line);
    if (f.size() != width) throw damaged("has " + std::to_string(f.size()) + " fields, not " + std::to_string(width));
    Record r;
    std::size_t k = 0;
    if (layout.stages && !read_index(f[k++], r.stage)) throw damaged("has no stage index");
    if (!layout.case_column.empty()) {
      const auto it = std::find(layout.case_texts.begin(), layout.case_texts.end(), f[k++]);
      if (it == layout.case_texts.end()) throw damaged("names no case of this optimization");
      r.case_index = static_cast<std::size_t>(it - layout.case_texts.begin());
    }
    if (!read_index(f[k], r.start) || !read_index(f[k + 1], r.evaluation)) throw damaged("has no start and evaluation index");
    k += 2;
    r.x.resize(layout.variables.size());
    for (double& x : r.x)
      if (!read_number(f[k++], x) || !std::isfinite(x)) throw damaged("has a variable that is not a number");
    r.result.metrics.assign(layout.metrics.size(), NAN);
    for (const std::size_t metric : metric_order(layout))
      if (!read_number(f[k++], r.result.metrics[metric])) throw damaged("has a metric that is not a number");
    k += 2;  // max_violation and feasible follow from the metrics
    const auto status = status_named(f[k]);
    if (!status) throw damaged("has an unknown status");
    r.result.status = *status;
    r.result.message = csv_unquote(f[k + 1]);
    records.push_back(std::move(r));
  }
  return records;
}

}  // namespace spinfin::studies
