"""Stage-level functions the runner calls: FE matrices, modal map, transient response.

Each function takes plain data and returns a plain dataclass; the runner writes the results:

- :func:`fe_reference` → :class:`~pipeline.fe.assembly.FEMatrices` for ``/fe/K``, ``/fe/M``
  (CSR), ``/fe/nodes``, ``/fe/elements``;
- :func:`modal_stage` → :class:`ModalResult` for ``/modal/frequencies_hz``, ``/modal/tip``,
  ``/modal/compliance``, ``/modal/modes``, ``/modal/frf`` (see :class:`ModalResult`);
- :func:`transient_stage` → :class:`TransientResult` for ``/transient/t``,
  ``/transient/tip_displacement``.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..errors import ConfigError
from ..interrupts import check_interrupt
from ..protocols import LinearSolver
from .assembly import FEMatrices, fe_model
from .loads import nodal_loads
from .modal import DENSE_LIMIT, natural_frequencies
from .newmark import StepLaw, newmark, rayleigh_coefficients
from .response import FRFOptions, receptance, static_compliance, tool_modes
from .structure import Structure


@dataclass
class ModalResult:
    """Frequencies and tool-point response over configurations (world axes, SI).

    Attributes:
        frequencies_hz: (n_configs, n_modes) Hz, ascending (NaN where the model has fewer DOF).
        tip: (n_configs, 3) world tool/tip-node positions (m).
        n_dof: free DOF; solve_time_s: total seconds.
        compliance: (n_configs, 6, 6) tool compliance, [δp; δθ] = C·[F; M] for a world wrench
            at the tool node: m/N (rows/cols 0-2), rad/(N·m) (3-5), rad/N = m/(N·m) (mixed);
            ``None`` for free vibration or when not asked for.
        modes: (n_configs, n_modes, 6) mass-normalised mode shapes at the tool node
            [u, v, w, θx, θy, θz]: m/√kg (0-2), rad/√kg (3-5).
        frf: (n_configs, n_frequencies, 6, 6) complex tool receptance (units of ``compliance``)
            at ``frf_hz`` (n_frequencies,) Hz; ``None`` when not asked for.
        node_modes: (n_configs, n_modes, n_nodes, 6) shapes at every node (when asked for).
        damping_ratio: the modal damping ratio of ``frf``.
    """

    frequencies_hz: np.ndarray
    tip: np.ndarray
    n_dof: int
    solve_time_s: float
    compliance: np.ndarray | None = None
    modes: np.ndarray | None = None
    frf: np.ndarray | None = None
    frf_hz: np.ndarray | None = None
    node_modes: np.ndarray | None = None
    damping_ratio: float | None = None


@dataclass
class TransientResult:
    """Transient response.

    Attributes:
        t: (N,) s; tip_displacement: (N, 3) elastic tip displacement in global X, Y, Z (m).
        energy_error: relative energy-balance error (exact only for average acceleration with
            fixed matrices; informative when M(q), K(q) change).
        energy, work, dissipated: (N,) J. rayleigh: (a, b) of C = aM + bK.
        n_factorizations, n_solves: linear-solver calls; n_dof; solve_time_s.
    """

    t: np.ndarray
    tip_displacement: np.ndarray
    energy_error: float
    energy: np.ndarray
    work: np.ndarray
    dissipated: np.ndarray
    rayleigh: tuple[float, float]
    n_factorizations: int
    n_solves: int
    n_dof: int
    solve_time_s: float


def _configs(structure: Structure, q_list: np.ndarray | None) -> list[np.ndarray | None]:
    if structure.robot is None:
        return [None] if q_list is None else [None] * max(len(q_list), 1)
    if q_list is None:
        raise ConfigError(f"structure {structure.name!r} follows a robot: modal analysis needs "
                          "joint configurations (run the kinematics stage first).")
    q_list = np.atleast_2d(np.asarray(q_list, float))
    if q_list.shape[1] != structure.robot.n:
        raise ConfigError(f"q_list must have shape (n_configs, {structure.robot.n}), got "
                          f"{q_list.shape}.")
    return list(q_list)


def fe_reference(robot: Any, structure: Structure, q: np.ndarray | None = None) -> FEMatrices:
    """K, M (CSR, free DOF), nodes and elements of the reference configuration ``q``."""
    return fe_model(structure).assemble(q)


def modal_stage(robot: Any, structure: Structure, q_list: np.ndarray | None, n_modes: int = 6,
                progress: Callable[[int], Any] | None = None, method: str = "auto", *,
                compliance: bool = True, frf: FRFOptions | None = None,
                node_modes: bool = False, free: bool = False) -> ModalResult:
    """Natural frequencies (Hz), tool mode shapes, tool compliance and FRF at every
    configuration of ``q_list``.

    Args:
        robot: the robot (unused beyond the structure's own; kept for a uniform stage API).
        structure: from :func:`~pipeline.fe.build.structure_from_config`.
        q_list: (n_configs, n_joints) joint values (rad/m); ``None`` for a frame.
        n_modes: modes per configuration (fewer when the model has fewer DOF or its mass matrix
            is singular — a motion without mass has no natural frequency; NaN-padded).
        progress: optional callable called with 1 after each configuration (e.g. tqdm.update).
        method: eigen-solver, see :func:`~pipeline.fe.modal.natural_frequencies`.
        compliance: compute the 6×6 tool compliance (needs a supported structure).
        frf: receptance settings (``None``: no FRF); needs ``compliance`` for the residual.
        node_modes: also return the shapes at every node (n_configs, n_modes, n_nodes, 6).
        free: free vibration (no compliance/FRF; rigid-body modes at 0 Hz expected).
    """
    model = fe_model(structure)
    configs = _configs(structure, q_list)
    k = min(n_modes, model.n_dof)
    freqs = np.full((len(configs), n_modes), np.nan)
    tip = np.zeros((len(configs), 3))
    want_c = compliance and not free and bool(structure.fixed.any())
    comp = np.zeros((len(configs), 6, 6)) if want_c else None
    modes = np.full((len(configs), n_modes, 6), np.nan)
    shapes_all = np.full((len(configs), n_modes, structure.n_nodes, 6), np.nan) \
        if node_modes else None
    t0 = time.perf_counter()
    dense = method != "sparse" and model.n_dof <= DENSE_LIMIT and not node_modes
    for c, q in enumerate(configs):
        check_interrupt()
        mats = model.assemble(q, dense=dense)
        f, phi = natural_frequencies(mats.K, mats.M, k, method)
        m = f.size                       # < k: massless motions (no natural frequency) left out
        freqs[c, :m] = f
        rows = mats.node_rows(structure.tip_node)
        modes[c, :m] = tool_modes(rows, phi)
        if want_c:
            comp[c] = static_compliance(mats, rows)
        if node_modes:
            shapes_all[c, :m] = _node_shapes(mats, phi)
        tip[c] = mats.nodes[structure.tip_node]
        if progress is not None:
            progress(1)
    H = f_axis = None
    if frf is not None and not free:
        f_axis = frf.axis(float(np.nanmax(freqs)))
        have = np.isfinite(freqs)
        H = np.array([receptance(freqs[c, have[c]], modes[c, have[c]], f_axis,
                                 frf.damping_ratio, comp[c] if (frf.residual and want_c) else None)
                      for c in range(len(configs))])
    return ModalResult(freqs, tip, model.n_dof, time.perf_counter() - t0, compliance=comp,
                       modes=modes, frf=H, frf_hz=f_axis, node_modes=shapes_all,
                       damping_ratio=None if frf is None else frf.damping_ratio)


def _node_shapes(mats: FEMatrices, phi: np.ndarray) -> np.ndarray:
    """(n_modes, n_nodes, 6) shapes at every node (supported DOF zero)."""
    n_nodes = mats.nodes.shape[0]
    if mats.transform is not None:
        full = mats.transform @ phi
    else:
        full = np.zeros((6 * n_nodes, phi.shape[1]))
        full[mats.free_dofs] = phi
    return full.T.reshape(phi.shape[1], n_nodes, 6)


def check_damping(damping: Any) -> tuple[str, tuple, tuple]:
    """Validate a Rayleigh damping spec without solving anything (the plan calls it).

    Accepted: ``None``; ``{mass: a, stiffness: b}`` (a ≥ 0 1/s, b ≥ 0 s); ``{modes: [i, j],
    ratios: [ζi, ζj]}`` or ``[[i, ζi], [j, ζj]]`` (modes 1-based and distinct, ratios ≥ 0).
    Returns ``("none", (), ())``, ``("coefficients", (a, b), ())`` or
    ``("modes", (i, j), (ζi, ζj))``.

    Raises:
        ConfigError: any other form, naming the accepted ones.
    """
    forms = ("null, {modes: [i, j], ratios: [zi, zj]}, [[i, zi], [j, zj]] or "
             "{mass: a, stiffness: b}")
    if damping is None:
        return "none", (), ()
    if isinstance(damping, Mapping) and set(damping) <= {"mass", "stiffness"} and damping:
        try:
            a, b = float(damping.get("mass", 0.0)), float(damping.get("stiffness", 0.0))
        except (TypeError, ValueError):
            raise ConfigError(f"transient.damping: mass and stiffness must be numbers, got "
                              f"{damping!r}.") from None
        if a < 0 or b < 0 or not np.isfinite([a, b]).all():
            raise ConfigError(f"transient.damping: mass and stiffness coefficients must be >= 0, "
                              f"got {damping!r}.")
        return "coefficients", (a, b), ()
    if isinstance(damping, Mapping) and set(damping) == {"modes", "ratios"}:
        modes, ratios = damping["modes"], damping["ratios"]
    elif isinstance(damping, Sequence) and not isinstance(damping, str) and all(
            isinstance(p, Sequence) and not isinstance(p, str) and len(p) == 2 for p in damping):
        modes, ratios = [p[0] for p in damping], [p[1] for p in damping]
    else:
        raise ConfigError(f"transient.damping: expected {forms}; got {damping!r}.")
    try:
        ok = (len(modes) == 2 == len(ratios) and all(int(m) == m and m >= 1 for m in modes)
              and int(modes[0]) != int(modes[1]) and all(float(r) >= 0 for r in ratios))
    except (TypeError, ValueError):
        ok = False
    if not ok:
        raise ConfigError(f"transient.damping: need two distinct modes (1-based) with ratios >= 0, "
                          f"e.g. {{modes: [1, 2], ratios: [0.02, 0.02]}}; got {damping!r}.")
    return "modes", (int(modes[0]), int(modes[1])), (float(ratios[0]), float(ratios[1]))


def _rayleigh(damping: Any, mats: FEMatrices) -> tuple[float, float]:
    """(a, b) of C = aM + bK from ``damping`` (see :func:`check_damping`), the modal form
    evaluated with the frequencies of ``mats``."""
    form, values, ratios = check_damping(damping)
    if form == "none":
        return 0.0, 0.0
    if form == "coefficients":
        return values
    f, _ = natural_frequencies(mats.K, mats.M, max(values))
    if f.size < max(values):
        raise ConfigError(f"transient.damping: Rayleigh damping on mode {max(values)}, but the "
                          f"model has {f.size} mode(s) with mass; pick lower modes.")
    omega = [2 * np.pi * f[m - 1] for m in values]
    return rayleigh_coefficients(omega, list(ratios))


def _fit_loads(t: np.ndarray, F: np.ndarray, degree: int, n_samples: int) -> np.ndarray:
    """Least-squares polynomial (in time) through loads sampled at ``n_samples`` steps."""
    idx = np.unique(np.linspace(0, len(t) - 1, n_samples).round().astype(int))
    if not 0 <= degree < idx.size:
        raise ConfigError(f"load_fit_degree must be in 0…{idx.size - 1} for {idx.size} load "
                          f"samples, got {degree}.")
    tau = (t - t[0]) / (t[-1] - t[0])
    coef = np.polynomial.polynomial.polyfit(tau[idx], F[idx], degree)
    return np.polynomial.polynomial.polyval(tau, coef).T


def transient_stage(robot: Any, structure: Structure, t: np.ndarray, q: np.ndarray | None,
                    qd: np.ndarray | None, qdd: np.ndarray | None, linsolver: LinearSolver,
                    beta: float = 0.25, gamma: float = 0.5, damping: Any = None,
                    update_matrices: bool = True, gravity: bool = True, inertia: bool = True,
                    load_fit_degree: int | None = None, n_fit_samples: int = 10,
                    initial: str = "rest", step_law: StepLaw | None = None,
                    progress: Callable[[int, int], None] | None = None) -> TransientResult:
    """Elastic response to gravity and inertia loads along a joint trajectory (Newmark).

    Args:
        t: (N,) uniformly spaced step times (s).
        q, qd, qdd: (N, n_joints) joint positions, rates, accelerations at ``t`` (``None`` for a
            frame: constant gravity load).
        linsolver: factorises A₁ = M/(βΔt²) + γC/(βΔt) + K.
        damping: Rayleigh damping spec (see :func:`_rayleigh`), from the first configuration.
        update_matrices: re-assemble M(q), K(q) at every step (else hold those of t[0]).
        load_fit_degree: fit the loads, sampled at ``n_fit_samples`` steps, by a least-squares
            polynomial of this degree in time (the study's option); ``None``: exact loads.
        initial: ``"rest"`` (u = u̇ = 0, the study) or ``"static"`` (start from K⁻¹F(t₀)).
        step_law: a Newmark step law (e.g. contact, :mod:`pipeline.fe.contact`); ``None``: plain.
            With ``initial="static"``, its ``static_start(K, fact, F)`` (if any) gives u₀.
        progress: ``callback(done, total)`` over the Newmark steps (None: silent).
    """
    t = np.asarray(t, float)
    if t.ndim != 1 or t.size < 2:
        raise ConfigError(f"transient: need at least two step times, got shape {t.shape}.")
    steps = np.diff(t)
    dt = float(steps.mean())
    if dt <= 0 or not np.allclose(steps, dt, rtol=1e-9, atol=1e-12):
        raise ConfigError("transient: Newmark needs uniformly spaced, increasing step times "
                          f"(got steps from {steps.min():.6g} to {steps.max():.6g} s); resample the "
                          "task with a constant dt.")
    if initial not in ("rest", "static"):
        raise ConfigError(f"transient initial: use 'rest' or 'static', got {initial!r}.")
    model = fe_model(structure)
    N = t.size
    if structure.robot is not None:
        q, qd, qdd = (np.asarray(v, float) for v in (q, qd, qdd))
        for name, v in (("q", q), ("qd", qd), ("qdd", qdd)):
            if v.shape != (N, structure.robot.n):
                raise ConfigError(f"transient: {name} must have shape ({N}, {structure.robot.n}), "
                                  f"got {v.shape}.")
        configs = list(q)
    else:
        configs = [None] * N
        q = qd = qdd = [None] * N
    t0 = time.perf_counter()
    first = model.assemble(configs[0])
    F = np.array([nodal_loads(model, configs[k], qd[k], qdd[k], gravity=gravity, inertia=inertia)
                  for k in range(N)])
    if load_fit_degree is not None:
        F = _fit_loads(t, F, int(load_fit_degree), n_fit_samples)
    rayleigh = _rayleigh(damping, first)
    if update_matrices and structure.robot is not None:
        cache = {0: first}

        def system(k):
            if k not in cache:
                cache.clear()
                cache[k] = model.assemble(configs[k])
            return cache[k].M, cache[k].K
    else:
        system = (first.M, first.K)
    u0 = None
    if initial == "static":
        fact = linsolver.factorize(first.K)
        start = getattr(step_law, "static_start", None)     # a constrained static start
        u0 = fact.solve(F[0]) if start is None else start(first.K, fact, F[0])
    tip = np.zeros((N, 3))
    if model.coupling is not None and model.coupling.is_slave[structure.tip_node]:
        # the tip follows other nodes (rigid link, joint): u_tip = T_tip(q_k)·x_k at every step
        res = newmark(system, F, N, dt, linsolver, beta, gamma, rayleigh, u0=u0,
                      step_law=step_law, progress=progress)
        for k in range(N):
            T = model.transform(model.geometry(configs[k]))
            tip[k] = T[6 * structure.tip_node:6 * structure.tip_node + 3] @ res.u[k]
    else:
        free_tip = model.tip_dofs >= 0
        res = newmark(system, F, N, dt, linsolver, beta, gamma, rayleigh, u0=u0,
                      record=model.tip_dofs[free_tip], step_law=step_law, progress=progress)
        tip[:, free_tip] = res.u
    return TransientResult(t, tip, res.energy_error, res.energy, res.work, res.dissipated,
                           rayleigh, res.n_factorizations, res.n_solves, model.n_dof,
                           time.perf_counter() - t0)
