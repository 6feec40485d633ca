"""The pictures of `spinfin report DIR`: the same figures `spinfin plot DIR` draws (plot_study.py
chooses them), drawn in this process into memory as PNG, smaller (REPORT_DPI) to keep the page
light; each with the caption `spinfin plot` writes under it."""
import os

import plot_study
from html_page import figure_png
from study_data import Flight, Optimization

REPORT_DPI = 80


_JOB = None  # the figure job of drawn(), inherited by its forked workers


def _draw(k):
    return _JOB(k)


def drawn(figures, caption_of, dpi):
    """[(name, png bytes, caption)] of plot_study's [(name, draw, notes)], drawn as `spinfin plot`
    draws them: on up to 4 forked workers, each figure whole by one (the same bytes as in order)."""
    global _JOB
    # The figures share one list of notes, to which each draw() appends its own: each figure starts
    # from the notes made before any drawing, so its caption is the same in whatever order, or
    # process, the figures are drawn.
    before = {id(notes): list(notes) for _, _, notes in figures}

    def job(k):
        name, draw, notes = figures[k]
        notes[:] = before[id(notes)]
        fig = draw()
        png = figure_png(fig, dpi)
        plot_study.plt.close(fig)
        return name or "main", png, caption_of(notes)

    _JOB = job
    workers = min(len(figures), plot_study.usable_cores(), 4)
    if workers <= 1:
        return [job(k) for k in range(len(figures))]
    import multiprocessing
    with multiprocessing.get_context("fork").Pool(workers) as pool:
        return pool.map(_draw, range(len(figures)))


def pictures(thing, dpi=REPORT_DPI):
    plot_study.load_matplotlib()
    plt = plot_study.plt
    if isinstance(thing, Flight):
        notes = []
        return drawn([("", lambda: plot_study.fly_figure(plt, thing, notes), notes)],
                     lambda n: "; ".join([f"flight {thing.name}"] + n), dpi)
    if isinstance(thing, Optimization):
        if os.path.exists(os.path.join(thing.folder, "tradeoff.csv")):
            return []  # a chance.sweep folder: its trade curve is tradeoff_figure.py's (not drawn here)
        notes = []
        infeasible = sum(1 for f in thing.feasible if not f)
        text = f"optimization {thing.name}: {thing.table.rows} evaluations, {infeasible} infeasible (red crosses)"
        return drawn([("", lambda: plot_study.optimization_figure(plt, thing, notes), notes)],
                     lambda n: "; ".join([text] + n), dpi)
    figures = plot_study.study_figures(thing, None, plot_study.Choice())
    described = plot_study.described(thing)  # the page states the question once, at the top
    return drawn(figures, lambda n: plot_study.caption(thing, n).replace(described, "", 1) if described else
                 plot_study.caption(thing, n), dpi)
