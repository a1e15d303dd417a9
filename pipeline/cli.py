"""The ``flexarm`` command: a Hydra app over ``configs/`` that runs one job (or a sweep with -m).

Outputs go to Hydra's run directory (``runs/<date>/<time>/``, or ``hydra.run.dir=DIR``), never
to the current directory. User mistakes print one paragraph and exit with code 2 (bad input,
nothing written) or 1 (a stage failed; ``result.h5`` has ``status=failed``).
"""

from __future__ import annotations

import os

# The models of a run are small: multi-threaded BLAS on a shared machine makes a 66×66
# eigensolve ~5× slower. Set these variables yourself to override (before numpy loads).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import logging  # noqa: E402
import sys  # noqa: E402
import traceback  # noqa: E402
from pathlib import Path  # noqa: E402

import hydra  # noqa: E402
from hydra.core.hydra_config import HydraConfig  # noqa: E402
from omegaconf import DictConfig, OmegaConf  # noqa: E402
from omegaconf.errors import OmegaConfBaseException  # noqa: E402

from .errors import ConfigError, FlexarmError  # noqa: E402
from .registry import CONFIG_DIR, register_entry_point_plugins  # noqa: E402

log = logging.getLogger("flexarm")

EXIT_BAD_INPUT = 2
EXIT_STAGE_FAILED = 1


def _fail(message: str, code: int) -> None:
    log.error(message)
    print(f"flexarm: error: {message}", file=sys.stderr)
    sys.exit(code)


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
    try:
        outcome = run_plan(plan, plain, run_dir)
    except ConfigError as exc:  # the run directory cannot be used
        return "refused", EXIT_BAD_INPUT, str(exc)
    except FlexarmError as exc:
        return "failed", EXIT_STAGE_FAILED, f"{exc} (run dir: {run_dir})"
    return outcome.status, outcome.exit_code, f"{outcome.summary}; wrote {outcome.path}"


@hydra.main(version_base="1.3", config_path=str(CONFIG_DIR), config_name="config")
def _app(cfg: DictConfig) -> None:
    from hydra.types import RunMode

    from .sweep import record_job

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
    if code:
        _fail(message, code)
    print(f"flexarm: {message}")


def main() -> None:
    """Console-script entry point."""
    try:
        register_entry_point_plugins()
    except ConfigError as exc:
        print(f"flexarm: error: {exc}", file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)
    _app()
    from .sweep import SWEEP_HAD_FAILURES

    if SWEEP_HAD_FAILURES["value"]:
        sys.exit(EXIT_STAGE_FAILED)


if __name__ == "__main__":
    main()
