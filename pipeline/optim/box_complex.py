"""Box's complex method: a derivative-free constrained simplex search (M. J. Box, 1965).

A complex of k points (k = 2n by default) is scattered in a box around the start; the worst point
is reflected through the centroid of the others by ``alpha`` and moved halfway back to the centroid
while it is infeasible or still the worst; a stuck complex collapses halfway towards its best point.
Bounds are enforced by clipping, other constraints by an infinite cost. It is slow — the study's
baseline for position IK and joint rates — and needs no derivatives. Known weakness: with
Clipping can flatten the complex onto a bound face (every point with x_i on its bound), after
which reflections never leave the face; a flattened complex is therefore re-scattered around its
best point with its current size (``_flattened``), the remedy Box's paper leaves implicit in
moving clipped points "a small distance inside" the bound.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass
class ComplexResult:
    """Best point x (n,), its cost, its stop measure, evaluations used, and whether measure < tol."""

    x: np.ndarray
    cost: float
    measure: float
    evals: int
    converged: bool


def box_complex(cost: Callable[[np.ndarray], tuple[float, float]], x0: np.ndarray,
                lower: np.ndarray, upper: np.ndarray, radius: np.ndarray | float, *,
                tol: float, max_evals: int, alpha: float = 1.3, n_points: int | None = None,
                rng: np.random.Generator | None = None) -> ComplexResult:
    """Minimise ``cost`` from ``x0`` (n,) within ``lower`` ≤ x ≤ ``upper``.

    Args:
        cost: x → (value, stop measure); value ``inf`` marks an infeasible point.
        radius: half-width (scalar or (n,)) of the initial scatter around ``x0``.
        tol: stop when the best point's measure is below it.
        max_evals: evaluation budget.
    """
    rng = rng or np.random.default_rng(0)
    x0 = np.asarray(x0, float)
    n = x0.size
    k = n_points or 2 * n
    evals = 0

    def f(x):
        nonlocal evals
        evals += 1
        return cost(x)

    pts = _scatter(x0, radius, lower, upper, rng, k)
    vals = np.array([f(p) for p in pts])
    while evals < max_evals:
        best = int(np.argmin(vals[:, 0]))
        if vals[best, 1] < tol:
            break
        worst = int(np.argmax(vals[:, 0]))
        centroid = (pts.sum(axis=0) - pts[worst]) / (k - 1)
        cand = np.clip(centroid + alpha * (centroid - pts[worst]), lower, upper)
        cv = f(cand)
        tries = 0
        while cv[0] >= vals[worst, 0] and tries < 30 and evals < max_evals:
            cand = 0.5 * (cand + centroid)
            cv = f(cand)
            tries += 1
        if cv[0] >= vals[worst, 0]:
            pts = pts[best] + 0.5 * (pts - pts[best])
            extent = pts.max(axis=0) - pts.min(axis=0)
            if _flattened(extent, lower, upper):
                pts = _scatter(pts[best], extent.max(), lower, upper, rng, k)
            vals = np.array([f(p) for p in pts])
            continue
        pts[worst], vals[worst] = cand, cv
    best = int(np.argmin(vals[:, 0]))
    return ComplexResult(pts[best].copy(), float(vals[best, 0]), float(vals[best, 1]), evals,
                         bool(vals[best, 1] < tol))


def _scatter(centre: np.ndarray, radius: np.ndarray | float, lower: np.ndarray,
             upper: np.ndarray, rng: np.random.Generator, k: int) -> np.ndarray:
    """k points (k, n): ``centre`` clipped to the box, then uniform within ±radius of it, clipped."""
    pts = np.clip(centre + rng.uniform(-1.0, 1.0, size=(k, centre.size)) * radius, lower, upper)
    pts[0] = np.clip(centre, lower, upper)
    return pts


def _flattened(extent: np.ndarray, lower: np.ndarray, upper: np.ndarray,
               ratio: float = 1e-3) -> bool:
    """Whether the complex (per-coordinate extent (n,)) has collapsed in a coordinate that is free
    to move (lower < upper) while it still spans ≥ 1/ratio times that in another."""
    free = upper > lower
    return bool(np.any(free & (extent < ratio * extent.max())) and extent.max() > 0)
