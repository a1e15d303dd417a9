"""The runs behind the report: each is an ordinary run of ``flexarm`` into ``<out>/runs/<key>/``
(the CLI's folder: ``result.h5``, ``.hydra/``, ``flexarm.log``), re-used while fresh and re-run
when stale.

A run's ``key`` is the SHA-1 of its resolved config without the ``report`` node and without the
``experiment`` choice (:func:`run_key_body`): it holds only what changes the numbers, so
experiments that need the same computation (Figs. 2.10–2.12 and 2.22/2.24/2.26/2.28: the T3R3 on
the plate; Figs. 3.4–3.6) share one run, and a timing table's repeats are one run too — the same
computation executed ``repeats`` times in one process, each execution's ``/timing`` kept
(:mod:`pipeline.reporting.batch`). Every stale run of one report invocation runs in one child
process. Beside ``result.h5`` the report keeps ``report_run.json`` with the overrides, the
timings and the fingerprint of config + code (flexarm version, git commit, and the diff of a
dirty checkout; :mod:`pipeline.store.provenance`); a run whose fingerprint differs, whose result
is missing or failed, or that has fewer timed executions than asked, is stale and runs again.
"""

from __future__ import annotations

import copy
import functools
import hashlib
import json
import logging
import os
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import h5py

from .. import __version__
from ..errors import ConfigError, FlexarmError
from ..compose import compose_config
from ..store.hdf5 import RESULT_NAME
from ..store.provenance import source_state
from .batch import SIDE_CAR, USABLE, run_specs

log = logging.getLogger("flexarm.report")


def compose_checked(overrides: Sequence[str]) -> dict[str, Any]:
    """The resolved plain config (with ``_choices``) of ``overrides``, as the CLI builds it
    (:func:`pipeline.compose.compose_config`); each distinct ``overrides`` is composed once per
    process (a Hydra composition costs 1–2 s on a loaded 2-core machine, and a report asks for
    the same ones while planning and rendering).

    Raises:
        ConfigError: Hydra or the config guard refused the overrides.
    """
    return copy.deepcopy(_compose_once(tuple(overrides)))


@functools.lru_cache(maxsize=None)
def _compose_once(overrides: tuple[str, ...]) -> dict[str, Any]:
    return compose_config(overrides)


@dataclass(frozen=True)
class Job:
    """One run the report needs: its overrides, resolved config, key, fingerprint and how many
    timed executions (``repeats``, not part of the key: they are the same computation)."""

    overrides: tuple[str, ...]
    cfg: dict[str, Any]
    key: str
    fingerprint: str
    repeats: int = 1

    def run_dir(self, out: Path) -> Path:
        return Path(out) / "runs" / self.key

    def result(self, out: Path) -> Path:
        return self.run_dir(out) / RESULT_NAME


def run_key_body(cfg: dict[str, Any]) -> dict[str, Any]:
    """What a run's key and fingerprint hold: the resolved config without what cannot change
    its numbers — the ``report`` node (rendering only) and the ``experiment`` choice (which
    experiment asked for the run)."""
    body = {k: v for k, v in cfg.items() if k not in ("report", "_choices")}
    body["_choices"] = {k: v for k, v in (cfg.get("_choices") or {}).items() if k != "experiment"}
    return body


def make_job(overrides: Sequence[str], repeats: int = 1) -> Job:
    """The :class:`Job` of ``overrides`` executed ``repeats`` times (≥ 1; composed now, so a bad
    override fails early)."""
    if repeats < 1:
        raise ConfigError(f"report.repeats={repeats}: need at least 1 timed execution.")
    overrides = tuple(overrides) + ("progress=false",)
    cfg = compose_checked(overrides)
    body = run_key_body(cfg)
    text = json.dumps(body, sort_keys=True, default=str)
    key = hashlib.sha1(text.encode()).hexdigest()[:12]
    s = source_state()
    fp = hashlib.sha1("\n".join([text, __version__, s["git_commit"], s["source_diff_sha1"]]).encode())
    return Job(overrides, cfg, key, fp.hexdigest(), int(repeats))


def _side_car(job: Job, out: Path) -> dict[str, Any]:
    try:
        return json.loads((job.run_dir(out) / SIDE_CAR).read_text())
    except (OSError, ValueError):
        return {}


def is_fresh(job: Job, out: Path) -> bool:
    """True when ``job``'s stored result is usable, made by the same config and code, and has
    at least ``job.repeats`` timed executions."""
    meta = _side_car(job, out)
    try:
        with h5py.File(job.result(out), "r") as f:
            usable = f.attrs.get("status") in USABLE
    except OSError:
        return False
    return (usable and meta.get("fingerprint") == job.fingerprint
            and len(meta.get("timing") or []) >= job.repeats)


def timings(job: Job, out: Path) -> list[dict[str, float]]:
    """The ``/timing`` attributes of each of ``job``'s ``job.repeats`` timed executions (the
    first is the stored result's).

    Raises:
        FlexarmError: the run has not been executed that often (run the report first).
    """
    found = list(_side_car(job, out).get("timing") or [])
    if len(found) < job.repeats:
        raise FlexarmError(f"run {job.run_dir(out)}: {len(found)} timed executions stored, "
                           f"{job.repeats} needed (re-run the report).")
    return found[:job.repeats]


def run_status(job: Job, out: Path) -> tuple[str, str]:
    """(status, error text) of ``job``'s stored result."""
    with h5py.File(job.result(out), "r") as f:
        return str(f.attrs.get("status", "?")), str(f.attrs.get("error", ""))


def _child_env() -> dict[str, str]:
    """The environment of the child process: a source checkout puts itself first on PYTHONPATH
    so the child imports the same flexarm as this process."""
    env = dict(os.environ)
    root = Path(__file__).resolve().parents[2]
    if (root / "pyproject.toml").is_file():
        env["PYTHONPATH"] = os.pathsep.join([str(root)] + [p for p in env.get("PYTHONPATH", "").split(
            os.pathsep) if p])
    return env


def _run_child(command: list[str]) -> subprocess.CompletedProcess:
    """Run the child with both its streams on this process's stderr (report's stdout lists the
    outputs only); copied through when stderr is not a file (a captured test)."""
    try:
        sys.stderr.flush()
        fd = sys.stderr.fileno()
    except (AttributeError, ValueError, OSError):
        res = subprocess.run(command, env=_child_env(), capture_output=True, text=True)
        sys.stderr.write(res.stdout + res.stderr)
        return res
    return subprocess.run(command, env=_child_env(), stdout=fd, stderr=fd)


def stale_jobs(jobs: Sequence[Job], out: Path, force: bool = False) -> list[Job]:
    """The distinct jobs (by key; the most ``repeats`` asked) of ``jobs`` that must run."""
    unique: dict[str, Job] = {}
    for j in jobs:
        if j.key not in unique or j.repeats > unique[j.key].repeats:
            unique[j.key] = j
    stale = [j for j in unique.values() if force or not is_fresh(j, out)]
    for j in unique.values():
        if j not in stale:
            log.info("fresh: %s (%s)", j.key, " ".join(j.overrides))
    return stale


def run_jobs(jobs: Sequence[Job], out: Path, force: bool = False,
             in_process: bool = False) -> dict[str, str]:
    """Run every stale job of ``jobs`` once (by key) into ``out/runs/<key>/``, all in one child
    process (``in_process``: in this one); returns key → error of the runs that failed."""
    stale = stale_jobs(jobs, out, force)
    specs = [{"overrides": list(j.overrides), "config": j.cfg, "run_dir": str(j.run_dir(out)),
              "repeats": j.repeats, "fingerprint": j.fingerprint} for j in stale]
    by_dir = {s["run_dir"]: j.key for s, j in zip(specs, stale)}
    if not specs:
        return {}
    if in_process:
        return {by_dir[d]: e for d, e in run_specs(specs).items()}
    with tempfile.TemporaryDirectory(prefix="flexarm-report-") as tmp:
        spec_file, outcome_file = Path(tmp) / "spec.json", Path(tmp) / "outcomes.jsonl"
        spec_file.write_text(json.dumps(specs, default=str))
        res = _run_child([sys.executable, "-m", "flexarm.pipeline.reporting.batch",
                          str(spec_file), str(outcome_file)])
        outcomes = {}
        if outcome_file.is_file():
            for line in outcome_file.read_text().splitlines():
                o = json.loads(line)
                outcomes[o["run_dir"]] = o["error"]
    errors = {by_dir[d]: e for d, e in outcomes.items() if e}
    for d in set(by_dir) - set(outcomes):   # the child died before finishing these
        errors[by_dir[d]] = f"run {d} did not finish: the report's run process exited {res.returncode}"
    return errors


def execute(jobs: Sequence[Job], out: Path, force: bool = False, in_process: bool = False) -> None:
    """:func:`run_jobs`, raising on the first failure.

    Raises:
        FlexarmError: a run failed (its message and the run directory).
    """
    errors = run_jobs(jobs, out, force, in_process)
    if errors:
        raise FlexarmError(next(iter(errors.values())))
