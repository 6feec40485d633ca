#!/usr/bin/env python3
"""Draws the natural picture of a study, optimization or flight folder (`spinfin plot DIR [--out FILE]
[--output COL] [--x COL] [--y COL] [--color COL] [--facet COL]`; the chosen-axes options and the
pictures of lock-in grids and nested studies are study_pictures.py's).

- a grid with a yes/no outcome and two numeric parameters: heat maps of the outcome's fraction;
- a nested study: P(outcome) from summary.csv, heat map and curves with Wilson bands;

- one varied numeric parameter: each numeric output against it, one line per value of any other
  varied parameter (categorical, or numeric with fewer than 4 values);
- two or more numeric parameters with at least 4 values each: a heat map of the key output
  (--output, else the fin lock-in margin Clφ1/(Clδ·δc) when cl_phi1 and cl_cant exist, else the
  first output) over the two with the most values; small multiples over up to two further
  parameters, the rest held at their first value (said in the caption); the other outputs are
  drawn as further heat maps plot-<output>.png;
- one_at_a_time: each output against each parameter, the others at their nominal values;
- zip: outputs against the first numeric parameter (the others move with it);
- monte_carlo / latin_hypercube: histograms of the outputs, status fractions, and the two most
  influential inputs (rank correlation) against the first output;
- optimization folder (history.csv): per start, the objective against evaluation with the best
  feasible value so far and infeasible evaluations marked, the largest constraint violation, and
  each design variable between its bounds (optimization_figure.py).
- trade-curve folder (`chance.sweep`: tradeoff.csv): the objective against the certified failure
  probability, and the peak of each load against its limit (tradeoff_figure.py).
- flight folder (`spinfin fly`: trajectory.csv + summary.json): alpha, spin against p_crit and
  omega_n, cant and Mach over time, the outcomes in the caption (fly_figure.py).
Rows whose status is not `ok` are always drawn (grey crosses / hatched cells) and counted in the
caption; status is validity only, outcomes (lock_in, ...) colour the rows (red: true). Writes DIR/plot.png (or --out FILE) and prints each file written.
Exit 2 with one line on stderr when DIR holds nothing to plot.
"""
import argparse
import os
import sys
import textwrap

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from safe_output import check_writable, run, save_figure  # noqa: E402
from study_data import MARGIN, Choice, Flight, FolderError, Optimization, label, open_folder  # noqa: E402

plt = grid = optimization_figure = sampled_figure = fly_figure = pictures = None  # loaded once there is a folder to draw


def load_matplotlib():
    global plt, grid, optimization_figure, sampled_figure, fly_figure, pictures
    try:
        import matplotlib
    except ImportError:
        raise FolderError(f"{sys.executable} has no matplotlib (Debian: apt-get install python3-matplotlib)")
    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot
    import fly_figure as fly
    import optimization_figure as optimization
    import study_figures_grid
    import study_figures_sampled
    import study_pictures
    plt, grid, fly_figure, pictures = pyplot, study_figures_grid, fly.fly_figure, study_pictures
    optimization_figure, sampled_figure = optimization.optimization_figure, study_figures_sampled.sampled_figure

AXIS_MIN_VALUES = 4  # a numeric parameter with fewer values groups lines instead of spanning an axis
MAX_PANELS = 8


def caption(study, notes):
    counts = study.status_counts()
    rows = len(study.status)
    not_ok = rows - counts.get("ok", 0)
    parts = [f"case: {study.name}{described(study)} ({study.kind}, {study.design} design, {rows} rows"]
    outside = study.outcomes_outside_model() if hasattr(study, "outcomes_outside_model") else None
    if not_ok and outside is not None:  # each outcome carries its own validity (lock_in_status, ...)
        detail = ", ".join(f"{n} {s}" for s, n in counts.items() if s != "ok")
        parts[0] += (f"; {not_ok} flagged at some time: {detail}; {outside} outcomes decided outside the model"
                     " — those drawn as grey crosses/hatched, not dropped)")
    elif not_ok:
        detail = ", ".join(f"{n} {s}" for s, n in counts.items() if s != "ok")
        parts[0] += f"; {not_ok} not ok: {detail} — drawn as grey crosses/hatched, not dropped)"
    else:
        parts[0] += ", all ok)"
    if study.hash:
        parts.append(study.hash)
    return "; ".join(parts + notes)


def described(thing):
    return f" — {thing.description.rstrip('.')}" if thing.description else ""


def pick_outputs(study, requested, notes):
    numeric = study.numeric_outputs()
    if requested:
        if requested not in study.table.header and requested != MARGIN:
            raise FolderError(f"--output {requested}: no such column (outputs: {', '.join(study.outputs)})")
        if requested not in study.table.num:
            raise FolderError(f"--output {requested}: the column holds no numbers")
        return [requested]
    skipped = [o for o in study.outputs if o not in numeric]
    if skipped:
        notes.append("not numeric, not drawn: " + ", ".join(skipped))
    if not numeric:
        raise FolderError(f"{study.folder}: no numeric output column to plot")
    return numeric


def study_figures(study, requested, choice):
    """[(name, draw, notes)]: draw() makes the figure; the first is the main picture."""
    t = study.table
    notes = []
    outputs = pick_outputs(study, requested, notes)
    load_matplotlib()  # only now: a bad folder or --output fails fast
    if choice.given():
        return pictures.chosen_figures(plt, study, choice, requested)
    answer = None if requested else \
        (pictures.nested_figures(plt, study) if study.summary else pictures.lock_in_grid_figures(plt, study))
    if answer:
        return answer
    if study.design == "sobol" and not requested and os.path.exists(os.path.join(study.folder, "sensitivity.csv")):
        import sensitivity_figure as sf
        # study.json lists every selected output; fewer than the study has: the user named them.
        declared = study.declared_outputs if len(study.declared_outputs) < len(study.outputs) else []
        figures = [("", lambda: sf.sensitivity_figure(plt, study, sf.Sensitivity(study.folder), declared, notes, label), notes)]
        return figures + [("samples", lambda: sampled_figure(plt, study, outputs[:MAX_PANELS], notes), notes)]
    if study.design in ("monte_carlo", "latin_hypercube", "sobol"):
        return [("", lambda: sampled_figure(plt, study, outputs[:MAX_PANELS], notes), notes)]
    varied = [p for p in study.parameters if len(t.distinct(p)) > 1]
    numeric = sorted([p for p in varied if p in t.num], key=lambda p: -len(t.distinct(p)))
    axes = [p for p in numeric if len(t.distinct(p)) >= AXIS_MIN_VALUES] or numeric[:1]
    if not varied:
        notes.append("no parameter varies")
    panels = outputs[:MAX_PANELS]
    if len(outputs) > MAX_PANELS:
        notes.append(f"first {MAX_PANELS} outputs shown (use --output NAME for another)")
    if study.design == "one_at_a_time" and numeric:
        def at_nominal(x):
            return {p: study.nominal(p) for p in varied if p != x and study.nominal(p) is not None}
        centre = {p: study.nominal(p) for p in varied if study.nominal(p) is not None}
        if centre:
            notes.append("one at a time, the others at nominal " +
                         ", ".join(grid.value_text(study, p, v) for p, v in centre.items()))
        return [("", lambda: grid.line_figure(plt, study, numeric, panels, [], at_nominal, notes), notes)]
    if study.design == "zip" or (len(axes) < 2 and numeric):
        x = numeric[0] if study.design == "zip" else axes[0]
        others = [] if study.design == "zip" else [p for p in varied if p != x]
        if study.design == "zip" and len(varied) > 1:
            notes.append("zip design: " + ", ".join(label(p) for p in varied if p != x) + f" move with {label(x)}")
        groups, held = grid.limit_combinations(study, others, grid.MAX_LINES, notes)
        return [("", lambda: grid.line_figure(plt, study, [x], panels, groups, lambda _: held, notes), notes)]
    if not numeric:  # only categorical parameters: outputs against the first, as points
        x = varied[0] if varied else None
        if x is None:
            return [("", lambda: grid.line_figure(plt, study, ["sample"], panels, [], lambda _: {}, notes), notes)]
        groups, held = grid.limit_combinations(study, varied[1:], grid.MAX_LINES, notes)
        return [("", lambda: grid.line_figure(plt, study, [x], panels, groups, lambda _: held, notes), notes)]
    x, y = axes[0], axes[1]
    if len(t.distinct(x)) < len(t.distinct(y)):
        x, y = y, x
    x, y = sorted([x, y], key=study.parameters.index)  # keep the study's order: first on x
    extras = [p for p in varied if p not in (x, y)]
    facets, held = grid.limit_combinations(study, extras[:2], grid.MAX_FACETS, notes)
    for p in extras[2:] + [p for p in extras[:2] if p not in facets]:
        held.setdefault(p, t.distinct(p)[0])
    if extras[2:]:
        notes.append("held at " + ", ".join(grid.value_text(study, p, held[p]) for p in extras[2:]))
    key = requested or (MARGIN if MARGIN in outputs else outputs[0])
    order = [key] + ([] if requested else [o for o in outputs if o != key])
    return [("" if k == 0 else output,
             lambda output=output: grid.heat_figure(plt, study, x, y, output, facets, held, notes), notes)
            for k, output in enumerate(order)]


def output_paths(folder, out, names):
    main = out or os.path.join(folder, "plot.png")
    stem, ext = os.path.splitext(main)
    base = os.path.join(os.path.dirname(main), "plot") if not out else stem
    return [main if not n else f"{base}-{n}{ext or '.png'}" for n in names]


IMAGE_FORMATS = (".png", ".svg", ".pdf")


def image_metadata(path, title, text):
    """Each writer knows its own keys: PNG text chunks, SVG Dublin Core, PDF info dictionary."""
    suffix = os.path.splitext(path)[1].lower()
    if suffix == ".png":
        return {"Title": title, "Description": text, "Software": "spinfin plot"}
    if suffix == ".svg":
        return {"Title": title, "Description": text, "Creator": "spinfin plot"}
    return {"Title": title, "Subject": text, "Creator": "spinfin plot"}


def save(fig, path, title, text):
    """Title from the study name; the caption (case, statuses, notes) under the figure."""
    fig.suptitle(title, fontsize=12, fontweight="bold")
    width = max(60, int(fig.get_figwidth() * 13))  # characters at 7 pt, leaving room for a legend
    fig.text(0.01, -0.005, "\n".join(textwrap.wrap(text, width)), fontsize=7, ha="left", va="top",
             style="italic")
    # The caption also goes into the PNG's text chunk (Description), where tests and tools read it.
    save_figure(fig, path, dpi=110, bbox_inches="tight", pad_inches=0.15, metadata=image_metadata(path, title, text))
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description="Draw the natural picture of a spinfin study folder.")
    parser.add_argument("folder", metavar="DIR")
    parser.add_argument("--out", help="image file (default DIR/plot.png)")
    parser.add_argument("--output", help="output column to draw (default: the key output)")
    parser.add_argument("--x", help="column on the horizontal axis")
    parser.add_argument("--y", help="column on the vertical axis (with --x a parameter too: a heat map)")
    parser.add_argument("--color", help="column that colours the points, one series per value, or the heat map's value")
    parser.add_argument("--facet", help="column (or COL1,COL2) with one panel per value")
    args = parser.parse_args(argv)
    if os.path.exists(os.path.join(args.folder, "tradeoff.csv")):  # a chance.sweep folder: its trade curve
        import tradeoff_figure
        tradeoff_figure.main([args.folder] + (["--out", args.out] if args.out else []))
        return 0
    try:
        if args.out and os.path.splitext(args.out)[1].lower() not in IMAGE_FORMATS:
            raise FolderError(f"--out {args.out}: unknown image format (allowed: {', '.join(IMAGE_FORMATS)})")
        thing = open_folder(args.folder)
        choice = Choice(args.x, args.y, args.color, args.facet)
        if isinstance(thing, (Flight, Optimization)):
            if args.output:
                raise FolderError(f"--output: a{'' if isinstance(thing, Flight) else 'n'} "
                                  f"{'flight' if isinstance(thing, Flight) else 'optimization'} folder has one "
                                  "picture (use --x/--y to choose its columns)")
            if choice.given():
                load_matplotlib()
                figures = pictures.chosen_figures(plt, thing, choice, None)
                text = f"case: {thing.name} ({'flight' if isinstance(thing, Flight) else 'optimization'})"
                save_all(args, thing.name, figures, lambda notes: "; ".join([text] + notes))
                return 0
        if isinstance(thing, Flight):
            notes = []
            load_matplotlib()
            save_all(args, thing.name, [("", lambda: fly_figure(plt, thing, notes), notes)],
                     lambda notes: "; ".join([f"case: {thing.name} (flight, `spinfin fly`)"] + notes))
            return 0
        if isinstance(thing, Optimization):
            notes = []
            load_matplotlib()
            infeasible = sum(1 for f in thing.feasible if not f)
            text = f"case: {thing.name} (optimization, {thing.table.rows} evaluations, {infeasible} infeasible" \
                   " — red crosses)"
            save_all(args, thing.name, [("", lambda: optimization_figure(plt, thing, notes), notes)],
                     lambda notes: "; ".join([text + described(thing)] + notes))
            return 0
        figures = study_figures(thing, args.output, choice)
        save_all(args, thing.name, figures, lambda notes: caption(thing, notes))
    except FolderError as e:
        print(f"spinfin plot: error: {e}", file=sys.stderr)
        return 2
    return 0


_JOB = None  # the figure job of save_all, inherited by its forked workers


_STOP = None  # set when a figure failed: the workers draw no further figure


def _draw_and_save(k):
    return None if _STOP.is_set() else _JOB(k)


def usable_cores():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def save_all(args, title, figures, caption_of):
    """Draws and saves the figures, on as many cores as there are (up to 4 forked workers: each
    figure is drawn whole by one of them, so the files are those of a sequential run), printing
    each file on stdout and a progress line on stderr in the figures' order."""
    global _JOB
    paths = output_paths(args.folder, args.out, [n for n, _, _ in figures])
    for path in paths:  # a link or an unwritable folder is refused before anything is drawn
        check_writable(path)

    # The figures share one list of notes, to which each draw() appends its own: each figure starts
    # from the notes made before any drawing, so its caption does not depend on which figures one
    # worker drew before it (the same files on 1 core or 4).
    before = {id(notes): list(notes) for _, _, notes in figures}

    def job(k):
        _, draw, notes = figures[k]
        notes[:] = before[id(notes)]
        save(draw(), paths[k], title, caption_of(notes))
        return paths[k]

    _JOB = job
    workers = min(len(figures), usable_cores(), 4)
    if workers > 1:
        import multiprocessing
        global _STOP
        context = multiprocessing.get_context("fork")
        _STOP = context.Event()
        pool = context.Pool(workers)
        try:
            report(pool.imap(_draw_and_save, range(len(figures))), len(figures))
        except BaseException:
            # As a sequential run would: no figure after the first error, and every figure being
            # written finishes or removes its temporary (never a worker killed mid-write).
            _STOP.set()
            raise
        finally:
            pool.close()
            pool.join()
    else:
        report(map(job, range(len(figures))), len(figures))


def report(done, count):
    for k, path in enumerate(done):
        print(path, flush=True)
        print(f"spinfin plot: figure {k + 1} of {count}: {path}", file=sys.stderr, flush=True)


if __name__ == "__main__":
    sys.exit(run(lambda: main(sys.argv[1:]), "spinfin plot", (FolderError,)))
