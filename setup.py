"""Package layout: the repository folders ``pipeline``, ``plugins`` and ``configs`` install as
``flexarm.pipeline``, ``flexarm.plugins`` and ``flexarm.configs`` (metadata in pyproject.toml).

Nothing else is installed at the top level of site-packages (no ``pipeline``, ``plugins``,
``tests`` or ``benchmarks``); the configs ship as package data (every ``*.yaml`` of the tree).

The wheel also ships numba's compiled kernels of the tree it is built from (``make wheel``
compiles them first): for every package folder, the ``__pycache__`` index files whose stamp is
valid for the sources being packaged, and the data files they name (stale and other-version
entries are left out; see flexarm/_kernel_files.py). Installed, flexarm copies them into the
user cache (flexarm/_kernel_cache.py). Needs numba in the build environment (``pip wheel
--no-build-isolation``); without it, or in an editable install, no kernels are shipped.
"""

import importlib.metadata
import importlib.util
from pathlib import Path

from setuptools import find_namespace_packages, find_packages, setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
CODE = ("pipeline", "plugins")
code = [f"flexarm.{p}" for p in find_packages(include=[*CODE, *(f"{c}.*" for c in CODE)])]
configs = ["flexarm.configs", *(f"flexarm.configs.{p}" for p in find_namespace_packages(where="configs"))]


def _load(name: str):
    """A helper module of flexarm/ by its path (importing the package would import numpy …)."""
    spec = importlib.util.spec_from_file_location(f"_flexarm_build_{name}", HERE / "flexarm" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class BuildPyWithKernels(build_py):
    """``build_py``, then the valid compiled kernels of every package folder."""

    def run(self) -> None:
        super().run()
        if getattr(self, "editable_mode", False):
            return
        try:
            version = importlib.metadata.version("numba")
        except importlib.metadata.PackageNotFoundError:
            self.announce("numba is not installed here: the wheel ships no compiled kernels", 2)
            return
        stamp, files = _load("_source_stamp"), _load("_kernel_files")
        roots = (HERE / "flexarm", HERE)  # flexarm.__path__ of this checkout
        count = 0
        for package in self.packages:
            source = Path(self.get_package_dir(package)).resolve()
            target = Path(self.build_lib, *package.split("."), "__pycache__")
            for stale in (*target.glob("*.nbi"), *target.glob("*.nbc")):  # an earlier build's
                stale.unlink()
            entries = files.valid_entries(source / "__pycache__", source,
                                          lambda p: stamp.source_stamp(p, roots), version)
            for index, data in entries.items():
                target.mkdir(parents=True, exist_ok=True)
                for path in (*data, index):
                    files.copy_atomic(path, target / path.name)
                count += 1
        self.announce(f"shipping {count} compiled numba kernel indices (numba {version})", 2)


setup(
    packages=["flexarm", *code, *configs],
    package_dir={"flexarm": "flexarm", **{f"flexarm.{f}": f for f in (*CODE, "configs")}},
    package_data={"flexarm": ["py.typed"], **{p: ["*.yaml"] for p in configs}},
    exclude_package_data={"": ["*.nbi", "*.nbc"]},
    cmdclass={"build_py": BuildPyWithKernels},
)
