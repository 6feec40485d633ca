"""`spinfin report DIR` of an optimization folder (history.csv, best.json, optimization.json,
certificate-samples.csv): the question (objective, variables, constraints) and its answer (the
best design, its constraints against their bounds, the certificate on fresh draws), the inputs,
the results, validity and provenance."""
import os

from html_page import Raw, esc, number, pairs, para, percent, table, verdict
from report_common import provenance, validity_tables
from report_inputs import optimization_inputs
from study_data import Table, read_json


def failure_rule(spec):
    """'lock_in is true, or max_fin_normal_force_N > 350 N' from the chance constraints."""
    rules = []
    for c in spec.get("constraints", []):
        if not isinstance(c, dict) or "probability_max" not in c:
            continue
        output = c.get("output", "?")
        if "max" in c:
            rules.append(f"{output} > {number(c['max'])}{unit_of(output)}")
        elif "min" in c:
            rules.append(f"{output} < {number(c['min'])}{unit_of(output)}")
        else:
            rules.append(f"{output} is true")
    return ", or ".join(rules)


def unit_of(column):
    for suffix, unit in (("_N", " N"), ("_deg", " deg"), ("_m2", " m²"), ("_m", " m"), ("_s", " s"), ("_hz", " Hz")):
        if column.endswith(suffix):
            return unit
    return ""


class OptimizationReport:
    def __init__(self, optimization):
        self.opt = optimization
        folder = optimization.folder
        path = os.path.join(folder, "optimization.json")
        self.record = read_json(path) if os.path.exists(path) else {}
        self.spec = self.record.get("optimization", {}) if isinstance(self.record, dict) else {}
        path = os.path.join(folder, "best.json")
        self.best = read_json(path) if os.path.exists(path) else {}
        certificate = os.path.join(folder, "certificate-samples.csv")
        self.fresh = Table(certificate) if os.path.exists(certificate) else None

    def objective(self):
        column = self.best.get("objective_column") or self.opt.objective_column or "objective"
        sense = self.best.get("sense") or ("minimize" if self.opt.minimize else "maximize")
        return column, sense

    def question(self):
        column, sense = self.objective()
        variables = ", ".join(self.opt.variables)
        rule = failure_rule(self.spec)
        text = f"Which {variables} {sense}s {column}"
        plain = [c for c in self.spec.get("constraints", []) if isinstance(c, dict) and "probability_max" not in c]
        chance = [c for c in self.spec.get("constraints", []) if isinstance(c, dict) and "probability_max" in c]
        if chance:
            c = chance[0]
            text += (f" with P(a draw fails) ≤ {percent(c['probability_max'])} at {percent(c.get('confidence', 0.95))} "
                     f"confidence, a draw failing when {rule}")
        if plain:
            text += " subject to " + "; ".join(
                f"{c.get('output', c.get('column', '?'))} " + " and ".join(f"{k} {number(v)}" for k, v in c.items()
                                                                       if k in ("min", "max")) for c in plain)
        text += "?"
        if self.opt.description:
            text += " " + self.opt.description
        return text

    def answer(self):
        best = self.best.get("best") or {}
        column, sense = self.objective()
        if not best:
            return f"No best.json: the run did not finish ({self.opt.table.rows} evaluations in history.csv)."
        variables = ", ".join(f"{k} {number(v)}{unit_of(k)}" for k, v in (best.get("variables") or {}).items())
        if not self.best.get("feasible", best.get("feasible")):
            text = (f"No feasible design found: the least violating one is {variables} (largest constraint violation "
                    f"{number(best.get('max_violation', float('nan')))}), {column} {number(best.get('objective'))}{unit_of(column)}.")
        else:
            text = f"The {'smallest' if sense.startswith('min') else 'largest'} {column}: " \
                   f"{number(best.get('objective'))}{unit_of(column)} at {variables}."
        cert = self.best.get("certificate")
        if isinstance(cert, dict):
            by = cert.get("failures_by_constraint") or {}
            detail = ", ".join(f"{k} {v}" for k, v in by.items())
            text += (f" Certificate: {cert.get('failures')} of {cert.get('fresh_samples')} fresh flights failed"
                     f"{f' ({detail})' if detail else ''}; P(failure) ≤ {percent(cert.get('upper_bound', float('nan')))} at "
                     f"{percent(cert.get('confidence', float('nan')))} confidence (exact Clopper-Pearson), target "
                     f"{percent(cert.get('target', float('nan')))}: {'certified' if cert.get('certified') else 'NOT certified'}.")
        elif best:
            sat = [c for c in best.get("constraints", []) if c.get("satisfied")]
            text += f" {len(sat)} of {len(best.get('constraints', []))} constraints satisfied on its sample set (no certificate)."
        return text

    def results(self):
        best = self.best.get("best") or {}
        out = []
        rows = []
        for name, value in (best.get("variables") or {}).items():
            low, high = self.opt.bounds.get(name, (None, None))
            rows.append([name, value, "—" if low is None else low, "—" if high is None else high, Raw(bar(value, low, high))])
        if rows:
            out.append("<h3>Best design</h3>\n" + table(["variable", "value", "min", "max", "within its bounds"], rows))
        constraints = []
        for c in best.get("constraints", []):
            bound = " and ".join(f"{'≥' if k == 'min' else '≤'} {number(c[k])}" for k in ("min", "max") if k in c)
            constraints.append([c.get("column", "?"), c.get("value", float("nan")), bound,
                                verdict(c.get("satisfied"), "satisfied", "violated")])
        if constraints:
            out.append("<h3>Constraints against their bounds (the best design, its sample set)</h3>\n" +
                       para("chance_X: the smoothed quantile of X at the stage's level (docs/optimize.md)."
                            if any(str(c[0]).startswith("chance_") for c in constraints) else "") +
                       table(["constraint", "value", "bound", ""], constraints))
        cert = self.best.get("certificate")
        if isinstance(cert, dict):
            out.append(self.certificate_table(cert))
        stages = self.best.get("stages") or []
        if stages:
            body = [[s.get("stage"), s.get("samples"), ", ".join(f"{k} {number(v)}" for k, v in (s.get("levels") or {}).items()),
                     sum(st.get("evaluations", 0) for st in s.get("starts", [])),
                     ", ".join(str(st.get("result")) for st in s.get("starts", [])),
                     ", ".join(f"{k} {number(v)}" for k, v in (s.get("best_variables") or {}).items()),
                     s.get("best_objective", float("nan"))] for s in stages]
            out.append("<h3>Stages</h3>\n" + table(["stage", "draws", "levels", "evaluations", "NLopt result",
                                                     "best variables", "best objective"], body))
        return "".join(out)

    def certificate_table(self, cert):
        rows = [["verdict", verdict(cert.get("certified"))],
                ["fresh flights failed", f"{cert.get('failures')} of {cert.get('fresh_samples')}"],
                ["by constraint", ", ".join(f"{k} {v}" for k, v in (cert.get("failures_by_constraint") or {}).items())],
                ["upper bound of P(failure)", percent(cert.get("upper_bound", float("nan")))],
                ["confidence", f"{percent(cert.get('confidence', float('nan')))} (per attempt "
                               f"{percent(cert.get('confidence_per_attempt', float('nan')), 4)})"],
                ["target", percent(cert.get("target", float("nan")))], ["method", cert.get("method", "?")],
                ["seed", cert.get("seed", "?")],
                ["attempts", f"{len(cert.get('attempts', []))} (fresh flights {cert.get('fresh_flights')}, at most "
                             f"{cert.get('max_samples')})"]]
        for name, value in (cert.get("fresh_max") or {}).items():
            rows.append([f"largest {name} over the fresh draws", f"{number(value)}{unit_of(name)}"])
        out = '<h3 id="certificate">Certificate (fresh draws the optimizer never saw)</h3>\n<div class="certificate">' + \
            pairs(rows) + "</div>\n"
        draws = []
        for label, d in (("worst fresh draw (lowest margin of the first chance constraint)", cert.get("worst_fresh_sample")),
                         ("most likely fresh lock-in draw", cert.get("most_likely_lock_in"))):
            if d is None:
                draws.append([label, "—", "none" if "likely" in label else "—"])
                continue
            values = d.get("parameters") or {}
            draws.append([label, d.get("index"), ", ".join(
                f"{k} {number(v.get('value') if isinstance(v, dict) else v)}" for k, v in values.items())])
        out += table(["draw", "fresh row", "values"], draws)
        out += para("Re-fly a fresh draw: put its values at their JSON paths (the sample set above) into "
                    "best-scenario.json and run `spinfin fly FILE --out OUT`; certificate-samples.csv holds every "
                    "fresh row.")
        return out

    def validity(self):
        out = []
        t = self.opt.table
        raw = t.raw
        if "status" in raw:
            out.append(para(f"history.csv: {t.rows} evaluations; an evaluation's status is not ok when one of its "
                            "draws was flown outside the model somewhere."))
            out.append(validity_tables(raw, "status", [], [], None, where=False))
        if "samples_not_ok" in t.num:
            flagged = [v for v in t.num["samples_not_ok"] if v > 0]
            out.append(para(f"Draws not ok within the evaluations: {number(sum(flagged))} draws over {len(flagged)} of "
                            f"{t.rows} evaluations" + (f", at most {number(max(flagged))} in one" if flagged else "") + "."))
        if self.fresh is not None:
            columns = [h for h in self.fresh.header if h.endswith("_status") and h != "status"]
            params = [v.get("name") or v.get("path") for v in (self.spec.get("samples") or {}).get("parameters", [])]
            out.append(para(f"certificate-samples.csv: {self.fresh.rows} fresh flights."))
            out.append(validity_tables(self.fresh.raw, "status", columns, [], lambda i: ", ".join(
                f"{p} {number(self.fresh.num[p][i]) if p in self.fresh.num else self.fresh.raw[p][i]}"
                for p in params if p in self.fresh.raw)))
        return "".join(out)

    def provenance(self, report_path):
        r = self.record
        fields = [["spinfin version", r.get("spinfin_version", "—")], ["optimization hash", r.get("optimization_hash", "—")],
                  ["optimization name", self.opt.name], ["complete", r.get("complete", "—")]]
        return provenance(self.opt.folder, report_path, fields,
                          f"spinfin optimize OPT.json --out {self.opt.folder} (optimization \"{self.opt.name}\"; "
                          "its resolved file is optimization.json's \"optimization\")")

    def sections(self, pictures, report_path):
        return [
            ("", "answer", para("Question: " + self.question(), "question") + para(self.answer(), "answer")),
            ("Inputs", "inputs", optimization_inputs(self.spec, self.record)),
            ("Results", "results", pictures + self.results()),
            ("Validity", "validity", self.validity()),
            ("Provenance", "provenance", self.provenance(report_path)),
        ]


def bar(value, low, high):
    """Where the value lies between its bounds: a bar drawn in CSS, and the fraction in words."""
    if low is None or high is None or high <= low:
        return "—"
    f = min(1.0, max(0.0, (value - low) / (high - low)))
    words = "on the lower bound" if f <= 1e-9 else "on the upper bound" if f >= 1 - 1e-9 else f"{100 * f:.0f} % of the range"
    return (f'<span style="display:inline-block;width:120px;height:10px;background:#ddd;position:relative">'
            f'<span style="position:absolute;left:0;top:0;height:10px;width:{120 * f:.0f}px;background:#1f77b4"></span>'
            f"</span> {esc(words)}")
