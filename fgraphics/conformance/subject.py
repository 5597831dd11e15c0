"""A user's function under test (``--subject``): loading it, and calling it as the item's public function.

A subject is called like the item's reference function: with the case's inputs as keyword arguments, or — when
its own signature does not take those names — positionally in the reference's parameter order. A subject that
cannot take a batch (a scalar function written for one point) is called once per element of the batch and the
answers stacked; the report says so.
"""

from __future__ import annotations

import importlib
import inspect
import os
import sys
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

from .compare import leaves


@dataclass(frozen=True)
class Outcome:
    """What an implementation did on one case: returned ``value``, or raised ``error``."""

    value: Any = None
    error: BaseException | None = None


def call(function: Callable, *args, **kwargs) -> Outcome:
    """``function(*args, **kwargs)`` as an :class:`Outcome`; whatever it raises is the outcome, never propagated."""
    try:
        return Outcome(value=function(*args, **kwargs))
    except Exception as exc:  # noqa: BLE001 - the runner reports what the implementation raised
        return Outcome(error=exc)


def load_subject(spec: str) -> Callable:
    """``package.module:function`` → the function (``ValueError`` if it cannot be found).

    The current directory is importable, as it is for ``python -m``: ``mymodule.py`` beside you is found."""
    module_name, sep, attr = spec.partition(":")
    if not sep or not module_name or not attr:
        raise ValueError(f"--subject: expected package.module:function, got {spec!r}")
    if os.getcwd() not in sys.path and "" not in sys.path:
        sys.path.insert(0, os.getcwd())
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise ValueError(f"--subject: cannot import {module_name!r} ({exc})") from None
    except Exception as exc:  # noqa: BLE001 - the user's module failed while importing: say so in one line
        raise ValueError(f"--subject: importing {module_name!r} raised {type(exc).__name__}: {exc}") from None
    function = module
    for part in attr.split("."):
        function = getattr(function, part, None)
        if function is None:
            raise ValueError(f"--subject: {module_name!r} has no attribute {attr!r}")
    if not callable(function):
        raise ValueError(f"--subject: {spec!r} is not callable")
    return function


def _arguments(function: Callable, reference: Callable, inputs: dict) -> tuple[tuple, dict]:
    """Keyword arguments when ``function`` takes the reference's names, else positional in the reference's order."""
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):
        return (), dict(inputs)
    try:
        signature.bind(**inputs)
        return (), dict(inputs)
    except TypeError:
        pass
    order = [name for name in inspect.signature(reference).parameters if name in inputs]
    order += [name for name in inputs if name not in order]
    return tuple(inputs[name] for name in order), {}


def options_lacking(function: Callable, public: Callable, inputs: dict) -> dict[str, Any]:
    """The options of ``public`` (parameters with a default) among ``inputs`` that ``function``'s signature cannot
    take, each with ``public``'s default: a subject written for the notes' rule alone (``angle_defect(V, F)``) is
    not called with another rule's ``boundary=``. Empty when ``function`` has no readable signature or takes
    ``**kwargs``."""
    try:
        theirs = inspect.signature(function).parameters.values()
        ours = inspect.signature(public).parameters
    except (TypeError, ValueError):
        return {}
    kinds = {p.kind for p in theirs}
    if inspect.Parameter.VAR_KEYWORD in kinds:
        return {}
    names = {p.name for p in theirs}
    positional = (np.inf if inspect.Parameter.VAR_POSITIONAL in kinds else
                  sum(p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD) for p in theirs))
    order = [name for name in ours if name in inputs]
    lacking = {}
    for name in inputs:
        option = ours.get(name)
        if option is None or option.default is inspect.Parameter.empty or name in names:
            continue
        if names.isdisjoint(inputs) and order.index(name) < positional:  # called positionally, and it has a slot
            continue
        lacking[name] = option.default
    return lacking


def at_defaults(inputs: dict, lacking: dict[str, Any]) -> bool:
    """Whether every option in ``lacking`` has its default value in ``inputs`` (so the case can be judged with
    those options left out)."""
    for name, default in lacking.items():
        try:
            if not bool(np.all(np.asarray(inputs[name] == default))):
                return False
        except (TypeError, ValueError):
            return False
    return True


def _batch_size(expected: Any) -> int | None:
    """The leading dimension shared by every array output of the reference, or None."""
    sizes = {np.shape(leaf)[0] for leaf in leaves(expected) if leaf is not None and np.ndim(leaf) >= 1}
    return sizes.pop() if len(sizes) == 1 else None


def _elementwise(function, reference, inputs: dict, n: int) -> Any:
    """Call once per batch element (inputs whose leading dimension is ``n`` are split) and stack the answers;
    raises when that is not possible."""
    batched = {k for k, v in inputs.items() if not callable(v) and np.ndim(v) >= 1 and np.shape(v)[0] == n}
    if not batched:
        raise TypeError("no batched input")
    answers = []
    for i in range(n):
        args, kwargs = _arguments(function, reference, {k: (v[i] if k in batched else v) for k, v in inputs.items()})
        answers.append(function(*args, **kwargs))
    if isinstance(answers[0], tuple):  # the comparison flattens tuples and NamedTuples alike
        return tuple(np.stack(parts) for parts in zip(*answers))
    return np.stack([np.asarray(a, dtype=np.float64) for a in answers])


def call_subject(function: Callable, reference: Callable, inputs: dict, expected: Outcome,
                 same_shape: Callable[[Any, Any], bool], *, elementwise: bool = True) -> tuple[Outcome, bool]:
    """Call a subject on one case: (outcome, whether it was called element by element).

    The batch call is tried first; when it raises or its answer has the wrong shape while the reference's answer
    is a batch, the subject is called once per element (unless ``elementwise`` is False), and that answer is kept
    if every call succeeds."""
    args, kwargs = _arguments(function, reference, inputs)
    outcome = call(function, *args, **kwargs)
    if not elementwise or expected.error is not None or (outcome.error is None
                                                         and same_shape(outcome.value, expected.value)):
        return outcome, False
    n = _batch_size(expected.value)
    if n is None:
        return outcome, False
    stacked = call(_elementwise, function, reference, inputs, n)
    if stacked.error is None and same_shape(stacked.value, expected.value):
        return stacked, True
    return outcome, False


def callable_parameters(function) -> list[str]:
    """``name: how it is called`` for each parameter of ``function`` that its numpydoc ``Parameters`` section
    types as a callable (``brdf : callable``), from that section's text."""
    doc = inspect.getdoc(function) or ""
    if "\nParameters\n----------\n" not in doc:
        return []
    section = doc.split("\nParameters\n----------\n", 1)[1].split("\n\n")[0].splitlines()
    out = []
    for i, line in enumerate(section):
        name, _, kind = line.partition(" : ")
        if kind.strip().lower().startswith("callable"):
            text = " ".join(x.strip() for x in section[i + 1:i + 3] if x.startswith(" "))
            out.append(f"{name.strip()}: called as {name.strip()}(…) — {text}")
    return out


def signature(d) -> str:
    """What a ``--subject`` for derivation ``d`` must look like: the reference's signature and summary, the
    tolerance, and the first regular case's inputs and answer (shapes), as text."""
    from .compare import describe

    mc = d.monte_carlo
    ref = d.subject_signature
    doc = (inspect.getdoc(ref) or "").strip().splitlines()
    lines = [f"{d.id} ({d.notes}): {d.title}",
             f"  def {ref.__name__}{inspect.signature(ref)}",
             f"  {doc[0] if doc else ''}"]
    lines += [f"  {x}" for x in callable_parameters(ref)]
    if mc is not None:
        lines += [f"  an estimator: called with keyword arguments and rng= a fresh numpy Generator, {mc.runs} runs per "
                  "case; return the estimate,",
                  "  or (estimate, variance of the estimate) / an object with .value and .variance; judged by a t-test "
                  "of the runs' mean against the exact value, a one-sided χ² of the reported variance and a "
                  "one-sided F-test of the runs' spread against the item's own estimator's at the same n",
                  f"  (noisier than it, or fewer samples than n, fails; α = {mc.alpha:g} per item); raise ValueError "
                  "for fewer than 2 samples."]
        case = next(c for c in d.cases(1, 0) if not c.undefined)
        lines += [f"  example ({case.name}): arguments {describe(mc.arguments(case), 300)}, exact {mc.exact(case):.10g}",
                  f"  fgraphics conformance --id {d.id} --subject mymodule:{ref.__name__}"]
        return "\n".join(lines)
    if d.images is not None:
        im = d.images
        lines += [f"  a renderer: called with the case's keyword arguments {im.runs} times per case, each with its own "
                  f"seed= and spp/{im.runs} samples per pixel;",
                  "  return the (H, W, 3) mean image (or an object with .mean); judged by t-tests of the runs' channel "
                  "means over the image",
                  "  and its quadrants against the closed form or against reference renders, and by an F-test of "
                  "their spread against the reference renders'",
                  f"  (α = {im.alpha:g} per item); raise ValueError for spp = 0."]
        case = next(c for c in d.cases(1, 0) if not c.undefined)
        rest = {k: v for k, v in case.inputs.items() if k != "scene"}
        scene = case.inputs["scene"]
        lines += [f"  example ({case.name}): scene=<a fgraphics.rendering.scene.Scene: {len(scene.triangles)} "
                  f"triangles, {scene.camera.width} × {scene.camera.height} pixels>, {describe(rest, 300)}",
                  f"  fgraphics conformance --id {d.id} --subject mymodule:{ref.__name__}"]
        return "\n".join(lines)
    if d.distribution is not None:
        spec = d.distribution
        lines += [f"  a sampler: called once with a ({spec.samples}, 2) array u of uniform points; return the "
                  f"({spec.samples}, 3) unit directions;",
                  f"  judged by their distribution on the {spec.domain} (Pearson's χ² against the item's density, "
                  f"α = {spec.alpha:g}), not by the map: the notes fix",
                  "  the density, not how u becomes a direction; raise ValueError for u outside [0, 1]².",
                  f"  fgraphics conformance --id {d.id} --subject mymodule:{ref.__name__}"]
        return "\n".join(lines)
    lines += [f"  tolerance: {d.tolerance.value:g} ({d.tolerance.measure}) — {d.tolerance.reason}"
              + (" (times the case's conditioning)" if d.tolerance.conditioning else "")
              + ("; judged up to sign" if d.tolerance.up_to_sign else ""),
              "  called with keyword arguments, or positionally in this order; a function of one point is called",
              "  element by element on a batch; raise ValueError (or return NaN) where the quantity is undefined."]
    example = None  # the first defined case, or better the first whose answer is not empty (a set of edges)
    for case in d.cases(1, 0):
        answer = None if case.undefined else call(ref, **case.inputs)
        if answer is not None and answer.error is None:
            example = example or (case, answer)
            if all(np.size(leaf) for leaf in leaves(answer.value)):
                example = (case, answer)
                break
    if example is not None:
        case, answer = example
        shapes = [np.shape(leaf) for leaf in leaves(answer.value)]
        lines += [f"  example ({case.name}):",
                  f"    input:  {describe(case.inputs, 300)}",
                  f"    answer: {describe(answer.value, 300)}  (shapes {shapes})"]
    lines.append(f"  fgraphics conformance --id {d.id} --subject mymodule:{ref.__name__}")
    return "\n".join(lines)
