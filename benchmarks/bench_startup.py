"""Start-up time of flexarm's first runs: empty numba cache (every kernel compiles) and warm.

Each measurement is a fresh process (``python -m flexarm.pipeline.cli``, the console script's
code) into a temporary run directory, with ``NUMBA_CACHE_DIR`` pointing at a folder of this
benchmark (the venv is the one running it; only the numba cache is fresh — the in-tree cache
beside the sources is not read). Cases:

- the default job (T3R3 on the plate task, every stage) on an *empty* cache, then warm;
- the default job after ``python -m flexarm.pipeline.warmup`` (``make install``'s step: two
  processes) on an empty cache: the warm-up's wall time, then the job's;
- a first run of each other built-in robot kind and IK / rate plugin, each on an *empty* cache
  (``--start empty``, the default: what a fresh install pays for that config) or after the
  default job (``--start default``: a copy of the cache the cold default run filled, so only
  the kernels that config adds compile).

``--wheel DIST/flexarm-*.whl`` (built by ``make wheel``: it ships the compiled kernels of every
built-in config) measures what a fresh install pays instead: the wheel installed into a fresh
venv (:mod:`benchmarks._wheel`), each case's first run with an empty user cache
(``XDG_CACHE_HOME``; the shipped kernels are copied in), and, for reference, the first runs of
``--cold`` cases with an empty ``NUMBA_CACHE_DIR`` (the shipped kernels unused: every kernel
compiles), all from a working folder outside the checkout.

Baselines measured in the same run: a process that only imports the libraries a run loads
(numpy, scipy, numba, pinocchio, hydra, h5py), and ``python -c "import roboticstoolbox"`` when
the bench extra installed it. The compile count and time of each run come from its own
"compiled N numba kernels in T s" line; CPU seconds (user + system of the process) are the
figure to compare on a busy machine (a compile is single-threaded, so an idle machine's wall
time is close to them). Goal (issue 20): default job's first run ≤ 30 s and any other config's
≤ 60 s on 2 cores; the table's verdict column compares CPU seconds with the goal.

Usage: ``python -m benchmarks.bench_startup [--quick] [--start empty|default]
[--cases default,urdf,...] [--wheel WHEEL [--cold default,urdf]]`` (quick: one run per case,
the plugin cases on the kinematics stages only).
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from ._util import print_table, write_results
from ._wheel import clean_env, install_wheel

ROOT = Path(__file__).resolve().parents[1]
IMPORTS = "import numpy, scipy, numba, pinocchio, hydra, h5py"
COMPILED = re.compile(r"compiled (\d+) numba kernels in (\d+) s")

#: first runs of other configs: name → overrides
OTHER_CONFIGS: dict[str, tuple[str, ...]] = {
    "urdf": ("robot=urdf",),
    "puma560 stepped_shaft": ("robot=puma560", "task=stepped_shaft"),
    "ik.restarts=0": ("ik.restarts=0",),
    "ik.time_budget_s=0.5": ("ik.time_budget_s=0.5",),
    "ik=lsm": ("ik=lsm",),
    "ik=complex": ("ik=complex",),
    **{f"rates={r}": (f"rates={r}",) for r in ("sla", "simplex", "karmarkar", "lsm", "complex")},
}
GOAL_DEFAULT_S, GOAL_OTHER_S = 30.0, 60.0


def _env(cache: Path) -> dict[str, str]:
    """This checkout's flexarm with the numba cache ``cache``."""
    path = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH", "")]))
    return {**os.environ, "NUMBA_CACHE_DIR": str(cache), "PYTHONPATH": path}


CPU_S: list[float] = []  # CPU seconds (user + system) of each timed process and its children


def timed(args: list[str], cache: Path | dict[str, str], cwd: Path, check: bool = True
          ) -> tuple[float, str, int]:
    """Wall seconds of one process, its stderr and exit code (raises on failure if ``check``;
    flexarm's exit code 3, a partial result, counts as a run); its CPU seconds are appended to
    :data:`CPU_S` (on a busy machine the CPU time is the figure an idle one would show).
    ``cache``: the ``NUMBA_CACHE_DIR`` of a checkout run, or the whole environment."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    env = cache if isinstance(cache, dict) else _env(cache)
    res = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True,
                         timeout=3600, stdin=subprocess.DEVNULL)
    elapsed = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    CPU_S.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    if check and res.returncode not in (0, 3):
        raise RuntimeError(f"{' '.join(args)} failed ({res.returncode}):\n{res.stderr[-2000:]}")
    return elapsed, res.stderr, res.returncode


def job(tmp: Path, tag: str, *overrides: str, python: str = sys.executable) -> list[str]:
    return [python, "-m", "flexarm.pipeline.cli", f"hydra.run.dir={tmp / tag}",
            "progress=false", *overrides]


def compiled(err: str) -> tuple[int, float]:
    """(kernels, seconds) of a run's compile summary line; (0, 0) when nothing compiled."""
    hit = COMPILED.search(err)
    return (int(hit.group(1)), float(hit.group(2))) if hit else (0, 0.0)


def _cpu(n: int = 1) -> str:
    """Median CPU seconds of the last ``n`` timed processes."""
    return f"{statistics.median(CPU_S[-n:]):.1f} s"


def _rtb_import(tmp: Path, repeats: int, python: str = sys.executable,
                env: dict[str, str] | None = None) -> float | None:
    probe = subprocess.run([python, "-c", "import roboticstoolbox"], capture_output=True, env=env)
    if probe.returncode != 0:
        return None
    return statistics.median(timed([python, "-c", "import roboticstoolbox"],
                                   env or tmp / "nb-rtb", tmp)[0] for _ in range(repeats))


def _verdict(cpu_s: float, goal_s: float) -> str:
    return f"≤ {goal_s:.0f} s: {'met' if cpu_s <= goal_s else 'missed'}"


def _label(overrides: tuple[str, ...]) -> str:
    return " ".join(overrides) or "default job"


def wheel_runs(wheel: Path, cases: dict[str, tuple[str, ...]], cold: list[str], quick: bool,
               n_floor: int, tmp: Path, add, results: dict) -> None:
    """The rows of ``--wheel``: ``wheel`` installed into a fresh venv; the baselines, each
    case's first run on an empty user cache (shipped kernels), then the ``cold`` cases with an
    empty ``NUMBA_CACHE_DIR`` (every kernel compiles)."""
    venv, work = tmp / "venv", tmp / "work"
    install_wheel(wheel, venv)
    work.mkdir()
    python = str(venv / "bin" / "python")
    base = clean_env(XDG_CACHE_HOME=str(tmp / "xdg-base"))
    floor = statistics.median(timed([python, "-c", IMPORTS], base, work)[0] for _ in range(n_floor))
    add(["imports only (baseline)", f"{floor:.1f} s", _cpu(n_floor), "", ""])
    rtb = _rtb_import(tmp, n_floor, python, base)
    add(["python -c 'import roboticstoolbox'", "not installed" if rtb is None else f"{rtb:.1f} s",
         "" if rtb is None else _cpu(n_floor), "", ""])
    results.update(wheel=str(wheel), wheel_mb=wheel.stat().st_size / 1e6, imports_s=floor,
                   rtb_import_s=rtb)

    def first_run(tag: str, what: str, overrides: tuple[str, ...], env: dict[str, str]) -> None:
        extra = ("stages=[task,kinematics]",) if quick and overrides[:1] and \
            overrides[0].startswith(("ik", "rates")) else ()
        folder = re.sub(r"[^\w.-]+", "-", tag)  # a Hydra override value: no spaces, =, commas
        seconds, err, code = timed(job(work, folder, *overrides, *extra, python=python), env,
                                   work, check=False)
        k, s = compiled(err)
        goal = GOAL_OTHER_S if overrides else GOAL_DEFAULT_S
        status = "" if code in (0, 3) else f" (exit {code})"
        if status:
            print(err[-2000:], file=sys.stderr)
        add([f"{what} {_label(overrides + extra)}", f"{seconds:.1f} s{status}", _cpu(),
             _verdict(CPU_S[-1], goal), f"{k} kernels, {s:.0f} s"])
        results[tag] = {"overrides": list(overrides + extra), "wall_s": seconds,
                             "cpu_s": CPU_S[-1], "kernels": k, "compile_s": s, "exit": code}

    for i, (case, overrides) in enumerate(cases.items()):
        env = clean_env(XDG_CACHE_HOME=str(tmp / f"xdg-{i}"))
        first_run(f"wheel {case}", "wheel, empty user cache: first", overrides, env)
        if case == "default":
            first_run("wheel default, second run", "wheel, second run:", overrides, env)
    for case in cold:
        env = clean_env(XDG_CACHE_HOME=str(tmp / f"xdg-cold-{case}"),
                        NUMBA_CACHE_DIR=str(tmp / f"nb-cold-{case}"))
        first_run(f"cold {case}", "no shipped kernels (empty NUMBA_CACHE_DIR): first",
                  cases.get(case, OTHER_CONFIGS.get(case, ())), env)


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="one run per case")
    ap.add_argument("--start", choices=("empty", "default"), default="empty",
                    help="cache of the other configs' first runs: empty, or the default job's")
    ap.add_argument("--cases", default="",
                    help="comma-separated subset of: default, warmup, " + ", ".join(OTHER_CONFIGS))
    ap.add_argument("--wheel", type=Path, default=None,
                    help="measure this wheel (make wheel) installed into a fresh venv instead")
    ap.add_argument("--cold", default="default,urdf",
                    help="with --wheel: the cases also run without shipped kernels (reference)")
    args = ap.parse_args(argv)
    quick = args.quick
    wanted = set(filter(None, args.cases.split(","))) or {"default", "warmup", *OTHER_CONFIGS}
    unknown = wanted - {"default", "warmup", *OTHER_CONFIGS}
    if unknown:
        ap.error(f"unknown case(s) {sorted(unknown)}")
    n_cold, n_warm, n_floor = (1, 2, 3) if quick else (2, 3, 5)
    rows, results = [], {"quick": quick, "start": args.start}

    def add(row: list[str]) -> None:
        rows.append(row)
        print(" | ".join(row), flush=True)  # as it goes: a case can take minutes

    if args.wheel is not None:
        cases = {c: o for c, o in {"default": (), **OTHER_CONFIGS}.items() if c in wanted}
        cold = [c for c in filter(None, args.cold.split(",")) if c in cases]
        with tempfile.TemporaryDirectory(prefix="flexarm-startup-wheel-") as name:
            wheel_runs(args.wheel.resolve(), cases, cold, quick, n_floor, Path(name), add, results)
        load = os.getloadavg()
        print_table(f"First runs of an installed wheel ({args.wheel.name}, "
                    f"{results['wheel_mb']:.1f} MB; fresh venv, empty user cache; load average "
                    f"{load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f})",
                    ["process", "wall", "CPU", "goal (CPU)", "compiled"], rows)
        results.update(cpu_s=CPU_S, load_average=load)
        print(f"written {write_results('startup_wheel', results)}")
        return

    with tempfile.TemporaryDirectory(prefix="flexarm-startup-") as name:
        tmp = Path(name)
        floor = statistics.median(timed([sys.executable, "-c", IMPORTS], tmp / "nb0", tmp)[0]
                                  for _ in range(n_floor))
        add(["imports only (baseline)", f"{floor:.1f} s", _cpu(n_floor), "", ""])
        results["imports_s"] = floor
        rtb = _rtb_import(tmp, n_floor)
        add(["python -c 'import roboticstoolbox'",
             "not installed" if rtb is None else f"{rtb:.1f} s",
             "" if rtb is None else _cpu(n_floor), "", ""])
        results["rtb_import_s"] = rtb
        # the default job on an empty cache; its cache is the start of the other cases
        cold, counts, comp, cpu = [], [], [], []
        for i in range(n_cold):
            seconds, err, _ = timed(job(tmp, f"cold{i}"), tmp / f"nb-cold{i}", tmp)
            assert "compiling numba kernels" in err, "the cold run gave no notice"
            cold.append(seconds)
            cpu.append(CPU_S[-1])
            k, s = compiled(err)
            counts.append(k)
            comp.append(s)
        base = tmp / "nb-cold0"
        add(["default job, empty cache", f"{statistics.median(cold):.0f} s", _cpu(n_cold),
             _verdict(statistics.median(cpu), GOAL_DEFAULT_S),
             f"{statistics.median(counts):.0f} kernels, {statistics.median(comp):.0f} s"])
        results.update(cold_s=cold, cold_cpu_s=cpu, kernels_compiled=counts, compile_s=comp)
        warm = []
        for i in range(n_warm):
            seconds, err, _ = timed(job(tmp, f"warm{i}"), base, tmp)
            assert "compiling" not in err, "a warm run compiled kernels"
            warm.append(seconds)
        add(["default job, warm", f"{statistics.median(warm):.1f} s", _cpu(n_warm), "", ""])
        results["warm_s"] = warm
        if "warmup" in wanted:
            cache = tmp / "nb-warmup"
            t_up = timed([sys.executable, "-m", "flexarm.pipeline.warmup", "--jobs", "2"],
                         cache, tmp)[0]
            add(["warm-up (2 processes), empty cache", f"{t_up:.0f} s", _cpu(), "", ""])
            seconds, err, _ = timed(job(tmp, "after-warmup"), cache, tmp)
            add(["default job after the warm-up", f"{seconds:.1f} s", _cpu(),
                 _verdict(CPU_S[-1], GOAL_DEFAULT_S), "{} kernels, {:.0f} s".format(*compiled(err))])
            results.update(warmup_s=t_up, after_warmup_s=seconds)
        after = "after the default job" if args.start == "default" else "on an empty cache"
        for case, overrides in OTHER_CONFIGS.items():
            if case not in wanted:
                continue
            cache = tmp / f"nb-{len(results)}"
            if args.start == "default":
                shutil.copytree(base, cache)
            extra = ("stages=[task,kinematics]",) if quick and case.startswith(("ik", "rates")) else ()
            seconds, err, code = timed(job(tmp, f"case{len(results)}", *overrides, *extra),
                                       cache, tmp, check=False)
            k, s = compiled(err)
            status = "" if code in (0, 3) else f" (exit {code})"
            add([f"first {' '.join(overrides + extra)} {after}", f"{seconds:.0f} s{status}",
                 _cpu(), _verdict(CPU_S[-1], GOAL_OTHER_S), f"{k} kernels, {s:.0f} s"])
            results[case] = {"wall_s": seconds, "cpu_s": CPU_S[-1], "kernels": k,
                             "compile_s": s, "exit": code}
    print_table(f"First runs of `flexarm` (fresh NUMBA_CACHE_DIR; medians; other configs "
                f"{after})", ["process", "wall", "CPU", "goal (CPU)", "compiled"], rows)
    results["cpu_s"] = CPU_S
    path = write_results("startup", results)
    print(f"written {path}")


if __name__ == "__main__":
    main()
