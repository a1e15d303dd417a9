"""Rays that prove a standard-form LP min cᵀx, A x = b, x ≥ 0 infeasible or unbounded, found by
Karmarkar's method on an auxiliary LP that is feasible and bounded by construction.

- :func:`farkas_ray` — phase 1: min Σ t  s.t.  A x + diag(s) t = b, x, t ≥ 0 (s_i = sign b_i,
  so x = 0, t = |b| is feasible; the optimum is ≥ 0). Its certified row duals y have
  Aᵀy ≤ 0 (reduced costs of x) and bᵀy = the optimum: when that is positive, y is a Farkas ray
  (no x ≥ 0 has A x = b), checked by :func:`.certificate.check_infeasible`.
- :func:`primal_ray` — min cᵀd  s.t.  A d = 0, Σ d + s = 1, d, s ≥ 0: a certified negative
  optimum gives the ray d (A d = 0, d ≥ 0, cᵀd < 0), checked with a feasible point by
  :func:`.certificate.check_unbounded`.

``solve(c, A, b)`` is Karmarkar's method without ray detection (no recursion).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import scipy.sparse as sp

from .certificate import Certificate, check_infeasible, check_unbounded
from .purify import project_primal

_ZERO = 1e-9    # ray components below this fraction of the largest are taken as zero

Solve = Callable[[np.ndarray, sp.csr_matrix, np.ndarray], object]


def farkas_ray(A: sp.csr_matrix, b: np.ndarray, solve: Solve
               ) -> tuple[np.ndarray | None, Certificate | None]:
    """(ray y (m,), its check) for A x = b, x ≥ 0 (A (m, n) CSR, b (m,)); (None, None) when
    the phase-1 LP is not certified optimal, (y, failed check) when y is no ray."""
    m, n = A.shape
    sign = np.where(b < 0, -1.0, 1.0)
    A1 = sp.hstack([A, sp.diags(sign)]).tocsr()
    c1 = np.concatenate([np.zeros(n), np.ones(m)])
    r = solve(c1, A1, b)
    if r.status != 0:
        return None, None
    cert = check_infeasible(None, None, A, b, np.zeros(n), np.full(n, np.inf), None, r.y)
    return r.y, cert


def primal_ray(c: np.ndarray, A: sp.csr_matrix, b: np.ndarray, x: np.ndarray, solve: Solve
               ) -> tuple[np.ndarray | None, Certificate | None]:
    """(ray d (n,), the check of (x, d)) for min cᵀx, A x = b, x ≥ 0 with x (n,) a feasible
    point; (None, None) when the auxiliary LP is not certified optimal."""
    m, n = A.shape
    A1 = sp.bmat([[A, sp.csr_matrix((m, 1))], [sp.csr_matrix(np.ones((1, n))), np.ones((1, 1))]],
                 format="csr")
    r = solve(np.append(c, 0.0), A1, np.append(np.zeros(m), 1.0))
    if r.status != 0:
        return None, None
    d = r.x[:n]
    # an interior point: components that vanish at the optimum are round-off above zero; drop
    # them and project the rest back onto A d = 0 (purification, as for x)
    d = project_primal(A, np.zeros(m), np.where(d > _ZERO * d.max(initial=0.0), d, 0.0))
    cert = check_unbounded(c, None, x, d, None, None, A, b, np.zeros(n), np.full(n, np.inf))
    return d, cert
