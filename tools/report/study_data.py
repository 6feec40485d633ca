"""Reading a study, optimization or flight folder into plain columns, and column-name labels with units.

Used by plot_study.py. A study folder holds results.csv (sample, parameters, outputs, status,
message) and study.json (the record written by `spinfin study`: {"study": resolved study, ...});
a nested study (design.inner) also DIR/summary.csv, one row per outer point (read as `Summary`);
an optimization folder holds history.csv (evaluation, objective, feasible, design variables) and
optimization.json; a flight folder (`spinfin fly`) trajectory.csv and summary.json. Empty CSV cells are missing values (NaN here), never zeros.
"""
import csv
import json
import math
import os

# Unit suffixes of CSV column names (docs: every column name carries its unit), longest first so
# that `speed_m_s` reads "m/s" and not "s".
UNIT_SUFFIXES = [
    ("_kg_m3", "kg/m³"), ("_kg_m2", "kg·m²"), ("_m_s2", "m/s²"), ("_m_s", "m/s"), ("_deg_s", "deg/s"),
    ("_rad_s", "rad/s"), ("_w_m2", "W/m²"), ("_deg", "deg"), ("_rad", "rad"), ("_hz", "Hz"),
    ("_kg", "kg"), ("_Pa", "Pa"), ("_pa", "Pa"), ("_N", "N"), ("_K", "K"), ("_m", "m"), ("_s", "s"),
]
# Names whose usual symbol reads better than the column name.
PRETTY_NAMES = {
    "mach": "Mach", "cl_phi1": "Clφ1", "cl_cant": "Clδ·δc", "cl": "Cl", "cp": "Cp",
    "surface_cp": "surface Cp",
}


def words(stem):
    if stem in PRETTY_NAMES:
        return PRETTY_NAMES[stem]
    return " ".join("Mach" if w == "mach" else w for w in stem.split("_"))


def label(column):
    """`alpha_deg` -> "alpha (deg)", `density_kg_m3` -> "density (kg/m³)", `mach` -> "Mach",
    summary.csv's `lock_in_probability` -> "P(lock_in)"."""
    if column.endswith("_probability") and len(column) > len("_probability"):
        return f"P({column[: -len('_probability')]})"
    for suffix, unit in UNIT_SUFFIXES:
        if column.endswith(suffix) and len(column) > len(suffix):
            return f"{words(column[: -len(suffix)])} ({unit})"
    return words(column)


class Choice:
    """--x, --y, --color, --facet as given (None when not)."""

    def __init__(self, x=None, y=None, color=None, facet=None):
        self.x, self.y, self.color, self.facet = x, y, color, facet

    def given(self):
        return any(v for v in (self.x, self.y, self.color, self.facet))

    def names(self):
        return [n for n in (self.x, self.y, self.color) if n] + ((self.facet or "").split(",") if self.facet else [])


class FolderError(Exception):
    """The folder is not something we can plot; the message is one line for stderr."""


def to_number(text):
    """A CSV cell as float, or None when it is not a number ("" is NaN: a missing value)."""
    t = text.strip()
    if t == "":
        return math.nan
    low = t.lower()
    if low in ("true", "false"):
        return 1.0 if low == "true" else 0.0
    try:
        return float(t)
    except ValueError:
        return None


class Table:
    """Columns of a CSV: `raw[name]` strings, `num[name]` floats when every cell is numeric."""

    def __init__(self, path):
        try:
            with open(path, newline="") as f:
                reader = csv.reader(f)
                self.header = next(reader)
                rows = [r for r in reader if r]
        except StopIteration:
            raise FolderError(f"{path} is empty (no header)")
        except OSError as e:
            raise FolderError(f"cannot read {path}: {e.strerror}")
        self.rows = len(rows)
        self.raw = {h: [r[i] if i < len(r) else "" for r in rows] for i, h in enumerate(self.header)}
        self.num = {}
        for h, cells in self.raw.items():
            values = [to_number(c) for c in cells]
            if all(v is not None for v in values) and any(not math.isnan(v) for v in values):
                self.num[h] = values

    def distinct(self, name):
        """Distinct values in first-seen order (numbers sorted when the column is numeric)."""
        if name in self.num:
            return sorted({v for v in self.num[name] if not math.isnan(v)})
        return list(dict.fromkeys(self.raw[name]))


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as e:
        raise FolderError(f"cannot read {path}: {e.strerror}")
    except json.JSONDecodeError as e:
        raise FolderError(f"{path} is not valid JSON (line {e.lineno}, column {e.colno}): {e.msg}")


class Study:
    """A study folder: the table, the resolved study, and which columns are parameters/outputs."""

    def __init__(self, folder):
        self.folder = folder
        record = read_json(os.path.join(folder, "study.json"))
        spec = record.get("study", record) if isinstance(record, dict) else {}
        self.name = spec.get("name") or os.path.basename(os.path.normpath(folder))
        self.description = spec.get("description", "")
        self.kind = spec.get("kind", "?")
        self.design = (spec.get("design") or {}).get("type", "grid")
        self.hash = record.get("study_hash", "") if isinstance(record, dict) else ""
        self.spec_parameters = spec.get("parameters", [])
        inner = (spec.get("design") or {}).get("inner")
        self.inner_parameters = [p.get("name") or last_key(p.get("path", "")) for p in (inner or {}).get("parameters", [])]
        self.table = Table(os.path.join(folder, "results.csv"))
        header = self.table.header
        for needed in ("status",):
            if needed not in header:
                raise FolderError(f"{os.path.join(folder, 'results.csv')} has no '{needed}' column")
        names = [p.get("name") or p.get("path", "") for p in self.spec_parameters]
        names += [n for n in (last_key(p.get("path", "")) for p in self.spec_parameters) if n not in names]
        self.parameters = [n for n in names if n in header]
        self.parameters += [n for n in self.inner_parameters if n in header and n not in self.parameters]
        self.asymmetries = [p.get("name") or p.get("path", "") for p in self.spec_parameters
                            if last_key(p.get("path", "")) in ASYMMETRY_KEYS]
        self.asymmetries = [n if n in header else last_key(n) for n in self.asymmetries]
        declared_outputs = [o for o in spec.get("outputs", []) if o in header]
        self.declared_outputs = declared_outputs
        if not self.parameters and declared_outputs:  # no parameter names: what is not an output
            self.parameters = [h for h in header if h not in set(declared_outputs) | {"sample", "status", "message"}]
        fixed = set(self.parameters) | {"sample", "status", "message", "outer_sample", "inner_sample"}
        # Validity per outcome (lock_in_status, ...: role "status" in study.json's column_units):
        # whether a value was decided in valid flow, not an output to draw.
        roles = {c.get("name"): c.get("role") for c in record.get("column_units", []) if isinstance(c, dict)} \
            if isinstance(record, dict) else {}
        self.validity_columns = [h for h in header if h not in fixed and h.endswith("_status") and
                                 roles.get(h, "status") == "status"]
        self.outputs = [h for h in header if h not in fixed and h not in self.validity_columns]
        # When each outcome was decided (lock_in_time_s for lock_in_status, ...): drawn on request only.
        self.decision_times = [h for h in self.outputs if h.endswith("_time_s") and
                               h[:-len("_time_s")] + "_status" in self.validity_columns]
        self.status = self.table.raw["status"]
        self.ok = [s == "ok" for s in self.status]
        # Yes/no outcome columns (true/false cells: lock_in, alpha_divergence, recovered, ...), in
        # the order OUTCOME_ORDER prefers: the figures colour rows by the first.
        found = [o for o in self.outputs if is_outcome(self.table.raw[o])]
        self.outcomes = sorted(found, key=lambda o: (OUTCOME_ORDER.index(o) if o in OUTCOME_ORDER else
                                                     len(OUTCOME_ORDER), found.index(o)))
        derive_lock_in_margin(self)
        summary = os.path.join(folder, "summary.csv")
        self.summary = Summary(summary, self) if inner and os.path.exists(summary) else None

    def numeric_outputs(self):
        """The numeric outputs drawn by default (the decision times only on request)."""
        return [o for o in self.outputs if o in self.table.num and o not in self.decision_times]

    def trusted(self, column):
        """Per row: whether the value of `column` was decided in valid flow: its own validity
        column when the study has one (validity_column), else the row's status."""
        v = validity_column(self.validity_columns, column)
        return [s == "ok" for s in self.table.raw[v]] if v else self.ok

    def outcomes_outside_model(self):
        """How many outcome cells (rows x yes/no outcomes with a validity column) were decided
        outside the model, or None when the study has no validity column for its outcomes."""
        columns = [validity_column(self.validity_columns, o) for o in self.outcomes]
        if not any(columns):
            return None
        return sum(not ok for o in self.outcomes for ok in self.trusted(o))

    def outcome_true(self, column):
        """Per row: True / False, None where the cell is empty."""
        return [None if c.strip() == "" else c.strip().lower() == "true" for c in self.table.raw[column]]

    def nominal(self, column):
        for p in self.spec_parameters:
            if (p.get("name") or p.get("path")) == column and "nominal" in p:
                return p["nominal"]
        return None

    def status_counts(self):
        counts = {}
        for s in self.status:
            counts[s or "(empty)"] = counts.get(s or "(empty)", 0) + 1
        return dict(sorted(counts.items(), key=lambda kv: (kv[0] != "ok", -kv[1], kv[0])))


def validity_column(columns, column):
    """The column among `columns` that says whether `column` was decided in valid flow
    (docs/resonance-metrics.md, "Validity per outcome"): X_status for X (lock_in, lock_in_margin),
    base_status for base_unit (peak_alpha_deg, max_fin_normal_force_N); None without one."""
    if column + "_status" in columns:
        return column + "_status"
    base = column.rsplit("_", 1)[0]
    return base + "_status" if "_" in column and base + "_status" in columns and not column.endswith("_status") else None


OUTCOME_ORDER = ["lock_in", "alpha_divergence", "recovered"]
Z95 = 1.959963984540054  # the normal quantile of 0.975, as studies/aggregate/aggregate.hpp kZ95


# The vehicle's mass and aerodynamic asymmetries (the tolerances a design is flown over, not what a
# designer chooses): parameters ending in these keys are averaged over in a grid's first picture.
ASYMMETRY_KEYS = {"cg_offset_m", "cg_offset_x_m", "cg_offset_y_m", "cg_offset_z_m", "cg_offset_y_over_d",
                  "principal_axis_tilt_deg", "principal_axis_tilt_pitch_deg", "principal_axis_tilt_yaw_deg",
                  "trim_alpha_deg", "trim_angle_deg", "trim_plane_roll_deg"}


def last_key(path):
    """The default column name of a parameter path: its last key (`initial.cant_deg` -> cant_deg)."""
    return path.replace("[*]", "").split(".")[-1].split("[")[0]


def wilson(k, n, z=Z95):
    """Wilson's score interval (E. B. Wilson, JASA 22, 1927) for k successes in n trials, as
    summary.csv writes it (studies/aggregate/aggregate.cpp): (low, high); (nan, nan) for n = 0."""
    if n <= 0:
        return math.nan, math.nan
    p, z2 = k / n, z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z / (1 + z2 / n) * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)


class Summary:
    """DIR/summary.csv of a nested study (docs/studies.md "Nested designs"): one row per outer
    point, with per outcome X `X_probability` and its Wilson interval `X_probability_low/_high`,
    per numeric output X `mean_X`, `min_X`, `max_X` and quantiles `qNN_X`. `bands[column]` is the
    (low, high) pair of columns that bound it: the Wilson interval of a probability, the outermost
    quantiles of a mean or median."""

    def __init__(self, path, study):
        self.table = Table(path)
        header = self.table.header
        self.parameters = [p for p in study.parameters if p in header and p not in study.inner_parameters]
        self.ok = [True] * self.table.rows  # a summary row has no status; its counts say what was flown
        self.outcomes = []  # probabilities are numbers here, not yes/no cells
        self.outcome_names = [c[: -len("_probability")] for c in header if c.endswith("_probability")]
        self.outcome_names.sort(key=lambda o: OUTCOME_ORDER.index(o) if o in OUTCOME_ORDER else len(OUTCOME_ORDER))
        self.statistic_outputs = [c[len("mean_"):] for c in header if c.startswith("mean_") and
                                  c[len("mean_"):] not in study.decision_times]
        self.bands = {}
        for o in self.outcome_names:
            self.bands[f"{o}_probability"] = (f"{o}_probability_low", f"{o}_probability_high")
        for x in self.statistic_outputs:
            quantiles = sorted((float(c[1:-len(x) - 1].replace("_", ".")), c) for c in header
                               if c.startswith("q") and c.endswith("_" + x) and is_quantile(c[1:-len(x) - 1]))
            if len(quantiles) >= 2:
                band = (quantiles[0][1], quantiles[-1][1])
                for c in [f"mean_{x}"] + [q for _, q in quantiles[1:-1]]:
                    self.bands[c] = band

    def outcome_true(self, column):
        return [None] * self.table.rows

    def trusted(self, column):
        """Per outer point: whether every flown row decided the outcome behind `column`
        (X_probability, its interval) in valid flow (X_decided_not_ok = 0); True where summary.csv
        says nothing about it."""
        for o in self.outcome_names:
            if column in (f"{o}_probability", f"{o}_probability_low", f"{o}_probability_high") and \
                    f"{o}_decided_not_ok" in self.table.num:
                return [not (n > 0) for n in self.table.num[f"{o}_decided_not_ok"]]
        return self.ok

    def column_for(self, name):
        """A results.csv output or outcome named where a summary column is meant: its probability
        (outcome) or mean (numeric output); anything else as given."""
        if name in self.table.header:
            return name
        if name in self.outcome_names:
            return f"{name}_probability"
        if name in self.statistic_outputs:
            return f"mean_{name}"
        return name


def is_quantile(text):
    try:
        return 0.0 <= float(text.replace("_", ".")) <= 100.0
    except ValueError:
        return False


def is_outcome(cells):
    """A yes/no column: every non-empty cell true or false, at least one of them."""
    values = [c.strip().lower() for c in cells if c.strip() != ""]
    return bool(values) and all(v in ("true", "false") for v in values)


MARGIN = "induced_to_cant_roll"


def derive_lock_in_margin(study):
    """For fin studies, the natural figure is |Clφ1/(Clδ·δc)|: how strongly the induced (sin 2φ) roll
    competes with the cant roll, |ratio| > 1 being where the induced roll can stop the spin
    (docs: method.md, lock-in). cl_cant already is Clδ·δc (engine/fins/fits.hpp)."""
    num = study.table.num
    if "cl_phi1" not in num or "cl_cant" not in num or MARGIN in num:
        return
    ratio = []
    for a, b in zip(num["cl_phi1"], num["cl_cant"]):
        ratio.append(abs(a / b) if b != 0 and not math.isnan(a) and not math.isnan(b) else math.nan)
    num[MARGIN] = ratio
    study.table.raw[MARGIN] = ["" if math.isnan(r) else repr(r) for r in ratio]
    study.outputs.insert(0, MARGIN)
    PRETTY_NAMES[MARGIN] = "|Clφ1 / (Clδ·δc)|  (induced / cant roll)"


class Optimization:
    """An optimization folder: history.csv and (optionally readable) optimization.json, whose
    "optimization" is the resolved file (variables with bounds, objective with its sense)."""

    def __init__(self, folder):
        self.folder = folder
        path = os.path.join(folder, "optimization.json")
        record = read_json(path) if os.path.exists(path) else {}
        spec = record.get("optimization", record) if isinstance(record, dict) else {}
        self.name = spec.get("name") or os.path.basename(os.path.normpath(folder))
        self.description = spec.get("description", "")
        self.table = Table(os.path.join(folder, "history.csv"))
        for needed in ("evaluation", "objective"):
            if needed not in self.table.num:
                raise FolderError(f"{os.path.join(folder, 'history.csv')} has no numeric '{needed}' column")
        rows = self.table.rows
        feasible = self.table.raw.get("feasible", ["true"] * rows)
        self.feasible = [f.strip().lower() in ("true", "1", "yes", "ok") for f in feasible]
        objective = spec.get("objective") if isinstance(spec.get("objective"), dict) else {}
        self.objective_column = objective.get("column", "")
        self.minimize = str(objective.get("sense", spec.get("sense", spec.get("goal", "minimize")))).lower().startswith("min")
        self.starts = self.table.num.get("start", [0.0] * rows)
        # a chance-constrained (stage) or worst-case (round) run: one series per stage and start
        self.stages = self.table.num.get("stage") if "stage" in self.table.num else None
        case_column = (spec.get("cases") or {}).get("name")
        self.cases = self.table.raw.get(case_column, [""] * rows) if case_column else [""] * rows
        self.violation = self.table.num.get("max_violation")
        self.constraints = [c for c in spec.get("constraints", []) if isinstance(c, dict)]
        best = os.path.join(folder, "best.json")
        self.best = read_json(best) if os.path.exists(best) else None
        declared = [v for v in spec.get("variables", []) if isinstance(v, dict) and v.get("name") in self.table.num]
        self.bounds = {v["name"]: (v["min"], v["max"]) for v in declared if "min" in v and "max" in v}
        if declared:
            self.variables = [v["name"] for v in declared]
        else:  # a history without its optimization.json: every other numeric column
            fixed = {"evaluation", "objective", "feasible", "status", "message", "start", "stage", "max_violation", case_column}
            self.variables = [h for h in self.table.header if h not in fixed and h in self.table.num]


TWO_PI = 2.0 * math.pi


def is_fly_folder(folder):
    return all(os.path.exists(os.path.join(folder, f)) for f in ("trajectory.csv", "summary.json"))


class Flight:
    """A fly folder: the trajectory columns (floats) and the summary."""

    def __init__(self, folder):
        self.folder = folder
        self.name = os.path.basename(os.path.normpath(folder))
        self.summary = read_json(os.path.join(folder, "summary.json"))
        if not isinstance(self.summary, dict):
            raise FolderError(f"{os.path.join(folder, 'summary.json')} holds no summary object")
        self.table = Table(os.path.join(folder, "trajectory.csv"))
        needed = ("time_s", "alpha_total_deg", "spin_hz", "critical_spin_rad_s", "omega_n_rad_s", "mach", "cant_deg")
        missing = [c for c in needed if c not in self.table.num]
        if missing:
            raise FolderError(f"{os.path.join(folder, 'trajectory.csv')} has no numeric {', '.join(missing)} "
                              "(not written by `spinfin fly`?)")
        if self.table.rows < 2:
            raise FolderError(f"{os.path.join(folder, 'trajectory.csv')} has fewer than two rows")

    def column(self, name):
        return self.table.num[name]

    def hz(self, name):
        return [v / TWO_PI for v in self.column(name)]

    def spans(self, flags):
        """[(t0, t1)] of consecutive rows where flags[i] is true."""
        t = self.column("time_s")
        out, start = [], None
        for i, f in enumerate(flags + [False]):
            if f and start is None:
                start = i
            elif not f and start is not None:
                out.append((t[start], t[i - 1]))
                start = None
        return out

    def not_ok(self):
        return [s != "ok" for s in self.table.raw.get("status", ["ok"] * self.table.rows)]

    def in_band(self):
        """Rows in the resonance band: where fly() evaluated the roll balance (written there only)."""
        cells = self.table.raw.get("roll_drive_at_critical_rad_s2")
        return [c.strip() != "" for c in cells] if cells else [False] * self.table.rows


def open_folder(folder):
    """A Study, Optimization or Flight, or FolderError saying what is missing."""
    if not os.path.isdir(folder):
        raise FolderError(f"{folder} is not a folder")
    if os.path.exists(os.path.join(folder, "history.csv")):
        return Optimization(folder)
    if is_fly_folder(folder):
        return Flight(folder)
    missing = [f for f in ("results.csv", "study.json") if not os.path.exists(os.path.join(folder, f))]
    if missing:
        raise FolderError(f"{folder} holds no {' or '.join(missing)}: not a spinfin study folder "
                          "(run `spinfin study FILE --out DIR` first), nor an optimization folder (history.csv), "
                          "nor a flight folder (`spinfin fly`: trajectory.csv and summary.json)")
    return Study(folder)
