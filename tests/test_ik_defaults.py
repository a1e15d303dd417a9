"""One set of defaults per IK plugin (issue 21): the plugin's dataclass holds them and every
``configs/ik/*.yaml`` lists each constructor field with the same value, so ``SLA()`` in Python
and ``ik=sla`` from a config are the same solver; and one restart sequence for every caller."""

from __future__ import annotations

import dataclasses
import importlib
from pathlib import Path

import numpy as np
import pytest
import yaml

from flexarm.pipeline.ik.plugin_base import IKPlugin
from flexarm.pipeline.ik.solve_loop import Restarts, restart_points, solve_loop
from flexarm.pipeline.protocols import IKResult, PositionIKDefaults
from flexarm.pipeline.robot.model import RobotModel

CONFIGS = Path(__file__).resolve().parents[1] / "configs" / "ik"
NAMES = sorted(p.stem for p in CONFIGS.glob("*.yaml"))


def _plugin_class(node: dict) -> type:
    module, _, attr = node["_target_"].rpartition(".")
    return getattr(importlib.import_module(module), attr)


def _fields(cls: type) -> dict:
    """Constructor fields → default values of a plugin dataclass."""
    out = {}
    for f in dataclasses.fields(cls):
        if not f.init:
            continue
        if f.default is not dataclasses.MISSING:
            out[f.name] = f.default
        elif f.default_factory is not dataclasses.MISSING:
            out[f.name] = f.default_factory()
    return out


@pytest.mark.parametrize("name", NAMES)
def test_config_lists_every_field_with_the_dataclass_default(name):
    node = yaml.safe_load((CONFIGS / f"{name}.yaml").read_text())
    cls = _plugin_class(node)
    assert issubclass(cls, IKPlugin)
    defaults = _fields(cls)
    keys = set(node) - {"_target_"}
    assert keys == set(defaults), (f"{name}.yaml: keys not fields {sorted(keys - set(defaults))}"
                                   f", fields not keys {sorted(set(defaults) - keys)}")
    differ = {k: (node[k], defaults[k]) for k in keys if node[k] != defaults[k]
              or type(node[k]) is not type(defaults[k])}
    assert not differ, f"{name}.yaml (config, dataclass): {differ}"


def test_sla_in_python_restarts_as_the_config_does():
    """The knot issue 21 names: ``SLA()`` was local only while sla.yaml restarted 100 times."""
    from flexarm.plugins.ik.sla import SLA

    assert SLA().restarts == yaml.safe_load((CONFIGS / "sla.yaml").read_text())["restarts"] > 0


def _box_robot(lower, upper) -> RobotModel:
    """Only the limits of a robot (what the restart sequence reads)."""
    class Limits:
        pass
    bot = Limits()
    bot.lower, bot.upper = np.asarray(lower, float), np.asarray(upper, float)
    bot.n = bot.lower.shape[0]
    return bot  # type: ignore[return-value]


def test_restart_points_are_the_halton_points_inside_the_limits():
    """Unscrambled (seed 0), point r in base b is the radical inverse of r, mapped into the
    middle 96 % of each joint's range; an unlimited side spans 2π from the other."""
    lower = np.array([-1.0, 0.0, -np.inf])
    upper = np.array([1.0, 2.0, 0.5])
    pts = restart_points(lower, upper, 0, 1, 4)
    radical = {2: [0.5, 0.25, 0.75, 0.125], 3: [1 / 3, 2 / 3, 1 / 9, 4 / 9],
               5: [0.2, 0.4, 0.6, 0.8]}
    lo = np.array([-1.0, 0.0, 0.5 - 2 * np.pi])
    for j, base in enumerate((2, 3, 5)):
        u = np.array(radical[base])
        np.testing.assert_allclose(pts[:, j], lo[j] + (upper[j] - lo[j]) * (0.02 + 0.96 * u),
                                   rtol=0, atol=1e-15)
    # a scrambled sequence is another sequence inside the same box, the same for the same seed
    a, b = restart_points(lower, upper, 7, 1, 50), restart_points(lower, upper, 7, 1, 50)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, restart_points(lower, upper, 0, 1, 50))
    assert np.all((a >= lo) & (a <= upper))
    with pytest.raises(ValueError, match="first must be >= 1"):
        restart_points(lower, upper, 0, 0, 3)


def test_every_plugin_kind_draws_the_same_restart_starts():
    """The protocol's default (third-party plugins) and IKPlugin with seed 0 give the same
    points; the seed scrambles them."""
    from flexarm.plugins.ik.lsm import LSM

    robot = _box_robot([-2.0, -1.0], [2.0, 3.0])
    plain = PositionIKDefaults().restart_starts(robot, 1, 6)
    np.testing.assert_array_equal(plain, LSM(restart_seed=0).restart_starts(robot, 1, 6))
    assert not np.allclose(plain, LSM(restart_seed=3).restart_starts(robot, 1, 6))


def test_solve_loop_stops_at_the_first_success_and_keeps_the_best_otherwise():
    lower, upper = np.array([-1.0, -1.0]), np.array([1.0, 1.0])
    starts = restart_points(lower, upper, 0, 1, 5)
    seen = []

    def local(q):
        seen.append(q.copy())
        k = len(seen)
        return IKResult(q=q, success=k == 3, residual=1.0 / k, iterations=k, message="m")

    fail = IKResult(q=np.zeros(2), success=False, residual=2.0, iterations=1, message="m")
    res = solve_loop(local, fail, lower, upper, Restarts(5))
    assert res.success and len(seen) == 3 and "restart 3 of 5" in res.message
    np.testing.assert_array_equal(np.array(seen), starts[:3])

    seen.clear()
    never = lambda q: IKResult(q=q, success=False, residual=float(abs(q[0] - starts[1, 0])) + 1,  # noqa: E731
                               iterations=1, message="m")
    best = solve_loop(never, fail, lower, upper, Restarts(5))
    np.testing.assert_array_equal(best.q, starts[1])
    assert "best of the start and 5 restart(s)" in best.message
    assert solve_loop(never, fail, lower, upper, Restarts(0)) is fail
