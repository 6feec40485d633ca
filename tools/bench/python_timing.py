#!/usr/bin/python3
"""Wall time of a flight and of a study from Python (spinfin.fly / spinfin.study) against the same
work by the spinfin executable, alternated run by run so that a loaded machine slows both alike
(docs/performance.md, "From Python"). Medians of --repeat runs each.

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
        fly_py, fly_frame, fly_cli, study_py, study_cli = [], [], [], [], []
        for i in range(args.repeat):
            fly_py.append(timed(lambda: spinfin.fly(SCENARIO, out=tmp / "fly-py", force=True, quiet=True)))
            fly_frame.append(timed(lambda: spinfin.fly(SCENARIO, out=tmp / "fly-py", force=True, quiet=True).trajectory))
            fly_cli.append(timed(lambda: subprocess.run([EXE, "fly", str(SCENARIO), "--out", str(tmp / "fly-cli"), "--force"],
                                                        check=True, capture_output=True)))
            study_py.append(timed(lambda: spinfin.study(study, out=tmp / f"study-py-{i}", quiet=True)))
            study_cli.append(timed(lambda: subprocess.run([EXE, "study", str(study), "--out", str(tmp / f"study-cli-{i}"),
                                                           "--quiet"], check=True, capture_output=True)))
        assert (tmp / "fly-py" / "trajectory.csv").read_bytes() == (tmp / "fly-cli" / "trajectory.csv").read_bytes()
        med = statistics.median
        print(f"load average {os.getloadavg()[0]:.1f}, {os.cpu_count()} cores, {args.repeat} runs each, medians:")
        print(f"fly   linear-reentry-demo  python {med(fly_py) * 1e3:7.1f} ms   cli process {med(fly_cli) * 1e3:7.1f} ms"
              f"   ratio {med(fly_py) / med(fly_cli):.3f}")
        print(f"fly + .trajectory DataFrame    python {med(fly_frame) * 1e3:7.1f} ms"
              f"   ratio {med(fly_frame) / med(fly_cli):.3f}")
        print(f"study dispersion x64       python {med(study_py):7.2f} s    cli process {med(study_cli):7.2f} s"
              f"    ratio {med(study_py) / med(study_cli):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
