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
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from . import __version__
from .context import RunContext
from .errors import ConfigError, FlexarmError, StageError
from .interrupts import Interrupted, check_interrupt, deferred, interruptible, requested
from .plan import Plan, make_plan
from .progress import COMPILE_CLOCK
from .robot import kinematics
from .stages import STAGES, store_robot
from .store.hdf5 import RESULT_NAME, ResultData, mark_status, write_result
from .store.lock import LOCK_NAME, run_lock
from .store.mcap_writer import MCAP_NAME, write_mcap
from .store.provenance import JobRecord, source_state, write_record
from .store.result_schema import TIMING
from .store.space import check_free_space

log = logging.getLogger("flexarm")

KEY_PACKAGES = ("numpy", "scipy", "numba", "pin", "hydra-core", "h5py", "mcap", "qpsolvers",
                "piqp", "proxsuite", "osqp", "daqp", "quadprog", "highspy")
__all__ = ["EXIT_CODES", "LOCK_NAME", "RunOutcome", "prepare_run_dir", "run", "run_lock",
           "run_plan"]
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


def _root_attrs(cfg: Mapping[str, Any], plan: Plan, record: JobRecord) -> dict[str, Any]:
    clean = {k: v for k, v in cfg.items() if not k.startswith("_")}
    return {"flexarm_version": __version__, "git_commit": git_commit(),
            "overrides": list(record.overrides),
            "config_yaml": yaml.safe_dump(clean, sort_keys=False),
            "versions": json.dumps(package_versions()),
            "choices": json.dumps(plan.choices), "stages": json.dumps(list(plan.stages))}


def _timing_attrs(ctx: RunContext) -> dict[str, float]:
    attrs: dict[str, float] = {f"{k}_s": v for k, v in ctx.timing.items()}
    attrs["compile_s"] = COMPILE_CLOCK.seconds()  # numba compiling/loading: not in stage times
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


def stored_size(plan: Plan) -> int:
    """A lower bound of the bytes a run's result files need (checked against the free space
    before the first stage): per sample the joint histories (q, q', q'', torques, flags: ~8
    values per joint) and the tool pose, in result.h5 (8 bytes a value) and result.mcap (~24),
    plus 1 MB of metadata. Mode shapes and FE matrices come on top."""
    per_sample = 8 * plan.robot.n + 16
    return len(plan.samples) * per_sample * (8 + 24) + 1_000_000


def _numbered(name: str, k: int) -> str:
    """``result.h5`` → ``result.<k>.h5``; ``.hydra`` → ``.hydra.<k>``."""
    p = Path(name)
    return f"{p.stem}.{k}{p.suffix}" if p.suffix else f"{name}.{k}"


def prepare_run_dir(run_dir: Path, record_dir: str | None = ".hydra") -> None:
    """In a locked ``run_dir``: remove temporary files of dead runs and move the previous run's
    files (``result.h5``, ``result.mcap``, its ``record_dir``) aside under one free number
    ``k`` — ``result.<k>.h5``, ``result.<k>.mcap``, ``.hydra.<k>`` — none of which exists, so
    no file is ever replaced."""
    for pattern in (f".{RESULT_NAME}.*.tmp", f".{MCAP_NAME}.*.tmp"):
        for tmp in run_dir.glob(pattern):
            tmp.unlink(missing_ok=True)
    names = [RESULT_NAME, MCAP_NAME, *([record_dir] if record_dir else [])]
    present = [n for n in names if (run_dir / n).exists()]
    if not present:
        return
    k = 1
    while any((run_dir / _numbered(n, k)).exists() for n in names):
        k += 1
    for name in present:
        os.rename(run_dir / name, run_dir / _numbered(name, k))
    log.warning("kept the earlier run of %s as %s", run_dir,
                ", ".join(_numbered(n, k) for n in present))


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
        numba_s = COMPILE_CLOCK.seconds()
        t0 = time.perf_counter()
        try:
            stage.run(plan, ctx, data)
        except Exception as exc:
            raise StageError(f"stage {name!r} failed: "
                             f"{exc if isinstance(exc, FlexarmError) else repr(exc)}") from exc
        ctx.timing[name] = max(0.0, time.perf_counter() - t0 - (COMPILE_CLOCK.seconds() - numba_s))
        stage.check_writes((set(data.datasets) | set(data.sparse)) - before)
        log.info("stage %s done in %.3f s%s", name, ctx.timing[name],
                 f" ({ctx.notes[name]})" if name in ctx.notes else "")
        checkpoint(data, "running")
    return skipped


def run_plan(plan: Plan, cfg: Mapping[str, Any], run_dir: Path,
             record: JobRecord | None = None) -> RunOutcome:
    """Execute a checked ``plan`` into ``run_dir`` (see the module docstring for statuses),
    holding the folder's lock from before anything in it is touched; ``record`` is the job's
    Hydra provenance (written beside the result, its overrides stored in ``result.h5``).

    Raises:
        ConfigError: the run directory cannot be used (nothing written).
        StageError: the result could not be written (disk full, permissions); whatever was
            written says ``failed`` or ``interrupted``.
    """
    run_dir = Path(run_dir)
    record = record or JobRecord(subdir=None)
    with run_lock(run_dir):
        try:
            prepare_run_dir(run_dir, record.subdir)
            check_free_space(run_dir, stored_size(plan), "this run's result files")
            write_record(run_dir, record)
        except OSError as exc:
            raise ConfigError(f"run directory {run_dir}: cannot write there "
                              f"({exc.strerror or exc}); choose another hydra.run.dir.") from None
        return _run_locked(plan, cfg, run_dir, record)


def _run_locked(plan: Plan, cfg: Mapping[str, Any], run_dir: Path,
                record: JobRecord) -> RunOutcome:
    ctx = RunContext(progress=plan.options.progress)
    COMPILE_CLOCK.reset()  # /timing compile_s: this run's numba seconds
    data = ResultData()
    store_robot(plan, data)
    root = _root_attrs(cfg, plan, record)

    def checkpoint(data: ResultData, status: str, error: str = "") -> Path:
        data.set_attrs(TIMING, **_timing_attrs(ctx))
        attrs = {**root, "failed_samples": json.dumps(ctx.failures),
                 "notes": json.dumps(ctx.notes), "stages_done": json.dumps(list(ctx.timing))}
        return write_result(run_dir, data, status, error=error, root_attrs=attrs)

    log.info("robot %s (%d joints), task %s (%d samples), stages %s", plan.robot.name,
             plan.robot.n, plan.samples.name, len(plan.samples), list(plan.stages))

    def stage_checkpoint(data: ResultData, status: str, error: str = "") -> Path:
        path = checkpoint(data, status, error)
        check_interrupt()
        return path

    with interruptible():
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
        with deferred():   # a further signal cannot cut the result files short
            path = _finish(run_dir, plan, ctx, data, checkpoint, status, error)
    return RunOutcome(path, status, _summary(status, error, ctx))


def _finish(run_dir: Path, plan: Plan, ctx: RunContext, data: ResultData, checkpoint,
            status: str, error: str) -> Path:
    """Write the final ``result.h5`` and ``result.mcap``; when that fails, mark what is on disk
    ``failed`` (``interrupted`` stays) and raise one StageError."""
    try:
        path = checkpoint(data, status, error)
        _write_mcap(run_dir, plan, ctx)
        return path
    except OSError as exc:
        why = (f"cannot write the result into {run_dir}: "
               f"{exc.strerror or (os.strerror(exc.errno) if exc.errno else exc)}"
               f"{' (disk full)' if exc.errno == errno.ENOSPC and 'space' not in str(exc) else ''}")
        log.error(why)
        final = "interrupted" if status == "interrupted" else "failed"
        kept = mark_status(run_dir, final, f"{error}; {why}" if error else why)
        raise StageError(why + (f"; {RESULT_NAME} (last checkpoint) marked {final}" if kept
                                else "")) from None


def _summary(status: str, error: str, ctx: RunContext) -> str:
    if status == "complete":
        return "complete"
    if status in ("failed", "interrupted"):
        return f"{status}: {error}"
    return "partial: " + "; ".join(f"{k}: {v}" for k, v in ctx.notes.items())


def run(cfg: Mapping[str, Any], run_dir: Path, record: JobRecord | None = None) -> Path:
    """Plan and execute one run described by the resolved config ``cfg`` into ``run_dir``;
    returns the path of ``result.h5`` (kept for library callers; see :func:`run_plan`, also for
    ``record``).

    Raises:
        ConfigError: bad input, detected before any stage runs (no result file is written).
        StageError: the run did not complete (``result.h5`` says failed/partial/interrupted).
    """
    outcome = run_plan(make_plan(cfg), cfg, Path(run_dir), record)
    if outcome.status != "complete":
        raise StageError(f"{outcome.summary} (result: {outcome.path})")
    return outcome.path
