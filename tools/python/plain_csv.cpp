// spinfin._core.read_plain_csv: trajectory.csv into numpy columns (see plain_csv.hpp).
#include "tools/python/plain_csv.hpp"

#include <pybind11/numpy.h>

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

namespace spinfin::python {
namespace {

// One column's cells classified and parsed (without the GIL, columns in parallel).
struct ParsedColumn {
  enum class Type { integers, numbers, booleans, objects } type = Type::numbers;
  bool empties = false;
  std::vector<double> numbers;
  std::vector<long long> integers;
};

bool is_integer_text(std::string_view x) {
  std::size_t i = x.front() == '-' ? 1 : 0;
  if (i == x.size() || x.size() > 18) return false;  // 18 digits always fit a long long
  for (; i < x.size(); ++i)
    if (x[i] < '0' || x[i] > '9') return false;
  return true;
}

ParsedColumn parse_column(const std::vector<std::string_view>& cells, std::size_t column, std::size_t columns) {
  const std::size_t rows = cells.size() / columns;
  ParsedColumn c;
  c.numbers.resize(rows);
  bool integers = rows > 0, numbers = true, booleans = rows > 0;
  for (std::size_t i = 0; i < rows; ++i) {
    const std::string_view x = cells[i * columns + column];
    if (x.empty()) {
      c.numbers[i] = NAN;
      integers = false;
      c.empties = true;
      continue;
    }
    booleans = booleans && (x == "true" || x == "false");
    if (!numbers) continue;
    const auto [end, ec] = std::from_chars(x.data(), x.data() + x.size(), c.numbers[i]);
    if (ec != std::errc() || end != x.data() + x.size()) numbers = integers = false;
    else integers = integers && is_integer_text(x);
  }
  if (integers) {
    c.type = ParsedColumn::Type::integers;
    c.integers.resize(rows);
    for (std::size_t i = 0; i < rows; ++i) {
      const std::string_view x = cells[i * columns + column];
      std::from_chars(x.data(), x.data() + x.size(), c.integers[i]);
    }
  } else if (!numbers) {
    c.type = booleans ? ParsedColumn::Type::booleans : ParsedColumn::Type::objects;
  }
  return c;
}

}  // namespace

py::object read_plain_csv(const py::bytes& data) {
  const std::string_view text = data;  // the bytes object outlives the parse: no copy
  std::vector<std::string_view> header, cells;
  std::vector<ParsedColumn> parsed;
  bool plain = true;
  {
    py::gil_scoped_release release;
    plain = text.find('"') == std::string_view::npos;
    std::size_t columns = 0;
    for (std::size_t pos = 0; plain && pos < text.size();) {
      const std::size_t eol = std::min(text.find('\n', pos), text.size());
      std::vector<std::string_view>& into = columns == 0 ? header : cells;
      const std::size_t before = into.size();
      for (std::size_t cell = pos;;) {
        const std::size_t comma = std::min(text.find(',', cell), eol);
        into.emplace_back(text.data() + cell, comma - cell);
        if (comma == eol) break;
        cell = comma + 1;
      }
      if (columns == 0) columns = header.size();
      else if (into.size() - before != columns) plain = false;
      pos = eol + 1;
    }
    if (plain && !header.empty()) {
      parsed.resize(header.size());
      tbb::parallel_for(std::size_t{0}, header.size(), [&](std::size_t j) { parsed[j] = parse_column(cells, j, header.size()); });
    }
  }
  if (!plain || header.empty()) return py::none();
  const std::size_t columns = header.size(), rows = cells.size() / columns;
  py::dict out;
  for (std::size_t j = 0; j < columns; ++j) {
    const ParsedColumn& c = parsed[j];
    const py::str name(std::string(header[j]));
    const auto n = static_cast<py::ssize_t>(rows);
    if (c.type == ParsedColumn::Type::integers) {
      out[name] = py::array_t<long long>(n, c.integers.data());
    } else if (c.type == ParsedColumn::Type::numbers) {
      out[name] = py::array_t<double>(n, c.numbers.data());
    } else if (c.type == ParsedColumn::Type::booleans && !c.empties) {
      py::array_t<bool> b(n);
      for (std::size_t i = 0; i < rows; ++i) b.mutable_data()[i] = cells[i * columns + j] == "true";
      out[name] = b;
    } else {  // text, or yes/no with gaps (pandas: objects True, False, NaN)
      const bool booleans = c.type == ParsedColumn::Type::booleans;
      py::list objects(rows);
      for (std::size_t i = 0; i < rows; ++i) {
        const std::string_view x = cells[i * columns + j];
        objects[i] = x.empty() ? py::object(py::float_(NAN))
                     : booleans ? py::object(py::bool_(x == "true"))
                                : py::object(py::str(x.data(), x.size()));
      }
      out[name] = objects;
    }
  }
  return out;
}

}  // namespace spinfin::python
