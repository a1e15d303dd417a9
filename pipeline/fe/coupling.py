"""Couplings: slave nodes that follow a master node rigidly, plus joint coordinates.

A :class:`Coupling` makes the six DOF d_s = [u; θ] of a *slave* node a function of those of its
*master* node and of m joint coordinates ξ (small displacements, world axes):

    u_s = u_m + θ_m × (x_s − x_m) + Σ_k t_k ξ_k,      θ_s = θ_m + Σ_k r_k ξ_k,

with [t_k; r_k] the k-th joint direction (a rotation about a revolute joint's axis, a
translation along a prismatic joint's axis, optional other directions) fixed in link ``link``.
Each ξ_k carries a spring of stiffness k_k (N·m/rad, N/m). This expresses exactly, without
penalty numbers:

- a compliant joint between two links' coincident nodes (revolute: ξ about the axis);
- a prismatic joint, whose travel is a rigid, massless connection between the guide point on
  link i−1 and the slide point on link i (the offset x_s − x_m changes with q);
- rigid links (``rigid_links: true``): every node of a link slaved to the link's first node.

:class:`CouplingTransform` turns the couplings into the sparse map d_full = T(q)·x from the
reduced vector x = [free DOF of the independent nodes; ξ] to the six DOF of every node, so that
K = Tᵀ K_full T + diag(k_ξ) and M = Tᵀ M_full T (an exact multi-point-constraint reduction).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ..errors import ConfigError, ModelError


@dataclass(frozen=True)
class Coupling:
    """Slave node ``slave`` follows node ``master`` (indices) plus joint coordinates.

    Attributes:
        slave, master: node indices.
        link: link whose frame holds ``directions`` (−1 = world).
        directions: (m, 6) unit directions [t; r] of the joint coordinates (m may be 0).
        stiffness: (m,) spring stiffness of each coordinate (N/m for translations, N·m/rad).
        name: label of the coupling (e.g. ``joint3``) used in messages and results.
    """

    slave: int
    master: int
    link: int
    directions: np.ndarray
    stiffness: np.ndarray
    name: str = ""


@dataclass(frozen=True)
class CouplingSpec:
    """A coupling by node names, resolved by :func:`resolve_couplings` after meshing."""

    slave: str
    master: str
    link: int
    directions: np.ndarray
    stiffness: np.ndarray
    name: str = ""


def resolve_couplings(specs: Sequence[CouplingSpec], index: Mapping[str, int]) -> tuple[Coupling, ...]:
    """Node names → indices; every slave at most once, no cycles (raises ModelError)."""
    out, slaves = [], set()
    for c in specs:
        for end in (c.slave, c.master):
            if end not in index:
                raise ModelError(f"coupling {c.name!r}: unknown node {end!r}.")
        s, m = index[c.slave], index[c.master]
        if s == m or s in slaves:
            raise ModelError(f"coupling {c.name!r}: node {c.slave!r} is coupled twice or to itself.")
        slaves.add(s)
        d = np.asarray(c.directions, float).reshape(-1, 6)
        k = np.asarray(c.stiffness, float).reshape(-1)
        if k.shape[0] != d.shape[0] or np.any(k <= 0):
            raise ModelError(f"coupling {c.name!r}: need one stiffness > 0 per direction.")
        out.append(Coupling(s, m, int(c.link), d, k, c.name))
    _order(out)
    return tuple(out)


def _order(couplings: Sequence[Coupling]) -> list[int]:
    """Indices of ``couplings`` so that every master is resolved before its slaves."""
    by_slave = {c.slave: i for i, c in enumerate(couplings)}
    order, state = [], {}

    def visit(i: int, path: tuple[int, ...]) -> None:
        if state.get(i) == 2:
            return
        if state.get(i) == 1:
            raise ModelError(f"couplings form a cycle through {[couplings[j].name for j in path]}.")
        state[i] = 1
        m = couplings[i].master
        if m in by_slave:
            visit(by_slave[m], path + (i,))
        state[i] = 2
        order.append(i)

    for i in range(len(couplings)):
        visit(i, (i,))
    return order


class CouplingTransform:
    """The map d_full = T(q)·x of a structure with couplings (see the module docstring).

    Args:
        n_nodes: number of nodes; fixed: (n_nodes, 6) supported DOF; couplings: the couplings.
    Attributes:
        n_cols: size of x; free_dofs: full indices of the independent free DOF (the first
        columns of x); xi_stiffness: (n_cols,) spring stiffness on the ξ columns (0 elsewhere).
    Raises:
        ConfigError: a support on a slave node (support its master instead).
    """

    def __init__(self, n_nodes: int, fixed: np.ndarray, couplings: Sequence[Coupling]):
        self.couplings = tuple(couplings)
        self.order = _order(self.couplings)
        slave = np.zeros(n_nodes, dtype=bool)
        slave[[c.slave for c in self.couplings]] = True
        bad = np.nonzero(slave & fixed.any(axis=1))[0]
        if bad.size:
            raise ConfigError(f"structure: node {int(bad[0])} carries a support but follows "
                              "another node through a joint or rigid link; support its master.")
        indep = (~slave[:, None]) & ~fixed
        self.free_dofs = np.nonzero(indep.ravel())[0]
        col = np.full(6 * n_nodes, -1)
        col[self.free_dofs] = np.arange(self.free_dofs.size)
        self.node_cols = col.reshape(n_nodes, 6)
        self.is_slave = slave
        starts = np.cumsum([0] + [c.directions.shape[0] for c in self.couplings])
        self.xi_cols = [self.free_dofs.size + np.arange(starts[i], starts[i + 1])
                        for i in range(len(self.couplings))]
        self.n_cols = int(self.free_dofs.size + starts[-1])
        self.xi_stiffness = np.zeros(self.n_cols)
        for c, cols in zip(self.couplings, self.xi_cols):
            self.xi_stiffness[cols] = c.stiffness
        ind = np.nonzero(indep.ravel())[0]
        self._ind_rows, self._ind_cols = ind, np.arange(ind.size)

    def slave_blocks(self, nodes: np.ndarray, frames: np.ndarray | None) -> dict[int, np.ndarray]:
        """Dense (6, n_cols) rows of T for every slave node at world ``nodes`` (n_nodes, 3)."""
        rows: dict[int, np.ndarray] = {}
        for i in self.order:
            c = self.couplings[i]
            r = nodes[c.slave] - nodes[c.master]
            R = np.eye(6)
            R[:3, 3:] = -np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])
            if self.is_slave[c.master]:
                block = R @ rows[c.master]
            else:
                block = np.zeros((6, self.n_cols))
                cols = self.node_cols[c.master]
                keep = cols >= 0
                block[:, cols[keep]] = R[:, keep]
            if c.directions.shape[0]:
                Rl = np.eye(3) if c.link < 0 or frames is None else frames[c.link, :3, :3]
                d = c.directions
                block[:3, self.xi_cols[i]] += Rl @ d[:, :3].T
                block[3:, self.xi_cols[i]] += Rl @ d[:, 3:].T
            rows[c.slave] = block
        return rows

    def dense(self, nodes: np.ndarray, frames: np.ndarray | None) -> np.ndarray:
        """T (6·n_nodes, n_cols) as a dense array (small models)."""
        T = np.zeros((6 * self.node_cols.shape[0], self.n_cols))
        T[self._ind_rows, self._ind_cols] = 1.0
        for node, block in self.slave_blocks(nodes, frames).items():
            T[6 * node:6 * node + 6] = block
        return T

    def matrix(self, nodes: np.ndarray, frames: np.ndarray | None) -> sp.csr_matrix:
        """T (6·n_nodes, n_cols) CSR at world node positions ``nodes`` and link ``frames``."""
        blocks = self.slave_blocks(nodes, frames)
        r, c, v = [self._ind_rows], [self._ind_cols], [np.ones(self._ind_rows.size)]
        for node, block in blocks.items():
            i, j = np.nonzero(block)
            r.append(6 * node + i)
            c.append(j)
            v.append(block[i, j])
        n_full = 6 * self.node_cols.shape[0]
        return sp.csr_matrix((np.concatenate(v), (np.concatenate(r), np.concatenate(c))),
                             shape=(n_full, self.n_cols))
