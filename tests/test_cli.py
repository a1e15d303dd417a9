"""End-to-end runs of the ``flexarm`` command and its error handling: the real entry point in a
process of its own (forked from one that imported flexarm once: tests/_forked_cli.py), and the
installed console script in a subprocess."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

from flexarm.pipeline.compare import main as compare_main
from ._forked_cli import FORKED
from .conftest import HANG_GUARD_S

BIN = Path(sys.executable).parent


def _arguments(tmp_path: Path, overrides: tuple[str, ...]) -> list[str]:
    return [f"hydra.run.dir={tmp_path / 'run'}", "progress=false", *overrides]


def flexarm(tmp_path: Path, *overrides: str, env: dict | None = None) -> subprocess.CompletedProcess:
    """Run the ``flexarm`` entry point into ``tmp_path/run`` from ``tmp_path`` (so nothing lands
    in the repo), in a forked process; ``env`` is added to its environment (a ``PYTHONPATH``
    also goes first on its ``sys.path``, as an interpreter start would put it)."""
    path = (env or {}).get("PYTHONPATH")
    return FORKED.run(_arguments(tmp_path, overrides), tmp_path, env=env,
                      pythonpath=path.split(os.pathsep) if path else None)


def console_script(tmp_path: Path, *overrides: str) -> subprocess.CompletedProcess:
    """Run the installed ``flexarm`` console script as :func:`flexarm` runs the entry point."""
    return subprocess.run([str(BIN / "flexarm"), *_arguments(tmp_path, overrides)], cwd=tmp_path,
                          capture_output=True, text=True, timeout=HANG_GUARD_S)


def test_task_stage_run_writes_complete_files_and_compare_reads_them(tmp_path, capsys):
    res = flexarm(tmp_path, "robot=puma560", "task=stepped_shaft", "stages=[task]")
    assert res.returncode == 0, res.stderr
    run = tmp_path / "run"
    assert (run / "result.h5").is_file() and (run / "result.mcap").is_file()
    assert (run / ".hydra" / "config.yaml").is_file() and (run / "flexarm.log").is_file()
    with h5py.File(run / "result.h5") as f:
        assert f.attrs["status"] == "complete"
        for key in ("created_utc", "flexarm_version", "config_yaml", "versions"):
            assert key in f.attrs
        assert f["/robot"].attrs["name"] == "puma560" and f["/robot"].attrs["n_joints"] == 6
        assert f["/task/position"].shape[1] == 3 and f["/task/t"].attrs["units"] == "s"
        np.testing.assert_allclose(f["/task/position"][0], [0.50, 0.2754, 0.3])
    assert not list(tmp_path.glob("*.h5"))  # nothing written to the current directory
    assert compare_main([str(run), "--csv", str(tmp_path / "c.csv")]) == 0
    assert "stepped_shaft" in capsys.readouterr().out
    assert "puma560" in (tmp_path / "c.csv").read_text()


@pytest.mark.parametrize("overrides, fragment", [
    (["robot=nosuchrobot"], "robot=nosuchrobot: no such robot config"),
    (["robot=puma650"], "Did you mean puma560?"),
    (["+stage=[task]"], "Did you mean stages?"),
    (["task=pose", "task.position=[5,0,0]"], "out of the reach of robot t3r3"),
])
def test_console_script_refuses_mistakes_with_exit_2_and_no_run_folder(tmp_path, overrides, fragment):
    """The installed console script (the full table of mistakes is tests/test_mistakes.py)."""
    res = console_script(tmp_path, *overrides)
    assert res.returncode == 2, res.stderr
    assert fragment in res.stderr, res.stderr
    assert res.stderr.count("flexarm: error:") == 1 and "Traceback" not in res.stderr
    assert not (tmp_path / "run").exists()
