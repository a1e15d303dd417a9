"""Vectorised sparse assembly of global K and M on the free DOF (docs/method.md §6.3).

:class:`FEModel` numbers the DOF (6 per node: u, v, w, θx, θy, θz), removes the supported ones
and builds the CSR pattern once (elements, lumped-mass blocks and the diagonal share one pattern,
so K and M have identical ``indices``/``indptr``); :meth:`FEModel.assemble` then only recomputes
values at each configuration q: node positions by forward kinematics, direction cosines, rotated
element matrices and one ``np.bincount`` per matrix. Local element matrices are cached while the
element lengths do not change (rigid links).

Structures with couplings (joint springs, prismatic joints, rigid links; :mod:`.coupling`) are
assembled on all 6·n_nodes DOF and reduced exactly, K = Tᵀ K_full T + diag(k_ξ),
M = Tᵀ M_full T, with the coupling map T(q) of each configuration; the reduced vector is then
[free DOF of the independent nodes; joint coordinates ξ].
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from ..robot import kinematics as kin
from .element import local_mass, local_stiffness
from .coupling import CouplingTransform
from .robot_structure import Geometry, place
from .structure import Structure
from .transform import direction_cosines, to_global


@dataclass
class FEMatrices:
    """Global matrices of one configuration (free DOF only).

    Attributes:
        K, M: (n, n) CSR stiffness (N/m …) and mass (kg …), identical sparsity pattern (dense
            arrays from ``assemble(q, dense=True)``).
        free_dofs: indices of the free DOF in the full vector of 6·n_nodes (with couplings: of
            the independent nodes' free DOF, the first columns of ``transform``).
        nodes: (n_nodes, 3) world node positions (m); elements: (n_el, 2) node indices.
        node_masses: (n_nodes,) lumped nodal masses (half element masses + added masses, kg).
        tip_dofs: (3,) indices of the tip node's u, v, w in the free vector (−1 if fixed).
        geometry: the world :class:`Geometry` used.
        transform: with couplings, T (6·n_nodes, n) CSR with d_full = T·x; else ``None``.
    """

    K: sp.csr_matrix
    M: sp.csr_matrix
    free_dofs: np.ndarray
    nodes: np.ndarray
    elements: np.ndarray
    node_masses: np.ndarray
    tip_dofs: np.ndarray
    geometry: Geometry
    transform: sp.csr_matrix | None = None

    @property
    def n_dof(self) -> int:
        return int(self.K.shape[0])

    def node_rows(self, node: int) -> np.ndarray:
        """(6, n) dense map from the reduced vector x to node ``node``'s [u; θ] (world)."""
        if self.transform is not None:
            rows = self.transform[6 * node:6 * node + 6]
            return rows.toarray() if sp.issparse(rows) else np.array(rows)
        rows = np.zeros((6, self.n_dof))
        where = np.searchsorted(self.free_dofs, 6 * node + np.arange(6))
        for k in range(6):
            if where[k] < self.free_dofs.size and self.free_dofs[where[k]] == 6 * node + k:
                rows[k, where[k]] = 1.0
        return rows


def skew(r: np.ndarray) -> np.ndarray:
    """(k, 3, 3) cross-product matrices S(r) with S(r)·x = r × x."""
    S = np.zeros(r.shape[:-1] + (3, 3))
    S[..., 0, 1], S[..., 0, 2] = -r[..., 2], r[..., 1]
    S[..., 1, 0], S[..., 1, 2] = r[..., 2], -r[..., 0]
    S[..., 2, 0], S[..., 2, 1] = -r[..., 1], r[..., 0]
    return S


def lumped_mass_blocks(masses: np.ndarray, offsets: np.ndarray, inertia: np.ndarray) -> np.ndarray:
    """(k, 6, 6) mass matrices of rigid point masses at world ``offsets`` (k, 3) from their nodes.

    The mass point moves with u_p = u + θ × r = u − S(r)θ, so M = m·[[I, −S], [S, −S²]] plus the
    rotary inertia (k, 3, 3) on the rotational block.
    """
    S = skew(offsets)
    m = masses[:, None, None]
    blocks = np.zeros((masses.size, 6, 6))
    blocks[:, :3, :3] = m * np.eye(3)
    blocks[:, :3, 3:] = -m * S
    blocks[:, 3:, :3] = m * S
    blocks[:, 3:, 3:] = -m * (S @ S) + inertia
    return blocks


_DENSE_COUPLED = 150   # full DOF up to which coupled models are reduced with dense T (faster)


class FEModel:
    """Assembler of one :class:`Structure` (the symbolic part is built once here)."""

    def __init__(self, structure: Structure):
        s = self.structure = structure
        n_full = 6 * s.n_nodes
        self.coupling = CouplingTransform(s.n_nodes, s.fixed, s.couplings) if s.couplings \
            else None
        # with couplings the pattern spans all DOF; T(q) removes slaves and supports
        self.free_dofs = np.nonzero(~s.fixed.ravel())[0] if self.coupling is None else \
            np.arange(n_full)
        full_to_free = np.full(n_full, -1)
        full_to_free[self.free_dofs] = np.arange(self.free_dofs.size)
        n = self.free_dofs.size
        edofs = (6 * s.elements[:, :, None] + np.arange(6)).reshape(-1, 12)
        mdofs = 6 * s.mass_nodes[:, None] + np.arange(6)
        rows = np.concatenate([np.repeat(edofs, 12, axis=1).ravel(),
                               np.repeat(mdofs, 6, axis=1).ravel(), np.arange(n_full)])
        cols = np.concatenate([np.tile(edofs, (1, 12)).ravel(), np.tile(mdofs, (1, 6)).ravel(),
                               np.arange(n_full)])
        fr, fc = full_to_free[rows], full_to_free[cols]
        self._keep = np.nonzero((fr >= 0) & (fc >= 0))[0]
        keys = fr[self._keep].astype(np.int64) * n + fc[self._keep]
        self._flat = keys                      # dense (row-major) index of every kept entry
        unique, self._slot = np.unique(keys, return_inverse=True)
        self._indices = (unique % n).astype(np.int32)
        self._indptr = np.concatenate([[0], np.cumsum(np.bincount(unique // n, minlength=n))]
                                      ).astype(np.int32)
        self._n_el_entries = 144 * s.n_elements
        self._n_mass_entries = 36 * s.mass_nodes.size
        tip = 6 * s.tip_node + np.arange(3)
        self.tip_dofs = full_to_free[tip]
        if self.coupling is not None:
            self.free_dofs = self.coupling.free_dofs
            self.tip_dofs = self.coupling.node_cols[s.tip_node, :3].copy()
        self._cached_lengths: np.ndarray | None = None
        self._kin = kin.make_data(s.robot) if s.robot is not None else None

    @property
    def n_dof(self) -> int:
        """Number of free DOF (with couplings: independent free DOF + joint coordinates)."""
        return int(self.free_dofs.size if self.coupling is None else self.coupling.n_cols)

    def transform(self, geometry: Geometry) -> sp.csr_matrix | None:
        """The coupling map T at ``geometry`` (``None`` without couplings)."""
        if self.coupling is None:
            return None
        return self.coupling.matrix(geometry.nodes, geometry.frames)

    def reduce_vector(self, f_full: np.ndarray, geometry: Geometry,
                      T: sp.csr_matrix | None = None) -> np.ndarray:
        """A full nodal load vector (6·n_nodes,) on the reduced coordinates (n_dof,)."""
        if self.coupling is None:
            return f_full[self.free_dofs]
        T = self.transform(geometry) if T is None else T
        return T.T @ f_full

    def _local(self, lengths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if self._cached_lengths is None or not np.allclose(lengths, self._cached_lengths,
                                                           rtol=1e-13, atol=0.0):
            s = self.structure
            self._kl = local_stiffness(lengths, s.E, s.G, s.A, s.Iy, s.Iz, s.J)
            self._ml = local_mass(lengths, s.rho, s.A, s.Ip)
            self._cached_lengths = lengths.copy()
        return self._kl, self._ml

    def geometry(self, q: np.ndarray | None = None) -> Geometry:
        """World geometry at ``q`` (robots) or the fixed one (frames)."""
        return place(self.structure, q, self._kin)

    def node_masses(self, geometry: Geometry) -> np.ndarray:
        """(n_nodes,) lumped masses: half of each element's ρAL to each node plus added masses."""
        s = self.structure
        nodes = geometry.nodes
        lengths = np.linalg.norm(nodes[s.elements[:, 1]] - nodes[s.elements[:, 0]], axis=1)
        half = 0.5 * s.rho * s.A * lengths
        m = np.bincount(s.elements.ravel(), weights=np.repeat(half, 2), minlength=s.n_nodes)
        return m + np.bincount(s.mass_nodes, weights=s.masses, minlength=s.n_nodes)

    def _csr(self, values: np.ndarray) -> sp.csr_matrix:
        data = np.bincount(self._slot, weights=values[self._keep], minlength=self._indices.size)
        n = self._indptr.size - 1
        return sp.csr_matrix((data, self._indices, self._indptr), shape=(n, n))

    def _dense(self, values: np.ndarray) -> np.ndarray:
        n = self._indptr.size - 1
        return np.bincount(self._flat, weights=values[self._keep], minlength=n * n).reshape(n, n)

    def assemble(self, q: np.ndarray | None = None, dense: bool = False) -> FEMatrices:
        """Global K, M (CSR, free DOF) at configuration ``q`` (n_joints,) or of the frame.

        ``dense=True`` returns dense arrays (same sums in the same order, so the same values):
        the fast path of small models in the modal stage.
        """
        s = self.structure
        g = self.geometry(q)
        p1, p2 = g.nodes[s.elements[:, 0]], g.nodes[s.elements[:, 1]]
        R, lengths = direction_cosines(p1, p2, g.ref_points)
        kl, ml = self._local(lengths)
        extra = np.zeros(self._n_mass_entries + 6 * s.n_nodes)
        kvals = np.concatenate([to_global(kl, R).ravel(), extra])
        mblocks = lumped_mass_blocks(s.masses, g.mass_offsets, g.mass_inertia)
        mvals = np.concatenate([to_global(ml, R).ravel(), mblocks.ravel(),
                                np.zeros(6 * s.n_nodes)])
        if dense and (self.coupling is None or 6 * s.n_nodes <= _DENSE_COUPLED):
            K, M, T = self._dense(kvals), self._dense(mvals), None
            if self.coupling is not None:
                T = self.coupling.dense(g.nodes, g.frames)
                K = T.T @ K @ T + np.diag(self.coupling.xi_stiffness)
                M = T.T @ M @ T
            return FEMatrices(K=K, M=M, free_dofs=self.free_dofs, nodes=g.nodes,
                              elements=s.elements, node_masses=self.node_masses(g),
                              tip_dofs=self.tip_dofs, geometry=g, transform=T)
        K, M, T = self._csr(kvals), self._csr(mvals), None
        if self.coupling is not None:
            T = self.transform(g)
            Tt = T.T.tocsr()
            K = (Tt @ K @ T + sp.diags(self.coupling.xi_stiffness)).tocsr()
            M = (Tt @ M @ T).tocsr()
        if dense:                         # larger coupled models: sparse products, dense result
            K, M = K.toarray(), M.toarray()
        return FEMatrices(K=K, M=M, free_dofs=self.free_dofs, nodes=g.nodes,
                          elements=s.elements, node_masses=self.node_masses(g),
                          tip_dofs=self.tip_dofs, geometry=g, transform=T)


_MODELS: "weakref.WeakKeyDictionary[Structure, FEModel]" = weakref.WeakKeyDictionary()


def fe_model(structure: Structure) -> FEModel:
    """The (cached) :class:`FEModel` of ``structure``."""
    model = _MODELS.get(structure)
    if model is None:
        model = _MODELS[structure] = FEModel(structure)
    return model


def assemble(structure: Structure, q: np.ndarray | None = None) -> FEMatrices:
    """Global K, M of ``structure`` at ``q`` (see :meth:`FEModel.assemble`)."""
    return fe_model(structure).assemble(q)
