"""Crossover from a near-optimal interior point of min cᵀx, A x = b, x ≥ 0 to a checked vertex.

An interior method's x converges to the optimal face, but its dual estimates are loose where
x_j → 0, and recovering exact duals from x alone is a dense bounded least squares. A crossover
uses the interior point only to guess which columns matter and lets a simplex finish:

1. the restricted LP keeps the columns an optimal basis is likely to use — those with a large
   basic indicator x_j/(x_j + d_j) (near 1 on an optimal basis, also on the degenerate columns
   at zero that it needs; near 0 on the nonbasic ones) — and fixes the others at zero;
2. the own simplex solves it (``linprog(method="simplex")``: presolve, scaling, the compiled
   dense two-phase simplex on the m × k restricted rows, certified on the restricted LP), giving
   a vertex and exact row duals y = B⁻ᵀc_B;
3. the columns left out are priced, d = c − Aᵀy: those with a negative reduced cost (relative
   to their size 1 + |c_j| + (|A|ᵀ|y|)_j, the certificate's measure) join the restricted LP
   and it is solved again (column generation), until none prices out or ``rounds`` end; each
   such round also grows the restricted LP by the indicator's order to :data:`GROWTH` times its
   size, so the rounds reach the whole LP at worst (d6cube: its dual-degenerate optimum priced
   out 30–60 columns per round, 20 rounds did not reach a certified vertex).

The restricted LP is feasible when it holds the support of x (a subset of the feasible set
otherwise: more columns are added by the indicator's order, as when its simplex ends with
``numerical_error``), and bounded because the LP is.
Its vertex, extended by zeros, is optimal for the whole LP once no column prices out — which
the caller's certificate then checks on its own problem.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

#: a left-out column joins the restricted LP when its relative reduced cost is below −this
PRICE_TOL = 1e-9
#: basic indicator above which a column is kept in the first restricted LP
KEEP = 1e-3
#: a round that adds priced-out columns also grows the restricted LP to this many times its
#: size by the indicator's order
GROWTH = 1.25


@dataclass
class Crossed:
    """An accepted vertex of the whole LP: x (n,), its row duals y (m,), the columns of the
    last restricted LP (k,), the simplex solves it took and their pivots."""

    x: np.ndarray
    y: np.ndarray
    columns: np.ndarray
    solves: int
    pivots: int


def first_columns(indicator: np.ndarray, m: int) -> np.ndarray:
    """The columns (sorted indices) of the first restricted LP: basic indicator (n,) ≥
    :data:`KEEP`, and at least the ``m`` + m/2 largest (room for a degenerate basis)."""
    order = np.argsort(-indicator, kind="stable")
    top = order[:min(indicator.size, m + m // 2)]
    return np.union1d(top, np.flatnonzero(indicator >= KEEP))


def priced_out(c: np.ndarray, A: sp.csr_matrix, y: np.ndarray, AT_abs: sp.csr_matrix
               ) -> np.ndarray:
    """(n,) relative reduced costs −(c − Aᵀy)_j / (1 + |c_j| + (|A|ᵀ|y|)_j): positive where a
    column prices out (the certificate's dual-residual measure of column j)."""
    d = c - A.T @ y
    return -d / (1.0 + np.abs(c) + AT_abs @ np.abs(y))


def crossover(c: np.ndarray, A: sp.csr_matrix, b: np.ndarray, indicator: np.ndarray,
              accept: Callable[[np.ndarray, np.ndarray], bool], rounds: int = 20,
              max_add: int | None = None) -> Crossed | None:
    """A vertex of min cᵀx, A x = b, x ≥ 0 (A (m, n) sparse, b (m,), c (n,)) from the basic
    indicator (n,) of a near-optimal interior point (the module docstring).

    Args:
        accept: ``accept(x (n,), y (m,))`` — the caller's certificate of a vertex; it ends the
            rounds (a column whose reduced cost is negative only within the certificate's
            tolerance need not enter).
        rounds: simplex solves at most (column generation rounds).
        max_add: columns added per round at most (most negative reduced costs first; default
            max(50, m): a dual-degenerate optimum makes each round's duals price out other
            columns).

    Returns the accepted vertex, or ``None`` when none was accepted: no restricted LP was
    solved to a certified optimum, a vertex that no column prices out of (above
    :data:`PRICE_TOL`) was not accepted, or the rounds ran out.
    """
    from .lp import linprog     # lp imports karmarkar, which imports this module

    A = sp.csr_matrix(A)
    m, n = A.shape
    if indicator.shape != (n,):
        raise ValueError(f"crossover: indicator must be ({n},), got {indicator.shape}")
    max_add = max(50, m) if max_add is None else max_add
    AT_abs = abs(A).T.tocsr()
    order = np.argsort(-indicator, kind="stable")
    cols = first_columns(indicator, m)
    solves = pivots = 0
    while solves < rounds:
        r = linprog(c[cols], A_eq=A[:, cols], b_eq=b, bounds=(0, None), method="simplex")
        solves += 1
        pivots += int(r.iterations)
        if r.status_name in ("infeasible", "numerical_error") and cols.size < n:
            # the support of the optimum is not inside (or so nearly not that phase 1 ends
            # on an infeasibility of round-off size, its ray not certified: perold): the next
            # columns by the indicator
            cols = np.union1d(cols, order[:min(n, 2 * cols.size)])
            continue
        if r.status_name != "optimal" or r.y_eq is None:
            return None
        x = np.zeros(n)
        x[cols] = r.x
        y = np.asarray(r.y_eq, float)
        if accept(x, y):
            return Crossed(x, y, cols, solves, pivots)
        viol = priced_out(c, A, y, AT_abs)
        viol[cols] = -np.inf
        enter = np.flatnonzero(viol > PRICE_TOL)
        if not enter.size:
            return None
        enter = enter[np.argsort(-viol[enter], kind="stable")[:max_add]]
        # and the next columns by the indicator, GROWTH times the restricted LP at least: the
        # rounds end on the whole LP at worst (a dual-degenerate optimum can price out a few
        # columns per round for many rounds)
        grow = order[:min(n, int(GROWTH * cols.size))]
        cols = np.union1d(np.union1d(cols, enter), grow)
    return None
