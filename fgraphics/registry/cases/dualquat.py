"""Case families for §3.4: dual numbers and functions to differentiate, random and named rigid motions as unit dual
quaternions (the identity, pure translation, θ = 1e-12, antipodal), general dual quaternions, lines, screws and
logarithms."""

from __future__ import annotations

import numpy as np

from ... import dual, dualquat
from ..core import Case
from .quaternion import random_quaternions, special_unit_quaternions


def dual_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("(2 + ε)(3 + 4ε)", {"d1": dual.Dual(2.0, 1.0), "d2": dual.Dual(3.0, 4.0)}),
           Case("ε · ε", {"d1": dual.Dual(0.0, 1.0), "d2": dual.Dual(0.0, 1.0)}),
           Case("batch of 8", {"d1": dual.Dual(rng.normal(size=8), rng.normal(size=8)),
                               "d2": dual.Dual(rng.normal(size=8), rng.normal(size=8))})]
    out += [Case(f"random #{i}", {"d1": dual.Dual(*rng.normal(size=2)), "d2": dual.Dual(*rng.normal(size=2))})
            for i in range(n)]
    return out


def dual_inverse_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("1/(2 + ε)", {"d": dual.Dual(2.0, 1.0)}), Case("1/(−0.5 + 3ε)", {"d": dual.Dual(-0.5, 3.0)})]
    out += [Case(f"random #{i}", {"d": dual.Dual(*rng.normal(size=2))}) for i in range(n)]
    out.append(Case("ε (zero real part)", {"d": dual.Dual(0.0, 1.0)}, undefined=True))
    return out


#: (name, f built from fgraphics.dual, the same f in sympy, x values); the last ones are undefined there
DUAL_FUNCTIONS = (
    ("sin(x)·x", lambda x: dual.sin(x) * x, lambda x: __import__("sympy").sin(x) * x, (0.5, -2.0, 0.0)),
    ("exp(cos x)", lambda x: dual.exp(dual.cos(x)), lambda x: __import__("sympy").exp(__import__("sympy").cos(x)),
     (0.3, 2.0)),
    ("ln(x² + 1)", lambda x: dual.log(x * x + 1), lambda x: __import__("sympy").log(x**2 + 1), (0.0, 1.5, -3.0)),
    ("√x · tan x", lambda x: dual.sqrt(x) * dual.tan(x),
     lambda x: __import__("sympy").sqrt(x) * __import__("sympy").tan(x), (0.25, 1.0)),
    ("x^2.5 / (1 + x)", lambda x: x**2.5 / (1 + x), lambda x: x**__import__("sympy").Rational(5, 2) / (1 + x),
     (0.5, 4.0)),
    ("1/x³", lambda x: 1 / x**3, lambda x: 1 / x**3, (-1.5, 2.0)),
)


def dual_function_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case(f"d/dx {name} at x = {x}", {"f": f, "x": x}, data=g) for name, f, g, xs in DUAL_FUNCTIONS for x in xs]
    out += [Case(f"d/dx sin(x)·x at random x #{i}", {"f": DUAL_FUNCTIONS[0][1], "x": float(rng.uniform(-5, 5))},
                 data=DUAL_FUNCTIONS[0][2]) for i in range(n)]
    out.append(Case("d/dx √x · tan x at x = 0 (√ not differentiable)", {"f": DUAL_FUNCTIONS[3][1], "x": 0.0},
                    data=DUAL_FUNCTIONS[3][2], undefined=True))
    return out


def random_rigid(rng: np.random.Generator, size=None) -> np.ndarray:
    """Unit dual quaternions of random rotations (both hemispheres) and translations of size ~1."""
    shape = () if size is None else (size,)
    r = random_quaternions(rng, int(np.prod(shape)) or 1, True).reshape(shape + (4,))
    return dualquat.dualquat_from_rotation_translation(r, rng.normal(size=shape + (3,)))


def special_rigid() -> dict[str, np.ndarray]:
    """Unit dual quaternions at the limits of the screw parameterisation."""
    rt = dualquat.dualquat_from_rotation_translation
    q = special_unit_quaternions()
    return {
        "identity": rt(q["identity"], np.zeros(3)),
        "pure translation (θ = 0)": rt(q["identity"], np.array([1.0, -2.0, 0.5])),
        "pure rotation by 90° about x": rt(q["90° about x"], np.zeros(3)),
        "half turn about z with translation": rt(q["half turn about z (q0 = 0)"], np.array([0.3, 0.0, 2.0])),
        "θ = 1e-12 with translation": rt(q["θ = 1e-12 about (1, 2, 2)/3"], np.array([0.0, 1.0, 1.0])),
        "antipodal (r0 < 0)": rt(q["antipodal 90° about x (q0 < 0)"], np.array([1.0, 1.0, 0.0])),
    }


def rigid_cases(make, n: int, seed: int, *, skip=()) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [make(name, s, rng) for name, s in special_rigid().items() if name not in skip]
    out.append(make("batch of 8 random rigid motions", random_rigid(rng, 8), rng))
    out += [make(f"random rigid motion #{i}", random_rigid(rng), rng) for i in range(n)]
    return out


def general_dq_cases(arguments: tuple[str, ...]):
    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        rng = np.random.default_rng(seed + 7)
        out = rigid_cases(lambda name, s, r: Case(name, {a: (s if k == 0 else random_rigid(r, None if s.ndim == 1
                                                                                          else len(s)))
                                                             for k, a in enumerate(arguments)}), n, seed)
        out += [Case(f"random dual quaternion #{i}", {a: rng.normal(size=8) for a in arguments}) for i in range(n)]
        return out

    return cases


def dq_unit_cases(extra=None, skip=()):
    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        def make(name, s, rng):
            inputs = {"sigma": s}
            if extra:
                inputs.update(extra(s, rng))
            return Case(name, inputs)

        return rigid_cases(make, n, seed, skip=skip)

    return cases


def rt_cases(n: int = 20, seed: int = 0) -> list[Case]:
    def make(name, s, rng):
        r, t = dualquat.rotation_translation_from_dualquat(s)
        return Case(name, {"r": r, "t": t})

    return rigid_cases(make, n, seed)


def line_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("z axis through (0, 1, 0)", {"point": np.array([0.0, 1, 0]), "direction": np.array([0, 0, 2.0])}),
           Case("batch of 8", {"point": rng.normal(size=(8, 3)), "direction": rng.normal(size=(8, 3))})]
    out += [Case(f"random line #{i}", {"point": rng.normal(size=3), "direction": rng.normal(size=3)})
            for i in range(n)]
    out.append(Case("zero direction", {"point": np.ones(3), "direction": np.zeros(3)}, undefined=True))
    return out


def screw_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Single rigid motions (pytransform3d works one at a time); the identity has no screw axis."""
    out = []
    for c in dq_unit_cases()(n, seed):
        if np.ndim(c.inputs["sigma"]) == 1:
            out.append(Case(c.name, c.inputs, undefined=c.name == "identity"))
    return out


def from_screw_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = []
    for c in screw_cases(n, seed):
        if c.undefined:
            continue
        l_hat, m, theta, d = dualquat.screw_from_dualquat(c.inputs["sigma"])
        out.append(Case(c.name, {"l_hat": l_hat, "m": m, "theta": float(theta), "d": float(d)}))
    return out


def dq_exp_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Logarithms of rigid motions (pure dual vectors (θ̄/2) l) and general dual quaternions."""
    rng = np.random.default_rng(seed + 3)
    out = [Case(f"ln of {c.name}", {"sigma": dualquat.log(c.inputs["sigma"])}) for c in dq_unit_cases()(n, seed)]
    out += [Case(f"random dual quaternion #{i}", {"sigma": rng.normal(size=8)}) for i in range(n)]
    return out


def dq_rho(s, rng):
    return {"rho": float(rng.uniform(-1.5, 1.5))}


def rotate_points(s, rng):
    return {"points": rng.normal(size=np.shape(s)[:-1] + (3,))}


def canonical_sigma(cases):
    """The q0 ≥ 0 representative of each σ (ln σ and ln(−σ) differ; scipy's logm takes the principal branch)."""
    def keep(n: int = 20, seed: int = 0) -> list[Case]:
        out = []
        for c in cases(n, seed):
            s = np.asarray(c.inputs["sigma"])
            out.append(Case(c.name, {**c.inputs, "sigma": np.where(s[..., :1] < 0, -s, s)}, c.data, c.undefined))
        return out

    return keep
