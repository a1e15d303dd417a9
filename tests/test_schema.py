"""The config schema mechanism (pipeline/schema.py): one key check, typed fields with ranges
declared beside them, named-entry mappings — and the structure, task and plugin files on it."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal

import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.schema import at_least, check_keys, greater_than, parse


@dataclass(frozen=True)
class Mass:
    mass: float = field(metadata=greater_than(0.0, finite=True))
    label: str = ""


@dataclass(frozen=True)
class Spec:
    count: int = field(default=1, metadata=at_least(1))
    mode: Literal["split", "added"] = "split"
    masses: dict[str, Mass] = field(default_factory=dict)
    extra: tuple[float | None, ...] | None = field(default=None, metadata=at_least(0.0))


def test_parse_fills_defaults_and_converts():
    spec = parse(Spec, {"count": 3, "masses": {"a": {"mass": 2}}, "extra": [1, None]}, "s")
    assert spec == Spec(3, "split", {"a": Mass(2.0)}, (1.0, None))
    assert isinstance(spec.masses["a"].mass, float)


@pytest.mark.parametrize("node, message", [
    ({"cuont": 2}, "s.cuont: unknown key (did you mean 'count'?); accepted keys: count, extra, "
                   "masses, mode."),
    ({"count": 0}, "s.count: must be ≥ 1, got 0."),
    ({"count": True}, "s.count: expected an integer ≥ 1, got True."),
    ({"mode": "splt"}, "s.mode: unknown value 'splt'; accepted: ['split', 'added'] (did you "
                       "mean 'split'?)."),
    ({"masses": [1]}, "s.masses: expected a mapping name: a mapping with keys mass, label, "
                      "got [1]."),
    ({"masses": {"tip": {}}}, "s.masses.tip.mass: required key missing or null (a number)"),
    ({"masses": {"tip": {"mass": math.inf}}}, "s.masses.tip.mass: must be finite and > 0.0, "
                                              "got inf."),
    ({"masses": {"tip": {"mass": 1, "lable": "x"}}}, "s.masses.tip.lable: unknown key (did you "
                                                     "mean 'label'?)"),
    ({"extra": [1.0, -2.0]}, "s.extra[1]: must be ≥ 0.0, got -2.0."),
])
def test_mistakes_name_the_key_the_value_and_what_is_accepted(node, message):
    with pytest.raises(ConfigError) as err:
        parse(Spec, node, "s")
    assert str(err.value).startswith(message), str(err.value)


def test_nan_is_outside_every_range():
    with pytest.raises(ConfigError, match="s.count"):
        check_range_of(Spec, "count", math.nan)
    with pytest.raises(ConfigError, match=r"s.extra\[0\]: must be ≥ 0.0, got nan"):
        parse(Spec, {"extra": [math.nan]}, "s")


def check_range_of(cls, name: str, value) -> None:
    from flexarm.pipeline.schema import check_range

    meta = next(f.metadata for f in cls.__dataclass_fields__.values() if f.name == name)
    check_range(value, meta, f"s.{name}")


def test_check_keys_gives_reasons_for_refused_keys_and_ignores_hydra_keys():
    check_keys({"_target_": "x", "a": 1}, ["a"], "n")
    check_keys([1, 2], ["a"], "n")              # not a mapping: the caller's type check
    with pytest.raises(ConfigError, match=r"^n.releases: not supported; use hinges\.$"):
        check_keys({"releases": 1}, ["a"], "n", {"releases": "use hinges"})
    with pytest.raises(ConfigError, match=r"^task.duraton: unknown key \(did you mean "
                                          r"'duration'\?\)"):
        check_keys({"duraton": 1}, ["duration", "dt"], "task")


def test_task_files_use_the_one_key_check():
    from flexarm.pipeline.tasks.build import task_from_config

    with pytest.raises(ConfigError, match=r"^task.positon: unknown key \(did you mean "
                                          r"'position'\?\); accepted keys: name, position, "
                                          r"rotation\.$"):
        task_from_config({"name": "pose", "positon": [1, 0, 0]})
