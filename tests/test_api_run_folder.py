"""``flexarm.run(…, DIR)`` leaves the same folder contents as ``flexarm … hydra.run.dir=DIR``
(README "Result store": result.h5, result.mcap, Hydra's ``.hydra/`` and the log ``flexarm.log``).

``run`` builds the job's record from the composed Hydra config (pipeline.store.provenance.job_record)
and logs into ``flexarm.log`` (issue 22)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

import flexarm

from ._forked_cli import FORKED

JOB = ["robot=puma560", "task=pose", "task.position=[0.5,0.1,0.3]", "stages=[task,kinematics]"]


def _contents(run_dir: Path) -> set[str]:
    return {str(p.relative_to(run_dir)) for p in run_dir.rglob("*") if not p.name.startswith(".flexarm")}


@pytest.mark.slow
def test_api_run_folder_matches_the_cli_run_folder(tmp_path):
    api_dir = Path(flexarm.run(JOB, tmp_path / "api")).parent
    cli_dir = tmp_path / "cli"
    res = FORKED.run([*JOB, "progress=false", f"hydra.run.dir={cli_dir}"], tmp_path)
    assert res.returncode == 0, res.stderr[-2000:]
    assert {"result.h5", "result.mcap", ".hydra/overrides.yaml", "flexarm.log"} <= _contents(cli_dir)
    assert _contents(api_dir) == _contents(cli_dir)
    assert yaml.safe_load((api_dir / ".hydra" / "overrides.yaml").read_text())[:len(JOB)] == JOB
    with flexarm.open_result(api_dir) as res:   # datasets named by their declarations
        q = res[flexarm.api.RESULTS.KIN_Q]
        assert q.shape == (1, 6) and (res["/kinematics/q"] == q).all()
        assert res.declaration("/kinematics/q").dims == ("sample", "joint")
        assert res.units(flexarm.api.RESULTS.KIN_RESIDUAL) == "m"
        assert all(res.declaration(p) for p in res.paths()
                   if p.rsplit("/", 1)[1] not in flexarm.api.RESULTS.DIMS)
