"""Package layout: the repository folders ``pipeline``, ``plugins`` and ``configs`` install as
``flexarm.pipeline``, ``flexarm.plugins`` and ``flexarm.configs`` (metadata in pyproject.toml)."""

from setuptools import find_packages, setup

FOLDERS = ("pipeline", "plugins", "configs")
packages = ["flexarm"] + [f"flexarm.{p}" for p in find_packages(include=["pipeline*", "plugins*"])]
packages += [f"flexarm.{p}" for p in find_packages(include=["configs*"]) or []]
packages += ["flexarm.configs"] if "flexarm.configs" not in packages else []

setup(
    packages=packages,
    package_dir={"flexarm": "flexarm", **{f"flexarm.{f}": f for f in FOLDERS}},
    package_data={"flexarm.configs": ["*.yaml", "**/*.yaml"], "flexarm": ["py.typed"]},
)
