"""numba's cache of flexarm's kernels: stamp over imports, place, shipped kernels (flexarm/_kernel_cache.py).

Each case runs fresh processes on a toy package ``toy`` (kernel ``a.f`` calls kernel ``b.g`` of
another module) registered with :func:`flexarm._kernel_cache.register` as flexarm registers
itself, and reads numba's own cache statistics of ``f`` (hits, misses) and its result. The
control case runs numba's own locator on the same toy: it loads a stale ``f`` after ``b`` is
edited, which is what the content stamp over imports prevents.
"""

from __future__ import annotations

import base64
import hashlib
import json
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from .conftest import HANG_GUARD_S

TOY = {
    "__init__.py": "",
    "a.py": "from numba import njit\n\nfrom .b import g\n\n\n@njit(cache=True)\n"
            "def f(x):\n    return g(x) + 1\n",
    "b.py": "from numba import njit\n\n\n@njit(cache=True)\ndef g(x):\n    return 2 * x\n",
}

PROBE = textwrap.dedent('''
    import json, sys
    from pathlib import Path
    from flexarm import _kernel_cache
    root, user = Path(sys.argv[1]), sys.argv[2]
    if user != "numba":
        _kernel_cache.register([root / "toy"], Path(user) if user else None, package="toy")
    sys.path.insert(0, str(root))
    import toy.a
    value = toy.a.f(3)
    stats = toy.a.f.stats
    print(json.dumps({"value": value, "hits": sum(stats.cache_hits.values()),
                      "misses": sum(stats.cache_misses.values()),
                      "stamp": _kernel_cache.stamp_of(root / "toy" / "a.py")}))
''')


def make_toy(folder: Path) -> Path:
    (folder / "toy").mkdir(parents=True)
    for name, text in TOY.items():
        (folder / "toy" / name).write_text(text)
    return folder


def probe(root: Path, user: str = "", cache_dir: str | None = None) -> dict:
    """Import ``toy`` under ``root`` in a fresh process and call ``f(3)``; ``user``: the user
    cache of an installed package ("" = a checkout, "numba" = numba's own locators)."""
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "PYTHONPATH")}
    env.update({"NUMBA_CACHE_DIR": cache_dir} if cache_dir else {})
    env["PYTHONPATH"] = str(Path(__file__).resolve().parents[1])  # this checkout's flexarm
    res = subprocess.run([sys.executable, "-c", PROBE, str(root), user], capture_output=True,
                         text=True, env=env, cwd=root, timeout=HANG_GUARD_S)
    assert res.returncode == 0, res.stderr[-3000:]
    return json.loads(res.stdout.splitlines()[-1])


def edit_g(root: Path) -> None:
    path = root / "toy" / "b.py"
    path.write_text(path.read_text().replace("2 * x", "3 * x"))


def files(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in folder.glob("*.nb[ic]")}


def test_a_checkout_caches_beside_the_sources_and_sees_an_edited_callee(tmp_path):
    root = make_toy(tmp_path)
    first = probe(root)
    assert (first["value"], first["hits"], first["misses"]) == (7, 0, 1)
    assert any(n.startswith("a.f-") and n.endswith(".nbi") for n in files(root / "toy" / "__pycache__"))
    second = probe(root)
    assert (second["value"], second["hits"], second["misses"]) == (7, 1, 0)
    edit_g(root)  # only b.py changes: f must compile again, with the new g
    third = probe(root)
    assert (third["value"], third["misses"]) == (3 * 3 + 1, 1)
    assert third["stamp"] != first["stamp"]


def test_control_numba_own_locator_loads_a_stale_caller(tmp_path):
    """The trap the stamp removes: numba stamps a.py alone, so f keeps the old g."""
    root = make_toy(tmp_path)
    env_locators = "NUMBA_CACHE_LOCATOR_CLASSES"
    os.environ[env_locators] = "InTreeCacheLocator"
    try:
        assert probe(root, "numba")["value"] == 7
        edit_g(root)
        stale = probe(root, "numba")
    finally:
        del os.environ[env_locators]
    assert (stale["value"], stale["hits"]) == (7, 1)


def test_numba_cache_dir_takes_the_kernels(tmp_path):
    root, cache = make_toy(tmp_path / "src"), tmp_path / "nb"
    assert probe(root, cache_dir=str(cache))["misses"] == 1
    assert not list((root / "toy").rglob("*.nbi"))
    assert list(cache.rglob("a.f-*.nbi"))
    assert probe(root, cache_dir=str(cache))["hits"] == 1


@pytest.fixture
def shipped(tmp_path) -> tuple[Path, Path]:
    """A toy 'installed' into ``site`` with the kernels a checkout compiled (``__pycache__``),
    the files given the time of the install; and an empty user cache."""
    build = make_toy(tmp_path / "build")
    assert probe(build)["misses"] == 1
    site = tmp_path / "site"
    shutil.copytree(build / "toy", site / "toy")  # new mtimes, like pip
    record = [f"{p.relative_to(site).as_posix()},sha256={_digest(p)},{p.stat().st_size}"
              for p in sorted((site / "toy").rglob("*")) if p.is_file()]
    info = site / "toy-0.0.dist-info"  # what pip writes: the hashes of the installed files
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: toy\nVersion: 0.0\n")
    (info / "RECORD").write_text("\n".join(record) + "\n")
    return site, tmp_path / "user"


def _digest(path: Path) -> str:
    return base64.urlsafe_b64encode(hashlib.sha256(path.read_bytes()).digest()).rstrip(b"=").decode()


def test_an_installed_package_loads_its_shipped_kernels_from_the_user_cache(shipped):
    site, user = shipped
    before = files(site / "toy" / "__pycache__")
    run = probe(site, str(user))
    assert (run["value"], run["hits"], run["misses"]) == (7, 1, 0)
    assert files(site / "toy" / "__pycache__") == before  # site-packages is only read
    seeded = files(next(user.glob("toy_*")))
    assert seeded == before  # the valid entries, copied
    assert probe(site, str(user))["hits"] == 1


@pytest.mark.parametrize("damage", ["index", "data", "stamp"])
def test_damaged_or_stale_shipped_kernels_compile_again(shipped, damage):
    site, user = shipped
    cache = site / "toy" / "__pycache__"
    if damage == "index":
        next(cache.glob("a.f-*.nbi")).write_bytes(b"\x80\x04not a pickle")
    elif damage == "data":  # truncated: numba itself would fail unpickling it
        data = next(cache.glob("a.f-*.nbc"))
        data.write_bytes(data.read_bytes()[:100])
    else:
        edit_g(site)  # the shipped f embeds the old g
    run = probe(site, str(user))
    assert (run["value"], run["hits"], run["misses"]) == (10 if damage == "stamp" else 7, 0, 1)
    again = probe(site, str(user))  # the recompiled kernel was kept in the user cache
    assert (again["hits"], again["misses"]) == (1, 0)
