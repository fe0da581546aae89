# Type hints of the package impnav (docs/python.md). Arrays are float64 numpy arrays; n is the
# number of joints, d the coordinates of the tool point (2 for planar2, else 3).
import os
from pathlib import Path
from typing import Any, Dict, Optional, Union

import numpy as np
import numpy.typing as npt

__version__: str

ArrayLike = npt.ArrayLike
Source = Union[str, os.PathLike[str], Dict[str, Any]]

def inspect(robot: str, q: ArrayLike, qd: Optional[ArrayLike] = None,
            tau: Optional[ArrayLike] = None, gravity: Optional[ArrayLike] = None,
            tool: Optional[str] = None, *, payload: float = 0.0, viscous: float = 0.0,
            coulomb: float = 0.0) -> Dict[str, np.ndarray]:
    """One state as `impnav inspect`: x (d), J (d x n), Jdot_qd (d), M (n x n), bias (n), qdd (n);
    chain arms also R (3 x 3), Jr (3 x n)."""

class Arm:
    def __init__(self, robot: str, *, tool: Optional[str] = None,
                 gravity: Optional[ArrayLike] = None, payload: float = 0.0,
                 viscous: float = 0.0, coulomb: float = 0.0) -> None: ...
    @property
    def robot(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def dim(self) -> int: ...
    @property
    def is_chain(self) -> bool: ...
    def inspect(self, q: ArrayLike, qd: Optional[ArrayLike] = None,
                tau: Optional[ArrayLike] = None) -> Dict[str, np.ndarray]: ...
    def position(self, q: ArrayLike) -> np.ndarray: ...
    def jacobian(self, q: ArrayLike) -> np.ndarray: ...
    def mass_matrix(self, q: ArrayLike) -> np.ndarray: ...
    def bias(self, q: ArrayLike, qd: Optional[ArrayLike] = None) -> np.ndarray: ...
    def forward_dynamics(self, q: ArrayLike, qd: Optional[ArrayLike] = None,
                         tau: Optional[ArrayLike] = None) -> np.ndarray: ...

class Controller:
    """The control step of a scenario (its arm, target, obstacles, controller section)."""
    def __init__(self, source: Source) -> None: ...
    def step(self, q: ArrayLike, qd: ArrayLike, t: float, dt: float,
             out: Optional[np.ndarray] = None) -> np.ndarray:
        """Commanded joint torques tau (n) [N m]; written into out when given."""
    def reset(self) -> None: ...
    @property
    def dof(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def dt(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def start_q(self) -> np.ndarray: ...
    @property
    def x(self) -> np.ndarray: ...
    @property
    def target(self) -> np.ndarray: ...
    @property
    def mode(self) -> str: ...

class Plant:
    """The simulated arm of a scenario: clip, integrate, joint stops, one dt per step."""
    def __init__(self, source: Source) -> None: ...
    def step(self, tau: ArrayLike) -> bool: ...
    def reset(self) -> None: ...
    @property
    def dof(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def q(self) -> np.ndarray: ...
    @property
    def qd(self) -> np.ndarray: ...
    @property
    def t(self) -> float: ...

def read_trajectory(path: Union[str, os.PathLike[str]]) -> Dict[str, np.ndarray]: ...

class RunResult:
    name: str
    status: int
    error: str
    summary: Dict[str, Any]
    trajectory: Dict[str, np.ndarray]
    dir: Optional[Path]

def run(scenario: Source, out: Optional[Union[str, os.PathLike[str]]] = None, *,
        plots: bool = False, force: bool = False) -> RunResult: ...

class SweepResult:
    name: str
    runs: int
    invalid: int
    failed: int
    first_invalid_error: str
    wall_s: float
    threads: int
    aggregate: Dict[str, Any]
    dir: Path

def sweep(spec: Source, out: Union[str, os.PathLike[str]], *, threads: Optional[int] = None,
          seed: Optional[int] = None, keep_runs: bool = False) -> SweepResult: ...
