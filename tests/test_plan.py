"""The typed plan (pipeline.plan): everything checked before the first stage, strict schemas with
suggestions, registry-only plugin targets, declared plugin abilities, stage declarations."""

from __future__ import annotations

import dataclasses
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from hydra.utils import instantiate

from flexarm.pipeline.errors import ConfigError, PluginNotFound, StageError
from flexarm.pipeline.options import Limits, ModalOptions, RunOptions, TransientOptions
from flexarm.pipeline.plan import make_plan
from flexarm.pipeline.protocols import PLUGIN_KINDS
from flexarm.pipeline.registry import CONFIG_DIR, instantiate_plugin, registered_targets
from flexarm.pipeline.report import compose_config
from flexarm.pipeline.schema import parse
from flexarm.pipeline.stage import Stage, StageFacts, check_stage_list, resolve_stages
from flexarm.pipeline.stages import STAGES

T3R3_PLATE = ["robot=t3r3", "task=plate"]


def _refused(overrides: list[str], fragment: str) -> str:
    with pytest.raises(ConfigError) as err:
        make_plan(compose_config(overrides))
    def plain(text: str) -> str:   # the composer and the plan quote and capitalise differently
        return text.lower().replace("'", "")

    assert plain(fragment) in plain(str(err.value)), str(err.value)
    return str(err.value)


@pytest.mark.parametrize("overrides, fragment", [
    # structure problems are found by the plan, not by the modal stage after the kinematics
    (["structure.supports.shoulder=bogus"], "structure"),
    (["structure.members.0.n_elements=0"], "n_elements"),
    (["structure.sections.forearm.A=-1"], "structure"),
    # reduction options
    (["reduction=guyan", "reduction.n_retained=0"], "reduction.n_retained"),
    (["reduction=guyan", "reduction.n_retained=[8,-1]"], "reduction.n_retained[1]: must be ≥ 1"),
    (["reduction=guyan", "reduction.n_retained=abc"], "reduction.n_retained: expected a positive "
                                                      "integer, a list of them or null"),
    (["reduction=guyan", "reduction.selection=best"], "reduction.selection"),
    (["reduction=cms", "reduction.n_modes=-2"], "reduction.n_modes"),
    (["reduction=guyan", "+reduction.n_retaind=8"], "did you mean 'n_retained'"),
    # linear-solver options
    (["linsolver.ordering=amd"], "linsolver.ordering"),
    (["linsolver=scipy_lapack", "linsolver.assume=hermitian"], "linsolver.assume"),
    (["+linsolver.pivot_tl=1e-9"], "did you mean 'pivot_tol'"),
    # stage options: types, ranges, unknown keys
    (["transient.dt=0"], "transient.dt: must be > 0"),
    (["transient.beta=abc"], "transient.beta: expected a number"),
    (["transient.initial=moving"], "transient.initial: unknown value 'moving'"),
    (["transient.update_matrices=1"], "transient.update_matrices: expected true or false"),
    (["transient.n_steps=0"], "transient.n_steps: must be ≥ 1"),
    (["+transient.dtt=0.01"], "did you mean 'dt'"),
    (["modal.n_modes=2.5"], "modal.n_modes: expected an integer"),
    (["modal.max_configs=0"], "modal.max_configs: must be ≥ 1"),
    (["+modal.n_mode=8"], "did you mean 'n_modes'"),
    (["+stage=[task]"], "stage"),
    (["+stage=[task]"], "did you mean 'stages'"),
    (["stages=[kinematic]"], "did you mean 'kinematics'"),
    (["stages=[]"], "no stage to run"),
    (["allow_unreachable=maybe"], "allow_unreachable: expected true or false"),
    (["+limits.max_sample=3"], "did you mean 'max_samples'"),
    # plugin options
    (["+rates.regularisation=1e-6"], "did you mean 'regularization'"),
    (["rates.secondary=manipulability"], "rates.secondary"),
    # size budgets: refused before anything is built
    (["task.dt=1e-7"], "limits.max_samples"),
    (["structure.members.0.n_elements=100000000"], "limits.max_free_dofs"),
    (["transient.dt=1e-6"], "limits.max_transient_steps"),
    (["limits.max_memory_gb=1e-9"], "limits.max_memory_gb"),
])
def test_bad_option_refused_by_the_plan(overrides, fragment):
    _refused(T3R3_PLATE + overrides, fragment)


def test_structure_typo_in_the_group_choice_is_refused():
    _refused(["robot=t3r3", "structure=t3r4"], "structure=t3r4: no such structure config")


def test_target_beyond_reach_is_refused():
    _refused(["robot=puma560", "task=pose", "task.position=[3.0,0,0]"], "out of the reach")


def test_plan_holds_typed_options_and_plugins():
    plan = make_plan(compose_config(T3R3_PLATE + ["transient.beta=0.3", "modal.n_modes=4"]))
    assert plan.stages == ("task", "kinematics", "modal", "transient")
    assert isinstance(plan.options, RunOptions)
    assert plan.options.transient.beta == 0.3 and plan.options.modal.n_modes == 4
    assert plan.structure is not None and plan.structure.name == "t3r3"
    for part in (plan.ik, plan.tracking, plan.rates, plan.rate_options, plan.linsolver):
        assert part is not None
    assert plan.reductions is None


def test_config_yaml_lists_the_option_defaults():
    """configs/config.yaml shows users the same defaults the option dataclasses hold."""
    cfg = yaml.safe_load((CONFIG_DIR / "config.yaml").read_text())
    for key, cls in (("modal", ModalOptions), ("transient", TransientOptions),
                     ("limits", Limits)):
        assert parse(cls, cfg[key], key) == cls(), key
    own = {k: cfg[k] for k in ("stages", "allow_unreachable", "progress")}
    assert parse(RunOptions, own, "") == RunOptions()


# ----------------------------------------------------------------------------- plugins
def _plugin_configs():
    for kind in PLUGIN_KINDS:
        for path in sorted((CONFIG_DIR / kind).glob("*.yaml")):
            yield kind, path


@pytest.mark.parametrize("kind, path", list(_plugin_configs()),
                         ids=lambda v: v.stem if isinstance(v, Path) else v)
def test_hydra_instantiate_builds_every_plugin_config(kind, path):
    """A plugin config node holds only constructor arguments (the Hydra idiom works)."""
    node = yaml.safe_load(path.read_text())
    plugin = instantiate(node)
    protocol, defaults = PLUGIN_KINDS[kind]
    assert isinstance(plugin, protocol) and isinstance(plugin, defaults)
    plugin.validate()


def test_target_outside_the_registry_is_refused_without_being_called(tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me")
    for target in ("builtins.open", "shutil.copyfile", "os.remove"):
        with pytest.raises(PluginNotFound, match="not a registered ik plugin"):
            instantiate_plugin("ik", {"_target_": target, "_args_": [str(victim), "w"]})
    assert victim.read_text() == "keep me"


def test_unregistered_module_is_never_imported():
    name = "flexarm_never_imported_module"
    with pytest.raises(PluginNotFound):
        instantiate_plugin("rates", {"_target_": f"{name}.Solver"})
    assert name not in sys.modules


def test_registered_targets_are_exactly_the_configs():
    for kind in PLUGIN_KINDS:
        names = set(registered_targets(kind).values())
        assert names == {p.stem for p in (CONFIG_DIR / kind).glob("*.yaml")}


def test_third_party_class_gets_the_declared_defaults(monkeypatch):
    """A class implementing only the required method is given the kind's optional abilities."""
    class Bare:
        def solve(self, problem):  # pragma: no cover - not called
            raise AssertionError

    module = type(sys)("flexarm_test_bare")
    module.Bare = Bare
    monkeypatch.setitem(sys.modules, "flexarm_test_bare", module)
    monkeypatch.setattr("flexarm.pipeline.registry.registered_targets",
                        lambda group: {"flexarm_test_bare.Bare": "bare"})
    plugin = instantiate_plugin("rates", {"_target_": "flexarm_test_bare.Bare"})
    assert plugin.handles_nonlinear is False and dict(plugin.problem_options) == {}
    plugin.validate()


# ----------------------------------------------------------------------------- stages
def test_stage_declarations_match_what_the_stages_write():
    """Every path a stage of the default job writes is declared, every declared one written."""
    from flexarm.pipeline.context import RunContext
    from flexarm.pipeline.store.hdf5 import ResultData

    plan = make_plan(compose_config(T3R3_PLATE + ["progress=false"]))
    ctx, data = RunContext(progress=False), ResultData()
    for name in plan.stages:
        before = set(data.datasets) | set(data.sparse)
        STAGES[name].run(plan, ctx, data)
        STAGES[name].check_writes((set(data.datasets) | set(data.sparse)) - before)


def test_stage_that_breaks_its_declaration_is_caught():
    stage = dataclasses.replace(STAGES["task"], writes=("/task/t", "/task/nothing"))
    with pytest.raises(StageError, match="missing paths"):
        stage.check_writes({"/task/t", "/task/position", "/task/velocity", "/task/acceleration"})
    strict = Stage("x", lambda *a: None, "test", writes=("/x/a",))
    with pytest.raises(StageError, match="undeclared paths"):
        strict.check_writes({"/x/a", "/x/b"})
    strict.check_writes({"/x/a"})


def _fake(name: str, **kw) -> Stage:
    return Stage(name, lambda *a: None, "test", **kw)


def test_stage_resolution_follows_the_declarations():
    """Needs are pulled in transitively and in list order; requirements and defaults apply."""
    stages = check_stage_list((_fake("a"), _fake("b", needs=("a",)),
                               _fake("c", needs=("b",), requires=("timed_task",)),
                               _fake("d", needs=("a",), by_default=lambda f: False)))
    timed = StageFacts("plate", True, False)
    assert resolve_stages(stages, None, timed) == ("a", "b", "c")
    assert resolve_stages(stages, None, dataclasses.replace(timed, timed=False)) == ("a", "b")
    assert resolve_stages(stages, ("d", "c"), timed) == ("a", "b", "c", "d")
    with pytest.raises(ConfigError, match="'c' cannot run for task=pose: it needs a timed task"):
        resolve_stages(stages, ("c",), StageFacts("pose", False, True))
    with pytest.raises(ConfigError, match=r"stages\[0\]: unknown value 'e'"):
        resolve_stages(stages, ("e",), timed)


@pytest.mark.parametrize("bad, message", [
    ((_fake("a", needs=("b",)), _fake("b")), "needs \\['b'\\], not declared before"),
    ((_fake("a"), _fake("a")), "declared twice"),
    ((_fake("a", requires=("gpu",)),), "unknown requirements"),
])
def test_stage_list_is_checked(bad, message):
    with pytest.raises(ValueError, match=message):
        check_stage_list(bad)


def test_stage_options_are_run_options():
    """Each option dataclass a stage declares is the type of one RunOptions field."""
    import typing

    hints = typing.get_type_hints(RunOptions)
    for stage in STAGES.values():
        for cls in stage.options:
            assert [k for k, tp in hints.items() if tp is cls], (stage.name, cls)


def test_no_plugin_ability_is_probed():
    """Callers rely on the declared abilities (pipeline/protocols.py), never on getattr."""
    root = Path(__file__).resolve().parents[1]
    offenders = []
    for folder in ("pipeline", "plugins"):
        for path in (root / folder).rglob("*.py"):
            for k, line in enumerate(path.read_text().splitlines(), 1):
                code = line.split("#")[0]
                if "hasattr(" in code or ("getattr(" in code and "solver" in code):
                    offenders.append(f"{path.relative_to(root)}:{k}: {line.strip()}")
    assert not offenders, offenders


def test_rate_options_reach_the_problems():
    plan = make_plan(compose_config(T3R3_PLATE + ["rates.use_rate_limits=false",
                                                  "rates.dt=0.01"]))
    assert plan.rate_options.use_rate_limits is False and plan.rate_options.dt == 0.01
    assert np.isfinite(plan.robot.max_velocity).all()
