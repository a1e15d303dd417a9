"""Typed options of a run and of its stages: the one place their defaults live.

``configs/config.yaml`` lists the same keys for users to read and override; a test checks that
its values equal the defaults here. The plan parses them with :func:`pipeline.schema.parse`,
so an unknown key, a wrong type or an impossible value is refused before any stage runs.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

from .fe.response import FRFOptions
from .schema import at_least, greater_than

@dataclass(frozen=True)
class ModalOptions:
    """``modal``: natural frequencies at configurations of the task.

    Attributes:
        n_modes: frequencies per configuration.
        max_configs: configurations analysed, evenly spread over the task's samples
            (null = every sample).
        compliance: the 6×6 tool compliance per configuration (``/modal/compliance``).
        node_modes: mode shapes at every node too (``/modal/node_modes``; large).
        free: free vibration asked for on purpose (no supports; rigid-body modes at 0 Hz).
        frf: tool receptance settings (``/modal/frf``), null = none.
    """

    n_modes: int = field(default=6, metadata=at_least(1))
    max_configs: int | None = field(default=100, metadata=at_least(1))
    compliance: bool = True
    node_modes: bool = False
    free: bool = False
    frf: FRFOptions | None = None


@dataclass(frozen=True)
class TransientOptions:
    """``transient``: Newmark response along the task.

    Attributes:
        dt: s, time step (the study's 0.01495). n_steps: steps (null = as many as fit).
        beta, gamma: Newmark parameters (0.25, 0.5 = average acceleration).
        damping: null, ``{modes: [i, j], ratios: [zi, zj]}``, ``[[i, zi], [j, zj]]`` or
            ``{mass: a, stiffness: b}`` (Rayleigh).
        update_matrices: re-assemble M(q), K(q) at every step.
        gravity, inertia: which loads act.
        load_fit_degree: the study's option, loads fitted by a polynomial in time (null: exact).
        initial: ``rest`` (u = u̇ = 0) or ``static`` (start from the static sag).
    """

    dt: float = field(default=0.01495, metadata=greater_than(0.0))
    n_steps: int | None = field(default=None, metadata=at_least(1))
    beta: float = field(default=0.25, metadata=greater_than(0.0))
    gamma: float = field(default=0.5, metadata=at_least(0.5))
    damping: Any = None
    update_matrices: bool = True
    gravity: bool = True
    inertia: bool = True
    load_fit_degree: int | None = field(default=None, metadata=at_least(0))
    initial: Literal["rest", "static"] = "rest"


@dataclass(frozen=True)
class Limits:
    """``limits``: size budgets the plan checks before any stage runs (raise them on purpose).

    Attributes:
        max_samples: task samples. max_free_dofs: FE free DOF.
        max_transient_steps: Newmark steps. max_memory_gb: estimated peak memory of the result
            arrays and FE matrices (GB).
    """

    max_samples: int = field(default=200_000, metadata=at_least(1))
    max_free_dofs: int = field(default=300_000, metadata=at_least(1))
    max_transient_steps: int = field(default=100_000, metadata=at_least(1))
    max_memory_gb: float = field(default=8.0, metadata=greater_than(0.0))


@dataclass(frozen=True)
class ConstrainedOptions:
    """``constrained``: Newmark steps A₁u = b with added linear constraints (SI units).

    Attributes:
        constraints: entries ``{target: tip, axis: x|y|z, lower, upper}``, ``{target: dof,
            index, lower, upper}`` or ``{target: row, a: [n_dof numbers], b, kind: le|eq}``
            (see :func:`pipeline.fe.constrained.build_constraints`).
        method: ``l1`` (min ‖A₁u − b‖₁ as an LP, the study's), ``lcp`` (the contact problem by
            a dual active set) or ``bounded_ls`` (bounded least squares), see
            :mod:`pipeline.fe.constrained`.
        lp_method: the LP method of ``l1``: highs, simplex or karmarkar.
        tol: activity tolerance of a constraint (m, rad).
    """

    constraints: tuple[Any, ...] = ()
    method: Literal["l1", "lcp", "bounded_ls"] = "l1"
    lp_method: Literal["highs", "simplex", "karmarkar"] = "highs"
    tol: float = field(default=1e-9, metadata=greater_than(0.0))


#: root keys that name config groups (their contents are checked by their own builders)
GROUP_KEYS = ("robot", "task", "ik", "rates", "linsolver", "reduction", "structure")


@dataclass(frozen=True)
class RunOptions:
    """The primary config's own keys (the groups are parsed by their builders).

    Attributes:
        stages: which stages run (null = every stage the task and robot support); the names
            are those of :data:`pipeline.stages.STAGES`, checked by the plan.
        allow_unreachable: continue past unreachable task samples (the result is ``partial``).
        progress: progress bars on a terminal.
        modal, transient, constrained, limits: stage options and size budgets.
        report: what an ``experiment`` config draws or tabulates (read by the report).
    """

    stages: tuple[str, ...] | None = None
    allow_unreachable: bool = False
    progress: bool = True
    modal: ModalOptions = field(default_factory=ModalOptions)
    transient: TransientOptions = field(default_factory=TransientOptions)
    limits: Limits = field(default_factory=Limits)
    constrained: ConstrainedOptions = field(default_factory=ConstrainedOptions)
    report: Any = None
