"""The ``flexarm`` command: a Hydra app over ``configs/`` that runs one job (or a sweep with -m).

Outputs go to Hydra's run directory (``runs/<date>/<time>/``, or ``hydra.run.dir=DIR``), never
to the current directory. One contract for every outcome (docs/configs.md, "Mistakes"):

- a user mistake (unknown option, key or group, wrong type, impossible value, unreachable
  target) prints ONE line naming the key, the bad value and the accepted ones and exits 2
  before any stage runs and before Hydra creates a run directory: the overrides are composed
  and the run planned with Hydra's compose API first (every value of a sweep, too);
- a run that does not complete exits 1 (failed: ``result.h5`` holds the error, the run's log
  the traceback of a bug) or 3 (partial, see docs/trust.md); each message is printed once.
"""

from __future__ import annotations

import os

# The models of a run are small: multi-threaded BLAS on a shared machine makes a 66×66
# eigensolve ~5× slower. Set these variables yourself to override (before numpy loads).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import logging  # noqa: E402
import re  # noqa: E402
import shutil  # noqa: E402
import sys  # noqa: E402
import traceback  # noqa: E402
from collections.abc import Sequence  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any, NoReturn  # noqa: E402

import hydra  # noqa: E402
from hydra.core.hydra_config import HydraConfig  # noqa: E402
from omegaconf import DictConfig, OmegaConf  # noqa: E402
from omegaconf.errors import OmegaConfBaseException  # noqa: E402

from .errors import ConfigError, FlexarmError  # noqa: E402
from .registry import CONFIG_DIR, register_entry_point_plugins  # noqa: E402

log = logging.getLogger("flexarm")

EXIT_BAD_INPUT = 2
EXIT_STAGE_FAILED = 1


_MULTIRUN_FLAGS = ("-m", "--multirun")


def _say(message: str) -> None:
    """Print one error paragraph as one line on stderr (the only console copy of it)."""
    print(f"flexarm: error: {' '.join(message.split())}", file=sys.stderr, flush=True)


def _fail(message: str, code: int) -> NoReturn:
    log.error(message)  # the log file only: _NoConsoleErrors keeps it off the console
    _say(message)
    sys.exit(code)


def check_run(overrides: Sequence[str], plan: bool = True) -> dict[str, Any]:
    """Compose (and with ``plan``, plan) the job of ``overrides`` without running it; returns
    its plain config.

    Raises:
        FlexarmError: every user mistake (ConfigError, ModelError, …) with its one message.
    """
    from .compose import check_output_dir, compose_job
    from .plan import make_plan

    cfg, output_dir = compose_job(overrides)
    check_output_dir(output_dir)
    if plan:
        make_plan(cfg)
    return cfg


def _overrides_of(argv: Sequence[str]) -> tuple[list[str], bool] | None:
    """(overrides, multirun) of a command line, or None when it uses other Hydra flags
    (``--cfg``, ``--help``, ``-cd``…: Hydra handles those itself)."""
    overrides, multirun = [], False
    for arg in argv:
        if arg in _MULTIRUN_FLAGS:
            multirun = True
        elif arg.startswith("-") and not arg.startswith("~"):
            return None
        else:
            overrides.append(arg)
    return overrides, multirun


def precheck(argv: Sequence[str]) -> None:
    """Refuse a bad command line before Hydra starts (exit 2, one message, no run folder).

    A single run is composed and planned. A sweep (``-m``) has every value of every sweep
    composed (Hydra would abort the whole sweep on a bad option or key), while what the plan
    refuses stays a per-job verdict (the job is recorded as refused and the others run)."""
    from .compose import job_overrides

    parsed = _overrides_of(argv)
    if parsed is None:
        return
    overrides, multirun = parsed
    jobs = job_overrides(overrides) if multirun else [overrides]
    for job in jobs or []:
        try:
            check_run(job, plan=not multirun)
        except FlexarmError as exc:
            _say(str(exc))
            sys.exit(EXIT_BAD_INPUT)


class _NoConsoleErrors(logging.Filter):
    """Keep flexarm's error records off the console: the CLI prints each error once itself."""

    def filter(self, record: logging.LogRecord) -> bool:
        return not (record.levelno >= logging.ERROR and record.name.startswith("flexarm"))


def _route_errors_to_file() -> None:
    for handler in logging.getLogger().handlers:
        if isinstance(handler, logging.StreamHandler) and not isinstance(handler,
                                                                         logging.FileHandler):
            handler.addFilter(_NoConsoleErrors())


def _log_file() -> str:
    files = [h.baseFilename for h in logging.getLogger().handlers
             if isinstance(h, logging.FileHandler)]
    return files[0] if files else "the run's log"


def _remove_empty_run_dir(run_dir: Path) -> None:
    """Remove a run dir that holds nothing but Hydra's ``.hydra`` and the log (a refused run)."""
    if not run_dir.is_dir():
        return
    expected = {".hydra", "flexarm.log", f"{run_dir.name}.log"}
    if {p.name for p in run_dir.iterdir()} - expected:
        return
    shutil.rmtree(run_dir, ignore_errors=True)
    parent = run_dir.parent  # Hydra's runs/<date>/ folder, when this was its only run
    if re.fullmatch(r"\d{4}-\d{2}-\d{2}", parent.name) and parent.is_dir() \
            and not any(parent.iterdir()):
        parent.rmdir()


def _job(plain: dict, run_dir: Path) -> tuple[str, int, str]:
    """Plan and run one job; returns (status, exit code, message). A user mistake is
    ``refused`` (exit 2, nothing run); a bug outside the stages is ``failed`` with its traceback
    in the log."""
    from .plan import make_plan
    from .runner import run_plan

    try:
        plan = make_plan(plain)
    except ConfigError as exc:
        return "refused", EXIT_BAD_INPUT, str(exc)
    from .progress import compile_notice

    try:
        with compile_notice():  # a cold numba cache: say so, count the kernels
            outcome = run_plan(plan, plain, run_dir)
    except ConfigError as exc:  # the run directory cannot be used
        return "refused", EXIT_BAD_INPUT, str(exc)
    except FlexarmError as exc:
        return "failed", EXIT_STAGE_FAILED, f"{exc} (run dir: {run_dir})"
    hint = f"; traceback in {_log_file()}" if outcome.status == "failed" else ""
    return outcome.status, outcome.exit_code, f"{outcome.summary}; wrote {outcome.path}{hint}"


@hydra.main(version_base="1.3", config_path=str(CONFIG_DIR), config_name="config")
def _app(cfg: DictConfig) -> None:
    from hydra.types import RunMode

    from .sweep import record_job

    _route_errors_to_file()
    hc = HydraConfig.get()
    run_dir = Path(hc.runtime.output_dir)
    sweeping = hc.mode == RunMode.MULTIRUN
    try:
        plain = OmegaConf.to_container(cfg, resolve=True)
        plain["_choices"] = {k: v for k, v in hc.runtime.choices.items()
                             if not k.startswith("hydra")}
        status, code, message = _job(plain, run_dir)
    except OmegaConfBaseException as exc:
        status, code, message = "refused", EXIT_BAD_INPUT, f"config: {exc}".replace("\n", " ")
    except Exception:  # a bug, not a user mistake: keep the traceback in the log
        log.error("internal error:\n%s", traceback.format_exc())
        status, code, message = "failed", EXIT_STAGE_FAILED, "internal error (see the log)"
        if not sweeping:
            raise
    if sweeping:  # record and go on: one bad job must not stop the sweep
        record_job(run_dir, status, code, message)
        (log.info if code == 0 else log.error)("job %s: %s", hc.job.num, message)
        return
    if status == "refused":
        _remove_empty_run_dir(run_dir)
    if code:
        _fail(message, code)
    print(f"flexarm: {message}")


def main() -> None:
    """Console-script entry point."""
    try:
        register_entry_point_plugins()
    except ConfigError as exc:
        _say(str(exc))
        sys.exit(EXIT_BAD_INPUT)
    precheck(sys.argv[1:])
    _app()
    from .sweep import SWEEP_HAD_FAILURES

    if SWEEP_HAD_FAILURES["value"]:
        sys.exit(EXIT_STAGE_FAILED)


if __name__ == "__main__":
    main()
