"""Plugin constructor arguments are parsed by the one config schema (pipeline/schema.py parse).

The registry turns a constructor's keyword parameters into a schema (type hints via
``schema_type``, ranges from a dataclass plugin's field metadata); the ``ik`` node's tracking
keys are ``TrackingConfig``, the same for a plugin that declares them and one that does not.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.ik.config import build_ik
from flexarm.pipeline.registry import constructor_parameters, instantiate_plugin
from flexarm.pipeline.schema import at_least, schema_type
from tests._conformance import builtin_robot


class Rates:
    """A third-party rate solver with typed keyword parameters."""

    def __init__(self, tol: float, mode: Literal["a", "b"] = "a",
                 start: Sequence[float] | None = None, extra: dict[str, Any] | None = None):
        self.tol, self.mode, self.start, self.extra = tol, mode, start, extra

    def solve(self, problem):  # pragma: no cover - not called
        raise AssertionError


class OpenRates:
    """Takes any keyword (its own ``**kwargs``, not passed to a base): names cannot be checked,
    the declared ones still are."""

    def __init__(self, tol: float = 1.0, **kwargs):
        self.tol, self.kwargs = tol, kwargs

    def solve(self, problem):  # pragma: no cover - not called
        raise AssertionError


@dataclass(kw_only=True)
class Ranged:
    """A dataclass linear solver with a range beside its field."""

    n: int = field(default=1, metadata=at_least(1))

    def factorize(self, A):  # pragma: no cover - not called
        raise AssertionError


class BareIK:
    """A third-party IK plugin without any tracking key in its constructor."""

    def __init__(self, tol: float = 1e-9):
        self.tol = tol

    def solve(self, robot, target, q_start, q_previous=None):  # pragma: no cover
        raise AssertionError


@pytest.fixture
def registered(monkeypatch):
    module = type(sys)("flexarm_test_args")
    for cls in (Rates, OpenRates, Ranged, BareIK):
        setattr(module, cls.__name__, cls)
    monkeypatch.setitem(sys.modules, "flexarm_test_args", module)
    monkeypatch.setattr("flexarm.pipeline.registry.registered_targets",
                        lambda group: {f"flexarm_test_args.{c.__name__}": c.__name__.lower()
                                       for c in (Rates, OpenRates, Ranged, BareIK)})
    return lambda group, name, **kw: instantiate_plugin(
        group, {"_target_": f"flexarm_test_args.{name}", **kw})


def test_schema_type_of_hints():
    assert schema_type(Sequence[float] | None) == tuple[float, ...] | None
    assert schema_type(list[int]) == tuple[int, ...]
    assert schema_type(dict[str, Any] | None) == dict[str, Any] | None
    assert schema_type(Literal["a"]) == Literal["a"] and schema_type(int | None) == int | None
    assert schema_type(object) is Any and schema_type(Sequence[object] | None) == tuple[Any, ...] | None


@pytest.mark.parametrize("kw, message", [
    ({}, "rates.tol: required key missing"),
    ({"tol": "x"}, "rates.tol: expected a number, got 'x'"),
    ({"tol": 1, "mode": "c"}, "rates.mode: unknown value 'c'; accepted: ['a', 'b']"),
    ({"tol": 1, "toll": 2}, "rates.toll: unknown key (did you mean 'tol'?)"),
    ({"tol": 1, "start": [1, "x"]}, "rates.start[1]: expected a number"),
    ({"tol": 1, "extra": [1]}, "rates.extra: expected a mapping"),
])
def test_arguments_refused_with_the_key(registered, kw, message):
    with pytest.raises(ConfigError) as err:
        registered("rates", "Rates", **kw)
    assert message in str(err.value)


def test_arguments_converted_by_their_types(registered):
    plugin = registered("rates", "Rates", tol=1, start=[1, 2.5], extra={"k": [1]})
    assert plugin.tol == 1.0 and isinstance(plugin.tol, float)
    assert plugin.start == (1.0, 2.5) and plugin.extra == {"k": [1]} and plugin.mode == "a"


def test_open_ended_constructor_gets_unknown_keys(registered):
    plugin = registered("rates", "OpenRates", tol=1, anything=[1, 2])
    assert plugin.kwargs == {"anything": [1, 2]} and plugin.tol == 1.0
    assert isinstance(plugin.tol, float)
    with pytest.raises(ConfigError, match="rates.tol: expected a number"):
        registered("rates", "OpenRates", tol="x")


def test_dataclass_field_range(registered):
    assert registered("linsolver", "Ranged", n=3).n == 3
    with pytest.raises(ConfigError, match=r"linsolver.n: must be ≥ 1, got 0"):
        registered("linsolver", "Ranged", n=0)
    params, open_ended = constructor_parameters(Ranged)
    assert not open_ended and params["n"].default == 1 and params["n"].metadata["min"] == 1


def test_tracking_keys_of_a_plugin_that_does_not_declare_them(registered):
    robot = builtin_robot("t3r3")
    node = {"_target_": "flexarm_test_args.BareIK", "tol": 1e-8, "multistart": 3,
            "seed": [0, 30, -60, 0, 0, 0], "stop_on_failure": True}
    solver, opts = build_ik(node, robot)
    assert isinstance(solver, BareIK) and solver.tol == 1e-8 and not hasattr(solver, "seed")
    assert opts.multistart == 3 and opts.stop_on_failure and opts.seed is not None
    assert build_ik({"_target_": node["_target_"]}, robot)[1].multistart == 8
    for key, bad, message in (("multistart", -1, "ik.multistart: must be ≥ 0"),
                              ("seed", [1, 2], "ik.seed"),
                              ("constraints", 5, "ik.constraints: expected a list of constraint"),
                              ("constraints", [{"type": "plane", "link": 2, "normal": [0, 0, 1],
                                                "offset": 0.2}], "does not take extra")):
        with pytest.raises(ConfigError, match=message):
            build_ik({**node, key: bad}, robot)
