"""Figures of sampled designs (monte_carlo, latin_hypercube).

Sampled: one histogram per numeric output (ok rows solid, not-ok rows with a value stacked on top
hatched grey), the fraction of rows per status and per outcome true (lock_in, ... : red, with its
95% Wilson interval as an error bar), and the
two inputs most strongly related to the first output (|Spearman rank correlation|, ok rows)
scattered against each other, coloured by the first outcome (red: true) or, without outcomes, by
the output; not-ok rows as grey crosses. Optimization histories: optimization_figure.py.
"""
import math

import numpy as np

from study_data import label, wilson
from study_figures_grid import NOT_OK, mark_not_ok


def ranks(v):
    order = np.argsort(v, kind="mergesort")
    r = np.empty(len(v))
    r[order] = np.arange(len(v))
    # average ties so that a parameter with repeated values is not credited with spurious order
    for value in np.unique(v):
        same = v == value
        if same.sum() > 1:
            r[same] = r[same].mean()
    return r


def spearman(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    keep = np.isfinite(a) & np.isfinite(b)
    if keep.sum() < 3:
        return 0.0
    ra, rb = ranks(a[keep]), ranks(b[keep])
    if ra.std() == 0 or rb.std() == 0:
        return 0.0
    return float(np.corrcoef(ra, rb)[0, 1])


def influence(study, output):
    """Numeric parameters ordered by |rank correlation| with `output` over the ok rows."""
    t = study.table
    ok = np.array(study.ok)
    y = np.array(t.num[output])[ok]
    scored = [(abs(spearman(np.array(t.num[p])[ok], y)), p) for p in study.parameters if p in t.num]
    scored = [(s if math.isfinite(s) else 0.0, p) for s, p in scored]
    return sorted(scored, key=lambda sp: -sp[0])


def sampled_figure(plt, study, outputs, notes):
    t = study.table
    ok = np.array(study.ok)
    # Yes/no outcomes are counted (status panel, caption), not drawn as 0/1 histograms.
    outputs = [o for o in outputs if o not in study.outcomes] or outputs
    n_hist = len(outputs)
    n_cols = 3
    n_rows = math.ceil(n_hist / n_cols) + 1
    fig, axes = plt.subplots(n_rows, n_cols, figsize=(4.2 * n_cols, 3.0 * n_rows + 0.8), squeeze=False, layout="constrained")
    for output in study.outcomes:  # yes/no outputs (e.g. lock-in): the fraction is the answer
        cells = [v for v in study.outcome_true(output) if v is not None]
        if cells:
            yes, n = sum(cells), len(cells)
            low, high = wilson(yes, n)
            notes.append(f"{label(output)}: true in {yes} of {n} rows with a value ({100 * yes / n:.1f}%, "
                         f"95% Wilson interval {100 * low:.1f}-{100 * high:.1f}%)")
    for ax, output in zip(axes.flat, outputs):
        v = np.array(t.num[output])
        ok = np.array(study.trusted(output))  # decided in valid flow: its own validity, else the row's status
        good, bad = v[ok & np.isfinite(v)], v[~ok & np.isfinite(v)]
        both = np.concatenate([good, bad])
        bins = np.histogram_bin_edges(both, bins="auto") if both.size and np.ptp(both) > 0 else 10
        if isinstance(bins, np.ndarray) and len(bins) > 41:
            bins = 40
        ax.hist([good, bad], bins=bins, stacked=True, color=["C0", "0.75"], hatch=None,
                label=["ok", "status not ok"])
        if bad.size:
            for patch in ax.containers[1]:
                patch.set_hatch("xx")
        missing = int((~np.isfinite(v)).sum())
        ax.set_xlabel(label(output))
        ax.set_ylabel("rows")
        ax.set_title(f"{good.size} ok" + (f", {bad.size} not ok" if bad.size else "") +
                     (f", {missing} without a value" if missing else ""), fontsize=8)
        ax.grid(True, alpha=0.3)
    for ax in list(axes.flat)[n_hist:(n_rows - 1) * n_cols]:
        ax.set_visible(False)
    bottom = axes[-1]
    status_panel(bottom[0], study)
    scatter_panels(plt, fig, bottom[1], bottom[2], study, outputs[0] if outputs else None, notes)
    return fig


def status_panel(ax, study):
    """Fraction of rows per status (validity), then per outcome the fraction true of the rows with a
    value (red) with its 95% Wilson interval as an error bar."""
    counts = study.status_counts()
    names = list(counts)
    values = [counts[n] for n in names]
    fractions = [v / len(study.status) for v in values]
    colours = ["C2" if n == "ok" else "0.6" for n in names]
    texts = [f" {v} ({100 * f:.1f}%)" for v, f in zip(values, fractions)]
    low, high = list(fractions), list(fractions)
    for o in study.outcomes:
        cells = [v for v in study.outcome_true(o) if v is not None]
        k, n = sum(cells), len(cells)
        p = k / n if n else 0.0
        lo, hi = wilson(k, n)
        names.append(f"{o}: true")
        fractions.append(p)
        low.append(lo if n else p)
        high.append(hi if n else p)
        colours.append("C3")
        texts.append(f" {k}/{n} ({100 * p:.1f}%, 95% CI {100 * lo:.1f}-{100 * hi:.1f}%)" if n else " no value")
    ax.barh(names, fractions, color=colours)
    errors = np.array([[f - lo for f, lo in zip(fractions, low)], [hi - f for f, hi in zip(fractions, high)]])
    if study.outcomes:
        rows = range(len(names) - len(study.outcomes), len(names))
        ax.errorbar([fractions[k] for k in rows], list(rows), xerr=errors[:, len(names) - len(study.outcomes):],
                    fmt="none", ecolor="k", elinewidth=1.2, capsize=4)
    for k, text in enumerate(texts):
        ax.text(max(fractions[k], high[k]), k, text, va="center", fontsize=7)
    ax.set_xlim(0, 1.6)
    ax.set_xlabel("fraction of rows (outcomes: of the rows with a value; bars: 95% Wilson interval)")
    ax.set_title("status" + (" and outcomes" if study.outcomes else ""), fontsize=8)
    ax.invert_yaxis()


def scatter_panels(plt, fig, ax_in, ax_out, study, output, notes):
    t = study.table
    if output is None:
        ax_in.set_visible(False), ax_out.set_visible(False)
        return
    ranked = influence(study, output)
    ok = np.array(study.ok)
    y = np.array(t.num[output])
    if not ranked:
        ax_in.set_visible(False), ax_out.set_visible(False)
        return
    first = ranked[0][1]
    x1 = np.array(t.num[first])
    # output against the most influential input
    ax_out.plot(x1[ok], y[ok], ".", markersize=4, color="C0")
    bad = ~ok
    mark_not_ok(ax_out, list(x1[bad]), list(y[bad]))
    ax_out.set_xlabel(label(first))
    ax_out.set_ylabel(label(output))
    ax_out.set_title(f"rank correlation {spearman(x1[ok], y[ok]):+.2f}", fontsize=8)
    ax_out.grid(True, alpha=0.3)
    if len(ranked) < 2:
        ax_in.set_visible(False)
        return
    second = ranked[1][1]
    x2 = np.array(t.num[second])
    if study.outcomes:  # coloured by the first outcome: where in the inputs does it happen?
        flag = np.array([bool(v) for v in study.outcome_true(study.outcomes[0])])
        name = study.outcomes[0]
        ax_in.scatter(x1[ok & ~flag], x2[ok & ~flag], s=9, color="C0", label=f"{name} false")
        ax_in.scatter(x1[ok & flag], x2[ok & flag], s=12, color="C3", label=f"{name} true")
        ax_in.legend(fontsize=7, framealpha=0.8)
    else:
        points = ax_in.scatter(x1[ok], x2[ok], c=y[ok], s=9, cmap="viridis")
        fig.colorbar(points, ax=ax_in).set_label(label(output), fontsize=8)
    ax_in.plot(x1[bad], x2[bad], **NOT_OK)
    ax_in.set_xlabel(label(first))
    ax_in.set_ylabel(label(second))
    ax_in.set_title("two most influential inputs (|rank corr.| " +
                    f"{ranked[0][0]:.2f}, {ranked[1][0]:.2f})", fontsize=8)
