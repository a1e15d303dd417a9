"""Extra IK constraints from the config: g(q) ≤ 0 and h(q) = 0 beside the joint limits.

Config entries (``ik.constraints`` list; lengths m, joint values in config units deg / m):

- ``{type: plane, link: L, point: [x, y, z], normal: [nx, ny, nz], offset: c}`` — keep the point
  (link-L frame coordinates) on the positive side of the plane: n̂·p ≥ c.
- ``{type: sphere, link: L, point: […], center: [x, y, z], radius: r}`` — keep the point outside
  the sphere: ‖p − center‖ ≥ r.
- ``{type: linear, A: [[…]], b: […], equality: false}`` — A·q ≤ b (or = b) on the joint values
  in config units.
- ``{type: hook, function: NAME or "package.module:function", equality: false}`` — a Python
  function registered as an entry point of ``flexarm.constraint_hooks`` (NAME) or from a module
  listed in ``$FLEXARM_TRUSTED_HOOKS`` (see :func:`load_hook`);
  ``f(robot, q) -> (values (k,), jacobian (k, n))`` in SI; values ≤ 0 (or = 0) when satisfied.

:func:`parse_constraints` turns the list into a :class:`ConstraintSet`: packed arrays that the
compiled SLA evaluates directly (plane, sphere, linear) plus the Python hooks.
"""

from __future__ import annotations

import functools
import importlib
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np
from numba import njit

from ..errors import ConfigError
from ..optim.simplex import OPTIMAL, linprog
from ..robot.model import RobotModel
from ..validate import as_float_array

PLANE, SPHERE, LINEAR = 0, 1, 2
KINDS = ("plane", "sphere", "linear", "hook")


class PackedConstraints(NamedTuple):
    """The constraint rows of a :class:`ConstraintSet` for the compiled kernels (contiguous, SI
    units; the equality flags as float 0/1: bool arrays do not box back reliably)."""

    kind: np.ndarray
    link: np.ndarray
    point: np.ndarray
    vec: np.ndarray
    scalar: np.ndarray
    linear: np.ndarray
    equality: np.ndarray


@dataclass(frozen=True)
class ConstraintSet:
    """Packed constraints (p rows) of one robot.

    Attributes:
        kind: (p,) PLANE, SPHERE or LINEAR. link: (p,) link index 0…n. point: (p, 3) point in
        the link frame (m). vec: (p, 3) unit normal (plane) or centre (sphere, m).
        scalar: (p,) plane offset c / sphere radius / linear right-hand side b (SI).
        linear: (p, n) rows of A in SI joint units (zero for geometric rows).
        equality: (p,) bool, h = 0 instead of g ≤ 0.
        hooks: Python constraint functions ``f(robot, q) -> (values, jacobian)`` with their
        equality flags.
        packed: the rows as :class:`PackedConstraints` (built once, on construction).
    """

    kind: np.ndarray
    link: np.ndarray
    point: np.ndarray
    vec: np.ndarray
    scalar: np.ndarray
    linear: np.ndarray
    equality: np.ndarray
    hooks: tuple[tuple[Callable, bool], ...] = field(default=())
    packed: PackedConstraints = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "packed", PackedConstraints(
            np.ascontiguousarray(self.kind), np.ascontiguousarray(self.link),
            np.ascontiguousarray(self.point, dtype=float),
            np.ascontiguousarray(self.vec, dtype=float),
            np.ascontiguousarray(self.scalar, dtype=float),
            np.ascontiguousarray(self.linear, dtype=float),
            np.asarray(self.equality).astype(np.float64)))

    @property
    def size(self) -> int:
        return int(self.kind.shape[0])


@functools.lru_cache(maxsize=32)
def empty_constraints(n: int) -> ConstraintSet:
    """No extra constraints for an n-joint robot (shared: treat its arrays as read-only)."""
    return ConstraintSet(np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros((0, 3)),
                         np.zeros((0, 3)), np.zeros(0), np.zeros((0, n)), np.zeros(0, np.bool_))


HOOK_ENTRY_POINTS = "flexarm.constraint_hooks"
TRUSTED_HOOKS_ENV = "FLEXARM_TRUSTED_HOOKS"


def _hook_entry_points() -> dict[str, str]:
    import importlib.metadata

    return {ep.name: ep.value for ep in importlib.metadata.entry_points(group=HOOK_ENTRY_POINTS)}


def _trusted(module: str) -> bool:
    """``module`` is listed (or inside a package listed) in ``$FLEXARM_TRUSTED_HOOKS``."""
    listed = [m.strip() for m in os.environ.get(TRUSTED_HOOKS_ENV, "").split(",") if m.strip()]
    return any(module == m or module.startswith(m + ".") for m in listed)


def load_hook(spec: str, key: str) -> Callable:
    """The hook function ``spec`` names: an entry point of the group
    ``flexarm.constraint_hooks`` (by its name), or ``"package.module:function"`` whose module the
    user listed in ``$FLEXARM_TRUSTED_HOOKS`` (comma-separated modules or packages). Anything
    else is refused before it is imported, so a config cannot make flexarm import a module.

    Raises:
        ConfigError: naming ``key``, for a malformed, untrusted or missing hook.
    """
    spec = _hook_entry_points().get(spec, spec)
    if ":" not in spec:
        raise ConfigError(f"{key}: {spec!r} is neither a registered hook (entry points of "
                          f"{HOOK_ENTRY_POINTS}: {sorted(_hook_entry_points())}) nor of the form "
                          "'package.module:function'.")
    mod_name, fn_name = spec.split(":", 1)
    if spec not in _hook_entry_points().values() and not _trusted(mod_name):
        raise ConfigError(f"{key}: hook module {mod_name!r} is not trusted; register the function "
                          f"as an entry point of {HOOK_ENTRY_POINTS!r} or list its module in the "
                          f"environment variable {TRUSTED_HOOKS_ENV} (e.g. "
                          f"{TRUSTED_HOOKS_ENV}={mod_name}).")
    try:
        fn = getattr(importlib.import_module(mod_name), fn_name)
    except (ImportError, AttributeError) as exc:
        raise ConfigError(f"{key}: cannot import {spec!r} ({exc}); check the module is on the "
                          "Python path and defines the function.") from None
    if not callable(fn):
        raise ConfigError(f"{key}: {spec!r} is not callable.")
    return fn


def _link(entry: Mapping[str, Any], key: str, n: int) -> int:
    link = entry.get("link", n)
    if not isinstance(link, (int, np.integer)) or not 0 <= int(link) <= n:
        raise ConfigError(f"{key}.link: expected a link index 0…{n} (0 = base, {n} = last link), "
                          f"got {link!r}.")
    return int(link)


def parse_constraints(entries: Sequence[Mapping[str, Any]] | None,
                      robot: RobotModel) -> ConstraintSet:
    """Check and pack the ``ik.constraints`` list for ``robot`` (see the module docstring)."""
    n = robot.n
    if not entries:
        return empty_constraints(n)
    to_si = np.where(robot.revolute, 180.0 / np.pi, 1.0)  # q_cfg = to_si * q
    rows: list[tuple[int, int, np.ndarray, np.ndarray, float, np.ndarray, bool]] = []
    hooks: list[tuple[Callable, bool]] = []
    zero3, zero_n = np.zeros(3), np.zeros(n)
    for i, entry in enumerate(entries):
        key = f"ik.constraints[{i}]"
        if not isinstance(entry, Mapping) or entry.get("type") not in KINDS:
            raise ConfigError(f"{key}: expected a mapping with type one of {list(KINDS)}, "
                              f"got {entry!r}.")
        kind = entry["type"]
        eq = bool(entry.get("equality", False))
        if kind == "plane":
            normal = as_float_array(entry.get("normal"), f"{key}.normal", (3,))
            if np.linalg.norm(normal) == 0:
                raise ConfigError(f"{key}.normal: the plane normal must not be zero.")
            point = as_float_array(entry.get("point", [0, 0, 0]), f"{key}.point", (3,))
            offset = float(as_float_array(entry.get("offset", 0.0), f"{key}.offset", ()))
            rows.append((PLANE, _link(entry, key, n), point, normal / np.linalg.norm(normal),
                         offset, zero_n, eq))
        elif kind == "sphere":
            point = as_float_array(entry.get("point", [0, 0, 0]), f"{key}.point", (3,))
            center = as_float_array(entry.get("center"), f"{key}.center", (3,))
            radius = float(as_float_array(entry.get("radius"), f"{key}.radius", ()))
            if radius <= 0:
                raise ConfigError(f"{key}.radius: must be > 0, got {radius}.")
            rows.append((SPHERE, _link(entry, key, n), point, center, radius, zero_n, eq))
        elif kind == "linear":
            A = as_float_array(entry.get("A"), f"{key}.A", (None, n))
            b = as_float_array(entry.get("b"), f"{key}.b", (A.shape[0],))
            for a_row, b_val in zip(A * to_si, b):
                rows.append((LINEAR, 0, zero3, zero3, float(b_val), a_row, eq))
        else:
            fn = load_hook(str(entry.get("function", "")), f"{key}.function")
            hooks.append((fn, eq))
    cs = ConstraintSet(
        kind=np.array([r[0] for r in rows], np.int64), link=np.array([r[1] for r in rows], np.int64),
        point=np.array([r[2] for r in rows]).reshape(-1, 3),
        vec=np.array([r[3] for r in rows]).reshape(-1, 3),
        scalar=np.array([r[4] for r in rows], float),
        linear=np.array([r[5] for r in rows]).reshape(-1, n),
        equality=np.array([r[6] for r in rows], np.bool_), hooks=tuple(hooks))
    check_linear_feasible(cs, robot)
    return cs


def check_linear_feasible(cs: ConstraintSet, robot: RobotModel) -> None:
    """Raise ConfigError when the linear rows and the joint limits admit no q at all."""
    lin = cs.kind == LINEAR
    if not lin.any():
        return
    A, b, eq = cs.linear[lin], cs.scalar[lin], cs.equality[lin]
    res = linprog(np.zeros(robot.n), A[~eq] if (~eq).any() else None, b[~eq] if (~eq).any()
                  else None, A[eq] if eq.any() else None, b[eq] if eq.any() else None,
                  robot.lower, robot.upper)
    if res.status != OPTIMAL:
        raise ConfigError("ik.constraints: the linear constraints contradict each other or the "
                          f"joint limits of {robot.name} (no joint vector satisfies them all: "
                          f"{res.status_name}); relax or remove one of them.")


@njit(cache=True)
def geometric_value(kind, p, Jp, vec, scalar):
    """Value g (≤ 0 when satisfied) and gradient (n,) of a plane/sphere row at point p (3,)
    with position Jacobian Jp (3, n)."""
    n = Jp.shape[1]
    grad = np.zeros(n)
    if kind == PLANE:
        g = scalar - (vec[0] * p[0] + vec[1] * p[1] + vec[2] * p[2])
        for j in range(n):
            grad[j] = -(vec[0] * Jp[0, j] + vec[1] * Jp[1, j] + vec[2] * Jp[2, j])
        return g, grad
    r = p - vec
    dist = np.sqrt(r[0] ** 2 + r[1] ** 2 + r[2] ** 2)
    g = scalar - dist
    if dist > 0.0:
        for j in range(n):
            grad[j] = -(r[0] * Jp[0, j] + r[1] * Jp[1, j] + r[2] * Jp[2, j]) / dist
    return g, grad


def evaluate_python(cs: ConstraintSet, robot: RobotModel, q: np.ndarray,
                    point_kinematics: Callable[[int, np.ndarray], tuple[np.ndarray, np.ndarray]]
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """All constraint rows at q: (values (p,), jacobian (p, n), equality (p,)) including hooks.

    ``point_kinematics(link, point)`` returns the world position (3,) and position Jacobian
    (3, n) of a point fixed in a link at q.
    """
    vals, jacs, eqs = [], [], []
    for i in range(cs.size):
        if cs.kind[i] == LINEAR:
            vals.append(cs.linear[i] @ q - cs.scalar[i])
            jacs.append(cs.linear[i])
        else:
            p, Jp = point_kinematics(int(cs.link[i]), cs.point[i])
            g, grad = geometric_value(cs.kind[i], p, np.ascontiguousarray(Jp), cs.vec[i],
                                      cs.scalar[i])
            vals.append(g)
            jacs.append(grad)
        eqs.append(cs.equality[i])
    for fn, eq in cs.hooks:
        v, jac = fn(robot, q)
        v = np.atleast_1d(np.asarray(v, float))
        jac = np.asarray(jac, float).reshape(v.shape[0], robot.n)
        vals.extend(v)
        jacs.extend(jac)
        eqs.extend([eq] * v.shape[0])
    n = robot.n
    return (np.array(vals, float), np.array(jacs, float).reshape(-1, n),
            np.array(eqs, np.bool_))
