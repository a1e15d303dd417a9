"""A qpsolvers peer's own time, apart from flexarm's wrapper around it (Table 2.8's peer rows).

The ``qp`` rate plugin with a qpsolvers backend runs proximal rounds (one backend solve each),
polishes each round on its active set and certifies the answer; the run's
``rates_solve_time_s`` times all of it. :func:`backend_times` re-solves the stored run's rate
problems in this process with every ``qpsolvers.solve_problem`` call timed, which splits each
sample's time into the backend's calls (qpsolvers' conversion included) and the rest.
"""

from __future__ import annotations

import time
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

import h5py
import numpy as np

from ..store import result_schema as rs
from .runs import Job


@contextmanager
def timed_backend_calls() -> Iterator[list[float]]:
    """While open, every ``qpsolvers.solve_problem`` call appends its wall time (s) to the
    yielded list."""
    import qpsolvers

    original = qpsolvers.solve_problem
    calls: list[float] = []

    def timed(*args, **kwargs):
        t0 = time.perf_counter()
        try:
            return original(*args, **kwargs)
        finally:
            calls.append(time.perf_counter() - t0)

    qpsolvers.solve_problem = timed
    try:
        yield calls
    finally:
        qpsolvers.solve_problem = original


def backend_times(job: Job, out: Path) -> tuple[float, float]:
    """(backend, wrapper) median seconds per sample of the rate solves of ``job``'s stored run.

    The run's position solutions ``/kinematics/q`` are re-used; the rate analysis runs once
    untimed on the first samples (as the pipeline does, so compilation is not counted), then
    once over every sample with the backend's calls timed and assigned to their sample (a
    sample is two solver calls: velocity and acceleration). Per sample, wrapper = the solver's
    whole time − the backend's; both are medians over the samples, like the run's
    ``rates_solve_median_s``.
    """
    from ..plan import make_plan
    from ..rates.analysis import rate_analysis

    plan = make_plan(job.cfg)
    with h5py.File(job.result(out), "r") as f:
        q = f[rs.KIN_Q.path][()]
    warm = min(len(q), 8)
    rate_analysis(plan.robot, plan.rates, plan.samples.head(warm), q[:warm], plan.rate_options)
    solver, per_solve = plan.rates, []
    solve, own = solver.solve, "solve" in vars(solver)
    with timed_backend_calls() as calls:
        def counted(problem):
            first = len(calls)
            try:
                return solve(problem)
            finally:
                per_solve.append(float(np.sum(calls[first:])))

        solver.solve = counted
        try:
            rates = rate_analysis(plan.robot, solver, plan.samples, q, plan.rate_options)
        finally:
            if own:
                solver.solve = solve
            else:
                del solver.solve               # the class's method again
    backend = np.asarray(per_solve).reshape(len(q), 2).sum(axis=1)
    whole = np.asarray(rates.solve_time_s)
    return float(np.median(backend)), float(np.median(whole - backend))
