"""The rows of a conformance report: :class:`Result` (the JSON contract's fields), the kinds of row, and
:func:`row`, the row of a statistical judgement (shared by the estimator and the image judges)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from ..registry import Derivation

#: the ``against`` of a fast path's row, a subject's and a mutant's
FAST = "fgraphics.fast"
SUBJECT = "subject"
MUTANT = "mutant"
#: What a row compares the reference with, and how the summary names it: ``oracle`` (an independent
#: implementation — another library, or a closed form or quadrature written without fgraphics code), ``in-house``
#: (a second route that runs some fgraphics code), ``fast`` (our fast path), ``subject`` (a user's function),
#: ``mutant`` (a wrong version of the reference, which must fail).
KINDS: dict[str, str] = {"oracle": "independent oracle", "in-house": "in-house", "fast": "fast path",
                         "subject": "subject", "mutant": "mutant"}


@dataclass
class Result:
    """One row of the conformance report (the JSON contract's fields, in order)."""

    id: str
    notes: str
    title: str
    against: str
    status: str  # pass | fail | skipped | error
    cases: int
    max_error: float | None
    tolerance: float | None
    seconds: float
    detail: str = ""
    counterexample: dict[str, str] | None = field(default=None, repr=False)
    kind: str = "oracle"  # oracle | in-house | fast | subject | mutant (KINDS)
    undefined_answered: int = 0  # a subject's answers on cases where the quantity is undefined
    #: the source mutants' row: {"total", "killed", "survived": [keys], "equivalent": [keys], "sampled"}
    source_mutants: dict[str, Any] | None = field(default=None, repr=False)

    def as_json(self) -> dict[str, Any]:
        keys = ("id", "notes", "title", "against", "status", "cases", "max_error", "tolerance", "seconds", "detail",
                "kind")
        row = {k: getattr(self, k) for k in keys}
        if self.kind == SUBJECT:
            row["undefined_answered"] = self.undefined_answered
        if self.source_mutants is not None:
            row["source_mutants"] = self.source_mutants
        if row["max_error"] is not None and not np.isfinite(row["max_error"]):
            row["max_error"] = None  # JSON has no infinity: a shape mismatch; the detail says which
        return row


def row(d: Derivation, name: str, kind: str, cases, failures, answered_undefined, worst: float, alpha: float,
        start: float, method: str, inputs: Callable, expected: Callable):
    """The result row of a statistical judgement: *fail* with the first failing case (its ``inputs(case)`` and
    ``expected(case)`` described), else *pass*; answers where the reference refuses are reported apart."""
    base = dict(id=d.id, notes=d.notes, title=d.title, against=name, cases=len(cases), max_error=worst,
                tolerance=alpha, seconds=round(time.perf_counter() - start, 6), kind=kind,
                undefined_answered=len(answered_undefined))
    extra = (f"; answers where the reference refuses: {len(answered_undefined)} case(s) — not judged without "
             f"--strict" if answered_undefined else "")
    if failures:
        case, why = failures[0]
        counter = {"case": case.name, "input": inputs(case), "expected": expected(case), "got": why, "why": why,
                   "error": "–", "tolerance": f"p ≥ {alpha:.2g}"}
        return Result(status="fail", detail=f"{len(failures)} of {len(cases)} case(s) failed; first: {case.name} — "
                      f"{why}{extra}; {method}", counterexample=counter, **base)
    return Result(status="pass", detail=method + extra, **base)
