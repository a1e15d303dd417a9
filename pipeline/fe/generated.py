"""Generated link structures of any robot (``kind: generated``): DH or URDF → beam skeleton.

The skeleton follows the kinematic model. Every link i (0 = base … n) is a polyline of points
fixed in link i's frame:

- DH, standard: from joint i's axis point o_{i-1} along z_{i-1} by d_i (corner ``c<i>``), then
  along x_i by a_i to o_i, the point of joint i+1;
- DH, modified (Craig): from joint i's axis point Q_i along z_i by d_i to o_i (corner ``c<i>``),
  then along x_i by a_i (row i+1) to Q_{i+1};
- URDF (Pinocchio): from joint i's origin straight to joint i+1's origin (the joint-origin
  translation); the base link from the world origin to joint 1;
- link n ends at the tool point (``robot.tool``).

Zero-length segments are dropped and coincident points of a link merged (one node, the first
name; ``base`` and ``tool`` win). Named points: ``base``, ``j<i>`` (joint i, on link i−1),
``j<i>_out`` (joint i's point on link i when the joint is not one rigid node: compliant joints,
prismatic joints), ``c<i>`` (DH corners) and ``tool``; a merged name stays valid as an alias.
Each straight segment is one member ``link<i>_<k>`` meshed by ``n_elements`` or
``element_length``; interior nodes are ``<member>.<k>``.

Joints: a rigid revolute joint is one shared node on its axis. A compliant joint
(``joint_stiffness[i]``, N·m/rad for R, N/m for P) couples ``j<i>_out`` to ``j<i>`` by one joint
coordinate with that spring (:mod:`pipeline.fe.coupling`); ``joint_stiffness_other[i]`` adds
springs in the other directions of the joint frame (z = joint axis). A prismatic joint's travel
is a rigid, massless connection from the guide point on link i−1 to the slide point on link i
(its compliance is the joint's axial spring). ``rigid_links: true`` drops the beams: every node
of a link follows the link's first node rigidly, so only the joint springs deform and the mass
model is that of the rigid robot (Pinocchio's, with the inertials below); extra ``members`` are
dropped then and extra ``nodes`` follow their link.

Masses: the robot's own inertials (URDF; ``inertials: auto``) or ``link_masses`` (DH robots;
mass, centre ``com`` and ``inertia`` about it, in the link's frame) become rigid lumped masses on
an offset from the link's nearest node with the full 3×3 tensor; ``motor_masses`` (kg per joint)
sit at the joint points on link i−1; ``payload`` {mass, offset, inertia} in the tool frame.
A link's mass is counted once: with ``beam_mass: split`` (the default) a link that has its own
inertial (a URDF inertial or a ``link_masses`` entry with mass > 0 — the whole link's mass)
shares it between its beams and a lumped rest with the link's exact mass, centre and inertia
(:mod:`pipeline.fe.link_inertia`); the beams of the other links carry their material's mass.
``beam_mass: added``: every beam's mass comes on top of the inertials.
Extra ``nodes``, ``members`` and ``masses`` in the ``kind: robot`` format may name the
generated nodes (e.g. the T3R3's rear extension).

Config (``configs/structure/generated.yaml``; every key optional)::

    kind: generated
    materials: {steel: {E: 2.0e11, rho: 7800, nu: 0.3}}
    sections: {tube: {shape: hollow_circle, outer: 0.1, inner: 0.09}}
    links:                             # link<i> or default: {section, material,
      default: {section: tube, material: steel, element_length: 0.1}   # n_elements | element_length}
    joint_stiffness: [k1, …, kn]       # null entries / null list = rigid joints; ``stated``:
                                       # the preset's stated_joint_stiffness
    joint_stiffness_other: null        # per joint null or [tx, ty, tz, rx, ry, rz]
    rigid_links: false
    inertials: auto                    # auto | none
    link_masses: {link2: {mass: 10, com: [-0.5, 0, 0], inertia: [0.1, 1, 1]}}
    motor_masses: null                 # [m1, …, mn] kg
    payload: {mass: 5, offset: [0, 0, 0.05], inertia: [0.01, 0.01, 0.01]}
    beam_mass: split                   # split | added (see below)
    reference_point: null              # null: per member, fixed in its link (see below)
    supports: {base: all}
    presets: {<robot name>: {…the same keys…}}

``presets`` hold per-robot values (the built-in models); the effective config is
``presets.default`` ← ``presets.<robot name>`` ← the top-level keys that are not null. A
member's section axes come from a reference point fixed in its link (its start plus the link
axis least aligned with it) unless ``reference_point`` (world) is given, so a rigid rotation of
the base rotates the whole model.
"""

from __future__ import annotations

import functools
import logging
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields, make_dataclass, replace
from typing import Any, Literal

import numpy as np

from ..errors import ConfigError
from ..robot import kinematics as kin
from ..robot.model import RobotModel
from ..schema import at_least, greater_than, parse, unparse
from .coupling import CouplingSpec
from .link_inertia import about_origin, beam_inertias, split_inertial
from .robot_structure import robot_structure_from_config
from .structure import Structure
from .structure_spec import (UNSUPPORTED_KEYS, Coordinates, Inertia, MassEntry, MemberEntry,
                             Point3, RobotNode)

log = logging.getLogger("flexarm")
#: unit of a joint spring
STIFFNESS = "N·m/rad for R joints, N/m for P; translations N/m, rotations N·m/rad"
_MERGE_TOL = 1e-9
_PRIORITY = ("base", "tool")
_DEFAULT_LINK = {"section": "default", "material": "steel", "element_length": 0.25}
_DEFAULTS = {"materials": {"steel": {"E": 2.0e11, "rho": 7800.0, "nu": 0.3}},
             "sections": {"default": {"shape": "hollow_circle", "outer": 0.1, "inner": 0.08}},
             "links": {"default": _DEFAULT_LINK}, "rigid_links": False, "inertials": "auto",
             "beam_mass": "split", "supports": {"base": "all"}, "refine": 1}


@dataclass(frozen=True)
class LinkMesh:
    """Section, material and mesh of a link's beams (``links.link<i>`` over ``links.default``):
    ``n_elements`` per straight segment, else segments of at most ``element_length`` m."""

    section: str = "default"
    material: str = "steel"
    n_elements: int | None = field(default=None, metadata=at_least(1))
    element_length: float | None = field(default=None, metadata=greater_than(0.0, finite=True))


@dataclass(frozen=True)
class LinkMass:
    """A link's mass (kg), centre ``com`` (m) and ``inertia`` about it (kg·m², 3 principal
    values or 3×3), in the link's frame."""

    mass: float = field(metadata=at_least(0.0, finite=True, unit="kg"))
    com: Coordinates = field(default_factory=lambda: np.zeros(3))
    inertia: Inertia = field(default_factory=lambda: np.zeros((3, 3)))


@dataclass(frozen=True)
class Payload:
    """A payload in the tool frame: mass (kg), centre ``offset`` (m), ``inertia`` about it."""

    mass: float = field(metadata=greater_than(0.0, finite=True, unit="kg"))
    offset: Coordinates = field(default_factory=lambda: np.zeros(3))
    inertia: Inertia = field(default_factory=lambda: np.zeros((3, 3)))


@dataclass(frozen=True)
class GeneratedSpec:
    """The effective ``kind: generated`` config (see the module docstring), checked once.

    Vectors, tensors and the per-joint lists are checked against the robot where they are read
    (their sizes depend on it); ``materials``, ``sections``, extra ``nodes``, ``members`` and
    ``masses`` by the ``kind: robot`` builder they are handed to.
    """

    name: str | None = None
    kind: str = "generated"
    materials: dict[str, Any] = field(default_factory=dict)
    sections: dict[str, Any] = field(default_factory=dict)
    links: dict[str, dict[str, Any]] = field(default_factory=dict)
    joint_stiffness: Literal["stated"] | tuple[float | None, ...] | None = field(
        default=None, metadata=greater_than(0.0, True, STIFFNESS))   # null entries: rigid
    stated_joint_stiffness: tuple[float | None, ...] | None = field(
        default=None, metadata=greater_than(0.0, True, STIFFNESS))
    joint_stiffness_other: tuple[tuple[float | None, ...] | None, ...] | None = field(
        default=None, metadata=greater_than(0.0, True, STIFFNESS))   # per joint [tx … rz]
    rigid_links: bool = False
    inertials: Literal["auto", "none"] = "auto"
    link_masses: dict[str, LinkMass] = field(default_factory=dict)
    motor_masses: tuple[float | None, ...] | None = field(default=None,
                                                          metadata=at_least(0.0, finite=True))
    payload: Payload | None = None
    beam_mass: Literal["split", "added"] = "split"
    reference_point: Point3 | None = None   # world point (m); null: per member, in its link
    supports: dict[str, Any] = field(default_factory=dict)
    refine: int = field(default=1, metadata=at_least(1))
    nodes: dict[str, RobotNode] = field(default_factory=dict)     # extra nodes, members and
    members: tuple[MemberEntry, ...] = ()                           # masses in the kind: robot
    masses: tuple[MassEntry, ...] = ()                              # format
    tip: str | None = None
    presets: Any = None


#: the keys of a generated structure (top level and each preset)
GENERATED_KEYS = tuple(f.name for f in fields(GeneratedSpec))


#: keys whose entries are merged by name across the layers (``links`` entries key by key)
_MERGED = ("materials", "sections", "links", "link_masses")


def _layer(node: Any, where: str) -> dict[str, Any]:
    """The non-null keys of one layer (the top level or a preset), checked by the schema."""
    if node is None:
        return {}
    if not isinstance(node, Mapping):
        raise ConfigError(f"{where}: expected a mapping of structure keys, got {node!r}.")
    layer = {k: v for k, v in node.items() if v is not None and k != "presets"}
    parse(GeneratedSpec, layer, where)
    return layer


def effective_config(cfg: Mapping, robot_name: str) -> dict[str, Any]:
    """Merge built-in defaults ← ``presets.default`` ← ``presets.<robot>`` ← non-null keys;
    every layer is checked by the schema (:class:`GeneratedSpec`) under its own key path."""
    top = _layer(cfg, "structure")
    presets = cfg.get("presets") or {}
    if not isinstance(presets, Mapping):
        raise ConfigError("structure.presets: expected a mapping robot name: {keys}.")
    own = robot_name if robot_name in presets else robot_name.removesuffix("_robot")
    layers = [_layer(presets.get("default"), "structure.presets.default"),
              _layer(presets.get(own), f"structure.presets.{own}"), top]
    out: dict[str, Any] = {k: (dict(v) if isinstance(v, Mapping) else v) for k, v in _DEFAULTS.items()}
    for layer in layers:
        for k, v in layer.items():
            if k not in _MERGED:
                out[k] = v
                continue
            merged = dict(out.get(k) or {})
            for name, spec in v.items():
                merged[str(name)] = {**merged[name], **spec} if k == "links" and name in merged \
                    else spec
            out[k] = merged
    return out


@dataclass
class _Point:
    name: str
    link: int
    point: np.ndarray


@dataclass
class Skeleton:
    """Polylines per link (lists of named points in the link's frame) and joint data.

    Attributes:
        links: n+1 lists of (name, (3,) point) in link i's frame, in order along the link.
        axes: (n, 3) joint axes in the frame of the joint's distal link i.
        proximal: n names of the joint points on link i−1 (``j<i>``).
        prismatic: (n,) bool.
    """

    links: list[list[tuple[str, np.ndarray]]]
    axes: np.ndarray
    proximal: list[str]
    prismatic: np.ndarray
    aliases: dict[str, str] = field(default_factory=dict)


def _dh_polylines(robot: RobotModel) -> list[list[tuple[str, np.ndarray]]]:
    dh, n = robot.dh, robot.n
    out: list[list[tuple[str, np.ndarray]]] = [[("base", np.zeros(3))]]
    if dh.convention == "standard":
        out[0].append(("j1", np.zeros(3)))
        for i in range(n):
            a, d, al = dh.a[i], dh.d[i], dh.alpha[i]
            rx = np.array([[1, 0, 0], [0, np.cos(al), -np.sin(al)], [0, np.sin(al), np.cos(al)]])
            corner = np.array([-a, 0.0, 0.0])
            pts = [] if dh.joint_types[i] == "P" else [(f"j{i + 1}_out", rx.T @ np.array([-a, 0.0, -d]))]
            pts += [(f"c{i + 1}" if pts else f"j{i + 1}_out", corner), (f"j{i + 2}", np.zeros(3))]
            out.append(pts)
    else:
        out[0].append(("j1", np.array([dh.a[0], 0.0, 0.0])))
        for i in range(n):
            a_next = dh.a[i + 1] if i + 1 < n else 0.0
            pts = [] if dh.joint_types[i] == "P" else [(f"j{i + 1}_out", np.array([0.0, 0.0, -dh.d[i]]))]
            pts += [(f"c{i + 1}" if pts else f"j{i + 1}_out", np.zeros(3)),
                    (f"j{i + 2}", np.array([a_next, 0.0, 0.0]))]
            out.append(pts)
    out[-1][-1] = ("tool", robot.tool[:3, 3].copy())
    if np.linalg.norm(robot.tool[:3, 3]) > 0:      # link n: … o_n, then the tool point
        out[-1].insert(len(out[-1]) - 1, (f"j{n + 1}", np.zeros(3)))
    return out


def _urdf_polylines(robot: RobotModel) -> list[list[tuple[str, np.ndarray]]]:
    model, n = robot.pin_model, robot.n
    out = [[("base", np.zeros(3)), ("j1", np.array(model.jointPlacements[1].translation))]]
    for i in range(1, n + 1):
        end = (f"j{i + 1}", np.array(model.jointPlacements[i + 1].translation)) if i < n else \
            ("tool", robot.tool[:3, 3].copy())
        out.append([(f"j{i}_out", np.zeros(3)), end])
    return out


def joint_axes(robot: RobotModel) -> np.ndarray:
    """(n, 3) unit axis of every joint in the frame of its distal link (constant)."""
    q = np.zeros(robot.n)
    q = np.clip(q, robot.lower, robot.upper)
    data = kin.make_data(robot)
    frames = kin.link_frames(robot, data, q)
    J = kin.point_jacobian(robot, data, q, robot.n, np.zeros(3))
    axes = np.where(robot.revolute[:, None], J[3:].T, J[:3].T)
    return np.einsum("kji,kj->ki", frames[1:, :3, :3], axes)


def skeleton(robot: RobotModel) -> Skeleton:
    """The link polylines of ``robot`` (DH table if it has one, else its Pinocchio model)."""
    lines = _dh_polylines(robot) if robot.dh is not None else _urdf_polylines(robot)
    return Skeleton(lines, joint_axes(robot), [f"j{i + 1}" for i in range(robot.n)],
                    ~robot.revolute)


def _per_joint(raw: Sequence[Any] | None, n: int, key: str, width: int | None = None
               ) -> list[Any]:
    """A per-joint list (entries null = rigid) of springs (> 0, checked by the schema) or of
    ``width``-vectors of springs (null entries: rigid directions, NaN here)."""
    if raw is None:
        return [None] * n
    if len(raw) != n:
        raise ConfigError(f"structure.{key}: expected {n} entries (one per joint, null = rigid), "
                          f"got {list(raw)!r}.")
    out = []
    for i, v in enumerate(raw):
        if v is not None and width is not None:
            if len(v) != width:
                raise ConfigError(f"structure.{key}[{i}]: expected {width} stiffnesses (null = "
                                  f"rigid), got {list(v)!r}.")
            v = np.array([np.nan if x is None else x for x in v])
        out.append(v)
    return out


def _joint_frame(axis: np.ndarray) -> np.ndarray:
    """(3, 3) columns x, y, z with z = axis (unit), x ⟂ z deterministic."""
    z = axis / np.linalg.norm(axis)
    x = np.cross(np.eye(3)[int(np.argmin(np.abs(z)))], z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def _joint_directions(axis: np.ndarray, prismatic: bool, k_axis: float | None,
                      other: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    """Directions (m, 6) and stiffnesses (m,) of a joint's compliant coordinates."""
    F = _joint_frame(axis)
    dirs, ks = [], []
    for j in range(6):
        rot, col = j >= 3, j % 3
        is_axis = col == 2 and rot != prismatic
        k = k_axis if is_axis else (None if other is None or not np.isfinite(other[j]) else other[j])
        if k is None:
            continue
        d = np.zeros(6)
        d[3 * rot:3 * rot + 3] = F[:, col]
        dirs.append(d)
        ks.append(float(k))
    return np.array(dirs).reshape(-1, 6), np.array(ks)


def _merge(points: list[tuple[str, np.ndarray]], scale: float, locked: set[str]
           ) -> tuple[list[tuple[str, np.ndarray]], dict[str, str]]:
    """Coincident points of one link → one point (priority names win over names not in
    ``locked``, the nodes of earlier links); returns the aliases."""
    kept: list[tuple[str, np.ndarray]] = []
    aliases: dict[str, str] = {}
    for name, p in points:
        hit = next((k for k, (_, q) in enumerate(kept)
                    if np.linalg.norm(p - q) <= _MERGE_TOL * scale), None)
        if hit is None:
            kept.append((name, p))
        elif name in _PRIORITY and kept[hit][0] not in _PRIORITY and kept[hit][0] not in locked:
            aliases[kept[hit][0]] = name
            kept[hit] = (name, kept[hit][1])
        else:
            aliases[name] = kept[hit][0]
    return kept, aliases


def _resolve(name: str, aliases: Mapping[str, str]) -> str:
    seen = set()
    while name in aliases and name not in seen:
        seen.add(name)
        name = aliases[name]
    return name


@functools.lru_cache(maxsize=None)
def links_schema(n: int) -> type:
    """The schema of ``links`` for a robot of ``n`` joints: keys ``default`` and ``link0`` …
    ``link<n>``, each a partial :class:`LinkMesh` mapping (merged key by key over ``default``,
    then parsed as a :class:`LinkMesh` under its link's key path)."""
    names = ["default", *(f"link{k}" for k in range(n + 1))]
    return make_dataclass(f"Links{n}", [(k, dict[str, Any], field(default_factory=dict))
                                        for k in names], frozen=True)


def _link_spec(spec: GeneratedSpec, i: int, n: int) -> LinkMesh:
    """Section, material and mesh of link i (``links.link<i>`` over ``links.default``)."""
    links = parse(links_schema(n), spec.links, "structure.links")
    # ``default`` checked under its own key path first: a bad value there is named where it is
    parse(LinkMesh, {**_DEFAULT_LINK, **links.default}, "structure.links.default")
    merged = {**_DEFAULT_LINK, **links.default, **getattr(links, f"link{i}")}
    return parse(LinkMesh, merged, f"structure.links.link{i}")


def _n_elements(mesh: LinkMesh, length: float, key: str) -> int:
    """Elements of a segment of ``length`` m: ``n_elements``, else length / ``element_length``
    rounded up (counted, not meshed: the mesh size is checked before any node is made)."""
    if mesh.n_elements is not None:
        return mesh.n_elements
    h = mesh.element_length
    if h is None:
        raise ConfigError(f"{key}: give n_elements (per straight segment) or element_length (m).")
    count = length / h
    if not count < 1e15:
        raise ConfigError(f"{key}.element_length: {h!r} m gives {count:.3g} elements on a "
                          f"{length:.4g} m segment; give a length of the order of the section.")
    return max(1, int(np.ceil(count - 1e-9)))


def _link_members(line: Sequence[tuple[str, np.ndarray]], i: int, mesh: LinkMesh,
                  own_ref_points: bool) -> list[dict[str, Any]]:
    """The ``kind: robot`` members of link i's polyline ``line`` (one per straight segment);
    with ``own_ref_points`` each member's section axes come from a point fixed in its link (its
    start plus the link axis least aligned with it)."""
    out = []
    for k in range(len(line) - 1):
        (a, pa), (b, pb) = line[k], line[k + 1]
        L = float(np.linalg.norm(pb - pa))
        m = {"name": f"link{i}_{k + 1}", "from": a, "to": b, "link": i,
             "section": mesh.section, "material": mesh.material,
             "n_elements": _n_elements(mesh, L, f"structure.links.link{i}")}
        if own_ref_points:
            m["ref_point"] = (pa + np.eye(3)[int(np.argmin(np.abs((pb - pa) / L)))]).tolist()
        out.append(m)
    return out


def _inertials(robot: RobotModel, spec: GeneratedSpec
               ) -> list[tuple[int, float, np.ndarray, np.ndarray]]:
    """(link, mass kg, centre (3,) and inertia about it (3, 3), in the link's frame)."""
    out = []
    if spec.inertials == "auto":
        model = robot.pin_model
        for i in range(1, robot.n + 1):
            Y = model.inertias[i]
            if Y.mass <= 0:
                continue
            P = model.frames[robot.link_frame_ids[i]].placement   # link frame in joint frame
            R, t = P.rotation, P.translation
            out.append((i, float(Y.mass), R.T @ (Y.lever - t), R.T @ Y.inertia @ R))
    links = {f"link{i}": i for i in range(1, robot.n + 1)}
    for name, m in spec.link_masses.items():
        key = f"structure.link_masses.{name}"
        if name not in links:
            raise ConfigError(f"{key}: name a moving link link1…link{robot.n}.")
        out.append((links[name], m.mass, m.com, m.inertia))
    return out


def generated_structure_from_config(cfg: Mapping, robot: RobotModel,
                                    max_dofs: int | None = None) -> Structure:
    """Build the generated structure of ``robot`` (see the module docstring); a mesh above
    ``max_dofs`` DOF (6 per node) is refused before it is built.

    Raises:
        ConfigError: unknown keys, bad values (naming the key); ModelError: an inconsistent
        model (e.g. no flexible element and no joint spring).
    """
    spec = parse(GeneratedSpec, effective_config(cfg, robot.name), "structure")
    n = robot.n
    sk = skeleton(robot)
    k_raw = spec.joint_stiffness
    if k_raw == "stated":
        k_raw = spec.stated_joint_stiffness
        if k_raw is None:
            raise ConfigError(f"structure.joint_stiffness=stated: robot {robot.name!r} has no "
                              "stated_joint_stiffness in its preset; give [k1, …, kn].")
    k_axis = _per_joint(k_raw, n, "joint_stiffness")
    k_other = _per_joint(spec.joint_stiffness_other, n, "joint_stiffness_other", 6)
    rigid_links = spec.rigid_links
    scale = max(1.0, max(np.linalg.norm(p) for line in sk.links for _, p in line))
    # joints that stay one shared node: rigid revolute joints
    shared = [not sk.prismatic[i] and k_axis[i] is None and k_other[i] is None for i in range(n)]
    aliases: dict[str, str] = {}
    lines: list[list[tuple[str, np.ndarray]]] = []
    for i, line in enumerate(sk.links):
        pts = list(line)
        if i >= 1 and shared[i - 1]:
            proximal = _resolve(sk.proximal[i - 1], aliases)
            aliases[pts[0][0]] = proximal
            pts[0] = (proximal, pts[0][1])
        kept, al = _merge(pts, scale, {name for line_ in lines for name, _ in line_})
        aliases.update(al)
        lines.append(kept)
    nodes: dict[str, dict[str, Any]] = {}
    for i, line in enumerate(lines):
        for name, p in line:
            if name not in nodes:
                nodes[name] = {"link": i, "point": p.tolist()}
    members: list[dict[str, Any]] = []
    couplings: list[CouplingSpec] = []
    P_world = spec.reference_point
    if not rigid_links:
        members = [m for i, line in enumerate(lines)
                   for m in _link_members(line, i, _link_spec(spec, i, n), P_world is None)]
    else:
        for i, line in enumerate(lines):
            master = line[0][0]
            for name, _ in line[1:]:
                if name != master and _resolve(name, aliases) == name and \
                        nodes[name]["link"] == i:
                    couplings.append(CouplingSpec(name, master, i, np.zeros((0, 6)), np.zeros(0),
                                                  f"link{i}"))
    for i in range(n):
        if shared[i]:
            continue
        dirs, ks = _joint_directions(sk.axes[i], bool(sk.prismatic[i]), k_axis[i], k_other[i])
        slave, master = lines[i + 1][0][0], _resolve(sk.proximal[i], aliases)
        couplings.append(CouplingSpec(slave, master, i + 1, dirs, ks, f"joint{i + 1}"))
    inertials = _inertials(robot, spec)
    masses = _lumped_masses(robot, spec, lines, aliases, sk, inertials)
    if rigid_links and not masses and not spec.masses:
        raise ConfigError(f"structure.rigid_links=true: robot {robot.name!r} has no masses "
                          "(massless rigid links); give its inertials (URDF), "
                          "structure.link_masses, motor_masses or a payload.")
    extra_nodes = unparse(spec.nodes)
    clash = sorted(set(extra_nodes) & (set(nodes) | set(aliases)))
    if clash:
        raise ConfigError(f"structure.nodes: {clash} are generated node names; choose others.")
    nodes.update(extra_nodes)
    if rigid_links:                     # extra nodes follow their link's first node rigidly
        for name, node in spec.nodes.items():
            if node.link > n:
                raise ConfigError(f"structure.nodes.{name}.link: an integer 0…{n}, got "
                                  f"{node.link!r}.")
            couplings.append(CouplingSpec(name, lines[node.link][0][0], node.link,
                                          np.zeros((0, 6)), np.zeros(0), f"link{node.link}"))

    def ref(name: Any) -> Any:
        return _resolve(str(name), aliases)

    extra_members = [{**m, **{e: ref(m[e]) for e in ("from", "to") if m[e] is not None}}
                     for m in unparse(() if rigid_links else spec.members)]
    extra_masses = [{**m, "node": ref(m["node"])} for m in unparse(spec.masses)]
    out = {"name": spec.name or f"generated_{robot.name}", "kind": "robot",
           "materials": spec.materials, "sections": spec.sections, "nodes": nodes,
           "members": members + extra_members, "masses": masses + extra_masses,
           "supports": {ref(k): v for k, v in spec.supports.items()},
           "tip": ref(spec.tip or "tool"), "refine": spec.refine}
    if P_world is not None:
        out["reference_point"] = P_world
    if not out["members"] and not any(c.stiffness.size for c in couplings):
        raise ConfigError("structure: rigid_links=true with rigid joints leaves nothing "
                          "flexible; give structure.joint_stiffness=[k1, …, kn] (N·m/rad, N/m).")
    structure = robot_structure_from_config(out, robot, tuple(couplings), max_dofs)
    if spec.beam_mass == "added" or rigid_links or not inertials:
        return structure
    shared, materials = _share_with_beams(structure, spec.materials, members, inertials)
    out["materials"] = materials
    out["masses"] = _lumped_masses(robot, spec, lines, aliases, sk, shared) + extra_masses
    return robot_structure_from_config(out, robot, tuple(couplings))


def _share_with_beams(structure: Structure, materials: Mapping[str, Any], members: list[dict],
                      inertials: Sequence[tuple]) -> tuple[list[tuple], dict[str, Any]]:
    """The inertials' links share their mass with their beams (:mod:`pipeline.fe.link_inertia`):
    (the lumped rest of each inertial, the materials with a scaled density per shared link);
    ``members`` get the scaled materials' names."""
    link_of = {m["name"]: m["link"] for m in members}
    element_links = np.array([link_of.get(structure.member_names[k], -1)
                              for k in structure.element_member], dtype=int)
    beams = beam_inertias(structure, element_links)
    materials = dict(materials)
    shared, scales = [], {}
    for link, mass, com, inertia in inertials:
        if link not in beams or mass <= 0.0:
            shared.append((link, mass, com, inertia))
            continue
        part = split_inertial(about_origin(mass, com, inertia), beams[link])
        if part.clipped > 1e-9 * max(1.0, float(np.abs(inertia).max())):
            log.warning("structure: link%d's beams hold more rotational inertia than its "
                        "inertial states; the lumped rest's inertia is clipped by %.3g kg·m²",
                        link, part.clipped)
        shared.append((link, part.mass, part.centre, part.inertia))
        scales[link] = part.scale
    for m in members:
        scale = scales.get(m["link"], 1.0)
        if scale < 1.0:
            name = f"{m['material']}@link{m['link']}"
            base = materials[m["material"]]
            materials[name] = {**base, "rho": float(base["rho"]) * scale}
            m["material"] = name
    return shared, materials


def _nearest(lines: Sequence[Sequence[tuple[str, np.ndarray]]], link: int,
             point: np.ndarray) -> tuple[str, np.ndarray]:
    """The node of link ``link`` nearest to ``point`` (link frame) and the offset to it."""
    name, p = min(lines[link], key=lambda np_: float(np.linalg.norm(point - np_[1])))
    return name, point - p


def _lumped_masses(robot: RobotModel, spec: GeneratedSpec, lines, aliases, sk: Skeleton,
                   inertials: Sequence[tuple]) -> list[dict]:
    """Masses of the inertials (from :func:`_inertials`), motors and payload as ``kind: robot``
    mass entries."""
    out = []
    for link, mass, com, inertia in inertials:
        node, offset = _nearest(lines, link, com)
        out.append({"node": node, "mass": mass, "offset": offset.tolist(),
                    "inertia": inertia.tolist(), "link": link})
    motors = spec.motor_masses
    if motors is not None:
        if len(motors) != robot.n:
            raise ConfigError(f"structure.motor_masses: expected {robot.n} masses (kg, null = "
                              f"none), got {list(motors)!r}.")
        for i, m in enumerate(motors):
            if m:
                out.append({"node": _resolve(sk.proximal[i], aliases), "mass": m})
    payload = spec.payload
    if payload is not None:
        R, t = robot.tool[:3, :3], robot.tool[:3, 3]
        offset, I = payload.offset, payload.inertia
        node, off = _nearest(lines, robot.n, t + R @ offset)
        out.append({"node": node, "mass": payload.mass, "offset": off.tolist(),
                    "inertia": (R @ I @ R.T).tolist(), "link": robot.n})
    return out
