"""The real ``flexarm`` entry point (:func:`flexarm.pipeline.cli.main`) in forked processes: one
server process per test process imports flexarm once, then forks a child per run — its own
process (working directory, ``sys.argv``, stdout/stderr files, exit code, Hydra and logging
state), without paying the interpreter start and the imports (~2.3 CPU s of a 3.3 CPU s
``stages=[task]`` run) each time.

Not for tests about the process itself (signals, start-up, the console script, environment
variables read at import time such as numba's or BLAS's, ``PYTHONPATH``): those start a real
``flexarm`` process. Run as a script, this file is the server: one JSON request per line on
stdin, one JSON line per event on stdout (``{"pid": …}`` after the fork, ``{"code": …,
"cpu_s": …}`` when the child has ended: its exit code and CPU seconds, with its own children).
"""

from __future__ import annotations

import atexit
import json
import os
import select
import shutil
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

def _child(case: dict) -> None:
    """Run one case in the forked child and leave with its exit code (never returns)."""
    code = 99
    try:
        os.chdir(case["cwd"])
        for fd, name, flags in ((0, os.devnull, os.O_RDONLY),
                                (1, case["stdout"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC),
                                (2, case["stderr"], os.O_WRONLY | os.O_CREAT | os.O_TRUNC)):
            os.dup2(os.open(name, flags, 0o644), fd)
        os.environ.update(case.get("env") or {})
        sys.path[:0] = case.get("pythonpath") or []
        if case.get("setup"):
            exec(compile(case["setup"], "<setup>", "exec"), {})  # noqa: S102 — the test's own code
        from flexarm.pipeline import cli

        sys.argv = ["flexarm", *case["argv"]]
        try:
            cli.main()
            code = 0
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
        import atexit as _atexit
        import threading

        # what a normal interpreter exit runs, in its order: first the threading hooks and the
        # join of non-daemon threads (concurrent.futures / loky shut their executors down
        # there: without it a joblib sweep's workers never end), then atexit (log handlers, …)
        threading._shutdown()
        _atexit._run_exitfuncs()
    except BaseException:
        import traceback

        traceback.print_exc()
        code = 99
    finally:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)


def serve() -> None:
    """Import the entry point and its pipeline once, then fork one child per request line."""
    import flexarm.pipeline.cli  # noqa: F401  (import once, fork many)
    import flexarm.pipeline.plan  # noqa: F401
    import flexarm.pipeline.runner  # noqa: F401

    for line in sys.stdin:
        case = json.loads(line)
        pid = os.fork()
        if pid == 0:
            _child(case)
        print(json.dumps({"pid": pid}), flush=True)
        _, status, usage = os.wait4(pid, 0)
        print(json.dumps({"code": os.waitstatus_to_exitcode(status),
                          "cpu_s": usage.ru_utime + usage.ru_stime}), flush=True)


class ForkedCli:
    """A client of one server process, started on first use and stopped at exit."""

    def __init__(self) -> None:
        self._proc: subprocess.Popen | None = None
        self._tmp: Path | None = None
        self._runs = 0
        #: CPU seconds of every finished run (the server's children: not in this process's
        #: RUSAGE_CHILDREN until the server ends; tests/conftest.py's CPU records add it)
        self.cpu_s = 0.0

    def _server(self) -> subprocess.Popen:
        if self._tmp is None:
            self._tmp = Path(tempfile.mkdtemp(prefix="flexarm-forked-cli-"))
            atexit.register(self.close)
        if self._proc is None or self._proc.poll() is not None:
            self._proc = subprocess.Popen(
                [sys.executable, __file__], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                stderr=open(self._tmp / "server.log", "ab"), text=True)
        return self._proc

    def _event(self, proc: subprocess.Popen, key: str, timeout: float) -> dict:
        ready, _, _ = select.select([proc.stdout], [], [], timeout)
        line = proc.stdout.readline() if ready else ""
        if not line:
            log = (self._tmp / "server.log").read_text(errors="replace")[-3000:]
            raise RuntimeError(f"the forked-CLI server gave no {key!r} "
                               f"({'hang guard' if not ready else 'it ended'}): {log}")
        return json.loads(line)

    def run(self, argv: list[str], cwd: Path, *, stdout: Path | None = None,
            stderr: Path | None = None, env: dict[str, str] | None = None,
            pythonpath: list[str] | None = None, setup: str | None = None,
            timeout: float | None = None) -> subprocess.CompletedProcess:
        """Run ``flexarm *argv`` in a forked child from ``cwd``; stdout/stderr go to the given
        files (else private ones) and come back in the result, as ``subprocess.run`` gives
        them. ``env`` is added to the child's environment, ``pythonpath`` put first on its
        ``sys.path``, ``setup`` (Python source) executed before the entry point; ``timeout``
        (default ``HANG_GUARD_S``) is a hang guard only."""
        from .conftest import HANG_GUARD_S

        timeout = HANG_GUARD_S if timeout is None else timeout
        proc = self._server()
        self._runs += 1
        out = Path(stdout or self._tmp / f"{self._runs}.out")
        err = Path(stderr or self._tmp / f"{self._runs}.err")
        proc.stdin.write(json.dumps({"argv": list(argv), "cwd": str(cwd), "stdout": str(out),
                                     "stderr": str(err), "env": env, "pythonpath": pythonpath,
                                     "setup": setup}) + "\n")
        proc.stdin.flush()
        pid = self._event(proc, "pid", timeout)["pid"]
        try:
            ended = self._event(proc, "code", timeout)
        except RuntimeError:
            for victim in (pid, proc.pid):
                try:
                    os.kill(victim, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            raise
        self.cpu_s += ended["cpu_s"]
        result = subprocess.CompletedProcess(["flexarm", *argv], ended["code"], out.read_text(),
                                             err.read_text())
        if stdout is None:
            out.unlink()
        if stderr is None:
            err.unlink()
        return result

    def close(self) -> None:
        """Stop the server (it ends when its stdin closes)."""
        if self._proc is not None and self._proc.poll() is None:
            self._proc.stdin.close()
            try:
                self._proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                self._proc.kill()
        if self._tmp is not None:
            shutil.rmtree(self._tmp, ignore_errors=True)


#: the test process's one client (its server and folder are made on the first run)
FORKED = ForkedCli()


if __name__ == "__main__":
    sys.path.pop(0)   # this file's folder (tests/) is no package root
    serve()
