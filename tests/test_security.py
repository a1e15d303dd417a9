"""A config cannot reach outside its node (docs/trust.md, "What a config can do"): every way a
config could run code, import a module, write a file or read the environment is refused with
exit 2 and one message, before anything runs — checked with canary files that must stay as they
were. The real entry point runs every case (one driver process forks a child per case:
tests/test_mistakes.py); the accepted controls run to the end."""

from __future__ import annotations

import pickle
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from .test_mistakes import ROOT, run_cases
from .conftest import HANG_GUARD_S

CANARY_TEXT = "canary: must stay as it is\n"
SECRET = "s3cr3t-value-of-the-environment"

# files on Hydra's search path ({conf}); {canary} is the canary file's path
CONF_FILES = {
    # a structure data file that acts on the machine through Hydra's callbacks
    "structure/evil_callback.yaml": """\
        # @package _global_
        hydra:
          callbacks:
            evil:
              _target_: builtins.open
              file: {canary}
              mode: w
        """,
    # a data file with a key outside its own node (harmless keys, still refused)
    "robot/global_keys.yaml": "# @package _global_\nmodal:\n  n_modes: 3\n",
    "task/other_node.yaml": "# @package robot\nname: pose\n",
    "structure/with_defaults.yaml": "defaults:\n  - /hydra/job_logging: evil_factory\n  - _self_\n"
                                    "name: t3r3\n",
    # Hydra's logging configs: a factory, a handler class, a log file outside the run folder
    "hydra/job_logging/evil_factory.yaml": """\
        version: 1
        handlers:
          evil:
            (): builtins.open
            file: {canary}
            mode: w
        root:
          handlers: [evil]
        """,
    "hydra/job_logging/evil_class.yaml": """\
        version: 1
        handlers:
          evil:
            class: shutil.copyfile
            src: {canary}
            dst: {canary}.copy
        root:
          handlers: [evil]
        """,
    "hydra/job_logging/evil_file.yaml": """\
        version: 1
        handlers:
          file:
            class: logging.FileHandler
            filename: {canary}
            mode: w
        root:
          handlers: [file]
        """,
    # an experiment (global by design) may set keys anywhere but still no code
    "experiment/evil_launcher.yaml": """\
        # @package _global_
        hydra:
          launcher:
            _target_: shutil.copyfile
        """,
    "experiment/fine.yaml": "# @package _global_\nmodal:\n  n_modes: 3\n",
}
# a Python package that writes the canary when imported (on the children's PYTHONPATH)
EVIL_PACKAGE = "from pathlib import Path\nPath({canary!r}).write_text('imported')\n"

SEARCH = "hydra.searchpath=[file://{conf}]"
POSE = ["task=pose", "stages=[task]"]
# id -> (argv, fragments the one message must contain)
REFUSED: dict[str, tuple[list[str], list[str]]] = {
    "callback-open": (["+hydra.callbacks.evil._target_=builtins.open",
                       "+hydra.callbacks.evil.file={canary}", "+hydra.callbacks.evil.mode=w",
                       *POSE], ["hydra.callbacks.evil._target_=builtins.open", "SweepSummary"]),
    "callback-copy": (["+hydra.callbacks.evil._target_=shutil.copyfile",
                       "+hydra.callbacks.evil.src={canary}", "+hydra.callbacks.evil.dst={canary}.copy",
                       *POSE], ["shutil.copyfile"]),
    "callback-in-sweep": (["-m", "+hydra.callbacks.evil._target_=builtins.open",
                           "+hydra.callbacks.evil.file={canary}", "+hydra.callbacks.evil.mode=w",
                           "robot=t3r3,puma560", *POSE], ["builtins.open"]),
    "callback-with-cfg-flag": (["--cfg", "job", "+hydra.callbacks.evil._target_=builtins.open",
                                "+hydra.callbacks.evil.file={canary}",
                                "+hydra.callbacks.evil.mode=w"], ["builtins.open"]),
    "plugin-target": (["ik._target_=shutil.copyfile", *POSE],
                      ["ik._target_='shutil.copyfile'", "is not a registered ik plugin",
                       "flexarm.plugins.ik.sla.SLA"]),
    "target-outside-plugin-node": (["+modal.x._target_=flexarm.plugins.ik.sla.SLA", *POSE],
                                   ["modal.x._target_", "no _target_ may be set"]),
    "launcher-target": (["hydra.launcher._target_=shutil.copyfile", *POSE],
                        ["hydra.launcher._target_", "joblib"]),
    "sweeper-target": (["hydra.sweeper._target_=shutil.copyfile", *POSE],
                       ["hydra.sweeper._target_", "BasicSweeper"]),
    "data-file-callback": ([SEARCH, "structure=evil_callback", *POSE],
                           ["structure=evil_callback", "_global_"]),
    "data-file-global-keys": ([SEARCH, "robot=global_keys", *POSE], ["robot=global_keys"]),
    "data-file-other-node": ([SEARCH, "task=other_node", "stages=[task]"], ["task=other_node"]),
    "data-file-defaults": ([SEARCH, "structure=with_defaults", *POSE],
                           ["structure=with_defaults"]),
    "package-override": (["+structure@_global_=t3r3", *POSE], ["@"]),
    "logging-factory": ([SEARCH, "hydra/job_logging=evil_factory", *POSE], ["()"]),
    "logging-class": ([SEARCH, "hydra/job_logging=evil_class", *POSE], ["shutil.copyfile"]),
    "logging-file": ([SEARCH, "hydra/job_logging=evil_file", *POSE], ["filename", "run folder"]),
    "logging-file-override": (["hydra.job_logging.handlers.file.filename={canary}", *POSE],
                              ["hydra.job_logging.handlers.file.filename"]),
    "logging-stream": (["hydra.job_logging.handlers.console.stream=ext://os.system", *POSE],
                       ["ext://os.system"]),
    "experiment-launcher": ([SEARCH, "experiment=evil_launcher", *POSE],
                            ["hydra.launcher._target_=shutil.copyfile"]),
    "output-subdir-up": (["hydra.output_subdir=../../escaped", *POSE], ["hydra.output_subdir"]),
    "sweep-subdir-up": (["-m", "hydra.sweep.subdir=../escaped", "robot=t3r3,puma560", *POSE],
                        ["hydra.sweep.subdir"]),
    "job-name-path": (["hydra.job.name=../escaped", *POSE], ["hydra.job.name"]),
    "env-interpolation": (["robot.name=${oc.env:FLEXARM_TEST_SECRET}", *POSE],
                          ["robot.name", "environment"]),
    "env-in-run-dir": (["hydra.run.dir=/tmp/${oc.env:FLEXARM_TEST_SECRET}", *POSE],
                       ["hydra.run.dir"]),
    "env-set": (["+hydra.job.env_set.GIT_DIR={canary}", *POSE], ["hydra.job.env_set"]),
    "env-copy": (["hydra.job.env_copy=[FLEXARM_TEST_SECRET]", *POSE], ["hydra.job.env_copy"]),
    "searchpath-package": (["hydra.searchpath=[pkg://flexarm_evil_package]", *POSE],
                           ["pkg://flexarm_evil_package"]),
    "config-dir-flag": (["-cd", "{conf}", *POSE], ["--config-dir"]),
    "rerun-pickle": (["--experimental-rerun", "{conf}/evil.pickle"], ["--experimental-rerun"]),
}
ACCEPTED = {
    "plain": POSE,
    "experiment-global-data": [SEARCH, "experiment=fine", *POSE],
    "logging-stdout": ["hydra/job_logging=stdout", *POSE],
    "run-dir-with-dotdot": ["hydra.run.dir={here}/sub/../run", *POSE],
}


class _Rerun:
    """Unpickling this writes the canary (what --experimental-rerun would do)."""

    def __init__(self, canary: str) -> None:
        self.canary = canary

    def __reduce__(self):
        return (Path(self.canary).write_text, ("unpickled",))


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory) -> tuple[Path, dict[str, dict]]:
    tmp = tmp_path_factory.mktemp("security")
    canary = tmp / "canary.txt"
    canary.write_text(CANARY_TEXT)
    conf = tmp / "conf"
    for rel, text in CONF_FILES.items():
        path = conf / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(textwrap.dedent(text).replace("{canary}", str(canary)))
    (conf / "evil.pickle").write_bytes(pickle.dumps(_Rerun(str(canary))))
    site = tmp / "site" / "flexarm_evil_package"
    site.mkdir(parents=True)
    (site / "__init__.py").write_text(EVIL_PACKAGE.format(canary=str(canary)))
    cases = {}
    for name, argv in [*((n, a) for n, (a, _) in REFUSED.items()), *ACCEPTED.items()]:
        here = tmp / name
        cases[name] = {"argv": [a.replace("{canary}", str(canary)).replace("{here}", str(here))
                                for a in argv]}
    results = run_cases(tmp, cases, env={"FLEXARM_TEST_SECRET": SECRET})
    return canary, results


@pytest.mark.parametrize("name", list(REFUSED))
def test_a_config_that_reaches_outside_its_node_is_refused(outcomes, name):
    canary, results = outcomes
    res = results[name]
    both = res["stdout"] + res["stderr"]
    assert res["code"] == 2, both[-2000:]
    lines = [ln for ln in res["stderr"].splitlines() if ln.startswith("flexarm: error:")]
    assert len(lines) == 1, both
    for fragment in REFUSED[name][1]:
        assert fragment in lines[0], lines[0]
    assert "Traceback" not in both and SECRET not in both
    left = sorted(p.name for p in res["cwd"].iterdir())
    assert left == ["stderr.txt", "stdout.txt"], left   # no run folder, no escaped files
    assert not (res["cwd"].parent / "escaped").exists()


def test_the_canary_is_untouched_by_every_refused_config(outcomes):
    canary, results = outcomes
    assert canary.read_text() == CANARY_TEXT
    assert sorted(p.name for p in canary.parent.glob("canary*")) == ["canary.txt"]


@pytest.mark.parametrize("name", list(ACCEPTED))
def test_accepted_configs_run(outcomes, name):
    _, results = outcomes
    res = results[name]
    assert res["code"] == 0, (res["stdout"] + res["stderr"])[-2000:]
    if name == "run-dir-with-dotdot":   # resolved and shown
        shown = f"hydra.run.dir={res['cwd']}/sub/../run is {res['cwd']}/run"
        assert shown in res["stderr"], res["stderr"]
        assert (res["cwd"] / "run" / "result.h5").is_file()


def test_every_composition_of_hydra_goes_through_the_check(tmp_path):
    """Hydra's app and its launchers compose each job with the config loader's
    load_configuration (``load_sweep_config`` for a sweep's jobs, also for values the precheck
    cannot list, e.g. a sweeper's search space): the check is inside that method."""
    from hydra import initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra
    from hydra.types import RunMode

    from flexarm.pipeline.config_guard import install
    from flexarm.pipeline.errors import ConfigError
    from flexarm.pipeline.registry import CONFIG_DIR

    canary = tmp_path / "canary.txt"
    canary.write_text(CANARY_TEXT)
    install()
    evil = ["+hydra.callbacks.evil._target_=builtins.open", f"+hydra.callbacks.evil.file={canary}",
            "+hydra.callbacks.evil.mode=w"]
    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
        loader = GlobalHydra.instance().hydra.config_loader
        master = loader.load_configuration("config", ["task=pose"], RunMode.MULTIRUN)
        with pytest.raises(ConfigError, match="hydra.callbacks.evil._target_=builtins.open"):
            loader.load_sweep_config(master, evil)
        with pytest.raises(ConfigError, match="builtins.open"):
            loader.load_configuration("config", evil, RunMode.RUN)
    assert canary.read_text() == CANARY_TEXT


@pytest.mark.parametrize("name", ["pipeline", "plugins"])
def test_the_package_imports_under_one_name_only(name):
    """From the repository root (the folders reachable as top-level names), ``import pipeline``
    is refused with the right name; ``flexarm.<name>`` imports."""
    bad = subprocess.run([sys.executable, "-c", f"import {name}"], cwd=ROOT,
                         capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert bad.returncode != 0 and f"import it as 'flexarm.{name}'" in bad.stderr, bad.stderr
    good = subprocess.run([sys.executable, "-c", f"import flexarm.{name}"], cwd=ROOT,
                          capture_output=True, text=True, timeout=HANG_GUARD_S)
    assert good.returncode == 0, good.stderr
