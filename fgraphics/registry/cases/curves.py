"""Case families for §1.1 curves: the trigonometric-polynomial curve family (exact derivatives in numpy and in
sympy), its named members and edge cases, and the cases built from it."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from scipy.integrate import quad

from ..core import Case


@dataclass(frozen=True)
class TrigPolyCurve:
    """γ(t) = Σₖ Pₖ tᵏ + Σⱼ (Cⱼ cos ωⱼt + Sⱼ sin ωⱼt): exact derivatives in numpy and in sympy.

    ``poly`` is (degree + 1, n), ``cos`` and ``sin`` are (m, n), ``freq`` is (m,). Helices, circles, ellipses,
    cubics, cusps and lines are all members, so one family carries the closed forms and the edge cases.
    """

    name: str
    poly: tuple[tuple[float, ...], ...]
    cos: tuple[tuple[float, ...], ...] = ()
    sin: tuple[tuple[float, ...], ...] = ()
    freq: tuple[float, ...] = ()

    @property
    def dim(self) -> int:
        return len(self.poly[0])

    def derivative(self, t, order: int = 0) -> np.ndarray:
        """γ⁽ʳ⁾(t) for an array t: shape t.shape + (n,)."""
        t = np.asarray(t, dtype=np.float64)[..., None]
        out = np.zeros(t.shape[:-1] + (self.dim,))
        for k, coeff in enumerate(self.poly):
            if k >= order:
                falling = float(np.prod(np.arange(k - order + 1, k + 1)))
                out = out + falling * np.asarray(coeff) * t ** (k - order)
        # d^r/dt^r (C cos ωt + S sin ωt) = ω^r (C c_r(ωt) + S s_r(ωt)), (c_r, s_r) cycling with period 4
        cycle = [(np.cos, 1, np.sin, 1), (np.sin, -1, np.cos, 1), (np.cos, -1, np.sin, -1), (np.sin, 1, np.cos, -1)]
        fc, sc, fs, ss = cycle[order % 4]
        for C, S, w in zip(self.cos, self.sin, self.freq):
            out = out + w**order * (sc * np.asarray(C) * fc(w * t) + ss * np.asarray(S) * fs(w * t))
        return out

    def sympy(self, t):
        """γ(t) as a sympy column Matrix, with the float coefficients converted exactly to rationals."""
        import sympy as sp

        q = sp.Rational
        expr = [sum(q(c[i]) * t**k for k, c in enumerate(self.poly)) for i in range(self.dim)]
        for C, S, w in zip(self.cos, self.sin, self.freq):
            expr = [e + q(C[i]) * sp.cos(q(w) * t) + q(S[i]) * sp.sin(q(w) * t) for i, e in enumerate(expr)]
        return sp.Matrix(expr)


def helix(a: float, b: float) -> TrigPolyCurve:
    """(a cos t, a sin t, b t): κ = a/(a² + b²), τ = b/(a² + b²)."""
    return TrigPolyCurve(f"helix(a={a}, b={b})", ((0, 0, 0), (0, 0, b)), ((a, 0, 0),), ((0, a, 0),), (1.0,))


def circle(R: float, dim: int = 3, clockwise: bool = False) -> TrigPolyCurve:
    """(R cos t, ±R sin t[, 0]): κ = 1/R, κₛ = ±1/R."""
    pad = (0,) * (dim - 2)
    sgn = -1.0 if clockwise else 1.0
    name = f"{'clockwise ' if clockwise else ''}circle(R={R}, n={dim})"
    return TrigPolyCurve(name, ((0, 0) + pad,), ((R, 0) + pad,), ((0, sgn * R) + pad,), (1.0,))


NAMED_3D = (
    helix(2.0, 1.0),
    helix(1.0, -0.5),
    circle(3.0),
    TrigPolyCurve("ellipse(3, 1)", ((0, 0, 0),), ((3, 0, 0),), ((0, 1, 0),), (1.0,)),
    TrigPolyCurve("twisted cubic (t, t², t³)", ((0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1))),
    TrigPolyCurve("Viviani (1 + cos t, sin t, 2 sin(t/2))", ((1, 0, 0),), ((1, 0, 0), (0, 0, 0)),
                  ((0, 1, 0), (0, 0, 2)), (1.0, 0.5)),
    TrigPolyCurve("parabola (t, t², 0): γ‴ = 0", ((0, 0, 0), (1, 0, 0), (0, 1, 0))),
    # scaled by 1e±250: ‖γ′‖³ and ‖γ′ × γ″‖² are 1e±750 and 1e±1000 there, so a formula not scaled first
    # overflows or underflows
    helix(2e250, 1e250),
    helix(2e-250, 1e-250),
)


NAMED_2D = (
    circle(2.0, dim=2),
    circle(2.0, dim=2, clockwise=True),
    TrigPolyCurve("ellipse(3, 1) in the plane", ((0, 0),), ((3, 0),), ((0, 1),), (1.0,)),
    TrigPolyCurve("cubic (t, t³)", ((0, 0), (1, 0), (0, 0), (0, 1))),
    circle(2e-250, dim=2),
    circle(2e250, dim=2, clockwise=True),
)


#: zero speed at t = 0: T̂ and everything after it undefined
CUSP = TrigPolyCurve("cusp (t², t³, 0)", ((0, 0, 0), (0, 0, 0), (1, 0, 0), (0, 1, 0)))


#: zero curvature everywhere: κ = 0 is defined, N̂, B̂, τ are not
LINE = TrigPolyCurve("line (1 + 2t, 3t, −t)", ((1, 0, 0), (2, 3, -1)))


#: inflection at t = 0: κ(0) = 0, N̂(0) undefined
INFLECTION = TrigPolyCurve("inflection (t, t³, t³)", ((0, 0, 0), (1, 0, 0), (0, 0, 0), (0, 1, 1)))


def random_curve(rng: np.random.Generator, dim: int, index: int) -> TrigPolyCurve:
    """A cubic plus two harmonics with coefficients that are exact binary fractions (exact in sympy too)."""

    def coeffs(shape, scale):
        return tuple(map(tuple, np.round(rng.normal(0, scale, shape) * 64) / 64))

    freq = tuple(float(w) for w in np.round(rng.uniform(0.5, 2.0, 2) * 8) / 8)
    return TrigPolyCurve(f"random curve #{index}", coeffs((4, dim), 1.0), coeffs((2, dim), 1.0),
                         coeffs((2, dim), 1.0), freq)


def ordinary(curve: TrigPolyCurve) -> bool:
    """Whether a curve's coefficients are of ordinary size (1e-100 to 1e100): the arc-length families keep to
    these, as scipy's quadrature of the case data and sympy's numeric integrals overflow on the 1e±250 ones."""
    sizes = [abs(c) for group in (curve.poly, curve.cos, curve.sin) for row in group for c in row if c]
    return all(1e-100 < x < 1e100 for x in sizes)


@dataclass(frozen=True)
class CurveSample:
    """What the oracle needs: the curve and the parameter value(s)."""

    curve: TrigPolyCurve
    t: float | np.ndarray


def curve_samples(n: int, seed: int, dim: int = 3) -> list[tuple[str, CurveSample, str]]:
    """(name, sample, regularity) with regularity "regular", "zero speed" or "zero curvature".

    Named closed forms at a few parameters, one batched sample, ``n`` random curves at random t, and the edge cases.
    """
    rng = np.random.default_rng(seed)
    named = NAMED_3D if dim == 3 else NAMED_2D
    out = [(f"{c.name} at t={t}", CurveSample(c, t), "regular") for c in named for t in (0.0, 0.75)]
    out.append((f"{named[0].name} at 16 values of t", CurveSample(named[0], np.linspace(-2, 2, 16)), "regular"))
    out += [
        (c.name + f" at t={t:.4f}", CurveSample(c, t), "regular")
        for i in range(n)
        for c, t in [(random_curve(rng, dim, i), float(np.round(rng.uniform(-1, 1), 4)))]
    ]
    pad = (lambda c: c) if dim == 3 else planar
    out += [
        (f"{pad(CUSP).name} at t=0 (zero speed)", CurveSample(pad(CUSP), 0.0), "zero speed"),
        (f"{pad(LINE).name} at t=0.5 (zero curvature)", CurveSample(pad(LINE), 0.5), "zero curvature"),
        (f"{pad(INFLECTION).name} at t=0 (inflection)", CurveSample(pad(INFLECTION), 0.0), "zero curvature"),
    ]
    return out


def planar(c: TrigPolyCurve) -> TrigPolyCurve:
    """The first two coordinates of a space curve."""
    return TrigPolyCurve(c.name.replace(", 0)", ")") + " in the plane", tuple(p[:2] for p in c.poly),
                         tuple(p[:2] for p in c.cos), tuple(p[:2] for p in c.sin), c.freq)


ORDER = {"gamma": 0, "gamma_prime": 1, "gamma_second": 2, "gamma_third": 3}


def pointwise_cases(arguments: tuple[str, ...], needs: str, dim: int = 3):
    """Cases whose inputs are derivative arrays; undefined where the sample's regularity falls short of ``needs``.

    ``needs`` is "speed" (T̂ exists: undefined at zero speed) or "turning" (N̂ exists: undefined at κ = 0 too) or
    "nothing".
    """
    undefined_for = {"nothing": (), "speed": ("zero speed",), "turning": ("zero speed", "zero curvature")}[needs]

    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        return [
            Case(
                name,
                {arg: sample.curve.derivative(sample.t, ORDER[arg]) for arg in arguments},
                data=sample,
                undefined=regularity in undefined_for,
                extreme=not ordinary(sample.curve),
            )
            for name, sample, regularity in curve_samples(n, seed, dim)
        ]

    return cases


def _intervals(n: int, seed: int, *, with_s: bool) -> list[Case]:
    """Arc-length cases: γ' as a callable on [a, b] (and arc lengths s to invert); regular curves only."""
    out = []
    rng = np.random.default_rng(seed)
    for _name, sample, regularity in curve_samples(n, seed, 3):
        if regularity != "regular" or np.ndim(sample.t) or not ordinary(sample.curve):
            continue
        a, b = sorted((float(sample.t), float(sample.t) + float(np.round(rng.uniform(0.5, 2.0), 3))))
        if len(out) == 1 and not with_s:  # one interval run backwards: the length is signed, s(b, a) = −s(a, b)
            a, b = b, a
        inputs = {"gamma_prime": functools.partial(sample.curve.derivative, order=1), "a": a, "b": b}
        if with_s:  # s(b) by scipy's adaptive quadrature of ‖γ'‖, not by the arc length under test
            length = quad(lambda t: float(np.linalg.norm(sample.curve.derivative(t, 1))), a, b, epsabs=0,
                          epsrel=1e-13, limit=200)[0]
            inputs["s"] = np.array([0.0, 0.3, 0.7, 1.0]) * length
        out.append(Case(f"{sample.curve.name} on [{a}, {b}]", inputs, data=sample))
    return out


def arc_length_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """γ' on an interval [a, b] of a regular curve (the arc length s(b)), one run backwards (b < a: the length is
    signed), and an empty one (a = b)."""
    out = _intervals(n, seed, with_s=False)
    first = out[0]
    return out + [Case(f"{first.data.curve.name}, the empty interval a = b", {**first.inputs, "b": first.inputs["a"]},
                       data=first.data)]


def arc_length_inversion_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """γ' on [a, b] and arc lengths s = (0, 0.3, 0.7, 1) s(b) to invert (t(s))."""
    return _intervals(n, seed, with_s=True)


def exact_curve_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """The curve as a sympy expression (what a person writes) and the derivative orders to return."""
    import sympy as sp

    u = sp.Symbol("t", real=True)
    return [
        Case(name, {"gamma": sample.curve.sympy(u), "t_values": sample.t, "orders": (1, 2, 3), "t": u}, data=sample)
        for name, sample, regularity in curve_samples(n, seed, 3)
    ]
