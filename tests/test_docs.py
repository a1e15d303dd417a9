"""The documentation runs as written: every command and Python snippet of README.md and docs/*.md.

What is extracted: the fenced ```bash and ```python blocks (other languages, e.g. ```toml, are
file contents, not commands). In a ```bash block every line is a command (``\\`` continues it;
``# …`` is a comment), run with its exit code checked (0). In a ```python block the code runs as
one program; the Python blocks of one file run in order in one namespace (a later block uses
the names of an earlier one, as a reader would).

Where they run: each block in a fresh temporary directory that reads like the checkout's root
(symlinks ``.venv`` → this interpreter's environment, ``tests`` for the test data, ``Makefile``,
``pyproject.toml``, ``constraints.txt``), so relative outputs (Hydra's ``runs/<date>/<time>``,
``out/…``, ``--out``'s default ``./runs/report``) land in the temporary directory and never in
the checkout. Placeholders: ``<date>`` and ``<time>`` (Hydra's run-directory names) stand for the
newest existing directory of that pattern in the block's directory — the run or sweep an earlier
command of the block made. Nothing else is changed in a command.

Every command runs; two documented environment variables shorten the long ones
(:data:`SHORTENED`): ``FLEXARM_REPORT_QUICK=1`` (docs/report.md: a timing table executes each
run once, Table 3.5 solves its smallest LP) and, for ``make test`` — the suite this test is part
of — pytest's ``PYTEST_ADDOPTS=--collect-only`` (the target installs and collects every test
without running them; README.md). Only commands selecting an optional Hydra launcher that is
not installed (``hydra/launcher=ray``/``submitit_*``) are skipped. The blocks are independent,
so the commands of the selected tests run up front, ``FLEXARM_DOCS_JOBS`` blocks at a time
(default 2; one block's commands in order), and each test checks its command's outcome.
:func:`test_every_command_is_covered` fails when a documented command is not one this test runs.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
import textwrap
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import pytest

from .conftest import HANG_GUARD_S

ROOT = Path(__file__).resolve().parents[1]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
RUNNABLE_LANGS = ("bash", "python")
#: files and folders of the checkout a block's directory links to (read-only inputs)
LINKED = ("tests", "benchmarks", "Makefile", "pyproject.toml", "constraints.txt")
#: the first words of a shell command this test knows how to run
PROGRAMS = ("flexarm", "flexarm-compare", ".venv/bin/flexarm", ".venv/bin/flexarm-compare",
            ".venv/bin/python", "make")
#: the documented environment variables that shorten long commands (see the module docstring)
SHORTENED = {"FLEXARM_REPORT_QUICK": "1"}
#: commands (their words up to the first option/override) that would run this suite again:
#: they collect it instead (pytest's documented PYTEST_ADDOPTS)
SUITE = (("make", "test"), ("make", "test-all"), ("make", "test-fast"))
OPTIONAL_LAUNCHERS = ("hydra/launcher=ray", "hydra/launcher=submitit")
TIMEOUT_S = HANG_GUARD_S   # one documented command: a hang guard only


@dataclass(frozen=True)
class Snippet:
    """One command (bash) or one program (python) of a documentation file."""

    doc: str      # path relative to the checkout
    line: int     # 1-based line of its first text line
    lang: str
    text: str
    block: int    # index of its fenced block in the file

    @property
    def id(self) -> str:
        return f"{self.doc}:{self.line}"


def code_blocks(text: str) -> list[tuple[int, str, str]]:
    """(first line, language, body) of every fenced block of a Markdown text."""
    out, lang, start, body = [], None, 0, []
    for i, line in enumerate(text.splitlines(), 1):
        fence = re.match(r"^\s*```\s*([\w+-]*)", line)
        if fence and lang is None:
            lang, start, body = fence.group(1) or "text", i + 1, []
        elif fence:
            out.append((start, lang, "\n".join(body)))
            lang = None
        elif lang is not None:
            body.append(line)
    if lang is not None:
        raise ValueError(f"unclosed code block starting at line {start - 1}")
    return out


def shell_commands(start: int, body: str) -> list[tuple[int, str]]:
    """(line, command) of a bash block: continuation lines joined, comments and blanks dropped."""
    out, pending, first = [], "", start
    for i, line in enumerate(body.splitlines(), start):
        if not pending:
            first = i
        if line.rstrip().endswith("\\"):
            pending += line.rstrip()[:-1] + " "
            continue
        command = shlex.join(shlex.split(pending + line, comments=True))
        pending = ""
        if command:
            out.append((first, command))
    return out


def snippets(paths: list[Path] = DOCS) -> list[Snippet]:
    """Every runnable snippet of ``paths``: one per bash command, one per python block."""
    found = []
    for path in paths:
        doc = str(path.relative_to(ROOT)) if path.is_relative_to(ROOT) else str(path)
        for b, (start, lang, body) in enumerate(code_blocks(path.read_text())):
            if lang == "bash":
                found += [Snippet(doc, line, lang, cmd, b) for line, cmd in shell_commands(start, body)]
            elif lang == "python":
                found.append(Snippet(doc, start, lang, textwrap.dedent(body), b))
    return found


def runs_the_suite(words: list[str]) -> bool:
    """True when the command would run this test suite (it then only collects it)."""
    plain = [w for w in words if not w.startswith("-") and "=" not in w]
    return any(tuple(plain[:len(key)]) == key for key in SUITE)


def _optional_launcher(words: list[str]) -> str | None:
    for w in words:
        if w.startswith(OPTIONAL_LAUNCHERS):
            name = w.split("=", 1)[1]
            module = "hydra_plugins.hydra_ray_launcher" if name == "ray" else \
                "hydra_plugins.hydra_submitit_launcher"
            try:
                __import__(module)
            except ImportError:
                return f"optional launcher {name} is not installed (pip install -e '.[cluster]')"
    return None


ALL = snippets()
BASH = [s for s in ALL if s.lang == "bash"]
PYTHON = [s for s in ALL if s.lang == "python"]


def _workdir(base: Path) -> Path:
    """A directory that reads like the checkout's root (see the module docstring)."""
    base.mkdir(parents=True, exist_ok=True)
    (base / ".venv").symlink_to(Path(sys.prefix), target_is_directory=True)
    for name in LINKED:
        if (ROOT / name).exists():
            (base / name).symlink_to(ROOT / name)
    return base


def _dir_of(dirs: dict, tmp_path_factory, s: Snippet) -> Path:
    """The working directory of ``s``'s block (made on first use; ``dirs`` holds them)."""
    key = (s.doc, s.block)
    if key not in dirs:
        dirs[key] = _workdir(tmp_path_factory.mktemp(re.sub(r"\W", "_", f"{s.doc}_{s.block}")))
    return dirs[key]


def resolve_placeholders(words: list[str], cwd: Path) -> list[str]:
    """``<date>``/``<time>`` → the newest existing directory of that pattern under ``cwd``
    (what follows the last placeholder, e.g. a sweep's job folder ``/0``, is kept)."""
    out = []
    for w in words:
        parts = w.split("/")
        marked = [i for i, p in enumerate(parts) if "<date>" in p or "<time>" in p]
        if marked:
            head = "/".join(parts[:marked[-1] + 1]).replace("<date>", "*").replace("<time>", "*")
            matches = sorted(cwd.glob(head), key=lambda p: p.stat().st_mtime)
            if not matches:
                raise AssertionError(f"{w}: no directory {head} in {cwd} (an earlier command of "
                                     "the block should have made it)")
            w = str(Path(matches[-1].relative_to(cwd), *parts[marked[-1] + 1:]))
        out.append(w)
    return out


#: what an enclosing ``make`` (``make test ARGS=…``) passes its sub-makes: cleared, so that a
#: documented ``make run`` gets its own ``ARGS`` and flags, as a reader's shell would
MAKE_VARIABLES = ("MAKEFLAGS", "MFLAGS", "MAKELEVEL", "MAKEOVERRIDES")


def _env() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in MAKE_VARIABLES}
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    return env


@dataclass(frozen=True)
class Outcome:
    """What a documented command did: skipped (why), or its exit code and the end of its output."""

    skipped: str | None = None
    returncode: int | None = None
    tail: str = ""


def run_command(s: Snippet, cwd: Path) -> Outcome:
    """Run one documented command in ``cwd`` as written (see the module docstring)."""
    words = shlex.split(s.text)
    launcher = _optional_launcher(words)
    if launcher:
        return Outcome(skipped=f"{s.text}: {launcher}")
    env = {**_env(), **SHORTENED}
    if words[0] == "make":
        if Path(sys.prefix).resolve() != (ROOT / ".venv").resolve():
            return Outcome(skipped="make targets use the checkout's .venv, not this interpreter")
        if subprocess.run(["make", "-q", "install"], cwd=ROOT, env=env).returncode != 0:
            return Outcome(skipped="`make install` is not up to date: make would reinstall .venv")
        if runs_the_suite(words):
            env["PYTEST_ADDOPTS"] = "--collect-only -q"
    res = subprocess.run(resolve_placeholders(words, cwd), cwd=cwd, env=env, capture_output=True,
                         text=True, timeout=TIMEOUT_S)
    return Outcome(None, res.returncode, "\n".join((res.stdout + res.stderr).strip().splitlines()[-8:]))


def _run_block(snips: list[Snippet], cwd: Path) -> dict[str, Outcome]:
    """The commands of one block, in order (a later one may read what an earlier one wrote); a
    command that cannot be run (timeout, missing placeholder) is its own failure only."""
    out = {}
    for s in snips:
        try:
            out[s.id] = run_command(s, cwd)
        except (AssertionError, OSError, subprocess.SubprocessError) as exc:
            out[s.id] = Outcome(None, None, f"{type(exc).__name__}: {exc}")
    return out


@pytest.fixture(scope="session")
def outcomes(request, tmp_path_factory):
    """snippet id → future of its block's outcomes: every selected command, its block's
    commands in order, ``FLEXARM_DOCS_JOBS`` blocks at a time, started on first use."""
    selected = [item.callspec.params["snippet"] for item in request.session.items
                if getattr(item, "originalname", "") == "test_documented_command_runs"]
    blocks: dict[tuple[str, int], list[Snippet]] = {}
    for s in selected:
        blocks.setdefault((s.doc, s.block), []).append(s)
    dirs: dict = {}
    pool = ThreadPoolExecutor(max_workers=max(1, int(os.environ.get("FLEXARM_DOCS_JOBS", "2"))))
    futures = {}
    for snips in blocks.values():
        future = pool.submit(_run_block, snips, _dir_of(dirs, tmp_path_factory, snips[0]))
        futures.update({s.id: future for s in snips})
    yield futures
    pool.shutdown(cancel_futures=True)


@pytest.mark.slow
@pytest.mark.parametrize("snippet", BASH, ids=[s.id for s in BASH])
def test_documented_command_runs(snippet: Snippet, outcomes) -> None:
    got = outcomes[snippet.id].result()[snippet.id]
    if got.skipped:
        pytest.skip(got.skipped)
    assert got.returncode == 0, f"{snippet.id}: `{snippet.text}` exited {got.returncode}:\n{got.tail}"


@pytest.fixture(scope="module")
def python_dirs() -> dict:
    """The working directory of each file's Python blocks (one per file)."""
    return {}


@pytest.fixture(scope="module")
def namespaces() -> dict[str, dict]:
    """One namespace per documentation file: its Python blocks run in order in it."""
    return {}


@pytest.mark.slow
@pytest.mark.parametrize("snippet", PYTHON, ids=[s.id for s in PYTHON])
def test_documented_python_runs(snippet: Snippet, namespaces, python_dirs, tmp_path_factory,
                                monkeypatch, outcomes) -> None:
    """(``outcomes``: the commands start first and run beside the snippets.)"""
    first = next(s for s in PYTHON if s.doc == snippet.doc)
    monkeypatch.chdir(_dir_of(python_dirs, tmp_path_factory, first))  # one folder per file
    ns = namespaces.setdefault(snippet.doc, {"__name__": "__doc_snippet__"})
    exec(compile(snippet.text, snippet.id, "exec"), ns)  # noqa: S102 — the docs are the test input


def test_every_command_is_covered() -> None:
    """Every bash command starts with a program this test runs, and the docs hold some."""
    assert len(BASH) >= 10 and len(PYTHON) >= 4, (len(BASH), len(PYTHON))
    unknown = [f"{s.id}: {s.text}" for s in BASH if shlex.split(s.text)[0] not in PROGRAMS]
    assert not unknown, "commands this test cannot run (add the program or fix the doc):\n" + \
        "\n".join(unknown)


def test_extraction(tmp_path: Path) -> None:
    """Blocks, continuations, comments and languages are read as a reader would."""
    md = tmp_path / "x.md"
    md.write_text("text\n```bash\nflexarm a=1 \\\n   b=2   # comment\n\n# only a comment\n"
                  "make tables ARGS=\"--only t\"\n```\n```toml\n[x]\n```\n```python\nx = 1\n"
                  "  # indented comment\n```\n")
    got = snippets([md])
    assert [(s.lang, s.line, s.text) for s in got] == [
        ("bash", 3, "flexarm a=1 b=2"), ("bash", 7, "make tables 'ARGS=--only t'"),
        ("python", 13, "x = 1\n  # indented comment")]
    assert runs_the_suite(["make", "test"]) and runs_the_suite(["make", "test", "ARGS=-x"])
    assert not runs_the_suite(["make", "tables"]) and not runs_the_suite(["make", "testing"])
    assert shlex.split(got[1].text) == ["make", "tables", "ARGS=--only t"]   # one argument
    with pytest.raises(ValueError, match="unclosed"):
        code_blocks("```bash\nflexarm\n")


def test_placeholders(tmp_path: Path) -> None:
    """``<date>/<time>`` is the newest matching directory; ``/0`` a job of the newest sweep."""
    old, new = tmp_path / "runs/multirun/2026-01-01/10-00-00", tmp_path / "runs/multirun/2026-01-02/09-00-00"
    for d in (old, new):
        (d / "0").mkdir(parents=True)
    os.utime(old, (1, 1))
    assert resolve_placeholders(["runs/multirun/<date>/<time>"], tmp_path) == [
        "runs/multirun/2026-01-02/09-00-00"]
    assert resolve_placeholders(["runs/multirun/<date>/<time>/0", "x"], tmp_path) == [
        "runs/multirun/2026-01-02/09-00-00/0", "x"]
    with pytest.raises(AssertionError, match="no directory"):
        resolve_placeholders(["runs/<date>/<time>"], tmp_path / "runs/multirun/2026-01-01")


def test_an_enclosing_make_does_not_leak_into_documented_commands(monkeypatch, tmp_path):
    """Under ``make test ARGS=-x`` pytest inherits make's variables; a documented ``make``
    must not: its child sees no ``ARGS`` from outside (its own default, empty)."""
    monkeypatch.setenv("MAKEFLAGS", " -- ARGS=-x")
    monkeypatch.setenv("MFLAGS", "-s")
    monkeypatch.setenv("MAKELEVEL", "1")
    env = _env()
    assert not set(MAKE_VARIABLES) & set(env)
    (tmp_path / "Makefile").write_text("ARGS ?=\nshow:\n\t@echo \"[$(ARGS)] $(MAKELEVEL)\"\n")
    res = subprocess.run(["make", "-s", "show"], cwd=tmp_path, env=env, capture_output=True,
                         text=True, timeout=HANG_GUARD_S)
    assert res.stdout.strip() == "[] 0", res.stdout + res.stderr
