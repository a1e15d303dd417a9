"""Least squares with a block-diagonal core and a thin border, by Householder QR of the blocks.

The matrix (rows = variables, columns = multipliers)::

    M = [ M_bb  m_bc ]   M_bb (n, m) block diagonal (blocks of variables × constraint rows),
        [ M_db  m_dc ]   M_db (k, m) a few dense rows, m_bc (n,), m_dc (k,) one dense column

is the scaled constraint matrix of Karmarkar's method for a stacked LP (``M = D Ãᵀ``): the
blocks are the LP's independent row/column groups, the dense rows the homogenising and artificial
variables, the dense column the σ row. :meth:`BorderedLS.solve` returns the residual
F − M u of min ‖M u − F‖ for several right-hand sides F — the projection of F onto the null space
of Mᵀ — without forming MᵀM:

1. Householder QR of every block, M_bb = Q R (equal-shape blocks in one batched LAPACK call).
   When a block is numerically rank deficient (variables of a block going to zero), or the
   border below makes no sense of it (a non-finite G or I + GGᵀ not positive definite in
   floating point), the whole of M gets one pivoted, rank-revealing Householder QR instead
   (LAPACK gelsy).
2. The dense rows: with s = R u, min ‖s − Qᵀf‖² + ‖G s − g‖², G = M_db R⁻¹ (k × m) has the
   closed form s = t + Gᵀ(I + GGᵀ)⁻¹(g − G t), t = Qᵀf; I + GGᵀ is k × k with eigenvalues ≥ 1.
3. The dense column: the residual is affine in its multiplier μ (variable projection): solve for
   F and for the column, then μ = ⟨r_c, r_F⟩/⟨r_c, r_c⟩.

When a block is large (a single block of more than ``block_cholesky.LARGE_ROWS`` rows and
n_k m_k² above ``_KRYLOV_FLOPS``), dense Householder QR of it costs O(n_k m_k²) per iterate;
instead the whole M is solved by LSQR
(:mod:`.krylov_ls`) preconditioned on the right by P = diag(R, ‖column‖), RᵀR = A D² Aᵀ the
blocks' normal matrix (:class:`.block_cholesky.RowsCholesky`: sparse Cholesky, ordering and symbolic
analysis once per list of groups; the operator and the preconditioner are compiled kernels of
:mod:`.normal_kernels`). M P⁻¹ is orthonormal up to the rank-k dense rows and the dense column, so
LSQR needs a handful of iterations (5–12 measured on NETLIB). The answer is checked on M:
passes restart on the residual until it meets ``_KRYLOV_TOL``; the best pass is still kept
when it meets ``_KRYLOV_ACCEPT`` (near the end Householder QR itself measures 1e-8–1e-2 there on
NETLIB, while its dense QR of the block cost 0.3–0.5 s per iterate on boeing1 and pilot4);
otherwise that factorisation switches to the QR above.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp

from . import normal_kernels as nk
from .block_cholesky import LARGE_ROWS, RowsCholesky, index_array
from .krylov_ls import lsqr_columns

_RANK_TOL = 1e-12
_KRYLOV_TOL = 1e-10   # preconditioned LSQR's target: |m_iᵀr| ≤ this·‖m_i‖‖f‖ for every column
_KRYLOV_ACCEPT = 1e-7  # ... and its best pass still kept up to this (Householder QR's own
                       # measure near the end is 1e-8–1e-2 on NETLIB: no better than LSQR's)
_KRYLOV_FLOPS = 3e6   # LSQR when a large block's QR costs more than this n_k·m_k² (measured
                      # on NETLIB: below, dense QR is faster than LSQR's per-iteration overhead)
_KRYLOV_ITER = 40     # LSQR iterations per pass
_KRYLOV_PASSES = 3    # LSQR restarted on the residual (the preconditioner is inexact when the
                      # weights span many decades)


@dataclass
class BlockGroup:
    """Blocks of equal shape: ``var`` (K, n_k) variable indices, ``con`` (K, m_k) row indices,
    ``A`` (K, m_k, n_k) the dense blocks of the constraint matrix."""

    var: np.ndarray
    con: np.ndarray
    A: np.ndarray
    #: symbolic work on the list of groups this one heads (:func:`_krylov_structure`)
    cache: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        self.At = np.ascontiguousarray(np.swapaxes(self.A, 1, 2))   # (K, n_k, m_k)


class BorderedLS:
    """One factorisation of M for the current diagonal scaling (see the module docstring).

    Args:
        groups: the block structure of the constraint matrix (from :func:`block_groups`).
        m: number of constraint rows (columns of M_bb).
        w_blocks: (n,) the scaling of the block variables (M_bb = diag(w_blocks) Aᵀ).
        M_db: (k, m) dense rows; m_bc (n,), m_dc (k,) the dense column.
    """

    def __init__(self, groups: list[BlockGroup], m: int, w_blocks: np.ndarray,
                 M_db: np.ndarray, m_bc: np.ndarray, m_dc: np.ndarray) -> None:
        self.groups, self.m, self.w = groups, m, w_blocks
        self.M_db, self.m_bc, self.m_dc = M_db, m_bc, m_dc
        self.dense = None
        #: the preconditioner's factor (Lp, Li, Lx, perm, scale) when solved by LSQR
        self.krylov: tuple | None = None
        #: LSQR iterations of the last solve (0: solved by the QR factors)
        self.iterations = 0
        sym = _krylov_structure(groups, m, w_blocks.size)
        if sym is not None:
            self.sym = sym
            Lx, scale = sym.chol.factor(w_blocks ** 2)
            self.krylov = (sym.chol.Lp, sym.chol.Li, Lx, sym.chol.perm, scale)
            self._border = (np.ascontiguousarray(w_blocks, float), np.ascontiguousarray(M_db),
                            np.ascontiguousarray(m_bc, float), np.ascontiguousarray(m_dc, float))
            return
        self._factor_qr()

    def _factor_qr(self) -> None:
        """The Householder QR factors of the blocks and the border (steps 1–2 of the module
        docstring), or the dense fallback."""
        m, M_db = self.m, self.M_db
        self.factors = [self._factor(g) for g in self.groups]
        if any(f is None for f in self.factors):
            self.dense = self._dense()
            return
        k = M_db.shape[0]
        G = np.zeros((k, m))
        for g, (_, R) in zip(self.groups, self.factors):
            cols = g.con
            Mt = M_db[:, cols]                        # (k, K, r)
            # G_k = M_db,k R_k⁻¹ ⇔ R_kᵀ G_kᵀ = M_db,kᵀ (batched triangular systems)
            Gk = np.linalg.solve(np.swapaxes(R, 1, 2), np.moveaxis(Mt, 0, -1))
            G[:, cols] = np.moveaxis(Gk, -1, 0)
        self.G = G
        try:
            if not np.isfinite(G).all():
                raise np.linalg.LinAlgError("non-finite border")
            self.cap = np.linalg.cholesky(np.eye(k) + G @ G.T)
        except np.linalg.LinAlgError:      # R ill-conditioned beyond the rank test: no shortcut
            self.dense = self._dense()

    def _factor(self, g: BlockGroup):
        """(Q (K, n_k, m_k), R (K, m_k, m_k)) of the blocks of ``g``; ``None`` when a
        block is (numerically) rank deficient or wide."""
        Mb = self.w[g.var][:, :, None] * g.At                        # (K, n_k, m_k)
        K, nk, mk = Mb.shape
        if nk < mk:
            return None
        Q, R = np.linalg.qr(Mb)
        d = np.abs(np.diagonal(R, axis1=1, axis2=2))
        if not np.all(d > _RANK_TOL * np.maximum(d.max(axis=1, keepdims=True), 1e-300)):
            return None
        return Q, R

    def _dense(self) -> np.ndarray:
        """M as one dense matrix (the fallback when a block is rank deficient: a pivoted,
        rank-revealing Householder QR of the whole matrix then keeps the projection exact)."""
        n = self.w.size
        M = np.zeros((n + self.M_db.shape[0], self.m + 1))
        for g in self.groups:
            M[g.var[:, :, None], g.con[:, None, :]] = self.w[g.var][:, :, None] * g.At
        M[n:, :self.m] = self.M_db
        M[:n, self.m] = self.m_bc
        M[n:, self.m] = self.m_dc
        return M

    def _rows_only(self, Fb: np.ndarray, Fd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(multipliers (m, p), residual (n + k, p)) of min ‖[M_bb; M_db] u − [Fb; Fd]‖."""
        p = Fb.shape[1]
        t = np.zeros((self.m, p))
        for g, (Q, _) in zip(self.groups, self.factors):
            cols = g.con
            t[cols] = np.swapaxes(Q, 1, 2) @ Fb[g.var]
        corr = sla.cho_solve((self.cap, True), Fd - self.G @ t, check_finite=False)
        s = t + self.G.T @ corr
        u = np.zeros((self.m, p))
        for g, (_, R) in zip(self.groups, self.factors):
            cols = g.con
            u[cols] = np.linalg.solve(R, s[cols])
        res_b = Fb.copy()
        for g in self.groups:
            # M_bb u on the block rows: w_v Σ_c A[c, v] u_c
            res_b[g.var] -= self.w[g.var][:, :, None] * (g.At @ u[g.con])
        return u, np.vstack([res_b, Fd - self.M_db @ u])

    def solve(self, F: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(u (m + 1, p), residual F − M u (n + k, p)) of min ‖M u − F‖ for F (n + k, p)."""
        n = self.w.size
        F = np.asarray(F, float).reshape(F.shape[0], -1)
        if self.krylov is not None:
            u, r = self._solve_krylov(F)
            if u is not None:
                return u, r
            self.krylov = None                # not accurate enough here: QR from now on
            self._factor_qr()
        self.iterations = 0
        if self.dense is not None:
            u = sla.lstsq(self.dense, F, lapack_driver="gelsy")[0]
            return u, F - self.dense @ u
        rhs = np.hstack([F, np.concatenate([self.m_bc, self.m_dc])[:, None]])
        u, r = self._rows_only(rhs[:n], rhs[n:])
        rc = r[:, -1]
        den = rc @ rc
        mu = (rc @ r[:, :-1]) / den if den > 0 else np.zeros(F.shape[1])
        res = r[:, :-1] - np.outer(rc, mu)
        return np.vstack([u[:, :-1] - np.outer(u[:, -1], mu), mu[None, :]]), res

    # -- preconditioned LSQR (a large block) ---------------------------------------------------
    def _times(self, u: np.ndarray) -> np.ndarray:
        """M u for u (m + 1, p) → (n + k, p)."""
        return nk.bordered_times(*self.sym.csr, *self._border, u)

    def _times_t(self, r: np.ndarray) -> np.ndarray:
        """Mᵀ r for r (n + k, p) → (m + 1, p)."""
        return nk.bordered_times_t(*self.sym.csr, *self._border, r)

    def _solve_krylov(self, F: np.ndarray) -> tuple[np.ndarray | None, np.ndarray | None]:
        """(u, r) by LSQR on M P⁻¹ (P: the blocks' Cholesky factor R, and the dense column's
        norm), or (None, None) when the best pass misses ``_KRYLOV_ACCEPT`` (checked on M:
        |m_iᵀr| ≤ tol·‖m_i‖‖f‖ for every column m_i of M and f of F; measured on NETLIB
        iterates: 1e-16–1e-10, as Householder QR's, which near the end reaches 1e-8–1e-2)."""
        m, fac, F = self.m, self.krylov, np.ascontiguousarray(F)
        c_norm = float(np.sqrt(self.m_bc @ self.m_bc + self.m_dc @ self.m_dc)) or 1.0
        col = np.sqrt(np.concatenate([self.sym.A2 @ self.w ** 2
                                      + np.einsum("ij,ij->j", self.M_db, self.M_db),
                                      [c_norm ** 2]]))
        bound = np.maximum(_KRYLOV_TOL * np.outer(col, np.sqrt(np.einsum("ij,ij->j", F, F))),
                           1e-300)
        u, r, worst, self.iterations = np.zeros((m + 1, F.shape[1])), F, np.inf, 0
        for _ in range(_KRYLOV_PASSES):     # restarted on the residual while it improves
            z, it = lsqr_columns(
                lambda z: self._times(nk.precondition(*fac, c_norm, z, False)),
                lambda v: nk.precondition(*fac, c_norm, self._times_t(v), True), r,
                atol=1e-15, max_iter=_KRYLOV_ITER)
            self.iterations += it
            u_new = u + nk.precondition(*fac, c_norm, z, False)
            r_new = F - self._times(u_new)
            excess = float(np.max(np.abs(self._times_t(r_new)) / bound, initial=0.0))
            if not excess < worst:           # no better (or not finite)
                break
            u, r, worst = u_new, r_new, excess
            if worst <= 1.0:
                return u, r
        if worst <= _KRYLOV_ACCEPT / _KRYLOV_TOL:
            return u, r
        return None, None


@dataclass
class KrylovStructure:
    """The whole block-diagonal matrix A (m, n) of a list of groups (CSR, also as the arrays
    ``csr`` the kernels take), its squared entries ``A2`` (column norms of D Aᵀ) and the
    symbolic Cholesky ``chol`` of A D² Aᵀ (the LSQR preconditioner)."""

    A: sp.csr_matrix

    def __post_init__(self) -> None:
        self.csr = (index_array(self.A.indptr), index_array(self.A.indices),
                    np.ascontiguousarray(self.A.data, float))
        self.A2 = self.A.multiply(self.A).tocsr()
        self.chol = RowsCholesky(self.A)


def _whole(groups: list[BlockGroup], m: int, n: int) -> sp.csr_matrix:
    """The (m, n) CSR matrix of the groups' blocks."""
    rows, cols, vals = [], [], []
    for g in groups:
        i, j, k = np.nonzero(g.A)
        rows.append(g.con[i, j])
        cols.append(g.var[i, k])
        vals.append(g.A[i, j, k])
    return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows).astype(int),
                                                 np.concatenate(cols).astype(int))),
                         shape=(m, n))


def _krylov_structure(groups: list[BlockGroup], m: int, n: int) -> KrylovStructure | None:
    """The :class:`KrylovStructure` of the groups, computed once per list of groups (kept on
    its first group), or None when no block is large or its dense QR is cheap
    (n_k·m_k² ≤ ``_KRYLOV_FLOPS``)."""
    if not groups:
        return None
    key = (tuple(id(g) for g in groups), m, n)
    hit = groups[0].cache.get("krylov")
    if hit is None or hit[0] != key:
        costly = any(g.con.shape[0] == 1 and g.con.shape[1] > LARGE_ROWS
                     and g.var.shape[1] * g.con.shape[1] ** 2 > _KRYLOV_FLOPS for g in groups)
        hit = (key, KrylovStructure(_whole(groups, m, n)) if costly else None)
        groups[0].cache["krylov"] = hit
    return hit[1]


def block_groups(A) -> list[BlockGroup]:
    """The independent row/column blocks of a sparse (m, n) matrix, grouped by shape.

    Blocks are the connected components of the bipartite graph rows–columns; a column without
    entries is its own (0-row) block and is left out (its rows of M are zero), and so is a row
    without entries (its multiplier is left at 0).
    """
    from scipy.sparse.csgraph import connected_components

    A = sp.csr_matrix(A)
    m, n = A.shape
    graph = sp.bmat([[None, A], [A.T, None]], format="csr")
    _, label = connected_components(graph, directed=False)
    rows_l, cols_l = label[:m], label[m:]
    order_r, order_c = np.argsort(rows_l, kind="stable"), np.argsort(cols_l, kind="stable")
    by_label: dict[int, tuple[np.ndarray, np.ndarray]] = {}
    r_split = np.split(order_r, np.flatnonzero(np.diff(rows_l[order_r])) + 1) if m else []
    c_split = np.split(order_c, np.flatnonzero(np.diff(cols_l[order_c])) + 1) if n else []
    for cols in c_split:
        by_label[int(cols_l[cols[0]])] = (np.zeros(0, int), cols)
    for rows in r_split:
        lab = int(rows_l[rows[0]])
        if lab in by_label:      # a row without entries is its own block and is left out
            by_label[lab] = (rows, by_label[lab][1])
    shapes: dict[tuple[int, int], list[tuple[np.ndarray, np.ndarray]]] = {}
    for rows, cols in by_label.values():
        if rows.size:
            shapes.setdefault((rows.size, cols.size), []).append((rows, cols))
    dense = A.toarray() if m * n <= 4_000_000 else None
    groups = []
    for blocks in shapes.values():
        con = np.stack([r for r, _ in blocks])
        var = np.stack([c for _, c in blocks])
        if dense is not None:
            Ab = dense[con[:, :, None], var[:, None, :]]
        else:
            Ab = np.stack([A[r][:, c].toarray() for r, c in blocks])
        groups.append(BlockGroup(var=var, con=con, A=Ab))
    return groups
