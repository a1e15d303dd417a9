"""SIGINT / SIGTERM during a run: when they become exceptions, and the check long loops call.

:func:`interruptible` (entered by the runner around the stages) turns SIGINT into
KeyboardInterrupt and SIGTERM into :class:`Interrupted`, except while numba compiles a kernel: an
exception inside its code generator leaves half-built libraries behind (a later call fails with
"no compiled object yet", or hangs), so the signal is held back to the end of the outermost
compilation (a second one raises at once). A signal whose exception was swallowed by the code
that ran when it arrived (a finalizer's "Exception ignored") is still honoured:
:func:`check_interrupt` raises it, and long loops (Newmark steps, modal configurations) and
the runner after every stage call it. Outside a run it does nothing.
"""

from __future__ import annotations

import signal
import sys
from collections.abc import Iterator
from contextlib import contextmanager


class Interrupted(BaseException):
    """SIGTERM (or SIGINT, as KeyboardInterrupt) arrived while stages ran."""


class _State:
    def __init__(self) -> None:
        self.compiling = 0                  # depth of numba compilations in progress
        self.pending: str | None = None     # a signal held back until they end
        self.requested: str | None = None   # the first signal of this run


_state = _State()


def _error(name: str) -> BaseException:
    return KeyboardInterrupt(name) if name == "SIGINT" else Interrupted(name)


def requested() -> str | None:
    """The name of the first signal received in this run (``None``: none, or no run)."""
    return _state.requested


def check_interrupt() -> None:
    """Raise the interrupt of a signal received but not raised (held back or swallowed)."""
    if _state.requested is not None and _state.pending is None:
        raise _error(_state.requested)


def _handler(signum, frame) -> None:  # noqa: ARG001
    name = signal.Signals(signum).name
    if _state.compiling > 0 and _state.pending is None:
        _state.pending = _state.requested = _state.requested or name
        print(f"flexarm: {name} received — stopping once numba has finished compiling the "
              "current kernel (up to a minute on a cold cache); send it again to stop now.",
              file=sys.stderr, flush=True)
        return
    _state.requested = _state.requested or name
    _state.pending = None
    raise _error(name)


@contextmanager
def interruptible() -> Iterator[None]:
    """Install the handlers of SIGINT and SIGTERM for the block (main thread only; elsewhere
    the block runs unchanged; a signal ignored on entry stays ignored) and restore the previous
    ones after it."""
    from numba.core import event

    class _Compiling(event.Listener):
        def on_start(self, ev: event.Event) -> None:  # noqa: ARG002
            _state.compiling += 1

        def on_end(self, ev: event.Event) -> None:  # noqa: ARG002
            _state.compiling -= 1
            if _state.compiling == 0 and _state.pending is not None:
                name, _state.pending = _state.pending, None
                raise _error(name)

    # an ignored SIGINT (inherited by a background job of a script) stays ignored
    wanted = [sig for sig in (signal.SIGINT, signal.SIGTERM)
              if signal.getsignal(sig) is not signal.SIG_IGN]
    try:
        previous = {sig: signal.signal(sig, _handler) for sig in wanted}
    except ValueError:  # not the main thread (e.g. a joblib worker thread): leave as is
        yield
        return
    listener = _Compiling()
    event.register("numba:compile", listener)
    _state.__init__()
    try:
        yield
    finally:
        event.unregister("numba:compile", listener)
        for sig, old in previous.items():
            signal.signal(sig, old)
        _state.__init__()
