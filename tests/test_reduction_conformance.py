"""One conformance suite for every reduction plugin (configs/reduction/*.yaml and entry points),
each built from its config as a run builds it (:func:`pipeline.registry.instantiate_plugin`).

Contract, checked against SciPy's generalized eigensolver on the full model: the reduced model
is a Ritz projection (K_r = TᵀKT, M_r = TᵀMT, both symmetric, M_r positive definite) with
``n_retained`` coordinates (all N when the plugin keeps the full model), so its frequencies are
upper bounds of the full ones (Rayleigh–Ritz) and exact when every coordinate is kept; the
masters are distinct DOF indices and include a given interface (or the plugin refuses one); sparse and dense input give the
same spectrum; K and M of different sizes are refused; the same input gives the same output.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sp

from tests._conformance import plugin_nodes
from tests._linalg_matrices import beam_1d, spring_mass_chain
from flexarm.pipeline.errors import ConfigError, FlexarmError
from flexarm.pipeline.protocols import ReducedModel, Reduction
from flexarm.pipeline.registry import instantiate_plugin

#: options of built-in plugins that change the code path (a plugin not listed runs its config)
VARIANTS = {"guyan": [{"selection": "iterative"}], "cms": [{"n_modes": 6}]}
NODES = plugin_nodes("reduction", VARIANTS)
NAMES = list(NODES)
RTOL_BOUND = 1e-9       # Rayleigh–Ritz: ω_r,i ≥ ω_i up to round-off


def make(name: str, **overrides) -> Reduction:
    """The plugin of ``NODES[name]`` (with ``overrides``), built as the plan builds it."""
    return instantiate_plugin("reduction", {**NODES[name], **overrides})


def dense(A) -> np.ndarray:
    return A.toarray() if sp.issparse(A) else np.asarray(A)


def eigvals(K, M) -> np.ndarray:
    return sla.eigh(dense(K), dense(M), eigvals_only=True)


MODELS = {"chain": lambda: spring_mass_chain(30, rng=np.random.default_rng(0)),
          "beam": lambda: beam_1d(20, length=1.0),
          "beam_dense": lambda: tuple(A.toarray() for A in beam_1d(20, length=1.0))}


def test_registry_lists_every_config():
    from tests._conformance import ROOT

    on_disk = {p.stem for p in (ROOT / "configs" / "reduction").glob("*.yaml")}
    assert on_disk <= set(NODES) and {"none", "guyan", "cms"} <= on_disk


@pytest.mark.parametrize("model", list(MODELS))
@pytest.mark.parametrize("name", NAMES)
def test_ritz_projection_with_upper_bound_frequencies(name, model):
    K, M = MODELS[model]()
    red = make(name)
    assert isinstance(red, Reduction)
    out = red.reduce(K, M)
    assert isinstance(out, ReducedModel)
    N, k = out.T.shape
    n_retained = getattr(red, "n_retained", None)
    assert N == K.shape[0] and k == (N if n_retained is None else n_retained)
    assert out.K.shape == out.M.shape == (k, k)
    Kd, Md = dense(K), dense(M)
    np.testing.assert_allclose(out.K, out.T.T @ Kd @ out.T, rtol=1e-10,
                               atol=1e-10 * np.abs(out.K).max())
    np.testing.assert_allclose(out.M, out.T.T @ Md @ out.T, rtol=1e-10,
                               atol=1e-10 * np.abs(out.M).max())
    np.testing.assert_allclose(out.K, out.K.T, atol=1e-12 * np.abs(out.K).max())
    np.testing.assert_allclose(out.M, out.M.T, atol=1e-12 * np.abs(out.M).max())
    assert np.linalg.eigvalsh(out.M).min() > 0
    full, reduced = eigvals(K, M), eigvals(out.K, out.M)
    assert np.all(reduced >= full[:k] * (1 - RTOL_BOUND))
    masters = np.asarray(out.masters)
    assert np.unique(masters).size == masters.size and masters.min() >= 0 and masters.max() < N


@pytest.mark.parametrize("name", NAMES)
def test_keeping_every_coordinate_is_exact(name):
    K, M = spring_mass_chain(12, rng=np.random.default_rng(1))
    red = make(name)
    if getattr(red, "n_retained", None) is not None:   # n_modes (cms) follows n_retained
        red = make(name, n_retained=12, **{k: None for k in ("n_modes",) if k in NODES[name]})
    out = red.reduce(K, M)
    np.testing.assert_allclose(eigvals(out.K, out.M), eigvals(K, M), rtol=1e-9)


@pytest.mark.parametrize("name", NAMES)
def test_interface_dofs_are_kept_or_refused(name):
    """Given interface DOF are masters whose motions T spans independently, or the plugin
    refuses the combination with a ConfigError naming the interface."""
    K, M = beam_1d(10)
    interface = np.array([0, 19])
    try:
        out = make(name).reduce(K, M, interface=interface)
    except ConfigError as exc:
        assert "interface" in str(exc), str(exc)
        return
    assert set(interface) <= set(np.asarray(out.masters).tolist())
    assert np.linalg.matrix_rank(out.T[interface]) == interface.size


@pytest.mark.parametrize("name", NAMES)
def test_sparse_and_dense_input_agree_and_repeat(name):
    K, M = beam_1d(30)
    red = make(name)
    a, b = red.reduce(K, M), red.reduce(K.toarray(), M.toarray())
    np.testing.assert_allclose(eigvals(a.K, a.M), eigvals(b.K, b.M), rtol=1e-7)
    c = red.reduce(K, M)
    np.testing.assert_array_equal(a.T, c.T)
    np.testing.assert_array_equal(a.masters, c.masters)


@pytest.mark.parametrize("name", NAMES)
def test_mismatched_matrices_refused(name):
    K, M = spring_mass_chain(10)
    with pytest.raises(FlexarmError, match="differ"):
        make(name).reduce(K, M[:9, :9])
