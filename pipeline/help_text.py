"""``flexarm --help``: a usage line, the config groups with their options, the stages, the keys
most runs set, and where the documentation is (Hydra's own help stays behind ``--hydra-help``).

The groups and options are read from the config tree and the plugin registry at call time
(entry-point plugins included), and the stages from their declarations
(:data:`pipeline.stages.STAGES`), so the text never lists an option or a stage that does not
exist.
"""

from __future__ import annotations

import textwrap

from .registry import available

#: config groups in the order a run's config composes them
GROUPS = ("robot", "task", "ik", "rates", "linsolver", "reduction", "structure")
#: the keys most runs set: (key, example value, what it does)
COMMON_KEYS = (
    ("stages", "[task,kinematics,modal]", "the stages to run (default: all the task supports)"),
    ("task.position", "[2.0,0.25,0.5]", "target of task=pose (m)"),
    ("robot.source", "example_robot_data:panda", "the URDF of robot=urdf"),
    ("hydra.run.dir", "DIR", "the run directory (result.h5, result.mcap, .hydra/, log)"),
    ("progress", "false", "no progress bars on stderr"),
)
DOCS = (
    ("README.md", "commands, the result store, reproducing the study"),
    ("docs/configs.md", "every config key, mistakes and their messages, the Python API"),
    ("docs/method.md", "what is computed and how"),
    ("docs/results.md", "result.h5 / result.mcap paths, units, flexarm-compare"),
    ("docs/trust.md", "statuses, exit codes, budgets, sweeps"),
)


def group_options(group: str) -> list[str]:
    """The selectable options of config ``group`` (built-in YAML files and entry points)."""
    return available(group)


def stage_lines(width: int = 100) -> list[str]:
    """One entry per declared stage: what it computes, what it needs, its option keys."""
    import typing

    from .options import RunOptions
    from .stage import REQUIREMENTS
    from .stages import STAGES

    keys = {tp: k for k, tp in typing.get_type_hints(RunOptions).items()}
    out = []
    for stage in STAGES.values():
        facts = [f"after {', '.join(stage.needs)}"] if stage.needs else []
        facts += [f"needs {' and '.join(REQUIREMENTS[r].label for r in stage.requires)}"] \
            if stage.requires else []
        facts += [f"options {', '.join(keys[c] + '.*' for c in stage.options)}"] \
            if stage.options else []
        line = f"  {stage.name:<12} {stage.doc}" + (f" ({'; '.join(facts)})" if facts else "")
        out += textwrap.wrap(line, width, subsequent_indent=" " * 15)
    return out


def help_text(prog: str = "flexarm", width: int = 100) -> str:
    """The whole help text (lines at most ``width`` characters)."""
    out = [f"usage: {prog} [-m] [GROUP=OPTION ...] [KEY=VALUE ...] [+NEW_KEY=VALUE ...]", ""]
    out += textwrap.wrap("Kinematic and dynamic analysis of flexible serial manipulators: one run "
                         "(or a sweep with -m) of the configured job; results in the run "
                         "directory (result.h5, result.mcap).", width)
    out += ["", "config groups (GROUP=OPTION):"]
    for group in GROUPS:
        names = group_options(group)
        line = f"  {group:<10} " + ", ".join(names)
        out += textwrap.wrap(line, width, subsequent_indent=" " * 13)
    out += ["", "stages (stages=[NAME,...]; null: every supported one but those run on request):"]
    out += stage_lines(width)
    out += ["", "most-used keys (KEY=VALUE):"]
    out += [f"  {k}={v}".ljust(38) + f" {what}" for k, v, what in COMMON_KEYS]
    out += ["", "examples:",
            f"  {prog} robot=puma560 task=stepped_shaft",
            f"  {prog} -m robot=t3r3,puma560 ik=sla,lsm       (a sweep)",
            "", "documentation (in the source tree; installed: the project's repository):"]
    out += [f"  {path:<18} {what}" for path, what in DOCS]
    out += ["", f"{prog} --hydra-help shows Hydra's own help (all of its flags and options)."]
    return "\n".join(out) + "\n"
