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
A_R D̃² A_Rᵀ is factorised by the sparse Cholesky of :mod:`.sparse_cholesky` (minimum-degree
ordering and symbolic analysis once; independent blocks of rows stay independent in it,
dependent rows' pivots replaced) while its factor stays sparse (at most
``block_cholesky.SPARSE_FILL`` of a dense one), else by LAPACK (Jacobi-scaled, regularised
1e-14·I, raised ×10³ while it fails: :func:`.block_cholesky.jacobi_cholesky`). Every solve is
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
from .block_cholesky import SPARSE_FILL, jacobi_cholesky
from .sparse_cholesky import NormalCholesky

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


def _int(a) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.int64)


class NormalStructure:
    """The symbolic part of the factorisation of A (m, n) CSR, computed once: the box rows
    (:func:`_box_rows`, eliminated by their diagonal Schur complement), the other rows R and
    the factor pattern of A_R D̃² A_Rᵀ (``chol``: the sparse symbolic Cholesky, or ``None`` for
    a dense factor), as the arrays the compiled kernels take."""

    def __init__(self, A: sp.csr_matrix) -> None:
        self.A = sp.csr_matrix(A, dtype=float)
        self.A.sum_duplicates()
        self.absA = abs(self.A)
        self.m, self.n = self.A.shape
        self.box, self.bj, self.bk, self.alpha, self.gamma = _box_rows(self.A)
        self.rest = np.setdiff1d(np.arange(self.m), self.box)
        self.A_R = self.A[self.rest].tocsr()
        self.csr = (_int(self.A.indptr), _int(self.A.indices), np.ascontiguousarray(self.A.data))
        self.rows = (_int(self.rest), _int(self.box), _int(self.bj))
        mR = self.rest.size
        chol = NormalCholesky(self.A_R) if mR > 1 else None
        if chol is not None and chol.fill > SPARSE_FILL * mR * (mR + 1) / 2:
            chol = None
        self.chol = chol
        if chol is not None:
            self.Lp, self.Li, self.perm = chol.Lp, chol.Li, chol.perm
        else:                        # dense: the lower triangle by columns, diagonal first
            cols, rows = np.triu_indices(mR)
            self._lower = (rows, cols)
            self.Lp = _int(np.concatenate([[0], np.cumsum(np.arange(mR, 0, -1))]))
            self.Li, self.perm = _int(rows), _int(np.arange(mR))

    def factor(self, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Lx, scale) of A_R diag(d) A_Rᵀ for the weights d (n,) ≥ 0 (the pattern
        ``Lp``, ``Li``, ``perm``)."""
        if self.chol is not None:
            f = self.chol.factor(d)
            return f.Lx, f.scale
        if not self.rest.size:
            return np.zeros(0), np.zeros(0)
        K = (self.A_R.multiply(d) @ self.A_R.T).toarray()
        s, L = jacobi_cholesky(K[None])
        return np.ascontiguousarray(L[0][self._lower]), s[0]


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
        n, m = st.n, st.m
        self.beta, self.rho = np.ascontiguousarray(beta, float), np.ascontiguousarray(rho, float)
        self.eta, self.rho_sigma = float(eta), float(rho_sigma)
        wy2 = self.w[:n] ** 2
        # box rows B: S_BB = diag(h), S_BR = α w_j² a_Rjᵀ, S_Bσ = e (eliminated first)
        wj2, wk2, al, ga = wy2[st.bj], wy2[st.bk], st.alpha, st.gamma
        h = al ** 2 * wj2 + ga ** 2 * wk2
        e = al * wj2 + ga * wk2
        d_rr, v_rs = wy2.copy(), wy2.copy()
        d_rr[st.bj] = wj2 * ga ** 2 * wk2 / h
        v_rs[st.bj] = wj2 * ga * wk2 * (ga - al) / h
        Lx, scale = st.factor(d_rr)
        factor = (st.Lp, st.Li, Lx, st.perm, scale)
        # σ-row border of S': k0 = A_R v, κ0 = Σ w_y² + w_s² − Σ e²/h; Schur complement
        k0 = st.A_R @ v_rs
        t2 = nk.block_solve(*factor, k0[:, None])[:, 0]
        kappa = float(wy2.sum() + w[n] ** 2 - (e ** 2 / h).sum())
        schur = max(kappa - float(k0 @ t2), w[n] ** 2)
        self._s = (*st.csr, n, *st.rows, st.alpha, wj2, h, e, k0, t2, schur, *factor)
        # dense columns y_d, y_a: V (m + 1, 2) = their columns of Ã times w
        V = np.zeros((m + 1, 2))
        V[:m, 0], V[m, 0] = -w[n + 1] * beta, -w[n + 1] * eta
        V[:m, 1], V[m, 1] = -w[n + 2] * rho, -w[n + 2] * rho_sigma
        Z = nk.s_solve(*self._s, V)
        self._w = (V, Z, np.linalg.cholesky(np.eye(2) + V.T @ Z))
        # ‖Ã D‖ by rows (∞-norm), the scale of the achieved accuracy
        self.opnorm = max(float((st.absA @ w[:n] + np.abs(beta) * w[n + 1]
                                 + np.abs(rho) * w[n + 2]).max(initial=0.0)),
                          float(w[:n + 1].sum() + abs(eta) * w[n + 1]
                                + abs(rho_sigma) * w[n + 2]))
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
