"""No reduction: the full model (T = I)."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from flexarm.pipeline.linalg.condensation import check_pair
from flexarm.pipeline.protocols import ReducedModel, ReductionDefaults


class NoReduction(ReductionDefaults):
    """Identity reduction; ``n_retained`` is accepted (and ignored) for a uniform config."""

    def __init__(self, n_retained: int | None = None) -> None:
        self.n_retained = n_retained

    def reduce(self, K, M, interface: np.ndarray | None = None) -> ReducedModel:
        """T = I (N, N); K, M returned as dense (N, N) copies."""
        N = check_pair(K, M, "reduction=none")
        dense = lambda A: A.toarray() if sp.issparse(A) else np.array(A, dtype=float)  # noqa: E731
        return ReducedModel(T=np.eye(N), K=dense(K), M=dense(M), masters=np.arange(N))
