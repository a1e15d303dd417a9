"""Guyan (static) condensation, docs/method.md §8.1: masters by the K_ii/M_ii ranking."""

from __future__ import annotations

import numpy as np

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.linalg.condensation import (check_count, check_indices, check_pair,
                                          condensed_stiffness, dense_if_small, iterative_masters,
                                          project, ratio_ranking, static_modes)
from flexarm.pipeline.protocols import ReducedModel, ReductionDefaults

SELECTIONS = ("ratio", "iterative")
WHO = "reduction=guyan"


class Guyan(ReductionDefaults):
    """Guyan reduction to ``n_retained`` physical master DOF.

    Args:
        n_retained: number of masters (reduced coordinates).
        selection: ``ratio`` — the n_retained DOF with the lowest K_ii/M_ii (one ranking, as in
            the study); ``iterative`` — condense the highest-ratio DOF one at a time, re-ranking
            the condensed matrices after each step (dense, for models up to a few thousand DOF).
    """

    def __init__(self, n_retained: int = 8, selection: str = "ratio") -> None:
        self.n_retained = n_retained
        self.selection = selection

    def validate(self) -> None:
        check_count(self.n_retained, "n_retained", 1, np.iinfo(np.int64).max)
        if self.selection not in SELECTIONS:
            raise ConfigError(f"reduction.selection={self.selection!r} is not known; use one of "
                              f"{', '.join(SELECTIONS)}.")

    def reduce(self, K, M, interface: np.ndarray | None = None) -> ReducedModel:
        """T = [I; −K_ss⁻¹K_sm] (N, n_retained) in the original DOF order, K_r = TᵀKT (as the
        Schur complement K_mm − K_ms K_ss⁻¹ K_sm), M_r = TᵀMT. ``interface`` DOF, if given, are
        always masters."""
        N = check_pair(K, M, WHO)
        K, M = dense_if_small(K), dense_if_small(M)
        self.validate()
        n = check_count(self.n_retained, "n_retained", 1, N)
        forced = check_indices([] if interface is None else interface, N, WHO)
        if forced.size > n:
            raise ConfigError(f"{WHO}: {forced.size} interface DOF do not fit into "
                              f"n_retained={n}; raise reduction.n_retained.")
        masters = self._select(K, M, n, forced)
        T = static_modes(K, masters, WHO)
        return ReducedModel(T=T, K=condensed_stiffness(K, T, masters), M=project(M, T),
                            masters=masters)

    def _select(self, K, M, n: int, forced: np.ndarray) -> np.ndarray:
        if self.selection == "iterative" and forced.size == 0:
            return np.sort(iterative_masters(K, M, n, WHO))
        if self.selection == "iterative":
            raise ConfigError(f"{WHO}: selection=iterative does not combine with given "
                              "interface DOF; use selection=ratio.")
        ranked = ratio_ranking(K, M)
        ranked = ranked[~np.isin(ranked, forced)]
        return np.sort(np.concatenate([forced, ranked[: n - forced.size]]))
