"""The plugin protocols of flexarm (one small typed interface per plugin kind).

A plugin is a class selected by a Hydra config group (``ik``, ``rates``, ``linsolver``,
``reduction``) and built with ``hydra.utils.instantiate`` from its YAML (``_target_`` plus the
constructor's keyword arguments). Constructors only store their parameters; the work happens in
the protocol method. Plugins never import the runner or the result store.

Adding a plugin (checklist):
1. one module ``plugins/<kind>/<name>.py`` with one class implementing the protocol below;
2. ``configs/<kind>/<name>.yaml`` with ``_target_: flexarm.plugins.<kind>.<name>.<Class>`` and defaults;
3. add it to the conformance test of its kind (``tests/test_conformance_<kind>.py``) and to the
   benchmarks;
4. third-party packages instead register an entry point in the group ``flexarm.plugins`` named
   ``<kind>.<name>`` pointing at the class (see :mod:`pipeline.registry`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, runtime_checkable

import numpy as np

from .robot.model import RobotModel


# --------------------------------------------------------------------------- position IK
@dataclass(frozen=True)
class PoseTarget:
    """A Cartesian target of the tool point.

    Attributes:
        position: (3,) m, world axes.
        rotation: (3, 3) world orientation of the tool frame, or ``None`` (position only).
    """

    position: np.ndarray
    rotation: np.ndarray | None = None


@dataclass
class IKResult:
    """Outcome of one position-IK solve.

    Attributes:
        q: (n,) joint values (rad / m); the best iterate when ``success`` is false.
        success: residual below tolerance and all limits/constraints satisfied.
        residual: final task error ‖F‖ (position m; pose: max of position m and orientation rad).
        iterations: iterations used.
        message: why it stopped (``"converged"``, ``"unreachable: …"``, …).
    """

    q: np.ndarray
    success: bool
    residual: float
    iterations: int
    message: str = ""


@runtime_checkable
class PositionIK(Protocol):
    """Position inverse kinematics: one target from one start configuration."""

    def solve(self, robot: RobotModel, target: PoseTarget, q_start: np.ndarray,
              q_previous: np.ndarray | None = None) -> IKResult:
        """Solve FK(q) = target starting from ``q_start`` (n,); the minimum-movement term (if
        the method has one) refers to ``q_previous`` (default: ``q_start``)."""
        ...


# --------------------------------------------------------------------------- rate solvers
@dataclass(frozen=True)
class RateProblem:
    """One velocity or acceleration problem: find x (n,) with J x ≈ b under constraints.

    Attributes:
        J: (m, n) task Jacobian (m = 3 or 6).
        b: (m,) right-hand side (Ẋ, or Ẍ − J̇q̇).
        lower, upper: (n,) bounds on x (may be ±inf).
        A_ub, b_ub: general rows A_ub x ≤ b_ub, shapes (k, n), (k,) (k may be 0).
        x_ref: (n,) preferred x for redundant/singular cases (regularisation target), or None.
        nonlinear: optional callables g(x) -> (p,), dg(x) -> (p, n) with g(x) ≤ 0 (SLA only).
    """

    J: np.ndarray
    b: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    A_ub: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    b_ub: np.ndarray = field(default_factory=lambda: np.zeros(0))
    x_ref: np.ndarray | None = None
    nonlinear: tuple = ()


@dataclass
class RateResult:
    """Outcome of one rate solve: x (n,), the residual ‖J x − b‖ it could not remove, success,
    iterations and a message."""

    x: np.ndarray
    success: bool
    residual: float
    iterations: int = 0
    message: str = ""


@runtime_checkable
class RateSolver(Protocol):
    """Velocity/acceleration solver of J x = b under linear (and optionally nonlinear) constraints."""

    def solve(self, problem: RateProblem) -> RateResult:
        ...


# --------------------------------------------------------------------------- linear solvers
@runtime_checkable
class Factorization(Protocol):
    """A factorised matrix that solves many right-hand sides."""

    def solve(self, b: np.ndarray) -> np.ndarray:
        """x with A x = b (least squares for over-determined QR); b (n,) or (n, k)."""
        ...

    # Optional: ``refactorize(A) -> Factorization`` factorises a new matrix of the same size
    # and pattern, reusing the symbolic work (profile, scatter maps); Newmark calls it when
    # M(q), K(q) change every step (all built-in linear solvers provide it).


@runtime_checkable
class LinearSolver(Protocol):
    """Factorise a (symmetric, for LDLᵀ/Cholesky) matrix once; solve many right-hand sides."""

    def factorize(self, A: np.ndarray) -> Factorization:
        """Factorise ``A`` (dense ndarray or scipy.sparse matrix). Raises
        :class:`~pipeline.errors.SolverError` for a matrix it cannot handle, naming the
        solver to use instead."""
        ...


# --------------------------------------------------------------------------- model reduction
@dataclass
class ReducedModel:
    """A reduced model: x_full = T · x_reduced.

    Attributes:
        T: (N, k) transformation; K, M: (k, k) reduced matrices; masters: indices of the kept
        physical DOF (may be fewer than k for component mode synthesis).
    """

    T: np.ndarray
    K: np.ndarray
    M: np.ndarray
    masters: np.ndarray


@runtime_checkable
class Reduction(Protocol):
    """Reduce K, M (N×N, free DOF) to the plugin's ``n_retained`` coordinates."""

    def reduce(self, K: np.ndarray, M: np.ndarray,
               interface: np.ndarray | None = None) -> ReducedModel:
        """Reduce; ``interface`` (optional DOF indices) are the physical DOF a component-mode
        method must keep (e.g. the DOF of the nodes where links meet or loads act)."""
        ...
