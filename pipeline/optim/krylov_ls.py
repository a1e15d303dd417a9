"""LSQR (Paige & Saunders 1982) for several right-hand sides at once.

min ‖M z − F‖ for F (N, p), each column its own Golub–Kahan bidiagonalisation (the scalars are
(p,) arrays, the operator applied to all columns in one call). Meant for a well-preconditioned
M (the caller folds the preconditioner into ``matvec``/``rmatvec``): then a handful of
iterations reach round-off. A column stops when LSQR's estimate of ‖Mᵀr‖ / (‖M‖ ‖r‖) is below
``atol`` (or its right-hand side or bidiagonalisation vanishes).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

Operator = Callable[[np.ndarray], np.ndarray]


def _normalise(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(X with unit columns, the column norms); zero columns stay zero."""
    norms = np.sqrt(np.einsum("ij,ij->j", X, X))
    return X / np.where(norms > 0, norms, 1.0), norms


def lsqr_columns(matvec: Operator, rmatvec: Operator, F: np.ndarray, atol: float = 1e-15,
                 max_iter: int = 60) -> tuple[np.ndarray, int]:
    """(z (k, p), iterations) minimising ‖M z − F‖ column by column.

    Args:
        matvec: Z (k, p) ↦ M Z (N, p); rmatvec: R (N, p) ↦ Mᵀ R (k, p).
        F: (N, p) right-hand sides.
        atol: per-column stop on the estimate ‖Mᵀr‖ / (‖M‖_F,est ‖r‖).
        max_iter: bidiagonalisation steps at most.
    """
    F = np.asarray(F, float)
    u, beta = _normalise(F)
    v, alpha = _normalise(rmatvec(u))
    z = np.zeros_like(v)
    wv = v.copy()
    phibar, rhobar = beta.copy(), alpha.copy()
    anorm2 = alpha ** 2
    active = (beta > 0) & (alpha > 0)
    it = 0
    while it < max_iter and active.any():
        it += 1
        u, beta = _normalise(matvec(v) - alpha * u)
        v, alpha = _normalise(rmatvec(u) - beta * v)
        anorm2 = anorm2 + alpha ** 2 + beta ** 2
        rho = np.hypot(rhobar, beta)
        safe = np.where(rho > 0, rho, 1.0)
        c, s = rhobar / safe, beta / safe
        theta = s * alpha
        rhobar = -c * alpha
        phi = c * phibar
        phibar = s * phibar
        step = np.where(active, phi / safe, 0.0)
        z += step * wv
        wv = v - (theta / safe) * wv
        # LSQR's estimate of ‖Mᵀr‖ / (‖M‖ ‖r‖) = α |c| / ‖M‖
        active &= (alpha * np.abs(c) > atol * np.sqrt(anorm2)) & (rho > 0) & (alpha > 0)
    return z, it
