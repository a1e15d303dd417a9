"""Package layout: the repository folders ``pipeline``, ``plugins`` and ``configs`` install as
``flexarm.pipeline``, ``flexarm.plugins`` and ``flexarm.configs`` (metadata in pyproject.toml).

Nothing else is installed at the top level of site-packages (no ``pipeline``, ``plugins``,
``tests`` or ``benchmarks``); the configs ship as package data (every ``*.yaml`` of the tree).
"""

from setuptools import find_namespace_packages, find_packages, setup

CODE = ("pipeline", "plugins")
code = [f"flexarm.{p}" for p in find_packages(include=[*CODE, *(f"{c}.*" for c in CODE)])]
configs = ["flexarm.configs", *(f"flexarm.configs.{p}" for p in find_namespace_packages(where="configs"))]

setup(
    packages=["flexarm", *code, *configs],
    package_dir={"flexarm": "flexarm", **{f"flexarm.{f}": f for f in (*CODE, "configs")}},
    package_data={"flexarm": ["py.typed"], **{p: ["*.yaml"] for p in configs}},
    exclude_package_data={"": ["*.nbi", "*.nbc"]},
)
