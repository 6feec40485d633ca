#!/usr/bin/env python3
"""Regenerates the figures of Kryvoruka & Ashurst (1974) from the spinfin engine.

Every number plotted comes from a `spinfin` subcommand run now (no stored data). Used by
`spinfin report [--out DIR] [--quick]`; `--quick` lowers the resolution for tests.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fly_figure  # noqa: E402
from safe_output import check_writable, run, save_figure  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VEHICLES = os.path.join(ROOT, "configs", "vehicles")
SCENARIOS = os.path.join(ROOT, "configs", "scenarios")


class Spinfin:
    def __init__(self, exe):
        self.exe = exe

    def json(self, *args):
        out = subprocess.run([self.exe, *map(str, args)], check=True, capture_output=True, text=True)
        return json.loads(out.stdout)

    def fly(self, scenario, out_dir):
        subprocess.run([self.exe, "fly", scenario, "--out", out_dir], check=True,
                       capture_output=True, text=True)
        with open(os.path.join(out_dir, "trajectory.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        with open(os.path.join(out_dir, "summary.json")) as f:
            summary = json.load(f)
        return rows, summary


def frange(start, stop, count):
    return [start + (stop - start) * i / (count - 1) for i in range(count)]


class Progress:
    """`report: figure k of n: FILE` on stderr as each figure is written (the flights take seconds)."""
    done = 0
    total = 0


def save(fig, out, name, caption):
    fig.text(0.01, 0.005, caption, fontsize=7, ha="left", va="bottom", style="italic")
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    path = os.path.join(out, name)
    save_figure(fig, path, dpi=110)
    plt.close(fig)
    print(path, flush=True)
    Progress.done += 1
    print(f"spinfin report: figure {Progress.done} of {Progress.total}: {name}", file=sys.stderr, flush=True)


def column(rows, key):
    return [float(r[key]) for r in rows]


def fig2(sf, out, q):
    step = 10 if q else 5
    j = sf.json("crossflow", "--mach", 7, "--half-angle", 10, "--bluntness", 0.0, "--alpha", 2.5,
                "--entropy", "sharp", "--step", step)
    fig, axes = plt.subplots(3, 1, figsize=(6, 7), sharex=True)
    axes[0].plot(j["roll_deg"], j["pressure_ratio"], "o-")
    axes[0].set_ylabel("surface pressure p/p∞ (-)")
    axes[1].plot(j["roll_deg"], j["density_ratio"], "o-")
    axes[1].set_ylabel("surface density ρ/ρ∞ (-)")
    axes[2].plot(j["roll_deg"], j["crossflow_angle_deg"], "o-")
    axes[2].set_ylabel("cross-flow angle δf (deg)")
    axes[2].set_xlabel("roll angle φ (deg)")
    save(fig, out, "fig02_sharp_cone_surface_flow.png",
         "Fig. 2: sharp 10° cone, Mach 7, α = 2.5°: tangent-cone pressure, density and cross-flow")


def fig3(sf, out, q):
    step = 10 if q else 5
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, eta, entropy in (("sharp (η = 0)", 0.0, "sharp"), ("blunt (η = 0.25)", 0.25, "blunt")):
        j = sf.json("crossflow", "--mach", 10, "--half-angle", 15, "--bluntness", eta, "--alpha", 15,
                    "--entropy", entropy, "--step", step)
        ax.plot(j["roll_deg"], j["crossflow_angle_deg"], "o-", label=label)
    ax.set_xlabel("roll angle φ (deg)")
    ax.set_ylabel("cross-flow angle δf (deg)")
    ax.legend()
    save(fig, out, "fig03_crossflow_15deg_cone.png",
         "Fig. 3: 15° sphere-cones at α = 15°, Mach 10: cross-flow angle, sharp vs blunt")


def fig4(sf, out, q):
    alphas = frange(0.5, 20, 5 if q else 20)
    fig, ax = plt.subplots(figsize=(6, 4))
    for label, eta, entropy in (("sharp η = 0.017", 0.017, "sharp"), ("blunt η = 0.25", 0.25, "blunt")):
        peaks = [sf.json("crossflow", "--mach", 10, "--half-angle", 10, "--bluntness", eta,
                         "--alpha", a, "--entropy", entropy)["max_crossflow_angle_deg"] for a in alphas]
        ax.plot(alphas, peaks, "o-", label=label)
    ax.plot(alphas, alphas, "k:", label="δf = α (paper: sharp, α < 5°)")
    small = [a for a in alphas if a <= 5.0]
    ax.plot(small, [4 * a for a in small], "k--", label="δf = 4α (paper: blunt, α < 5°)")
    ax.set_xlabel("total angle of attack α (deg)")
    ax.set_ylabel("max cross-flow angle (deg)")
    ax.legend()
    save(fig, out, "fig04_max_crossflow.png",
         "Fig. 4: maximum surface cross-flow angle, 10° cones, Mach 10")


def fin_series(sf, vehicle, mach, alphas, cant):
    rows = [sf.json("fins", "--vehicle", vehicle, "--mach", mach, "--alpha", a, "--cant", cant)
            for a in alphas]
    return rows


def fig5_6(sf, out, q):
    alphas = frange(0, 24, 5 if q else 13)
    for fig_no, name, label in ((5, "paper-sharp-two-fin.json", "sharp"), (6, "paper-blunt-two-fin.json", "blunt")):
        vehicle = os.path.join(VEHICLES, name)
        fig, ax = plt.subplots(figsize=(6, 4))
        for cant in ((5,) if q else (2.5, 5, 10)):
            rows = fin_series(sf, vehicle, 10, alphas, cant)
            ax.plot(alphas, [r["cl_cant"] for r in rows], "-", label=f"Clδ·δc, δc = {cant}°")
            ax.plot(alphas, [r["cl_phi1"] for r in rows], "--", label=f"Clφ1, δc = {cant}°")
            ax.plot(alphas, [r["cl_phi2"] for r in rows], ":", label=f"Clφ2, δc = {cant}°")
        ax.set_xlabel("angle of attack α (deg)")
        ax.set_ylabel("fin-pair rolling moment coefficient (-)")
        ax.legend(fontsize=7)
        save(fig, out, f"fig{fig_no:02d}_fin_pair_roll_{label}.png",
             f"Fig. {fig_no}: fin-pair rolling moment coefficients, {label} 10° cone, Mach 10")


def fig7(sf, out, q):
    rolls = frange(0, 360, 13 if q else 37)
    fig, ax = plt.subplots(figsize=(6, 4))
    for name, label in (("paper-sharp-two-fin.json", "sharp"), ("paper-blunt-two-fin.json", "blunt")):
        vehicle = os.path.join(VEHICLES, name)
        cm = [sf.json("fins", "--vehicle", vehicle, "--mach", 10, "--alpha", 12, "--cant", 5,
                      "--roll", r)["cn_yaw"] for r in rolls]
        ax.plot(rolls, cm, "o-", label=label)
    ax.set_xlabel("roll orientation φ (deg)")
    ax.set_ylabel("induced yawing moment coefficient (-)")
    ax.legend()
    save(fig, out, "fig07_induced_yaw.png",
         "Fig. 7: induced yawing moment, two fins, α = 12°, Mach 10, δc = 5°")


def flight_figure(sf, out, scenarios, name, caption):
    """α and the frequency panel of `spinfin plot` on a fly folder (fly_figure.frequency_panel):
    spin, the critical spin p_crit (where the spin locks in; the paper's Figs. 11-12 call it
    "natural pitch frequency (pcrit)") and ω_n. One flight: a colour per quantity; several: a
    colour per flight, the line style per quantity."""
    fig, axes = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    with tempfile.TemporaryDirectory() as tmp:
        for i, (label, scenario) in enumerate(scenarios):
            rows, summary = sf.fly(os.path.join(SCENARIOS, scenario), os.path.join(tmp, label))
            t = column(rows, "time_s")
            colour = f"C{i}" if len(scenarios) > 1 else None
            lock = "lock-in" if summary.get("lock_in") else "no lock-in"
            axes[0].plot(t, column(rows, "alpha_total_deg"), color=colour or fly_figure.COLOURS["alpha"],
                         label=f"{label} ({lock})")
            fly_figure.frequency_panel(axes[1], t, column(rows, "spin_hz"),
                                       [p / (2 * math.pi) for p in column(rows, "critical_spin_rad_s")],
                                       column(rows, "pitch_frequency_hz"), colour,
                                       f", {label}" if len(scenarios) > 1 else "")
    axes[0].set_ylabel("total angle of attack (deg)")
    axes[1].set_xlabel("time (s)")
    axes[0].legend(fontsize=7)
    axes[1].legend(fontsize=7)
    save(fig, out, name, caption)


def fig8(sf, out, q):
    flight_figure(sf, out, (("cant only (linear)", "paper-two-fin-linear.json"),
                            ("with induced roll", "paper-two-fin-nonlinear.json"),
                            ("four fins", "paper-four-fin.json")),
                  "fig08_two_fin_flight.png",
                  "Fig. 8: blunt cone, 1° trim, y0/d = 0.002: two-fin flight with and without induced roll")


def fig9_10(sf, out, q):
    alphas = frange(0, 24, 5 if q else 13)
    for fig_no, two, four, label in ((9, "paper-sharp-two-fin.json", "paper-sharp-four-fin.json", "sharp"),
                                     (10, "paper-blunt-two-fin.json", "paper-blunt-four-fin.json", "blunt")):
        fig, ax = plt.subplots(figsize=(6, 4))
        for name, style in ((two, "-"), (four, "--")):
            path = os.path.join(VEHICLES, name)
            if not os.path.exists(path):
                continue
            rows = fin_series(sf, path, 10, alphas, 5)
            ax.plot(alphas, [r["cl_phi1"] for r in rows], style, label=name.replace(".json", ""))
        ax.set_xlabel("angle of attack α (deg)")
        ax.set_ylabel("induced roll coefficient Clφ1 (-)")
        ax.legend(fontsize=7)
        save(fig, out, f"fig{fig_no:02d}_two_vs_four_fin_{label}.png",
             f"Fig. {fig_no}: {label} cone, Mach 10, δc = 5°: two-fin Clφ1 vs four-fin difference term")


def fig11_12(sf, out, q):
    flight_figure(sf, out, (("uncontrolled", "rvrtv-uncontrolled.json"),), "fig11_rvrtv_uncontrolled.png",
                  "Fig. 11: RVRTV without roll control: α, spin, critical spin p_crit and natural pitch frequency")
    flight_figure(sf, out, (("controlled", "rvrtv-controlled.json"),), "fig12_rvrtv_controlled.png",
                  "Fig. 12: RVRTV with four-fin roll control: α, spin, critical spin p_crit and natural pitch frequency")


def fig13(sf, out, q):
    machs = frange(1.5, 5, 5 if q else 15)
    vehicle = os.path.join(VEHICLES, "rvrtv.json")
    cant = 2.0
    values = [sf.json("fins", "--vehicle", vehicle, "--mach", m, "--alpha", 0, "--cant", cant)["cl_cant"] / cant
              for m in machs]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(machs, values, "o-", label="theory (spinfin)")
    ax.set_xlabel("Mach number (-)")
    ax.set_ylabel("fin cant roll coefficient Clδ (per deg)")
    ax.legend()
    save(fig, out, "fig13_cant_coefficient_vs_mach.png",
         "Fig. 13: RVRTV fin cant roll moment coefficient vs Mach, α = 0")


# Each function with the number of files it writes (fig5_6 writes Figs. 5 and 6, ...).
FIGURES = ((fig2, 1), (fig3, 1), (fig4, 1), (fig5_6, 2), (fig7, 1), (fig8, 1), (fig9_10, 2), (fig11_12, 2),
           (fig13, 1))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--spinfin", required=True, help="path of the spinfin executable")
    parser.add_argument("--out", default=os.path.join("results", "paper"))
    parser.add_argument("--quick", action="store_true", help="reduced resolution (tests)")
    args = parser.parse_args()
    check_writable(os.path.join(args.out, "fig2.png"))  # a folder that cannot be written: exit 2 now
    sf = Spinfin(args.spinfin)
    failures = 0
    Progress.total = sum(n for _, n in FIGURES)
    for fig, files in FIGURES:
        before = Progress.done
        try:
            fig(sf, args.out, args.quick)
        except subprocess.CalledProcessError as e:
            failures += 1
            Progress.done = before + files  # the next figure's number stays its own
            print(f"report: {fig.__name__} failed: {' '.join(e.cmd)}: {e.stderr.strip()}", file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(run(main, "spinfin report"))
