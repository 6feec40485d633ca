"""`spinfin report DIR` of a flight folder (`spinfin fly`: summary.json, trajectory.csv): does it
lock in, when, and how validly each outcome was decided; the initial state, the picture, the
outcomes and damping, validity over time and provenance."""
from html_page import number, pairs, para, table
from report_common import counts, provenance

OUTCOMES = ("lock_in", "alpha_divergence", "recovered")


class FlightReport:
    def __init__(self, flight):
        self.flight = flight
        self.summary = flight.summary

    def question(self):
        return f"Does the flight {self.flight.name} lock in (roll resonance: the spin held at the pitch frequency), and when?"

    def decided(self, name):
        status = self.summary.get(f"{name}_status")
        return "decided in valid flow" if status == "ok" else f"decided outside the model ({status})" if status else "validity not recorded"

    def answer(self):
        s = self.summary
        parts = []
        if s.get("lock_in"):
            parts.append(f"Locks in at {number(s.get('lock_in_time_s'))} s ({self.decided('lock_in')}; "
                         f"margin {number(s.get('lock_in_margin'), 3)})")
        else:
            parts.append(f"Does not lock in ({self.decided('lock_in')}; margin {number(s.get('lock_in_margin'), 3)})")
        if s.get("alpha_divergence"):
            parts.append(f"alpha diverges at {number(s.get('alpha_divergence_time_s'))} s")
        if s.get("recovered"):
            parts.append(f"recovers by {number(s.get('recovered_time_s'))} s")
        parts.append(f"peak alpha {number(s.get('peak_alpha_deg'), 3)} deg at {number(s.get('peak_alpha_time_s'))} s")
        parts.append(f"final spin {number(s.get('final_spin_hz'), 3)} Hz")
        parts.append(f"largest fin normal force {number(s.get('max_fin_normal_force_N'), 3)} N")
        parts.append(f"ends at {number(s.get('final_time_s'))} s ({s.get('termination', '?')}); status {s.get('status', '?')}")
        return "; ".join(parts) + "."

    def inputs(self):
        t = self.flight.table
        first = {h: t.raw[h][0] for h in t.header}
        keys = [k for k in ("time_s", "altitude_m", "mach", "speed_m_s", "alpha_total_deg", "spin_hz", "cant_deg") if k in first]
        return (para("The folder holds the flight, not its scenario file; the state at the first row of trajectory.csv:") +
                pairs([[k, first[k]] for k in keys]) +
                para(f"Scenario hash {self.summary.get('scenario_hash', '—')} (the same scenario file gives the same hash)."))

    def results(self):
        s = self.summary
        rows = []
        for name in OUTCOMES:
            if name in s:
                rows.append([name, "yes" if s[name] else "no", s.get(f"{name}_time_s", float("nan")), s.get(f"{name}_status", "—")])
        for name, unit in (("lock_in_margin", ""), ("peak_alpha_deg", " deg"), ("max_fin_normal_force_N", " N")):
            if name in s:
                stem = name.rsplit("_", 1)[0] if unit else name
                rows.append([name, f"{number(s[name], 4)}{unit}", s.get(f"{stem}_time_s", float("nan")), s.get(f"{stem}_status", "—")])
        out = "<h3>Outcomes</h3>\n" + table(["outcome", "value", "at time (s)", "status"], rows)
        other = [[k, number(s[k])] for k in ("time_in_resonance_s", "longest_resonance_cycles", "final_spin_hz", "steps",
                                              "rhs_evaluations") if k in s]
        damping = s.get("damping") or {}
        other += [[f"damping.{k}", ", ".join(number(x) for x in v) if isinstance(v, list) else number(v) if v is not None else "—"]
                  for k, v in damping.items()]
        return out + "<h3>Flight</h3>\n" + pairs(other)

    def validity(self):
        s, f = self.summary, self.flight
        rows = [[k, v] for k, v in s.items() if k.endswith("_status") or k == "status"]
        out = table(["summary field", "value"], rows)
        raw = f.table.raw.get("status", [])
        c = counts(raw)
        out += para(f"trajectory.csv: {len(raw)} rows; status " + ", ".join(f"{n} {k}" for k, n in c.items()) + ".")
        spans = f.spans(f.not_ok())
        if spans:
            out += table(["from (s)", "to (s)"], [[a, b] for a, b in spans[:20]],
                         caption="times when the flow left the model's validity (status not ok)")
        return out

    def provenance(self, report_path):
        s = self.summary
        fields = [["spinfin version", s.get("spinfin_version", "—")], ["scenario hash", s.get("scenario_hash", "—")]]
        return provenance(self.flight.folder, report_path, fields, f"spinfin fly SCENARIO.json --out {self.flight.folder}")

    def sections(self, pictures, report_path):
        return [
            ("", "answer", para("Question: " + self.question(), "question") + para(self.answer(), "answer")),
            ("Inputs", "inputs", self.inputs()),
            ("Results", "results", pictures + self.results()),
            ("Validity", "validity", self.validity()),
            ("Provenance", "provenance", self.provenance(report_path)),
        ]
