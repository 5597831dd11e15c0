"""Is an oracle independent? Trace every Python call it makes and list the fgraphics code among them.

An ``oracle`` row is evidence only if the oracle never runs the code under test. :func:`fgraphics_code_run`
records, with ``sys.setprofile``, each function entered while the oracle answers a case whose source file lies
in the fgraphics package but outside ``fgraphics/oracles`` (the oracles themselves) and ``fgraphics/registry``
(the case data, the registry's own closed forms — their calls into reference modules are still recorded).
"""

from __future__ import annotations

import os
import sys
from collections import Counter
from typing import Callable, Sequence

import fgraphics

ROOT = os.path.dirname(os.path.abspath(fgraphics.__file__))
ALLOWED = tuple(os.path.join(ROOT, folder) + os.sep for folder in ("oracles", "registry"))


def fgraphics_code_run(function: Callable, cases: Sequence) -> Counter:
    """``"module/path.py:function" → calls`` of fgraphics code outside the allowed folders while ``function(case)``
    runs for every case (what it raises is ignored: only what ran counts)."""
    seen: Counter = Counter()

    def profile(frame, event, arg):
        if event == "call":
            path = frame.f_code.co_filename
            if path.startswith(ROOT) and not path.startswith(ALLOWED):
                seen[f"{os.path.relpath(path, ROOT)}:{frame.f_code.co_name}"] += 1

    previous = sys.getprofile()
    sys.setprofile(profile)
    try:
        for case in cases:
            try:
                function(case)
            except Exception:  # noqa: BLE001,S112 - an oracle's failure is the conformance run's business
                continue
    finally:
        sys.setprofile(previous)
    return seen
