"""Verification suite of the FE core: ``python -m flexarm.pipeline.fe.verify [--quick]``.

Prints every check with its reference value, our value, the relative error and PASS/FAIL, and
exits non-zero when a check fails. References are closed forms (Euler–Bernoulli frequencies,
the tip-mass frequency equation, axial/torsion modes, P·L³/3EI, the discrete solution of the
average-acceleration scheme, the contact law's mass-on-a-spring impact and the static reaction
of a cantilever on a tip stop) or invariants (symmetry, rigid-body modes, rotation invariance,
energy balance, modal superposition, energy never growing through contacts). The T3R3 frequencies at the three positions of docs/method.md §6.6
are printed for information (the study's Tables 3.6–3.8, docs/method.md §6.6).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
import yaml
from scipy.optimize import brentq

from .assembly import assemble
from .constrained import build_constraints, contact_law
from .modal import natural_frequencies
from .newmark import newmark, rayleigh_coefficients
from .reference_poses import T3R3_TIP_POSITIONS, t3r3_elbow_up
from .sections import solid_rectangle
from .stages import modal_stage
from .static import static_deflection
from .build import structure_from_config

CONFIGS = Path(__file__).resolve().parents[2] / "configs"
L, E, RHO, NU, B, H = 2.0, 2.0e11, 7800.0, 0.3, 0.05, 0.1
LAMBDA = (1.875104, 4.694091, 7.854757, 10.995541)


@dataclass
class Check:
    """One verification line: ``value`` must match ``reference`` within relative ``tol``
    (``absolute=True``: |value − reference| ≤ tol)."""

    name: str
    reference: float
    value: float
    tol: float
    absolute: bool = False

    @property
    def error(self) -> float:
        diff = abs(self.value - self.reference)
        return diff if self.absolute else diff / max(abs(self.reference), 1e-300)

    @property
    def passed(self) -> bool:
        return bool(np.isfinite(self.value) and self.error <= self.tol)


class _LU:
    """Sparse LU (SuperLU) as a LinearSolver for the checks."""

    def factorize(self, A):
        return spla.splu(sp.csc_matrix(A))


def _beam(n_elements: int, masses=None, supports=None) -> dict:
    return {"kind": "frame", "name": "verify_beam",
            "materials": {"steel": {"E": E, "rho": RHO, "nu": NU}},
            "sections": {"bar": {"shape": "solid_rectangle", "b": B, "h": H}},
            "nodes": {"root": [0, 0, 0], "tip": [L, 0, 0]},
            "members": [{"from": "root", "to": "tip", "section": "bar", "material": "steel",
                         "n_elements": n_elements}],
            "supports": {"root": "all"} if supports is None else supports,
            "masses": masses or []}


def _family(phi, M, free_dofs):
    """Dominant global DOF type of each mode: 0 u (axial), 1 v, 2 w, 3 θx (torsion)."""
    e = phi * (M @ phi)
    kind = free_dofs % 6
    share = np.array([e[kind == k].sum(axis=0) for k in range(4)])
    return np.where(share[3] > share[:3].sum(axis=0), 3, np.argmax(share[:3], axis=0))


def _beam_modes(n_elements: int, n_modes: int = 24, masses=None):
    m = assemble(structure_from_config(_beam(n_elements, masses)))
    f, phi = natural_frequencies(m.K, m.M, min(n_modes, m.n_dof))
    return f, _family(phi, m.M, m.free_dofs)


def beam_checks(n_elements: int) -> list[Check]:
    sec = solid_rectangle(B, H)
    c = np.sqrt(E * sec.Iz / (RHO * sec.A)) / (2 * np.pi * L**2)
    f, fam = _beam_modes(n_elements)
    out = [Check(f"cantilever bending mode {k + 1} (λL={lam}) [Hz]", lam**2 * c, f[fam == 2][k], 1e-3)
           for k, lam in enumerate(LAMBDA)]
    G = E / (2 * (1 + NU))
    out.append(Check("cantilever axial mode 1 [Hz]", np.sqrt(E / RHO) / (4 * L), f[fam == 0][0], 1e-3))
    out.append(Check("cantilever torsion mode 1 [Hz]",
                     np.sqrt(G * sec.J / (RHO * sec.polar)) / (4 * L), f[fam == 3][0], 1e-3))
    ratio = 1.0

    def eq(lam):
        return 1 + np.cos(lam) * np.cosh(lam) - ratio * lam * (
            np.sin(lam) * np.cosh(lam) - np.cos(lam) * np.sinh(lam))
    grid = np.linspace(0.1, 9, 3000)
    v = eq(grid)
    roots = [brentq(eq, a, b) for a, b, fa, fb in zip(grid[:-1], grid[1:], v[:-1], v[1:])
             if fa * fb < 0][:3]
    fm, famm = _beam_modes(n_elements, masses=[{"node": "tip", "mass": ratio * RHO * sec.A * L}])
    out += [Check(f"tip mass M/ρAL=1, bending mode {k + 1} [Hz]", r**2 * c, fm[famm == 2][k], 1e-3)
            for k, r in enumerate(roots)]
    return out


def convergence_checks() -> list[Check]:
    sec = solid_rectangle(B, H)
    exact = LAMBDA[1] ** 2 * np.sqrt(E * sec.Iz / (RHO * sec.A)) / (2 * np.pi * L**2)
    errs = [(f[fam == 2][1] - exact) / exact for f, fam in (_beam_modes(n) for n in (3, 6, 12))]
    return [Check("mesh refinement 3→6→12: mode-2 error ratio (h⁴ → 16)", 16.0,
                  errs[1] / errs[2], 0.15),
            Check("mesh refinement: errors decrease and stay ≥ 0 (upper bound)", 1.0,
                  float(errs[0] > errs[1] > errs[2] > -1e-9), 0.0, True)]


def static_checks() -> list[Check]:
    s = structure_from_config(_beam(4))
    m = assemble(s)
    sec = solid_rectangle(B, H)
    F = np.zeros(m.n_dof)
    F[m.tip_dofs[2]] = 1.0e3
    u = static_deflection(s, m, F)
    return [Check("static tip deflection P·L³/(3EI) [m]", 1e3 * L**3 / (3 * E * sec.Iz),
                  u[m.tip_dofs[2]], 1e-10)]


def frame_checks() -> list[Check]:
    cfg = yaml.safe_load((CONFIGS / "structure" / "portal_frame.yaml").read_text())
    m = assemble(structure_from_config(cfg))
    K, M = m.K.toarray(), m.M.toarray()
    out = [Check("portal frame: ‖K − Kᵀ‖/‖K‖", 0.0, np.abs(K - K.T).max() / np.abs(K).max(), 1e-14, True),
           Check("portal frame: min eig(M) > 0", 1.0, float(np.linalg.eigvalsh(M).min() > 0), 0.0, True)]
    free = dict(cfg, supports={})
    mf = assemble(structure_from_config(free))
    f, _ = natural_frequencies(mf.K, mf.M, 7)
    out.append(Check("unsupported portal: f1…f6 / f7 (rigid-body modes)", 0.0, f[5] / f[6], 1e-3, True))
    Q = np.array([[0.36, 0.48, -0.8], [-0.8, 0.6, 0.0], [0.48, 0.64, 0.6]])
    moved = dict(cfg, reference_point=(Q @ [0, 0, 10.0]).tolist(),
                 nodes={k: (Q @ np.array(v, float)).tolist() for k, v in cfg["nodes"].items()},
                 members=[dict(mb, **({"ref_point": (Q @ np.array(mb["ref_point"], float)).tolist()}
                                      if "ref_point" in mb else {})) for mb in cfg["members"]])
    mr = assemble(structure_from_config(moved))
    f0 = natural_frequencies(m.K, m.M, 6)[0]
    f1 = natural_frequencies(mr.K, mr.M, 6)[0]
    out.append(Check("portal frame rotated rigidly: max |Δf|/f", 0.0, np.abs(f1 / f0 - 1).max(), 1e-9, True))
    return out


def newmark_checks() -> list[Check]:
    m, k, dt, n = 2.0, 800.0, 0.01, 300
    w = np.sqrt(k / m)
    res = newmark((np.array([[m]]), np.array([[k]])), np.zeros((n, 1)), n, dt, _LU(),
                  u0=np.array([1.0]))
    disc = np.cos(2 * np.arctan(w * dt / 2) * (n - 1))
    out = [Check("Newmark SDOF free vibration vs discrete closed form u_N", disc, res.u[-1, 0], 1e-10),
           Check("Newmark SDOF undamped energy balance error", 0.0, res.energy_error, 1e-12, True)]
    nn = 2000
    t = np.linspace(0, 1.0, nn + 1)
    step = newmark((np.array([[m]]), np.array([[k]])), np.full((nn + 1, 1), 5.0), nn + 1, t[1], _LU())
    exact = 5.0 / k * (1 - np.cos(w * t))
    out.append(Check("Newmark SDOF step load vs exact (max error / static)", 0.0,
                     np.abs(step.u[:, 0] - exact).max() / (5.0 / k), 1e-3, True))
    s = structure_from_config(_beam(5))
    mats = assemble(s)
    f, phi = natural_frequencies(mats.K, mats.M, mats.n_dof, method="dense")
    F = np.outer(np.sin(30 * np.arange(200) * 1e-3), np.linspace(-1, 1, mats.n_dof))
    full = newmark((mats.M, mats.K), F, 200, 1e-3, _LU())
    modal = sum(np.outer(newmark((np.eye(1), np.array([[(2 * np.pi * fi) ** 2]])),
                                 (F @ phi[:, i])[:, None], 200, 1e-3, _LU()).u[:, 0], phi[:, i])
                for i, fi in enumerate(f))
    out.append(Check("Newmark beam vs modal superposition (max rel. diff)", 0.0,
                     np.abs(full.u - modal).max() / np.abs(full.u).max(), 1e-9, True))
    out.append(Check("Newmark beam energy balance error", 0.0, full.energy_error, 1e-12, True))
    return out


def _max_rise(energy: np.ndarray, scale: float) -> float:
    """The largest step-to-step increase of an energy history, relative to ``scale``."""
    return max(float(np.diff(energy).max()), 0.0) / scale


def stop_impact_checks(m: float = 2.0, k: float = 800.0, amplitude: float = 1.0,
                       gap: float = 0.5, dt: float = 1e-3, n: int = 2000) -> list[Check]:
    """A mass on a spring, released from rest at u = A, meets a rigid stop at u = −d.

    The contact law (pipeline/fe/contact.py, restitution 0): the mass is brought to rest at the
    stop, the spring pushes it back, and it oscillates between −d and d, touching the stop with
    zero velocity. Discrete closed form of average acceleration (ω_d = 2·arctan(ωΔt/2)/Δt):
    u_k = A cos(ω_d t_k) before the contact step k_c, the first with A cos(ω_d t_k) < −d, and
    u_k = −d cos(ω_d (t_k − t_c)) after it; the energy drops from ½kA² to ½kd² once.
    """
    w = np.sqrt(k / m)
    wd = 2 * np.arctan(w * dt / 2) / dt
    law = contact_law(build_constraints([{"target": "dof", "index": 0, "lower": -gap}], 1,
                                        [-1, -1, -1]), _LU(), "lcp")
    res = newmark((np.array([[m]]), np.array([[k]])), np.zeros((n, 1)), n, dt, _LU(),
                  u0=np.array([amplitude]), step_law=law)
    u, t = res.u[:, 0], np.arange(n) * dt
    pushed = np.flatnonzero([s.reaction[0] > 0 for s in law.steps]) + 1
    kc = int(pushed[0])
    k_exact = int(np.ceil(np.arccos(-gap / amplitude) / wd / dt))
    after = -gap * np.cos(wd * (t[kc:] - t[kc]))
    up = np.flatnonzero((u[kc:-1] < 0) & (u[kc + 1:] >= 0)) + kc
    crossings = t[up] - dt * u[up + 1] / (u[up + 1] - u[up])
    return [
        Check("stop impact: contact step (discrete closed form)", k_exact, kc, 0.0, True),
        Check("stop impact: contact time vs arccos(−d/A)/ω [s]", np.arccos(-gap / amplitude) / w,
              t[kc], dt, True),
        Check("stop impact: motion before/after vs discrete closed form (max err / d)", 0.0,
              max(np.abs(u[:kc] - amplitude * np.cos(wd * t[:kc])).max(),
                  np.abs(u[kc:] - after).max()) / gap, 1e-9, True),
        Check("stop impact: energy after / ½kd² (restitution 0)", 1.0,
              res.energy[kc:].max() / (0.5 * k * gap**2), 1e-9),
        Check("stop impact: period after the impact vs 2π/ω [s]", 2 * np.pi / w,
              float(np.diff(crossings).mean()), (w * dt) ** 2 / 12 + 1e-6),
        Check("stop impact: one impact, then grazing without force", 1.0, float(pushed.size),
              0.0, True),
        Check("stop impact: largest energy increase / E0", 0.0,
              _max_rise(res.energy, res.energy[0]), 1e-12, True)]


def tip_stop_checks(n_elements: int = 6, delta: float = 1e-3, ramp: float = 0.5,
                    dt: float = 1e-3, n: int = 1201) -> list[Check]:
    """A cantilever pushed down at the tip by P(t), ramped smoothly from 0 to 2·P_c over
    ``ramp`` s (P_c = 3EIδ/L³, ~5 first-mode periods) and then held, against a stop at tip
    w ≥ −δ, 5 % Rayleigh damping on modes 1–2. Static limit: tip at −δ, reaction P − 3EIδ/L³."""
    s = structure_from_config(_beam(n_elements))
    m = assemble(s)
    EI = E * solid_rectangle(B, H).Iz
    Pc = 3 * EI * delta / L**3
    t = np.arange(n) * dt
    P = 2 * Pc * np.where(t < ramp, 0.5 * (1 - np.cos(np.pi * t / ramp)), 1.0)
    tip = m.tip_dofs[2]
    F = np.zeros((n, m.n_dof))
    F[:, tip] = -P
    f, _ = natural_frequencies(m.K, m.M, 2)
    law = contact_law(build_constraints([{"target": "tip", "axis": "z", "lower": -delta}],
                                        m.n_dof, m.tip_dofs), _LU(), "lcp")
    res = newmark((m.M, m.K), F, n, dt, _LU(), rayleigh=rayleigh_coefficients(
        2 * np.pi * f[:2], [0.05, 0.05]), step_law=law)
    reaction = np.array([st.reaction[0] for st in law.steps])
    balance = res.energy + res.dissipated - res.energy[0] - res.work
    return [
        Check("tip stop: static reaction P − 3EIδ/L³ [N]", P[-1] - Pc, reaction[-1], 1e-3),
        Check("tip stop: tip deflection at the end [m]", -delta, res.u[-1, tip], 1e-12),
        Check("tip stop: largest bound violation on any step [m]", 0.0,
              max(0.0, float(-(res.u[:, tip] + delta).min())), 1e-15, True),
        Check("tip stop: contact force never pulls (min reaction) [N]", 0.0,
              min(0.0, float(reaction.min())), 0.0, True),
        Check("tip stop: largest rise of E + D − W / max E", 0.0,
              _max_rise(balance, res.energy.max()), 1e-12, True)]


def t3r3_checks() -> tuple[list[Check], np.ndarray]:
    from ..robot.build import robot_from_config

    robot = robot_from_config(yaml.safe_load((CONFIGS / "robot" / "t3r3.yaml").read_text()))
    s = structure_from_config(yaml.safe_load((CONFIGS / "structure" / "t3r3.yaml").read_text()), robot)
    m = assemble(s, t3r3_elbow_up([2.0, 0.125, 0.5]))
    names = list(s.node_names)
    elbow, motor = m.nodes[names.index("elbow")], m.nodes[names.index("motor_end")]
    out = [Check("T3R3 free DOF", 66, m.n_dof, 0.0, True),
           Check("T3R3 elbow x at (2.0, 0.125, 0.5) (listing 0.53571) [m]", 0.53571, elbow[0], 1e-4),
           Check("T3R3 elbow z (listing 0.8626) [m]", 0.8626, elbow[2], 1e-3),
           Check("T3R3 motor end x (listing 0.3903) [m]", 0.3903, motor[0], 2e-3),
           Check("T3R3 motor end z (listing 0.8986) [m]", 0.8986, motor[2], 1e-3)]
    q = np.array([t3r3_elbow_up(p) for p in T3R3_TIP_POSITIONS])
    return out, modal_stage(robot, s, q, 6).frequencies_hz


def run(quick: bool = False) -> tuple[list[Check], np.ndarray]:
    """All checks (``quick``: a coarser converged mesh) and the T3R3 frequency table."""
    checks = beam_checks(20 if quick else 40) + convergence_checks() + static_checks() \
        + frame_checks() + newmark_checks() + stop_impact_checks() + tip_stop_checks()
    t3, freqs = t3r3_checks()
    return checks + t3, freqs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="coarser meshes")
    args = parser.parse_args(argv)
    checks, freqs = run(args.quick)
    width = max(len(c.name) for c in checks)
    print(f"{'check'.ljust(width)}  {'reference':>14}  {'ours':>14}  {'error':>9}  result")
    for c in checks:
        kind = "abs" if c.absolute else "rel"
        print(f"{c.name.ljust(width)}  {c.reference:14.8g}  {c.value:14.8g}  "
              f"{c.error:9.2e}{kind[0]}  {'PASS' if c.passed else 'FAIL'}")
    print("\nT3R3 natural frequencies (Hz), full model, 66 DOF (docs/method.md §6.6):")
    for p, f in zip(T3R3_TIP_POSITIONS, freqs):
        print(f"  tip {tuple(p.tolist())}: " + "  ".join(f"{x:8.3f}" for x in f))
    failed = [c for c in checks if not c.passed]
    print(f"\n{len(checks) - len(failed)}/{len(checks)} checks passed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
