"""The ``constrained`` stage: Newmark with added constraints along the task, stored beside the
unconstrained response (``/constrained/…``)."""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.plan import make_plan
from flexarm.pipeline.report import compose_config
from flexarm.pipeline.runner import run_plan

BASE = ["robot=t3r3", "task=plate", "task.sides=[1]", "progress=false"]


def _run(tmp_path, *overrides):
    cfg = compose_config([*BASE, *overrides])
    out = run_plan(make_plan(cfg), cfg, tmp_path / "run")
    assert out.status == "complete", out.summary
    import h5py

    with h5py.File(out.path) as f:
        return {k: f[k][()] for k in ("/constrained/tip_displacement",
                                      "/constrained/free_tip_displacement",
                                      "/constrained/active", "/transient/tip_displacement")
                if k in f}


def test_inactive_constraints_reproduce_the_transient(tmp_path):
    res = _run(tmp_path, "stages=[transient,constrained]",
               "constrained.constraints=[{target: tip, axis: z, lower: -1.0, upper: 1.0}]")
    np.testing.assert_allclose(res["/constrained/tip_displacement"],
                               res["/transient/tip_displacement"], rtol=0, atol=1e-10)
    np.testing.assert_array_equal(res["/constrained/free_tip_displacement"],
                                  res["/transient/tip_displacement"])
    assert not res["/constrained/active"].any()


@pytest.mark.parametrize("method", ["l1", "bounded_ls"])
def test_an_active_tip_bound_holds_at_every_step(tmp_path, method):
    free = _run(tmp_path, "stages=[transient]")["/transient/tip_displacement"][:, 2]
    bound = 0.5 * free.min()  # the gravity sag goes below it
    res = _run(tmp_path, "stages=[constrained]", f"constrained.method={method}",
               f"constrained.constraints=[{{target: tip, axis: z, lower: {bound}}}]")
    z = res["/constrained/tip_displacement"][:, 2]
    assert z.min() >= bound - 1e-9 and res["/constrained/active"].any()
    np.testing.assert_array_equal(res["/constrained/free_tip_displacement"][:, 2], free)


@pytest.mark.parametrize("overrides, fragment", [
    (["stages=[constrained]"], "needs at least one constraint"),
    (["stages=[constrained]", "constrained.constraints=[{target: elbow, axis: z, lower: 0}]"],
     "target"),
    (["stages=[constrained]", "constrained.method=lasso",
      "constrained.constraints=[{target: tip, axis: z, lower: 0}]"], "constrained.method"),
    (["task=pose", "task.position=[2.0,0.25,0.5]", "stages=[constrained]"], "timed task"),
])
def test_bad_constrained_config_is_refused(overrides, fragment):
    base = BASE if "task=pose" not in overrides else ["robot=t3r3", "progress=false"]
    with pytest.raises(ConfigError, match=fragment):
        make_plan(compose_config([*base, *overrides]))
