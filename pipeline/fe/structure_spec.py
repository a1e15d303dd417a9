"""The schema of structure files (``configs/structure/*.yaml``), parsed by
:func:`pipeline.schema.parse`: ``kind: frame`` (:class:`FrameSpec`), ``kind: robot``
(:class:`RobotStructureSpec`); ``kind: lattice`` and ``kind: generated`` are declared in
:mod:`pipeline.fe.lattice` and :mod:`pipeline.fe.generated`.

Every key carries its type, unit and range here; references between entries (a member's nodes,
section and material, a support's node) are resolved by the builders, which raise
:class:`~pipeline.errors.ModelError` naming the defined names. Sections are parsed by
:func:`pipeline.fe.sections.section_from_config` (their keys depend on the shape).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Annotated, Any, ClassVar, Literal

import numpy as np

from ..errors import ConfigError
from ..schema import array, at_least, between, greater_than

DOF_NAMES = ("u", "v", "w", "rx", "ry", "rz")
#: support names for sets of DOF
SUPPORT_ALIASES = {"all": DOF_NAMES, "fixed": DOF_NAMES, "clamped": DOF_NAMES,
                   "pinned": DOF_NAMES[:3]}
#: keys other FE programs know, refused with the reason instead of a "did you mean" (a dropped
#: key silently changes the physics)
UNSUPPORTED_KEYS = {"releases": "member end releases are not supported (model a hinge as a "
                                "joint of a generated structure or split the frame)",
                    "rotary_inertia": "give rotary inertia as masses[].inertia (3 principal "
                                      "values or a 3×3 tensor, kg·m²)"}
#: largest node coordinate accepted (m): beyond it a value is a typo, and distances overflow
MAX_COORDINATE = 1e6


def bounded(p: np.ndarray, where: str) -> np.ndarray:
    """``p`` when every coordinate lies within ±:data:`MAX_COORDINATE` m."""
    if p.size and np.abs(p).max() > MAX_COORDINATE:
        raise ConfigError(f"{where}: coordinates must lie within ±{MAX_COORDINATE:g} m, got "
                          f"{p.tolist()}.")
    return p


def inertia_tensor(value: Any, where: str) -> np.ndarray:
    """A (3, 3) rotary inertia (kg·m²) from 3 principal values ≥ 0 or a symmetric positive
    semi-definite 3×3 tensor."""
    from ..validate import as_float_array

    arr = as_float_array(value, where)
    if arr.shape == (3,):
        if np.any(arr < 0):
            raise ConfigError(f"{where}: principal inertias must be >= 0, got {arr}.")
        return np.diag(arr)
    if arr.shape != (3, 3):
        raise ConfigError(f"{where}: give 3 principal values or a 3×3 tensor (kg·m²), got shape "
                          f"{arr.shape}.")
    scale = 1e-12 * max(1.0, np.abs(arr).max())
    if not np.allclose(arr, arr.T, rtol=1e-9, atol=scale):
        raise ConfigError(f"{where}: an inertia tensor must be symmetric, got {arr.tolist()}.")
    if np.linalg.eigvalsh(0.5 * (arr + arr.T)).min() < -scale:
        raise ConfigError(f"{where}: an inertia tensor must be positive semi-definite, got "
                          f"{arr.tolist()}.")
    return 0.5 * (arr + arr.T)


#: a point [x, y, z] (m)
Point3 = array(3, layout="[x, y, z] (m)")
#: a point [x, y, z] (m) within ±MAX_COORDINATE
Coordinates = array(3, layout="[x, y, z] (m)", checks=(bounded,))
#: a rotary inertia about a mass centre (kg·m²): 3 principal values or a 3×3 tensor
Inertia = Annotated[Any, inertia_tensor]
#: fixed DOF of a support: a name of SUPPORT_ALIASES or a list of DOF names
SupportDofs = Literal[tuple(SUPPORT_ALIASES)] | tuple[Literal[DOF_NAMES], ...]  # type: ignore[valid-type]


@dataclass(frozen=True, kw_only=True)
class MaterialSpec:
    """An isotropic material: E (Pa), rho (kg/m³) and nu (default 0.3) or G (Pa)."""

    E: float = field(metadata=greater_than(0.0, True, "Pa"))
    rho: float = field(metadata=greater_than(0.0, True, "kg/m³"))
    nu: float | None = field(default=None, metadata=between(
        -1.0, 0.5, open_low=True, open_high=True, unit="Poisson's ratio"))
    G: float | None = field(default=None, metadata=greater_than(0.0, True, "Pa"))

    @property
    def shear_modulus(self) -> float:
        """G (Pa): as given, else E / (2 (1 + nu))."""
        if self.G is not None:
            return self.G
        return self.E / (2.0 * (1.0 + (0.3 if self.nu is None else self.nu)))


@dataclass(frozen=True, kw_only=True)
class MemberEntry:
    """A straight beam ``from`` → ``to`` meshed into ``n_elements`` equal elements; ``link``
    (robot structures) is the link whose frame holds it (default: the link of both ends)."""

    REFUSED_KEYS: ClassVar[dict[str, str]] = UNSUPPORTED_KEYS
    LABEL_KEY: ClassVar[str] = "name"
    name: str | None = None
    start: str | None = field(default=None, metadata={"key": "from"})
    end: str | None = field(default=None, metadata={"key": "to"})
    section: str | None = None
    material: str | None = None
    n_elements: int = field(default=1, metadata=at_least(1))
    ref_point: Point3 | None = None
    link: int | None = field(default=None, metadata=at_least(0))


@dataclass(frozen=True, kw_only=True)
class MassEntry:
    """A lumped rigid mass (kg) at ``node``: centre ``offset`` from it (m), ``inertia`` about
    the centre; ``link`` (robots): the link whose frame holds both (−1: the node's link)."""

    node: str
    mass: float = field(metadata=at_least(0.0, True, "kg"))
    offset: Coordinates = field(default_factory=lambda: np.zeros(3))
    inertia: Inertia = field(default_factory=lambda: np.zeros((3, 3)))
    link: int = field(default=-1, metadata=at_least(-1))

    def check(self, where: str) -> None:
        """A mass > 0, or 0 with a rotary inertia."""
        if self.mass == 0 and not np.asarray(self.inertia).any():
            raise ConfigError(f"{where}.mass: must be > 0 (or 0 with a rotary inertia), got "
                              f"{self.mass}.")


@dataclass(frozen=True, kw_only=True)
class FrameSpec:
    """``kind: frame``: nodes in world coordinates (see :mod:`pipeline.fe.structure`).

    Attributes:
        reference_point: P of the direction cosines (world, m; null = (0, 0, 10)).
        refine: multiplies every member's n_elements.
        tip: the node whose u, v, w are reported (default: ``tip`` or the last member's end).
    """

    REFUSED_KEYS: ClassVar[dict[str, str]] = UNSUPPORTED_KEYS
    name: str = "frame"
    kind: Literal["frame"] = "frame"
    reference_point: Point3 | None = None
    refine: int = field(default=1, metadata=at_least(1))
    materials: dict[str, MaterialSpec] = field(default_factory=dict)
    sections: dict[str, Any] = field(default_factory=dict)
    nodes: dict[str, Coordinates] = field(default_factory=dict)
    members: tuple[MemberEntry, ...] = ()
    masses: tuple[MassEntry, ...] = ()
    supports: dict[str, SupportDofs] = field(default_factory=dict)
    tip: str | None = None

    def check(self, where: str) -> None:
        """Nodes, materials, sections and members are given."""
        require(self.nodes, f"{where}.nodes", "name: [x, y, z] (m)")
        require(self.materials, f"{where}.materials", "name: {E, rho[, nu | G]}")
        require(self.sections, f"{where}.sections", "name: {shape, dims} or {A, Iy, Iz, J}")
        require(self.members, f"{where}.members", "a list of members {from, to, section, "
                                                  "material, n_elements}")


@dataclass(frozen=True, kw_only=True)
class RobotNode:
    """A node of a robot structure: a material point of link ``link`` (0 = base) at ``point``
    in that link's frame (m)."""

    link: int = field(metadata=at_least(0))
    point: Coordinates


@dataclass(frozen=True, kw_only=True)
class RobotStructureSpec(FrameSpec):
    """``kind: robot``: nodes on robot links (see :mod:`pipeline.fe.robot_structure`); members,
    materials and sections may be empty when couplings (generated structures) hold the nodes."""

    name: str | None = None
    kind: Literal["robot"] = "robot"
    nodes: dict[str, RobotNode] = field(default_factory=dict)

    def check(self, where: str) -> None:
        """Nodes are given (members are checked by the builder, which knows the couplings)."""
        require(self.nodes, f"{where}.nodes", "name: {link: i, point: [x, y, z]} (point in link "
                                              "i's frame, m)")


def require(value: Any, where: str, what: str) -> None:
    """Refuse an empty mapping or list ``value`` (``what``: the expected entries, in words)."""
    if not value:
        raise ConfigError(f"{where}: give {what}; got {value!r}.")
