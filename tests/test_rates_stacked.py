"""The stacked velocity LP of Table 3.5: its sizes, and the same answer from every LP method,
checked against HiGHS and against the per-point solution J⁻¹Ẋ."""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.optim import linprog
from flexarm.pipeline.rates.stacked import (SIZES, plate_side_blocks, stacked_rates,
                                            stacked_velocity_lp)

METHODS = [("simplex", {}), ("karmarkar", {}),
           ("karmarkar", {"alpha": 0.25, "step": "classical", "max_iter": 5000}),
           ("highs", {"solver": "simplex"}), ("highs", {"solver": "ipm"})]


@pytest.fixture(scope="module")
def one_side():
    return plate_side_blocks(1)


def test_sizes_of_table_3_5(one_side):
    J, twist = one_side
    assert J.shape == (11, 6, 6) and twist.shape == (11, 6)
    lp = stacked_velocity_lp(J, twist)
    assert lp["A_eq"].shape == (66, SIZES[1]) == (66, 264)
    assert max(np.linalg.cond(j) for j in J) < 1e3           # regular wrist along the side
    assert np.abs(twist[:, :3]).max() > 0.1                   # the path really moves


@pytest.mark.parametrize("method,options", METHODS, ids=lambda v: str(v))
def test_every_method_gives_the_per_point_rates(one_side, method, options):
    J, twist = one_side
    lp = stacked_velocity_lp(J, twist)
    ref = linprog(**lp, method="highs")
    r = linprog(**lp, method=method, **options)
    assert r.success, (r.message, r.stop_reason)
    assert r.fun == pytest.approx(ref.fun, rel=1e-9)
    qd = stacked_rates(r.x, *J.shape)
    exact = np.linalg.solve(J, twist[:, :, None])[:, :, 0]
    np.testing.assert_allclose(qd, exact, atol=1e-10)


def test_four_sides_karmarkar_long_steps_within_60_iterations():
    J, twist = plate_side_blocks(4)
    lp = stacked_velocity_lp(J, twist)
    assert lp["A_eq"].shape[1] == 1056
    r = linprog(**lp, method="karmarkar")
    assert r.success and r.iterations <= 60
    assert r.fun == pytest.approx(linprog(**lp, method="highs").fun, rel=1e-9)


def test_bad_sizes_are_config_errors():
    with pytest.raises(ConfigError, match="264"):
        plate_side_blocks(3)
    with pytest.raises(ConfigError, match="K, m, n"):
        stacked_velocity_lp(np.eye(3), np.ones(3))
