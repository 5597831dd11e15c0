"""The ``Derivation`` type: one numbered item of the notes tied to its code, cases, oracles and fast path."""

from __future__ import annotations

import importlib
import re
from dataclasses import dataclass, field
from typing import Any, Callable, Literal, Sequence

Status = Literal["implemented", "planned", "not computational"]
STATUSES: tuple[str, ...] = ("implemented", "planned", "not computational")

_ID = re.compile(r"^(def|thm)-\d+\.\d+\.\d+$|^sec-\d+(\.\d+)+(-[a-z0-9]+)+$")


@dataclass(frozen=True)
class Tolerance:
    """Pass when every |got − expected| ≤ ``value`` · max(1, |expected|) (mixed absolute/relative error).

    ``reason`` says in one line why this much error is expected (float64 rounding, float32 fast path, quadrature
    accuracy, Monte Carlo standard error, ...).
    """

    value: float
    reason: str

    def __post_init__(self):
        if not self.value > 0:
            raise ValueError(f"Tolerance.value: expected a positive number, got {self.value}")
        if not self.reason.strip():
            raise ValueError("Tolerance.reason: a tolerance needs a one-line justification")


@dataclass(frozen=True)
class Case:
    """One input of a derivation.

    ``inputs`` are the keyword arguments of the reference function. ``data`` is whatever an oracle needs to
    recompute the answer independently (e.g. the curve as coefficients it can turn into sympy). ``undefined`` marks
    an edge case where the quantity does not exist: the reference must raise ``ValueError`` and an implementation
    under test passes by raising ``ValueError`` or returning non-finite values.
    """

    name: str
    inputs: dict[str, Any]
    data: Any = None
    undefined: bool = False


@dataclass(frozen=True)
class Oracle:
    """An independent implementation: ``function(case)`` returns the reference's output shape and conventions.

    ``requires`` are the importable modules it needs (missing → the run is *skipped*, never passed); ``needs``,
    when given, reports anything else it needs that is absent (an isolated environment). ``isolate``
    runs it in a child process, for native libraries known to abort or segfault the interpreter. ``domain``, when
    given, says which cases the oracle can answer (a library's documented limits); the others are not run for it.
    """

    name: str
    function: Callable[[Case], Any]
    tolerance: Tolerance
    requires: tuple[str, ...] = ()
    isolate: bool = False
    domain: Callable[[Case], bool] | None = None
    needs: Callable[[], str | None] | None = None

    def missing(self) -> str | None:
        """The first required module that cannot be imported, or None."""
        for module in self.requires:
            try:
                importlib.import_module(module)
            except ImportError:
                return module
        return None

    def unavailable(self) -> str | None:
        """Why the oracle cannot run here (a module not installed, or what ``needs`` reports), or None."""
        module = self.missing()
        if module:
            return f"{module} is not installed (pip install 'fgraphics[oracles]')"
        return self.needs() if self.needs is not None else None


@dataclass(frozen=True)
class Derivation:
    """One item of the notes (a numbered Definition or Theorem, or an unnumbered derivation of a section).

    Parameters
    ----------
    id : ``def-1.1.3``, ``thm-1.4.2`` or ``sec-1.6.1-cotangent-laplacian``.
    notes : how the notes name it ("Definition 1.1.3", "§1.6.1").
    title : short title.
    status : ``implemented``, ``planned`` or ``not computational``.
    reference : the reference function, called as ``reference(**case.inputs)``.
    functions : dotted names of every public function implementing the item (the reference first).
    cases : ``cases(seed) -> list[Case]``, deterministic, edge cases included.
    tolerance : comparison of the fast path and of a subject with the reference.
    fast : the drjit fast path, same signature as the reference.
    fast_tolerance : comparison of the fast path (its own reason: float32, different operation order...).
    oracles : independent implementations.
    reason : for ``not computational`` (and ``planned``): why, or which issue builds it.
    """

    id: str
    notes: str
    title: str
    status: Status = "planned"
    reference: Callable | None = None
    functions: tuple[str, ...] = ()
    cases: Callable[[int], Sequence[Case]] | None = None
    tolerance: Tolerance | None = None
    fast: Callable | None = None
    fast_tolerance: Tolerance | None = None
    oracles: tuple[Oracle, ...] = field(default_factory=tuple)
    reason: str = ""

    def __post_init__(self):
        if not _ID.match(self.id):
            raise ValueError(f"Derivation.id: expected def-X.Y.Z, thm-X.Y.Z or sec-X.Y[.Z]-slug, got {self.id!r}")
        if self.status not in STATUSES:
            raise ValueError(f"Derivation.status: expected one of {STATUSES}, got {self.status!r}")
        if self.status == "implemented":
            missing = [n for n in ("reference", "cases", "tolerance") if getattr(self, n) is None]
            if missing:
                raise ValueError(f"{self.id}: an implemented derivation needs {', '.join(missing)}")
            if self.fast is not None and self.fast_tolerance is None:
                raise ValueError(f"{self.id}: a fast path needs its own fast_tolerance")
        elif not self.reason:
            raise ValueError(f"{self.id}: a {self.status} item needs a reason")

    @property
    def function_names(self) -> tuple[str, ...]:
        if self.functions:
            return self.functions
        if self.reference is not None:
            return (f"{self.reference.__module__}.{self.reference.__qualname__}",)
        return ()


def planned(id: str, notes: str, title: str, reason: str) -> Derivation:
    """An item not built yet; ``reason`` names where it will be built."""
    return Derivation(id=id, notes=notes, title=title, status="planned", reason=reason)


def not_computational(id: str, notes: str, title: str, reason: str) -> Derivation:
    """A pure definition with nothing to compute; ``reason`` says why."""
    return Derivation(id=id, notes=notes, title=title, status="not computational", reason=reason)
