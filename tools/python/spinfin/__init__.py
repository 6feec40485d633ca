"""spinfin from Python: the C++ engine in process, numpy arrays and pandas DataFrames out.

The one-point physics (shock, expansion, cone, atmosphere, crossflow, body, fins) takes the
command line's options as keyword arguments (``--half-angle`` is ``half_angle``; angles in
degrees as on the command line) and returns the fields of the command's JSON as a dict, with
numeric lists as numpy arrays: the same numbers to the last digit. ``fly``, ``study`` and
``optimize`` run the same code as ``spinfin fly|study|optimize`` and return the output folder's
files as DataFrames and dicts; ``open`` reads any such folder.

Bad input raises ValueError with the command line's one-line message (JSON path or option, value,
allowed range); a missing input file or a failed write raises OSError. Ctrl-C stops a study with
the rows so far kept in ``out``; ``study(..., resume=True)`` continues it.
"""
from __future__ import annotations

import dataclasses
import errno
import io
import json
import math
import os
import shutil
import tempfile
from pathlib import Path
from typing import Any, Callable, Mapping, Optional, Union

import numpy as np
import pandas as pd

from . import _core

__all__ = ["shock", "expansion", "cone", "atmosphere", "crossflow", "body", "fins", "fly", "study", "optimize",
           "open", "Flight", "Study", "Optimization"]

Input = Union[str, os.PathLike, Mapping[str, Any]]


# ---------------------------------------------------------------- one-point physics

def _option_text(name: str, value: Any) -> str:
    """A keyword argument as the command line would spell it (numbers shortest round-trip)."""
    if isinstance(value, bool):
        raise TypeError(f"{name}: expected a number or a string, got {value!r}")
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, (str, os.PathLike)):
        return os.fspath(value)
    raise TypeError(f"{name}: expected a number or a string, got {type(value).__name__}")


def _is_numeric_list(v: list) -> bool:
    return bool(v) and all(x is None or (isinstance(x, (int, float)) and not isinstance(x, bool)) for x in v) \
        and any(x is not None for x in v)


def _to_python(v: Any) -> Any:
    """JSON values as Python: numeric lists become float arrays (null as NaN), the rest as is."""
    if isinstance(v, dict):
        return {k: _to_python(x) for k, x in v.items()}
    if isinstance(v, list):
        if _is_numeric_list(v):
            return np.array([math.nan if x is None else x for x in v], dtype=float)
        return [_to_python(x) for x in v]
    return v


def _point(command: str, **options: Any) -> dict:
    args = [command]
    for name, value in options.items():
        if value is None:
            continue  # the command's default
        args += ["--" + name.replace("_", "-"), _option_text(name, value)]
    return _to_python(json.loads(_core.run_point(args)))


def shock(*, mach: float, deflection: float, gamma: Optional[float] = None) -> dict:
    """Weak attached oblique shock on a wedge (``spinfin shock``); deflection in degrees."""
    return _point("shock", mach=mach, deflection=deflection, gamma=gamma)


def expansion(*, mach: float, turn: float, gamma: Optional[float] = None) -> dict:
    """Prandtl-Meyer expansion through a turn (``spinfin expansion``); turn in degrees."""
    return _point("expansion", mach=mach, turn=turn, gamma=gamma)


def cone(*, mach: float, half_angle: float, gamma: Optional[float] = None) -> dict:
    """Taylor-Maccoll flow over a sharp cone at zero incidence (``spinfin cone``); degrees."""
    return _point("cone", mach=mach, gamma=gamma, half_angle=half_angle)


def atmosphere(*, altitude_m: float) -> dict:
    """U.S. Standard Atmosphere 1976 at a geometric altitude, 0-86 km (``spinfin atmosphere``)."""
    return _point("atmosphere", altitude_m=altitude_m)


def crossflow(*, mach: float, half_angle: float, bluntness: float, alpha: float, gamma: Optional[float] = None,
              entropy: Optional[str] = None, step: Optional[float] = None, decay_start_deg: Optional[float] = None,
              station_x_over_rn: Optional[float] = None, reynolds_per_m: Optional[float] = None,
              base_radius_m: Optional[float] = None) -> dict:
    """Surface flow and cross-flow round a sphere-cone at one station (``spinfin crossflow``).

    The per-roll fields (roll_deg, crossflow_angle_deg, pressure_ratio, surface_mach,
    density_ratio) are numpy arrays over roll; angles in degrees.
    """
    return _point("crossflow", mach=mach, half_angle=half_angle, bluntness=bluntness, alpha=alpha, gamma=gamma,
                  entropy=entropy, step=step, decay_start_deg=decay_start_deg, station_x_over_rn=station_x_over_rn,
                  reynolds_per_m=reynolds_per_m, base_radius_m=base_radius_m)


def body(*, mach: float, half_angle: float, bluntness: float, alpha: float, gamma: Optional[float] = None,
         moment_ref_x_over_d: Optional[float] = None) -> dict:
    """Normal-force, axial-force, pitching-moment and pitch-damping coefficients of the finless
    sphere-cone (``spinfin body``); angles in degrees."""
    return _point("body", mach=mach, half_angle=half_angle, bluntness=bluntness, alpha=alpha, gamma=gamma,
                  moment_ref_x_over_d=moment_ref_x_over_d)


def fins(*, vehicle: Union[str, os.PathLike], mach: float, alpha: float, cant: Optional[float] = None,
         roll: Optional[float] = None, windward: Optional[str] = None, entropy: Optional[str] = None,
         reynolds_per_m: Optional[float] = None) -> dict:
    """Fin-set roll, pitch and yaw coefficients of a vehicle file at one Mach, incidence, cant
    and roll (``spinfin fins``, docs/fins.md); angles in degrees."""
    _require_file(vehicle)
    return _point("fins", vehicle=vehicle, windward=windward, entropy=entropy, reynolds_per_m=reynolds_per_m,
                  mach=mach, alpha=alpha, cant=cant, roll=roll)


# ---------------------------------------------------------------- inputs and output folders

def _require_file(path: Union[str, os.PathLike]) -> None:
    if not os.path.isfile(path):
        raise FileNotFoundError(errno.ENOENT, "no such input file", os.fspath(path))


def _source(value: Input) -> "_core.Source":
    """A path, a JSON string (starting with '{') or a dict, for the same reader as the CLI."""
    if isinstance(value, Mapping):
        return _core.Source(json.dumps(value), True, "<dict>")
    if isinstance(value, str) and value.lstrip().startswith("{"):
        return _core.Source(value, True, "<json string>")
    if isinstance(value, (str, os.PathLike)):
        _require_file(value)
        return _core.Source(os.fspath(value), False, "")
    raise TypeError(f"expected a path, a JSON string or a dict, got {type(value).__name__}")


def _threads(threads: int) -> int:
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or not 0 <= threads <= 1024:
        raise ValueError(f"--threads: value {threads!r} is outside the allowed range [0, 1024]: "
                         "a thread count, 0 for all cores")
    return int(threads)


def _csv(path: Path) -> Optional[pd.DataFrame]:
    # round_trip: each number is the double the file's text stands for.
    return pd.read_csv(path, float_precision="round_trip") if path.is_file() else None


def _bytes(path: Path) -> Optional[bytes]:
    return path.read_bytes() if path.is_file() else None


def _json(path: Path) -> Optional[dict]:
    return json.loads(path.read_text()) if path.is_file() else None


def _trajectory(data: bytes) -> pd.DataFrame:
    """trajectory.csv's bytes as _csv would read them, parsed in C++ (a flight has 10^4 rows)."""
    columns = _core.read_plain_csv(data)
    if columns is None:
        return pd.read_csv(io.BytesIO(data), float_precision="round_trip")
    return pd.DataFrame(columns, copy=False)


class Flight:
    """One flight: `summary` (summary.json as a dict), `trajectory` (trajectory.csv as a
    DataFrame, parsed on first use: a flight's call costs the flight, not the parse), `folder`
    (None: flown into a temporary folder, since removed)."""

    def __init__(self, summary: dict, trajectory_csv: Optional[bytes], folder: Optional[Path] = None):
        self.summary = summary
        self.folder = folder
        self._csv = trajectory_csv
        self._frame: Optional[pd.DataFrame] = None

    @property
    def trajectory(self) -> Optional[pd.DataFrame]:
        if self._frame is None and self._csv is not None:
            self._frame = _trajectory(self._csv)
            self._csv = None
        return self._frame

    def __repr__(self) -> str:
        return f"Flight(summary={{... {len(self.summary)} keys}}, folder={self.folder!r})"


@dataclasses.dataclass
class Study:
    """A study folder: results.csv and, where the design has them, summary.csv, sensitivity.csv
    (DataFrames) and most-likely-draws.json; study.json as a dict; `run` the counts of the run
    that just finished (None from open)."""
    folder: Optional[Path]
    results: pd.DataFrame
    summary: Optional[pd.DataFrame]
    sensitivity: Optional[pd.DataFrame]
    most_likely_draws: Optional[dict]
    study: Optional[dict]
    run: Optional[dict] = None


@dataclasses.dataclass
class Optimization:
    """An optimization folder: history.csv as a DataFrame, best.json, best-vehicle.json and
    optimization.json as dicts; `run` the summary of the run that just finished (None from open)."""
    folder: Optional[Path]
    history: pd.DataFrame
    best: Optional[dict]
    best_vehicle: Optional[dict]
    optimization: Optional[dict]
    run: Optional[dict] = None


def _read_flight(d: Path) -> Flight:
    return Flight(_json(d / "summary.json"), _bytes(d / "trajectory.csv"), d)


def _read_study(d: Path) -> Study:
    return Study(folder=d, results=_csv(d / "results.csv"), summary=_csv(d / "summary.csv"),
                 sensitivity=_csv(d / "sensitivity.csv"), most_likely_draws=_json(d / "most-likely-draws.json"),
                 study=_json(d / "study.json"))


def _read_optimization(d: Path) -> Optimization:
    return Optimization(folder=d, history=_csv(d / "history.csv"), best=_json(d / "best.json"),
                        best_vehicle=_json(d / "best-vehicle.json"), optimization=_json(d / "optimization.json"))


def open(folder: Union[str, os.PathLike]) -> Union[Flight, Study, Optimization]:  # noqa: A001 (spinfin.open)
    """Reads an output folder of ``spinfin fly``, ``study`` or ``optimize`` (or of the functions
    of the same names) into a Flight, Study or Optimization."""
    d = Path(folder)
    if (d / "trajectory.csv").is_file():
        return _read_flight(d)
    if (d / "results.csv").is_file():
        return _read_study(d)
    if (d / "history.csv").is_file():
        return _read_optimization(d)
    if not d.is_dir():
        raise FileNotFoundError(errno.ENOENT, "no such output folder", os.fspath(folder))
    raise ValueError(f"{os.fspath(folder)}: not a spinfin output folder (no trajectory.csv, results.csv "
                     "or history.csv)")


class _Folder:
    """`out`, or a temporary folder removed after reading when out is None."""

    def __init__(self, out: Optional[Union[str, os.PathLike]]):
        self.temporary = out is None
        self.path = Path(tempfile.mkdtemp(prefix="spinfin-")) if out is None else Path(out)

    def __enter__(self) -> "_Folder":
        return self

    def __exit__(self, *exc: Any) -> None:
        if self.temporary:
            shutil.rmtree(self.path, ignore_errors=True)


# ---------------------------------------------------------------- runs

def fly(scenario: Input, out: Optional[Union[str, os.PathLike]] = None, *, cache_dir: Optional[str] = None,
        no_cache: bool = False, force: bool = False, threads: int = 0, quiet: bool = False) -> Flight:
    """One 6-DOF flight of a scenario (a path, a JSON string or a dict), as ``spinfin fly``.

    With ``out`` the same files as ``spinfin fly --out`` are written there (trajectory.csv,
    summary.json); without, into a temporary folder that is removed. Relative "$file" paths of
    a JSON string or dict resolve against the current directory. Progress and the answer in
    words go to stderr unless ``quiet``.
    """
    src = _source(scenario)
    with _Folder(out) as f:
        summary = json.loads(_core.fly(src, os.fspath(f.path), os.fspath(cache_dir) if cache_dir else "",
                                       no_cache, force, _threads(threads), quiet))
        return Flight(summary, _bytes(f.path / "trajectory.csv"), None if f.temporary else f.path)


def study(spec: Input, out: Optional[Union[str, os.PathLike]] = None, *, threads: int = 0, resume: bool = False,
          shard: str = "0/1", quiet: bool = False, cache_cap_mb: float = 512,
          progress: Optional[Callable[[int, int, int], Any]] = None) -> Study:
    """A trade study (a path, a JSON string or a dict), run in process as ``spinfin study``.

    Runs on ``threads`` threads (0: all cores) with the GIL released. ``progress``: a callable
    ``(done, total, failed)`` called as rows are written (an exception in it stops the study as
    Ctrl-C does); None prints the CLI's progress line on stderr (none when ``quiet``). Ctrl-C stops
    the study cleanly: the rows so far stay in ``out``/results.csv and KeyboardInterrupt is
    raised; ``resume=True`` continues it to the bytes of an uninterrupted run. Without ``out`` the
    study runs in a temporary folder that is removed (nothing to resume).
    """
    src = _source(spec)
    if not 0 <= cache_cap_mb <= 1e9:
        raise ValueError(f"--cache-cap-mb: value {cache_cap_mb!r} is outside the allowed range [0, 1e+09]: MiB")
    with _Folder(out) as f:
        run = _core.study(src, os.fspath(f.path), _threads(threads), resume, shard, quiet, float(cache_cap_mb), progress)
        s = _read_study(f.path)
        s.run = run
        if f.temporary:
            s.folder = None
        return s


def optimize(spec: Input, out: Optional[Union[str, os.PathLike]] = None, *, threads: int = 0, resume: bool = False,
             quiet: bool = False, progress: Optional[Callable[[int, int, Optional[float]], Any]] = None) -> Optimization:
    """Fin sizing with NLopt (a path, a JSON string or a dict), as ``spinfin optimize``.

    ``progress``: a callable ``(evaluations, budget, best_feasible_objective_or_None)``; None
    prints the CLI's progress on stderr (none when ``quiet``). ``run["feasible"]`` and
    ``run["certified"]`` say what the CLI's exit code 1 says. The optimizer has no stop hook:
    Ctrl-C is raised when it finishes; ``resume=True`` replays an interrupted run's history.csv.
    """
    src = _source(spec)
    with _Folder(out) as f:
        run = _core.optimize(src, os.fspath(f.path), _threads(threads), resume, quiet, progress)
        o = _read_optimization(f.path)
        o.run = run
        if f.temporary:
            o.folder = None
        return o
