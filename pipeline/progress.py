"""Progress bars for long stages (tqdm on stderr), as a plain ``callback(done, total)``."""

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


def numba_cache_location() -> str:
    """Where numba keeps the compiled kernels of this process (``NUMBA_CACHE_DIR`` or the
    ``__pycache__`` folders beside the sources)."""
    from numba.core import config

    return config.CACHE_DIR or "the __pycache__ folders beside the flexarm sources"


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
                print("flexarm: compiling numba kernels (first run only, ~1 min on 2 cores; "
                      f"cached in {numba_cache_location()}) …", file=out, flush=True)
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
