"""Case families for §3.3 quaternions: random and named unit quaternions at the limits (the identity, θ = π, θ near 0
and near π, both signs), general and zero quaternions, and the cases of each quaternion item."""

from __future__ import annotations

import numpy as np

from ... import quaternion
from ..core import Case


def random_quaternions(rng: np.random.Generator, n: int, unit: bool) -> np.ndarray:
    """n quaternions from a 4-D normal (uniform on S³ when normalised), both hemispheres (q0 < 0 included)."""
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True) if unit else q


def special_unit_quaternions() -> dict[str, np.ndarray]:
    """Named unit quaternions at the limits: the identity, θ = π, θ near 0 and near π, both signs."""
    c, s = np.cos, np.sin
    u = np.array([1.0, 2.0, 2.0]) / 3.0
    return {
        "identity": np.array([1.0, 0.0, 0.0, 0.0]),
        "minus identity": np.array([-1.0, 0.0, 0.0, 0.0]),
        "half turn about z (q0 = 0)": np.array([0.0, 0.0, 0.0, 1.0]),
        "θ = 1e-12 about (1, 2, 2)/3": np.r_[c(5e-13), s(5e-13) * u],
        "θ = π − 1e-9": np.r_[c(0.5 * (np.pi - 1e-9)), s(0.5 * (np.pi - 1e-9)) * u],
        "half turn about −z (q0 = 0, the other sign)": np.array([0.0, 0.0, 0.0, -1.0]),
        "‖**q**‖ = 0.9e-4, just below ln's series switch": np.r_[np.sqrt(1 - 0.81e-8), 0.9e-4 * u],
        "‖**q**‖ = 1.1e-4, just above it": np.r_[np.sqrt(1 - 1.21e-8), 1.1e-4 * u],
        "90° about x": np.array([c(np.pi / 4), s(np.pi / 4), 0.0, 0.0]),
        "antipodal 90° about x (q0 < 0)": -np.array([c(np.pi / 4), s(np.pi / 4), 0.0, 0.0]),
    }


def unit_cases(make, n: int, seed: int, *, batch: int = 8) -> list[Case]:
    """``make(name, q, rng)`` → Case for each named limit, one batch, and ``n`` random unit quaternions."""
    rng = np.random.default_rng(seed)
    out = [make(name, q, rng) for name, q in special_unit_quaternions().items()]
    out.append(make(f"batch of {batch} random unit quaternions", random_quaternions(rng, batch, True), rng))
    out += [make(f"random unit quaternion #{i}", q, rng) for i, q in enumerate(random_quaternions(rng, n, True))]
    return out


def general_cases(make, n: int, seed: int, *, zero_undefined: bool) -> list[Case]:
    """Unit limits plus general (non-unit) quaternions, and the zero quaternion."""
    rng = np.random.default_rng(seed + 1000)
    out = unit_cases(make, n, seed)
    out += [make(f"random quaternion #{i}", q, rng) for i, q in enumerate(random_quaternions(rng, n, False))]
    zero = make("zero quaternion", np.zeros(4), rng)
    out.append(Case(zero.name, zero.inputs, zero.data, undefined=zero_undefined))
    return out


def unit_product_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Products pq of unit quaternions: the named limits for q, and random unit p."""
    make = lambda label, q, rng: Case(label, {"p": random_quaternions(rng, 1, True)[0] if q.ndim == 1  # noqa: E731
                                              else random_quaternions(rng, len(q), True), "q": q})
    return unit_cases(make, n, seed)


def product_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Products pq of general quaternions (the zero quaternion included: its products are defined)."""
    return general_cases(_product, n, seed, zero_undefined=False)


def _product(label, q, rng) -> Case:
    """The case p q for the named q and a random general p, the label describing both."""
    p = random_quaternions(rng, 1, False)[0] if q.ndim == 1 else random_quaternions(rng, len(q), False)
    size = f"|p| = {np.linalg.norm(p):.3g}" if p.ndim == 1 else f"{len(p)} general p"
    return Case(f"p q: q {label}; p general ({size})", {"p": p, "q": q})


def _single_q(label, q, rng) -> Case:
    return Case(label, {"q": q})


def unit_quaternion_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """One unit quaternion per case: the named limits, a batch and ``n`` random ones."""
    return unit_cases(_single_q, n, seed)


def rotation_vector_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """:func:`unit_quaternion_cases` less the half turn about −z: at θ = π, πû and −πû are the same rotation and
    either is right, so one half turn (about +z, whose answer both conventions share) is judged there."""
    return [c for c in unit_quaternion_cases(n, seed) if "the other sign" not in c.name]


def quaternion_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """General quaternions (unit limits, random non-unit ones) and the zero quaternion, where the quantity is
    defined (its conjugate, norm, exp); ‖**q**‖ = 4 and 6 (past π and 2π, where sin θ/θ is negative)."""
    out = general_cases(_single_q, n, seed, zero_undefined=False)
    u = np.array([2.0, 1.0, -2.0]) / 3.0
    return out + [Case(f"‖**q**‖ = {n_} (sin θ/θ < 0)", {"q": np.r_[0.3, n_ * u]}) for n_ in (4.0, 6.0)]


def invertible_quaternion_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """General quaternions, the zero quaternion labelled undefined (it has no inverse)."""
    return general_cases(_single_q, n, seed, zero_undefined=True)


def rotate_cases(n: int = 20, seed: int = 0) -> list[Case]:
    make = lambda label, q, rng: Case(label, {"q": q, "vector": rng.normal(size=np.shape(q)[:-1] + (3,))})  # noqa
    return unit_cases(make, n, seed)


def axis_angle_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    named = [("0 about x", [1.0, 0, 0], 0.0), ("π about (1, 1, 0)", [1.0, 1, 0], np.pi),
             ("1e-12 about z", [0, 0, 1.0], 1e-12), ("3π/2 about y (q0 < 0)", [0, 2.0, 0], 1.5 * np.pi),
             ("−π/3 about (1, 2, 3)", [1.0, 2, 3], -np.pi / 3)]
    out = [Case(name, {"axis": np.array(a), "angle": t}) for name, a, t in named]
    out.append(Case("batch of 8", {"axis": rng.normal(size=(8, 3)), "angle": rng.uniform(-2 * np.pi, 2 * np.pi, 8)}))
    # (a zero axis raises here; pytransform3d returns the identity: tested in tests/test_quaternion.py)
    out += [Case(f"random #{i}", {"axis": rng.normal(size=3), "angle": float(rng.uniform(-2 * np.pi, 2 * np.pi))})
            for i in range(n)]
    return out


def matrix_cases(n: int = 20, seed: int = 0) -> list[Case]:
    make = lambda label, q, rng: Case(label, {"R": quaternion.matrix_from_quaternion(q)})  # noqa: E731
    return unit_cases(make, n, seed)


def power_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Canonical (q0 ≥ 0) unit quaternions and |ρ| ≤ 1, where R^ρ (scipy) and q^ρ agree (``data["rotation"]``);
    their antipodal twins −q (q^ρ is not (−q)^ρ); general quaternions of |q| from 1e-3 to 1e3 and |ρ| ≤ 3 (|q|^ρ
    matters); the zero quaternion and a negative real, where ln q has no principal value (undefined)."""
    rng = np.random.default_rng(seed + 7)
    make = lambda label, q, rng: Case(label, {"q": quaternion.canonical(q), "rho": float(rng.uniform(-1, 1))},  # noqa
                                      {"rotation": True})
    out = unit_cases(make, n, seed)
    out += [Case(f"−q, the antipodal twin of {c.name}", {"q": -c.inputs["q"], "rho": c.inputs["rho"]}, {"rotation": False})
            for c in out if np.all(np.linalg.norm(c.inputs["q"][..., 1:], axis=-1) > 0)][:6]
    for i in range(max(3, n // 4)):
        q = random_quaternions(rng, 1, False)[0] * 10.0 ** rng.uniform(-3, 3)
        out.append(Case(f"general q, |q| = {np.linalg.norm(q):.3g}, #{i}", {"q": q, "rho": float(rng.uniform(-3, 3))},
                        {"rotation": False}))
    out.append(Case("a batch of general q", {"q": random_quaternions(rng, 6, False) * 3.0,
                                              "rho": rng.uniform(-3, 3, 6)}, {"rotation": False}))
    out.append(Case("zero quaternion", {"q": np.zeros(4), "rho": 0.5}, {"rotation": False}, undefined=True))
    out.append(Case("a negative real, −2", {"q": np.array([-2.0, 0, 0, 0]), "rho": 0.5}, {"rotation": False},
                    undefined=True))
    return out


def rotation_angle(q) -> np.ndarray:
    """θ = 2 atan2(‖**q**‖, q0) ∈ [0, 2π] of a quaternion as written (no sign chosen), for the regimes."""
    q = np.asarray(q, dtype=np.float64)
    return 2 * np.arctan2(np.linalg.norm(q[..., 1:], axis=-1), q[..., 0])


def log_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Log of general quaternions away from 0 and the negative reals, where ln has no principal value: we raise,
    numpy-quaternion answers πi and scipy's logm is singular (both limits are tested in tests/test_quaternion.py)."""
    make = lambda label, q, rng: Case(label, {"q": q})  # noqa: E731
    out = [c for c in general_cases(make, n, seed, zero_undefined=True)
           if c.name not in ("minus identity", "zero quaternion")]
    u = np.array([2.0, -1.0, 2.0]) / 3.0
    for size in (1.0, 50.0):  # either side of ln's series switch ‖**q**‖ ≤ 1e-4 |q|, where its term −(n/q0)²/3 shows
        for ratio in (0.9e-4, 1.1e-4):
            out.append(Case(f"‖**q**‖/|q| = {ratio:g} (the series switch is 1e-4), |q| = {size:g}",
                            {"q": size * np.r_[np.sqrt(1 - ratio**2), ratio * u]}))
    out.append(Case("a positive real, 3 (‖**q**‖ = 0)", {"q": np.array([3.0, 0, 0, 0])}))
    return out


def vector_ratio(q) -> np.ndarray:
    """‖**q**‖/|q| of a quaternion (0 for q = 0), for the regimes either side of a series switch."""
    q = np.asarray(q, dtype=np.float64)
    norm = np.linalg.norm(q, axis=-1)
    return np.linalg.norm(q[..., 1:], axis=-1) / np.where(norm > 0, norm, 1.0)
