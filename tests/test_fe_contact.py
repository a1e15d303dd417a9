"""The contact step and law (pipeline/fe/contact.py): the dual active set against HiGHS's QP
solver, the Farkas proof of contradicting rows, and the law against closed forms — a mass on a
spring hitting a rigid stop, a static contact that stays put with the static reaction — and
the diagnosis of the old blow-up (Newmark's own update after a contact step gains energy)."""

from __future__ import annotations

import highspy
import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sp

from flexarm.pipeline.errors import SolverError
from flexarm.pipeline.fe import verify
from flexarm.pipeline.fe.constrained import build_constraints, contact_law
from flexarm.pipeline.fe.contact import solve_contact
from flexarm.pipeline.fe.newmark import NewmarkStep, newmark
from flexarm.pipeline.optim.certificate import certify_qp

from .fe_support import SciPySolver


class _Chol:
    def __init__(self, A):
        self.c = sla.cho_factor(A)

    def solve(self, b):
        return sla.cho_solve(self.c, b)


def _highs_qp(H, c, A, lo, hi) -> np.ndarray:
    """min ½xᵀHx + cᵀx s.t. lo ≤ A x ≤ hi by HiGHS (x free)."""
    n = c.size
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = n, A.shape[0]
    lp.col_cost_ = c
    lp.col_lower_, lp.col_upper_ = np.full(n, -highspy.kHighsInf), np.full(n, highspy.kHighsInf)
    lp.row_lower_, lp.row_upper_ = lo, hi
    Ac = sp.csc_matrix(A)
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_, lp.a_matrix_.index_, lp.a_matrix_.value_ = Ac.indptr, Ac.indices, Ac.data
    L = sp.csc_matrix(sp.tril(sp.csc_matrix(H)))
    hess = highspy.HighsHessian()
    hess.dim_, hess.format_ = n, highspy.HessianFormat.kTriangular
    hess.start_, hess.index_, hess.value_ = L.indptr, L.indices, L.data
    model = highspy.HighsModel()
    model.lp_, model.hessian_ = lp, hess
    h.passModel(model)
    h.run()
    assert h.getModelStatus() == highspy.HighsModelStatus.kOptimal
    return np.array(h.getSolution().col_value)


@pytest.mark.parametrize("seed", range(8))
def test_active_set_matches_highs_qp(seed):
    """Random SPD A₁ (condition up to 10⁶), 6 inequality rows (a duplicate and an opposite
    pair among them) and an equality row: the same u as HiGHS's QP, certified multipliers."""
    rng = np.random.default_rng(seed)
    n = 12
    Q, _ = np.linalg.qr(rng.normal(size=(n, n)))
    A1 = Q @ np.diag(np.logspace(0, 6, n)) @ Q.T
    b = rng.normal(size=n) * 1e3
    u_free = np.linalg.solve(A1, b)
    G = rng.normal(size=(6, n))
    G[4] = G[0]                                # a duplicate row
    G[5] = -G[1]                               # an opposite one (a band on G[1]·u)
    h = G @ u_free - np.abs(G @ u_free) * rng.uniform(0.2, 0.8, 6)   # every row violated …
    h[5] = -(G[1] @ u_free) + 2.0 * abs(G[1] @ u_free)               # … but the band is wide
    h[4] = h[0]
    E = rng.normal(size=(1, n))
    e = E @ u_free * 0.5
    sol = solve_contact(_Chol(A1), u_free, G, h, E, e)
    ref = _highs_qp(A1, -b, np.vstack([G, E]), np.concatenate([np.full(6, -np.inf), e]),
                    np.concatenate([h, e]))
    np.testing.assert_allclose(sol.u, ref, rtol=0, atol=1e-6 * np.abs(ref).max())
    assert np.all(G @ sol.u <= h + 1e-12 * (1 + np.abs(h)))
    cert = certify_qp(A1, -b, sol.u, G, h, E, e, np.full(n, -np.inf), np.full(n, np.inf),
                      -sol.y[:6], -sol.y[6:])
    assert cert.passed, cert.detail
    assert np.all(sol.y[:6] >= 0)


def test_contradicting_rows_are_proved_infeasible():
    A1 = np.diag([4.0, 2.0, 1.0])
    G = np.array([[1.0, 1.0, 0.0], [-1.0, -1.0, 0.0]])     # u₀ + u₁ ≤ −1 and ≥ 1
    with pytest.raises(SolverError, match="Farkas ray checked"):
        solve_contact(_Chol(A1), np.zeros(3) + 3.0, G, np.array([-1.0, -1.0]),
                      np.zeros((0, 3)), np.zeros(0))


def test_stop_impact_closed_form():
    """The verify suite's mass-on-a-spring impact (restitution 0), checked here too."""
    checks = verify.stop_impact_checks()
    assert all(c.passed for c in checks), [(c.name, c.value) for c in checks if not c.passed]


def test_stop_impact_from_faster_approach_and_coarser_steps():
    """Other amplitude, stop and Δt: one impact, then ½kd² exactly, energy never up."""
    checks = verify.stop_impact_checks(m=0.5, k=2e4, amplitude=3.0, gap=0.4, dt=4e-3, n=700)
    assert all(c.passed for c in checks), [(c.name, c.value) for c in checks if not c.passed]


def test_static_contact_stays_put_with_the_static_reaction():
    """A cantilever resting on its tip stop under a constant load P > P_c, started from the
    static contact solution: every step returns the same state and reaction P − 3EIδ/L³ to
    round-off (the law's fixed point for β = ¼, γ = ½; with Rayleigh damping too)."""
    from flexarm.pipeline.fe.assembly import assemble
    from flexarm.pipeline.fe.sections import solid_rectangle
    from flexarm.pipeline.fe.build import structure_from_config

    m = assemble(structure_from_config(verify._beam(4)))
    EI = verify.E * solid_rectangle(verify.B, verify.H).Iz
    delta = 1e-3
    Pc = 3 * EI * delta / verify.L**3
    P, tip = 1.7 * Pc, m.tip_dofs[2]
    F = np.zeros(m.n_dof)
    F[tip] = -P
    K = m.K.toarray()
    # static contact: K u = F + R e_tip with u_tip = −δ
    free = np.delete(np.arange(m.n_dof), tip)
    u0 = np.zeros(m.n_dof)
    u0[tip] = -delta
    u0[free] = np.linalg.solve(K[np.ix_(free, free)], F[free] + delta * K[free, tip])
    reaction = (K @ u0 - F)[tip]
    assert reaction == pytest.approx(P - Pc, rel=1e-9)          # the closed form
    law = contact_law(build_constraints([{"target": "tip", "axis": "z", "lower": -delta}],
                                        m.n_dof, m.tip_dofs), SciPySolver())
    res = newmark((m.M, m.K), np.tile(F, (30, 1)), 30, 1e-3, SciPySolver(),
                  rayleigh=(2.0, 1e-5), u0=u0, step_law=law)
    np.testing.assert_allclose(res.u, np.tile(u0, (30, 1)), rtol=0, atol=1e-12 * delta)
    got = np.array([s.reaction[0] for s in law.steps])
    np.testing.assert_allclose(got, P - Pc, rtol=1e-9)


def test_cantilever_tip_stop_static_limit():
    checks = verify.tip_stop_checks()
    assert all(c.passed for c in checks), [(c.name, c.value) for c in checks if not c.passed]


def test_newmark_update_after_a_contact_step_gains_energy():
    """The diagnosis of the old blow-up: the same contact displacements, but velocity and
    acceleration from Newmark's own update (the reaction stays in ü and pushes on after the
    contact opens) — the mass-on-a-spring then gains energy at its releases, the contact law
    does not."""
    m, k, n, dt = 2.0, 800.0, 3000, 1e-3
    cons = build_constraints([{"target": "dof", "index": 0, "lower": -0.5}], 1, [-1, -1, -1])
    law = contact_law(cons, SciPySolver())

    def plain(s: NewmarkStep):
        u = law.position(s).u
        return (u, *s.kinematics(u))

    mats = (np.array([[m]]), np.array([[k]]))
    ours = newmark(mats, np.zeros((n, 1)), n, dt, SciPySolver(), u0=np.array([1.0]),
                   step_law=law)
    old = newmark(mats, np.zeros((n, 1)), n, dt, SciPySolver(), u0=np.array([1.0]),
                  step_law=plain)
    assert np.all(old.u[:, 0] >= -0.5 * (1 + 1e-12))          # the bound held there too …
    assert old.energy.max() > 1.5 * old.energy[0]             # … but energy was created
    assert np.diff(ours.energy).max() <= 1e-12 * ours.energy[0]
