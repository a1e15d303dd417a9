"""The content stamp of numba's cached flexarm kernels (flexarm/_source_stamp.py).

Checked against Python's own reading of the sources: every top-level import the ``ast`` of each
flexarm module holds, resolved by ``importlib``, is among the files the stamp covers; and on a
toy package, the stamp of a module changes with its own text and with every module it imports
(directly or not), and with nothing else (file times, unrelated modules, lazy imports).
"""

from __future__ import annotations

import ast
import importlib.util
import os
import shutil
import textwrap
import time
from pathlib import Path

import pytest

import flexarm
from flexarm import _source_stamp as stamp

ROOTS = tuple(Path(p).resolve() for p in flexarm.__path__)
SOURCES = sorted({p.resolve() for root in ROOTS for name in ("pipeline", "plugins", "flexarm")
                  for p in (root / name).rglob("*.py") if (root / name / "__init__.py").is_file()
                  or name == "flexarm"} | {p.resolve() for p in Path(flexarm.__file__).parent.glob("*.py")})


def _module_name(path: Path) -> str:
    """``flexarm.…`` of a source file of this checkout or installation."""
    for root in sorted(ROOTS, key=lambda r: -len(r.parts)):
        if path.is_relative_to(root):
            parts = list(path.relative_to(root).with_suffix("").parts)
            break
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(["flexarm", *parts])


def _ast_imports(path: Path) -> set[Path]:
    """The flexarm files of ``path``'s top-level imports, by ``ast`` and ``importlib``."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    body, found = list(ast.parse(path.read_bytes()).body), set()
    while body:
        node = body.pop()
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            continue  # never run: no kernel sees these names
        if isinstance(node, (ast.If, ast.Try, ast.With)):
            body.extend(n for n in ast.iter_child_nodes(node) if isinstance(n, ast.stmt))
            body.extend(s for h in getattr(node, "handlers", ()) for s in h.body)
            continue
        if isinstance(node, ast.Import):
            modules = [(a.name, ()) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = importlib.util.resolve_name("." * node.level + (node.module or ""), package) \
                if node.level else node.module
            modules = [(base, [a.name for a in node.names])]
        else:
            continue
        for module, names in modules:
            if not module.startswith("flexarm"):
                continue
            spec = importlib.util.find_spec(module)
            subs = [importlib.util.find_spec(f"{module}.{n}")
                    if spec.submodule_search_locations and n != "*" else None for n in names]
            found.update(Path(s.origin) for s in subs if s is not None)
            if not names or None in subs:
                found.add(Path(spec.origin))
    found.discard(path)
    return {p.resolve() for p in found}


def test_the_stamp_sees_every_top_level_import_python_sees():
    assert len(SOURCES) > 50
    missed, extra = {}, {}
    for path in SOURCES:
        expected = _ast_imports(path)
        got = set(stamp.imported_files(path, ROOTS))
        missed.update({path: expected - got} if expected - got else {})
        extra.update({path: got - expected} if got - expected else {})
    assert not missed and not extra, (missed, extra)


def _write(folder: Path, files: dict[str, str]) -> None:
    for name, text in files.items():
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_text(textwrap.dedent(text))


TOY = {
    "toy/__init__.py": "",
    "toy/a.py": '''
        """A kernel module."""
        from .b import g
        from toy.sub import c as cc  # comment

        def f():
            from . import lazy  # not a dependency of a kernel
            return g() + cc.h()
        ''',
    "toy/b.py": "from toy.sub.c import h\n\ndef g():\n    return 2 * h()\n",
    "toy/sub/__init__.py": "import toy.unrelated\n",
    "toy/sub/c.py": "def h():\n    return 1\n",
    "toy/lazy.py": "X = 1\n",
    "toy/unrelated.py": "Y = 1\n",
}


@pytest.fixture
def toy(tmp_path) -> Path:
    _write(tmp_path, TOY)
    stamp.forget()
    yield tmp_path
    stamp.forget()


def _stamp(root: Path) -> str:
    stamp.forget()
    return stamp.source_stamp(root / "toy" / "a.py", [root / "toy"], "toy")


def test_the_closure_of_a_toy_module(toy):
    closure = stamp.import_closure(toy / "toy" / "a.py", (toy / "toy",), "toy")
    assert {p.relative_to(toy).as_posix() for p in closure} == {"toy/a.py", "toy/b.py", "toy/sub/c.py"}


@pytest.mark.parametrize("edited", ["toy/a.py", "toy/b.py", "toy/sub/c.py"])
def test_editing_the_module_or_anything_it_imports_changes_the_stamp(toy, edited):
    before = _stamp(toy)
    with open(toy / edited, "a") as f:
        f.write("# edited\n")
    assert _stamp(toy) != before


@pytest.mark.parametrize("edited", ["toy/lazy.py", "toy/unrelated.py", "toy/sub/__init__.py"])
def test_editing_what_no_kernel_can_reach_keeps_the_stamp(toy, edited):
    before = _stamp(toy)
    with open(toy / edited, "a") as f:
        f.write("# edited\n")
    assert _stamp(toy) == before


def test_a_copy_with_new_file_times_keeps_the_stamp(toy, tmp_path_factory):
    """What ``pip install`` does: same contents, another folder, the time of the install."""
    other = tmp_path_factory.mktemp("installed")
    shutil.copytree(toy / "toy", other / "toy")
    later = time.time() + 3600
    for p in (other / "toy").rglob("*.py"):
        os.utime(p, (later, later))
    assert _stamp(other) == _stamp(toy)
