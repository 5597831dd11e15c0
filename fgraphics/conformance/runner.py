"""Run derivations × cases × (oracles, the fast path, or a user's subject) against the reference."""

from __future__ import annotations

import importlib
import multiprocessing
import signal
import time
import traceback
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Sequence

import numpy as np

from ..registry import Case, Derivation, Oracle, Tolerance
from .compare import UNDEFINED_EXCEPTIONS, describe, mixed_error, reports_undefined, shape_mismatch

FAST = "fgraphics.fast"
SUBJECT = "subject"
ISOLATED_TIMEOUT_S = 600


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

    def as_json(self) -> dict[str, Any]:
        keys = ("id", "notes", "title", "against", "status", "cases", "max_error", "tolerance", "seconds", "detail")
        row = {k: getattr(self, k) for k in keys}
        if row["max_error"] is not None and not np.isfinite(row["max_error"]):
            row["max_error"] = None  # JSON has no infinity: a shape mismatch; the detail says which
        return row


@dataclass(frozen=True)
class Outcome:
    """What an implementation did on one case: returned ``value``, or raised ``error`` (its text)."""

    value: Any = None
    error: BaseException | None = None


def _call(function: Callable, *args, **kwargs) -> Outcome:
    try:
        return Outcome(value=function(*args, **kwargs))
    except Exception as exc:  # noqa: BLE001 - the runner reports what the implementation raised
        return Outcome(error=exc)


def load_subject(spec: str) -> Callable:
    """``package.module:function`` → the function (``ValueError`` if it cannot be found)."""
    module_name, sep, attr = spec.partition(":")
    if not sep or not module_name or not attr:
        raise ValueError(f"--subject: expected package.module:function, got {spec!r}")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise ValueError(f"--subject: cannot import {module_name!r} ({exc})") from None
    function = module
    for part in attr.split("."):
        function = getattr(function, part, None)
        if function is None:
            raise ValueError(f"--subject: {module_name!r} has no attribute {attr!r}")
    if not callable(function):
        raise ValueError(f"--subject: {spec!r} is not callable")
    return function


def _isolated_child(function: Callable, cases: Sequence[Case], conn) -> None:
    conn.send([_call(function, case) for case in cases])
    conn.close()


def _run_isolated(function: Callable, cases: Sequence[Case]) -> list[Outcome] | str:
    """Run ``function(case)`` for every case in a child process; the outcomes, or why the child died."""
    ctx = multiprocessing.get_context("spawn")
    parent, child = ctx.Pipe(duplex=False)
    process = ctx.Process(target=_isolated_child, args=(function, list(cases), child), daemon=True)
    process.start()
    child.close()
    outcomes = None
    if parent.poll(ISOLATED_TIMEOUT_S):
        try:
            outcomes = parent.recv()
        except EOFError:
            outcomes = None
    process.join(timeout=10)
    if process.is_alive():
        process.kill()
        process.join()
        return f"the oracle did not finish within {ISOLATED_TIMEOUT_S} s (killed)"
    if outcomes is None:
        code = process.exitcode
        if code is not None and code < 0:
            return f"the oracle killed the interpreter ({signal.Signals(-code).name}) in its isolated process"
        return f"the oracle's isolated process exited with code {code} without an answer"
    return outcomes


def _expected(d: Derivation, cases: Sequence[Case]) -> list[Outcome]:
    return [_call(d.reference, **case.inputs) for case in cases]


def _case_size(case: Case) -> tuple[int, float]:
    """For choosing the *smallest* failing case: number of input numbers, then their magnitude."""
    count, magnitude = 0, 0.0
    for value in case.inputs.values():
        if callable(value):
            continue
        try:
            a = np.asarray(value, dtype=np.float64)
        except (TypeError, ValueError):
            continue
        count += a.size
        magnitude += float(np.sum(np.abs(a))) if np.all(np.isfinite(a)) else np.inf
    return count, magnitude


def _judge(
    d: Derivation,
    against: str,
    cases: Sequence[Case],
    expected: Sequence[Outcome],
    got: Sequence[Outcome],
    tolerance: Tolerance,
    seconds: float,
    *,
    blame_errors_on_target: bool,
) -> Result:
    """Compare outcomes case by case and build the result row."""
    worst = 0.0
    failures: list[tuple[Case, str, str, str]] = []  # case, why, expected text, got text
    errors: list[str] = []
    for case, exp, out in zip(cases, expected, got):
        if case.undefined:
            if not isinstance(exp.error, ValueError):
                errors.append(f"{case.name}: the reference should raise ValueError here, returned {describe(exp.value)}")
                continue
            if out.error is None and not reports_undefined(out.value):
                failures.append((case, "undefined here, but a finite value was returned", "ValueError (undefined)",
                                 describe(out.value)))
            elif out.error is not None and not isinstance(out.error, UNDEFINED_EXCEPTIONS):
                failures.append((case, f"raised {type(out.error).__name__}", "ValueError", repr(out.error)))
            continue
        if exp.error is not None:
            errors.append(f"{case.name}: the reference raised {exp.error!r}")
            continue
        if out.error is not None:
            text = f"{case.name}: raised {type(out.error).__name__}: {out.error}"
            if blame_errors_on_target:
                failures.append((case, f"raised {type(out.error).__name__}", describe(exp.value), repr(out.error)))
            else:
                errors.append(text)
            continue
        mismatch = shape_mismatch(out.value, exp.value)
        err = np.inf if mismatch else mixed_error(out.value, exp.value)
        worst = max(worst, err)
        if not err <= tolerance.value:
            why = mismatch or f"error {err:.3g} > tolerance {tolerance.value:g}"
            failures.append((case, why, describe(exp.value), describe(out.value)))
    base = dict(id=d.id, notes=d.notes, title=d.title, against=against, cases=len(cases), max_error=worst,
                tolerance=tolerance.value, seconds=round(seconds, 6))
    if errors:
        return Result(status="error", detail=f"{len(errors)} case(s) errored; first: {errors[0]}", **base)
    if failures:
        case, why, exp_text, got_text = min(failures, key=lambda f: _case_size(f[0]))
        counter = {"case": case.name, "input": describe(case.inputs), "expected": exp_text, "got": got_text, "why": why}
        detail = (f"{len(failures)} of {len(cases)} case(s) failed; smallest failing case: {case.name} — {why}; "
                  f"input: {counter['input']}; expected: {exp_text}; got: {got_text}")
        return Result(status="fail", detail=detail, counterexample=counter, **base)
    return Result(status="pass", detail=tolerance.reason, **base)


def _skipped(d: Derivation, against: str, reason: str, tolerance: Tolerance | None) -> Result:
    return Result(d.id, d.notes, d.title, against, "skipped", 0, None,
                  tolerance.value if tolerance else None, 0.0, reason)


def _run_oracle(d: Derivation, oracle: Oracle, cases, expected) -> Result:
    why = oracle.unavailable()
    if why:
        return _skipped(d, oracle.name, why, oracle.tolerance)
    if oracle.domain is not None:
        kept = [i for i, case in enumerate(cases) if oracle.domain(case)]
        cases, expected = [cases[i] for i in kept], [expected[i] for i in kept]
    start = time.perf_counter()
    if oracle.isolate:
        got = _run_isolated(oracle.function, cases)
        if isinstance(got, str):
            return Result(d.id, d.notes, d.title, oracle.name, "error", len(cases), None, oracle.tolerance.value,
                          round(time.perf_counter() - start, 6), got)
    else:
        got = [_call(oracle.function, case) for case in cases]
    return _judge(d, oracle.name, cases, expected, got, oracle.tolerance, time.perf_counter() - start,
                  blame_errors_on_target=False)


def _run_callable(d, name, function, tolerance, cases, expected, *, blame) -> Result:
    start = time.perf_counter()
    got = [_call(function, **case.inputs) for case in cases]
    return _judge(d, name, cases, expected, got, tolerance, time.perf_counter() - start,
                  blame_errors_on_target=blame)


def targets(d: Derivation, subject: Callable | None) -> list[str]:
    """The names a derivation is checked against: its oracles and fast path, or only the subject."""
    if subject is not None:
        return [SUBJECT]
    return [o.name for o in d.oracles] + ([FAST] if d.fast is not None else [])


def run_derivation(
    d: Derivation,
    *,
    against: Iterable[str] | None = None,
    n_cases: int = 20,
    seed: int = 0,
    subject: Callable | None = None,
    subject_name: str = SUBJECT,
) -> list[Result]:
    """All result rows of one implemented derivation."""
    wanted = set(against) if against else None
    names = [n for n in targets(d, subject) if wanted is None or n in wanted or n == SUBJECT]
    if not names:
        return []
    try:
        cases = list(d.cases(n_cases, seed))
        expected = _expected(d, cases)
    except Exception as exc:  # noqa: BLE001 - a broken case generator is reported, not fatal
        return [Result(d.id, d.notes, d.title, n, "error", 0, None, None, 0.0,
                       f"building the cases failed: {exc!r}\n{traceback.format_exc(limit=3)}") for n in names]
    results = []
    for name in names:
        if name == SUBJECT:
            results.append(_run_callable(d, subject_name, subject, d.tolerance, cases, expected, blame=True))
        elif name == FAST:
            from .. import fast

            ok, why = fast.available()
            results.append(
                _run_callable(d, FAST, d.fast, d.fast_tolerance, cases, expected, blame=False)
                if ok else _skipped(d, FAST, f"no usable drjit backend: {why}", d.fast_tolerance)
            )
        else:
            oracle = next(o for o in d.oracles if o.name == name)
            results.append(_run_oracle(d, oracle, cases, expected))
    return results


def select(all_items: Sequence[Derivation], ids: Sequence[str] | None) -> list[Derivation]:
    """Implemented derivations whose id equals, or starts with, one of ``ids`` (all when ``ids`` is empty)."""

    def matches(d: Derivation, i: str) -> bool:
        return d.id == i or d.id.startswith(i)

    for i in ids or ():
        if not any(matches(d, i) for d in all_items):
            raise ValueError(f"--id: no registered item matches {i!r}")
    return [d for d in all_items if d.status == "implemented" and (not ids or any(matches(d, i) for i in ids))]


def run(
    items: Sequence[Derivation],
    *,
    against: Iterable[str] | None = None,
    n_cases: int = 20,
    seed: int = 0,
    subject: Callable | None = None,
    subject_name: str = SUBJECT,
    progress: Callable[[Derivation], None] | None = None,
) -> list[Result]:
    """Run every implemented derivation in ``items``; ``progress(d)`` is called after each one."""
    against = list(against) if against else None
    results: list[Result] = []
    for d in items:
        if d.status == "implemented":
            results += run_derivation(d, against=against, n_cases=n_cases, seed=seed, subject=subject,
                                      subject_name=subject_name)
        if progress:
            progress(d)
    return results
