"""Constrained dynamic problems (docs/method.md §7): Newmark steps A₁u = b with added linear constraints.

At every Newmark step the system A₁ u = b (A₁ = M/(βΔt²) + γC/(βΔt) + K, b the effective load)
gets extra rows — bounds on the tip deflection (global X, Y, Z), bounds on chosen DOF, general
rows a·u ≤ β or a·u = β — and is solved as

- ``"l1"``: min ‖A₁u − b‖₁ subject to the rows, an LP over split residuals r± ≥ 0 solved by
  :func:`pipeline.optim.linprog` (``lp_method`` simplex, karmarkar or highs);
- ``"bounded_ls"``: min ‖Lᵀu − L⁻¹b‖₂ subject to DOF bounds (A₁ = LLᵀ, a bounded-variable least-
  squares problem, SciPy's BVLS): the residual is measured in A₁'s energy norm, so it appears
  only where a bound is active — the reaction of a contact. General rows need ``"l1"``.

When the unconstrained solution A₁⁻¹b (the linear solver's) already satisfies every row it is
the answer of both (zero residual) and is returned as it is, so inactive constraints reproduce
the unconstrained Newmark response. :func:`constrained_step` is the pure per-step function;
:class:`ConstrainedLinearSolver` puts it in place of the linear solver's solve inside
:func:`~pipeline.fe.newmark.newmark`, and :func:`constrained_transient` runs
:func:`~pipeline.fe.stages.transient_stage` with it (the unconstrained step matrices, loads and
Newmark updates are the transient stage's own).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
from scipy.optimize import lsq_linear

from ..errors import ConfigError, SolverError
from ..optim import linprog
from ..protocols import Factorization, LinearSolver, refactorize

METHODS = ("l1", "bounded_ls")
TARGETS = ("tip", "dof", "row")
AXES = {"x": 0, "y": 1, "z": 2}


@dataclass
class StepConstraints:
    """Rows on the step unknown u (n,): G u ≤ h and E u = f; ``labels`` name the G rows, and
    ``bounds`` (lower (n,), upper (n,)) is the same set when it is only DOF bounds."""

    G: np.ndarray
    h: np.ndarray
    E: np.ndarray
    f: np.ndarray
    labels: list[str]
    bounds: tuple[np.ndarray, np.ndarray] | None


def _bound_rows(n: int, index: int, lower, upper, label: str):
    rows, rhs, labels = [], [], []
    for sign, value, side in ((-1.0, lower, "lower"), (1.0, upper, "upper")):
        if value is not None:
            row = np.zeros(n)
            row[index] = sign
            rows.append(row)
            rhs.append(sign * float(value))
            labels.append(f"{label} {side}")
    return rows, rhs, labels


def build_constraints(entries: Sequence[Mapping[str, Any]], n_dof: int,
                      tip_dofs: Sequence[int]) -> StepConstraints:
    """The rows of config entries (SI units: m for translations, rad for rotations).

    Entries: ``{target: tip, axis: x|y|z, lower: m|null, upper: m|null}``,
    ``{target: dof, index: i, lower, upper}`` (free-DOF index),
    ``{target: row, a: [n numbers], b: number, kind: le|eq}`` (a·u ≤ b or a·u = b).

    Raises:
        ConfigError: unknown target or axis, an index out of range, a row of the wrong length,
            a bound with lower > upper, or an entry without any bound.
    """
    G, h, E, f, labels = [], [], [], [], []
    lo, hi = np.full(n_dof, -np.inf), np.full(n_dof, np.inf)
    only_bounds = True
    for k, e in enumerate(entries):
        target = e.get("target")
        where = f"constrained.constraints[{k}]"
        if target not in TARGETS:
            raise ConfigError(f"{where}.target: unknown {target!r}; use one of {list(TARGETS)}.")
        if target == "row":
            a = np.asarray(e.get("a", ()), float).ravel()
            if a.size != n_dof or "b" not in e:
                raise ConfigError(f"{where}: a row needs 'a' with {n_dof} numbers (one per free "
                                  f"DOF) and 'b', got {a.size} numbers.")
            kind = e.get("kind", "le")
            if kind not in ("le", "eq"):
                raise ConfigError(f"{where}.kind: use 'le' or 'eq', got {kind!r}.")
            (G if kind == "le" else E).append(a)
            (h if kind == "le" else f).append(float(e["b"]))
            if kind == "le":
                labels.append(f"row {k}")
            only_bounds = False
            continue
        if target == "tip":
            axis = str(e.get("axis", "")).lower()
            if axis not in AXES:
                raise ConfigError(f"{where}.axis: use one of {list(AXES)}, got {e.get('axis')!r}.")
            index, label = int(tip_dofs[AXES[axis]]), f"tip {axis}"
            if index < 0:
                raise ConfigError(f"{where}: the tip's {axis} DOF is fixed in this model.")
        else:
            index, label = int(e.get("index", -1)), f"dof {e.get('index')}"
            if not 0 <= index < n_dof:
                raise ConfigError(f"{where}.index: must be a free DOF in [0, {n_dof}), got "
                                  f"{e.get('index')!r}.")
        lower, upper = e.get("lower"), e.get("upper")
        if lower is None and upper is None:
            raise ConfigError(f"{where}: give 'lower' and/or 'upper' (m or rad).")
        if lower is not None and upper is not None and float(lower) > float(upper):
            raise ConfigError(f"{where}: lower {lower} > upper {upper}.")
        rows, rhs, labs = _bound_rows(n_dof, index, lower, upper, label)
        G += rows
        h += rhs
        labels += labs
        lo[index] = max(lo[index], -np.inf if lower is None else float(lower))
        hi[index] = min(hi[index], np.inf if upper is None else float(upper))
    as_rows = lambda R: np.array(R).reshape(-1, n_dof)  # noqa: E731
    return StepConstraints(as_rows(G), np.array(h), as_rows(E), np.array(f), labels,
                           (lo, hi) if only_bounds else None)


@dataclass
class StepSolution:
    """One constrained step: u (n,), residual A₁u − b (n,) (N; N·m for rotation rows),
    active (k,) which inequality rows hold with equality, status (``"free"`` when A₁⁻¹b was
    admissible, else the LP/BVLS status name)."""

    u: np.ndarray
    residual: np.ndarray
    active: np.ndarray
    status: str


def _active(cons: StepConstraints, u: np.ndarray, tol: float) -> np.ndarray:
    scale = 1.0 + np.abs(cons.h)
    return cons.G @ u >= cons.h - tol * scale


def constrained_step(A1, b: np.ndarray, cons: StepConstraints, method: str = "l1",
                     u_free: np.ndarray | None = None, lp_method: str = "highs",
                     tol: float = 1e-9) -> StepSolution:
    """Solve one step A₁u = b under ``cons`` (see the module docstring).

    Args:
        A1: (n, n) dense or sparse step matrix; b: (n,) effective load.
        u_free: A₁⁻¹b if known (the linear solver's); computed densely otherwise.
        lp_method: ``linprog`` method of ``"l1"``. tol: feasibility tolerance (relative).

    Raises:
        ConfigError: unknown method, or ``bounded_ls`` with general rows.
        SolverError: the constraints are infeasible, or the LP fails.
    """
    if method not in METHODS:
        raise ConfigError(f"constrained.method: unknown {method!r}; use one of {list(METHODS)}.")
    if method == "bounded_ls" and cons.bounds is None:
        raise ConfigError("constrained.method=bounded_ls takes DOF and tip bounds only; use "
                          "method=l1 for general rows.")
    A = A1.toarray() if sp.issparse(A1) else np.asarray(A1, float)
    b = np.asarray(b, float)
    n = b.size
    if u_free is None:
        u_free = np.linalg.solve(A, b)
    ok_rows = not cons.G.shape[0] or np.all(cons.G @ u_free <= cons.h + tol * (1 + np.abs(cons.h)))
    ok_eq = not cons.E.shape[0] or np.allclose(cons.E @ u_free, cons.f, rtol=tol, atol=tol)
    if ok_rows and ok_eq:
        return StepSolution(u_free, A @ u_free - b, _active(cons, u_free, tol), "free")
    if method == "l1":
        # variables [u (free), r⁺, r⁻]: A u − r⁺ + r⁻ = b, E u = f, G u ≤ h
        I = sp.identity(n, format="csr")
        k_eq = cons.E.shape[0]
        A_eq = sp.vstack([sp.hstack([sp.csr_matrix(A), -I, I]),
                          sp.hstack([sp.csr_matrix(cons.E), sp.csr_matrix((k_eq, 2 * n))])])
        A_ub = sp.hstack([sp.csr_matrix(cons.G), sp.csr_matrix((cons.G.shape[0], 2 * n))])
        c = np.concatenate([np.zeros(n), np.ones(2 * n)])
        bounds = [(None, None)] * n + [(0, None)] * (2 * n)
        r = linprog(c, A_ub if cons.G.shape[0] else None, cons.h if cons.G.shape[0] else None,
                    A_eq, np.concatenate([b, cons.f]), bounds, method=lp_method)
        if not r.success:
            raise SolverError(f"constrained step ({lp_method}): {r.status_name}"
                              + ("; the constraint set admits no displacement"
                                 if r.status_name == "infeasible" else ""))
        u = r.x[:n]
        status = r.status_name
    else:
        lo, hi = cons.bounds
        L = sla.cholesky(A, lower=True)
        res = lsq_linear(L.T, sla.solve_triangular(L, b, lower=True), bounds=(lo, hi),
                         method="bvls", tol=1e-14)
        if not res.success:
            raise SolverError(f"constrained step (bounded_ls): {res.message}")
        u = np.clip(res.x, lo, hi)
        status = "optimal"
    return StepSolution(u, A @ u - b, _active(cons, u, tol), status)


class _ConstrainedFactorization:
    """A factorisation whose solve applies the constraints and records the step."""

    def __init__(self, owner: ConstrainedLinearSolver, A, fact: Factorization) -> None:
        self.owner, self.A, self.fact = owner, A, fact

    def solve(self, b: np.ndarray) -> np.ndarray:
        o = self.owner
        step = constrained_step(self.A, b, o.constraints, o.method, self.fact.solve(b),
                                o.lp_method, o.tol)
        o.steps.append(step)
        return step.u

    def refactorize(self, A) -> _ConstrainedFactorization:
        fact = refactorize(self.owner.base, self.fact, A)
        return _ConstrainedFactorization(self.owner, A, fact)


@dataclass
class ConstrainedLinearSolver:
    """A :class:`~pipeline.protocols.LinearSolver` for Newmark whose step solves are constrained.

    The first ``n_plain`` factorisations are the transient's own set-up solves (the initial
    acceleration from M, and K for a static start) and stay plain; every later one is a step
    matrix A₁. ``steps`` collects one :class:`StepSolution` per Newmark step.
    """

    base: LinearSolver
    constraints: StepConstraints
    method: str = "l1"
    lp_method: str = "highs"
    tol: float = 1e-9
    n_plain: int = 1
    steps: list[StepSolution] = field(default_factory=list)
    _calls: int = 0

    def factorize(self, A) -> Factorization:
        fact = self.base.factorize(A)
        self._calls += 1
        if self._calls <= self.n_plain:
            return fact
        return _ConstrainedFactorization(self, A, fact)


@dataclass
class ConstrainedResult:
    """The constrained transient next to the unconstrained one.

    Attributes:
        t: (N,) s. tip_displacement: (N, 3) constrained elastic tip displacement, global X, Y, Z
            (m); free_tip_displacement: (N, 3) the unconstrained response (m).
        residual_norm: (N,) ‖A₁u − b‖₁ of each step (N, mixed with N·m for rotation rows; 0 at
            t₀ and wherever the constraints are inactive).
        reaction_tip: (N, 3) the residual at the tip's X, Y, Z equations (N): the force the
            constraint applies there.
        active: (N, k) bool, which inequality rows hold with equality; labels: their k names.
        status: N step statuses (``"free"``, ``"optimal"``; ``"initial"`` at t₀).
        transient: the constrained run's TransientResult (energy terms, counts).
    """

    t: np.ndarray
    tip_displacement: np.ndarray
    free_tip_displacement: np.ndarray
    residual_norm: np.ndarray
    reaction_tip: np.ndarray
    active: np.ndarray
    labels: list[str]
    status: list[str]
    transient: Any


def constrained_transient(robot: Any, structure: Any, t: np.ndarray, q, qd, qdd,
                          linsolver: LinearSolver, constraints: Sequence[Mapping[str, Any]],
                          method: str = "l1", lp_method: str = "highs", tol: float = 1e-9,
                          **transient_options) -> ConstrainedResult:
    """The transient stage with constrained steps, and the unconstrained one beside it.

    Args: as :func:`~pipeline.fe.stages.transient_stage` (``transient_options`` are its keyword
    arguments: beta, gamma, damping, update_matrices, gravity, inertia, load_fit_degree,
    n_fit_samples, initial), plus the constraint entries of :func:`build_constraints`, the
    method (``l1`` | ``bounded_ls``) and the LP method of ``l1``.
    """
    from .assembly import fe_model
    from .stages import transient_stage

    if method not in METHODS:
        raise ConfigError(f"constrained.method: unknown {method!r}; use one of {list(METHODS)}.")
    model = fe_model(structure)
    cons = build_constraints(constraints, model.n_dof, model.tip_dofs)
    free = transient_stage(robot, structure, t, q, qd, qdd, linsolver, **transient_options)
    wrapper = ConstrainedLinearSolver(linsolver, cons, method, lp_method, tol,
                                      n_plain=2 if transient_options.get("initial") == "static"
                                      else 1)
    res = transient_stage(robot, structure, t, q, qd, qdd, wrapper, **transient_options)
    N = len(t)
    steps = wrapper.steps
    if len(steps) != N - 1:
        raise SolverError(f"constrained transient: expected {N - 1} constrained steps, got "
                          f"{len(steps)}.")
    tips = np.asarray(model.tip_dofs)
    reaction = np.zeros((N, 3))
    for k, s in enumerate(steps, start=1):
        reaction[k, tips >= 0] = s.residual[tips[tips >= 0]]
    active = np.zeros((N, cons.G.shape[0]), bool)
    active[1:] = [s.active for s in steps] if steps else active[1:]
    return ConstrainedResult(
        t=np.asarray(t, float), tip_displacement=res.tip_displacement,
        free_tip_displacement=free.tip_displacement,
        residual_norm=np.concatenate([[0.0], [np.abs(s.residual).sum() for s in steps]]),
        reaction_tip=reaction, active=active, labels=cons.labels,
        status=["initial"] + [s.status for s in steps], transient=res)
