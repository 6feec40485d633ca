# Type stubs of the package spinfin (tools/python/spinfin/__init__.py holds the docstrings).
import dataclasses
import os
from pathlib import Path
from typing import Any, Callable, Mapping, Optional, Union

import pandas as pd

Input = Union[str, os.PathLike[str], Mapping[str, Any]]
PathLike = Union[str, os.PathLike[str]]

def shock(*, mach: float, deflection: float, gamma: Optional[float] = ...) -> dict[str, Any]:
    """Weak attached oblique shock on a wedge (``spinfin shock``); deflection in degrees."""
def expansion(*, mach: float, turn: float, gamma: Optional[float] = ...) -> dict[str, Any]:
    """Prandtl-Meyer expansion through a turn (``spinfin expansion``); turn in degrees."""
def cone(*, mach: float, half_angle: float, gamma: Optional[float] = ...) -> dict[str, Any]:
    """Taylor-Maccoll flow over a sharp cone at zero incidence (``spinfin cone``); degrees."""
def atmosphere(*, altitude_m: float) -> dict[str, Any]:
    """U.S. Standard Atmosphere 1976 at a geometric altitude, 0-86 km (``spinfin atmosphere``)."""
def crossflow(*, mach: float, half_angle: float, bluntness: float, alpha: float, gamma: Optional[float] = ...,
              entropy: Optional[str] = ..., step: Optional[float] = ..., decay_start_deg: Optional[float] = ...,
              station_x_over_rn: Optional[float] = ..., reynolds_per_m: Optional[float] = ...,
              base_radius_m: Optional[float] = ...) -> dict[str, Any]:
    """Surface flow and cross-flow round a sphere-cone (``spinfin crossflow``); per-roll fields as numpy arrays."""
def body(*, mach: float, half_angle: float, bluntness: float, alpha: float, gamma: Optional[float] = ...,
         moment_ref_x_over_d: Optional[float] = ...) -> dict[str, Any]:
    """Coefficients of the finless sphere-cone (``spinfin body``); angles in degrees."""
def fins(*, vehicle: PathLike, mach: float, alpha: float, cant: Optional[float] = ..., roll: Optional[float] = ...,
         windward: Optional[str] = ..., entropy: Optional[str] = ...,
         reynolds_per_m: Optional[float] = ...) -> dict[str, Any]:
    """Fin-set coefficients of a vehicle file at one condition (``spinfin fins``); angles in degrees."""

class Flight:
    """One flight: summary.json as a dict, trajectory.csv as a DataFrame (parsed on first use)."""
    summary: dict[str, Any]
    folder: Optional[Path]
    def __init__(self, summary: dict[str, Any], trajectory_csv: Optional[bytes], folder: Optional[Path] = ...) -> None: ...
    @property
    def trajectory(self) -> Optional[pd.DataFrame]:
        """trajectory.csv as a DataFrame, each number the double its text stands for."""

@dataclasses.dataclass
class Study:
    """A study folder's results.csv, summary.csv, sensitivity.csv, most-likely-draws.json, study.json."""
    folder: Optional[Path]
    results: pd.DataFrame
    summary: Optional[pd.DataFrame]
    sensitivity: Optional[pd.DataFrame]
    most_likely_draws: Optional[dict[str, Any]]
    study: Optional[dict[str, Any]]
    run: Optional[dict[str, Any]] = ...

@dataclasses.dataclass
class Optimization:
    """An optimization folder's history.csv, best.json, best-vehicle.json, optimization.json."""
    folder: Optional[Path]
    history: pd.DataFrame
    best: Optional[dict[str, Any]]
    best_vehicle: Optional[dict[str, Any]]
    optimization: Optional[dict[str, Any]]
    run: Optional[dict[str, Any]] = ...

def open(folder: PathLike) -> Union[Flight, Study, Optimization]:
    """Reads an output folder of fly, study or optimize."""
def fly(scenario: Input, out: Optional[PathLike] = ..., *, cache_dir: Optional[str] = ..., no_cache: bool = ...,
        force: bool = ..., threads: int = ..., quiet: bool = ...) -> Flight:
    """One 6-DOF flight of a scenario (path, JSON string or dict), as ``spinfin fly``."""
def study(spec: Input, out: Optional[PathLike] = ..., *, threads: int = ..., resume: bool = ..., shard: str = ...,
          quiet: bool = ..., cache_cap_mb: float = ...,
          progress: Optional[Callable[[int, int, int], Any]] = ...) -> Study:
    """A trade study in process, as ``spinfin study``; Ctrl-C keeps the rows so far (resume=True continues)."""
def optimize(spec: Input, out: Optional[PathLike] = ..., *, threads: int = ..., resume: bool = ..., quiet: bool = ...,
             progress: Optional[Callable[[int, int, Optional[float]], Any]] = ...) -> Optimization:
    """Fin sizing with NLopt, as ``spinfin optimize``."""
