"""The public Python API of flexarm: thin functions over the library (docs/configs.md).

Every function takes the same names the command line does (config groups and overrides), so a
script and a ``flexarm …`` command describe the same run::

    import flexarm
    robot = flexarm.build_robot("puma560")
    track = flexarm.solve_ik("puma560", "stepped_shaft")          # IKTrack: q (N, 6) rad, …
    path = flexarm.run(["robot=puma560", "task=stepped_shaft"], "out/puma")   # result.h5
    with flexarm.open_result(path) as res:
        q = res[RESULTS.KIN_Q]                      # or its path string, docs/results.md

Datasets are named by their declarations in :data:`RESULTS`
(:mod:`flexarm.pipeline.store.result_schema`: path, dims, units, description of each).

Errors are the CLI's: :class:`ConfigError` for a bad name, key or value (nothing is written),
:class:`StageError` when a stage fails (``result.h5`` then has ``status=failed``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import numpy as np

from flexarm.pipeline.store import result_schema as RESULTS  # noqa: N812 (a namespace of constants)
from flexarm.pipeline.store.result_schema import Dataset


def compose(overrides: Sequence[str] = ()) -> dict[str, Any]:
    """The resolved plain config of a run, exactly as ``flexarm OVERRIDES…`` builds it.

    Args:
        overrides: Hydra overrides, e.g. ``["robot=puma560", "task.duration=2.0"]``.

    Raises:
        ConfigError: unknown option/key/group or unparsable override (with "did you mean").
    """
    from flexarm.pipeline.compose import compose_config

    return compose_config(list(overrides))


def build_robot(robot: str | Mapping[str, Any], overrides: Sequence[str] = ()):
    """A :class:`~flexarm.pipeline.robot.model.RobotModel` (SI units, limits in rad / m).

    Args:
        robot: a config name of ``configs/robot/`` (``"t3r3"``, ``"puma560"``, ``"urdf"``…) or a
            robot config mapping (the keys of those files, angles in degrees).
        overrides: further overrides when ``robot`` is a name (``["robot.source=…"]``).
    """
    from flexarm.pipeline.robot.build import robot_from_config

    if isinstance(robot, Mapping):
        return robot_from_config(dict(robot))
    return robot_from_config(compose([f"robot={robot}", *overrides])["robot"])


def plan(overrides: Sequence[str] = ()):
    """The checked plan of a run (robot, task samples, plugins, stages) without running it.

    Raises:
        ConfigError: any mistake the CLI would refuse with exit 2 (targets out of reach too).
    """
    from flexarm.pipeline.plan import make_plan

    return make_plan(compose(overrides))


def solve_ik(robot: str, task: str, ik: str = "sla", overrides: Sequence[str] = ()):
    """Position IK along a task, each sample starting from the previous solution.

    Args:
        robot, task, ik: config names (``robot=…``, ``task=…``, ``ik=…``).
        overrides: further overrides (``["task.duration=1.0", "ik.seed=[0,-30,…]"]``).

    Returns:
        :class:`~flexarm.pipeline.ik.tracking.IKTrack`: ``q`` (N, n) rad / m, ``residual`` (N,),
        ``success`` (N,), ``iterations``, ``solve_time_s``, ``messages``.
    """
    from flexarm.pipeline.ik.tracking import track
    from flexarm.pipeline.progress import compile_notice

    p = plan([f"robot={robot}", f"task={task}", f"ik={ik}", "stages=[task,kinematics]",
              *overrides])
    o = p.tracking
    with compile_notice():  # the first call compiles numba's kernels: say so on stderr
        return track(p.robot, p.ik, p.samples, seed=o.seed, previous=o.previous,
                     stop_on_failure=o.stop_on_failure, multistart=o.multistart)


def run(config: Sequence[str] | Mapping[str, Any], run_dir: str | Path) -> Path:
    """Run one job into ``run_dir`` (created; relative paths are relative to the working
    directory) and return the path of its ``result.h5``.

    Args:
        config: overrides (as on the command line) or a plain config from :func:`compose`.
        run_dir: where ``result.h5``, ``result.mcap`` and the log ``flexarm.log`` go; with
            overrides also Hydra's ``.hydra/`` record (the same folder as the CLI's).

    Raises:
        ConfigError: bad input (nothing is written). StageError: the run did not complete
            (``result.h5`` says failed, partial or interrupted).
    """
    from flexarm.pipeline.compose import compose_job
    from flexarm.pipeline.progress import compile_notice
    from flexarm.pipeline.runner import run as run_job

    if isinstance(config, Mapping):
        cfg, record = dict(config), None
    else:
        job = compose_job([*config, "progress=false"])
        cfg, record = job.config, job.record
    run_dir = Path(run_dir).resolve()
    with compile_notice(), _log_into(run_dir / "flexarm.log"):
        return run_job(cfg, run_dir, record)   # plans first: a mistake writes nothing


@contextmanager
def _log_into(path: Path):
    """flexarm's log records into ``path`` (as the CLI's Hydra job log) while the block runs;
    the file is opened at the first record, so a refused run leaves none."""
    import logging

    handler = logging.FileHandler(path, delay=True)
    handler.setFormatter(logging.Formatter("[%(asctime)s][%(name)s][%(levelname)s] - %(message)s"))
    logger = logging.getLogger("flexarm")
    level = logger.level
    logger.addHandler(handler)
    if logger.getEffectiveLevel() > logging.INFO:
        logger.setLevel(logging.INFO)
    try:
        yield
    finally:
        logger.removeHandler(handler)
        logger.setLevel(level)
        handler.close()


class Result:
    """A ``result.h5`` opened read-only: ``res[RESULTS.KIN_Q]`` (a declaration of
    :data:`RESULTS`, or its path) is a numpy array (SI units; ``res.units(key)`` says which,
    ``res.declaration(key)`` gives dims and description), ``res.status``, ``res.error``,
    ``res.config`` (the run's config as a dict), ``res.paths()`` every dataset. Use as a context
    manager or ``close()``."""

    def __init__(self, path: str | Path) -> None:
        import h5py

        path = Path(path)
        self.path = path / "result.h5" if path.is_dir() else path
        if not self.path.is_file():
            from flexarm.pipeline.errors import ConfigError

            raise ConfigError(f"open_result: {self.path} does not exist (give a run directory "
                              "or its result.h5).")
        self._file = h5py.File(self.path, "r")

    def __getitem__(self, key: str | Dataset) -> np.ndarray:
        return self._file[_path(key)][()]

    def __contains__(self, key: str | Dataset) -> bool:
        return _path(key) in self._file

    def units(self, key: str | Dataset) -> str:
        """The ``units`` attribute of a dataset (a list's text when it is per column)."""
        return str(self._file[_path(key)].attrs.get("units", ""))

    def declaration(self, key: str | Dataset) -> Dataset:
        """The schema's declaration of a dataset (dims, units, description).

        Raises:
            KeyError: the path is not a declared result dataset.
        """
        return RESULTS.lookup(_path(key))

    def paths(self) -> list[str]:
        import h5py

        found: list[str] = []
        self._file.visititems(lambda name, obj: found.append("/" + name)
                              if isinstance(obj, h5py.Dataset) else None)
        return found

    @property
    def attrs(self) -> dict[str, Any]:
        return dict(self._file.attrs)

    @property
    def status(self) -> str:
        return str(self._file.attrs.get("status", ""))

    @property
    def error(self) -> str:
        return str(self._file.attrs.get("error", ""))

    @property
    def config(self) -> dict[str, Any]:
        import yaml

        return yaml.safe_load(str(self._file.attrs.get("config_yaml", "{}"))) or {}

    def close(self) -> None:
        self._file.close()

    def __enter__(self) -> Result:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _path(key: str | Dataset) -> str:
    return key.path if isinstance(key, Dataset) else key


def open_result(path: str | Path) -> Result:
    """Open a run's ``result.h5`` (a run directory or the file) read-only."""
    return Result(path)
