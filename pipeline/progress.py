"""Progress for long stages and numba's compile time.

- :func:`progress_bar`: a tqdm bar on stderr, driven by a plain ``callback(done, total)`` that
  long loops (IK over samples, Newmark steps, modal configurations) call;
- :data:`COMPILE_CLOCK`: the seconds this process spent in numba (compiling kernels, loading
  compiled ones from the cache), so that stage times can exclude them;
- :func:`compile_notice`: the message on a cold cache (the first run compiles the kernels).
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from tqdm import tqdm

ProgressCallback = Callable[[int, int], None]


@contextmanager
def progress_bar(description: str, enabled: bool = True) -> Iterator[ProgressCallback | None]:
    """Yield a ``callback(done, total)`` that drives a tqdm bar, or ``None`` when disabled or
    when stderr is not a terminal (logs then get the runner's per-stage lines instead)."""
    if not enabled or not sys.stderr.isatty():
        yield None
        return
    bar: tqdm | None = None

    def update(done: int, total: int) -> None:
        nonlocal bar
        if bar is None:
            bar = tqdm(total=total, desc=description, file=sys.stderr, leave=False,
                       mininterval=0.5, dynamic_ncols=True)
        bar.n = done
        bar.refresh() if done >= total else bar.update(0)

    try:
        yield update
    finally:
        if bar is not None:
            bar.close()


def throttled(callback: ProgressCallback | None, every: int | None = None,
              parts: int = 200) -> ProgressCallback | None:
    """``callback`` called at most ``parts`` times over a loop (every ``every`` steps, default
    ``total // parts``) and always at the end: what a tight loop (Newmark steps) calls each
    step at the cost of one integer comparison. None stays None."""
    if callback is None:
        return None
    state = {"next": 0}

    def update(done: int, total: int) -> None:
        if done >= state["next"] or done >= total:
            state["next"] = done + (every or max(1, total // parts))
            callback(done, total)

    return update


class CompileClock:
    """Seconds this process spent inside numba's compiler lock since :meth:`reset`: compiling
    kernels (``numba:compile`` events) and loading compiled ones from the on-disk cache (which
    takes the same lock). Outermost acquisitions only (nested compiles are not counted twice);
    one process-wide instance, :data:`COMPILE_CLOCK`, listening from its first use.

    The runner reads it around each stage: ``stage time = wall − numba time``, and the run's
    total goes to ``/timing`` as ``compile_s``.
    """

    def __init__(self) -> None:
        self._lock_s = 0.0
        self._compile_s = 0.0
        self._installed = False

    def install(self) -> CompileClock:
        """Start listening (idempotent); returns self."""
        if self._installed:
            return self
        import time

        from numba.core import event

        clock = self

        class _Outermost(event.Listener):
            def __init__(self, field: str) -> None:
                self.field, self.depth, self.t0 = field, 0, 0.0

            def on_start(self, ev: event.Event) -> None:
                if self.depth == 0:
                    self.t0 = time.perf_counter()
                self.depth += 1

            def on_end(self, ev: event.Event) -> None:
                self.depth -= 1
                if self.depth == 0:
                    setattr(clock, self.field,
                            getattr(clock, self.field) + time.perf_counter() - self.t0)

        event.register("numba:compiler_lock", _Outermost("_lock_s"))
        event.register("numba:compile", _Outermost("_compile_s"))
        self._installed = True
        return self

    def reset(self) -> None:
        """Zero both totals (start of a run) and make sure the clock listens."""
        self.install()
        self._lock_s = self._compile_s = 0.0

    def seconds(self) -> float:
        """Seconds in numba since :meth:`reset` (compiling and loading cached kernels)."""
        self.install()
        return self._lock_s

    def compile_seconds(self) -> float:
        """The part of :meth:`seconds` spent compiling (0 on a warm cache)."""
        self.install()
        return self._compile_s


#: the process-wide :class:`CompileClock`
COMPILE_CLOCK = CompileClock()


def numba_cache_location() -> str:
    """Where numba keeps flexarm's compiled kernels in this process (``NUMBA_CACHE_DIR``, the
    ``__pycache__`` folders beside the sources, or an installed wheel's user cache)."""
    from flexarm._kernel_cache import location

    return location()


#: what the compile notice promises (measured: benchmarks/bench_startup.py, 2-core Xeon)
EXPECTED_COMPILE = ("first run only: about 2 min on 2 cores for the default job, up to 1 min "
                    "more for another robot or plugin")


@contextmanager
def compile_notice(enabled: bool = True, stream=None, every_s: float = 10.0) -> Iterator[dict]:
    """Say so while numba compiles kernels inside the block (a cold cache: the first run).

    The first compilation prints one line (what is happening, that it happens once, where the
    cache lives); then a tqdm counter on a terminal, or a line every ``every_s`` seconds
    otherwise; at the end one summary line. Cached kernels load without any message. Yields a
    dict with ``count`` (flexarm kernels compiled; numba's own helpers compiled on the way are
    not counted) and ``seconds`` (wall time spent compiling, helpers included).
    """
    import time

    from numba.core import event

    stats: dict = {"count": 0, "seconds": 0.0}
    out = stream or sys.stderr
    if not enabled:
        yield stats
        return
    state: dict = {"bar": None, "start": None, "last": 0.0, "depth": 0, "t_outer": 0.0}

    class _Listener(event.Listener):
        def on_start(self, ev: event.Event) -> None:
            now = time.perf_counter()
            if state["start"] is None:
                state["start"] = state["last"] = now
                print(f"flexarm: compiling numba kernels ({EXPECTED_COMPILE}; cached in "
                      f"{numba_cache_location()}; `python -m flexarm.pipeline.warmup` or "
                      "`make install` compiles them ahead) …", file=out, flush=True)
                if getattr(out, "isatty", lambda: False)():
                    state["bar"] = tqdm(desc="compiling", unit=" kernels", file=out,
                                        leave=False, mininterval=0.5)
            if state["depth"] == 0:
                state["t_outer"] = now
            state["depth"] += 1
            func = getattr((ev.data or {}).get("dispatcher"), "py_func", None)
            name = getattr(func, "__qualname__", "?")
            if not str(getattr(func, "__module__", "")).startswith("flexarm"):
                return  # numba's own overloads compiled on the way: timed, not counted
            stats["count"] += 1
            if state["bar"] is not None:
                state["bar"].set_postfix_str(name, refresh=False)
                state["bar"].update(1)
            elif now - state["last"] >= every_s:
                state["last"] = now
                print(f"flexarm: … compiled {stats['count']} kernels in "
                      f"{now - state['start']:.0f} s (now: {name})", file=out, flush=True)

        def on_end(self, ev: event.Event) -> None:
            state["depth"] -= 1
            if state["depth"] == 0:
                stats["seconds"] += time.perf_counter() - state["t_outer"]

    listener = _Listener()
    event.register("numba:compile", listener)
    try:
        yield stats
    finally:
        event.unregister("numba:compile", listener)
        if state["bar"] is not None:
            state["bar"].close()
        if stats["count"]:
            print(f"flexarm: compiled {stats['count']} numba kernels in {stats['seconds']:.0f} s "
                  "(later runs load them from the cache)", file=out, flush=True)
