"""The figure of an optimization folder (`spinfin plot DIR` on a `spinfin optimize` output).

On the left the design space (optimization_space.py): every evaluation over the first two design
variables (feasible dots, infeasible red crosses), the best design as a star, the constraint
boundary interpolated over the evaluations, and the answer (the certificate, or the fresh-set
check) in its title. On the right the convergence per start (one colour per start, or per case and start): the objective of every
evaluation against its index in the start (feasible points as dots, infeasible ones as red
crosses) with the start's best feasible value so far as a step line; the largest constraint
violation of every evaluation (symlog axis, 0 = feasible); then one panel per design variable
(up to six), its value against the evaluation index, between its bounds.
"""
import math

import numpy as np

import optimization_space
from study_data import label

MAX_VARIABLE_PANELS = 6
INFEASIBLE = optimization_space.INFEASIBLE  # matplotlib C3, the same red in both panels


def start_colour(k):
    """matplotlib's cycle, skipping C3 (red marks infeasible points)."""
    return f"C{k % 10}" if k % 10 != 3 else "C9"


def series(opt):
    """(label, row indices) of each start (and case, and stage), in the history's order."""
    keys = {}
    stages = getattr(opt, "stages", None)
    for i in range(opt.table.rows):
        key = (opt.cases[i], stages[i] if stages else None, opt.starts[i])
        keys.setdefault(key, []).append(i)
    many_cases = len({c for c, _, _ in keys}) > 1
    return [((f"{c}, " if many_cases else "") + (f"stage {int(g)}, " if g is not None else "") + f"start {int(s)}", rows)
            for (c, g, s), rows in keys.items()]


def optimization_figure(plt, opt, notes):
    t = opt.table
    e = np.array(t.num["evaluation"])
    f = np.array(t.num["objective"])
    feasible = np.array(opt.feasible)
    variables = opt.variables[:MAX_VARIABLE_PANELS]
    if len(opt.variables) > MAX_VARIABLE_PANELS:
        notes.append(f"first {MAX_VARIABLE_PANELS} of {len(opt.variables)} variables drawn")
    panels = 1 + (opt.violation is not None) + len(variables)
    fig = plt.figure(figsize=(14, max(2.6 * panels + 0.8, 6.5)), layout="constrained")
    space_area, right = fig.subfigures(1, 2, width_ratios=[1.0, 1.1])
    optimization_space.design_space(space_area.subplots(), opt, notes)
    axes = right.subplots(panels, 1, squeeze=False, sharex=True)
    axes = [a[0] for a in axes]
    starts = series(opt)
    overall = math.inf if opt.minimize else -math.inf
    ax = axes[0]
    for k, (name, rows) in enumerate(starts):
        colour = start_colour(k)
        rows = np.array(rows)
        ok = rows[feasible[rows]]
        ax.plot(e[ok], f[ok], "o", markersize=3, color=colour, label=f"{name} (feasible)")
        best, steps = math.inf if opt.minimize else -math.inf, []
        for i in rows:
            if feasible[i] and math.isfinite(f[i]):
                best = min(best, f[i]) if opt.minimize else max(best, f[i])
            steps.append(best if math.isfinite(best) else math.nan)
        ax.step(e[rows], steps, where="post", color=colour, linewidth=1.4)
        if math.isfinite(best):
            overall = min(overall, best) if opt.minimize else max(overall, best)
    bad = ~feasible & np.isfinite(f)
    ax.plot(e[bad], f[bad], "x", color=INFEASIBLE, markersize=5, label="infeasible evaluation")
    ax.set_ylabel(f"objective\n{label(opt.objective_column)}" if opt.objective_column else "objective")
    ax.set_title("objective (dots) and best feasible so far (steps), per start", fontsize=9)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=6, ncol=2)
    notes.append(f"best feasible objective {overall:.6g}" if math.isfinite(overall) else "no feasible evaluation")
    row = 1
    if opt.violation is not None:
        ax = axes[row]
        v = np.array(opt.violation)
        for k, (name, rows) in enumerate(starts):
            ax.plot(e[rows], v[rows], "-", marker=".", markersize=3, linewidth=0.8, color=start_colour(k), label=name)
        ax.set_yscale("symlog", linthresh=1e-3)
        ax.set_ylabel("largest constraint\nviolation (scaled)")
        ax.grid(True, alpha=0.3)
        row += 1
    for name in variables:
        ax = axes[row]
        x = np.array(t.num[name])
        for k, (label_text, rows) in enumerate(starts):
            ax.plot(e[rows], x[rows], "-", marker=".", markersize=3, linewidth=0.8, color=start_colour(k),
                    label=label_text)
        lo, hi = opt.bounds.get(name, (np.nanmin(x), np.nanmax(x)))
        if hi > lo:  # the variable between its bounds
            ax.set_ylim(lo - 0.03 * (hi - lo), hi + 0.03 * (hi - lo))
        ax.set_ylabel(label(name))
        ax.grid(True, alpha=0.3)
        row += 1
    axes[-1].set_xlabel("evaluation (within its start)")
    return fig
