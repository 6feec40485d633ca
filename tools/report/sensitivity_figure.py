"""The picture of a sobol study (`spinfin plot DIR`, DIR/sensitivity.csv): which parameter drives
each output. One panel per output the study names (its "outputs", else lock_in and lock_in_margin
where the study has them, else its first output): a bar per parameter of the total Sobol' index
(dark; the output's variance that goes away when the parameter is fixed, interactions included)
beside the first-order index (light; the parameter alone), each with its 95% bootstrap interval,
sorted by total index so the tolerance to tighten first is at the top."""
import csv
import os

DEFAULT_OUTPUTS = ("lock_in", "lock_in_margin")


class Sensitivity:
    def __init__(self, folder):
        self.path = os.path.join(folder, "sensitivity.csv")
        with open(self.path, newline="") as f:
            self.rows = list(csv.DictReader(f))

    def outputs(self):
        seen = []
        for r in self.rows:
            if r["output"] not in seen:
                seen.append(r["output"])
        return seen

    def of(self, output):
        return [r for r in self.rows if r["output"] == output]


def number(text):
    return float(text) if text not in ("", None) else float("nan")


def panel_outputs(study, sensitivity, declared):
    available = sensitivity.outputs()
    if declared:
        return [o for o in declared if o in available]
    chosen = [o for o in DEFAULT_OUTPUTS if o in available]
    return chosen or available[:1]


def sensitivity_figure(plt, study, sensitivity, declared, notes, label):
    outputs = panel_outputs(study, sensitivity, declared)
    fig, axes = plt.subplots(1, len(outputs), figsize=(5.2 * len(outputs), 0.6 * len(study.parameters) + 2.2),
                             squeeze=False)
    for ax, output in zip(axes[0], outputs):
        rows = sorted(sensitivity.of(output), key=lambda r: -(number(r["total"]) if r["total"] else -1.0))
        names = [label(r["parameter"]) for r in rows]
        y = list(range(len(rows)))[::-1]  # largest total at the top
        for offset, key, colour, title in ((0.18, "total", "#1f4e79", "total (with interactions)"),
                                           (-0.18, "first_order", "#9dc3e6", "first order (alone)")):
            values = [number(r[key]) for r in rows]
            low = [v - number(r[key + "_low"]) for v, r in zip(values, rows)]
            high = [number(r[key + "_high"]) - v for v, r in zip(values, rows)]
            ax.barh([v + offset for v in y], values, height=0.34, color=colour, label=title,
                    xerr=[[max(0.0, d) for d in low], [max(0.0, d) for d in high]], capsize=3,
                    error_kw={"elinewidth": 1, "ecolor": "#333333"})
        ax.set_yticks(y)
        ax.set_yticklabels(names)
        ax.axvline(0.0, color="black", linewidth=0.8)
        ax.set_xlim(min(-0.05, ax.get_xlim()[0]), max(1.0, ax.get_xlim()[1]))
        ax.set_xlabel("Sobol' index (share of the variance)")
        base = rows[0]["base_points"] if rows else "0"
        share = ""
        if output in study.outcomes:  # the outcome's frequency over all rows: what the indices split
            cells = study.outcome_true(output)
            known = [c for c in cells if c is not None]
            share = f", true in {sum(known)} of {len(known)} rows ({100.0 * sum(known) / max(1, len(known)):.1f} %)"
        ax.set_title(f"{label(output)}{share}\n({base} base points, bars: 95% bootstrap intervals)", fontsize=10)
        if all(r["total"] == "" for r in rows):
            ax.text(0.5, 0.5, "no variance: every row the same value", transform=ax.transAxes, ha="center")
        ax.legend(loc="lower right", fontsize=8)
        ax.grid(axis="x", alpha=0.3)
    top = [f"{o}: {label(max(sensitivity.of(o), key=lambda r: number(r['total']) if r['total'] else -1.0)['parameter'])}"
           for o in outputs if any(r["total"] for r in sensitivity.of(o))]
    if top:
        notes.append("largest total index — " + "; ".join(top))
    fig.tight_layout()
    return fig
