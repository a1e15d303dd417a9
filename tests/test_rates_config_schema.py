"""The ``rates`` problem options are the schema ``RateConfig``: its keys are the keyword
arguments every rate plugin takes (``RatePlugin``), typos get a "did you mean"."""

from __future__ import annotations

import inspect

import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.rates.config import OPTION_KEYS, rate_options
from flexarm.pipeline.rates.plugin_base import RatePlugin


def test_schema_keys_are_the_plugin_arguments():
    params = inspect.signature(RatePlugin.__init__).parameters
    assert set(OPTION_KEYS) == set(params) - {"self"}
    defaults = rate_options({k: p.default for k, p in params.items() if k != "self"}, None)
    assert defaults == rate_options({}, None)     # no robot needed without per-joint values


@pytest.mark.parametrize("cfg, match", [
    ({"secondary": "mid_rnage"}, r"rates\.secondary: .*did you mean 'mid_range'"),
    ({"linear_rows": [{"a": [1.0], "bb": 1}]}, r"rates\.linear_rows\[0\]\.bb: .*did you mean 'b'"),
    ({"dt": float("nan")}, r"rates\.dt: must be finite and > 0\.0 \(s\)"),
    ({"speed_limit_joints": [-1]}, r"rates\.speed_limit_joints\[0\]: must be ≥ 0"),
])
def test_messages_name_the_key(cfg, match):
    with pytest.raises(ConfigError, match=match):
        rate_options(cfg, None)
