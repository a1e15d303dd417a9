"""Results that can be trusted: no wrong "complete", interruptions keep finished stages, sweeps
survive bad jobs, run directories never lose a result (the real entry point, each run in a
process of its own: the console script where signals matter, else forked, tests/_forked_cli.py)."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import time
from pathlib import Path

import h5py
import pytest

from ._forked_cli import FORKED
from .conftest import HANG_GUARD_S
from .test_cli import BIN, flexarm


def _attrs(path: Path) -> dict:
    with h5py.File(path) as f:
        return dict(f.attrs)


def test_rate_limit_the_task_cannot_meet_gives_partial_and_no_transient(tmp_path):
    """9 of 11 rate solves fail under 1 deg/s limits: the transient must not run on them."""
    res = flexarm(tmp_path, "robot=t3r3", "task=plate", "task.sides=[1]",
                  "robot.max_velocity=[1,1,1,1,1,1]")
    assert res.returncode == 3, res.stderr
    assert "rate solve failed" in res.stderr and "Traceback" not in res.stderr
    with h5py.File(tmp_path / "run" / "result.h5") as f:
        assert f.attrs["status"] == "partial"
        failed = json.loads(f.attrs["failed_samples"])
        assert failed["rates"] == int((~f["/kinematics/rates_success"][()]).sum()) > 0
        notes = json.loads(f.attrs["notes"])
        assert "rate solve failed" in notes["skipped transient"]
        assert "/transient" not in f and "/modal" in f  # modal needs positions only


def test_allow_unreachable_runs_downstream_stages_on_the_reachable_samples(tmp_path):
    res = flexarm(tmp_path, "robot=t3r3", "task=grid", "task.x=[0.2,1.5]", "task.y=[0.0]",
                  "task.z=[0.1]", "stages=[task,kinematics,modal]", "allow_unreachable=true")
    assert res.returncode == 3, res.stderr
    with h5py.File(tmp_path / "run" / "result.h5") as f:
        assert f.attrs["status"] == "partial"
        assert list(f["/kinematics/success"][()]) == [False, True]
        assert f["/modal/frequencies_hz"].shape[0] == 1


def _start_slow_transient(tmp_path: Path) -> subprocess.Popen:
    """A plate run whose transient stage takes many seconds (tiny Newmark step)."""
    args = [str(BIN / "flexarm"), f"hydra.run.dir={tmp_path / 'run'}", "progress=false",
            "robot=t3r3", "task=plate", "transient.dt=2e-5"]
    # SIGINT at its default (a test run in a script's background job inherits it ignored)
    return subprocess.Popen(args, cwd=tmp_path, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def _wait_for_checkpoint(path: Path, stage: str, proc: subprocess.Popen,
                         timeout: float = HANG_GUARD_S):
    """Wait until the run's checkpoint lists ``stage`` (``timeout``: a hang guard only)."""
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        if proc.poll() is not None:
            pytest.fail(f"run ended early: {proc.communicate()}")
        if path.exists():
            try:
                if stage in json.loads(_attrs(path)["stages_done"]):
                    return
            except (OSError, KeyError):
                pass
        time.sleep(0.2)
    pytest.fail("no checkpoint")


@pytest.mark.slow
@pytest.mark.parametrize("sig, status", [(signal.SIGINT, "interrupted"),
                                         (signal.SIGTERM, "interrupted"),
                                         (signal.SIGKILL, "running")])
def test_interruption_keeps_the_finished_stages(tmp_path, sig, status):
    result = tmp_path / "run" / "result.h5"
    proc = _start_slow_transient(tmp_path)
    _wait_for_checkpoint(result, "modal", proc)
    time.sleep(0.5)
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=HANG_GUARD_S)  # the verdict is the exit, not its time
    attrs = _attrs(result)
    assert attrs["status"] == status  # never complete-looking
    assert {"task", "kinematics", "modal"} <= set(json.loads(attrs["stages_done"]))
    with h5py.File(result) as f:
        assert "/modal/frequencies_hz" in f and "/transient" not in f
    assert "Traceback" not in err and len(err.strip().splitlines()) <= 2, err
    if sig != signal.SIGKILL:
        assert proc.returncode == 130
        assert not list((tmp_path / "run").glob(".result.h5.*.tmp"))


def test_sweep_with_bad_jobs_completes_the_others_and_summarises(tmp_path):
    sweep = tmp_path / "sweep"
    good = [f"[{x},0.25,0.5]" for x in (1.2, 1.4, 1.6, 1.8, 2.0, 2.1, 2.2, 2.3)]
    positions = good[:3] + ["[5,0,0]"] + good[3:6] + ["[0,0,9]"] + good[6:]
    res = FORKED.run(["-m", f"hydra.sweep.dir={sweep}", "progress=false", "robot=t3r3",
                      "task=pose", "stages=[task,kinematics]",
                      "task.position=" + ",".join(positions)], tmp_path)
    assert res.returncode == 1, res.stderr  # some jobs did not complete
    records = {p.parent.name: json.loads(p.read_text()) for p in sweep.glob("*/job_status.json")}
    assert len(records) == 10
    assert sorted(k for k, r in records.items() if r["status"] == "refused") == ["3", "7"]
    complete = [p for p in sweep.glob("*/result.h5") if _attrs(p)["status"] == "complete"]
    assert len(complete) == 8
    assert "10 jobs: 8 complete, 2 refused" in res.stderr


def test_a_second_run_into_the_same_directory_keeps_the_first_result(tmp_path):
    for _ in range(2):
        res = flexarm(tmp_path, "robot=puma560", "task=stepped_shaft", "stages=[task]")
        assert res.returncode == 0, res.stderr
    run = tmp_path / "run"
    assert (run / "result.h5").is_file() and (run / "result.1.h5").is_file()
    assert (run / "result.1.mcap").is_file()


def test_a_concurrent_run_into_a_locked_directory_is_refused(tmp_path):
    """The lock names a live process and its start time (as a flexarm run writes it; a bare
    pid of some other process is stale: tests/test_run_folders.py)."""
    from flexarm.pipeline.store.lock import process_start

    run = tmp_path / "run"
    run.mkdir()
    holder = subprocess.Popen(["sleep", "30"])
    try:
        (run / ".flexarm.lock").write_text(json.dumps({"pid": holder.pid,
                                                       "start": process_start(holder.pid)}))
        res = flexarm(tmp_path, "robot=puma560", "task=stepped_shaft", "stages=[task]")
        assert res.returncode == 2 and "in use by another flexarm run" in res.stderr
        assert not (run / "result.h5").exists()
    finally:
        holder.kill()
    # the lock of a dead process is stale and taken over
    holder.wait()
    res = flexarm(tmp_path, "robot=puma560", "task=stepped_shaft", "stages=[task]")
    assert res.returncode == 0, res.stderr
    assert not (run / ".flexarm.lock").exists()


def test_a_run_dir_that_is_a_file_is_a_one_line_error(tmp_path):
    (tmp_path / "run").write_text("not a directory")
    res = flexarm(tmp_path, "robot=puma560", "task=stepped_shaft", "stages=[task]")
    assert res.returncode != 0 and "Traceback" not in res.stderr, res.stderr


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write anywhere")
def test_an_unwritable_run_dir_is_a_one_line_error(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir(mode=0o500)
    res = FORKED.run([f"hydra.run.dir={ro / 'run'}", "progress=false", "robot=puma560",
                      "task=stepped_shaft", "stages=[task]"], tmp_path)
    assert res.returncode != 0 and "Traceback" not in res.stderr, res.stderr


def test_an_interrupt_during_numba_compilation_waits_for_its_end(capfd):
    """SIGINT / SIGTERM while numba compiles (an exception inside its code generator leaves
    half-built libraries: the next call fails or hangs) is held back to the end of the outermost
    compilation, then raised; a second signal raises at once; a signal that some code swallowed
    is raised by check_interrupt() (long loops, and the runner after every stage)."""
    inherited = signal.signal(signal.SIGINT, signal.default_int_handler)   # maybe ignored
    try:
        _interrupts_during_compilation(capfd)
    finally:
        signal.signal(signal.SIGINT, inherited)


def _interrupts_during_compilation(capfd):
    from numba.core import event

    from flexarm.pipeline.interrupts import Interrupted, check_interrupt, interruptible

    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    with interruptible():
        with pytest.raises(KeyboardInterrupt):
            with event.trigger_event("numba:compile", data={}):
                with event.trigger_event("numba:compile", data={}):   # a nested compilation
                    signal.raise_signal(signal.SIGINT)
                    held = True                    # still running: the signal is held back
                assert held
        assert "stopping once numba has finished compiling" in capfd.readouterr().err
    with interruptible():
        with pytest.raises(Interrupted):
            with event.trigger_event("numba:compile", data={}):
                signal.raise_signal(signal.SIGTERM)
                signal.raise_signal(signal.SIGTERM)   # again: stop now
                pytest.fail("the second signal did not raise")
    with interruptible():
        try:
            signal.raise_signal(signal.SIGTERM)
        except Interrupted:
            pass                                       # swallowed, as a finalizer would
        with pytest.raises(Interrupted):
            check_interrupt()                          # what long loops and the runner call
    check_interrupt()                                  # outside a run: nothing
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before


def test_a_second_signal_while_the_result_is_written_is_held(capfd):
    """After the first interrupt was raised, and inside deferred() (the runner's final writes),
    SIGINT/SIGTERM print one line each and raise nothing: the files are written whole."""
    from flexarm.pipeline.interrupts import (Interrupted, check_interrupt, deferred,
                                             interruptible, requested)

    inherited = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        with interruptible():
            with pytest.raises(KeyboardInterrupt):
                signal.raise_signal(signal.SIGINT)
            signal.raise_signal(signal.SIGINT)        # again, while the runner finishes
            signal.raise_signal(signal.SIGTERM)
            assert requested() == "SIGINT"
        with interruptible():
            with deferred():
                signal.raise_signal(signal.SIGTERM)   # the first one, during the final writes
                check_interrupt()                     # held there too
            with pytest.raises(Interrupted):
                check_interrupt()                     # and raised once they are done
    finally:
        signal.signal(signal.SIGINT, inherited)
    err = capfd.readouterr().err
    assert err.count("again — writing the result") == 2, err
    assert err.count("SIGTERM received — stopping once the result files are written") == 1, err
