"""Structures whose nodes follow a robot's links (``kind: robot``, docs/method.md §6.3–6.4).

Schema (see :mod:`pipeline.fe.structure` for the shared keys and ``configs/structure/t3r3.yaml``):
``nodes: {name: {link: i, point: [x, y, z]}}`` — the point in link i's frame (link 0 = base);
members carry ``link`` (default: the link both end nodes share), in whose frame the member is
rigid: its end nodes are expressed in that link's frame (they must be fixed in it, e.g. on the
joint axis between two links — checked at two configurations) and its interior nodes are
interpolated there, so every node is a material point (link, point) of the robot. Mass offsets,
mass inertias and members' ``ref_point`` are in the frame of the node's / member's link.

:func:`place` turns a robot structure and a configuration q into world geometry.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError, ModelError
from ..robot import kinematics as kin
from ..robot.model import RobotModel
from ..schema import parse
from .coupling import CouplingSpec, resolve_couplings
from .structure import (Structure, check_connected, check_lengths, check_references,
                        element_properties, masses_of, materials_of, members_of, mesh_members,
                        reference_point, sections_of, supports_of, tip_index)
from .structure_spec import RobotStructureSpec

_RIGID_TOL = 1e-9


@dataclass
class Geometry:
    """World geometry of a structure at one configuration.

    Attributes:
        nodes: (n_nodes, 3) m; ref_points: (n_el, 3) world reference points;
        mass_offsets: (k, 3) world offsets; mass_inertia: (k, 3, 3) world inertia tensors;
        frames: (n_links, 4, 4) link poses (robots) or ``None``.
    """

    nodes: np.ndarray
    ref_points: np.ndarray
    mass_offsets: np.ndarray
    mass_inertia: np.ndarray
    frames: np.ndarray | None = None


def _probe_configurations(robot: RobotModel) -> np.ndarray:
    """Two distinct configurations inside the limits used to check rigid attachments."""
    lo = np.where(np.isfinite(robot.lower), robot.lower, -np.pi)
    hi = np.where(np.isfinite(robot.upper), robot.upper, np.pi)
    return np.array([lo + 0.37 * (hi - lo), lo + 0.71 * (hi - lo)])


def _in_link(frames: np.ndarray, from_link: int, point: np.ndarray, to_link: int) -> np.ndarray:
    """Coordinates in link ``to_link`` of ``point`` fixed in link ``from_link``."""
    world = frames[from_link, :3, :3] @ point + frames[from_link, :3, 3]
    return frames[to_link, :3, :3].T @ (world - frames[to_link, :3, 3])


def robot_structure_from_config(cfg: Mapping | RobotStructureSpec, robot: RobotModel,
                                couplings: tuple[CouplingSpec, ...] = (),
                                max_dofs: int | None = None) -> Structure:
    """Build a ``kind: robot`` structure for ``robot`` from its config or its parsed
    :class:`~pipeline.fe.structure_spec.RobotStructureSpec`; raises ConfigError/ModelError.

    ``couplings`` (from :mod:`pipeline.fe.generated`) couple named nodes; with couplings the
    member list may be empty (rigid links: every node follows a master node). A mesh above
    ``max_dofs`` DOF is refused before it is built.
    """
    spec = cfg if isinstance(cfg, RobotStructureSpec) else \
        parse(RobotStructureSpec, cfg, "structure")
    named = list(spec.nodes)
    for name, node in spec.nodes.items():
        if node.link > robot.n:
            raise ConfigError(f"structure.nodes.{name}.link: must be an integer 0…{robot.n} "
                              f"(0 = base) for robot {robot.name!r}, got {node.link!r}.")
    links = [node.link for node in spec.nodes.values()]
    points = [node.point for node in spec.nodes.values()]
    members = []
    if spec.members or not couplings:
        if not spec.members:
            raise ConfigError("structure.members: give a list of members "
                              "{from, to, section, material, n_elements}.")
        members = members_of(spec.members, spec.refine, named, sections_of(spec.sections),
                             materials_of(spec.materials))
    index = {n: i for i, n in enumerate(named)}
    probes = [kin.link_frames(robot, kin.make_data(robot), q) for q in _probe_configurations(robot)]
    ends = []
    for m in members:
        a, b = index[m.start], index[m.end]
        if m.link is None:
            if links[a] != links[b]:
                raise ModelError(f"structure member {m.name!r} joins nodes on links {links[a]} and "
                                 f"{links[b]}; give the link it belongs to with 'link:'.")
            m.link = links[a]
        if not 0 <= m.link <= robot.n:
            raise ConfigError(f"structure member {m.name!r}: link must be 0…{robot.n}, got {m.link}.")
        pa, pb = [], []
        for node, out in ((a, pa), (b, pb)):
            for frames in probes:
                out.append(_in_link(frames, links[node], points[node], m.link))
            if np.linalg.norm(out[0] - out[1]) > _RIGID_TOL * max(1.0, np.linalg.norm(out[0])):
                raise ModelError(f"structure member {m.name!r} (link {m.link}): its end node "
                                 f"{named[node]!r} on link {links[node]} moves relative to link "
                                 f"{m.link}; put shared nodes on the joint axis or attach them "
                                 f"to link {m.link}.")
        ends.append((pa[0], pb[0]))
    names, elements, origin = mesh_members(members, named, max_dofs)
    node_links, node_points = [], []
    for a, b, f, mi in origin:
        if mi < 0:
            node_links.append(links[a])
            node_points.append(points[a])
        else:
            pa, pb = ends[mi]
            node_links.append(members[mi].link)
            node_points.append(pa + f * (pb - pa))
    props = element_properties(members)
    if members:
        p1, p2 = [], []
        for m, (pa, pb) in zip(members, ends):
            frac = np.arange(m.n_elements + 1)[:, None] / m.n_elements
            chain = pa + frac * (pb - pa)
            p1.append(chain[:-1])
            p2.append(chain[1:])
        check_lengths(np.concatenate(p1), np.concatenate(p2), props["element_member"], members)
    all_index = {n: i for i, n in enumerate(names)}
    resolved = resolve_couplings(couplings, all_index)
    check_connected(names, elements, [i for c in resolved for i in (c.slave, c.master)])
    P = reference_point(spec)
    reps = [m.n_elements for m in members]
    refs = np.repeat(np.array([P if m.ref_point is None else m.ref_point for m in members]),
                     reps, axis=0).reshape(-1, 3)
    ref_links = np.repeat([-1 if m.ref_point is None else m.link for m in members], reps)
    check_references(spec, named, names)
    mass_nodes, masses, offsets, inertia, mass_links = masses_of(spec.masses, all_index)
    node_links = np.array(node_links, dtype=int)
    mass_links = np.where(mass_links < 0, node_links[mass_nodes], mass_links)
    if np.any(mass_links > robot.n):
        raise ConfigError(f"structure.masses[].link: must be 0…{robot.n}, got {mass_links.max()}.")
    tip = tip_index(spec, names, members) if members or spec.tip is not None else len(names) - 1
    return Structure(name=spec.name or robot.name, node_names=tuple(names),
                     elements=elements, member_names=tuple(m.name for m in members),
                     ref_points=refs, ref_links=np.asarray(ref_links, int), mass_nodes=mass_nodes,
                     masses=masses, mass_offsets=offsets, mass_inertia=inertia,
                     fixed=supports_of(spec.supports, all_index),
                     tip_node=tip, node_links=node_links,
                     node_points=np.array(node_points, float).reshape(-1, 3), robot=robot,
                     mass_links=mass_links, couplings=resolved, **props)


def _to_world(frames: np.ndarray, links: np.ndarray, points: np.ndarray) -> np.ndarray:
    """World positions (k, 3) of points (k, 3) fixed in links (k,)."""
    R, o = frames[links, :3, :3], frames[links, :3, 3]
    return np.einsum("kij,kj->ki", R, points) + o


def place(structure: Structure, q: np.ndarray | None = None,
          data: kin.KinematicsData | None = None) -> Geometry:
    """World :class:`Geometry` of ``structure`` at configuration ``q`` (n,) (ignored for frames).

    Raises:
        ConfigError: a robot structure without q, or q of the wrong shape.
    """
    s = structure
    if s.robot is None:
        return Geometry(s.nodes, s.ref_points, s.mass_offsets, s.mass_inertia)
    if q is None:
        raise ConfigError(f"structure {s.name!r} follows robot {s.robot.name!r}: a configuration "
                          "q is needed to place its nodes.")
    q = np.asarray(q, float)
    if q.shape != (s.robot.n,):
        raise ConfigError(f"q must have shape ({s.robot.n},) for robot {s.robot.name!r}, got {q.shape}.")
    frames = kin.link_frames(s.robot, data or kin.make_data(s.robot), q)
    nodes = _to_world(frames, s.node_links, s.node_points)
    refs = s.ref_points.copy()
    in_link = s.ref_links >= 0
    if np.any(in_link):
        refs[in_link] = _to_world(frames, s.ref_links[in_link], s.ref_points[in_link])
    links = s.node_links[s.mass_nodes] if s.mass_links is None else s.mass_links
    R = frames[links, :3, :3]
    offsets = np.einsum("kij,kj->ki", R, s.mass_offsets)
    inertia = np.einsum("kij,kjl,kml->kim", R, s.mass_inertia, R)
    return Geometry(nodes, refs, offsets, inertia, frames)
