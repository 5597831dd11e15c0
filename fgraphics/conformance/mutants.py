"""Mutation testing of the checker: wrong versions of the reference, run as subjects, that must all fail.

A conformance verdict is evidence only if a wrong answer would fail it. Each standard mutant turns the
reference's own answers on a derivation's cases into a wrong answer of a kind students (and the notes) produce:

=============== ===========================================================================================
``scaled``       every output × (1 + δ), δ = 4 × the item's tolerance (an absolute tolerance: + 4 × it)
``sign``         every output negated
``zeros``        every output 0
``constant``     every output 1
``component``    one entry of one output moved by 4 × the tolerance at that output's scale
``permuted``     the components of every vector output rotated by one place, square matrices transposed,
                 and outputs of the same shape swapped
``neighbour``    the right formula on the wrong input: each case answered with the next case's answer
=============== ===========================================================================================

A mutant that changes no answer on any case beyond rounding (``zeros`` where every answer is 0) is *not
applicable* and is not counted — except ``neighbour`` when the cases have answers of one shape that are all the
same: then the cases themselves cannot tell a right formula on the wrong input, and that counts as a survivor
(``neighbour`` is not applicable only where no two cases' answers have one shape). A mutant that survives (passes) means the item's cases or tolerance cannot tell that wrong answer from
the right one: the registry must then say, in ``Derivation.equivalent_mutants``, why the two are equivalent for
this item (a sign flip of a quantity defined only up to sign), or the cases must change.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np

from ..registry import Case, Tolerance
from .subject import Outcome


def map_leaves(value: Any, function: Callable[[np.ndarray], np.ndarray]) -> Any:
    """``value`` with every array/scalar leaf replaced by ``function(leaf as float64)``, keeping tuples,
    NamedTuples and dataclasses; None stays None."""
    if value is None:
        return None
    if isinstance(value, tuple) and hasattr(value, "_fields"):
        return type(value)(*(map_leaves(v, function) for v in value))
    if isinstance(value, (tuple, list)):
        return type(value)(map_leaves(v, function) for v in value)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        changes = {f.name: map_leaves(getattr(value, f.name), function) for f in dataclasses.fields(value)
                   if f.init}
        return dataclasses.replace(value, **changes)
    return function(np.array(value, dtype=np.float64))


def _leaf_list(value: Any) -> list[np.ndarray]:
    out: list[np.ndarray] = []
    map_leaves(value, lambda a: out.append(a) or a)
    return out


def _step(tolerance: Tolerance) -> float:
    return 4.0 * tolerance.value


def _scaled(value, tolerance):
    if tolerance.measure == "absolute":
        return map_leaves(value, lambda a: a + _step(tolerance))
    return map_leaves(value, lambda a: a * (1.0 + _step(tolerance)))


def _component(value, tolerance):
    """The largest-magnitude entry of the first non-empty output moved by 4 × tolerance at its scale."""
    done = [False]
    scale = max((float(np.max(np.abs(a[np.isfinite(a)]), initial=0.0)) for a in _leaf_list(value)), default=0.0)

    def move(a):
        if done[0] or a.size == 0 or not np.any(np.isfinite(a)):
            return a
        done[0] = True
        out = a.copy().reshape(-1)
        k = int(np.argmax(np.where(np.isfinite(out), np.abs(out), -1.0)))
        size = 1.0 if tolerance.measure == "absolute" else max(abs(out[k]), tolerance.floor * scale) or 1.0
        out[k] += _step(tolerance) * size
        return out.reshape(a.shape)

    return map_leaves(value, move)


#: Trailing axes of at most this many entries are components (a vector, quaternion, dual quaternion, matrix);
#: longer ones are batches, whose order a permutation mutant leaves alone.
COMPONENTS = 8


def _permuted(value, tolerance):
    def permute(a):
        if a.ndim >= 2 and a.shape[-1] == a.shape[-2] and 2 <= a.shape[-1] <= COMPONENTS:
            return np.swapaxes(a, -1, -2)
        if a.ndim >= 1 and 2 <= a.shape[-1] <= COMPONENTS:
            return np.roll(a, 1, axis=-1)
        return a

    out = map_leaves(value, permute)
    if isinstance(out, tuple) and not hasattr(out, "_fields") and len(out) >= 2:
        shapes = [np.shape(x) for x in out]
        for i in range(len(out)):
            for j in range(i + 1, len(out)):
                if shapes[i] == shapes[j] and not isinstance(out[i], tuple):
                    items = list(out)
                    items[i], items[j] = items[j], items[i]
                    return tuple(items)
    return out


@dataclass(frozen=True)
class Mutant:
    """A wrong implementation derived from the reference's answers: ``wrong(value, tolerance)`` for one case, or
    ``across(cases, expected)`` when the wrong answer comes from other cases."""

    name: str
    description: str
    wrong: Callable[[Any, Tolerance], Any] | None = None

    def outcomes(self, cases: Sequence[Case], expected: Sequence[Outcome], tolerance: Tolerance) -> list[Outcome]:
        """The mutant's outcome on every case (the reference's where the reference raised)."""
        if self.name == "neighbour":
            return _neighbours(cases, expected)
        return [e if e.error is not None else Outcome(value=self.wrong(e.value, tolerance)) for e in expected]


def _neighbours(cases: Sequence[Case], expected: Sequence[Outcome]) -> list[Outcome]:
    """Each defined case answered with the next defined case's answer of the same shape (cyclically)."""
    defined = [i for i, (c, e) in enumerate(zip(cases, expected)) if e.error is None and not c.undefined]
    out = list(expected)
    for k, i in enumerate(defined):
        shape = [np.shape(a) for a in _leaf_list(expected[i].value)]
        for j in defined[k + 1:] + defined[:k]:
            if [np.shape(a) for a in _leaf_list(expected[j].value)] == shape:
                out[i] = expected[j]
                break
    return out


MUTANTS: tuple[Mutant, ...] = (
    Mutant("scaled", "every output × (1 + 4 × tolerance)", _scaled),
    Mutant("sign", "every output negated", lambda v, t: map_leaves(v, np.negative)),
    Mutant("zeros", "every output 0", lambda v, t: map_leaves(v, np.zeros_like)),
    Mutant("constant", "every output 1", lambda v, t: map_leaves(v, np.ones_like)),
    Mutant("component", "one entry moved by 4 × tolerance", _component),
    Mutant("permuted", "components rotated, matrices transposed, outputs swapped", _permuted),
    Mutant("neighbour", "the next case's answer (right formula, wrong input)"),
)


#: A mutant whose answers are within this relative distance of the reference's on every case (64 ulps) gives the
#: same answers: it is not applicable there, and not counted.
SAME = 64 * np.finfo(np.float64).eps


def changes_anything(mutated: Sequence[Outcome], expected: Sequence[Outcome]) -> bool:
    """Whether a mutant's answers differ from the reference's by more than rounding (:data:`SAME`) on some case."""
    from .compare import scaled_error

    return any(e.error is None and not scaled_error(m.value, e.value) <= SAME for m, e in zip(mutated, expected))
