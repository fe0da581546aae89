"""impnav: robot-arm control with reactive collision avoidance by artificial impedance.

The C++ library impnav from Python (docs/python.md):

- ``inspect(robot, q, qd, tau, gravity, tool)``: one state of an arm, as ``impnav inspect``;
- ``Arm``: an arm's kinematics and dynamics;
- ``Controller`` / ``Plant``: the control step and the simulated arm of a scenario, one step per
  call, for closed loops written in Python;
- ``run(scenario, out)``: one scenario, as ``impnav run``; ``sweep(spec, out)``: as ``impnav sweep``.

Bad input raises ``ValueError`` with the message the command line prints.
"""

from __future__ import annotations

import json
import os
import tempfile
from pathlib import Path
from typing import Any, Dict, Optional, Union

import numpy as np

from ._core import Arm, Controller, Plant, __version__, inspect
from ._core import read_trajectory_columns as _read_columns
from ._core import run_into as _run_into
from ._core import sweep_into as _sweep_into

__all__ = ["Arm", "Controller", "Plant", "RunResult", "SweepResult", "inspect", "run", "sweep",
           "read_trajectory", "__version__"]

Source = Union[str, "os.PathLike[str]", Dict[str, Any]]

def read_trajectory(path: Union[str, "os.PathLike[str]"]) -> Dict[str, np.ndarray]:
    """A run's trajectory.csv as numpy arrays by column name.

    Number columns are float64 (an empty cell, e.g. ``clearance`` without obstacles, is NaN);
    ``mode`` and ``flags`` are arrays of str.
    """
    columns: Dict[str, np.ndarray] = {}
    for name, values in _read_columns(os.fspath(path)).items():
        columns[name] = np.array(values, dtype=str) if isinstance(values, list) else values
    return columns


class RunResult:
    """What ``run()`` returns: the run's summary.json and trajectory.csv, read back.

    Attributes: ``name``; ``status`` (0 ran to its end, 3 blew up: then ``error`` says why);
    ``summary`` (dict, summary.json); ``trajectory`` (dict of numpy arrays by column name,
    trajectory.csv); ``dir`` (the run folder, None when ``run()`` wrote to a temporary one).
    """

    def __init__(self, name: str, status: int, error: str, summary: Dict[str, Any],
                 trajectory: Dict[str, np.ndarray], dir: Optional[Path]) -> None:
        self.name = name
        self.status = status
        self.error = error
        self.summary = summary
        self.trajectory = trajectory
        self.dir = dir

    def __repr__(self) -> str:
        rows = len(next(iter(self.trajectory.values()))) if self.trajectory else 0
        return (f"RunResult(name={self.name!r}, status={self.status}, "
                f"reached={self.summary.get('reached')}, rows={rows}, dir={self.dir!r})")


def run(scenario: Source, out: Optional[Union[str, "os.PathLike[str]"]] = None, *,
        plots: bool = False, force: bool = False) -> RunResult:
    """Run one scenario as ``impnav run`` does and read its outputs back.

    scenario: a scenario file's path, its YAML text (a str holding a newline) or a dict of its
    keys (docs/scenario-format.md). out: the output folder; the run is written to out/<name>/
    (trajectory.csv, summary.json, and the pictures when plots); None writes it to a temporary
    folder that is removed afterwards. force: replace out/<name> even when it is not an earlier
    impnav run. Bad input raises ValueError (nothing is written); a run that blows up returns
    status 3 with the reason in ``error``.
    """
    def collect(root: str, keep: bool) -> RunResult:
        r = _run_into(scenario, root, plots, force)
        d = Path(r["dir"])
        with open(d / "summary.json") as f:
            summary = json.load(f)
        trajectory = read_trajectory(d / "trajectory.csv")
        return RunResult(r["name"], r["status"], r["error"], summary, trajectory,
                         d if keep else None)

    if out is not None:
        return collect(os.fspath(out), True)
    with tempfile.TemporaryDirectory(prefix="impnav-run-") as tmp:
        return collect(tmp, False)


class SweepResult:
    """What ``sweep()`` returns: ``name``, ``runs``, ``invalid`` (status 2), ``failed`` (status 3),
    ``first_invalid_error``, ``wall_s``, ``threads``, ``aggregate`` (dict, aggregate.json) and
    ``dir`` (the output folder, holding runs.csv)."""

    def __init__(self, info: Dict[str, Any], aggregate: Dict[str, Any], dir: Path) -> None:
        self.name: str = info["name"]
        self.runs: int = info["runs"]
        self.invalid: int = info["invalid"]
        self.failed: int = info["failed"]
        self.first_invalid_error: str = info["first_invalid_error"]
        self.wall_s: float = info["wall_s"]
        self.threads: int = info["threads"]
        self.aggregate = aggregate
        self.dir = dir

    def __repr__(self) -> str:
        return (f"SweepResult(name={self.name!r}, runs={self.runs}, invalid={self.invalid}, "
                f"failed={self.failed}, dir={self.dir!r})")


def sweep(spec: Union[str, "os.PathLike[str]", Dict[str, Any]],
          out: Union[str, "os.PathLike[str]"], *, threads: Optional[int] = None,
          seed: Optional[int] = None, keep_runs: bool = False) -> SweepResult:
    """Run a sweep SPEC (a path, YAML text or a dict; docs/sweeps.md) into out/ as ``impnav sweep``
    does: out/runs.csv, out/aggregate.json (and scenes.json, and runs/ with keep_runs)."""
    info = _sweep_into(spec, os.fspath(out), threads, seed, keep_runs)
    d = Path(os.fspath(out))
    with open(d / "aggregate.json") as f:
        aggregate = json.load(f)
    return SweepResult(info, aggregate, d)
