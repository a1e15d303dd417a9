"""What a pipeline stage is: one :class:`Stage` object declares everything about it.

A stage's declaration says its name, the stages whose outputs it reads (``needs``), what the run
must have for it to be supported (``requires``: a structure config, a timed task) and why it is
not, whether it runs by default, the typed options it reads, the plugin groups it uses and the
result datasets it writes. Its place in the ordered stage list of :mod:`pipeline.stages` is its
order. The plan (:func:`resolve_stages`), the runner, the CLI's help and the docs all read that
one list; nothing else names the stages.
"""

from __future__ import annotations

import fnmatch
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal, NamedTuple

from .errors import ConfigError, StageError
from .schema import checked_value

if TYPE_CHECKING:
    from .context import RunContext
    from .plan import Plan
    from .store.hdf5 import ResultData


@dataclass(frozen=True)
class StageFacts:
    """What decides which stages a run can have (known before any stage runs).

    Attributes:
        task: the task's name. timed: the task has sample times (rates, Newmark).
        has_structure: the run has an FE structure config.
        reduction: the ``reduction`` group choice (``"none"``: no reduction plugin).
    """

    task: str
    timed: bool
    has_structure: bool
    reduction: str = "none"


class Requirement(NamedTuple):
    """Something a stage may require of a run: a short ``label``, whether ``met(facts)``, and
    ``hint()``: what the run must have (the refusal's text)."""

    label: str
    met: Callable[[StageFacts], bool]
    hint: Callable[[], str]


#: what a stage may require of a run (:attr:`Stage.requires` names these keys)
REQUIREMENTS: dict[str, Requirement] = {
    "structure": Requirement("a structure", lambda f: f.has_structure, lambda: _structure_hint()),
    "timed_task": Requirement("a timed task", lambda f: f.timed, lambda: _timed_hint()),
}


def _structure_hint() -> str:
    from .registry import available

    return f"a structure config (structure=NAME; available: {', '.join(available('structure'))})"


def _timed_hint() -> str:
    from .tasks.build import TIMED_TASKS

    *others, last = TIMED_TASKS
    names = f"{', '.join(others)} or {last}" if others else last
    return f"a timed task (task={names}: samples with times)"


def _always(facts: StageFacts) -> bool:
    return True


@dataclass(frozen=True)
class Stage:
    """One pipeline stage, declared once.

    Attributes:
        name: the stage name (``stages=[…]``).
        run: ``run(plan, ctx, data)`` fills ``ctx`` (its typed output) and ``data``.
        doc: one line saying what it computes (``flexarm --help``, docs).
        needs: stages whose outputs it reads (pulled in when it is requested alone).
        requires: keys of :data:`REQUIREMENTS` the run must meet for the stage to be supported.
        by_default: ``by_default(facts)``: part of a run with ``stages`` null (when supported).
        options: the option dataclasses (fields of :class:`~pipeline.options.RunOptions`) it reads.
        plugins: the config groups whose plugins it uses (the plan builds them only for it).
        writes: result paths it always writes (``*`` matches one path part, e.g. a method).
        may_write: result paths it writes only in some runs (e.g. rates of timed tasks).
        blocked: ``blocked(plan, ctx)`` → why it cannot run on what the earlier stages produced
            (``None``: it can).
    """

    name: str
    run: Callable[[Plan, RunContext, ResultData], None]
    doc: str
    needs: tuple[str, ...] = ()
    requires: tuple[str, ...] = ()
    by_default: Callable[[StageFacts], bool] = _always
    options: tuple[type, ...] = ()
    plugins: tuple[str, ...] = ()
    writes: tuple[str, ...] = ()
    may_write: tuple[str, ...] = ()
    blocked: Callable[[Plan, RunContext], str | None] = lambda plan, ctx: None

    def why_not(self, facts: StageFacts) -> str | None:
        """Why the stage is not supported for ``facts`` (``None``: it is)."""
        missing = [req.hint() for key, req in REQUIREMENTS.items()
                   if key in self.requires and not req.met(facts)]
        return f"it needs {' and '.join(missing)}" if missing else None

    def check_writes(self, written: set[str]) -> None:
        """Raise :class:`StageError` when the paths written differ from the declaration."""
        declared = (*self.writes, *self.may_write)
        extra = sorted(p for p in written if not any(fnmatch.fnmatch(p, d) for d in declared))
        missing = sorted(d for d in self.writes if not any(fnmatch.fnmatch(p, d) for p in written))
        if extra or missing:
            raise StageError(f"stage {self.name!r} broke its declaration: undeclared paths "
                             f"{extra}, missing paths {missing} (a bug; see pipeline/stages.py).")


def check_stage_list(stages: Iterable[Stage]) -> dict[str, Stage]:
    """The stages by name, in order; refuses duplicate names, unknown requirements and a
    stage that needs one not declared before it (the list's order is the pipeline order)."""
    out: dict[str, Stage] = {}
    for stage in stages:
        if stage.name in out:
            raise ValueError(f"stage {stage.name!r} declared twice")
        late = [n for n in stage.needs if n not in out]
        if late:
            raise ValueError(f"stage {stage.name!r} needs {late}, not declared before it")
        unknown = sorted(set(stage.requires) - set(REQUIREMENTS))
        if unknown:
            raise ValueError(f"stage {stage.name!r}: unknown requirements {unknown}; known: "
                             f"{sorted(REQUIREMENTS)}")
        out[stage.name] = stage
    return out


def _upstream(stages: Mapping[str, Stage], name: str) -> set[str]:
    """``name`` and every stage it needs, directly or through others."""
    out = {name}
    for need in stages[name].needs:
        out |= _upstream(stages, need)
    return out


def resolve_stages(stages: Mapping[str, Stage], requested: tuple[str, ...] | None,
                   facts: StageFacts) -> tuple[str, ...]:
    """The stages to run, in pipeline order: ``requested`` checked against what ``facts``
    allow, plus the stages they need (``stages=[modal]`` also runs ``task`` and
    ``kinematics``); every supported default stage when ``requested`` is None.

    Raises:
        ConfigError: an empty list, an unknown name (with "did you mean") or an unsupported stage.
    """
    if requested is None:
        return tuple(n for n, s in stages.items() if s.why_not(facts) is None and s.by_default(facts))
    if not requested:
        raise ConfigError("stages=[]: no stage to run; list at least one of "
                          f"{list(stages)} or leave stages null for every supported one.")
    names = Literal[tuple(stages)]  # type: ignore[valid-type]
    for k, name in enumerate(requested):
        checked_value(names, name, f"stages[{k}]")
    wanted: set[str] = set()
    for name in requested:
        why = stages[name].why_not(facts)
        if why:
            raise ConfigError(f"stages: {name!r} cannot run for task={facts.task}: {why}.")
        wanted |= _upstream(stages, name)
    return tuple(n for n in stages if n in wanted)


def uses(stages: Mapping[str, Stage], names: Iterable[str], *, option: type | None = None,
         plugin: str | None = None, requirement: str | None = None) -> bool:
    """Whether any of the stages ``names`` reads ``option``, uses ``plugin`` or has ``requirement``."""
    chosen: list[Any] = [stages[n] for n in names]
    return any((option is not None and option in s.options)
               or (plugin is not None and plugin in s.plugins)
               or (requirement is not None and requirement in s.requires) for s in chosen)
