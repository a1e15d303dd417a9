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
The blocks of A_R D̃² A_Rᵀ (independent row/column groups, from
:func:`.bordered_ls.block_groups`) are factorised by :mod:`.block_cholesky`: small equal-shape
blocks by one batched dense Cholesky, a large block by the sparse Cholesky of
:mod:`.sparse_cholesky` (minimum-degree ordering and symbolic analysis once, dependent rows'
pivots replaced) while its factor stays sparse, else by LAPACK. Safeguard for the
near-singular pivots of a degenerate vertex or of dependent rows: every block is scaled to unit
diagonal (Jacobi) and gets a regularisation 1e-14·I (raised ×10³ while the factorisation fails),
and the solution is refined on the exact operator (iterative refinement, at most ``_REFINE``
passes, while ‖Ã D r‖ falls). :attr:`NormalProjector.accuracy` reports what the refined
projection achieved, so that the caller can fall back to QR (:mod:`.bordered_ls`) where it is
not enough. The symbolic structure (box rows, blocks, index arrays, sparse patterns) is
computed once per problem (:class:`NormalStructure`); each iterate refactors the numbers only.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp

from .block_cholesky import BlockCholesky
from .bordered_ls import block_groups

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
    (:func:`_box_rows`, eliminated by their diagonal Schur complement) and the blocks of the
    other rows R (their A_R D̃² A_Rᵀ factorised by :class:`.block_cholesky.BlockCholesky`)."""

    def __init__(self, A: sp.csr_matrix) -> None:
        self.A = sp.csr_matrix(A)
        self.AT = self.A.T.tocsr()
        self.absA = abs(self.A)
        self.m, self.n = self.A.shape
        self.box, self.bj, self.bk, self.alpha, self.gamma = _box_rows(self.A)
        self.rest = np.setdiff1d(np.arange(self.m), self.box)
        self.A_R = self.A[self.rest].tocsr()
        self.AT_R = self.A_R.T.tocsr()
        self.blocks = BlockCholesky(block_groups(self.A_R), self.rest.size, self.n)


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
        self.st, self.w = st, w
        n, m = st.n, st.m
        self.beta, self.rho, self.eta, self.rho_sigma = beta, rho, eta, rho_sigma
        wy2 = w[:n] ** 2
        # box rows B: S_BB = diag(h), S_BR = α w_j² a_Rjᵀ, S_Bσ = e (eliminated first)
        wj2, wk2, al, ga = wy2[st.bj], wy2[st.bk], st.alpha, st.gamma
        self.h = al ** 2 * wj2 + ga ** 2 * wk2
        self.e = al * wj2 + ga * wk2
        d_rr, v_rs = wy2.copy(), wy2.copy()
        d_rr[st.bj] = wj2 * ga ** 2 * wk2 / self.h
        v_rs[st.bj] = wj2 * ga * wk2 * (ga - al) / self.h
        self.factor = st.blocks.factor(d_rr)
        # σ-row border of S': k0 = A_R v, κ0 = Σ w_y² + w_s² − Σ e²/h; Schur complement s
        self.k0 = st.A_R @ v_rs
        self.t2 = self._block_solve(self.k0[:, None])[:, 0]
        kappa = float(wy2.sum() + w[n] ** 2 - (self.e ** 2 / self.h).sum())
        self.schur = max(kappa - float(self.k0 @ self.t2), w[n] ** 2)
        # dense columns y_d, y_a: V (m + 1, 2) = their columns of Ã times w
        V = np.zeros((m + 1, 2))
        V[:m, 0], V[m, 0] = -w[n + 1] * beta, -w[n + 1] * eta
        V[:m, 1], V[m, 1] = -w[n + 2] * rho, -w[n + 2] * rho_sigma
        self.V = V
        self.Z = self._s_solve(V)
        self.cap = sla.cho_factor(np.eye(2) + V.T @ self.Z, lower=True, check_finite=False)
        # ‖Ã D‖ by rows (∞-norm), the scale of the achieved accuracy
        self.opnorm = max(float((st.absA @ w[:n] + np.abs(beta) * w[n + 1]
                                 + np.abs(rho) * w[n + 2]).max(initial=0.0)),
                          float(w[:n + 1].sum() + abs(eta) * w[n + 1]
                                + abs(rho_sigma) * w[n + 2]))
        self.accuracy = 0.0

    def _block_solve(self, G: np.ndarray) -> np.ndarray:
        """(A_R D̃² A_Rᵀ + δ)⁻¹ G = R⁻¹R⁻ᵀ G for G (m_R, p); rows in no block get 0."""
        return self.factor.solve_r(self.factor.solve_rt(G))

    def _s_solve(self, G: np.ndarray) -> np.ndarray:
        """S⁻¹ G for G (m + 1, p): the box rows eliminated, then the σ row by its Schur
        complement, then the box rows back-substituted."""
        st, m = self.st, self.st.m
        wj2 = self.w[st.bj] ** 2
        gB = G[st.box] / self.h[:, None]
        corr = np.zeros((st.n, G.shape[1]))
        corr[st.bj] = (st.alpha * wj2)[:, None] * gB
        gR = G[st.rest] - st.A_R @ corr
        gs = G[m] - self.e @ gB
        t = self._block_solve(gR)
        xs = (gs - self.k0 @ t) / self.schur
        xR = t - np.outer(self.t2, xs)
        out = np.empty_like(G)
        out[st.rest], out[m] = xR, xs
        aRx = (st.AT_R @ xR)[st.bj]
        out[st.box] = gB - ((st.alpha * wj2)[:, None] * aRx + self.e[:, None] * xs) \
            / self.h[:, None]
        return out

    def _k_solve(self, G: np.ndarray) -> np.ndarray:
        """K⁻¹ G (Woodbury over the two dense columns)."""
        x = self._s_solve(G)
        corr = sla.cho_solve(self.cap, self.V.T @ x, check_finite=False)
        return x - self.Z @ corr

    # -- the exact operator --------------------------------------------------------------------
    def _times_AD(self, F: np.ndarray) -> np.ndarray:
        """Ã D F for F (N, p) → (m + 1, p)."""
        n = self.st.n
        G = self.w[:, None] * F
        top = self.st.A @ G[:n] - np.outer(self.beta, G[n + 1]) - np.outer(self.rho, G[n + 2])
        bottom = G[:n].sum(axis=0) + G[n] - self.eta * G[n + 1] - self.rho_sigma * G[n + 2]
        return np.vstack([top, bottom[None]])

    def _times_DAt(self, U: np.ndarray) -> np.ndarray:
        """D Ãᵀ U for U (m + 1, p) → (N, p)."""
        m = self.st.m
        ub, us = U[:m], U[m]
        out = np.vstack([self.st.AT @ ub + us[None], us[None],
                         (-self.beta @ ub - self.eta * us)[None],
                         (-self.rho @ ub - self.rho_sigma * us)[None]])
        return self.w[:, None] * out

    def solve(self, F: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(u (m + 1, p), residual F − D Ãᵀ u (N, p)) of min ‖D Ãᵀ u − F‖ for F (N, p).

        Sets ``accuracy`` = ‖Ã D r‖∞ / (‖Ã D‖∞ ‖r‖∞): 0 for an exact projection, of the order
        of the round-off when the factorisation is good (the caller falls back to QR when not).
        """
        F = np.asarray(F, float).reshape(F.shape[0], -1)
        u = self._k_solve(self._times_AD(F))
        r = F - self._times_DAt(u)
        err = np.abs(self._times_AD(r)).max(initial=0.0)
        for _ in range(_REFINE):
            if not err > 1e-15 * (np.abs(F).max(initial=0.0) + 1e-300):
                break
            du = self._k_solve(self._times_AD(r))
            u_new = u + du
            r_new = F - self._times_DAt(u_new)
            err_new = np.abs(self._times_AD(r_new)).max(initial=0.0)
            if not err_new < err:
                break
            u, r, err = u_new, r_new, err_new
        size = self.opnorm * float(np.abs(r).max(initial=0.0))
        self.accuracy = err / size if size > 0 else (0.0 if err == 0 else np.inf)
        if not np.isfinite(self.accuracy):
            self.accuracy = np.inf
        return u, r
