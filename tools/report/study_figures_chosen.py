"""Pictures with chosen axes (`spinfin plot DIR --x COL --y COL --color COL --facet COL`) and the
curves with interval bands of a nested study's summary.csv.

A frame is whatever table the picture is drawn from: a study's results.csv, a nested study's
summary.csv (study_data.Summary) or a flight's trajectory.csv. `Frame` gives them one shape:
the table, per row whether its status is ok, the design columns (parameters: the only columns a
heat map may have as axes), the yes/no outcome columns and the interval bands of summary.csv.

- x and y both design columns: a heat map of --color (a number, or the fraction true of a yes/no
  column) over them, small multiples over --facet (study_figures_grid.heat_figure);
- y given: y against x, one series per value of --color (a categorical column or one with at most
  MAX_SERIES values; a numeric one with more colours the points instead), one panel per value of
  --facet; the interval band of a summary.csv column shaded (Wilson interval of a probability,
  outermost quantiles of a mean);
- x only: a histogram of x, stacked by the values of --color, one panel per value of --facet.
Rows whose status is not ok are drawn as grey crosses, as everywhere.
"""
import math

import numpy as np

from study_data import FolderError, label
from study_figures_grid import NOT_OK, cell, mark_not_ok, same, value_text

MAX_SERIES = 10
MAX_FACET_VALUES = 16


class Frame:
    def __init__(self, table, ok, design, outcomes, bands=None, sampled=False, outcome_true=None, series=False,
                 trusted=None):
        self.table, self.ok, self.parameters, self.outcomes = table, ok, design, outcomes
        self.bands = bands or {}
        self.sampled = sampled
        self.series = series  # rows are a sequence (a flight's time steps, an optimization's evaluations)
        self._outcome_true = outcome_true
        self._trusted = trusted

    def outcome_true(self, column):
        return self._outcome_true(column)

    def trusted(self, column):
        """Per row: whether the value of `column` was decided in valid flow (its own validity
        column, else the row's status)."""
        return self._trusted(column) if self._trusted else self.ok


def column_list(names):
    return ", ".join(names) if names else "none"


def check_column(frame, option, name, numeric):
    """The column `name` given to `option`, or FolderError naming the option, the value and the
    columns allowed (the numeric ones where a number is needed)."""
    t = frame.table
    if name not in t.header:
        allowed = [h for h in t.header if h in t.num] if numeric else t.header
        raise FolderError(f"{option} {name}: no such column (allowed: {column_list(allowed)})")
    if numeric and name not in t.num:
        raise FolderError(f"{option} {name}: not a numeric column (numeric columns: "
                          f"{column_list([h for h in t.header if h in t.num])})")
    return name


def check_facets(frame, text):
    """--facet COL or COL1,COL2: at most two columns of at most MAX_FACET_VALUES values each."""
    names = [n for n in text.split(",") if n] if text else []
    if len(names) > 2:
        raise FolderError(f"--facet {text}: at most two columns (COL or COL1,COL2)")
    for n in names:
        check_column(frame, "--facet", n, numeric=False)
        count = len(frame.table.distinct(n))
        if count > MAX_FACET_VALUES:
            raise FolderError(f"--facet {n}: {count} distinct values, at most {MAX_FACET_VALUES} panels "
                              f"(columns with few values: {column_list(few_valued(frame))})")
    return names


def few_valued(frame):
    return [h for h in frame.table.header if 1 < len(frame.table.distinct(h)) <= MAX_FACET_VALUES]


def facet_combos(frame, facets):
    if not facets:
        return [{}]
    first = [{facets[0]: v} for v in frame.table.distinct(facets[0])]
    if len(facets) == 1:
        return first
    return [dict(f, **{facets[1]: v}) for f in first for v in frame.table.distinct(facets[1])]


def rows_matching(frame, fixed):
    return [i for i in range(frame.table.rows) if all(same(cell(frame, c, i), v) for c, v in fixed.items())]


def grouping(frame, color):
    """'series' (one per value), 'colormap' (numeric, many values) or None."""
    if not color:
        return None
    if color not in frame.table.num or len(frame.table.distinct(color)) <= MAX_SERIES:
        return "series"
    return "colormap"


def panel_grid(plt, n_panels, n_rows_per_panel=1, size=(4.6, 3.2)):
    cols = min(n_panels, 4)
    rows = math.ceil(n_panels / cols) * n_rows_per_panel
    return plt.subplots(rows, cols, figsize=(size[0] * cols + 0.8, size[1] * rows + 0.9), squeeze=False,
                        layout="constrained")


def facet_title(frame, where):
    return ", ".join(value_name(frame, c, v) for c, v in where.items())


def value_name(frame, column, value):
    """`cant = 2 deg`; a yes/no column's value as `lock_in true`."""
    if column in frame.outcomes or is_yes_no(frame, column):
        return f"{column} {'true' if value else 'false'}"
    return value_text(frame, column, value)


def is_yes_no(frame, column):
    cells = [c.strip().lower() for c in frame.table.raw.get(column, []) if c.strip()]
    return bool(cells) and all(c in ("true", "false") for c in cells)


def series_figure(plt, frame, x, ys, color, facets, notes):
    """Each y of `ys` against x (a row of panels per y, a panel per facet value)."""
    t = frame.table
    combos = facet_combos(frame, facets)
    fig, axes = panel_grid(plt, len(combos), len(ys))
    cols = axes.shape[1]
    per_y = math.ceil(len(combos) / cols)
    mode = grouping(frame, color)
    palette = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    # A design axis or a sequence (time): the points of a series are a curve.
    connect = (x in frame.parameters and not frame.sampled) or frame.series
    points = None
    mean_note = "lines: the mean of the rows at each x (points: the rows, of the parameters on no axis)"
    for r, y in enumerate(ys):
        for k, where in enumerate(combos):
            ax = axes[r * per_y + k // cols][k % cols]
            rows = rows_matching(frame, where)
            groups = [(v, [i for i in rows if same(cell(frame, color, i), v)]) for v in t.distinct(color)] \
                if mode == "series" else [(None, rows)]
            for g, (value, members) in enumerate(groups):
                if not frame.series:  # a sequence keeps its order (a flight's Mach against alpha is a path)
                    members = sorted(members, key=lambda i: t.num[x][i])
                trusted = frame.trusted(y)
                ok = [i for i in members if trusted[i] and not math.isnan(t.num[y][i])]
                xs = [t.num[x][i] for i in ok]
                ys_ = [t.num[y][i] for i in ok]
                name = value_name(frame, color, value) if value is not None else None
                colour = palette[g % len(palette)]
                if y in frame.bands:
                    low, high = frame.bands[y]
                    ax.fill_between(xs, [t.num[low][i] for i in ok], [t.num[high][i] for i in ok], color=colour,
                                    alpha=0.2, linewidth=0)
                # Rows of other parameters share an x: the line is their mean (not for a sequence).
                repeated = not frame.series and len(set(xs)) < len(xs)
                if mode == "colormap":
                    points = ax.scatter(xs, ys_, c=[t.num[color][i] for i in ok], s=12, cmap="viridis")
                elif connect and repeated:
                    ax.plot(xs, ys_, "o", markersize=3, color=colour, alpha=0.45)
                    means = mean_per_x(xs, ys_)
                    ax.plot(list(means), list(means.values()), "-", color=colour, linewidth=1.5, label=name)
                    if mean_note not in notes:
                        notes.append(mean_note)
                else:
                    style = "-" if frame.series else ("o-" if connect else "o")
                    ax.plot(xs, ys_, style, markersize=3 if connect else 3.5, color=colour, label=name, linewidth=1.3)
                bad = [i for i in members if not trusted[i]]
                mark_not_ok(ax, [t.num[x][i] for i in bad], [t.num[y][i] for i in bad])
            ax.set_xlabel(label(x))
            ax.set_ylabel(label(y))
            ax.grid(True, alpha=0.3)
            if where:
                ax.set_title(facet_title(frame, where), fontsize=8)
            if mode == "series" and r == 0 and k == 0:
                ax.legend(fontsize=7, framealpha=0.8)
    for r in range(len(ys)):
        for k in range(len(combos), per_y * cols):
            axes[r * per_y + k // cols][k % cols].set_visible(False)
    if points is not None:
        fig.colorbar(points, ax=axes.ravel().tolist(), shrink=0.9).set_label(label(color))
    banded = [y for y in ys if y in frame.bands]
    if banded:
        notes.append("shaded: " + "; ".join(f"{label(y)} between {frame.bands[y][0]} and {frame.bands[y][1]}"
                                            for y in banded))
    return fig


def mean_per_x(xs, ys):
    """{x: mean of the ys at x}, in increasing x (xs sorted)."""
    sums = {}
    for x, y in zip(xs, ys):
        total, n = sums.get(x, (0.0, 0))
        sums[x] = (total + y, n + 1)
    return {x: total / n for x, (total, n) in sums.items()}


def histogram_figure(plt, frame, x, color, facets, notes):
    """A histogram of x per facet value, stacked by the values of `color` (not-ok rows hatched grey)."""
    t = frame.table
    combos = facet_combos(frame, facets)
    fig, axes = panel_grid(plt, len(combos))
    values = np.array(t.num[x])
    finite = values[np.isfinite(values)]
    bins = np.histogram_bin_edges(finite, bins="auto") if finite.size and np.ptp(finite) > 0 else 10
    if isinstance(bins, np.ndarray) and len(bins) > 41:
        bins = 40
    groups = t.distinct(color) if color else [None]
    palette = ["C0", "C3"] if color and is_yes_no(frame, color) else [f"C{k % 10}" for k in range(len(groups))]
    trusted = frame.trusted(x)
    for k, where in enumerate(combos):
        ax = axes.flat[k]
        rows = rows_matching(frame, where)
        stacks, names = [], []
        for value in groups:
            members = [i for i in rows if trusted[i] and (value is None or same(cell(frame, color, i), value))]
            stacks.append([t.num[x][i] for i in members if not math.isnan(t.num[x][i])])
            names.append(value_name(frame, color, value) if value is not None else "ok")
        bad = [t.num[x][i] for i in rows if not trusted[i] and not math.isnan(t.num[x][i])]
        ax.hist(stacks + [bad], bins=bins, stacked=True, color=palette[:len(stacks)] + ["0.75"],
                label=names + ["status not ok"])
        if bad:
            for patch in ax.containers[-1]:
                patch.set_hatch("xx")
        ax.set_xlabel(label(x))
        ax.set_ylabel("rows")
        ax.grid(True, alpha=0.3)
        if where:
            ax.set_title(facet_title(frame, where), fontsize=8)
        if k == 0 and (color or bad):
            ax.legend(fontsize=7, framealpha=0.8)
    for ax in list(axes.flat)[len(combos):]:
        ax.set_visible(False)
    return fig
