"""The runner: plan a run, execute its stages in order, write ``result.h5`` and ``result.mcap``.

This is the only module (with :mod:`pipeline.store`) that touches files.
"""

from __future__ import annotations

import importlib.metadata
import json
import logging
import subprocess
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from . import __version__
from .context import RunContext
from .errors import FlexarmError, StageError
from .plan import make_plan
from .stages import STAGES, store_robot
from .store.hdf5 import ResultData, write_result
from .store.mcap_writer import write_mcap

log = logging.getLogger("flexarm")

KEY_PACKAGES = ("numpy", "scipy", "numba", "pin", "hydra-core", "h5py", "mcap", "qpsolvers",
                "piqp", "proxsuite", "osqp", "daqp", "quadprog", "highspy")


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
    """The commit of the flexarm checkout, or ``""`` when unknown."""
    try:
        res = subprocess.run(["git", "rev-parse", "HEAD"], cwd=Path(__file__).parent,
                             capture_output=True, text=True, timeout=5)
        return res.stdout.strip() if res.returncode == 0 else ""
    except (OSError, subprocess.SubprocessError):
        return ""


def _root_attrs(cfg: Mapping[str, Any]) -> dict[str, Any]:
    clean = {k: v for k, v in cfg.items() if not k.startswith("_")}
    return {"flexarm_version": __version__, "git_commit": git_commit(),
            "config_yaml": yaml.safe_dump(clean, sort_keys=False),
            "versions": json.dumps(package_versions()),
            "choices": json.dumps(cfg.get("_choices", {}))}


def _timing_attrs(ctx: RunContext) -> dict[str, float]:
    attrs: dict[str, float] = {f"{k}_s": v for k, v in ctx.timing.items()}
    for name, arr in (("ik_solve", getattr(ctx.ik, "solve_time_s", None)),
                      ("rates_solve", getattr(ctx.rates, "solve_time_s", None))):
        if arr is not None and len(arr):
            attrs[f"{name}_median_s"] = float(np.median(arr))
            attrs[f"{name}_max_s"] = float(np.max(arr))
    return attrs


def _write_mcap(run_dir: Path, ctx: RunContext) -> None:
    s = ctx.samples
    q = getattr(ctx.ik, "q", None)
    t = s.t if (s is not None and s.timed) else np.arange(len(q) if q is not None else 0, dtype=float)
    transient = ctx.outputs.get("transient")
    poses = ctx.outputs.get("tool_pose")
    if poses is None and s is not None:  # no kinematics stage: publish the task's target poses
        poses = np.tile(np.eye(4), (len(s), 1, 1))
        poses[:, :3, 3] = s.position
        if s.rotation is not None:
            poses[:, :3, :3] = s.rotation
        t = s.t if s.timed else np.arange(len(s), dtype=float)
    write_mcap(run_dir, t, list(ctx.robot.joint_names), q=q,
               qd=getattr(ctx.rates, "qd", None), qdd=getattr(ctx.rates, "qdd", None),
               poses=poses,
               t_tip=getattr(transient, "t", None), tip=getattr(transient, "tip_displacement", None))


def run(cfg: Mapping[str, Any], run_dir: Path) -> Path:
    """Execute one run described by the resolved config ``cfg`` into ``run_dir``.

    Returns the path of ``result.h5``.

    Raises:
        ConfigError: bad input, detected before any stage runs (no result file is written).
        StageError / FlexarmError: a stage failed (``result.h5`` has ``status=failed``).
    """
    run_dir = Path(run_dir)
    run_dir.mkdir(parents=True, exist_ok=True)
    plan = make_plan(cfg)  # raises ConfigError before anything is written
    log.info("robot %s (%d joints), task %s (%d samples), stages %s", plan.robot.name,
             plan.robot.n, plan.samples.name, len(plan.samples), list(plan.stages))
    ctx = RunContext(cfg=dict(cfg), robot=plan.robot, progress=bool(cfg.get("progress", True)))
    data = ResultData()
    store_robot(ctx, data)
    root = _root_attrs(cfg)
    root["stages"] = json.dumps(list(plan.stages))
    current = ""
    try:
        for name in plan.stages:
            current = name
            t0 = time.perf_counter()
            STAGES[name].run(ctx, plan, data)
            ctx.timing[name] = time.perf_counter() - t0
            log.info("stage %s done in %.3f s", name, ctx.timing[name])
    except Exception as exc:
        message = str(exc) if isinstance(exc, FlexarmError) else f"{type(exc).__name__}: {exc}"
        error = f"stage {current!r} failed: {message}"
        log.error(error)
        data.set_attrs("/timing", **_timing_attrs(ctx))
        write_result(run_dir, data, "failed", error=error, root_attrs=root)
        _write_mcap(run_dir, ctx)
        if isinstance(exc, FlexarmError):
            raise StageError(error) from None
        raise StageError(error) from exc
    data.set_attrs("/timing", **_timing_attrs(ctx))
    path = write_result(run_dir, data, "complete", root_attrs=root)
    _write_mcap(run_dir, ctx)
    log.info("wrote %s and result.mcap", path)
    return path
