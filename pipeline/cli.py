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


@hydra.main(version_base="1.3", config_path=str(CONFIG_DIR), config_name="config")
def _app(cfg: DictConfig) -> None:
    from .runner import run

    hc = HydraConfig.get()
    run_dir = Path(hc.runtime.output_dir)
    try:
        plain = OmegaConf.to_container(cfg, resolve=True)
    except OmegaConfBaseException as exc:
        _fail(f"config: {exc}".replace("\n", " "), EXIT_BAD_INPUT)
    plain["_choices"] = {k: v for k, v in hc.runtime.choices.items() if not k.startswith("hydra")}
    try:
        path = run(plain, run_dir)
    except ConfigError as exc:
        _fail(str(exc), EXIT_BAD_INPUT)
    except FlexarmError as exc:
        _fail(f"{exc} (run dir: {run_dir})", EXIT_STAGE_FAILED)
    except Exception:  # a bug, not a user mistake: keep the traceback in the log
        log.error("internal error:\n%s", traceback.format_exc())
        raise
    print(f"flexarm: wrote {path}")


def main() -> None:
    """Console-script entry point."""
    try:
        register_entry_point_plugins()
    except ConfigError as exc:
        print(f"flexarm: error: {exc}", file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)
    _app()


if __name__ == "__main__":
    main()
