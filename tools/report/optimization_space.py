"""The design space of an optimization folder: where the optimizer looked and what it found.

Every evaluation of history.csv over the first two design variables (one variable: the objective
against it), feasible ones as dots, infeasible ones as red crosses, each start's first point as a
square, the best design (best.json) as a star; the constraint boundary, where the evaluations
straddle it, as the zero contour of the largest signed constraint violation interpolated over
them (linear on a Delaunay triangulation in the variables scaled to their bounds); the answer in
the title: the certificate of a chance-constrained run, else the fresh-set check, else the best
design's constraints.
"""
import math

import matplotlib.tri as mtri
import numpy as np

from study_data import label

INFEASIBLE = "#d62728"  # matplotlib C3 (optimization_figure.py marks infeasible evaluations with it too)
FEASIBLE = "#1f77b4"


def signed_violation(opt):
    """Per evaluation the largest (value - bound) / scale over the constraints with a column in
    history.csv, positive where violated; None without such a constraint."""
    t = opt.table
    worst = None
    for c in opt.constraints:
        column = c.get("column")
        if column not in t.num:
            continue
        scale = float(c.get("scale", 1.0) or 1.0)
        v = np.array(t.num[column], dtype=float)
        terms = []
        if "min" in c:
            terms.append((float(c["min"]) - v) / scale)
        if "max" in c:
            terms.append((v - float(c["max"])) / scale)
        for term in terms:
            worst = term if worst is None else np.fmax(worst, term)
    return worst


def percent(x):
    return f"{100 * x:.3g} %"


def answer_text(opt):
    """One or two lines: what the run certifies or what its fresh set says."""
    best = opt.best or {}
    cert = best.get("certificate")
    if isinstance(cert, dict) and "upper_bound" in cert:
        verdict = "certified" if cert.get("certified") else "NOT certified"
        return (f"certificate: P(failure) \u2264 {percent(cert['upper_bound'])} at {percent(cert.get('confidence', 0.95))} "
                f"confidence ({cert.get('failures')} failures in {cert.get('fresh_samples')} fresh draws); "
                f"target {percent(cert.get('target', math.nan))}: {verdict}")
    fresh = best.get("fresh_samples")
    if isinstance(fresh, dict) and isinstance(fresh.get("lock_in"), dict):
        li = fresh["lock_in"]
        low, high = li.get("wilson_95", [math.nan, math.nan])
        return (f"fresh set: lock-in on {li.get('samples')} of {li.get('of')} draws the optimizer never saw "
                f"({percent(li.get('probability', math.nan))}, 95 % Wilson {percent(low)}-{percent(high)})")
    if not best:
        return "no best.json (the run did not finish)"
    return "best design feasible" if best.get("feasible") else "no feasible design (the least infeasible shown)"


def best_point(opt, names):
    variables = ((opt.best or {}).get("best") or {}).get("variables") or {}
    values = [variables.get(n) for n in names]
    return values if all(isinstance(v, (int, float)) for v in values) else None


def boundary(ax, x, y, g, bounds):
    """The zero contour of g over the scattered (x, y), when the points straddle it."""
    finite = np.isfinite(x) & np.isfinite(y) & np.isfinite(g)
    if finite.sum() < 6 or not (g[finite] > 0).any() or not (g[finite] <= 0).any():
        return False
    (x0, x1), (y0, y1) = bounds
    sx = (x[finite] - x0) / ((x1 - x0) or 1.0)
    sy = (y[finite] - y0) / ((y1 - y0) or 1.0)
    points = np.unique(np.round(np.column_stack([sx, sy, g[finite]]), 12), axis=0)
    try:
        tri = mtri.Triangulation(points[:, 0], points[:, 1])
    except (RuntimeError, ValueError):  # collinear or too few distinct points
        return False
    tri.x = tri.x * ((x1 - x0) or 1.0) + x0
    tri.y = tri.y * ((y1 - y0) or 1.0) + y0
    try:
        ax.tricontour(tri, points[:, 2], levels=[0.0], colors="k", linewidths=1.3, linestyles="--")
    except ValueError:
        return False
    return True


def design_space(ax, opt, notes):
    t = opt.table
    feasible = np.array(opt.feasible)
    names = opt.variables[:2]
    text = answer_text(opt)
    notes.append(text)
    if not names:
        ax.set_axis_off()
        ax.set_title(text, fontsize=8, wrap=True)
        return
    x = np.array(t.num[names[0]], dtype=float)
    if len(names) == 2:
        y = np.array(t.num[names[1]], dtype=float)
        y_label = label(names[1])
    else:
        y = np.array(t.num["objective"], dtype=float)
        y_label = f"objective {label(opt.objective_column)}" if opt.objective_column else "objective"
    ax.plot(x[feasible], y[feasible], "o", color=FEASIBLE, markersize=4, alpha=0.8, label="feasible evaluation")
    ax.plot(x[~feasible], y[~feasible], "x", color=INFEASIBLE, markersize=5, label="infeasible evaluation")
    first = [i for i in range(t.rows) if i == 0 or t.num["evaluation"][i] == 0]
    ax.plot(x[first], y[first], "s", markerfacecolor="none", markeredgecolor="0.2", markersize=7, label="start")
    g = signed_violation(opt)
    bounds = [opt.bounds.get(n, (np.nanmin(v), np.nanmax(v))) for n, v in zip(names, (x, y))]
    if len(names) == 2 and g is not None and boundary(ax, x, y, g, bounds):
        ax.plot([], [], "k--", label="constraint boundary (interpolated)")
    best = best_point(opt, names)
    if best is not None:
        by = best[1] if len(names) == 2 else ((opt.best or {}).get("best") or {}).get("objective", math.nan)
        ax.plot([best[0]], [by], "*", color="gold", markeredgecolor="k", markersize=16, label="best design")
    for axis_set, (lo, hi) in zip((ax.set_xlim, ax.set_ylim), bounds if len(names) == 2 else bounds[:1]):
        if hi > lo:
            axis_set(lo - 0.04 * (hi - lo), hi + 0.04 * (hi - lo))
    ax.set_xlabel(label(names[0]))
    ax.set_ylabel(y_label)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best", framealpha=0.85)
    ax.set_title("design space: " + text, fontsize=8, wrap=True)
