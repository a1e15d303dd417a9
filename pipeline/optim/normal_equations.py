"""Projection for Karmarkar's method by a Cholesky factorisation of the normal equations.

Karmarkar's canonical constraint matrix (:mod:`.karmarkar`) is, with A (m, n) sparse::

    Ã = [ A    0   −β   −ρ  ]     m block rows
        [ eᵀ   1   −η   −ρ_σ]     the σ row

At an iterate w = (w_y (n,), w_s, w_d, w_a) > 0 the method needs, for right-hand sides F (N, p)
(N = n + 3), the least-squares residual r = F − D Ãᵀ u of min ‖D Ãᵀ u − F‖ (D = diag(w)): the
projection of F onto the null space of Ã D. Here u solves the normal equations

    K u = Ã D F,    K = Ã D² Ãᵀ = S + V Vᵀ,

where S is the part of the y and y_s columns (the σ row a border of the block-diagonal
A D_y² Aᵀ, eliminated by its Schur complement, which is ≥ w_s² > 0) and V (m + 1, 2) the two
dense columns y_d, y_a (Sherman–Morrison–Woodbury with the 2 × 2 capacitance I + VᵀS⁻¹V).

The box rows α z_j + γ s_k = b_i (a boxed variable's upper bound, s_k in no other row) are
eliminated first: their block of S is diagonal, so the rest R sees A_R D̃² A_Rᵀ with
D̃²_j = w_j² γ² w_k² / (α² w_j² + γ² w_k²) — an upper bound costs no row in the factorisation.
A_R D̃² A_Rᵀ is factorised by :class:`.block_cholesky.RowsCholesky`: the sparse Cholesky of
:mod:`.sparse_cholesky` (minimum-degree ordering and symbolic analysis once; independent blocks
of rows stay independent in it, dependent rows' pivots replaced) while its factor stays sparse,
else LAPACK (Jacobi-scaled, regularised 1e-14·I, raised ×10³ while it fails). Every solve is
refined on the exact operator (iterative refinement, at most ``_REFINE`` passes, while ‖Ã D r‖
falls), all of it in one compiled call (:func:`.normal_kernels.project`).
:attr:`NormalProjector.accuracy` reports what the refined projection achieved, so that the
caller can fall back to QR (:mod:`.bordered_ls`) where it is not enough. The symbolic structure
(box rows, index arrays, sparse patterns) is computed once per problem
(:class:`NormalStructure`); each iterate refactors the numbers only.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from . import normal_kernels as nk
from .block_cholesky import RowsCholesky, index_array

_REFINE = 3         # iterative-refinement passes per solve
_QR_FLOPS = 1e6     # "auto": block QR for LPs whose dense QR costs at most n·m² = this


def choose_factorization(A, factorization: str = "auto") -> str:
    """The projection for Karmarkar's method on the standard-form A (m, n): ``factorization``
    itself unless ``"auto"``; then ``"qr"`` (:mod:`.bordered_ls`) for a small LP (n·m² ≤
    ``_QR_FLOPS``: its dense QR is cheaper than forming and factorising the normal matrix) and
    ``"cholesky"`` (these normal equations) otherwise. Measured on NETLIB (process CPU, in
    the same runs): the normal equations take 0.6–0.9× the block QR's time from about 80 rows on
    and certify the same problems; below, block QR is up to 1.4× faster."""
    if factorization != "auto":
        return factorization
    m, n = A.shape
    return "qr" if n * m * m <= _QR_FLOPS else "cholesky"


def _box_rows(A: sp.csr_matrix) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                         np.ndarray]:
    """Rows α z_j + γ s_k = b_i of A (m, n) whose column k has no other entry and whose z_j is
    in no other such row — the upper-bound rows of a boxed variable: (rows, j, k, α, γ)."""
    Ac = A.tocsc()
    col_count = np.diff(Ac.indptr)
    rows = np.flatnonzero(np.diff(A.indptr) == 2)
    lo = A.indptr[rows]
    p, q = A.indices[lo], A.indices[lo + 1]
    vp, vq = A.data[lo], A.data[lo + 1]
    q_single = col_count[q] == 1
    p_single = (col_count[p] == 1) & ~q_single
    keep = q_single | p_single
    j = np.where(q_single, p, q)[keep]
    k = np.where(q_single, q, p)[keep]
    alpha = np.where(q_single, vp, vq)[keep]
    gamma = np.where(q_single, vq, vp)[keep]
    rows = rows[keep]
    _, first = np.unique(j, return_index=True)       # one box row per z_j
    first = np.sort(first)
    return rows[first], j[first], k[first], alpha[first], gamma[first]


class NormalStructure:
    """The symbolic part of the factorisation of A (m, n) CSR, computed once: the box rows
    (:func:`_box_rows`, eliminated by their diagonal Schur complement), the other rows R and
    the factor pattern of A_R D̃² A_Rᵀ (``chol``, :class:`.block_cholesky.RowsCholesky`), as the
    arrays the compiled kernels take."""

    def __init__(self, A: sp.csr_matrix) -> None:
        self.A = sp.csr_matrix(A, dtype=float)
        self.A.sum_duplicates()
        self.m, self.n = self.A.shape
        self.box, self.bj, bk, alpha, gamma = _box_rows(self.A)
        self.bk, self.alpha, self.gamma = index_array(bk), np.ascontiguousarray(alpha, float), \
            np.ascontiguousarray(gamma, float)
        self.rest = np.setdiff1d(np.arange(self.m), self.box)
        self.A_R = self.A[self.rest].tocsr()
        self.csr = (index_array(self.A.indptr), index_array(self.A.indices), np.ascontiguousarray(self.A.data))
        self.rows = (index_array(self.rest), index_array(self.box), index_array(self.bj))
        #: the factor of A_R D̃² A_Rᵀ (sparse, or dense LAPACK when it fills in)
        self.chol = RowsCholesky(self.A_R)


class NormalProjector:
    """One factorisation of K = Ã D² Ãᵀ at the iterate w (see the module docstring).

    Args:
        st: the symbolic structure of A.
        beta, rho: (m,) the block rows' coefficients of y_d and y_a (negated);
        eta, rho_sigma: the σ row's (negated).
        w: (n + 3,) the iterate, > 0.
    """

    def __init__(self, st: NormalStructure, beta: np.ndarray, rho: np.ndarray, eta: float,
                 rho_sigma: float, w: np.ndarray) -> None:
        self.st, self.w = st, np.ascontiguousarray(w, dtype=float)
        n = st.n
        self.beta, self.rho = np.ascontiguousarray(beta, float), np.ascontiguousarray(rho, float)
        self.eta, self.rho_sigma = float(eta), float(rho_sigma)
        # box rows B: S_BB = diag(h), S_BR = α w_j² a_Rjᵀ, S_Bσ = e (eliminated first)
        wj2, h, e, d_rr, v_rs = nk.box_weights(self.w, st.rows[2], st.bk, st.alpha, st.gamma)
        Lx, scale = st.chol.factor(d_rr)
        factor = (st.chol.Lp, st.chol.Li, Lx, st.chol.perm, scale)
        # σ-row border (Schur complement), dense columns (Woodbury), ‖Ã D‖∞
        k0, t2, schur, V, Z, cap, self.opnorm = nk.border(
            *st.csr, self.w, self.beta, self.rho, self.eta, self.rho_sigma, *st.rows, st.alpha,
            wj2, h, e, v_rs, *factor)
        if not np.isfinite(cap).all():
            raise np.linalg.LinAlgError("NormalProjector: I + VᵀS⁻¹V is not positive definite")
        self._s = (*st.csr, n, *st.rows, st.alpha, wj2, h, e, k0, t2, schur, *factor)
        self._w = (V, Z, cap)
        self.accuracy = 0.0

    def solve(self, F: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(u (m + 1, p), residual F − D Ãᵀ u (N, p)) of min ‖D Ãᵀ u − F‖ for F (N, p).

        Sets ``accuracy`` = ‖Ã D r‖∞ / (‖Ã D‖∞ ‖r‖∞): 0 for an exact projection, of the order
        of the round-off when the factorisation is good (the caller falls back to QR when not).
        """
        F = np.ascontiguousarray(np.asarray(F, float).reshape(F.shape[0], -1))
        st, (Ap, Aj, Ax), s = self.st, self.st.csr, self._s
        rest, box, bj = st.rows
        u, r, err = nk.project(Ap, Aj, Ax, self.w, self.beta, self.rho, self.eta,
                               self.rho_sigma, rest, box, bj, *s[7:], *self._w, F, _REFINE)
        size = self.opnorm * float(np.abs(r).max(initial=0.0))
        self.accuracy = err / size if size > 0 else (0.0 if err == 0 else np.inf)
        if not np.isfinite(self.accuracy):
            self.accuracy = np.inf
        return u, r
