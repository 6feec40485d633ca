#!/usr/bin/env python3
"""The area-risk trade curve of a `spinfin optimize` target sweep (`chance.sweep`,
docs/optimize.md): `python3 tools/report/tradeoff_figure.py DIR [--out FILE]` reads DIR/tradeoff.csv
and DIR/tradeoff.json and writes DIR/tradeoff.png (or FILE):

- left: the objective (e.g. fin_area_m2) of each target's design against the failure probability:
  the target itself, the certified upper bound (filled: certified, hollow: not) and the fresh
  draws' failure rate, on a log axis;
- right: each numeric chance-constrained output's peak over the certificate's fresh draws
  (e.g. max_fin_normal_force_N) against the target, with its limit as a horizontal line.

Targets no design reached are listed in the caption with the reason. Exit 2 with one line on
stderr when DIR holds no trade curve.
"""
import argparse
import csv
import json
import os
import sys


def fail(message):
    print(f"tradeoff_figure: error: {message}", file=sys.stderr)
    sys.exit(2)


def number(text):
    return float(text) if text not in ("", None) else None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir")
    parser.add_argument("--out")
    args = parser.parse_args(argv)
    table, record = os.path.join(args.dir, "tradeoff.csv"), os.path.join(args.dir, "tradeoff.json")
    if not os.path.exists(table) or not os.path.exists(record):
        fail(f"{args.dir} holds no trade curve (tradeoff.csv and tradeoff.json of a chance.sweep run)")
    with open(record) as f:
        info = json.load(f)
    with open(table, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        fail(f"{table} has no rows")
    try:
        import matplotlib
    except ImportError:
        fail(f"{sys.executable} has no matplotlib (Debian: apt-get install python3-matplotlib)")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    objective = info.get("objective", "objective")
    limits = info.get("limits", {})
    fig, axes = plt.subplots(1, 2 if limits else 1, figsize=(11 if limits else 6, 4.5), squeeze=False)
    ax = axes[0][0]
    missing = []
    for r in rows:
        target, area, bound = number(r["target"]), number(r[objective]), number(r["upper_bound"])
        certified = r["certified"] == "true"
        if bound is None:  # no certificate: the least infeasible design, at its target
            missing.append(f"{100 * target:g} %")
            if area is not None:
                ax.plot([target], [area], marker="s", color="tab:red", markerfacecolor="none", linestyle="none")
            continue
        fresh = number(r["failures"]) / number(r["fresh_samples"])
        colour = "tab:blue" if certified else "tab:red"
        ax.plot([target], [area], marker="x", color="grey", linestyle="none")
        ax.plot([bound], [area], marker="o", color=colour, markerfacecolor=colour if certified else "none", linestyle="none")
        ax.plot([max(fresh, 1e-5)], [area], marker="^", color=colour, markerfacecolor="none", linestyle="none")
        ax.plot([target, bound], [area, area], color=colour, linewidth=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("P(failure)")
    ax.set_ylabel(objective)
    ax.set_title("smallest design per target")
    ax.plot([], [], marker="x", color="grey", linestyle="none", label="target")
    ax.plot([], [], marker="o", color="tab:blue", linestyle="none", label="certified upper bound (95 %)")
    ax.plot([], [], marker="o", color="tab:red", markerfacecolor="none", linestyle="none", label="bound, not certified")
    ax.plot([], [], marker="^", color="grey", markerfacecolor="none", linestyle="none", label="fresh failure rate")
    if missing:
        ax.plot([], [], marker="s", color="tab:red", markerfacecolor="none", linestyle="none",
                label="no design: least infeasible, at its target")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    for k, (output, limit) in enumerate(limits.items()):
        bx = axes[0][1]
        xs = [number(r["target"]) for r in rows if number(r.get("max_" + output)) is not None]
        ys = [number(r["max_" + output]) for r in rows if number(r.get("max_" + output)) is not None]
        bx.plot(xs, ys, marker="o", label=f"peak {output} over the fresh draws")
        bx.axhline(limit, color="black", linestyle="--", label=f"limit {limit:g}")
        bx.set_xscale("log")
        bx.set_xlabel("target P(failure)")
        bx.set_ylabel(output)
        bx.legend(fontsize=8)
        bx.grid(True, which="both", alpha=0.3)
    caption = "no design meets the constraints at " + ", ".join(missing) + " (see tradeoff.csv, note)" if missing else ""
    fig.suptitle("area-risk trade curve" + (f"\n{caption}" if caption else ""), fontsize=9)
    fig.tight_layout()
    out = args.out or os.path.join(args.dir, "tradeoff.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
