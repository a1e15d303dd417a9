"""Run folders never mix two runs and every write failure ends cleanly (docs/trust.md, "Run
directories"): the lock (taken first, atomically; stale = its pid gone or another process),
the numbered set of an earlier run (one free N for every file), each run's own provenance, and
a full disk, a file-size limit or an unwritable folder — one line, a consistent status, no
temporary file, no lock left (in-process checks, and the real CLI where the process matters)."""

from __future__ import annotations

import errno
import json
import os
import resource
import signal
import subprocess
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

from flexarm.pipeline.errors import ConfigError, StageError
from flexarm.pipeline.store import hdf5, space
from flexarm.pipeline.store.lock import LOCK_NAME, process_start, run_lock

from .test_cli import BIN, flexarm
from .test_trust import _start_slow_transient, _wait_for_checkpoint
from .conftest import HANG_GUARD_S



def _lock_of(folder: Path) -> dict:
    return json.loads((folder / LOCK_NAME).read_text())


def test_the_lock_is_exclusive_reentrant_and_released(tmp_path):
    with run_lock(tmp_path / "run"):
        record = _lock_of(tmp_path / "run")
        assert record == {"pid": os.getpid(), "start": process_start(os.getpid())}
        with run_lock(tmp_path / "run"):          # the runner inside the CLI's lock
            pass
        assert (tmp_path / "run" / LOCK_NAME).exists()
    assert sorted(os.listdir(tmp_path / "run")) == []   # no lock, no temporary file


def test_a_lock_of_a_live_run_refuses_and_stale_locks_are_taken_over(tmp_path):
    """Stale: a dead pid, pid 1 (alive but not the run that wrote the lock), a bare pid of an
    older flexarm, a live pid whose start time differs (pid reused). Live: pid and start time
    of a running process."""
    run = tmp_path / "run"
    run.mkdir()
    holder = subprocess.Popen(["sleep", "600"])
    try:
        start = process_start(holder.pid)
        assert start is not None
        (run / LOCK_NAME).write_text(json.dumps({"pid": holder.pid, "start": start}))
        with pytest.raises(ConfigError, match="in use by another flexarm run"):
            with run_lock(run):
                pass
        assert _lock_of(run) == {"pid": holder.pid, "start": start}   # left as it was
        stale = {"pid 1": {"pid": 1, "start": "0"}, "bare pid 1": 1,
                 "reused pid": {"pid": holder.pid, "start": str(int(start) + 1)}}
    finally:
        holder.kill()
        holder.wait()
    stale["dead pid"] = {"pid": holder.pid, "start": start}
    for name, record in stale.items():
        (run / LOCK_NAME).write_text(json.dumps(record))
        with run_lock(run):
            assert _lock_of(run)["pid"] == os.getpid(), name
        assert not (run / LOCK_NAME).exists(), name


def test_an_unwritable_folder_is_one_configerror():
    with pytest.raises(ConfigError, match="cannot write there"):   # /proc: refused even to root
        with run_lock(Path("/proc/flexarm-run")):
            pass


def test_an_earlier_run_is_kept_under_one_free_number(tmp_path):
    """result.1.mcap alone exists: the earlier result.h5, result.mcap and .hydra all become
    number 2 (never result.1.h5 beside someone else's result.1.mcap), nothing is replaced."""
    from flexarm.pipeline.runner import prepare_run_dir

    run = tmp_path / "run"
    (run / ".hydra").mkdir(parents=True)
    for name, text in {"result.h5": "h5", "result.mcap": "mcap", "result.1.mcap": "old mcap",
                       ".hydra/overrides.yaml": "- robot=t3r3\n",
                       ".result.h5.99999.tmp": "dead run's temporary"}.items():
        (run / name).write_text(text)
    prepare_run_dir(run)
    files = {str(p.relative_to(run)): p.read_text() for p in run.rglob("*") if p.is_file()}
    assert files == {"result.2.h5": "h5", "result.2.mcap": "mcap", "result.1.mcap": "old mcap",
                     ".hydra.2/overrides.yaml": "- robot=t3r3\n"}


def _tiny_result() -> hdf5.ResultData:
    data = hdf5.ResultData()
    data.add("/task/position", np.zeros((50, 3)))
    return data


def test_not_enough_free_space_refuses_before_writing(tmp_path, monkeypatch):
    monkeypatch.setattr(space.shutil, "disk_usage",
                        lambda _: type("U", (), {"free": 10_000})())
    with pytest.raises(OSError) as info:
        hdf5.write_result(tmp_path, _tiny_result(), "complete")
    assert info.value.errno == errno.ENOSPC and "MB free" in str(info.value)
    assert list(tmp_path.iterdir()) == []


def test_a_failing_write_leaves_no_temporary_file_and_the_old_result(tmp_path, monkeypatch):
    first = hdf5.write_result(tmp_path, _tiny_result(), "running")
    before = first.read_bytes()

    real_open = open

    class FullDisk:
        """The temporary file is created, then its write fails as on a full disk."""

        def __init__(self, path, mode):
            self.file = real_open(path, mode)

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.file.close()

        def write(self, image):
            self.file.write(image[:100])
            raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(hdf5, "open", FullDisk, raising=False)
    with pytest.raises(OSError, match="No space left"):
        hdf5.write_result(tmp_path, _tiny_result(), "complete")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["result.h5"]
    assert first.read_bytes() == before


def _plan_and_config(run_dir_overrides=()):
    from flexarm.pipeline.compose import compose_config
    from flexarm.pipeline.plan import make_plan

    cfg = compose_config(["robot=puma560", "task=stepped_shaft", "stages=[task]",
                          "progress=false", *run_dir_overrides])
    return make_plan(cfg), cfg


def test_a_result_that_cannot_be_written_is_failed_in_what_was_written(tmp_path, monkeypatch):
    """The MCAP cannot be written (permission denied): one StageError, result.h5 says failed
    with the reason, no lock, no temporary file."""
    from flexarm.pipeline import runner

    def denied(*a, **k):
        raise PermissionError(errno.EACCES, "Permission denied")

    monkeypatch.setattr(runner, "write_mcap", denied)
    plan, cfg = _plan_and_config()
    with pytest.raises(StageError, match="Permission denied.*marked failed"):
        runner.run_plan(plan, cfg, tmp_path / "run")
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == ["result.h5"]
    with h5py.File(tmp_path / "run" / "result.h5") as f:
        assert f.attrs["status"] == "failed" and "Permission denied" in f.attrs["error"]


def _no_traceback(err: str) -> None:
    assert "Traceback" not in err and "Exception ignored" not in err, err


def test_a_file_size_limit_ends_with_one_line_and_a_failed_checkpoint(tmp_path):
    """The real CLI under ``ulimit -f`` (40 kB, SIGXFSZ ignored: writes fail with EFBIG as on a
    full disk): the first checkpoint (26 kB) fits, the next (55 kB) does not — or, on a cold
    numba cache, writing the kinematics kernels' cache fails first. libhdf5 used to crash."""
    def limited():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (40_000, 40_000))

    run = tmp_path / "run"
    res = subprocess.run([str(BIN / "flexarm"), f"hydra.run.dir={run}", "progress=false",
                          "robot=t3r3", "task=plate", "stages=[task,kinematics]"],
                         cwd=tmp_path, capture_output=True, text=True, preexec_fn=limited,
                         timeout=HANG_GUARD_S)
    assert res.returncode == 1, (res.returncode, res.stderr)   # not -11 (SIGSEGV)
    _no_traceback(res.stderr)
    errors = [ln for ln in res.stderr.splitlines() if ln.startswith("flexarm: error:")]
    assert len(errors) == 1 and "File too large" in errors[0], res.stderr
    names = {p.name for p in run.iterdir()}   # result.mcap: when the limit hit numba's cache
    assert {".hydra", "flexarm.log", "result.h5"} <= names <= {".hydra", "flexarm.log",
                                                               "result.h5", "result.mcap"}
    with h5py.File(run / "result.h5") as f:
        assert f.attrs["status"] == "failed" and "File too large" in f.attrs["error"]
        assert json.loads(f.attrs["stages_done"]) == ["task"]


@pytest.mark.slow
def test_a_second_run_into_a_running_folder_is_refused_and_changes_nothing(tmp_path):
    """Run A (t3r3, a long transient) holds the folder; run B (puma560) started into it is
    refused before Hydra writes anything there (no log lines, no .hydra, no rename); Ctrl-C
    pressed again and again during A's end gives one status, interrupted, in A's own files."""
    run = tmp_path / "run"
    first = _start_slow_transient(tmp_path)
    try:
        _wait_for_checkpoint(run / "result.h5", "modal", first)
        mine = ("result.h5", "flexarm.log")   # A's own checkpoint and log may still change
        before = {p.name: p.stat().st_mtime_ns for p in run.iterdir() if p.name not in mine}
        log_before = (run / "flexarm.log").read_text()
        second = flexarm(tmp_path, "robot=puma560", "task=stepped_shaft", "stages=[task]")
        assert second.returncode == 2, second.stderr
        assert "in use by another flexarm run" in second.stderr
        _no_traceback(second.stderr)
        assert {p.name: p.stat().st_mtime_ns for p in run.iterdir()
                if p.name not in mine} == before
        assert "puma560" not in (run / "flexarm.log").read_text()[len(log_before):]
        while first.poll() is None:    # Ctrl-C again and again until it has ended
            first.send_signal(signal.SIGINT)
            time.sleep(0.05)
        out, err = first.communicate(timeout=HANG_GUARD_S)
    finally:
        if first.poll() is None:
            first.kill()
    assert first.returncode == 130, err
    _no_traceback(err)
    assert all(ln.startswith("flexarm:") for ln in err.strip().splitlines()), err
    names = sorted(p.name for p in run.iterdir())
    assert names == [".hydra", "flexarm.log", "result.h5", "result.mcap"], names
    overrides = (run / ".hydra" / "overrides.yaml").read_text()
    assert "robot=t3r3" in overrides and "puma560" not in overrides
    with h5py.File(run / "result.h5") as f:
        assert f.attrs["status"] == "interrupted"
        assert "robot=t3r3" in json.loads(f.attrs["overrides"])
        assert f["/robot"].attrs["name"] == "t3r3"


def _wait_until_importing(proc: subprocess.Popen) -> None:
    """Until numpy's extension is mapped: flexarm/__init__ (which takes SIGINT over for the
    start-up) has run, the rest of the imports, the compose and the plan are still ahead."""
    maps = Path(f"/proc/{proc.pid}/maps")
    while proc.poll() is None:
        try:
            if "_multiarray_umath" in maps.read_text():
                return
        except OSError:
            pass
        time.sleep(0.002)


@pytest.mark.slow
def test_sigint_while_starting_is_one_line_and_exit_130(tmp_path):
    """SIGINT during the imports, Hydra's compose, the plan or the numba cache load."""
    run = tmp_path / "run"
    for delay_s in (0.0, 0.3, 1.0):   # where in the start-up it lands, never the verdict
        proc = subprocess.Popen([str(BIN / "flexarm"), f"hydra.run.dir={run}", "progress=false",
                                 "robot=t3r3", "task=plate", "transient.dt=2e-5"], cwd=tmp_path,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        _wait_until_importing(proc)
        time.sleep(delay_s)
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=HANG_GUARD_S)
        assert proc.returncode == 130, (delay_s, err)
        _no_traceback(err)
        assert len(err.strip().splitlines()) <= 2 and err.startswith("flexarm:"), (delay_s, err)
        assert not (run / LOCK_NAME).exists()


def test_a_run_that_cannot_fit_on_the_disk_is_refused_before_its_first_stage(tmp_path,
                                                                              monkeypatch):
    """The run's lower-bound size against the free space, before anything is written."""
    from flexarm.pipeline import runner

    plan, cfg = _plan_and_config()
    free = runner.stored_size(plan) - 1
    monkeypatch.setattr(space.shutil, "disk_usage", lambda _: type("U", (), {"free": free})())
    with pytest.raises(ConfigError, match="this run's result files: about .* MB needed, .* MB free"):
        runner.run_plan(plan, cfg, tmp_path / "run")
    assert list((tmp_path / "run").iterdir()) == []
