#!/usr/bin/python3
"""Wall time of a flight and of a study from Python against the same work in C++ (docs/performance.md,
"From Python"): spinfin.fly in a loop against BM_FlyProcess's process_ms (spinfin_bench: the same
scenario loaded, flown and written in process, in a loop), and spinfin.study against the spinfin
executable, alternated run by run so that a loaded machine slows both alike. Medians.

  PYTHONPATH=build/python /usr/bin/python3 tools/bench/python_timing.py [--repeat 7]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import spinfin

ROOT = Path(__file__).resolve().parents[2]
EXE = os.environ.get("SPINFIN_EXE", str(ROOT / "build" / "spinfin"))
BENCH = os.environ.get("SPINFIN_BENCH", str(ROOT / "build" / "spinfin_bench"))
SCENARIO = ROOT / "configs" / "scenarios" / "linear-reentry-demo.json"


def study_file(folder: Path) -> Path:
    """configs/studies/dispersion.json with 64 of its 200 draws: a few seconds on 2 cores."""
    spec = json.loads((ROOT / "configs" / "studies" / "dispersion.json").read_text())
    spec["base"] = str(SCENARIO)
    spec["design"]["samples"] = 64
    path = folder / "study.json"
    path.write_text(json.dumps(spec))
    return path


def timed(work) -> float:
    start = time.perf_counter()
    work()
    return time.perf_counter() - start


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="spinfin-timing-") as tmp:
        tmp = Path(tmp)
        study = study_file(tmp)
        bench = subprocess.run([BENCH, "--benchmark_filter=BM_FlyProcess$", "--benchmark_repetitions=3",
                                "--benchmark_format=json"], check=True, capture_output=True, text=True, cwd=ROOT / "build")
        in_process = statistics.median(b["process_ms"] for b in json.loads(bench.stdout)["benchmarks"]
                                       if b.get("run_type") == "iteration") / 1e3
        fly_py, fly_frame, study_py, study_cli = [], [], [], []
        for i in range(3 * args.repeat):  # a flight is short: more runs, in a loop as the benchmark's
            fly_py.append(timed(lambda: spinfin.fly(SCENARIO, out=tmp / "fly-py", force=True, quiet=True)))
        for i in range(3 * args.repeat):
            fly_frame.append(timed(lambda: spinfin.fly(SCENARIO, out=tmp / "fly-py", force=True, quiet=True).trajectory))
        for i in range(args.repeat):
            study_py.append(timed(lambda: spinfin.study(study, out=tmp / f"study-py-{i}", quiet=True)))
            study_cli.append(timed(lambda: subprocess.run([EXE, "study", str(study), "--out", str(tmp / f"study-cli-{i}"),
                                                           "--quiet"], check=True, capture_output=True)))
        subprocess.run([EXE, "fly", str(SCENARIO), "--out", str(tmp / "fly-cli")], check=True, capture_output=True)
        assert (tmp / "fly-py" / "trajectory.csv").read_bytes() == (tmp / "fly-cli" / "trajectory.csv").read_bytes()
        med = statistics.median
        print(f"load average {os.getloadavg()[0]:.1f}, {os.cpu_count()} cores, medians:")
        print(f"fly linear-reentry-demo: spinfin.fly {med(fly_py) * 1e3:6.1f} ms, in process (BM_FlyProcess "
              f"process_ms) {in_process * 1e3:6.1f} ms, ratio {med(fly_py) / in_process:.3f}")
        print(f"fly + .trajectory (DataFrame of 12,001 x 31): {med(fly_frame) * 1e3:6.1f} ms, ratio "
              f"{med(fly_frame) / in_process:.3f}")
        print(f"study dispersion x 64: spinfin.study {med(study_py):5.2f} s, spinfin study (process) {med(study_cli):5.2f} s, "
              f"ratio {med(study_py) / med(study_cli):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
