"""Which picture answers the study's question, beyond plot_study.py's general rules:

- a grid with a yes/no outcome (lock_in first) and two or more numeric parameters: heat maps of
  the fraction of rows with the outcome per cell (one row per cell when the parameters on no axis
  are facets; otherwise the fraction over them), small multiples over up to two further
  parameters; then one figure per further outcome (fraction) and numeric output (mean per cell);
- a nested study (summary.csv): P(outcome) per outer point from summary.csv: a heat map with each
  cell's probability and 95% Wilson interval written in it when two or more outer parameters are
  numeric; curves of each probability with its Wilson band and of each output's mean with its
  quantile band, one curve per value of the second outer parameter;
- chosen axes (--x, --y, --color, --facet): study_figures_chosen.py, on results.csv, or on
  summary.csv for a nested study when every named column is there (`lock_in` names
  `lock_in_probability`, an output X `mean_X`).
Each figure is (name, draw, notes): `draw()` makes the matplotlib figure when it is saved.
"""
import study_figures_chosen as chosen
import study_figures_grid as grid
from study_data import Choice, Flight, FolderError, Optimization, label


def numeric_axes(frame, columns):
    """Varied numeric columns, most values first (study order on a tie)."""
    t = frame.table
    varied = [c for c in columns if c in t.num and len(t.distinct(c)) > 1]
    return sorted(varied, key=lambda c: -len(t.distinct(c)))


def study_frame(study):
    return chosen.Frame(study.table, study.ok, study.parameters, study.outcomes,
                        sampled=study.design in ("monte_carlo", "latin_hypercube"), outcome_true=study.outcome_true,
                        trusted=study.trusted)


def summary_frame(study):
    s = study.summary
    return chosen.Frame(s.table, s.ok, s.parameters, [], bands=s.bands, outcome_true=s.outcome_true, trusted=s.trusted)


def heat_axes(frame, columns):
    """x (most values; the study's order on a tie), y (next), and the other varied columns."""
    axes = numeric_axes(frame, columns)
    if len(axes) < 2:
        return None
    x, y = axes[:2]
    return x, y, [c for c in columns if c not in (x, y) and len(frame.table.distinct(c)) > 1]


def lock_in_grid_figures(plt, study):
    """None unless the study is a grid with an outcome and two numeric parameters. Over a design
    (two or more numeric parameters that are not asymmetries) flown over asymmetries (CG offset,
    trim, tilt: study_data.ASYMMETRY_KEYS) the first picture is each outcome's fraction over every
    asymmetry, per design; the asymmetry panels follow as plot-asymmetries.png (and with --facet)."""
    if study.design != "grid" or not study.outcomes:
        return None
    frame = study_frame(study)
    design = [c for c in study.parameters if c not in study.asymmetries]
    over_asymmetries = len(numeric_axes(frame, design)) >= 2 and \
        any(len(study.table.distinct(c)) > 1 for c in study.asymmetries)
    axes = heat_axes(frame, design if over_asymmetries else study.parameters)
    if axes is None:
        return None
    x, y, extras = axes
    order = study.outcomes + [o for o in study.numeric_outputs() if o not in study.outcomes]
    if over_asymmetries:
        return design_figures(plt, study, frame, x, y, extras, order)
    notes = []
    facets, _ = grid.limit_combinations(study, extras[:2], grid.MAX_FACETS, [])
    averaged = [c for c in extras if c not in facets]
    if averaged:
        notes.append("each cell over every value of " + ", ".join(label(c) for c in averaged))

    def draw(output):
        return lambda: grid.heat_figure(plt, study, x, y, output, facets, {}, notes,
                                        fraction=output in study.outcomes)
    return [("" if k == 0 else output, draw(output), notes) for k, output in enumerate(order)]


def design_figures(plt, study, frame, x, y, extras, order):
    """Per design cell: each outcome's fraction (k of n written in the cell) and each output's mean
    over every combination of the asymmetries; then the first outcome per asymmetry combination."""
    asymmetries = [c for c in study.asymmetries if len(study.table.distinct(c)) > 1]
    designs = [c for c in extras if c not in asymmetries]  # further design parameters: panels
    facets, held = grid.limit_combinations(study, designs[:2], grid.MAX_FACETS, [])
    combos = 1
    for c in asymmetries:
        combos *= len(study.table.distinct(c))
    notes = [f"each cell over all {combos} combinations of " + ", ".join(label(c) for c in asymmetries) +
             " (the asymmetries); per asymmetry: plot-asymmetries.png"]
    figures = []
    for k, output in enumerate(order):
        figures.append(("" if k == 0 else output,
                        lambda output=output: grid.heat_figure(plt, study, x, y, output, facets, held, notes,
                                                               fraction=output in study.outcomes, counts=True),
                        notes))
    panel_notes = []
    panels, panel_held = grid.limit_combinations(study, asymmetries[:2], grid.MAX_FACETS, panel_notes)
    rest = [c for c in asymmetries[2:] + designs if c not in panels]
    if rest:
        panel_notes.append("each cell over every value of " + ", ".join(label(c) for c in rest))
    figures.insert(1, ("asymmetries", lambda: grid.heat_figure(plt, study, x, y, order[0], panels, panel_held,
                                                              panel_notes, fraction=order[0] in study.outcomes),
                       panel_notes))
    return figures


def nested_figures(plt, study):
    """None when the summary has no outer parameter to draw against (the sampled view then)."""
    s = study.summary
    frame = summary_frame(study)
    axes = numeric_axes(frame, s.parameters)
    if not axes:
        return None
    notes = [f"from summary.csv: one row per outer point, {inner_count(s)} inner samples each"]
    probabilities = [f"{o}_probability" for o in s.outcome_names]
    statistics = [c for c in (f"mean_{x}" for x in s.statistic_outputs) if c in s.table.num]
    figures = []
    heat = heat_axes(frame, s.parameters)
    if heat and probabilities:
        x, y, extras = heat
        facets, held = grid.limit_combinations(frame, extras[:2], grid.MAX_FACETS, notes)
        for p in extras[2:]:
            held.setdefault(p, frame.table.distinct(p)[0])
        figures.append(("", lambda: grid.heat_figure(plt, frame, x, y, probabilities[0], facets, held, notes,
                                                     fraction=True, bands=s.bands[probabilities[0]]), notes))
        curve_x, colour, curve_facets = x, y, facets
    else:
        curve_x = axes[0]
        others = [c for c in s.parameters if c != curve_x and len(frame.table.distinct(c)) > 1]
        colour, curve_facets = (others[0] if others else None), others[1:3]
    for column in probabilities + statistics:
        name = column if figures else ""  # the first figure is plot.png
        figures.append((name, lambda column=column: chosen.series_figure(plt, frame, curve_x, [column], colour,
                                                                         curve_facets, notes), notes))
    return figures


def inner_count(summary):
    values = summary.table.distinct("inner_samples") if "inner_samples" in summary.table.num else []
    return "/".join(f"{v:g}" for v in values) or "?"


def frame_for(thing, choice):
    """(frame, default x, choice with summary.csv names): a nested study's summary.csv when every
    named column is there (or names an outcome / output it summarizes), else results.csv."""
    if isinstance(thing, Flight):
        t = thing.table
        ok = [s == "ok" for s in t.raw.get("status", ["ok"] * t.rows)]
        return chosen.Frame(t, ok, [], [], outcome_true=lambda c: [None] * t.rows, series=True), "time_s", choice
    if isinstance(thing, Optimization):
        return chosen.Frame(thing.table, [True] * thing.table.rows, [], [],
                            outcome_true=lambda c: [None] * thing.table.rows, series=True), "evaluation", choice
    if thing.summary is not None:
        mapped = {n: thing.summary.column_for(n) for n in choice.names()}
        if all(m in thing.summary.table.header for m in mapped.values()):
            choice = Choice(*(thing.summary.column_for(v) if v else v for v in (choice.x, choice.y, choice.color)),
                            ",".join(mapped[n] for n in choice.facet.split(",")) if choice.facet else None)
            return summary_frame(thing), None, choice
    return study_frame(thing), None, choice


def chosen_figures(plt, thing, choice, requested):
    """The picture of --x/--y/--color/--facet (defaults filled in from the folder)."""
    frame, default_x, choice = frame_for(thing, choice)
    if requested and getattr(thing, "summary", None) is not None and frame.table is thing.summary.table:
        requested = thing.summary.column_for(requested)
    notes = []
    facets = chosen.check_facets(frame, choice.facet)
    color = chosen.check_column(frame, "--color", choice.color, numeric=False) if choice.color else None
    x = chosen.check_column(frame, "--x", choice.x, numeric=True) if choice.x else None
    y = chosen.check_column(frame, "--y", choice.y, numeric=True) if choice.y else None
    design = [c for c in frame.parameters if c not in facets and c != color]
    axes = numeric_axes(frame, design)
    if x is None:
        x = default_x or next((c for c in axes if c != y), None)
    if x is None:  # sampled designs without a numeric parameter: the first numeric output
        x = next((c for c in frame.table.header if c in frame.table.num and c not in ("sample",) + tuple(facets)), None)
        if x is None:
            raise FolderError("--x: no numeric column to draw against")
    heat_y = y if y in frame.parameters else None
    if y is None and not frame.sampled and x in frame.parameters and (color or thing_is_answer_grid(thing)):
        heat_y = next((c for c in axes if c != x), None)
    if x in frame.parameters and heat_y and heat_y != x and not frame.sampled:
        value = color or requested or default_value(thing, frame)
        if value is None:
            raise FolderError(f"--color: a heat map of {x} x {heat_y} needs a value column")
        value = chosen.check_column(frame, "--color", value, numeric=True)
        fraction = value in frame.outcomes or (value in frame.bands and value.endswith("_probability"))
        bands = frame.bands.get(value) if fraction else None
        return [("", lambda: grid.heat_figure(plt, frame, x, heat_y, value, facets, {}, notes, fraction=fraction,
                                              bands=bands), notes)]
    if y is None and frame.sampled:
        return [("", lambda: chosen.histogram_figure(plt, frame, x, color, facets, notes), notes)]
    if y is None:
        y = requested or default_value(thing, frame)
        if y is None or y not in frame.table.num:
            raise FolderError(f"--y: needed with --x {x} here (numeric columns: "
                              f"{chosen.column_list([h for h in frame.table.header if h in frame.table.num])})")
    return [("", lambda: chosen.series_figure(plt, frame, x, [y], color, facets, notes), notes)]


def thing_is_answer_grid(thing):
    return not isinstance(thing, (Flight, Optimization)) and thing.design == "grid" and bool(thing.outcomes)


def default_value(thing, frame):
    """The key column of a heat map or curve: the first outcome (its probability in summary.csv),
    else the first numeric output."""
    if isinstance(thing, (Flight, Optimization)):
        return None
    if frame.table is getattr(thing.summary, "table", None):
        s = thing.summary
        return f"{s.outcome_names[0]}_probability" if s.outcome_names else \
            (f"mean_{s.statistic_outputs[0]}" if s.statistic_outputs else None)
    if thing.outcomes:
        return thing.outcomes[0]
    numeric = thing.numeric_outputs()
    return numeric[0] if numeric else None
