"""Parametric 3-D lattice (space-frame) boom: ``kind: lattice`` structure configs.

A straight truss arm along +X made of bays of length ``bay_length``; its square cross-section
(side ``width``, centred on the X axis) is divided into ``cells`` × ``cells`` square cells, so
every station x_i = i·bay_length (i = 0 … n_bays) carries (cells+1)² joints. Members (all
2-node Euler–Bernoulli beams, rigidly jointed) by family:

- ``longeron``: joint (j, k) of station i−1 → the same joint of station i;
- ``diagonal``: in every longitudinal grid plane, (j, k)@i−1 → (j+1, k)@i and (j, k)@i−1 →
  (j, k+1)@i (cells = 1: one diagonal per side face and bay);
- ``batten``: the grid lines of the section at stations 1 … n_bays;
- ``section_diagonal`` (optional family): (j, k) → (j+1, k+1) in each cell of those sections.

The root station is ``root: clamped`` (default; all its DOF fixed, no battens there) or
``root: free``. An optional ``tip_mass`` is split equally over the joints of the last station
(translational DOF). The reported tip is joint (0, 0) of the last station. Schema::

    name: lattice_boom
    kind: lattice
    n_bays: 40                 # bays along X (free DOF ≈ 6·(cells+1)²·n_bays for 1 element
    bay_length: 0.5            #   per member); m
    width: 0.5                 # side of the square section between longeron axes (m)
    cells: 1                   # cells per section side; 1 = four longerons
    root: clamped              # clamped | free
    refine: 1                  # multiplies every family's n_elements
    materials: {aluminium: {E: 6.9e10, rho: 2700, nu: 0.33}}
    sections:                  # any section of pipeline.fe.sections, e.g. tubes
      chord: {shape: hollow_circle, outer: 0.05, inner: 0.044}
      lacing: {shape: hollow_circle, outer: 0.03, inner: 0.026}
    members:                   # family: {section, material, n_elements (default 1)}
      longeron: {section: chord, material: aluminium}
      batten: {section: lacing, material: aluminium}
      diagonal: {section: lacing, material: aluminium}
      section_diagonal: {section: lacing, material: aluminium}   # optional family
    tip_mass: 10.0             # kg, optional

The boom is expanded into an equivalent ``kind: frame`` config (:func:`lattice_frame_config`)
and built by :func:`~pipeline.fe.structure.frame_structure_from_config`, so it is the very
Structure a hand-written frame YAML would give. Every member's reference point lies off its
axis (midpoint + the global axis least aligned with it), so orientations are always defined.
Element lengths stay of the order of the section, whatever n_bays.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass, field
from typing import Any, ClassVar, Literal

import numpy as np

from ..errors import ConfigError
from ..schema import at_least, greater_than, parse
from .structure import Structure, check_mesh_size, frame_structure_from_config
from .structure_spec import UNSUPPORTED_KEYS

FAMILIES = ("longeron", "diagonal", "batten", "section_diagonal")
REQUIRED_FAMILIES = FAMILIES[:3]


@dataclass(frozen=True)
class Family:
    """The beams of one member family: section and material names, elements per member."""

    section: str
    material: str
    n_elements: int = field(default=1, metadata=at_least(1))


@dataclass(frozen=True, kw_only=True)
class LatticeSpec:
    """``kind: lattice`` (see the module docstring); ``materials`` and ``sections`` are those of
    a ``kind: frame`` structure, checked when the expanded frame is parsed."""

    REFUSED_KEYS: ClassVar[dict[str, str]] = UNSUPPORTED_KEYS
    name: str = "lattice"
    kind: Literal["lattice"] = "lattice"
    n_bays: int = field(metadata=at_least(1))
    bay_length: float = field(metadata=greater_than(0.0, True, "m"))
    width: float = field(metadata=greater_than(0.0, True, "m"))
    cells: int = field(default=1, metadata=at_least(1))
    root: Literal["clamped", "free"] = "clamped"
    refine: int = field(default=1, metadata=at_least(1))
    materials: dict[str, Any] = field(default_factory=dict)
    sections: dict[str, Any] = field(default_factory=dict)
    members: dict[str, Family] = field(default_factory=dict)
    tip_mass: float | None = field(default=None, metadata=greater_than(0.0, True, "kg"))

    def check(self, where: str) -> None:
        """The member families are known and the required ones given."""
        unknown = sorted(set(self.members) - set(FAMILIES))
        missing = [f for f in REQUIRED_FAMILIES if f not in self.members]
        if unknown or missing:
            raise ConfigError(f"{where}.members (kind: lattice): unknown families {unknown}, "
                              f"missing {missing}; the families are {list(FAMILIES)} "
                              "(section_diagonal optional), each {section, material[, "
                              "n_elements]}.")


def lattice_nodes(spec: LatticeSpec) -> int:
    """Nodes of the meshed boom: the station joints plus every member's interior nodes."""
    cells = spec.cells
    per_bay = {"longeron": (cells + 1) ** 2, "diagonal": 2 * cells * (cells + 1),
               "batten": 2 * cells * (cells + 1), "section_diagonal": cells ** 2}
    interior = sum(per_bay[f] * (fam.n_elements * spec.refine - 1)
                   for f, fam in spec.members.items())
    return (spec.n_bays + 1) * (cells + 1) ** 2 + spec.n_bays * interior


def _reference_point(a: np.ndarray, b: np.ndarray) -> list[float]:
    """Midpoint of a–b plus the global unit axis least aligned with it (always off the axis)."""
    d = b - a
    axis = np.eye(3)[int(np.argmin(np.abs(d) / np.linalg.norm(d)))]
    return (0.5 * (a + b) + axis).tolist()


def lattice_frame_config(cfg: Mapping | LatticeSpec, max_dofs: int | None = None
                         ) -> dict[str, Any]:
    """Expand a ``kind: lattice`` config (or its parsed :class:`LatticeSpec`) into the
    equivalent ``kind: frame`` config (a dict); a boom of more than ``max_dofs`` DOF (6 per
    node) is refused before it is expanded."""
    spec = cfg if isinstance(cfg, LatticeSpec) else parse(LatticeSpec, cfg, "structure")
    n_bays, cells, bay, width, root = (spec.n_bays, spec.cells, spec.bay_length, spec.width,
                                       spec.root)
    families = {fam: asdict(f) for fam, f in spec.members.items()}
    check_mesh_size(lattice_nodes(spec), max_dofs,
                    f"n_bays={n_bays}, cells={cells}, the families' n_elements × refine")
    grid = width * (np.arange(cells + 1) / cells - 0.5)

    def name(i: int, j: int, k: int) -> str:
        return f"s{i}_{j}_{k}"

    def pos(i: int, j: int, k: int) -> np.ndarray:
        return np.array([i * bay, grid[j], grid[k]])

    nodes = {name(i, j, k): pos(i, j, k).tolist()
             for i in range(n_bays + 1) for j in range(cells + 1) for k in range(cells + 1)}
    members: list[dict[str, Any]] = []

    def add(fam: str, a: tuple[int, int, int], b: tuple[int, int, int]) -> None:
        if fam in families:
            members.append({"name": f"{fam}:{name(*a)}-{name(*b)}", "from": name(*a),
                            "to": name(*b), "ref_point": _reference_point(pos(*a), pos(*b)),
                            **families[fam]})

    joints = [(j, k) for j in range(cells + 1) for k in range(cells + 1)]
    for i in range(1, n_bays + 1):          # bay by bay: small bandwidth of K and M
        for j, k in joints:
            add("longeron", (i - 1, j, k), (i, j, k))
        for j, k in joints:
            if j < cells:
                add("diagonal", (i - 1, j, k), (i, j + 1, k))
            if k < cells:
                add("diagonal", (i - 1, j, k), (i, j, k + 1))
        for j, k in joints:
            if j < cells:
                add("batten", (i, j, k), (i, j + 1, k))
            if k < cells:
                add("batten", (i, j, k), (i, j, k + 1))
            if j < cells and k < cells:
                add("section_diagonal", (i, j, k), (i, j + 1, k + 1))
    tip_joints = [name(n_bays, j, k) for j, k in joints]
    masses = []
    if spec.tip_mass is not None:
        m = spec.tip_mass / len(tip_joints)
        masses = [{"node": n, "mass": m} for n in tip_joints]
    supports = {name(0, j, k): "all" for j, k in joints} if root == "clamped" else {}
    return {"name": spec.name, "kind": "frame", "refine": spec.refine,
            "materials": spec.materials, "sections": spec.sections, "nodes": nodes,
            "members": members, "masses": masses, "supports": supports, "tip": tip_joints[0]}


def lattice_structure_from_config(cfg: Mapping, max_dofs: int | None = None) -> Structure:
    """Build the :class:`Structure` of a ``kind: lattice`` config (see the module docstring);
    a boom above ``max_dofs`` DOF is refused before it is expanded."""
    return frame_structure_from_config(lattice_frame_config(cfg, max_dofs), max_dofs)


def equivalent_beam(cfg: Mapping) -> dict[str, float]:
    """Euler–Bernoulli properties of the boom seen as one beam along X (for checks).

    Returns ``EI`` (N·m², bending about the section's neutral axis: longerons' E·(A·d² + I),
    d their distance from it), ``mass_per_length`` (kg/m, all members), ``length`` (m) and
    ``tip_mass`` (kg).
    """
    s = lattice_structure_from_config(cfg)
    members = np.asarray(s.element_member)
    long_el = np.array([s.member_names[m].startswith("longeron:") for m in members])
    mid = 0.5 * (s.nodes[s.elements[:, 0]] + s.nodes[s.elements[:, 1]])
    lengths = np.linalg.norm(s.nodes[s.elements[:, 1]] - s.nodes[s.elements[:, 0]], axis=1)
    # per longeron element: E (A z² + I) weighted by its share of one bay's length
    n_bays, bay = int(cfg["n_bays"]), float(cfg["bay_length"])
    w = lengths[long_el] / bay
    EI = float(np.sum(w * s.E[long_el] * (s.A[long_el] * mid[long_el, 2] ** 2 + s.Iy[long_el]))
               / n_bays)
    length = n_bays * bay
    return {"EI": EI, "mass_per_length": float(np.sum(s.rho * s.A * lengths)) / length,
            "length": length, "tip_mass": float(np.sum(s.masses))}
