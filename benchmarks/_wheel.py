"""A fresh venv with a flexarm wheel installed, offline (bench_startup, tests/test_package.py).

The venv has no pip and no packages of its own: the wheel is installed without dependencies by
this interpreter's pip, and a ``.pth`` adds this venv's site-packages (numpy, numba, … — no
network, no re-download) while hiding this venv's editable flexarm, so the venv imports the
installed wheel only.
"""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
from pathlib import Path

HANG_GUARD_S = 900  # a guard against a hung pip, never a verdict


def clean_env(**extra: str) -> dict[str, str]:
    """This process's environment without ``PYTHONPATH`` and ``NUMBA_CACHE_DIR``, plus ``extra``."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "NUMBA_CACHE_DIR")}
    env.update(extra)
    return env


def site_packages(venv: Path) -> Path:
    return venv / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"


def install_wheel(wheel: Path, venv: Path) -> Path:
    """Create ``venv`` and install ``wheel`` into it; returns its site-packages folder."""
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True,
                   timeout=HANG_GUARD_S)
    install = subprocess.run([sys.executable, "-m", "pip", "--python", str(venv / "bin" / "python"),
                              "install", "--no-deps", "--no-index", str(wheel), "-q"],
                             capture_output=True, text=True, timeout=HANG_GUARD_S, env=clean_env())
    if install.returncode != 0:
        raise RuntimeError(f"pip install {wheel} failed:\n{install.stderr[-3000:]}")
    site = site_packages(venv)
    base = sysconfig.get_paths()["purelib"]  # after the install: pip must not see it
    (site / "_flexarm_base.pth").write_text(
        f"import site, sys; site.addsitedir({base!r}); "
        "sys.meta_path[:] = [f for f in sys.meta_path if 'editable' not in str(f)]\n")
    return site
