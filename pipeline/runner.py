"""The runner: plan a run, execute its stages in order, write ``result.h5`` and ``result.mcap``.

This is the only module (with :mod:`pipeline.store`) that touches files.

A result's ``status`` says how far it can be trusted:

- ``complete``: every planned stage ran and met its contract (no failed sample);
- ``partial``: some samples failed (IK, rates, …) or a stage could not run on failed inputs;
  ``failed_samples`` and ``notes`` say what and where;
- ``failed``: a stage raised (``error`` has the message; the log has the traceback);
- ``interrupted``: SIGINT/SIGTERM; every stage finished before it is kept;
- ``running``: the checkpoint written after each finished stage (a ``result.h5`` left with this
  status was killed, e.g. by SIGKILL or the OOM killer).
"""

from __future__ import annotations

import errno
import importlib.metadata
import json
import logging
import os
import time
import traceback
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from . import __version__
from .context import RunContext
from .errors import ConfigError, FlexarmError, StageError
from .interrupts import Interrupted, check_interrupt, interruptible, requested
from .plan import Plan, make_plan
from .robot import kinematics
from .stages import STAGES, store_robot
from .store.hdf5 import RESULT_NAME, ResultData, write_result
from .store.mcap_writer import write_mcap
from .store.provenance import source_state

log = logging.getLogger("flexarm")

KEY_PACKAGES = ("numpy", "scipy", "numba", "pin", "hydra-core", "h5py", "mcap", "qpsolvers",
                "piqp", "proxsuite", "osqp", "daqp", "quadprog", "highspy")
LOCK_NAME = ".flexarm.lock"
#: exit codes of the ``flexarm`` command per status (2 = refused before anything ran)
EXIT_CODES = {"complete": 0, "failed": 1, "partial": 3, "interrupted": 130}


@dataclass(frozen=True)
class RunOutcome:
    """What a run produced: ``path`` of result.h5, its ``status`` and a one-line ``summary``."""

    path: Path
    status: str
    summary: str

    @property
    def exit_code(self) -> int:
        return EXIT_CODES[self.status]


def package_versions() -> dict[str, str]:
    """Versions of the key packages (``"missing"`` if not installed)."""
    out = {}
    for name in KEY_PACKAGES:
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            out[name] = "missing"
    return out


def git_commit() -> str:
    """The commit of the flexarm source checkout, or ``""`` (unknown, or an installed wheel)."""
    return source_state()["git_commit"]


def _root_attrs(cfg: Mapping[str, Any], plan: Plan) -> dict[str, Any]:
    clean = {k: v for k, v in cfg.items() if not k.startswith("_")}
    return {"flexarm_version": __version__, "git_commit": git_commit(),
            "config_yaml": yaml.safe_dump(clean, sort_keys=False),
            "versions": json.dumps(package_versions()),
            "choices": json.dumps(plan.choices), "stages": json.dumps(list(plan.stages))}


def _timing_attrs(ctx: RunContext) -> dict[str, float]:
    attrs: dict[str, float] = {f"{k}_s": v for k, v in ctx.timing.items()}
    for name, result in (("ik_solve", ctx.ik), ("rates_solve", ctx.rates)):
        if result is not None and len(result.solve_time_s):
            attrs[f"{name}_median_s"] = float(np.median(result.solve_time_s))
            attrs[f"{name}_max_s"] = float(np.max(result.solve_time_s))
    return attrs


def _write_mcap(run_dir: Path, plan: Plan, ctx: RunContext) -> None:
    s = plan.samples
    t = s.t if s.timed else np.arange(len(s), dtype=float)
    poses = ctx.tool_pose
    if poses is None:  # no kinematics stage: publish the task's target poses
        poses = np.tile(np.eye(4), (len(s), 1, 1))
        poses[:, :3, 3] = s.position
        if s.rotation is not None:
            poses[:, :3, :3] = s.rotation
    tr = ctx.transient
    q = None if ctx.ik is None else ctx.ik.q
    frames = None  # link frames for Foxglove's 3D panel (/tf, /arm)
    if q is not None and len(q) and np.all(np.isfinite(q)):
        d = kinematics.make_data(plan.robot)
        frames = np.array([kinematics.link_frames(plan.robot, d, qk) for qk in q])
    write_mcap(run_dir, t, list(plan.robot.joint_names), q=q,
               qd=None if ctx.rates is None else ctx.rates.qd,
               qdd=None if ctx.rates is None else ctx.rates.qdd, poses=poses, link_frames=frames,
               t_tip=None if tr is None else tr.t,
               tip=None if tr is None else tr.tip_displacement)


@contextmanager
def run_lock(run_dir: Path) -> Iterator[None]:
    """Hold ``run_dir/.flexarm.lock`` while a run writes there; a second run into the same
    directory is refused (a lock left by a dead process is taken over)."""
    lock = run_dir / LOCK_NAME
    for _ in range(2):
        try:
            fd = os.open(lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY)
            break
        except FileExistsError:
            try:
                pid = int(lock.read_text().strip() or 0)
                os.kill(pid, 0)
            except (ValueError, ProcessLookupError, FileNotFoundError):
                lock.unlink(missing_ok=True)  # stale: its process is gone
                continue
            except PermissionError:
                pass
            raise ConfigError(f"run directory {run_dir} is in use by another flexarm run "
                              f"(pid {pid}, {lock}); choose another hydra.run.dir.") from None
    else:
        raise ConfigError(f"cannot lock run directory {run_dir} ({lock}).")
    try:
        os.write(fd, str(os.getpid()).encode())
        os.close(fd)
        yield
    finally:
        lock.unlink(missing_ok=True)


def prepare_run_dir(run_dir: Path) -> None:
    """Create ``run_dir`` (one-line error when impossible), remove stale temporary result files
    of dead runs and keep an existing result beside as ``result.<k>.h5`` (never replaced
    silently)."""
    try:
        run_dir.mkdir(parents=True, exist_ok=True)
        probe = run_dir / f".write-test.{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise ConfigError(f"run directory {run_dir}: cannot write there ({exc.strerror or exc}); "
                          "choose another hydra.run.dir.") from None
    for tmp in run_dir.glob(f".{RESULT_NAME}.*.tmp"):
        tmp.unlink(missing_ok=True)
    final = run_dir / RESULT_NAME
    if final.exists():
        k = 1
        while (run_dir / f"result.{k}.h5").exists():
            k += 1
        final.rename(run_dir / f"result.{k}.h5")
        mcap = run_dir / "result.mcap"
        if mcap.exists():
            mcap.rename(run_dir / f"result.{k}.mcap")
        log.warning("kept the earlier result of %s as result.%d.h5", run_dir, k)


def _status(ctx: RunContext, skipped: dict[str, str]) -> str:
    return "partial" if ctx.failures or skipped else "complete"


def _execute(plan: Plan, ctx: RunContext, data: ResultData, checkpoint) -> dict[str, str]:
    """Run the planned stages in order; returns the stages skipped (name → why)."""
    skipped: dict[str, str] = {}
    for name in plan.stages:
        stage = STAGES[name]
        why = stage.blocked(plan, ctx)
        if why:
            skipped[name] = why
            log.warning("stage %s skipped: %s", name, why)
            continue
        before = set(data.datasets) | set(data.sparse)
        t0 = time.perf_counter()
        try:
            stage.run(plan, ctx, data)
        except Exception as exc:
            raise StageError(f"stage {name!r} failed: "
                             f"{exc if isinstance(exc, FlexarmError) else repr(exc)}") from exc
        ctx.timing[name] = time.perf_counter() - t0
        stage.check_writes((set(data.datasets) | set(data.sparse)) - before)
        log.info("stage %s done in %.3f s%s", name, ctx.timing[name],
                 f" ({ctx.notes[name]})" if name in ctx.notes else "")
        checkpoint(data, "running")
    return skipped


def run_plan(plan: Plan, cfg: Mapping[str, Any], run_dir: Path) -> RunOutcome:
    """Execute a checked ``plan`` into ``run_dir`` (see the module docstring for statuses).

    Raises:
        ConfigError: the run directory cannot be used (nothing written).
    """
    run_dir = Path(run_dir)
    prepare_run_dir(run_dir)
    ctx = RunContext(progress=plan.options.progress)
    data = ResultData()
    store_robot(plan, data)
    root = _root_attrs(cfg, plan)

    def checkpoint(data: ResultData, status: str, error: str = "") -> Path:
        data.set_attrs("/timing", **_timing_attrs(ctx))
        attrs = {**root, "failed_samples": json.dumps(ctx.failures),
                 "notes": json.dumps(ctx.notes), "stages_done": json.dumps(list(ctx.timing))}
        return write_result(run_dir, data, status, error=error, root_attrs=attrs)

    log.info("robot %s (%d joints), task %s (%d samples), stages %s", plan.robot.name,
             plan.robot.n, plan.samples.name, len(plan.samples), list(plan.stages))
    def stage_checkpoint(data: ResultData, status: str, error: str = "") -> Path:
        path = checkpoint(data, status, error)
        check_interrupt()
        return path

    with run_lock(run_dir), interruptible():
        try:
            skipped = _execute(plan, ctx, data, stage_checkpoint)
            ctx.notes.update({f"skipped {k}": v for k, v in skipped.items()})
            status, error = _status(ctx, skipped), ""
        except (KeyboardInterrupt, Interrupted) as exc:
            status = "interrupted"
            error = f"interrupted by {exc.args[0] if exc.args else 'SIGINT'}"
        except OSError as exc:  # a checkpoint could not be written (disk full, …)
            status, error = "failed", f"cannot write into {run_dir}: {exc.strerror or exc}"
            log.error(error)
        except StageError as exc:
            status, error = "failed", str(exc)
            if requested() is not None:   # broken by an interrupt it swallowed
                status, error = "interrupted", f"interrupted by {requested()} ({exc})"
            cause = exc.__cause__
            if cause is not None and not isinstance(cause, FlexarmError):
                log.error("%s\n%s", error, "".join(traceback.format_exception(cause)))
            else:
                log.error(error)
        try:
            path = checkpoint(data, status, error)
            _write_mcap(run_dir, plan, ctx)
        except OSError as exc:
            raise StageError(f"cannot write the result into {run_dir}: "
                             f"{os.strerror(exc.errno) if exc.errno else exc}"
                             f"{' (disk full)' if exc.errno == errno.ENOSPC else ''}") from None
    return RunOutcome(path, status, _summary(status, error, ctx))


def _summary(status: str, error: str, ctx: RunContext) -> str:
    if status == "complete":
        return "complete"
    if status in ("failed", "interrupted"):
        return f"{status}: {error}"
    return "partial: " + "; ".join(f"{k}: {v}" for k, v in ctx.notes.items())


def run(cfg: Mapping[str, Any], run_dir: Path) -> Path:
    """Plan and execute one run described by the resolved config ``cfg`` into ``run_dir``;
    returns the path of ``result.h5`` (kept for library callers; see :func:`run_plan`).

    Raises:
        ConfigError: bad input, detected before any stage runs (no result file is written).
        StageError: the run did not complete (``result.h5`` says failed/partial/interrupted).
    """
    outcome = run_plan(make_plan(cfg), cfg, Path(run_dir))
    if outcome.status != "complete":
        raise StageError(f"{outcome.summary} (result: {outcome.path})")
    return outcome.path
