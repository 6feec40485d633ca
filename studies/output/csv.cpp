#include "studies/output/csv.hpp"

#include <charconv>
#include <cmath>

#include "engine/core/status.hpp"

namespace spinfin::studies {

void append_number(std::string& out, double x) {
  if (!std::isfinite(x)) return;
  if (x == 0.0) x = 0.0;  // -0 and 0 print alike
  char buf[32];
  if (std::fabs(x) < 1e15 && x == std::trunc(x)) {  // whole numbers as integers: 1000000, not 1e+06
    const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<long long>(x));
    out.append(buf, r.ptr);
    return;
  }
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

void append_integer(std::string& out, std::uint64_t x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, r.ptr);
}

void append_text(std::string& out, std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) {
    out.append(text);
    return;
  }
  out += '"';
  for (const char c : text) {
    if (c == '"') out += "\"\"";
    else if (c == '\n' || c == '\r') out += ' ';  // one row is one line: resume and merge rely on it
    else out += c;
  }
  out += '"';
}

void append_value(std::string& out, const nlohmann::json& v) {
  if (v.is_number_unsigned()) append_integer(out, v.get<std::uint64_t>());
  else if (v.is_number_integer()) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v.get<std::int64_t>());
    out.append(buf, r.ptr);
  } else if (v.is_number()) append_number(out, v.get<double>());
  else if (v.is_string()) append_text(out, v.get<std::string>());
  else if (v.is_boolean()) out += v.get<bool>() ? "true" : "false";
}

std::string csv_header(const std::vector<std::string>& columns) {
  std::string h;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (i) h += ',';
    append_text(h, columns[i]);
  }
  return h + '\n';
}

void append_row(std::string& out, std::uint64_t index, const std::vector<nlohmann::json>& values,
                const Row& row, const std::vector<OutputColumn>& outputs,
                const std::vector<std::size_t>& output_indices) {
  append_integer(out, index);
  for (const auto& v : values) out += ',', append_value(out, v);
  for (const std::size_t k : output_indices) {
    out += ',';
    if (k >= row.values.size()) continue;
    if (k < outputs.size() && outputs[k].boolean) {
      if (std::isfinite(row.values[k])) out += row.values[k] != 0.0 ? "true" : "false";
    } else if (k < outputs.size() && outputs[k].status) {
      if (const auto s = status_of_value(row.values[k])) out.append(status_name(*s));
    } else {
      append_number(out, row.values[k]);
    }
  }
  out += ',';
  out.append(status_name(row.status));
  out += ',';
  append_text(out, row.message);
  out += '\n';
}

std::vector<std::string_view> csv_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  bool quoted = false;
  for (std::size_t i = 0; i <= line.size(); ++i) {
    if (i < line.size() && line[i] == '"') quoted = !quoted;  // "" inside quotes toggles twice
    if (i == line.size() || (line[i] == ',' && !quoted)) fields.push_back(line.substr(start, i - start)), start = i + 1;
  }
  return fields;
}

std::string_view csv_field(std::string_view line, std::size_t k) {
  const auto fields = csv_fields(line);
  return k < fields.size() ? fields[k] : std::string_view();
}

std::string csv_unquote(std::string_view field) {
  if (field.size() < 2 || field.front() != '"' || field.back() != '"') return std::string(field);
  std::string text;
  for (std::size_t i = 1; i + 1 < field.size(); ++i) {
    text += field[i];
    if (field[i] == '"' && field[i + 1] == '"') ++i;
  }
  return text;
}

bool leading_index(std::string_view line, std::uint64_t& index) {
  const auto r = std::from_chars(line.data(), line.data() + line.size(), index);
  return r.ec == std::errc() && r.ptr != line.data() && (r.ptr == line.data() + line.size() || *r.ptr == ',');
}

Row read_row(std::string_view line, std::size_t first_output, const std::vector<OutputColumn>& outputs) {
  const std::vector<std::string_view> fields = csv_fields(line);
  const auto field = [&](std::size_t k) { return k < fields.size() ? fields[k] : std::string_view(); };
  Row r;
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    const std::string_view cell = field(first_output + k);
    double v = kNoValue;
    if (outputs[k].boolean) {
      if (cell == "true") v = 1.0;
      else if (cell == "false") v = 0.0;
    } else if (outputs[k].status) {
      if (const auto s = status_named(cell)) v = status_value(*s);
    } else if (!cell.empty()) {
      std::from_chars(cell.data(), cell.data() + cell.size(), v);
    }
    r.values.push_back(v);
  }
  r.status = status_named(field(first_output + outputs.size())).value_or(Status::error);
  return r;
}

}  // namespace spinfin::studies
