"""Loader of the small Maros–Meszaros QPs in tests/data/maros (see the README.txt there)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.io
import scipy.sparse as sp

DATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "maros"


def load(name: str):
    """(P, q, r, G, h, A, b, lb, ub) of a MAT file (l ≤ A x ≤ u, last n rows the bounds):
    min ½xᵀPx + qᵀx + r s.t. G x ≤ h, A x = b, lb ≤ x ≤ ub (dense arrays, ±inf for no bound)."""
    m = scipy.io.loadmat(DATA / f"{name}.mat")
    P = sp.csc_matrix(m["P"]).toarray()
    q = m["q"].ravel().astype(float)
    r = float(np.ravel(m["r"])[0])
    A = sp.csc_matrix(m["A"]).toarray()
    n = int(np.ravel(m["n"])[0])
    lo = np.where(m["l"].ravel() <= -1e20, -np.inf, m["l"].ravel())
    up = np.where(m["u"].ravel() >= 1e20, np.inf, m["u"].ravel())
    Ac, lc, uc = A[:-n], lo[:-n], up[:-n]
    eq = lc == uc
    G = np.vstack([Ac[~eq & np.isfinite(uc)], -Ac[~eq & np.isfinite(lc)]])
    h = np.concatenate([uc[~eq & np.isfinite(uc)], -lc[~eq & np.isfinite(lc)]])
    return P, q, r, G, h, Ac[eq], uc[eq], lo[-n:], up[-n:]
