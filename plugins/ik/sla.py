"""``ik=sla``: Successive Linear Approximation position IK (docs/method.md §4.1, the reference method).

Minimises a_N·‖F‖² + ‖q − q⁰‖² (minimum movement from the previous configuration q⁰) in the
a_N → ∞ limit (the task has priority: its linearised equations are equality rows whenever they
fit the move limits) under the joint limits, adaptive move limits and the extra constraints of
the config, one LP per iteration solved by the shared two-phase simplex
(:mod:`pipeline.ik.sla_core`). For DH robots and serial URDF
chains the whole solve is compiled (numba kinematics + simplex); Python constraint hooks go
through Pinocchio with the same iteration.

Options: ``decoupled=true`` solves a spherical-wrist arm in two steps (arm joints for the wrist
centre, then the wrist joints for the orientation); otherwise all joints are solved together
(any architecture, redundant arms). ``orientation=false`` ignores target rotations.
"""

from __future__ import annotations

from collections.abc import Sequence
import time
from dataclasses import dataclass, field

import numpy as np

from flexarm.pipeline.ik.plugin_base import IKPlugin
from flexarm.pipeline.ik.problem import IKProblem, finish, make_result, wrist_targets
from flexarm.pipeline.ik.data import IKData
from flexarm.pipeline.ik.global_search import inside_limits, search_options
from flexarm.pipeline.ik.prepared import PreparedIK
from flexarm.pipeline.ik.sla_core import CONVERGED, MAX_ITER, STALLED, sla_options
from flexarm.pipeline.protocols import IKResult, PoseTarget
from flexarm.pipeline.robot.model import RobotModel
from flexarm.pipeline.schema import at_least, greater_than, per_joint
from flexarm.pipeline.tasks.samples import TaskSamples

_STATUS_TEXT = {CONVERGED: "converged", MAX_ITER: "iteration limit reached",
                STALLED: "stalled (move limit below its minimum)",
                3: "constraints cannot be satisfied from this start"}


@dataclass(kw_only=True, eq=False)
class SLA(IKPlugin):
    """SLA position IK.

    Args:
        tol: residual tolerance (m and rad).
        step_tol: convergence of the minimum-movement part (largest joint step, rad / m).
        move_limit_deg: initial move limit Δ per iteration (deg; m for prismatic joints ÷ 57.3).
        max_move_deg: largest adaptive move limit (deg).
        max_iter: LP iterations per solve (each step of the decoupled solution has its own).
        orientation: use the target rotation when given (SO(3) log residual).
        decoupled: spherical-wrist two-step solution (needs a wrist: joints after
            ``position_joints`` must not move the last frame's origin).
        position_joints: number of arm joints for ``decoupled`` (default: found from the model).
        weights: per-joint weights of the movement term (default 1).
        constraints: extra constraints (a ConstraintSet from build_ik, or the raw config list).
        restarts: extra starts of a failed solve (default 100: cold starts, docs/ik.md).
    """

    restarts: int = field(default=100, metadata=at_least(0))
    step_tol: float = field(default=1e-9, metadata=greater_than(0.0))
    move_limit_deg: float = field(default=11.5, metadata=greater_than(0.0, unit="deg"))
    max_move_deg: float = field(default=23.0, metadata=greater_than(0.0, unit="deg"))
    max_iter: int = field(default=200, metadata=at_least(1))
    decoupled: bool = False
    position_joints: int | None = None
    weights: Sequence[float] | None = field(default=None, metadata=per_joint(greater_than(0.0)))

    def _options(self) -> np.ndarray:
        """The loop's options vector (built once per set of option values)."""
        key = ("options", self.tol, self.step_tol, self.move_limit_deg, self.max_move_deg,
               self.max_iter)
        opts = self._cache.get(key)
        if opts is None:
            opts = sla_options(tol=float(self.tol) * 0.5, step_tol=float(self.step_tol),
                               delta0=np.radians(float(self.move_limit_deg)),
                               delta_max=np.radians(float(self.max_move_deg)),
                               max_iter=int(self.max_iter))
            self._cache[key] = opts
        return opts

    def _joint_arrays(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """(all joint indices (n,), movement weights (n,)), built once per n and weights."""
        key = ("joints", n, None if self.weights is None else tuple(self.weights))
        hit = self._cache.get(key)
        if hit is None:
            w = np.ones(n) if self.weights is None else np.asarray(self.weights, float)
            hit = (np.arange(n), w)
            self._cache[key] = hit
        return hit

    def _run(self, problem: IKProblem, q: np.ndarray, active: np.ndarray, **override):
        kern, params = problem.kernels(**override)
        robot = problem.robot
        rows = override.get("rows", problem.rows)
        return kern.sla_entry(kern.pack(params), q, problem.q_prev, robot.lower, robot.upper, active,
                        self._joint_arrays(robot.n)[1], rows, self._options())

    def _global_options(self, local_first: bool, tracking: bool = False) -> np.ndarray:
        """The restart loop's options (:meth:`SearchOptions.vector`, built once per case).
        ``local_first`` (or no restarts): the caller's start always gets the plain local SLA
        solve, whatever its distance to the target; ``tracking`` (samples after the first): a
        failed local solve is followed by LM from the same start (the previous solution)
        before the restarts."""
        local_first = local_first or int(self.restarts) <= 0
        key = ("global", local_first, tracking, int(self.restart_seed))
        opts = self._cache.get(key)
        if opts is None:
            opts = search_options(seed=int(self.restart_seed), lm_after_local=tracking)
            if local_first:
                opts = opts._replace(far=np.inf)
            opts = opts.vector()
            self._cache[key] = opts
        return opts

    def _search(self, problem: IKProblem, local_first: bool, tracking: bool):
        """The cold-start strategy (``restarts`` > 0): the compiled restart loop of
        :mod:`pipeline.ik.global_search` (LM first phase from far starts, then SLA), in chunks
        of starts while ``time_budget_s`` lasts. Returns the loop's outputs and the number of
        starts tried."""
        kern, params = problem.kernels()
        flat = kern.pack(params)
        robot = problem.robot
        joints, w = self._joint_arrays(robot.n)
        gopts = self._global_options(local_first, tracking)
        total = int(self.restarts) + 1
        args = (flat, problem.q_start, problem.q_prev, robot.lower, robot.upper,
                problem.data.period, joints, w, problem.rows, self._options(), gopts)
        budget = self.time_budget_s
        if budget is None:  # every start in one call
            out = kern.search_entry(*args, 0, total)
            return out, out[2], total
        chunk = min(total, 9)
        t_end = time.perf_counter() + float(budget)
        first, its, best = 0, 0, None
        while first < total:
            out = kern.search_entry(*args, first, min(chunk, total - first))
            its += out[2]
            first += min(chunk, total - first)
            if best is None or out[1] == CONVERGED or out[3] + out[4] < best[3] + best[4]:
                best = out
            if out[1] == CONVERGED or time.perf_counter() > t_end:
                break
            chunk = 8
        return best, its, first

    def _decoupled(self, problem: IKProblem) -> IKResult:
        """The spherical-wrist two-step solution from ``problem.q_start``."""
        n = problem.robot.n
        k = int(self.position_joints or problem.data.position_joints())
        arm, wrist = np.arange(k), np.arange(k, n)
        if problem.rows == 3 and k < n:
            p_wc, R_n = wrist_targets(problem)
            q, status, it, *_ = self._run(problem, problem.q_start, arm, tool=np.eye(4),
                                          rows=1, p_target=p_wc)
            it_total = it
            if status == CONVERGED:
                q, status, it, *_ = self._run(problem, q, wrist, tool=np.eye(4), rows=2,
                                              R_target=R_n)
                it_total += it
        else:
            q, status, it_total, *_ = self._run(problem, problem.q_start, arm)
        return finish(problem, q, it_total, status == CONVERGED, _STATUS_TEXT[int(status)],
                      float(self.tol))

    def solve(self, robot: RobotModel, target: PoseTarget, q_start: np.ndarray,
              q_previous: np.ndarray | None = None, data: IKData | None = None,
              local_first: bool = False, tracking: bool = False) -> IKResult:
        """Solve FK(q) = target from ``q_start``; with ``restarts`` > 0 a start farther than
        1 cm / 0.01 rad from the target gets the LM first phase, unless ``local_first`` (then
        the local SLA solve from ``q_start`` comes first and the restarts only follow its
        failure: what tracking uses, so that its results are those of the local method
        whenever it succeeds). ``tracking`` (implies ``local_first``): ``q_start`` is the
        previous solution of a tracked task, and a failed local solve is followed by LM from
        it before the restarts (the solution nearest the previous one)."""
        problem = self.problem(robot, target, q_start, q_previous, data)
        if self.decoupled:
            return self.with_restarts(
                lambda start: self._decoupled(self.problem(robot, target, start, problem.q_prev,
                                                           problem.data)),
                robot, self._decoupled(problem))
        # one compiled entry for every start (the local solve alone when restarts = 0): the
        # same round-off as tracking's batch
        (q, status, _, theta, viol, start), it_total, tried = self._search(
            problem, local_first or tracking, tracking)
        notes = list(problem.notes)
        if int(self.restarts) > 0 and status != CONVERGED:
            notes.append(f"best of {tried} start(s) inside the limits "
                         f"(the start and {tried - 1} restart(s))")
        elif int(self.restarts) > 0 and start > 0:
            notes.append(f"solved from restart {start}")
        inside = inside_limits(q, robot.lower, robot.upper, 1e-12)
        return make_result(q, theta, viol, inside, it_total, status == CONVERGED,
                           _STATUS_TEXT[int(status)], float(self.tol), notes)

    def solve_from(self, robot: RobotModel, target: PoseTarget, q_start: np.ndarray,
                   q_previous: np.ndarray | None = None, data: IKData | None = None,
                   tracking: bool = False) -> IKResult:
        """:meth:`solve` with the local SLA solve first and, ``tracking``, LM from the
        previous solution before the restarts."""
        return self.solve(robot, target, q_start, q_previous, data=data, local_first=True,
                          tracking=tracking)

    def prepare(self, robot: RobotModel, data: IKData | None = None, pose: bool = True,
                local_first: bool = False, tracking: bool = False) -> PreparedIK:
        """The compiled solve of ``robot`` with this plugin's options for targets given later
        (:class:`~pipeline.ik.prepared.PreparedIK`: one compiled call per target or batch).

        ``pose``: the targets' rotations are used (with ``orientation``), else position only;
        ``local_first`` and ``tracking`` as in :meth:`solve`. Raises ValueError where there is
        no compiled path: the decoupled solution, Python constraint hooks, chains the compiled
        kinematics cannot express.
        """
        cs = self.constraint_set(robot)
        if self.decoupled or (cs is not None and cs.hooks):
            raise ValueError("sla.prepare: the decoupled solution and Python constraint hooks "
                             "have no compiled path; use solve()")
        target = PoseTarget(np.zeros(3), np.eye(3) if pose else None)
        problem = self.problem(robot, target, np.clip(np.zeros(robot.n), robot.lower, robot.upper),
                               None, data)
        kern, params = problem.kernels()
        if kern.track_entry is None:
            raise ValueError(f"sla.prepare: no compiled kinematics for robot {robot.name!r}; "
                             "use solve()")
        joints, w = self._joint_arrays(robot.n)
        return PreparedIK(kern.track_entry, kern.pack(params), robot.lower, robot.upper,
                          problem.data.period, joints, w, params.rows, self._options(),
                          self._global_options(local_first, tracking), int(self.restarts) + 1)

    def solve_sequence(self, robot: RobotModel, samples: TaskSamples, start: int,
                       q_seed: np.ndarray, data: IKData | None = None) -> list[IKResult] | None:
        """Samples ``start``… of a task in one compiled call (each from the last converged
        solution, the first from ``q_seed``; with ``restarts`` > 0 a failing sample is
        restarted as in :meth:`solve` with ``tracking``, without the time budget), or None
        when this solver/robot needs the per-sample path (Python hooks, the decoupled
        solution, chains the compiled kinematics cannot express)."""
        try:
            prepared = self.prepare(robot, data, samples.rotation is not None, local_first=True,
                                    tracking=True)
        except ValueError:
            return None
        N = len(samples) - start
        rot = samples.rotation[start:] if prepared.rows == 3 else \
            np.broadcast_to(np.eye(3), (N, 3, 3))
        q0 = np.clip(np.asarray(q_seed, float).reshape(robot.n), robot.lower, robot.upper)
        Q, _, theta, viol, iters, status = prepared.track(samples.position[start:], rot, q0)
        tol = float(self.tol)
        inside = np.all((Q >= robot.lower - 1e-12) & (Q <= robot.upper + 1e-12), axis=1)
        # plain Python scalars: no NumPy scalar conversions per sample
        return [make_result(q, th, vi, ins, it, st == CONVERGED, _STATUS_TEXT[st], tol)
                for q, th, vi, ins, it, st in zip(Q, theta.tolist(), viol.tolist(),
                                                  inside.tolist(), iters.tolist(),
                                                  status.tolist())]
