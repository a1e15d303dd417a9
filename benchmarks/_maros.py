"""Loader of the small Maros–Meszaros QPs in tests/data/maros (see the README.txt there)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.io
import scipy.sparse as sp

DATA = Path(__file__).resolve().parents[1] / "tests" / "data" / "maros"
# reference optima (objective incl. r): Maros & Meszaros 00README.QP, 8 digits, see README.txt
# there; HS268: the true optimum 0 (the table gives 5.7310705e-07)
REFERENCE = {"HS21": -9.9960000e+01, "HS35": 1.1111111e-01, "HS35MOD": 2.5000000e-01,
             "HS51": 8.8817842e-16, "HS52": 5.3266476e+00, "HS53": 4.0930233e+00,
             "HS76": -4.6818182e+00, "HS118": 6.6482045e+02, "HS268": 0.0, "TAME": 0.0,
             "ZECEVIC2": -4.1250000e+00, "QPTEST": 4.3718750e+00, "GENHS28": 9.2717369e-01,
             "LOTSCHD": 2.3984159e+03, "DUALC1": 6.1552508e+03, "DUALC2": 3.5513077e+03,
             "DUALC5": 4.2723233e+02, "DUALC8": 1.8309359e+04, "QAFIRO": -1.5907818e+00,
             "CVXQP1_S": 1.1590718e+04, "QADLITTL": 4.8031886e+05, "QSHARE2B": 1.1703692e+04,
             "DUAL1": 3.5012966e-02, "QPCBLEND": -7.8425409e-03}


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
