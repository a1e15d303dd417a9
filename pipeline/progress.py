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
