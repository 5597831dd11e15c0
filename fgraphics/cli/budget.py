"""Work under a budget: a computation runs in a forked child process with a time limit and a memory limit, so that
no formula a person types can hang the command line or take the machine's memory.

A child is killed when its time is up (``BudgetExceeded``); its memory is capped with ``RLIMIT_AS`` (a
``MemoryError`` there becomes ``BudgetExceeded`` too). A ``ValueError`` raised in the child is raised again here
with its message (bad input); any other exception becomes :class:`InternalError`, carrying the child's traceback
for ``--debug``. Where ``fork`` does not exist the computation runs in this process, without a limit.
"""

from __future__ import annotations

import os
import pickle
import select
import signal
import sys
import time
import traceback
from typing import Any, Callable

__all__ = ["run", "BudgetExceeded", "InternalError", "MissingExtra", "MEMORY_BYTES"]

#: memory a child may add to what this process already maps
MEMORY_BYTES = 3 * 2**30


class BudgetExceeded(Exception):
    """The computation ran past its time or memory budget."""


class InternalError(Exception):
    """A bug in fgraphics (not in the input): the message and the traceback of where it happened."""

    def __init__(self, message: str, details: str = ""):
        super().__init__(message)
        self.details = details


class MissingExtra(Exception):
    """An optional dependency the command needs is not installed: the message names the extra to install."""


def _mapped_bytes() -> int:
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError):
        return 0


def _child(write_end: int, fn: Callable[[], Any]) -> None:
    try:
        import resource

        limit = _mapped_bytes() + MEMORY_BYTES
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    except (ImportError, ValueError, OSError):
        pass
    try:
        outcome = ("ok", fn())
    except ValueError as exc:
        outcome = ("input", str(exc))
    except MissingExtra as exc:
        outcome = ("extra", str(exc))
    except ImportError as exc:
        cause = exc.__cause__ if isinstance(exc.__cause__, ImportError) else None
        outcome = ("import", str(exc), exc.name or (cause.name if cause else "") or "", traceback.format_exc())
    except (MemoryError, RecursionError) as exc:
        outcome = ("budget", f"{type(exc).__name__}")
    except BaseException as exc:  # noqa: BLE001 — reported to the parent as an internal error
        outcome = ("internal", f"{type(exc).__name__}: {exc}", traceback.format_exc())
    try:
        data = pickle.dumps(outcome)
    except Exception as exc:  # noqa: BLE001
        data = pickle.dumps(("internal", f"unpicklable answer: {exc}", traceback.format_exc()))
    view = memoryview(data)
    while view:
        view = view[os.write(write_end, view):]
    os.close(write_end)


def run(fn: Callable[[], Any], seconds: float) -> Any:
    """``fn()`` in a child process, given ``seconds`` of wall time and :data:`MEMORY_BYTES` of extra memory.

    Returns what ``fn`` returns (it must pickle). Raises ``ValueError`` (the child's bad-input message),
    :class:`MissingExtra`, :class:`BudgetExceeded` or :class:`InternalError`.
    """
    if not hasattr(os, "fork"):  # pragma: no cover — not on the platforms we test
        return fn()
    sys.stdout.flush()
    sys.stderr.flush()
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: compute, report, and leave without running the parent's clean-up
        os.close(read_end)
        try:
            _child(write_end, fn)
        finally:
            os._exit(0)
    os.close(write_end)
    chunks, deadline = [], time.monotonic() + seconds
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                raise BudgetExceeded(f"more than {seconds:g} s")
            ready, _, _ = select.select([read_end], [], [], left)
            if not ready:
                continue
            chunk = os.read(read_end, 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
    finally:
        os.close(read_end)
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        os.waitpid(pid, 0)
    if not chunks:
        raise BudgetExceeded("the computation ran out of memory")
    outcome = pickle.loads(b"".join(chunks))
    kind = outcome[0]
    if kind == "ok":
        return outcome[1]
    if kind == "input":
        raise ValueError(outcome[1])
    if kind == "extra":
        raise MissingExtra(outcome[1])
    if kind == "import":
        raise ImportError(outcome[1], name=outcome[2])
    if kind == "budget":
        raise BudgetExceeded(f"more memory than allowed ({outcome[1]})")
    raise InternalError(outcome[1], outcome[2])
