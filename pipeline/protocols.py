"""The plugin protocols of flexarm (one small typed interface per plugin kind).

A plugin is a class selected by a Hydra config group (``ik``, ``rates``, ``linsolver``,
``reduction``) and built by the registry (:func:`pipeline.registry.instantiate_plugin`) from its
YAML (``_target_`` plus the constructor's keyword arguments; ``hydra.utils.instantiate`` builds
the same object). Constructors only store their parameters; the work happens in
the protocol method. Plugins never import the runner or the result store.

Each kind has a required method (its Protocol) and *optional abilities* declared, with their
defaults, on the kind's ``*Defaults`` class below (validation of the constructor arguments,
batch tracking, nonlinear constraints, reuse of a factorisation's symbolic work). Built-in
plugins derive from them; a third-party class that only implements the required method gets
the defaults mixed in by the registry, so no caller ever probes a plugin with ``getattr``.

Adding a plugin (checklist): one module ``plugins/<kind>/<name>.py`` with one class, and
``configs/<kind>/<name>.yaml`` with ``_target_: flexarm.plugins.<kind>.<name>.<Class>`` and its
keyword arguments. The conformance suite of the kind (``tests/test_conformance_*.py``,
``tests/test_linsolver_conformance.py``, ``tests/test_reduction_conformance.py``) and its
benchmark pick the new config up by themselves. Third-party packages instead register an entry point in the group
``flexarm.plugins`` named ``<kind>.<name>`` (see :mod:`pipeline.registry`). A config's
``_target_`` may only name a registered class of its kind.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any, ClassVar, Protocol, runtime_checkable

import numpy as np

from .robot.model import RobotModel


class PluginDefaults:
    """Abilities every plugin kind shares."""

    def validate(self) -> None:
        """Check the constructor arguments; raise :class:`~pipeline.errors.ConfigError` naming
        the key (called by the plan, before any stage runs). Default: nothing to check."""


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


class PositionIKDefaults(PluginDefaults):
    """Optional abilities of a position-IK plugin (defaults: none of them)."""

    #: the plugin honours extra constraints (``ik.constraints``) given to ``use_constraints``
    takes_constraints: ClassVar[bool] = False

    def use_constraints(self, constraints: Any) -> None:
        """Adopt the parsed extra constraints (only called when ``takes_constraints``)."""
        raise NotImplementedError

    def robot_data(self, robot: RobotModel, data: Any = None) -> Any:
        """Per-robot state the plugin reuses over the solves of a task (built once per track
        and handed back as ``data`` to :meth:`solve_from` and :meth:`solve_sequence`);
        ``data`` when given. Default: none."""
        return data

    def solve_from(self, robot: RobotModel, target: PoseTarget, q_start: np.ndarray,
                   q_previous: np.ndarray | None = None, data: Any = None,
                   tracking: bool = False) -> IKResult:
        """One solve for a caller that owns the starts (tracking, its multi-start search): the
        local method from ``q_start`` first, so its results are the local method's whenever
        it succeeds; ``tracking``: ``q_start`` is the previous sample's solution; ``data``:
        :meth:`robot_data`. Default: :meth:`PositionIK.solve`."""
        return self.solve(robot, target, q_start, q_previous)  # type: ignore[attr-defined]

    def restart_starts(self, robot: RobotModel, first: int, count: int) -> np.ndarray:
        """Points ``first`` … ``first + count − 1`` (≥ 1) of the one restart sequence inside
        ``robot``'s limits, (count, n) rad / m: the starts of tracking's multi-start search.
        Default: the unscrambled sequence (:func:`pipeline.ik.solve_loop.restart_points`)."""
        from .ik.solve_loop import restart_points  # the IK package imports this module

        return restart_points(robot.lower, robot.upper, 0, first, count)

    def solve_sequence(self, robot: RobotModel, samples: Any, start: int,
                       q_seed: np.ndarray, data: Any = None) -> list[IKResult] | None:
        """Batch tracking: solve ``samples[start:]`` in one call, each sample from the previous
        solution (``q_seed`` for the first; ``data``: :meth:`robot_data`); ``None`` = not
        supported, the caller loops over :meth:`solve_from`."""
        return None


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
    iterations and a message; primal_residual, dual_residual and gap are the measured KKT
    certificate of the solver's own QP/LP (relative, :mod:`pipeline.optim.certificate`; NaN when
    the method has none)."""

    x: np.ndarray
    success: bool
    residual: float
    iterations: int = 0
    message: str = ""
    primal_residual: float = float("nan")
    dual_residual: float = float("nan")
    gap: float = float("nan")


class RateSolverDefaults(PluginDefaults):
    """Optional abilities of a rate solver (default: linear constraints only)."""

    #: the solver honours ``RateProblem.nonlinear`` (e.g. ``rates.speed_limit``)
    handles_nonlinear: ClassVar[bool] = False
    #: the norm of J x − b it minimises: ``"l2"`` (least squares, then minimum ‖x‖₂ among exact
    #: solutions) or ``"l1"`` (least absolute residual, then minimum ‖x‖₁)
    residual_norm: ClassVar[str] = "l2"
    #: it solves the constrained problem to a KKT point (False: it says success=False where
    #: bounds or rows bind, e.g. a method that ignores them or a derivative-free search)
    reaches_kkt_point: ClassVar[bool] = True
    #: its objective picks one exact solution of a redundant J x = b (the minimum norm one)
    selects_among_exact: ClassVar[bool] = True
    #: relative accuracy of its x on a well-conditioned problem (conformance tolerance)
    accuracy: ClassVar[float] = 1e-8
    #: the problem options of the ``rates`` node (see :class:`~pipeline.rates.plugin_base.RatePlugin`);
    #: empty = every default
    problem_options: Mapping[str, Any] = MappingProxyType({})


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



class LinearSolverDefaults(PluginDefaults):
    """Optional abilities of a linear solver."""

    #: whether ``factorize`` keeps scipy.sparse input sparse (memory O(profile), not O(n²)): the
    #: benchmarks give only such solvers the models above a few thousand DOF
    sparse_input: bool = False

    def refactorize(self, factorization: Factorization, A: Any) -> Factorization:
        """Factorise a new matrix of the same size and pattern as ``factorization``'s, reusing
        its symbolic work where the solver can (profile, scatter maps); Newmark calls it when
        M(q), K(q) change every step. Default: a fresh :meth:`factorize`."""
        return self.factorize(A)  # type: ignore[attr-defined]


def refactorize(solver: LinearSolver, factorization: Factorization, A: Any) -> Factorization:
    """``solver.refactorize`` for plugins that declare it (:class:`LinearSolverDefaults`), a
    fresh ``factorize`` for any other object implementing :class:`LinearSolver`."""
    if isinstance(solver, LinearSolverDefaults):
        return solver.refactorize(factorization, A)
    return solver.factorize(A)


class ReusingLinearSolver(LinearSolverDefaults):
    """For solvers whose factorisations have ``refactorize(A)`` (every built-in one)."""

    def refactorize(self, factorization: Any, A: Any) -> Factorization:
        return factorization.refactorize(A)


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


class ReductionDefaults(PluginDefaults):
    """Optional abilities of a model reduction (validation only)."""


@runtime_checkable
class Reduction(Protocol):
    """Reduce K, M (N×N, free DOF) to the plugin's ``n_retained`` coordinates."""

    def reduce(self, K: np.ndarray, M: np.ndarray,
               interface: np.ndarray | None = None) -> ReducedModel:
        """Reduce; ``interface`` (optional DOF indices) are the physical DOF a component-mode
        method must keep (e.g. the DOF of the nodes where links meet or loads act)."""
        ...


#: plugin kind → (required protocol, class of optional abilities with their defaults)
PLUGIN_KINDS: dict[str, tuple[type, type]] = {
    "ik": (PositionIK, PositionIKDefaults),
    "rates": (RateSolver, RateSolverDefaults),
    "linsolver": (LinearSolver, LinearSolverDefaults),
    "reduction": (Reduction, ReductionDefaults),
}
