"""Compiled kernels of the normal-equations projection of Karmarkar's method.

One :func:`project` call is one least-squares solve of :class:`.normal_equations.NormalProjector`
— Ã D F, the solve with K = Ã D² Ãᵀ (box rows eliminated, the σ row by its Schur complement, the
two dense columns by Woodbury), the residual F − D Ãᵀ u and its iterative refinement — in one
compiled call (a NumPy/SciPy version cost ~0.5 ms of call overhead per solve on NETLIB's
200-row problems). Shapes: A (m, n) CSR (``Ap``, ``Aj``, ``Ax``), the iterate w (N = n + 3,);
``rest`` (m_R,) the rows left after the box rows ``box`` (k,) (columns ``bj`` (k,)); the
Cholesky factor of A_R D̃² A_Rᵀ as CSC ``Lp``, ``Li``, ``Lx`` (diagonal first in every column) of
the rows ``perm`` (new position → index into ``rest``), Jacobi ``scale`` (m_R,), as
:mod:`.sparse_cholesky` makes it.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .sparse_cholesky import _backward, _forward


@njit(cache=True)
def times_ad(Ap, Aj, Ax, w, beta, rho, eta, rho_sigma, F):
    """Ã D F (m + 1, p) for F (N, p)."""
    n, m, p = w.size - 3, Ap.size - 1, F.shape[1]
    out = np.empty((m + 1, p))
    for c in range(p):
        fd, fa = w[n + 1] * F[n + 1, c], w[n + 2] * F[n + 2, c]
        s = w[n] * F[n, c] - eta * fd - rho_sigma * fa
        for j in range(n):
            s += w[j] * F[j, c]
        out[m, c] = s
        for i in range(m):
            t = -beta[i] * fd - rho[i] * fa
            for k in range(Ap[i], Ap[i + 1]):
                t += Ax[k] * w[Aj[k]] * F[Aj[k], c]
            out[i, c] = t
    return out


@njit(cache=True)
def times_dat(Ap, Aj, Ax, w, beta, rho, eta, rho_sigma, U):
    """D Ãᵀ U (N, p) for U (m + 1, p)."""
    n, m, p = w.size - 3, Ap.size - 1, U.shape[1]
    out = np.zeros((n + 3, p))
    for c in range(p):
        us = U[m, c]
        bd = 0.0
        ba = 0.0
        for i in range(m):
            ui = U[i, c]
            bd += beta[i] * ui
            ba += rho[i] * ui
            for k in range(Ap[i], Ap[i + 1]):
                out[Aj[k], c] += Ax[k] * ui
        for j in range(n):
            out[j, c] = w[j] * (out[j, c] + us)
        out[n, c] = w[n] * us
        out[n + 1, c] = w[n + 1] * (-bd - eta * us)
        out[n + 2, c] = w[n + 2] * (-ba - rho_sigma * us)
    return out


@njit(cache=True)
def block_solve(Lp, Li, Lx, perm, scale, G):
    """(A_R D̃² A_Rᵀ)⁻¹ G for G (m_R, p) by the factor (dependent rows' components 0)."""
    mR, p = G.shape
    X = np.empty((mR, p))
    for k in range(mR):
        r = perm[k]
        for c in range(p):
            X[k, c] = G[r, c] * scale[r]
    _forward(Lp, Li, Lx, X)
    _backward(Lp, Li, Lx, X)
    out = np.empty((mR, p))
    for k in range(mR):
        r = perm[k]
        for c in range(p):
            out[r, c] = X[k, c] * scale[r]
    return out


@njit(cache=True)
def s_solve(Ap, Aj, Ax, n, rest, box, bj, alpha, wj2, h, e, k0, t2, schur,
            Lp, Li, Lx, perm, scale, G):
    """S⁻¹ G (m + 1, p) for G (m + 1, p): the box rows eliminated (diagonal h, coupling
    α w_j² to the other rows, e to the σ row), the σ row by its Schur complement ``schur``
    (k0 = A_R v, t2 = (A_R D̃² A_Rᵀ)⁻¹ k0), the box rows back-substituted."""
    m, p = Ap.size - 1, G.shape[1]
    mR, nb = rest.size, box.size
    corr = np.zeros(n)
    gR = np.empty((mR, p))
    gs = np.empty(p)
    out = np.empty((m + 1, p))
    for c in range(p):
        gs[c] = G[m, c]
        for q in range(nb):
            gb = G[box[q], c] / h[q]
            corr[bj[q]] = alpha[q] * wj2[q] * gb
            gs[c] -= e[q] * gb
        for r in range(mR):
            i = rest[r]
            t = G[i, c]
            for k in range(Ap[i], Ap[i + 1]):
                t -= Ax[k] * corr[Aj[k]]
            gR[r, c] = t
        for q in range(nb):
            corr[bj[q]] = 0.0
    t = block_solve(Lp, Li, Lx, perm, scale, gR)
    for c in range(p):
        xs = gs[c]
        for r in range(mR):
            xs -= k0[r] * t[r, c]
        xs /= schur
        out[m, c] = xs
        for r in range(mR):
            out[rest[r], c] = t[r, c] - t2[r] * xs
        for r in range(mR):               # A_Rᵀ x_R, read at the box columns
            i = rest[r]
            xr = out[i, c]
            for k in range(Ap[i], Ap[i + 1]):
                corr[Aj[k]] += Ax[k] * xr
        for q in range(nb):
            out[box[q], c] = (G[box[q], c] - alpha[q] * wj2[q] * corr[bj[q]]
                              - e[q] * xs) / h[q]
        corr[:] = 0.0
    return out


@njit(cache=True)
def k_solve(Ap, Aj, Ax, n, rest, box, bj, alpha, wj2, h, e, k0, t2, schur,
            Lp, Li, Lx, perm, scale, V, Z, cap, G):
    """K⁻¹ G (m + 1, p): S⁻¹ G and the Woodbury correction over the dense columns V (m + 1, 2)
    (Z = S⁻¹ V, ``cap`` the lower Cholesky factor (2, 2) of I + VᵀZ)."""
    x = s_solve(Ap, Aj, Ax, n, rest, box, bj, alpha, wj2, h, e, k0, t2, schur,
                Lp, Li, Lx, perm, scale, G)
    for c in range(x.shape[1]):
        y0 = 0.0
        y1 = 0.0
        for i in range(x.shape[0]):
            y0 += V[i, 0] * x[i, c]
            y1 += V[i, 1] * x[i, c]
        z0 = y0 / cap[0, 0]                      # cap capᵀ (c0, c1) = (y0, y1)
        z1 = (y1 - cap[1, 0] * z0) / cap[1, 1]
        c1 = z1 / cap[1, 1]
        c0 = (z0 - cap[1, 0] * c1) / cap[0, 0]
        for i in range(x.shape[0]):
            x[i, c] -= Z[i, 0] * c0 + Z[i, 1] * c1
    return x


@njit(cache=True)
def project(Ap, Aj, Ax, w, beta, rho, eta, rho_sigma, rest, box, bj, alpha, wj2, h, e,
            k0, t2, schur, Lp, Li, Lx, perm, scale, V, Z, cap, F, refine):
    """(u (m + 1, p), r = F − D Ãᵀ u (N, p), ‖Ã D r‖∞) of min ‖D Ãᵀ u − F‖ for F (N, p), with
    at most ``refine`` passes of iterative refinement on the exact operator while ‖Ã D r‖∞
    falls."""
    n = w.size - 3
    u = k_solve(Ap, Aj, Ax, n, rest, box, bj, alpha, wj2, h, e, k0, t2, schur,
                Lp, Li, Lx, perm, scale, V, Z, cap,
                times_ad(Ap, Aj, Ax, w, beta, rho, eta, rho_sigma, F))
    r = F - times_dat(Ap, Aj, Ax, w, beta, rho, eta, rho_sigma, u)
    err = np.abs(times_ad(Ap, Aj, Ax, w, beta, rho, eta, rho_sigma, r)).max()
    fmax = np.abs(F).max()
    for _ in range(refine):
        if not err > 1e-15 * (fmax + 1e-300):
            break
        du = k_solve(Ap, Aj, Ax, n, rest, box, bj, alpha, wj2, h, e, k0, t2, schur,
                     Lp, Li, Lx, perm, scale, V, Z, cap,
                     times_ad(Ap, Aj, Ax, w, beta, rho, eta, rho_sigma, r))
        u_new = u + du
        r_new = F - times_dat(Ap, Aj, Ax, w, beta, rho, eta, rho_sigma, u_new)
        err_new = np.abs(times_ad(Ap, Aj, Ax, w, beta, rho, eta, rho_sigma, r_new)).max()
        if not err_new < err:
            break
        u, r, err = u_new, r_new, err_new
    return u, r, err
