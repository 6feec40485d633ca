#!/usr/bin/python3
"""Does a spin-finned re-entry vehicle lock into roll resonance? spinfin from Python, end to end.

1. flies the RVRTV flight vehicle without roll control (configs/scenarios/rvrtv-uncontrolled.json,
   the paper's Fig. 11) and plots alpha and the spin against the critical spin p_crit;
2. runs a small study: P(lock-in) of the paper's blunt cone with fixed-cant fins over 2 and 4 fins
   x cant, each design flown over the same 16 asymmetry draws (a reduced
   configs/studies/lock-in-probability.json), and plots P(lock-in) with its 95 % interval.

Run from anywhere after the README's first Quick-start command:  /usr/bin/python3 tools/python/examples/lock_in.py
It writes results/python-example/lock-in-example.png beside the flight's and the study's folders.
About a minute on 2 cores (the fin tables are built once, then reused from ~/.cache/spinfin).
"""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # a script: draw into a file, no window needed
import matplotlib.pyplot as plt
import numpy as np

import spinfin

ROOT = Path(__file__).resolve().parents[3]
OUT = ROOT / "results" / "python-example"
sys.path.insert(0, str(ROOT / "tools" / "report"))
from safe_output import save_figure  # noqa: E402 (the project's atomic, link-refusing figure writer)

# 1. One flight: the trajectory as a DataFrame (the columns of trajectory.csv), the summary as a dict.
flight = spinfin.fly(ROOT / "configs/scenarios/rvrtv-uncontrolled.json", out=OUT / "rvrtv", force=True)
t = flight.trajectory
s = flight.summary
print(f"lock-in: {s['lock_in']} at {s.get('lock_in_time_s')} s; peak alpha {s['peak_alpha_deg']:.2f} deg")

# 2. A small study, given as a dict: relative "$file"/base paths resolve against the current
# directory, so the base is named absolutely here.
study = json.loads((ROOT / "configs/studies/lock-in-probability.json").read_text())
study["base"] = str(ROOT / "configs/scenarios/paper-blunt-fixed-cant.json")
study["parameters"] = [{"path": "vehicle.fin_count", "values": [2, 4]},
                       {"path": "initial.cant_deg", "values": [1, 4, 8]}]
study["design"]["inner"]["samples"] = 16
folder = OUT / "lock-in-probability"
if folder.exists():  # a finished run is read back; an interrupted one (Ctrl-C) is resumed
    done = spinfin.open(folder) if (folder / "summary.csv").exists() else spinfin.study(study, out=folder, resume=True)
else:
    done = spinfin.study(study, out=folder)
summary = done.summary  # one row per design: counts, probabilities and Wilson intervals

fig, (ax_alpha, ax_spin, ax_p) = plt.subplots(3, 1, figsize=(7, 9), constrained_layout=True)
ax_alpha.plot(t["time_s"], t["alpha_total_deg"], color="tab:red", lw=1)
ax_alpha.set(ylabel="α, deg", title="RVRTV without roll control")
ax_spin.plot(t["time_s"], t["spin_hz"], label="spin", color="tab:blue", lw=1.2)
ax_spin.plot(t["time_s"], t["critical_spin_rad_s"] / (2 * np.pi), label="p_crit", color="tab:orange", lw=1.2)
if s["lock_in"]:
    ax_spin.axvline(s["lock_in_time_s"], color="grey", ls=":", label="lock-in")
ax_spin.set(xlabel="time, s", ylabel="Hz")
ax_spin.legend()
for fins, rows in summary.groupby("fin_count"):
    p = rows["lock_in_probability"].to_numpy()
    err = [p - rows["lock_in_probability_low"].to_numpy(), rows["lock_in_probability_high"].to_numpy() - p]
    ax_p.errorbar(rows["cant_deg"], p, yerr=err, marker="o", capsize=3, label=f"{fins} fins")
ax_p.set(xlabel="fin cant, deg", ylabel="P(lock-in), 95 % interval", ylim=(-0.05, 1.05),
         title=f"{int(summary['inner_samples'].iloc[0])} asymmetry draws per design")
ax_p.legend()
save_figure(fig, OUT / "lock-in-example.png", dpi=120)
print(f"wrote {OUT / 'lock-in-example.png'}")
