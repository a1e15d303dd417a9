"""Beam structures (any frame of beams) and their config schema.

A :class:`Structure` is the FE description of a frame: nodes, 2-node beam elements with section
and material, lumped masses, supports. Three kinds share one schema (``configs/structure/*.yaml``):

``kind: frame`` — fixed nodes in world coordinates::

    name: cantilever
    kind: frame
    reference_point: [0, 0, 10]        # P of the direction cosines (world, m); default (0,0,10)
    refine: 1                          # multiplies every member's n_elements
    materials:                         # E (Pa), rho (kg/m³), nu (default 0.3) or G (Pa)
      steel: {E: 2.0e11, rho: 7800, nu: 0.3}
    sections:                          # explicit {A, Iy, Iz, J[, Ip]} or a shape with dimensions
      bar: {shape: solid_rectangle, b: 0.05, h: 0.1}   # see pipeline.fe.sections.SHAPES
    nodes:                             # name: [x, y, z] (m)
      root: [0, 0, 0]
      tip: [2, 0, 0]
    members:                           # straight beams meshed into n_elements equal elements
      - {name: beam, from: root, to: tip, section: bar, material: steel, n_elements: 10,
         ref_point: [0, 0, 10]}        # ref_point optional (default: reference_point)
    masses:                            # lumped masses (kg) on translational DOF; optional
      - {node: tip, mass: 5.0, offset: [0, 0, 0.1], inertia: [0.1, 0.1, 0.1]}
    supports:                          # node: all | pinned | [u, v, w, rx, ry, rz] (fixed DOF)
      root: all
    tip: tip                           # node whose u, v, w are reported (default: 'tip' or the
                                       # last member's end)

``kind: robot`` — nodes attached to robot links and positioned by forward kinematics at each q
(see :mod:`pipeline.fe.robot_structure`): ``nodes: {name: {link: i, point: [x, y, z]}}`` with the
point in link i's frame; each member has a ``link`` (default: the link both end nodes share) in
whose frame its interior nodes are fixed; offsets, inertias and ``ref_point`` of members are
then in link frames (``reference_point`` stays a world point).

``kind: lattice`` — a parametric space-frame boom (n_bays, bay_length, width, cells, member
families), expanded into a ``kind: frame`` config; schema in :mod:`pipeline.fe.lattice`.

Nodes are merged by name (a node shared by members is one node). Element masses for loads are
lumped half to each node.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import ConfigError, ModelError
from ..validate import as_float_array, as_positive
from .sections import Section, section_from_config
from .transform import DEFAULT_REFERENCE_POINT

DOF_NAMES = ("u", "v", "w", "rx", "ry", "rz")
_SUPPORT_ALIASES = {"all": DOF_NAMES, "fixed": DOF_NAMES, "clamped": DOF_NAMES,
                    "pinned": DOF_NAMES[:3]}


@dataclass(frozen=True, eq=False)
class Structure:
    """A beam frame ready for assembly.

    Attributes:
        name: structure name.
        node_names: n_nodes names (generated interior nodes are ``<member>.<k>``).
        elements: (n_el, 2) node indices.
        element_member: (n_el,) index into ``member_names``.
        member_names: names of the members.
        E, G, rho, A, Iy, Iz, J, Ip: (n_el,) element properties (SI).
        ref_points: (n_el, 3) reference points P (world, or link frame where ``ref_links`` ≥ 0).
        ref_links: (n_el,) link of each reference point, −1 = world.
        mass_nodes: (k,) node of each lumped mass; masses (k,) kg.
        mass_offsets: (k, 3) offset of each mass from its node (world for frames, node link
            frame for robots), m; mass_inertia (k, 3) principal rotary inertia (kg·m², same axes).
        fixed: (n_nodes, 6) bool, fixed DOF.
        tip_node: node index of the reported tip.
        nodes: (n_nodes, 3) world positions (frames) or ``None`` (robots: from FK at q).
        node_links: (n_nodes,) link of each node (robots) or ``None``.
        node_points: (n_nodes, 3) coordinates in the node's link frame (robots) or ``None``.
        robot: the RobotModel the nodes follow (robots) or ``None``.
    """

    name: str
    node_names: tuple[str, ...]
    elements: np.ndarray
    element_member: np.ndarray
    member_names: tuple[str, ...]
    E: np.ndarray
    G: np.ndarray
    rho: np.ndarray
    A: np.ndarray
    Iy: np.ndarray
    Iz: np.ndarray
    J: np.ndarray
    Ip: np.ndarray
    ref_points: np.ndarray
    ref_links: np.ndarray
    mass_nodes: np.ndarray
    masses: np.ndarray
    mass_offsets: np.ndarray
    mass_inertia: np.ndarray
    fixed: np.ndarray
    tip_node: int
    nodes: np.ndarray | None = None
    node_links: np.ndarray | None = None
    node_points: np.ndarray | None = None
    robot: Any = field(default=None, repr=False)

    @property
    def kind(self) -> str:
        """``"robot"`` when the nodes follow a robot's links, else ``"frame"``."""
        return "robot" if self.robot is not None else "frame"

    @property
    def n_nodes(self) -> int:
        return len(self.node_names)

    @property
    def n_elements(self) -> int:
        return int(self.elements.shape[0])


@dataclass(frozen=True)
class Material:
    """Isotropic material: E (Pa), G (Pa), rho (kg/m³)."""

    E: float
    G: float
    rho: float


@dataclass
class MemberSpec:
    """One parsed member: end node names, section/material names, number of elements."""

    name: str
    start: str
    end: str
    section: Section
    material: Material
    n_elements: int
    ref_point: np.ndarray | None
    link: int | None = None


def _mapping(cfg: Any, key: str) -> Mapping:
    if not isinstance(cfg, Mapping) or not cfg:
        raise ConfigError(f"{key}: expected a non-empty mapping of name: value, got {cfg!r}.")
    return cfg


def parse_materials(cfg: Any) -> dict[str, Material]:
    """``materials`` → name → :class:`Material` (G from ``nu`` = 0.3 unless given)."""
    out = {}
    for name, m in _mapping(cfg, "structure.materials").items():
        key = f"structure.materials.{name}"
        if not isinstance(m, Mapping) or "E" not in m or "rho" not in m:
            raise ConfigError(f"{key}: give E (Pa) and rho (kg/m³), optionally nu or G; got {m!r}.")
        E = as_positive(m["E"], f"{key}.E")
        rho = as_positive(m["rho"], f"{key}.rho")
        if "G" in m:
            G = as_positive(m["G"], f"{key}.G")
        else:
            nu = float(as_float_array(m.get("nu", 0.3), f"{key}.nu", ()))
            if not -1.0 < nu < 0.5:
                raise ConfigError(f"{key}.nu: Poisson's ratio must lie in (-1, 0.5), got {nu}.")
            G = E / (2.0 * (1.0 + nu))
        out[str(name)] = Material(E, G, rho)
    return out


def parse_sections(cfg: Any) -> dict[str, Section]:
    """``sections`` → name → :class:`Section`."""
    return {str(n): section_from_config(s, f"structure.sections.{n}")
            for n, s in _mapping(cfg, "structure.sections").items()}


def parse_members(cfg: Mapping, node_names: Sequence[str], sections: Mapping[str, Section],
                  materials: Mapping[str, Material]) -> list[MemberSpec]:
    """``members`` list → :class:`MemberSpec` list, checking every reference by name."""
    raw = cfg.get("members")
    if not isinstance(raw, Sequence) or isinstance(raw, str) or not raw:
        raise ConfigError("structure.members: give a list of members "
                          "{from, to, section, material, n_elements}.")
    refine = int(as_positive(cfg.get("refine", 1), "structure.refine"))
    known = set(node_names)
    out = []
    for k, m in enumerate(raw):
        key = f"structure.members[{k}]"
        if not isinstance(m, Mapping):
            raise ConfigError(f"{key}: expected a mapping, got {m!r}.")
        name = str(m.get("name", f"member{k}"))
        key = f"{key} ({name})"
        for end in ("from", "to"):
            if end not in m:
                raise ConfigError(f"{key}: missing '{end}' node.")
            if str(m[end]) not in known:
                raise ModelError(f"{key}: unknown node {m[end]!r} in '{end}'; defined nodes are "
                                 f"{sorted(known)}. Add it under structure.nodes or fix the name.")
        if str(m["from"]) == str(m["to"]):
            raise ModelError(f"{key}: starts and ends at the same node {m['from']!r} (zero-length "
                             "member); connect two different nodes.")
        for what, table in (("section", sections), ("material", materials)):
            if what not in m:
                raise ModelError(f"{key}: missing {what}; name one of {sorted(table)} "
                                 f"(structure.{what}s).")
            if str(m[what]) not in table:
                raise ModelError(f"{key}: unknown {what} {m[what]!r}; defined: {sorted(table)}. "
                                 f"Add it under structure.{what}s or fix the name.")
        n_el = m.get("n_elements", 1)
        if not isinstance(n_el, (int, np.integer)) or isinstance(n_el, bool) or n_el < 1:
            raise ConfigError(f"{key}.n_elements: must be an integer >= 1, got {n_el!r}.")
        ref = m.get("ref_point")
        ref = None if ref is None else as_float_array(ref, f"{key}.ref_point", (3,))
        link = m.get("link")
        out.append(MemberSpec(name, str(m["from"]), str(m["to"]), sections[str(m["section"])],
                              materials[str(m["material"])], int(n_el) * refine, ref,
                              None if link is None else int(link)))
    return out


def parse_supports(cfg: Any, node_index: Mapping[str, int]) -> np.ndarray:
    """``supports`` → (n_nodes, 6) bool of fixed DOF."""
    fixed = np.zeros((len(node_index), 6), dtype=bool)
    if cfg is None:
        return fixed
    if not isinstance(cfg, Mapping):
        raise ConfigError("structure.supports: expected node: all | pinned | [u, v, w, rx, ry, rz].")
    for node, dofs in cfg.items():
        key = f"structure.supports.{node}"
        if str(node) not in node_index:
            raise ModelError(f"{key}: unknown node {node!r}; defined nodes are {sorted(node_index)}.")
        names = _SUPPORT_ALIASES.get(dofs, None) if isinstance(dofs, str) else dofs
        if names is None or isinstance(names, str) or not isinstance(names, Sequence):
            raise ConfigError(f"{key}: expected all, pinned or a list of DOF names from "
                              f"{list(DOF_NAMES)}, got {dofs!r}.")
        for d in names:
            if d not in DOF_NAMES:
                raise ConfigError(f"{key}: unknown DOF {d!r}; use {list(DOF_NAMES)}.")
            fixed[node_index[str(node)], DOF_NAMES.index(d)] = True
    return fixed


def parse_masses(cfg: Any, node_index: Mapping[str, int]) -> tuple[np.ndarray, ...]:
    """``masses`` list → (nodes (k,), masses (k,), offsets (k, 3), inertia (k, 3))."""
    raw = cfg or []
    if not isinstance(raw, Sequence) or isinstance(raw, str):
        raise ConfigError("structure.masses: expected a list of {node, mass[, offset, inertia]}.")
    nodes, masses, offsets, inertia = [], [], [], []
    for k, m in enumerate(raw):
        key = f"structure.masses[{k}]"
        if not isinstance(m, Mapping) or "node" not in m or "mass" not in m:
            raise ConfigError(f"{key}: expected {{node, mass[, offset, inertia]}}, got {m!r}.")
        if str(m["node"]) not in node_index:
            raise ModelError(f"{key}: unknown node {m['node']!r}; defined nodes are "
                             f"{sorted(node_index)}.")
        nodes.append(node_index[str(m["node"])])
        masses.append(as_positive(m["mass"], f"{key}.mass"))
        offsets.append(as_float_array(m.get("offset", [0, 0, 0]), f"{key}.offset", (3,)))
        inert = as_float_array(m.get("inertia", [0, 0, 0]), f"{key}.inertia", (3,))
        if np.any(inert < 0):
            raise ConfigError(f"{key}.inertia: principal inertias must be >= 0, got {inert}.")
        inertia.append(inert)
    return (np.array(nodes, dtype=int), np.array(masses, float),
            np.array(offsets, float).reshape(-1, 3), np.array(inertia, float).reshape(-1, 3))


def mesh_members(members: Sequence[MemberSpec], node_names: Sequence[str]
                 ) -> tuple[list[str], np.ndarray, list[tuple[int, int, float, int]]]:
    """Split every member into equal elements, numbering nodes along the members.

    Nodes are numbered in the order the members visit them (start node, interior nodes
    ``<member>.<k>``, end node), which keeps the bandwidth/profile of K and M small.

    Returns the node names, the elements (n_el, 2) and, per node, its origin
    (start named index, end named index, fraction along, member index); a named node has
    (i, i, 0.0, −1).
    """
    names: list[str] = []
    origin: list[tuple[int, int, float, int]] = []
    number: dict[str, int] = {}

    def named(i: int) -> int:
        if node_names[i] not in number:
            number[node_names[i]] = len(names)
            names.append(node_names[i])
            origin.append((i, i, 0.0, -1))
        return number[node_names[i]]

    index = {n: i for i, n in enumerate(node_names)}
    elements = []
    for mi, m in enumerate(members):
        a, b = index[m.start], index[m.end]
        chain = [named(a)]
        for k in range(1, m.n_elements):
            names.append(f"{m.name}.{k}")
            origin.append((a, b, k / m.n_elements, mi))
            chain.append(len(names) - 1)
        chain.append(named(b))
        elements += list(zip(chain[:-1], chain[1:]))
    for i in range(len(node_names)):      # nodes of no member (reported by check_connected)
        named(i)
    return names, np.array(elements, dtype=int).reshape(-1, 2), origin


def element_properties(members: Sequence[MemberSpec]) -> dict[str, np.ndarray]:
    """Per-element arrays E, G, rho, A, Iy, Iz, J, Ip and element_member."""
    reps = [m.n_elements for m in members]
    def rep(values):
        return np.repeat(np.array(values, float), reps)
    return {"E": rep([m.material.E for m in members]), "G": rep([m.material.G for m in members]),
            "rho": rep([m.material.rho for m in members]), "A": rep([m.section.A for m in members]),
            "Iy": rep([m.section.Iy for m in members]), "Iz": rep([m.section.Iz for m in members]),
            "J": rep([m.section.J for m in members]),
            "Ip": rep([m.section.polar for m in members]),
            "element_member": np.repeat(np.arange(len(members)), reps)}


def check_connected(names: Sequence[str], elements: np.ndarray) -> None:
    """Every node must belong to at least one element."""
    used = np.zeros(len(names), dtype=bool)
    used[elements.ravel()] = True
    if not used.all():
        lonely = [names[i] for i in np.nonzero(~used)[0]]
        raise ModelError(f"structure.nodes: {lonely} belong to no member; connect them with a "
                         "member or remove them (a free node makes K singular).")


def check_lengths(p1: np.ndarray, p2: np.ndarray, element_member: np.ndarray,
                  members: Sequence[MemberSpec]) -> None:
    """Raise :class:`ModelError` naming the member of the first zero-length element."""
    lengths = np.linalg.norm(p2 - p1, axis=1)
    if np.any(lengths <= 1e-12):
        k = int(np.argmin(lengths))
        m = members[int(element_member[k])]
        raise ModelError(f"structure: member {m.name!r} ({m.start} -> {m.end}) has zero length "
                         f"(both ends at {p1[k].tolist()}); give its end nodes distinct positions.")


def tip_index(cfg: Mapping, names: Sequence[str], members: Sequence[MemberSpec]) -> int:
    """Index of the tip node (``tip`` key, else a node named 'tip', else the last member's end)."""
    tip = cfg.get("tip")
    if tip is None:
        tip = "tip" if "tip" in names else members[-1].end
    if str(tip) not in names:
        raise ModelError(f"structure.tip: unknown node {tip!r}; defined nodes are {sorted(names)}.")
    return list(names).index(str(tip))


def reference_point(cfg: Mapping) -> np.ndarray:
    """The world reference point P (SPEC default (0, 0, 10))."""
    raw = cfg.get("reference_point")
    return DEFAULT_REFERENCE_POINT.copy() if raw is None else \
        as_float_array(raw, "structure.reference_point", (3,))


def frame_structure_from_config(cfg: Mapping) -> Structure:
    """Build a ``kind: frame`` structure (nodes in world coordinates)."""
    nodes_cfg = _mapping(cfg.get("nodes"), "structure.nodes")
    named = [str(n) for n in nodes_cfg]
    pos = [as_float_array(p, f"structure.nodes.{n}", (3,)) for n, p in nodes_cfg.items()]
    materials, sections = parse_materials(cfg.get("materials")), parse_sections(cfg.get("sections"))
    members = parse_members(cfg, named, sections, materials)
    names, elements, origin = mesh_members(members, named)
    xyz = np.array([pos[a] + f * (pos[b] - pos[a]) for a, b, f, _ in origin])
    check_connected(names, elements)
    props = element_properties(members)
    check_lengths(xyz[elements[:, 0]], xyz[elements[:, 1]], props["element_member"], members)
    P = reference_point(cfg)
    refs = np.repeat(np.array([P if m.ref_point is None else m.ref_point for m in members]),
                     [m.n_elements for m in members], axis=0)
    index = {n: i for i, n in enumerate(names)}
    mass_nodes, masses, offsets, inertia = parse_masses(cfg.get("masses"), index)
    return Structure(name=str(cfg.get("name", "frame")), node_names=tuple(names), elements=elements,
                     member_names=tuple(m.name for m in members), ref_points=refs,
                     ref_links=np.full(len(elements), -1), mass_nodes=mass_nodes, masses=masses,
                     mass_offsets=offsets, mass_inertia=inertia,
                     fixed=parse_supports(cfg.get("supports"), index),
                     tip_node=tip_index(cfg, names, members), nodes=xyz, **props)


def structure_from_config(cfg: Mapping, robot: Any = None) -> Structure:
    """Build a :class:`Structure` from a ``structure`` config (``kind: frame``, ``robot`` or
    ``lattice``).

    Args:
        cfg: the plain mapping of ``configs/structure/<name>.yaml`` (OmegaConf containers are
            converted by the caller or accepted as mappings).
        robot: the :class:`~pipeline.robot.model.RobotModel` the nodes follow (``kind: robot``).
    Raises:
        ConfigError: malformed values; ModelError: inconsistent structure (unknown node,
        section or material, zero-length element, free node …).
    """
    if not isinstance(cfg, Mapping):
        raise ConfigError(f"structure: expected a mapping, got {type(cfg).__name__}.")
    kind = str(cfg.get("kind", "frame"))
    if kind == "frame":
        return frame_structure_from_config(cfg)
    if kind == "robot":
        if robot is None:
            raise ConfigError(f"structure {cfg.get('name', '')!r} is kind: robot; it needs the "
                              "robot model (pass robot=...), or use a kind: frame structure.")
        from .robot_structure import robot_structure_from_config

        return robot_structure_from_config(cfg, robot)
    if kind == "lattice":
        from .lattice import lattice_structure_from_config

        return lattice_structure_from_config(cfg)
    raise ConfigError(f"structure.kind: {kind!r} is not 'frame', 'robot' or 'lattice'.")
