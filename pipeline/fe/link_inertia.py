"""A link's mass counted once: its stated inertial split between its beams and a lumped rest.

A generated link (``structure=generated``) that has its own inertial — a URDF inertial or a
``link_masses`` entry: the *whole* link's mass m, centre c and inertia I — also gets beams for
its stiffness. Adding the beams' own mass on top would count the link's structure twice (on the
UR5 preset 3.6 of its 17 kg). :func:`split_inertial` instead keeps the link's rigid-body
inertia exact: the beams carry their material's mass (scaled down to ``share`` of m when they
would be heavier), and a lumped mass carries the rest, with the mass m − m_B, the first moment
and the inertia about the link origin of the inertial minus those of the beams. The rest's
inertia about its own centre is clipped to positive semi-definite when the beams alone hold more
rotational inertia than the inertial states (reported as ``clipped``).

The beams' rigid-body inertia is that of the consistent mass matrix of
:mod:`pipeline.fe.element` under a rigid motion: per element a slender rod, mass ρAL at the
midpoint, ρAL·L²/12 about the perpendicular axes and ρI_pL about its own axis (no rotary inertia
of the section).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..robot import kinematics as kin
from .robot_structure import place
from .structure import Structure


class RigidInertia(NamedTuple):
    """Mass (kg), first moment h = m·c (3,) (kg·m) and inertia J about the frame origin (3, 3)
    (kg·m²), all in one link's frame."""

    mass: float
    moment: np.ndarray
    inertia: np.ndarray


def about_origin(mass: float, centre: np.ndarray, inertia: np.ndarray) -> RigidInertia:
    """The rigid inertia of a body of ``mass`` at ``centre`` (3,) with ``inertia`` (3, 3) about
    its centre (parallel-axis theorem)."""
    c = np.asarray(centre, float)
    return RigidInertia(float(mass), mass * c,
                        np.asarray(inertia, float) + mass * (c @ c * np.eye(3) - np.outer(c, c)))


def beam_inertias(structure: Structure, element_links: np.ndarray) -> dict[int, RigidInertia]:
    """Rigid inertia of the elements of each link (``element_links`` (n_el,): the link of each
    element, −1 = not a generated link beam), in that link's frame."""
    robot = structure.robot
    lo = np.where(np.isfinite(robot.lower), robot.lower, 0.0)
    q = np.clip(np.zeros(robot.n), lo, np.where(np.isfinite(robot.upper), robot.upper, 0.0))
    frames = kin.link_frames(robot, kin.make_data(robot), q)
    nodes = place(structure, q).nodes
    out = {}
    for link in np.unique(element_links[element_links >= 0]):
        sel = np.nonzero(element_links == link)[0]
        R, t = frames[link, :3, :3], frames[link, :3, 3]
        p1 = (nodes[structure.elements[sel, 0]] - t) @ R      # Rᵀ(p − t), row-wise
        p2 = (nodes[structure.elements[sel, 1]] - t) @ R
        d = p2 - p1
        L = np.linalg.norm(d, axis=1)
        u = d / L[:, None]
        m = structure.rho[sel] * structure.A[sel] * L
        c = 0.5 * (p1 + p2)
        uu = np.einsum("ki,kj->kij", u, u)
        own = (m * L ** 2 / 12.0)[:, None, None] * (np.eye(3) - uu) + \
            (structure.rho[sel] * structure.Ip[sel] * L)[:, None, None] * uu
        shift = m[:, None, None] * (np.einsum("ki,ki->k", c, c)[:, None, None] * np.eye(3) -
                                    np.einsum("ki,kj->kij", c, c))
        out[int(link)] = RigidInertia(float(m.sum()), (m[:, None] * c).sum(axis=0),
                                      (own + shift).sum(axis=0))
    return out


class Split(NamedTuple):
    """The beams' density scale (≤ 1), and the lumped rest: mass (kg), centre (3,) and inertia
    about it (3, 3) in the link's frame; ``clipped``: the largest negative eigenvalue removed
    from that inertia (kg·m², 0 when the split is exact)."""

    scale: float
    mass: float
    centre: np.ndarray
    inertia: np.ndarray
    clipped: float


def split_inertial(link: RigidInertia, beams: RigidInertia, share: float = 0.9) -> Split:
    """Split a link's stated rigid inertia ``link`` between its ``beams`` (their material mass,
    at most ``share`` of the link's) and a lumped rest (see the module docstring)."""
    scale = 1.0 if beams.mass <= 0.0 else min(1.0, share * link.mass / beams.mass)
    mass = link.mass - scale * beams.mass
    h = link.moment - scale * beams.moment
    c = h / mass
    J = link.inertia - scale * beams.inertia
    inertia = J - mass * (c @ c * np.eye(3) - np.outer(c, c))
    w, V = np.linalg.eigh(0.5 * (inertia + inertia.T))
    clipped = float(max(0.0, -w.min()))
    return Split(scale, float(mass), c, (V * np.maximum(w, 0.0)) @ V.T, clipped)
