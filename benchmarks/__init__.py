"""fgraphics benchmarks: ``python -m benchmarks [--only NAME ...] [--json F] [--runs N]``.

Each benchmark times our implementations and its anchor in one process: one warm-up call each, then ``runs``
rounds in which the implementations alternate (each round starting with the next one), so drift of the machine
affects all alike — in each round an implementation first runs once untimed, so that none is timed in what its
predecessor left behind, then ``repeats`` times back to back (default 1; the round's time is their median); the
median over the rounds is quoted and ratios are taken against the anchor measured in the same run. A benchmark
with an ``agreement`` compares each of our warm-up outputs with the anchor's and records the difference
(``agreement``); one beyond its tolerance makes ``python -m benchmarks`` exit with status 1.
Performance is shown here, never asserted in tests. A benchmark with ``memory=True`` also records, per
implementation, the peak resident memory one call adds (``peak_memory_bytes``; see
:func:`benchmarks._memory.peak_bytes`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable


@dataclass(frozen=True)
class Implementation:
    name: str  # "fgraphics", "fgraphics.fast", or the anchor's package name
    role: str  # "ours" or "anchor"
    run: Callable[..., Any]
    available: Callable[[], tuple[bool, str]] = lambda: (True, "")
    # for an implementation that runs in another process (an isolated environment): the seconds of one call,
    # measured inside that process, so that the start of the process is not what gets timed
    timed: Callable[..., float] | None = None


@dataclass(frozen=True)
class Benchmark:
    name: str
    size: int
    setup: Callable[[], tuple]
    implementations: tuple[Implementation, ...] = field(default_factory=tuple)
    description: str = ""
    available: Callable[[], tuple[bool, str]] = lambda: (True, "")  # the data its setup needs
    memory: bool = False  # also record each implementation's peak memory (``peak_memory_bytes``)
    # back-to-back calls per round; more than 1 where the anchor is timed that way inside its own process
    repeats: int = 1
    # where ours and the anchor compute the same thing: (our output, the anchor's output, setup's args) → their
    # difference, which must stay within ``agreement_tolerance`` (a faster answer that differs is not a win)
    agreement: Callable[[Any, Any, tuple], float] | None = None
    agreement_tolerance: float = 0.0


def requires(module: str) -> Callable[[], tuple[bool, str]]:
    """An ``Implementation.available`` check: whether ``module`` imports, and why not."""

    def check() -> tuple[bool, str]:
        try:
            __import__(module)
        except ImportError:
            return False, f"{module} is not installed"
        return True, ""

    return check
