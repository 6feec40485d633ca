"""Figures of list designs (grid, zip, one_at_a_time): line plots and heat maps.

Values not decided in valid flow are never dropped: with a value they are drawn as grey crosses
(lines) or hatched cells (heat maps); without a value as crosses on the lower axis edge (lines)
or grey hatched cells (heat maps). Which values: those whose own validity column (lock_in_status
for lock_in, peak_alpha_status for peak_alpha_deg, a summary's X_decided_not_ok for
X_probability; docs/resonance-metrics.md) is not ok, else the rows whose status is not ok
(`study.trusted(column)`). plot_study.py counts them in the caption. Status is validity only: rows
whose first outcome (lock_in, else alpha_divergence, ...) is true get a red ring.
"""
import itertools
import math

import matplotlib.colors as mcolors
import matplotlib.patches as mpatches
import matplotlib.transforms as mtransforms
import numpy as np

from study_data import label

NOT_OK = dict(color="0.45", marker="x", linestyle="none", markersize=6, markeredgewidth=1.3)
# Rows whose first outcome (lock_in, else alpha_divergence, ...) is true: a red ring on the point.
OUTCOME_TRUE = dict(marker="o", linestyle="none", markersize=8, markerfacecolor="none", markeredgecolor="C3",
                    markeredgewidth=1.4)
MAX_LINES = 10
MAX_FACETS = 16


def same(a, b):
    """Parameter values compared as numbers when both are numbers (CSV 2 vs JSON 2.0)."""
    try:
        return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=1e-12)
    except (TypeError, ValueError):
        return str(a) == str(b)


def cell(study, column, i):
    t = study.table
    return t.num[column][i] if column in t.num else t.raw[column][i]


def value_text(study, column, value):
    if column in study.table.num:
        return f"{label(column).split(' (')[0]} = {value:g}{unit_of(column)}"
    return f"{label(column)} = {value}"


def unit_of(column):
    text = label(column)
    return " " + text[text.rindex("(") + 1:-1] if text.endswith(")") else ""


def limit_combinations(study, columns, cap, notes):
    """Keep leading `columns` while the number of their value combinations stays within `cap`;
    the others are held at their first value (said in `notes`). Returns (kept, held)."""
    kept, held, count = [], {}, 1
    for c in columns:
        n = len(study.table.distinct(c))
        if count * n <= cap:
            kept.append(c)
            count *= n
        else:
            held[c] = study.table.distinct(c)[0]
    if held:
        notes.append("shown at " + ", ".join(value_text(study, c, v) for c, v in held.items()) +
                     f" only (more than {cap} combinations)")
    return kept, held


def rows_where(study, fixed):
    return [i for i in range(study.table.rows) if all(same(cell(study, c, i), v) for c, v in fixed.items())]


def mark_not_ok(ax, xs, ys):
    """Crosses at (x, y) for not-ok rows with a value; on the lower axis edge without one."""
    with_value = [(x, y) for x, y in zip(xs, ys) if not math.isnan(y)]
    without = [x for x, y in zip(xs, ys) if math.isnan(y)]
    if with_value:
        ax.plot(*zip(*with_value), **NOT_OK)
    if without:
        edge = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
        ax.plot(without, [0.02] * len(without), transform=edge, clip_on=False, **NOT_OK)


def line_panel(ax, study, x, output, groups, fixed, colors):
    """One output against parameter `x`, one line per combination of the `groups` columns."""
    t = study.table
    combos = list(itertools.product(*[t.distinct(g) for g in groups])) or [()]
    for k, combo in enumerate(combos):
        where = dict(fixed, **dict(zip(groups, combo)))
        rows = sorted(rows_where(study, where), key=lambda i: cell(study, x, i))
        trusted = study.trusted(output)
        ok = [i for i in rows if trusted[i]]
        bad = [i for i in rows if not trusted[i]]
        name = ", ".join(value_text(study, g, v) for g, v in zip(groups, combo)) or None
        xs = [cell(study, x, i) for i in ok]
        ax.plot(xs, [t.num[output][i] for i in ok], marker="o", markersize=3, color=colors[k % len(colors)],
                label=name)
        if study.outcomes and output != study.outcomes[0]:
            flagged = study.outcome_true(study.outcomes[0])
            hit = [i for i in rows if flagged[i]]
            if hit:
                ax.plot([cell(study, x, i) for i in hit], [t.num[output][i] for i in hit], **OUTCOME_TRUE)
        mark_not_ok(ax, [cell(study, x, i) for i in bad], [t.num[output][i] for i in bad])
    ax.set_xlabel(label(x))
    ax.set_ylabel(label(output))
    ax.grid(True, alpha=0.3)


def line_figure(plt, study, xs, outputs, groups, fixed_for_x, notes):
    """Panels: one row per output, one column per x parameter (several only for one_at_a_time)."""
    n_rows, n_cols = len(outputs), len(xs)
    wrap = n_cols == 1 and n_rows > 3  # one x: lay outputs out in two columns
    shape = (math.ceil(n_rows / 2), 2) if wrap else (n_rows, n_cols)
    fig, axes = plt.subplots(*shape, figsize=(5.2 * shape[1], 2.9 * shape[0] + 0.9), squeeze=False, layout="constrained")
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for r, output in enumerate(outputs):
        for c, x in enumerate(xs):
            ax = axes.flat[r] if wrap else axes[r][c]
            line_panel(ax, study, x, output, groups, fixed_for_x(x), colors)
    for ax in list(axes.flat)[n_rows if wrap else n_rows * n_cols:]:
        ax.set_visible(False)
    handles, names = axes.flat[0].get_legend_handles_labels()
    if study.outcomes and any(study.outcome_true(study.outcomes[0])):
        handles.append(plt.Line2D([], [], **OUTCOME_TRUE))
        names.append(f"{study.outcomes[0]} true")
    if any(not ok for output in outputs for ok in study.trusted(output)):
        handles.append(plt.Line2D([], [], **NOT_OK))
        names.append("outside the model (status not ok)")
    if handles:
        axes.flat[0].legend(handles, names, fontsize=7, framealpha=0.8)
    return fig


def cell_edges(values):
    """Heat-map cells are categorical: one equal cell per value flown, at 0, 1, 2, ..., so a study
    over 3, 4, 6 fins shows three cells (not a continuous axis on which 5 and 7 look flown)."""
    return np.arange(len(values) + 1, dtype=float) - 0.5


MAX_TICK_LABELS = 14


def categorical_axis(axis, study, column, values):
    """One tick per value flown, labelled with the value (every k-th label when there are many)."""
    step = max(1, math.ceil(len(values) / MAX_TICK_LABELS))
    axis.set_ticks(range(len(values)))
    axis.set_ticklabels([grid_tick_text(v) if k % step == 0 else "" for k, v in enumerate(values)])


def grid_tick_text(v):
    return f"{v:g}" if isinstance(v, float) else str(v)


def heat_grid(study, x, y, output, fixed):
    """Z[j][i] at (x_i, y_j), a mask of cells holding a value of `output` not decided in valid
    flow (study.trusted), a has-rows mask and the rows per cell, from the rows matching `fixed`.
    Several rows in one cell (parameters neither on an axis, a facet nor held) are averaged: for
    a yes/no column the fraction true."""
    t = study.table
    xs, ys = t.distinct(x), t.distinct(y)
    total = np.zeros((len(ys), len(xs)))
    counted = np.zeros_like(total)
    bad = np.zeros_like(total, dtype=bool)
    present = np.zeros_like(bad)
    x_index = {v: k for k, v in enumerate(xs)}  # the distinct values are the column's own floats
    y_index = {v: k for k, v in enumerate(ys)}
    trusted = study.trusted(output)
    for i in rows_where(study, fixed):
        if t.num[x][i] not in x_index or t.num[y][i] not in y_index:
            continue  # a row without a parameter value: not a grid cell (counted in the caption)
        xi, yj = x_index[t.num[x][i]], y_index[t.num[y][i]]
        value = t.num[output][i]
        if not math.isnan(value):
            total[yj, xi] += value
            counted[yj, xi] += 1
        bad[yj, xi] |= not trusted[i]
        present[yj, xi] = True
    with np.errstate(invalid="ignore", divide="ignore"):
        z = np.where(counted > 0, total / np.maximum(counted, 1), np.nan)
    return xs, ys, z, bad, present, counted


def heat_figure(plt, study, x, y, output, facets, held, notes, fraction=False, bands=None, counts=False):
    """A heat map of `output` over x-y; small multiples over the `facets` columns (at most two),
    the other varied parameters at their `held` values. `fraction`: the output is a fraction or
    probability (fixed 0-1 scale, blue none to red all, each cell's value written in it, with its
    interval from the `bands` columns (low, high) when given, else with `counts` as "k of n")."""
    t = study.table
    values = [t.distinct(f) for f in facets]
    if len(facets) == 2:
        shape = (len(values[0]), len(values[1]))
        combos = list(itertools.product(*values))
    else:
        combos = [(v,) for v in values[0]] if facets else [()]
        shape = (math.ceil(len(combos) / 4), min(len(combos), 4))
    panel = (5.6, 4.2) if len(combos) == 1 else (3.3, 2.7)
    fig, axes = plt.subplots(*shape, figsize=(panel[0] * shape[1] + 1.2, panel[1] * shape[0] + 1.0),
                             squeeze=False, layout="constrained", sharex=True, sharey=True)
    fixed = [dict(held, **dict(zip(facets, combo))) for combo in combos]
    grids = [heat_grid(study, x, y, output, f) for f in fixed]
    finite = np.concatenate([g[2][np.isfinite(g[2])] for g in grids] + [np.array([])])
    vmin, vmax = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 1.0)
    most = max([int(g[5].max()) if g[5].size else 0 for g in grids] + [0])
    cmap, norm = colour_scale(plt, output, vmin, vmax, fraction, yes_no=fraction and most <= 1 and not bands)
    mesh = None
    for ax, combo, where, (xs, ys, z, bad, present, counted) in zip(axes.flat, combos, fixed, grids):
        mesh = ax.pcolormesh(cell_edges(xs), cell_edges(ys), np.ma.masked_invalid(z), cmap=cmap,
                             norm=norm, shading="flat")
        categorical_axis(ax.xaxis, study, x, xs)
        categorical_axis(ax.yaxis, study, y, ys)
        ex, ey = cell_edges(xs), cell_edges(ys)
        for j, i in zip(*np.nonzero(bad | ~present)):
            ax.add_patch(mpatches.Rectangle((ex[i], ey[j]), ex[i + 1] - ex[i], ey[j + 1] - ey[j], fill=False,
                                            hatch="xxx", edgecolor="0.3", linewidth=0))
        if fraction and (bands or most > 1) and len(xs) * len(ys) <= 64:
            write_cell_values(ax, study, x, y, xs, ys, z, where, bands, small=len(combos) > 1,
                              counted=counted if counts else None, output=output)
        finite_z = z[np.isfinite(z)]
        if ratio_output(output) and min(len(xs), len(ys)) >= 2 and finite_z.size and \
                finite_z.min() < 1.0 < finite_z.max():  # where the induced roll equals the cant roll
            ax.contour(range(len(xs)), range(len(ys)), np.ma.masked_invalid(z), levels=[1.0], colors="k", linewidths=1.2)
        if combo:
            ax.set_title(", ".join(value_text(study, f, v) for f, v in zip(facets, combo)), fontsize=8)
    for ax in list(axes.flat)[len(combos):]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel(label(x))
    for row in axes:
        row[0].set_ylabel(label(y))
    bar = fig.colorbar(mesh, ax=axes.ravel().tolist(), shrink=0.9)
    bar.set_label(fraction_label(output, most) if fraction else label(output))
    if fraction and most <= 1 and not bands:  # one yes/no row per cell: two colours, not a 0-1 scale
        bar.set_ticks([0.0, 1.0])
        bar.set_ticklabels(["false", "true"])
        bar.set_label(output)
    if ratio_output(output):  # ticks either side of the centre 1, which the contour marks
        bar.set_ticks(sorted(set(np.linspace(norm.vmin, 1.0, 3)) | set(np.linspace(1.0, norm.vmax, 5))))
    note = (f"each cell: {'fraction true' if fraction else 'mean'} over up to {most} rows "
            "(the parameters on no axis and no facet)")
    if most > 1 and note not in notes and not counts:  # with counts each cell says its n
        notes.append(note)
    if any(g[3].any() for g in grids):
        handles = [mpatches.Patch(facecolor="white", hatch="xxx", edgecolor="0.3",
                                  label="not every value decided in valid flow"),
                   mpatches.Patch(facecolor="0.85", label="no value")]
        fig.legend(handles=handles, loc="upper right", bbox_to_anchor=(1.0, 0.0), fontsize=7, ncol=1)
    return fig


def fraction_label(column, rows_per_cell):
    """P(lock_in) for a summary.csv probability, else the fraction of rows with the outcome true."""
    if column.endswith("_probability"):
        return f"P({column[:-len('_probability')]}) (95% Wilson interval in brackets)"
    return f"fraction of rows with {column} true" if rows_per_cell > 1 else f"{column} (1 = true)"


def write_cell_values(ax, study, x, y, xs, ys, z, where, bands, small, counted=None, output=None):
    """Each cell's fraction in it; with `bands` (summary.csv) its 95% interval below and, where
    some of the cell's outcomes were decided outside the model, how many of them were decided in
    valid flow (X_decided_ok of X_decided_ok + X_decided_not_ok); with `counted` (rows per cell)
    "k of n"."""
    t = study.table
    interval, valid = {}, {}
    base = output[:-len("_probability")] if output and output.endswith("_probability") else None
    ok_column, not_column = (f"{base}_decided_ok", f"{base}_decided_not_ok") if base else (None, None)
    if bands:
        low, high = bands
        for i in rows_where(study, where):
            interval[(t.num[x][i], t.num[y][i])] = (t.num[low][i], t.num[high][i])
            if ok_column in t.num and not_column in t.num and t.num[not_column][i] > 0:
                valid[(t.num[x][i], t.num[y][i])] = (t.num[ok_column][i], t.num[ok_column][i] + t.num[not_column][i])
    for j, yv in enumerate(ys):
        for i, xv in enumerate(xs):
            if math.isnan(z[j, i]):
                continue
            text = f"{z[j, i]:.2f}"
            lo, hi = interval.get((xv, yv), (math.nan, math.nan))
            if not math.isnan(lo):
                text += f"\n[{lo:.2f}, {hi:.2f}]"
                if (xv, yv) in valid:
                    text += "\n{:g} of {:g} valid".format(*valid[(xv, yv)])
            elif counted is not None:
                n = int(counted[j, i])
                text += f"\n{round(z[j, i] * n)} of {n}"
            ax.text(i, j, text, ha="center", va="center", fontsize=6 if small else 7, color="black",
                    bbox=dict(facecolor="white", alpha=0.75, edgecolor="none", pad=1.5))  # legible over hatching


def is_signed_margin(output):
    """lock_in_margin and its summaries (mean_, min_, q05_...): its sign is the answer."""
    return output == "lock_in_margin" or output.endswith("_lock_in_margin")


def colour_scale(plt, output, vmin, vmax, fraction=False, yes_no=False):
    """viridis over the data range; for the fins' induced-to-cant roll ratio a diverging scale
    centred on 1, blue where the cant roll dominates and red where the induced roll does (the
    contour marks 1); for the signed lock-in margin a diverging scale centred on 0, red where it is
    negative (a capture: lock-in), blue where positive; for a fraction or probability 0 (blue) to 1
    (red), whatever the data's range; for one yes/no value per cell two colours (blue false, red
    true)."""
    if yes_no:
        cmap = mcolors.ListedColormap(["#4575b4", "#d73027"])
        norm = mcolors.BoundaryNorm([-0.5, 0.5, 1.5], 2)
    elif fraction:
        cmap = plt.get_cmap("RdYlBu_r").copy()
        norm = mcolors.Normalize(vmin=0.0, vmax=1.0)
    elif ratio_output(output):
        cmap = plt.get_cmap("RdBu_r").copy()
        norm = mcolors.TwoSlopeNorm(vcenter=1.0, vmin=min(vmin, 0.0), vmax=max(vmax, 2.0))
    elif is_signed_margin(output):
        cmap = plt.get_cmap("RdBu").copy()
        span = max(abs(vmin), abs(vmax), 1e-12)
        norm = mcolors.TwoSlopeNorm(vcenter=0.0, vmin=-span, vmax=span)
    else:
        cmap = plt.get_cmap("viridis").copy()
        norm = mcolors.Normalize(vmin=vmin, vmax=vmax if vmax > vmin else vmin + 1.0)
    cmap.set_bad("0.85")
    return cmap, norm


def ratio_output(output):
    return output == "induced_to_cant_roll"
