#pragma once
// spinfin._core.read_plain_csv, behind Flight.trajectory (tools/python/spinfin/__init__.py).
#include <pybind11/pybind11.h>

namespace spinfin::python {

namespace py = pybind11;

// The text of a CSV without quoted fields (trajectory.csv) as {column: values}, each column typed as
// pandas.read_csv(float_precision="round_trip") types it: int64 when every cell is an integer,
// float64 when every cell is a number or empty (NaN), bool for true/false (objects True, False,
// NaN with empty cells), else str (empty: NaN). Numbers go through std::from_chars, correctly
// rounded like Python's float(): the same doubles, several times faster than pandas' round-trip
// parser (docs/performance.md). None when the file has quotes or ragged rows (pandas reads it then).
py::object read_plain_csv(const py::bytes& data);

}  // namespace spinfin::python
