"""Compiled kernels of the normal-equations projection of Karmarkar's method.

:func:`box_weights` and :func:`border` set up one factorisation (around the Cholesky factor
of :mod:`.sparse_cholesky` or LAPACK); one :func:`project` call is one least-squares solve of :class:`.normal_equations.NormalProjector`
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
    return half_r(Lp, Li, Lx, perm, scale, half_rt(Lp, Li, Lx, perm, scale, G))


@njit(cache=True)
def box_weights(w, bj, bk, alpha, gamma):
    """(w_j² (k,), h (k,), e (k,), d̃ (n,), v (n,)) of the box rows α z_j + γ s_k = b_i at the
    iterate w: S_BB = diag(h), h = α² w_j² + γ² w_k², the σ-row coupling e = α w_j² + γ w_k²,
    the weights d̃ = w_y² of A_R D̃² A_Rᵀ (w_j² γ² w_k² / h at the box columns) and the σ-row
    border v of S' (w_j² γ w_k² (γ − α) / h there)."""
    n = w.size - 3
    d = w[:n] ** 2
    v = d.copy()
    nb = bj.size
    wj2 = np.empty(nb)
    h = np.empty(nb)
    e = np.empty(nb)
    for q in range(nb):
        a, g = alpha[q], gamma[q]
        wj2[q] = w[bj[q]] ** 2
        wk2 = w[bk[q]] ** 2
        h[q] = a * a * wj2[q] + g * g * wk2
        e[q] = a * wj2[q] + g * wk2
        d[bj[q]] = wj2[q] * g * g * wk2 / h[q]
        v[bj[q]] = wj2[q] * g * wk2 * (g - a) / h[q]
    return wj2, h, e, d, v


@njit(cache=True)
def border(Ap, Aj, Ax, w, beta, rho, eta, rho_sigma, rest, box, bj, alpha, wj2, h, e, v,
           Lp, Li, Lx, perm, scale):
    """The rest of one factorisation after the Cholesky factor of A_R D̃² A_Rᵀ: (k0 = A_R v,
    t2 = (A_R D̃² A_Rᵀ)⁻¹ k0, the σ row's Schur complement, V (m + 1, 2) the dense columns of
    Ã D, Z = S⁻¹ V, the lower Cholesky factor (2, 2) of I + VᵀZ — NaN when that is not
    positive definite —, ‖Ã D‖∞)."""
    n, m, mR = w.size - 3, Ap.size - 1, rest.size
    k0 = np.empty((mR, 1))
    for r in range(mR):
        i = rest[r]
        t = 0.0
        for k in range(Ap[i], Ap[i + 1]):
            t += Ax[k] * v[Aj[k]]
        k0[r, 0] = t
    t2 = block_solve(Lp, Li, Lx, perm, scale, k0)[:, 0]
    kappa = w[n] ** 2
    for j in range(n):
        kappa += w[j] ** 2
    for q in range(bj.size):
        kappa -= e[q] ** 2 / h[q]
    for r in range(mR):
        kappa -= k0[r, 0] * t2[r]
    schur = max(kappa, w[n] ** 2)
    V = np.zeros((m + 1, 2))
    for i in range(m):
        V[i, 0] = -w[n + 1] * beta[i]
        V[i, 1] = -w[n + 2] * rho[i]
    V[m, 0], V[m, 1] = -w[n + 1] * eta, -w[n + 2] * rho_sigma
    k0v = k0[:, 0].copy()
    Z = s_solve(Ap, Aj, Ax, n, rest, box, bj, alpha, wj2, h, e, k0v, t2, schur,
                Lp, Li, Lx, perm, scale, V)
    c = np.zeros((2, 2))
    for a in range(2):
        for b in range(2):
            c[a, b] = (1.0 if a == b else 0.0) + (V[:, a] * Z[:, b]).sum()
    cap = np.zeros((2, 2))
    cap[0, 0] = np.sqrt(c[0, 0]) if c[0, 0] > 0 else np.nan
    cap[1, 0] = c[1, 0] / cap[0, 0]
    rest11 = c[1, 1] - cap[1, 0] ** 2
    cap[1, 1] = np.sqrt(rest11) if rest11 > 0 else np.nan
    opnorm = abs(eta) * w[n + 1] + abs(rho_sigma) * w[n + 2] + w[n]
    for j in range(n):
        opnorm += w[j]
    for i in range(m):
        t = abs(beta[i]) * w[n + 1] + abs(rho[i]) * w[n + 2]
        for k in range(Ap[i], Ap[i + 1]):
            t += abs(Ax[k]) * w[Aj[k]]
        opnorm = max(opnorm, t)
    return k0v, t2, schur, V, Z, cap, opnorm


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


# -- the bordered least squares of bordered_ls by preconditioned LSQR ---------------------------
@njit(cache=True)
def half_rt(Lp, Li, Lx, perm, scale, G):
    """R⁻ᵀ G (m, p), K = RᵀR with R = Lᵀ P S⁻¹ (half of :func:`block_solve`)."""
    m, p = G.shape
    X = np.empty((m, p))
    for k in range(m):
        r = perm[k]
        for c in range(p):
            X[k, c] = G[r, c] * scale[r]
    _forward(Lp, Li, Lx, X)
    return X


@njit(cache=True)
def half_r(Lp, Li, Lx, perm, scale, G):
    """R⁻¹ G (m, p) (the other half: block_solve(G) = half_r(half_rt(G)))."""
    m, p = G.shape
    X = G.copy()
    _backward(Lp, Li, Lx, X)
    out = np.empty((m, p))
    for k in range(m):
        r = perm[k]
        for c in range(p):
            out[r, c] = X[k, c] * scale[r]
    return out


@njit(cache=True)
def bordered_times(Ap, Aj, Ax, w, M_db, m_bc, m_dc, U):
    """M U (n + k, p) for U (m + 1, p), M = [diag(w) Aᵀ  m_bc; M_db  m_dc] (A (m, n) CSR,
    M_db (k, m), m_bc (n,), m_dc (k,))."""
    m, n, k, p = Ap.size - 1, w.size, M_db.shape[0], U.shape[1]
    out = np.zeros((n + k, p))
    for c in range(p):
        ul = U[m, c]
        for i in range(m):
            ui = U[i, c]
            for q in range(Ap[i], Ap[i + 1]):
                out[Aj[q], c] += Ax[q] * ui
        for j in range(n):
            out[j, c] = w[j] * out[j, c] + m_bc[j] * ul
        for q in range(k):
            s = m_dc[q] * ul
            for i in range(m):
                s += M_db[q, i] * U[i, c]
            out[n + q, c] = s
    return out


@njit(cache=True)
def bordered_times_t(Ap, Aj, Ax, w, M_db, m_bc, m_dc, V):
    """Mᵀ V (m + 1, p) for V (n + k, p) (M as in :func:`bordered_times`)."""
    m, n, k, p = Ap.size - 1, w.size, M_db.shape[0], V.shape[1]
    out = np.empty((m + 1, p))
    for c in range(p):
        for i in range(m):
            s = 0.0
            for q in range(Ap[i], Ap[i + 1]):
                s += Ax[q] * w[Aj[q]] * V[Aj[q], c]
            for q in range(k):
                s += M_db[q, i] * V[n + q, c]
            out[i, c] = s
        s = 0.0
        for j in range(n):
            s += m_bc[j] * V[j, c]
        for q in range(k):
            s += m_dc[q] * V[n + q, c]
        out[m, c] = s
    return out


@njit(cache=True)
def precondition(Lp, Li, Lx, perm, scale, c_norm, Z, transpose):
    """P⁻¹ Z, or P⁻ᵀ Z when ``transpose``, for Z (m + 1, p); P = diag(R, c_norm), R the
    factor of the blocks' normal matrix."""
    m = Z.shape[0] - 1
    out = np.empty_like(Z)
    if transpose:
        out[:m] = half_rt(Lp, Li, Lx, perm, scale, Z[:m])
    else:
        out[:m] = half_r(Lp, Li, Lx, perm, scale, Z[:m])
    out[m] = Z[m] / c_norm
    return out
