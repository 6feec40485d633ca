#!/usr/bin/env python3
"""The facts of a folder's natural pictures, read off the figure objects rather than the PNGs:
per figure its name and per panel the tick labels of both axes and the colour norm of its heat
map (type and centre). `python3 figure_facts.py DIR` prints them as JSON (the picture tests use
it: categorical axes with one tick per value flown, signed margins centred on zero)."""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_study  # noqa: E402
from study_data import Choice, Optimization, open_folder  # noqa: E402


def panel_facts(ax):
    facts = {"xticks": [t.get_text() for t in ax.get_xticklabels()],
             "yticks": [t.get_text() for t in ax.get_yticklabels()],
             "title": ax.get_title(),
             "texts": [t.get_text() for t in ax.texts],
             # each labelled series (legend entries): its points
             "series": {line.get_label(): [[float(v) for v in line.get_xdata()], [float(v) for v in line.get_ydata()]]
                        for line in ax.get_lines() if not line.get_label().startswith("_")}}
    for c in ax.collections:
        norm = getattr(c, "norm", None)
        if norm is not None and hasattr(c, "get_array") and c.get_array() is not None:
            facts["norm"] = type(norm).__name__
            if hasattr(norm, "vcenter"):
                facts["vcenter"] = float(norm.vcenter)
            break
    return facts


def main(folder):
    plot_study.load_matplotlib()
    study = open_folder(folder)
    if isinstance(study, Optimization):
        figures = [("", lambda: plot_study.optimization_figure(plot_study.plt, study, []), [])]
    else:
        figures = plot_study.study_figures(study, None, Choice())
    out = []
    for name, draw, _ in figures:
        fig = draw()
        out.append({"name": name, "panels": [panel_facts(ax) for ax in fig.axes if ax.get_visible()]})
        plot_study.plt.close(fig)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
