"""The explanation of Tables 3.6/3.8's Guyan f5 with 10 masters (configs/experiment/table_3_*.yaml)
holds: the 10th master is a tie in K_ii/M_ii, ours is the lowest-index tied DOF, and another
tied DOF gives the study's f5. Guyan condensation is recomputed here in plain numpy/SciPy."""

from __future__ import annotations

import h5py
import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sp

import flexarm
from flexarm.pipeline.report import report_node

#: table → (rank of the tied DOF that gives the study's f5, 1-based)
STUDY_TIE = {"table_3_6": 11, "table_3_8": 13}


def _matrix(f: h5py.File, key: str) -> np.ndarray:
    g = f[f"/fe/{key}"]
    return sp.csr_matrix((g["data"][()], g["indices"][()], g["indptr"][()]),
                         shape=tuple(g.attrs["shape"])).toarray()


def guyan_hz(K: np.ndarray, M: np.ndarray, masters: np.ndarray) -> np.ndarray:
    """The six lowest frequencies (Hz) of the static condensation of (K, M) onto ``masters``."""
    slaves = np.setdiff1d(np.arange(len(K)), masters)
    T = np.zeros((len(K), len(masters)))
    T[masters, np.arange(len(masters))] = 1.0
    T[slaves] = -np.linalg.solve(K[np.ix_(slaves, slaves)], K[np.ix_(slaves, masters)])
    w2 = sla.eigh(T.T @ K @ T, T.T @ M @ T, eigvals_only=True)
    return np.sqrt(np.maximum(w2, 0.0))[:6] / (2 * np.pi)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(STUDY_TIE))
def test_guyan_10_master_difference_is_a_tie_broken_otherwise(name, tmp_path):
    rep = report_node(name)
    path = flexarm.run([f"experiment={name}", "reduction=guyan"], tmp_path / "run")
    with h5py.File(path) as f:
        K, M = _matrix(f, "K"), _matrix(f, "M")
        n = list(f["/reduction/guyan/n_retained"][()])
        ours = f["/reduction/guyan/frequencies_hz"][()][n.index(10)]
    ratio = np.diag(K) / np.diag(M)
    order = np.argsort(ratio, kind="stable")
    tied = np.flatnonzero(np.isclose(ratio, ratio[order[9]], rtol=1e-12))
    assert len(tied) >= 2 and order[9] == tied.min()            # a tie, ours the lowest index
    assert ratio[order[8]] < ratio[order[9]]                    # the first 9 masters are not tied
    np.testing.assert_allclose(guyan_hz(K, M, np.sort(order[:10])), ours, rtol=1e-6)
    study_f5 = rep["reference"]["guyan"][10][4]
    assert abs(ours[4] - study_f5) > 0.01 * study_f5            # the difference being explained
    other = np.sort(np.r_[order[:9], order[STUDY_TIE[name] - 1]])
    assert order[STUDY_TIE[name] - 1] in tied
    assert guyan_hz(K, M, other)[4] == pytest.approx(study_f5, rel=1e-3)
    assert "five-way tie" in rep["explanations"]["guyan"] and len(tied) == 5
