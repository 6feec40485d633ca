"""`spinfin report DIR` of a study folder (grid, nested, one-at-a-time, zip, Monte Carlo, Latin
hypercube, sobol): the question and its answer from the folder's counts, the inputs, the results
(pictures, the per-design summary, Sobol' indices, the worst and most likely draws with the
command that re-flies each), validity and provenance."""
import csv
import json
import math
import os

from html_page import Raw, esc, number, para, percent, table
from report_common import provenance, sample_command, sort_key, validity_tables
from report_inputs import study_inputs
from study_data import read_json


def at(names, values):
    return ", ".join(f"{n} {number(v)}" for n, v in zip(names, values))


class StudyReport:
    def __init__(self, study):
        self.study = study
        self.record = read_json(os.path.join(study.folder, "study.json"))
        self.spec = self.record.get("study", {}) if isinstance(self.record, dict) else {}
        self.sensitivity = self.read_csv("sensitivity.csv")
        path = os.path.join(study.folder, "most-likely-draws.json")
        self.likely = read_json(path) if os.path.exists(path) else {}
        self.outer = study.summary.parameters if study.summary else \
            [p for p in study.parameters if p not in study.inner_parameters]

    def read_csv(self, name):
        path = os.path.join(self.study.folder, name)
        if not os.path.exists(path):
            return []
        with open(path, newline="") as f:
            return list(csv.DictReader(f))

    # ---- question and answer --------------------------------------------------------------
    def question(self):
        s = self.study
        if s.description:
            return s.description
        varied = ", ".join(s.parameters) or "no parameter"
        return f"What do {', '.join(s.outputs[:4])} do over {varied} ({s.design} design)?"

    def answer(self):
        s = self.study
        parts = []
        if s.summary:
            parts.append(self.nested_answer())
        elif self.sensitivity:
            parts.append(self.sobol_answer())
        if not s.summary:
            parts.append(self.outcome_counts() or self.output_ranges())
        likely = self.likely_answer()
        if likely:
            parts.append(likely)
        outside = s.outcomes_outside_model()
        if outside:
            parts.append(f"{outside} of {len(s.outcomes) * s.table.rows} outcome answers were decided outside the "
                         "model (validity below).")
        return " ".join(p for p in parts if p)

    def outcome_counts(self):
        s = self.study
        texts = []
        for o in s.outcomes:
            true = [t is True for t in s.outcome_true(o)]
            trusted = s.trusted(o)
            k = sum(true)
            valid = sum(1 for t, ok in zip(true, trusted) if t and ok)
            texts.append(f"{o} in {k} of {s.table.rows} rows ({valid} decided in valid flow)")
        if not texts:
            return ""
        text = "; ".join(texts) + "."
        first = s.outcomes[0]
        true_rows = [i for i, t in enumerate(s.outcome_true(first)) if t]
        grid_like = [p for p in self.outer if len(s.table.distinct(p)) <= 12 and len(s.table.distinct(p)) > 1]
        if true_rows and grid_like:
            where = "; ".join(f"{p} " + ", ".join(sorted({s.table.raw[p][i] for i in true_rows}, key=sort_key))
                              for p in grid_like)
            text += f" {first} occurs at {where}."
        elif not true_rows and s.outcomes:
            text += f" No row has {first}."
        return text

    def output_ranges(self):
        s = self.study
        texts = []
        for o in s.numeric_outputs()[:3]:
            values = [(v, i) for i, v in enumerate(s.table.num[o]) if not math.isnan(v) and s.ok[i]]
            if not values:
                continue
            (lo, i), (hi, j) = min(values), max(values)
            texts.append(f"{o} from {number(lo)} at {self.where(i)} to {number(hi)} at {self.where(j)}")
        ok = sum(s.ok)
        return (f"Over the {ok} of {s.table.rows} rows with status ok: " + "; ".join(texts) + ".") if texts else ""

    def where(self, row):
        """A row's varied parameters in words (the row's index when none varies)."""
        t = self.study.table
        varied = [p for p in self.study.parameters if len(t.distinct(p)) > 1]
        return ", ".join(f"{p} {t.raw[p][row]}" for p in varied) or f"row {row}"

    def nested_answer(self):
        summary = self.study.summary
        t = summary.table
        names = summary.outcome_names
        if not names:
            return f"{t.rows} designs, statistics per design in summary.csv."
        o = names[0]
        p, low, high = t.num[f"{o}_probability"], t.num[f"{o}_probability_low"], t.num[f"{o}_probability_high"]
        n = t.num.get("inner_samples", [math.nan] * t.rows)
        k = t.num.get(f"{o}_count", [math.nan] * t.rows)
        order = sorted(range(t.rows), key=lambda i: (p[i], high[i]))
        where = self.outer

        def point(i):
            return (f"{percent(p[i])} ({number(k[i])} of {number(n[i])} draws; 95 % Wilson interval "
                    f"{percent(low[i])}–{percent(high[i])}) at {at(where, [t.num[w][i] if w in t.num else t.raw[w][i] for w in where])}")
        lowest, highest = order[0], order[-1]
        none = [i for i in range(t.rows) if k[i] == 0]
        text = (f"P({o}) over the {t.rows} designs ({' × '.join(where) or 'one point'}, "
                f"{number(n[0])} draws each): lowest {point(lowest)}; highest {point(highest)}. ")
        text += f"{len(none)} of {t.rows} designs had no {o} in their draws"
        if none:
            best = min(none, key=lambda i: high[i])
            text += f" (smallest 95 % upper bound {percent(high[best])} at {at(where, [t.raw[w][best] for w in where])})"
        total = sum(v for v in k if not math.isnan(v))
        flown = sum(v for v in n if not math.isnan(v))
        text += f"; {number(total)} of {number(flown)} flights had {o}."
        return text

    def sobol_answer(self):
        texts = []
        for output in self.sobol_outputs():
            rows = sorted(self.sobol_rows(output), key=lambda r: -r["total"])
            if not rows:
                continue
            lead = rows[0]
            text = (f"{output} is driven most by {lead['parameter']} (total Sobol' index {number(lead['total'], 2)}, "
                    f"95 % interval {number(lead['total_low'], 2)}–{number(lead['total_high'], 2)})")
            if len(rows) > 1:
                text += f", then {rows[1]['parameter']} ({number(rows[1]['total'], 2)})"
            texts.append(text)
        return ("; ".join(texts) + ".") if texts else ""

    def sobol_outputs(self):
        available = list(dict.fromkeys(r["output"] for r in self.sensitivity))
        declared = [o for o in self.study.declared_outputs if o in available]
        if declared and len(declared) < len(available):
            return declared
        preferred = [o for o in ("lock_in", "lock_in_margin") if o in available]
        return preferred or available[:2]

    def sobol_rows(self, output):
        def f(r, *keys):
            for key in keys:
                if key in r and r[key] != "":
                    return float(r[key])
            return math.nan
        return [{"parameter": r.get("parameter", "?"),
                 "first": f(r, "first_order", "s1"), "first_low": f(r, "first_order_low", "s1_low"),
                 "first_high": f(r, "first_order_high", "s1_high"),
                 "total": f(r, "total", "st"), "total_low": f(r, "total_low", "st_low"),
                 "total_high": f(r, "total_high", "st_high")}
                for r in self.sensitivity if r.get("output") == output]

    def likely_answer(self):
        draws = self.likely_draws()
        if not draws:
            return ""
        o, d = draws[0]
        if d is None:
            return f"No draw has {o}."
        return (f"The most likely {o} draw is sample {d.get('sample', d.get('index'))}, "
                f"{number(d.get('sigma_from_centre', d.get('distance_sigma', math.nan)), 3)} σ from the centre.")

    def likely_draws(self):
        if not isinstance(self.likely, dict):
            return []
        out = []
        for o, d in self.likely.items():
            if isinstance(d, dict) or d is None:
                out.append((o, d))
        return out

    # ---- results ---------------------------------------------------------------------------
    def results(self):
        out = []
        if self.study.summary:
            out.append(self.summary_table())
        if self.sensitivity:
            out.append(self.sensitivity_tables())
        out.append(self.draw_tables())
        return "".join(out)

    def summary_table(self):
        s, summary = self.study, self.study.summary
        t = summary.table
        header = list(self.outer)
        for o in summary.outcome_names:
            header += [f"{o} (draws)", f"P({o})", "95 % interval"]
        header += ["flagged draws", "worst draw (re-fly)"]
        rows = []
        for i in range(t.rows):
            row = [t.num[p][i] if p in t.num else t.raw[p][i] for p in self.outer]
            for o in summary.outcome_names:
                row += [f"{t.raw[f'{o}_count'][i]} of {t.raw['inner_samples'][i]}",
                        percent(t.num[f"{o}_probability"][i]),
                        f"{percent(t.num[f'{o}_probability_low'][i])}–{percent(t.num[f'{o}_probability_high'][i])}"]
            row.append(t.raw.get("flagged_samples", [""] * t.rows)[i])
            worst = t.raw.get("worst_sample", [""] * t.rows)[i]
            row.append(Raw(f"<code>{esc(sample_command(s.folder, worst))}</code>") if worst else "—")
            rows.append(row)
        worst_of = (self.spec.get("design", {}).get("inner", {}).get("worst") or {})
        note = f" The worst draw is the one with the {'smallest' if worst_of.get('sense') == 'min' else 'largest'} " \
               f"{worst_of.get('output')}." if worst_of else ""
        return ("<h3>Per design (summary.csv)</h3>\n" + para("Each design flown over the same draws; intervals are "
                "95 % Wilson score intervals." + note) + table(header, rows))

    def sensitivity_tables(self):
        out = ["<h3>Sobol' indices (sensitivity.csv, 95 % bootstrap intervals)</h3>\n"]
        outputs = list(dict.fromkeys(r["output"] for r in self.sensitivity))
        for output in outputs:
            rows = sorted(self.sobol_rows(output), key=lambda r: -r["total"])
            body = [[r["parameter"], r["total"], f"{number(r['total_low'], 3)}–{number(r['total_high'], 3)}",
                     r["first"], f"{number(r['first_low'], 3)}–{number(r['first_high'], 3)}"] for r in rows]
            out.append(table(["parameter", "total index", "95 % interval", "first-order index", "95 % interval"],
                             body, caption=f"output {output}, sorted by total index"))
        return "".join(out)

    def draw_tables(self):
        s = self.study
        rows = []
        for o, d in self.likely_draws():
            if d is None:
                rows.append([f"most likely {o}", "—", f"no row has {o}", "—"])
                continue
            index = d.get("sample", d.get("index"))
            values = d.get("parameters") or d.get("values") or {}
            rows.append([f"most likely {o}", index, values_text(values), Raw(f"<code>{esc(sample_command(s.folder, index))}</code>")])
        margin = "lock_in_margin"
        if margin in s.table.num and not s.summary:
            values = [(v, i) for i, v in enumerate(s.table.num[margin]) if not math.isnan(v)]
            if values:
                v, i = min(values)
                index = s.table.raw["sample"][i] if "sample" in s.table.raw else str(i)
                params = {p: s.table.num[p][i] if p in s.table.num else s.table.raw[p][i] for p in s.parameters}
                rows.append([f"worst (smallest {margin}, {number(v, 3)})", index, values_text(params),
                             Raw(f"<code>{esc(sample_command(s.folder, index))}</code>")])
        if not rows:
            return ""
        return "<h3>Worst and most likely draws</h3>\n" + table(["draw", "sample", "values", "re-fly"], rows)

    # ---- validity and provenance -----------------------------------------------------------
    def validity(self):
        s = self.study
        text = para(f"results.csv: {s.table.rows} rows. `status` is the row's validity (ok: every value decided in "
                    "the model's valid flow); each X_status column says whether outcome X was decided in valid flow.")
        text += validity_tables(s.table.raw, "status", s.validity_columns, self.outer,
                                lambda i: values_text({p: s.table.num[p][i] if p in s.table.num else s.table.raw[p][i]
                                                       for p in s.parameters}))
        return text + (self.decided_per_design() if s.summary else "")

    def decided_per_design(self):
        """summary.csv's X_decided_not_ok: per design, how many draws answered X outside the model."""
        t = self.study.summary.table
        names = [o for o in self.study.summary.outcome_names if f"{o}_decided_not_ok" in t.raw]
        if not names:
            return ""
        rows = [[t.num[p][i] if p in t.num else t.raw[p][i] for p in self.outer] +
                [f"{t.raw[f'{o}_decided_not_ok'][i]} of {t.raw['inner_samples'][i]}" for o in names] for i in range(t.rows)]
        return ("<h3>Outcomes decided outside the model, per design (summary.csv)</h3>\n" +
                table(list(self.outer) + [f"{o} decided outside" for o in names], rows))

    def provenance(self, report_path):
        r = self.record
        fields = [["spinfin version", r.get("spinfin_version", "—")], ["study hash", r.get("study_hash", "—")],
                  ["study name", self.study.name], ["sampling scheme", r.get("sampling_scheme", "—")],
                  ["samples", r.get("samples", "—")]]
        if r.get("shard"):
            fields.append(["shard", json.dumps(r["shard"])])
        return provenance(self.study.folder, report_path, fields,
                          f"spinfin study STUDY.json --out {self.study.folder} (study \"{self.study.name}\"; "
                          "its resolved file is study.json's \"study\")")

    def sections(self, pictures, report_path):
        return [
            ("", "answer", para("Question: " + self.question(), "question") + para(self.answer(), "answer")),
            ("Inputs", "inputs", study_inputs(self.spec)),
            ("Results", "results", pictures + self.results()),
            ("Validity", "validity", self.validity()),
            ("Provenance", "provenance", self.provenance(report_path)),
        ]


def values_text(values):
    """{name: value} or most-likely-draws.json's {name: {"value": v, "sigma": s}} in words."""
    if not isinstance(values, dict):
        return str(values)
    parts = []
    for k, v in values.items():
        if isinstance(v, dict):
            parts.append(f"{k} {number(v.get('value', math.nan))} ({v.get('sigma', math.nan):+.2f} σ)")
        else:
            parts.append(f"{k} {number(v) if isinstance(v, (int, float)) else v}")
    return ", ".join(parts)
