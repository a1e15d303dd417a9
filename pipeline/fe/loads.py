"""Gravity and rigid-body inertia loads on the nodes (docs/method.md §6.5).

Every node carries its lumped mass (half of each adjacent element's ρAL) at the node; added
masses sit at their (optional) offset points. A point p fixed in link i accelerates with
a_p = J_p(q)·q̈ + J̇_p(q, q̇)·q̇; per link we evaluate the point Jacobian and bias acceleration of
the link origin once (:func:`pipeline.robot.kinematics.point_jacobian`,
:func:`~pipeline.robot.kinematics.point_bias_acceleration`) and shift them rigidly to every point
of that link: a_p = a_o + α × r + ω × (ω × r), which equals J_p q̈ + J̇_p q̇ exactly.
The nodal force is m·(g − a_p) (g = −9.81 m/s² along world Z); a mass at an offset r from its
node also gives the moment r × F, and a rotary inertia I gives −(I α + ω × I ω).
"""

from __future__ import annotations

import numpy as np

from ..robot import kinematics as kin
from .assembly import FEModel
from .robot_structure import Geometry

G = 9.81   # m/s²


def link_motion(robot, data: kin.KinematicsData, q: np.ndarray, qd: np.ndarray,
                qdd: np.ndarray, links: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Origin acceleration a_o, angular velocity ω and angular acceleration α of each link.

    Args: links (k,) link indices. Returns three (k, 3) arrays in world axes (SI).
    """
    a_o, w, alpha = (np.zeros((links.size, 3)) for _ in range(3))
    origin = np.zeros(3)
    for j, link in enumerate(links):
        jac = kin.point_jacobian(robot, data, q, int(link), origin)
        bias = kin.point_bias_acceleration(robot, data, q, qd, int(link), origin)
        acc = jac @ qdd + bias
        a_o[j], alpha[j], w[j] = acc[:3], acc[3:], jac[3:] @ qd
    return a_o, w, alpha


def point_accelerations(robot, data: kin.KinematicsData, frames: np.ndarray, q: np.ndarray,
                        qd: np.ndarray, qdd: np.ndarray, links: np.ndarray, points: np.ndarray
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """World accelerations (k, 3) of points (k, 3) fixed in links (k,), plus ω and α (k, 3)."""
    unique, inverse = np.unique(links, return_inverse=True)
    a_o, w, alpha = (v[inverse] for v in link_motion(robot, data, q, qd, qdd, unique))
    r = np.einsum("kij,kj->ki", frames[links, :3, :3], points)
    return a_o + np.cross(alpha, r) + np.cross(w, np.cross(w, r)), w, alpha


def mass_points(s, geo: Geometry) -> tuple[np.ndarray, np.ndarray]:
    """Link (k,) and coordinates (k, 3) in that link's frame of every lumped mass centre."""
    node_links = s.node_links[s.mass_nodes]
    links = node_links if s.mass_links is None else s.mass_links
    points = s.node_points[s.mass_nodes] + s.mass_offsets
    other = links != node_links
    if np.any(other):        # offset given in another link's frame than the node's
        F = geo.frames[links[other]]
        world = geo.nodes[s.mass_nodes[other]] + geo.mass_offsets[other]
        points[other] = np.einsum("kji,kj->ki", F[:, :3, :3], world - F[:, :3, 3])
    return links, points


def nodal_loads(model: FEModel, q: np.ndarray | None = None, qd: np.ndarray | None = None,
                qdd: np.ndarray | None = None, *, geometry: Geometry | None = None,
                gravity: bool = True, inertia: bool = True, g: float = G) -> np.ndarray:
    """Load vector (n_free,) in global axes (N, N·m) at one instant.

    Args:
        model: the assembler of the structure.
        q, qd, qdd: (n_joints,) joint positions, rates, accelerations (robots; frames ignore
            them and get gravity only).
        geometry: the structure's world geometry at ``q`` if already computed.
        gravity, inertia: which loads to include; g: gravitational acceleration (m/s²).
    """
    s = model.structure
    geo = model.geometry(q) if geometry is None else geometry
    n_nodes = s.n_nodes
    element_mass = model.node_masses(geo) - np.bincount(s.mass_nodes, weights=s.masses,
                                                        minlength=n_nodes)
    gvec = np.array([0.0, 0.0, -g]) if gravity else np.zeros(3)
    acc_nodes = np.zeros((n_nodes, 3))
    acc_mass, w_mass, alpha_mass = (np.zeros((s.mass_nodes.size, 3)) for _ in range(3))
    if inertia and s.robot is not None:
        if q is None or qd is None or qdd is None:
            raise ValueError("inertia loads of a robot structure need q, qd and qdd")
        q, qd, qdd = (np.asarray(v, float) for v in (q, qd, qdd))
        data = model._kin
        acc_nodes, _, _ = point_accelerations(s.robot, data, geo.frames, q, qd, qdd,
                                              s.node_links, s.node_points)
        if s.mass_nodes.size:
            links, points = mass_points(s, geo)
            acc_mass, w_mass, alpha_mass = point_accelerations(
                s.robot, data, geo.frames, q, qd, qdd, links, points)
    f = np.zeros((n_nodes, 6))
    f[:, :3] = element_mass[:, None] * (gvec - acc_nodes)
    if s.mass_nodes.size:
        force = s.masses[:, None] * (gvec - acc_mass)
        Iw = np.einsum("kij,kj->ki", geo.mass_inertia, w_mass)
        moment = np.cross(geo.mass_offsets, force) - np.einsum(
            "kij,kj->ki", geo.mass_inertia, alpha_mass) - np.cross(w_mass, Iw)
        np.add.at(f, (s.mass_nodes, slice(0, 3)), force)
        np.add.at(f, (s.mass_nodes, slice(3, 6)), moment)
    return model.reduce_vector(f.ravel(), geo)
