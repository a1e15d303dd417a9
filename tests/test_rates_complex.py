"""rates=complex (Box's complex method): the study's slow baseline of Table 2.8.

Checked against closed forms: the square 3-joint T3R3 arm's exact rates (J⁻¹ b, from known q̇,
q̈), a bound-constrained quadratic whose minimiser is the clipped unconstrained one, and a row
A x ≤ b that must hold. Derivative free, so the tolerances are those of the method (1e-7).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flexarm.pipeline.optim.box_complex import box_complex
from flexarm.pipeline.protocols import RateProblem
from flexarm.plugins.rates.complex import ComplexRateSolver
from tests.test_rates_support import arm3, problems_at


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_square_arm_rates_match_the_exact_solution(seed):
    rng = np.random.default_rng(seed)
    robot = arm3()
    q = np.radians([10.0, 35.0, -70.0]) + rng.normal(0, 0.1, 3)
    qd, qdd = rng.normal(0, 0.5, 3), rng.normal(0, 2.0, 3)
    solver = ComplexRateSolver()
    for problem, exact in zip(problems_at(robot, q, qd, qdd, 3), (qd, qdd)):
        res = solver.solve(problem)
        assert res.success, res.message
        assert res.residual <= 1e-7 * (1 + np.linalg.norm(problem.b))
        # J is well conditioned here: a residual of 1e-7 means x within ~1e-6 of J⁻¹ b
        np.testing.assert_allclose(res.x, exact, atol=1e-5 * (1 + np.abs(exact).max()))


def _interior_quadratic(seed: int):
    """box_complex on (x − c)² with c inside the box [−1, 1]⁴ (c and the scatter from ``seed``)."""
    rng = np.random.default_rng(seed)
    c = rng.uniform(-0.9, 0.9, 4)
    lo, hi = -np.ones(4), np.ones(4)
    res = box_complex(lambda x: (float(((x - c) ** 2).sum()), float(((x - c) ** 2).sum())),
                      np.zeros(4), lo, hi, 0.5, tol=-1.0, max_evals=4000,
                      rng=np.random.default_rng(seed))
    return res, c


# derandomized: the seeds are the same on every run (CI reproducible)
@settings(max_examples=20, deadline=None, derandomize=True)
@given(st.integers(0, 10_000))
def test_box_complex_finds_the_minimiser_of_a_quadratic_inside_the_box(seed):
    res, c = _interior_quadratic(seed)
    np.testing.assert_allclose(res.x, c, atol=1e-4)
    assert not res.converged and res.evals >= 4000            # tol < 0: spends the budget


@pytest.mark.parametrize("seed", [72, 170])
def test_box_complex_leaves_a_bound_face_next_to_an_interior_minimum(seed):
    """Seeds where clipping flattened the complex onto x₁ = −1 (c₁ = −0.888 for 72) and it
    stalled there (errors 0.11 and 0.16) before flattened complexes were re-scattered."""
    res, c = _interior_quadratic(seed)
    np.testing.assert_allclose(res.x, c, atol=1e-4)


def test_box_complex_with_an_active_bound():
    """The clipped minimiser (one bound active at the optimum)."""
    c = np.array([0.3, -0.2, 1.7, 0.1])
    lo, hi = -np.ones(4), np.ones(4)
    res = box_complex(lambda x: (float(((x - c) ** 2).sum()), 0.0), np.zeros(4), lo, hi, 0.5,
                      tol=-1.0, max_evals=4000, rng=np.random.default_rng(0))
    np.testing.assert_allclose(res.x, np.clip(c, lo, hi), atol=1e-4)


@pytest.mark.parametrize("seed", [172, 218, 273])
def test_box_complex_reaches_a_minimiser_on_a_bound(seed):
    """c ~ U(−1.5, 1.5)⁴, one coordinate outside the box: seeds whose complex stalled on a face
    (errors 0.01–0.10) before flattened complexes were re-scattered (0 of 300 seeds fail now)."""
    rng = np.random.default_rng(seed)
    c = rng.uniform(-1.5, 1.5, 4)
    lo, hi = -np.ones(4), np.ones(4)
    res = box_complex(lambda x: (float(((x - c) ** 2).sum()), 0.0), np.zeros(4), lo, hi, 0.5,
                      tol=-1.0, max_evals=4000, rng=np.random.default_rng(seed))
    np.testing.assert_allclose(res.x, np.clip(c, lo, hi), atol=1e-4)


def test_rows_hold_and_bounds_clip():
    J = np.eye(2)
    b = np.array([1.0, 1.0])
    p = RateProblem(J=J, b=b, lower=np.array([-5.0, -5.0]), upper=np.array([5.0, 0.5]),
                    A_ub=np.array([[1.0, 1.0]]), b_ub=np.array([1.2]), x_ref=np.zeros(2))
    res = ComplexRateSolver(max_evals=20000).solve(p)
    assert res.x[1] <= 0.5 + 1e-12 and res.x.sum() <= 1.2 + 1e-9
    # the constrained least-squares optimum: x2 = 0.5 at its bound, x1 = 0.7 on the row
    np.testing.assert_allclose(res.x, [0.7, 0.5], atol=1e-3)
    assert not res.success                                     # b cannot be reached: reported


def test_deterministic_and_budget_reported():
    robot = arm3()
    p, _ = problems_at(robot, np.radians([10.0, 35.0, -70.0]), np.ones(3), np.ones(3), 3)
    a, b = ComplexRateSolver().solve(p), ComplexRateSolver().solve(p)
    np.testing.assert_array_equal(a.x, b.x)
    short = ComplexRateSolver(max_evals=20).solve(p)
    assert not short.success and "budget" in short.message
