"""Registry, chapter 4: radiometry, BRDFs, the rendering equation and its estimators."""

from __future__ import annotations

import numpy as np

from ..fast import estimators as fast_estimators
from ..fast import sampling as fast_sampling
from ..oracles.mitsuba import sampling as mitsuba_sampling
from ..oracles.scipy import radiometry as scipy_radiometry
from ..oracles.closed_form.radiometry import lambert_polygon_irradiance
from ..fast import falls_back_to
from ..mesh import generate
from ..rendering import brdf, estimators, integrators, radiometry, sampling, scene
from .core import Case, Derivation, MonteCarlo, Oracle, Tolerance

_FAST = Tolerance(1e-12, "drjit float64: √(1 − ‖p‖²) near the horizon amplifies the rounding of ‖p‖²")
_FLOAT32 = Tolerance(1e-5, "Mitsuba's warps run in float32 (scalar_rgb): ~1e-7 relative, amplified near the "
                           "horizon by the square root")


def _square_cases(n: int = 20, seed: int = 0, **extra) -> list[Case]:
    """Uniform [0, 1]² samples: the corners, the centre, the diagonals (where the concentric map switches), random."""
    rng = np.random.default_rng(seed)
    fixed = np.array([[0.5, 0.5], [0.0, 0.0], [1.0, 1.0], [0.3, 0.7], [0.7, 0.3], [0.25, 0.25], [0.9, 0.1]])
    out = [Case(f"u = {tuple(u)}", {"u": u, **extra}) for u in fixed]
    out.append(Case(f"batch of {max(n, 2)} random u", {"u": rng.uniform(size=(max(n, 2), 2)), **extra}))
    out.append(Case("u outside [0, 1]²", {"u": np.array([1.5, 0.2]), **extra}, undefined=True))
    return out


def _triangle_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    corners = {"p0": np.array([0.0, 0, 0]), "p1": np.array([2.0, 0, 1]), "p2": np.array([0.0, 1, -1])}
    out = _square_cases(n, seed, **corners)
    out.append(Case("a degenerate triangle", {"u": rng.uniform(size=2), "p0": np.zeros(3), "p1": np.ones(3),
                                              "p2": 2 * np.ones(3)}, undefined=True))
    return out


def _mirror_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("normal viewing, ρ = 1", {"rho": 1.0, "wr": np.array([0, 0, 1.0])})]
    out.append(Case(f"{max(n, 2)} random viewing directions, ρ = 0.6",
                    {"rho": 0.6, "wr": sampling.sample_cosine_hemisphere(rng.uniform(size=(max(n, 2), 2)))}))
    out.append(Case("grazing view, ρ = 0.9", {"rho": 0.9, "wr": np.array([np.sqrt(1 - 1e-4), 0.0, 1e-2])}))
    out.append(Case("a black mirror, ρ = 0", {"rho": 0.0, "wr": np.array([0.6, 0.0, 0.8])}))
    out.append(Case("viewing from below the mirror", {"rho": 0.5, "wr": np.array([0, 0, -1.0])}, undefined=True))
    return out


def _mirror(rho, wr):
    return tuple(brdf.sample_mirror(rho, wr))


def _diffuse_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(4, n // 4)):
        wi = sampling.sample_uniform_sphere(rng.uniform(size=(6, 2)))  # half below the horizon: f_r = 0 there
        wr = sampling.sample_cosine_hemisphere(rng.uniform(size=(6, 2)))
        out.append(Case(f"ρ random, 6 direction pairs #{i}", {"rho": float(rng.uniform()), "wi": wi, "wr": wr}))
    out.append(Case("ρ = 1.2 (not an albedo)", {"rho": 1.2, "wi": np.array([0, 0, 1.0]), "wr": np.array([0, 0, 1.0])},
                    undefined=True))
    return out


# estimators against closed forms: N = 10⁶ samples keep every standard error below 5e-4


def _white_furnace(seed, rho=0.7):
    return (lambda wi: brdf.diffuse(rho, wi, np.broadcast_to([0.0, 0, 1], wi.shape)),
            lambda wi: np.ones(wi.shape[:-1]), rho)


def _sky(seed):
    """f_r = ρ/π under L_f(ω) = 1 + cos θ: L_r = ρ (1 + 2/3)."""
    rho = 0.5
    return (lambda wi: brdf.diffuse(rho, wi, np.broadcast_to([0.0, 0, 1], wi.shape)),
            lambda wi: 1 + wi[..., 2], rho * (1 + 2 / 3))


def _estimator_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = []
    for k in range(max(2, n // 10)):
        out.append(Case(f"white furnace ρ = 0.7 (L_r = ρ), seed {seed + k}", {"scene": "furnace", "seed": seed + k}))
        out.append(Case(f"sky L_f = 1 + cos θ, ρ = 0.5 (L_r = 5/6), seed {seed + k}",
                        {"scene": "sky", "seed": seed + k}))
    out.append(Case("N = 1 sample (no variance)", {"scene": "furnace", "seed": 0, "n": 1}, undefined=True))
    return out


_SCENES = {"furnace": _white_furnace, "sky": _sky}


def _estimator(function):
    """The estimate of ``function(brdf, radiance, n, rng)`` on a named scene, from the case's seed."""

    def estimate(scene, seed, n=1_000_000):
        f, L, _ = _SCENES[scene](seed)
        return function(f, L, n, np.random.default_rng(seed)).value

    return estimate


def _stratified_square(f, L, n, rng):
    side = int(np.sqrt(n))
    return estimators.estimate_stratified(f, L, side, side, rng)


_uniform = _estimator(estimators.estimate_uniform)
_fast_uniform = _estimator(fast_estimators.estimate_uniform)
_cosine = _estimator(estimators.estimate_cosine)
_fast_cosine = _estimator(fast_estimators.estimate_cosine)
_stratified = _estimator(_stratified_square)
_fast_stratified = _estimator(lambda f, L, n, rng: fast_estimators.estimate_stratified(f, L, int(np.sqrt(n)),
                                                                                       int(np.sqrt(n)), rng))
_SAME_SAMPLES = Tolerance(1e-12, "the same samples, drjit warps: rounding")


def _closed_form(case):
    return _SCENES[case.inputs["scene"]](case.inputs["seed"])[2]


def _ao_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = []
    for k in range(max(2, n // 10)):
        for alpha in (0.0, 0.4, 1.0):
            out.append(Case(f"open only beyond θ > {alpha} (A = cos²{alpha}), cosine, seed {seed + k}",
                            {"alpha": alpha, "seed": seed + k, "sampling_kind": "cosine"}))
        out.append(Case(f"half space x < 0 occluded (A = 1/2), uniform, seed {seed + k}",
                        {"alpha": -1.0, "seed": seed + k, "sampling_kind": "uniform"}))
    out.append(Case("unknown sampling", {"alpha": 0.0, "seed": 0, "sampling_kind": "stratified"}, undefined=True))
    return out


def _ao_with(function):
    def ao(alpha, seed, sampling_kind, n=1_000_000):
        def visible(wi):
            if alpha < 0:
                return wi[..., 0] >= 0
            return np.arccos(np.clip(wi[..., 2], -1, 1)) > alpha

        return function(visible, n, np.random.default_rng(seed), sampling_kind=sampling_kind).value

    return ao


_ao = _ao_with(estimators.ambient_occlusion)
_fast_ao = _ao_with(fast_estimators.ambient_occlusion)


def _lobe_sky(seed, rho=0.4, exponent=10.0):
    """The notes' lobe seen from the normal (ω_r = n̂, so R(ω_i)·ω_r = cos θ_i) under a unit sky:
    L_r = ρ ∫ cos^(n+1) θ dω = 2πρ/(n + 2)."""
    return (lambda wi: brdf.lobe(rho, exponent, wi, np.broadcast_to([0.0, 0, 1], wi.shape)),
            lambda wi: np.ones(wi.shape[:-1]), 2 * np.pi * rho / (exponent + 2))


def _lobe_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = [Case(f"lobe ρ = 0.4, n = {e}, seen from n̂, unit sky (L_r = 2πρ/(n + 2)), seed {seed + k}",
                {"exponent": e, "seed": seed + k}) for k in range(max(2, n // 10)) for e in (0.0, 10.0, 60.0)]
    out.append(Case("N = 1 sample (no variance)", {"exponent": 10.0, "seed": 0, "n": 1}, undefined=True))
    return out


def _lobe_estimate(function):
    def estimate(exponent, seed, n=1_000_000):
        f, L, _ = _lobe_sky(seed, exponent=exponent)
        return function(f, L, np.array([0.0, 0, 1]), exponent, n, np.random.default_rng(seed)).value

    return estimate


def _lobe_closed_form(case):
    return _lobe_sky(case.inputs["seed"], exponent=case.inputs["exponent"])[2]


_LIGHTS = {"square overhead": (np.array([-0.5, -0.5, 1.0]), np.array([0.0, 1, 0]), np.array([1.0, 0, 0])),
           "tilted, off to one side": (np.array([0.5, -0.3, 0.4]), np.array([0.6, 0, 0.5]), np.array([0.0, 0.7, 0]))}


def _light_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = [Case(f"diffuse ρ = 0.6 under a {name} light, L_e = 2, seed {seed + k}", {"light": name, "seed": seed + k})
           for k in range(max(2, n // 10)) for name in _LIGHTS]
    out.append(Case("N = 1 sample (no variance)", {"light": "square overhead", "seed": 0, "n": 1}, undefined=True))
    return out


def _light_estimate(function):
    def estimate(light, seed, n=1_000_000):
        c, a, b = _LIGHTS[light]
        f = lambda wi: brdf.diffuse(0.6, wi, np.broadcast_to([0.0, 0, 1], wi.shape))  # noqa: E731
        return function(f, estimators.AreaLight(c, a, b, 2.0), n, np.random.default_rng(seed)).value

    return estimate


def _light_closed_form(case):
    """(ρ/π) × Lambert's polygon irradiance of the parallelogram (its vertices counter-clockwise from the point)."""
    c, a, b = _LIGHTS[case.inputs["light"]]
    corners = np.array([c, c + b, c + a + b, c + a])
    normal = np.cross(a, b)
    if normal @ (c - 0.0) < 0:  # seen from the origin, order the corners counter-clockwise
        corners = corners[::-1]
    return 0.6 / np.pi * lambert_polygon_irradiance(2.0, corners, np.zeros(3), np.array([0.0, 0, 1]))


def _ao_closed_form(case):
    alpha = case.inputs["alpha"]
    return 0.5 if alpha < 0 else np.cos(alpha) ** 2


def _planck(lam, T):
    """Blackbody spectral radiance B_λ(T) in W m⁻³ sr⁻¹."""
    h, c, k = radiometry.PLANCK, radiometry.LIGHT_SPEED, 1.380649e-23
    with np.errstate(over="ignore"):  # e^(hc/λkT) overflows far in the UV: B_λ = 0 there
        return 2 * h * c**2 / lam**5 / np.expm1(h * c / (lam * k * T))


def _spectrum_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Planck spectra of a few temperatures on a fine log-spaced grid (10 nm – 1 m), and bad grids."""
    out = []
    for T in (300.0, 1000.0, 5778.0, 10_000.0)[: max(1, min(4, n))]:
        lam = np.geomspace(1e-8, 1.0, 40_000)
        out.append(Case(f"blackbody T = {T} K", {"wavelengths": lam, "values": _planck(lam, T)}, {"T": T}))
    out.append(Case("decreasing wavelengths", {"wavelengths": np.array([2.0, 1.0]), "values": np.ones(2)},
                    undefined=True))
    return out


def _photon_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("green, 550 nm", {"wavelength": 550e-9}), Case("visible band", {"wavelength": np.linspace(380e-9,
                                                                                                        780e-9, 9)})]
    out.append(Case(f"{n} random wavelengths", {"wavelength": rng.uniform(1e-9, 1e-3, max(n, 1))}))
    out.append(Case("an X-ray photon, 0.1 nm", {"wavelength": 1e-10}))
    out.append(Case("a radio photon, 1 km", {"wavelength": 1e3}))
    out.append(Case("zero wavelength", {"wavelength": 0.0}, undefined=True))
    return out


def _radiosity_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    return [Case("L = 1", {"radiance": 1.0}), Case("random radiances", {"radiance": rng.uniform(0, 100, 5)}),
            Case("L = 0 (black)", {"radiance": 0.0}), Case("L = 1e6 (a lamp filament)", {"radiance": 1e6}),
            Case("NaN radiance", {"radiance": np.nan}, undefined=True)]


def _cone_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(4, n // 5)):
        L, R, d = rng.uniform(0.5, 5), rng.uniform(0.1, 2), rng.uniform(0.2, 3)
        out.append(Case(f"disk #{i}", {"radiance": L, "radius": R, "distance": d}, "disk"))
    out.append(Case("disk at distance 0", {"radiance": 1.0, "radius": 1.0, "distance": 0.0}, "disk", undefined=True))
    return out


def _sphere_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(4, n // 5)):
        r = rng.uniform(0.1, 1)
        out.append(Case(f"sphere #{i}", {"radiance": rng.uniform(0.5, 5), "radius": r,
                                         "distance": r + rng.uniform(0.05, 3)}, "sphere"))
    out.append(Case("inside the sphere", {"radiance": 1.0, "radius": 1.0, "distance": 0.5}, "sphere", undefined=True))
    return out


def _polygon_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Convex quads and triangles above the point (all vertices at z > 0), seen counter-clockwise."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(4, n // 5)):
        k = 3 + i % 2
        angles = np.sort(rng.uniform(0, 2 * np.pi, k))
        a, b = rng.uniform(0.3, 1.5, 2)  # vertices on an ellipse: a convex polygon
        P = np.stack([np.cos(angles) * a + rng.uniform(-0.5, 0.5), np.sin(angles) * b + rng.uniform(-0.5, 0.5),
                      np.full(k, 1.0)], -1)
        tilt = rng.uniform(-0.3, 0.3)
        P[:, 2] += tilt * P[:, 0]
        out.append(Case(f"{'triangle' if k == 3 else 'quad'} #{i}", {"radiance": rng.uniform(0.5, 3), "vertices": P,
                                                                   "x": np.zeros(3), "n": np.array([0, 0, 1.0])}))
    out.append(Case("a vertex at the receiving point", {"radiance": 1.0, "vertices": np.array(
        [[0.0, 0, 0], [1, 0, 1], [0, 1, 1]]), "x": np.zeros(3), "n": np.array([0, 0, 1.0])}, undefined=True))
    return out


def _point_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case(f"I, d, θ random #{i}", {"intensity": rng.uniform(0.1, 10), "distance": rng.uniform(0.1, 5),
                                         "cos_theta": rng.uniform(0, 1)}) for i in range(max(4, n // 4))]
    out.append(Case("distance 0", {"intensity": 1.0, "distance": 0.0, "cos_theta": 1.0}, undefined=True))
    return out


def _small_patch(case):
    """I·Ω(patch)/A(patch) for a 1e-4·d square patch tilted by θ: the flux density through it (→ I cos θ / d²)."""
    i = case.inputs
    d, c = float(i["distance"]), float(i["cos_theta"])
    s = 1e-4 * d
    normal = np.array([np.sqrt(1 - c * c), 0.0, c])
    e1 = np.cross(normal, [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(normal, e1)
    centre = np.array([0.0, 0.0, d])
    corners = [centre + s / 2 * (a * e1 + b * e2) for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))]

    def triangle_solid_angle(a, b, cc):
        a, b, cc = (x / np.linalg.norm(x) for x in (a, b, cc))
        return 2 * np.arctan2(abs(a @ np.cross(b, cc)), 1 + a @ b + b @ cc + cc @ a)

    omega = triangle_solid_angle(*corners[:3]) + triangle_solid_angle(corners[0], corners[2], corners[3])
    return float(i["intensity"]) * omega / s**2


_MC = Tolerance(3e-3, "N = 10⁶ samples: standard errors ≤ 7.3e-4 here (AO: √(p(1 − p)/N); furnace: 2ρ√(1/12N); "
                      "the lobe with n = 0: 2πρ√(1/12N)); 3e-3 is at least 4 of them")


def _closed(function, name="closed-form"):
    return (Oracle(name, function, _MC, (), domain=lambda c: not c.undefined),)


# ------------------------------------------------------------------------------ the area form (§4.1.3)


def _area_form_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    light = {"radiance": 2.0, "corner": np.array([-0.5, -0.5, 2.0]), "e1": np.array([0.0, 1.0, 0.0]),
             "e2": np.array([1.0, 0.0, 0.0])}  # e1 × e2 = −z: it faces down onto x
    out = [Case("unit square 2 above x, facing it", {**light, "x": np.zeros(3), "n": np.array([0, 0, 1.0])}),
           Case("tilted receiver", {**light, "x": np.array([0.3, -0.2, 0.0]),
                                    "n": np.array([np.sin(0.5), 0.0, np.cos(0.5)])})]
    for k in range(max(3, n // 10)):
        x = np.concatenate([rng.uniform(-0.4, 0.4, 2), [rng.uniform(0.2, 1.5)]])
        tilt = rng.uniform(0, 0.6)
        out.append(Case(f"random receiver #{k}", {**light, "x": x, "n": np.array([np.sin(tilt), 0, np.cos(tilt)])}))
    out.append(Case("a degenerate emitter", {**light, "e2": np.array([0.0, 2.0, 0.0]), "x": np.zeros(3),
                                             "n": np.array([0, 0, 1.0])}, undefined=True))
    return out


def _lambert(case):
    c, a, b = case.inputs["corner"], case.inputs["e1"], case.inputs["e2"]
    polygon = np.array([c, c + b, c + a + b, c + a])  # counter-clockwise seen from below
    return lambert_polygon_irradiance(case.inputs["radiance"], polygon, case.inputs["x"], case.inputs["n"])


# ------------------------------- images: the glowing box (a closed form at every depth) and a room (against Mitsuba)

_GLOW_RHO, _GLOW_LE = 0.6, 0.5
#: Linear sRGB → CIE XYZ row sums (Mitsuba's srgb_to_xyz): the XYZ of a grey radiance L is L times these.
_GREY_XYZ = np.array([0.950456, 1.0, 1.088754])
_WELCH = Tolerance(0.0025, "Monte Carlo: the per-pixel Welch test (family-wise α = 0.01, Šidák-corrected over the "
                           "pixels); at most 0.25% of the pixels may fail (Mitsuba's render-test bar)", measure="welch")


def _glowing_box() -> scene.Scene:
    """The inside of a closed cube whose walls emit L_e and reflect ρ, seen from its centre (numpy only)."""
    V, F = generate.cube(1.0, inward=True)
    camera = scene.Camera(np.diag([-1.0, 1.0, -1.0, 1.0]), 60.0, 4, 4)  # at the origin, looking along −z
    return scene.Scene(V[F], np.zeros(len(F), dtype=int), ("box",), [0], [[_GLOW_RHO] * 3], [0.0], [False],
                       [[_GLOW_LE] * 3], [0.0] * 3, camera)


def _quad(corner, u, v) -> list:
    """Two triangles of the parallelogram corner + [0, 1]² (u, v), counter-clockwise about u × v (its front)."""
    c, u, v = (np.asarray(x, dtype=np.float64) for x in (corner, u, v))
    return [[c, c + u, c + u + v], [c, c + u + v, c + v]]


#: A Cornell-like room [−1, 1]³ open at z = +1: white floor, ceiling and back wall, a red left and a green right
#: wall, a small light under the ceiling, a white block on the floor that casts shadows; (name, albedo, radiance,
#: quads), every front facing into the room (towards the camera for the block). Its 22 triangles are one BVH leaf
#: (``raycast.ONE_LEAF``): the traversal is checked against brute force in tests/rendering/test_raycast.py and on
#: the 2208-triangle furnace against Mitsuba (a 2 × 2 grid per quad, 88 triangles, made each room case 4× slower).
_ROOM = (
    ("white", (0.7, 0.7, 0.7), 0.0, [((-1, -1, -1), (0, 0, 2), (2, 0, 0)),  # floor, +y
                                     ((-1, 1, -1), (2, 0, 0), (0, 0, 2)),  # ceiling, −y
                                     ((-1, -1, -1), (2, 0, 0), (0, 2, 0))]),  # back wall, +z
    ("red", (0.6, 0.1, 0.1), 0.0, [((-1, -1, -1), (0, 2, 0), (0, 0, 2))]),  # left, +x
    ("green", (0.1, 0.6, 0.1), 0.0, [((1, -1, -1), (0, 0, 2), (0, 2, 0))]),  # right, −x
    ("light", (0.0, 0.0, 0.0), 6.0, [((-0.3, 0.98, -0.3), (0.6, 0, 0), (0, 0, 0.6))]),  # −y
    ("block", (0.7, 0.7, 0.7), 0.0, [((-0.6, -0.1, -0.7), (0, 0, 0.5), (0.5, 0, 0)),  # top, +y
                                     ((-0.6, -1, -0.2), (0.5, 0, 0), (0, 0.9, 0)),  # front, +z
                                     ((-0.6, -1, -0.7), (0, 0.9, 0), (0.5, 0, 0)),  # back, −z
                                     ((-0.6, -1, -0.7), (0, 0, 0.5), (0, 0.9, 0)),  # left, −x
                                     ((-0.1, -1, -0.7), (0, 0.9, 0), (0, 0, 0.5))]),  # right, +x
)
_ROOM_PIXELS, _ROOM_FOV = 8, 40.0
_ROOM_CAMERA = np.array([[-1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 3.4], [0, 0, 0, 1]])  # at z = 3.4, looking −z


def _room() -> scene.Scene:
    triangles, shape = [], []
    for k, (_, _, _, quads) in enumerate(_ROOM):
        for q in quads:
            triangles += _quad(*q)
            shape += [k, k]
    S = len(_ROOM)
    camera = scene.Camera(_ROOM_CAMERA, _ROOM_FOV, _ROOM_PIXELS, _ROOM_PIXELS)
    return scene.Scene(np.array(triangles), shape, tuple(name for name, *_ in _ROOM), [0] * S,
                       [rho for _, rho, _, _ in _ROOM], [0.0] * S, [False] * S, [[le] * 3 for _, _, le, _ in _ROOM],
                       [0.0] * 3, camera)


def _arrays(name: str, s: scene.Scene) -> dict:
    """A diffuse scene as the plain arrays from which the Mitsuba side builds its own (``triangle_scene``)."""
    c = s.camera
    return {"name": name, "triangles": s.triangles, "shape": s.shape, "reflectance": s.reflectance,
            "emission": s.emission, "to_world": c.to_world, "x_fov": c.x_fov, "resolution": c.width}


def _mitsuba_integrator(inputs, ours: bool):
    if inputs["integrator"] == "direct":
        return {"type": "fg_direct", "strategy": inputs["strategy"]} if ours else {"type": "direct"}
    if ours and inputs["integrator"] == "recursive":
        return {"type": "fg_recursive", "max_depth": inputs["max_depth"], "N": inputs.get("N", 1),
                "strategy": inputs["strategy"]}
    if ours:
        return {"type": "fg_path", "max_depth": inputs["max_depth"], "strategy": inputs["strategy"]}
    return {"type": "path", "max_depth": inputs["max_depth"]}


def _mitsuba_scene(arrays: dict) -> dict:
    from ..oracles.mitsuba import scenes as mitsuba_scenes

    return mitsuba_scenes.triangle_scene(**{k: v for k, v in arrays.items() if k != "name"})


def _mitsuba_oracle(case):
    """Mitsuba's own ``direct`` or ``path`` (NEE + MIS) at 1024 spp (XYZ moments), on its own scene built from the
    case's arrays."""
    import mitsuba as mi

    from ..oracles.mitsuba import render as mitsuba_render

    mi.set_variant("scalar_rgb")
    return mitsuba_render.render_moments(_mitsuba_scene(case.data), _mitsuba_integrator(case.inputs, ours=False),
                                         1024, case.inputs["seed"] + 1)


@falls_back_to(integrators.render)
def _fast_render_image(scene, integrator, spp, *, seed, max_depth, strategy, N=1, color="xyz"):
    """The same estimator as a Mitsuba integrator (fg_path / fg_direct / fg_recursive) on the same diffuse scene,
    in XYZ."""
    import mitsuba as mi

    from ..fast import integrators as fast_integrators
    from ..oracles.mitsuba import render as mitsuba_render

    if color != "xyz":
        raise ValueError("the fg_* integrators are compared in XYZ (Mitsuba's moments): color='xyz'")
    mi.set_variant(fast_integrators.variant())
    fast_integrators.register()
    inputs = dict(integrator=integrator, max_depth=max_depth, strategy=strategy, seed=seed, N=N)
    return mitsuba_render.render_moments(_mitsuba_scene(_arrays("", scene)), _mitsuba_integrator(inputs, ours=True),
                                         spp, seed + 1)


def _glow_closed_form(case):
    """L_e Σ_{j < M} ρʲ at every pixel (grey, in XYZ), known exactly: variance 0."""
    i = case.inputs
    L = _GLOW_LE * sum(_GLOW_RHO**j for j in range(i["max_depth"] if i["integrator"] != "direct" else 2))
    return integrators.Image(np.broadcast_to(L * _GREY_XYZ, (4, 4, 3)).copy(), np.zeros((4, 4, 3)), 0)


def _render_cases(integrator: str, runs, room, N: int = 1):
    """Cases on the glowing box for (strategy, max_depth) pairs, and on the room for ``room`` (strategy,
    max_depth, spp) triples. The notes' accurate direct lighting (``emitter``) appears in the glowing box only at
    max_depth 2: deeper, its shadow rays from points near the box's edges to the adjacent wall (G ∝ 1/r²) give an
    estimator of unbounded variance — MIS bounds it. BSDF sampling alone is not judged in the room: its pixels
    that find the small light are heavy-tailed, and a few hundred samples underestimate their variance."""

    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        glowing, room_scene = _glowing_box(), _room()
        glowing_data, room_data = _arrays("glowing-box", glowing), _arrays("room", room_scene)
        out = []
        for k, (strategy, depth) in enumerate(runs):
            spp = {"bsdf": 16, "mis": 1024}.get(strategy, 4096)  # cosine sampling is exact here: 16 suffice
            out.append(Case(f"glowing box: {integrator}, {strategy}, max_depth {depth}, {spp} spp, seed {seed + k}",
                            {"scene": glowing, "integrator": integrator, "spp": spp, "seed": seed + k,
                             "max_depth": depth, "strategy": strategy, "N": N, "color": "xyz"}, glowing_data))
        for k, (strategy, depth, spp) in enumerate(room):
            out.append(Case(f"room: {integrator}, {strategy}, max_depth {depth}, {spp} spp, seed {seed + k}",
                            {"scene": room_scene, "integrator": integrator, "spp": spp, "seed": seed + k,
                             "max_depth": depth, "strategy": strategy, "N": N, "color": "xyz"}, room_data))
        out.append(Case("spp = 0", {"scene": glowing, "integrator": integrator, "spp": 0, "seed": 0, "max_depth": 2,
                                    "strategy": "bsdf", "N": N, "color": "xyz"}, glowing_data, undefined=True))
        return out

    return cases


def _render_oracles():
    return (Oracle("closed-form", _glow_closed_form, _WELCH, (),
                   domain=lambda c: not c.undefined and c.data["name"] == "glowing-box"),
            Oracle("mitsuba", _mitsuba_oracle, _WELCH, ("mitsuba",), domain=lambda c: not c.undefined))


_RENDER_FUNCTIONS = ("fgraphics.rendering.integrators.render", "fgraphics.rendering.scene.scene_from_mitsuba",
                     "fgraphics.rendering.scene.camera_rays", "fgraphics.rendering.raycast.build_bvh",
                     "fgraphics.rendering.raycast.intersect", "fgraphics.rendering.raycast.occluded",
                     "fgraphics.rendering.validation.welch_test", "fgraphics.rendering.validation.xyz_from_rgb",
                     "fgraphics.fast.integrators.register", "fgraphics.fast.integrators.variant",
                     "fgraphics.fast.lobe_bsdf.register")


def _render_item(id, notes, title, cases, functions=("fgraphics.rendering.integrators.render",)) -> Derivation:
    """A rendering item: images of the glowing box (against its closed form and Mitsuba) and of the room (against
    Mitsuba), each judged pixel by pixel by the Welch test; the fg_* integrators as the fast path."""
    return Derivation(id, notes, title, "implemented", reference=integrators.render, functions=functions, cases=cases,
                      tolerance=Tolerance(1e-15, "the same samples from the same seed"), oracles=_render_oracles(),
                      fast=_fast_render_image, fast_tolerance=_WELCH)


# ------------------------------------------------ Monte Carlo items: how an estimator written by someone else is judged

#: samples per run when a subject's estimator is judged (32 runs per case: 6.4·10⁵ samples, standard errors ~5e-4)
_SUBJECT_N = 20_000


def _scene_arguments(case: Case) -> dict:
    """brdf(ωᵢ), radiance(ωᵢ) and n of the case's named scene (n = 1 on the case that must be refused)."""
    f, L, _ = _SCENES[case.inputs["scene"]](case.inputs["seed"])
    return {"brdf": f, "radiance": L, "n": case.inputs.get("n", _SUBJECT_N)}


def _grid_arguments(case: Case) -> dict:
    args = _scene_arguments(case)
    side = int(np.sqrt(args.pop("n")))
    return {**args, "n_u": side, "n_v": side}


def _lobe_arguments(case: Case) -> dict:
    f, L, _ = _lobe_sky(case.inputs["seed"], exponent=case.inputs["exponent"])
    return {"brdf": f, "radiance": L, "wr": np.array([0.0, 0, 1]), "n_lobe": case.inputs["exponent"],
            "n": case.inputs.get("n", _SUBJECT_N)}


def _light_arguments(case: Case) -> dict:
    c, a, b = _LIGHTS[case.inputs["light"]]
    return {"brdf": lambda wi: brdf.diffuse(0.6, wi, np.broadcast_to([0.0, 0, 1], wi.shape)),
            "light": estimators.AreaLight(c, a, b, 2.0), "n": case.inputs.get("n", _SUBJECT_N)}


def _ao_arguments(case: Case) -> dict:
    alpha = case.inputs["alpha"]

    def visible(wi):
        return wi[..., 0] >= 0 if alpha < 0 else np.arccos(np.clip(wi[..., 2], -1, 1)) > alpha

    return {"visible": visible, "n": case.inputs.get("n", _SUBJECT_N), "sampling_kind": case.inputs["sampling_kind"]}


DERIVATIONS = (
    Derivation("sec-4.1.1-photon-energy", "§4.1.1", "Photon energy q = hf = hc/λ", "implemented",
               reference=radiometry.photon_energy, cases=_photon_cases,
               tolerance=Tolerance(1e-15, "one division"),
               oracles=(Oracle("scipy", scipy_radiometry.photon_energy, Tolerance(1e-15, "scipy.constants h, c (exact SI)"),
                               ("scipy",), domain=lambda c: not c.undefined),)),
    Derivation("def-4.1.1", "Definition 4.1.1", "Spectral energy distribution: Q[λ₀, λ₁] = ∫ Q_λ dλ",
               "implemented", reference=radiometry.integrate_spectrum, cases=_spectrum_cases,
               tolerance=Tolerance(1e-12, "a sum of 40 000 terms: rounding"),
               oracles=(Oracle("scipy", scipy_radiometry.trapezoid, Tolerance(1e-12, "scipy.integrate.trapezoid: rounding"),
                               ("scipy",), domain=lambda c: not c.undefined),)),
    Derivation("def-4.1.2", "Definition 4.1.2", "Radiant power Φ = ∫ Φ_λ dλ (the Stefan–Boltzmann check)",
               "implemented", reference=radiometry.integrate_spectrum,
               functions=("fgraphics.rendering.radiometry.integrate_spectrum",), cases=_spectrum_cases,
               tolerance=Tolerance(1e-12, "rounding"),
               oracles=(Oracle("stefan-boltzmann", scipy_radiometry.stefan_boltzmann_radiance,
                               Tolerance(1e-6, "trapezoid on 40 000 log-spaced samples from 10 nm to 1 m: "
                                               "discretisation and truncated tails, measured 3.5e-8 relative"),
                               ("scipy",), domain=lambda c: not c.undefined),)),
    Derivation("def-4.1.3", "Definition 4.1.3", "Radiant intensity and the inverse square law H = I cos θ / d²",
               "implemented", reference=radiometry.point_source_irradiance, cases=_point_cases,
               tolerance=Tolerance(1e-15, "two operations"),
               oracles=(Oracle("small-patch", _small_patch,
                               Tolerance(1e-7, "I Ω/A for a patch of side 1e-4 d: O((s/d)²) = 1e-8 from the limit"), (),
                               domain=lambda c: not c.undefined),)),
    Derivation("def-4.1.4", "Definition 4.1.4", "Radiance: irradiance from a disk (∫ L cos θ dω)",
               "implemented", reference=radiometry.disk_irradiance,
               functions=("fgraphics.rendering.radiometry.disk_irradiance",
                          "fgraphics.rendering.radiometry.sphere_irradiance",
                          "fgraphics.rendering.radiometry.polygon_irradiance"),
               cases=_cone_cases, tolerance=Tolerance(1e-14, "a few operations"),
               oracles=(Oracle("scipy-quadrature", scipy_radiometry.cone_irradiance, Tolerance(1e-10, "dblquad at 1e-13"),
                               ("scipy",), domain=lambda c: not c.undefined),)),
    Derivation("sec-4.1.1-sphere-irradiance", "§4.1.1", "Irradiance facing a spherical source π L (r/d)²",
               "implemented", reference=radiometry.sphere_irradiance, cases=_sphere_cases,
               tolerance=Tolerance(1e-14, "a few operations"),
               oracles=(Oracle("scipy-quadrature", scipy_radiometry.cone_irradiance, Tolerance(1e-10, "dblquad at 1e-13"),
                               ("scipy",), domain=lambda c: not c.undefined),)),
    Derivation("sec-4.1.3-polygon-irradiance", "§4.1.3", "Irradiance from a polygonal Lambertian emitter (area form)",
               "implemented", reference=radiometry.polygon_irradiance, cases=_polygon_cases,
               tolerance=Tolerance(1e-13, "a few arctangents"),
               oracles=(Oracle("scipy-quadrature", scipy_radiometry.polygon_irradiance_quadrature,
                               Tolerance(1e-8, "dblquad of cos θ_i cos θ_s / r² dA at 1e-11"), ("scipy",),
                               domain=lambda c: not c.undefined),)),
    Derivation("def-4.1.5", "Definition 4.1.5", "Surface radiance: the radiosity of a Lambertian emitter E = π L",
               "implemented", reference=radiometry.lambertian_radiosity, cases=_radiosity_cases,
               tolerance=Tolerance(1e-15, "one product"),
               oracles=(Oracle("scipy-quadrature", scipy_radiometry.radiosity_quadrature, Tolerance(1e-12, "dblquad at 1e-13"),
                               ("scipy",), domain=lambda c: not c.undefined),)),
    Derivation("def-4.1.6", "Definition 4.1.6", "BRDF: diffuse ρ/π, the notes' lobe, the perfect mirror",
               "implemented", reference=brdf.diffuse,
               functions=("fgraphics.rendering.brdf.diffuse", "fgraphics.rendering.brdf.lobe",
                          "fgraphics.rendering.brdf.lobe_albedo_bound", "fgraphics.rendering.brdf.reflect"),
               cases=_diffuse_cases, tolerance=Tolerance(1e-15, "ρ/π: one division"),
               oracles=(Oracle("mitsuba", mitsuba_sampling.diffuse_bsdf, _FLOAT32, ("mitsuba",), domain=lambda c: not c.undefined),)),
    Derivation("sec-4.1.2-mirror-brdf", "§4.1.2", "Perfect mirror ρ δ(ω_r − R(ω_i))/cos θ_i as a sampled event",
               "implemented", reference=_mirror, public=brdf.sample_mirror,
               functions=("fgraphics.rendering.brdf.sample_mirror",),
               cases=_mirror_cases, tolerance=Tolerance(1e-15, "a sign flip"),
               oracles=(Oracle("mitsuba", mitsuba_sampling.mirror_conductor,
                               Tolerance(1e-6, "Mitsuba's conductor in float32: rounding of the reflected direction"),
                               ("mitsuba",),
                               domain=lambda c: not c.undefined),)),
    Derivation("sec-4.2.1-hemisphere-sampling", "§4.2.1", "Uniform and cosine-weighted hemisphere warps and pdfs",
               "implemented", reference=sampling.sample_cosine_hemisphere, fast=fast_sampling.sample_cosine_hemisphere,
               fast_tolerance=_FAST,
               functions=("fgraphics.rendering.sampling.sample_cosine_hemisphere",
                          "fgraphics.fast.sampling.sample_cosine_hemisphere",
                          "fgraphics.rendering.sampling.cosine_hemisphere_pdf",
                          "fgraphics.rendering.sampling.invert_cosine_hemisphere",
                          "fgraphics.rendering.sampling.square_to_disk_concentric",
                          "fgraphics.rendering.sampling.disk_concentric_to_square",
                          "fgraphics.rendering.sampling.stratified_samples", "fgraphics.rendering.sampling.frame",
                          "fgraphics.rendering.sampling.sample_lobe", "fgraphics.rendering.sampling.lobe_pdf",
                          "fgraphics.rendering.sampling.invert_lobe"),
               cases=_square_cases, tolerance=Tolerance(1e-15, "a few float64 operations"),
               oracles=(Oracle("mitsuba", mitsuba_sampling.cosine_hemisphere, _FLOAT32, ("mitsuba",),
                               domain=lambda c: not c.undefined),)),
    Derivation("sec-4.2.1-uniform-hemisphere-sampling", "§4.2.1", "Uniform hemisphere warp and pdf 1/2π",
               "implemented", reference=sampling.sample_uniform_hemisphere, fast=fast_sampling.sample_uniform_hemisphere,
               fast_tolerance=_FAST,
               functions=("fgraphics.rendering.sampling.sample_uniform_hemisphere",
                          "fgraphics.fast.sampling.sample_uniform_hemisphere",
                          "fgraphics.rendering.sampling.uniform_hemisphere_pdf",
                          "fgraphics.rendering.sampling.invert_uniform_hemisphere"),
               cases=_square_cases, tolerance=Tolerance(1e-15, "a few float64 operations"),
               oracles=(Oracle("mitsuba", mitsuba_sampling.uniform_hemisphere, _FLOAT32, ("mitsuba",),
                               domain=lambda c: not c.undefined),)),
    Derivation("sec-4.2.1-sphere-sampling", "§4.2.1", "Uniform sphere warp and pdf 1/4π", "implemented",
               reference=sampling.sample_uniform_sphere, fast=fast_sampling.sample_uniform_sphere,
               fast_tolerance=_FAST,
               functions=("fgraphics.rendering.sampling.sample_uniform_sphere",
                          "fgraphics.fast.sampling.sample_uniform_sphere",
                          "fgraphics.rendering.sampling.uniform_sphere_pdf",
                          "fgraphics.rendering.sampling.invert_uniform_sphere"),
               cases=_square_cases, tolerance=Tolerance(1e-15, "a few float64 operations"),
               oracles=(Oracle("mitsuba", mitsuba_sampling.uniform_sphere, _FLOAT32, ("mitsuba",),
                               domain=lambda c: not c.undefined),)),
    Derivation("sec-4.1.3-area-sampling", "§4.1.3", "Area sampling of emitters (triangle, parallelogram), dω ↔ dA",
               "implemented", reference=sampling.sample_uniform_triangle,
               fast=fast_sampling.sample_uniform_triangle, fast_tolerance=_FAST,
               functions=("fgraphics.rendering.sampling.sample_uniform_triangle",
                          "fgraphics.fast.sampling.sample_uniform_triangle",
                          "fgraphics.rendering.sampling.uniform_triangle_pdf",
                          "fgraphics.rendering.sampling.invert_uniform_triangle",
                          "fgraphics.rendering.sampling.sample_parallelogram",
                          "fgraphics.rendering.sampling.parallelogram_pdf",
                          "fgraphics.rendering.sampling.solid_angle_pdf"),
               cases=_triangle_cases, tolerance=Tolerance(1e-15, "a few float64 operations"),
               oracles=(Oracle("mitsuba", mitsuba_sampling.uniform_triangle, _FLOAT32, ("mitsuba",),
                               domain=lambda c: not c.undefined),)),
    Derivation("sec-4.1.3-rendering-equation", "§4.1.3", "Reflection equation in area form: dω = cos θ_s dA/r², G",
               "implemented", reference=integrators.irradiance_area_form,
               functions=("fgraphics.rendering.integrators.irradiance_area_form",
                          "fgraphics.rendering.integrators.geometry_term"),
               cases=_area_form_cases, tolerance=Tolerance(1e-9, "adaptive quadrature, epsrel 1e-11"),
               oracles=(Oracle("closed-form", _lambert, Tolerance(1e-9, "dblquad of the area form, epsrel 1e-11"), (),
                               domain=lambda c: not c.undefined),)),
    _render_item("def-4.2.1", "Definition 4.2.1", "Direct illumination: emitter, BSDF and MIS sampling",
                 _render_cases("direct", (("bsdf", 2), ("emitter", 2), ("mis", 2)),
                               room=(("mis", 2, 512), ("emitter", 2, 512)))),
    _render_item("def-4.2.2", "Definition 4.2.2", "Global illumination: paths to depth M, next-event estimation",
                 _render_cases("path", (("mis", 3), ("mis", 5), ("bsdf", 3)), room=(("mis", 4, 512), ("mis", 3, 512)))),
    Derivation("def-4.2.3", "Definition 4.2.3", "Ambient occlusion A = (1/π) ∫ V cos θ dω", "implemented",
               reference=_ao, functions=("fgraphics.rendering.estimators.ambient_occlusion",
                                         "fgraphics.fast.estimators.ambient_occlusion"), cases=_ao_cases,
               fast=_fast_ao, fast_tolerance=_SAME_SAMPLES,
               tolerance=Tolerance(1e-15, "the same samples from the same seed"), oracles=_closed(_ao_closed_form),
               monte_carlo=MonteCarlo(estimators.ambient_occlusion, _ao_arguments, _ao_closed_form)),
    Derivation("sec-4.2.1-uniform-estimator", "§4.2.1", "Uniform hemisphere estimator (2π/N) Σ f L cos θ",
               "implemented", reference=_uniform,
               functions=("fgraphics.rendering.estimators.estimate_uniform",
                          "fgraphics.fast.estimators.estimate_uniform"),
               fast=_fast_uniform, fast_tolerance=Tolerance(1e-12, "the same samples, drjit warps: rounding"),
               cases=_estimator_cases, tolerance=Tolerance(1e-15, "the same samples from the same seed"),
               oracles=_closed(_closed_form),
               monte_carlo=MonteCarlo(estimators.estimate_uniform, _scene_arguments, _closed_form)),
    Derivation("sec-4.2.1-stratified-estimator", "§4.2.1", "Stratified (jittered) estimator", "implemented",
               reference=_stratified, functions=("fgraphics.rendering.estimators.estimate_stratified",
                                                 "fgraphics.fast.estimators.estimate_stratified"),
               fast=_fast_stratified, fast_tolerance=_SAME_SAMPLES,
               cases=_estimator_cases, tolerance=Tolerance(1e-15, "the same samples from the same seed"),
               oracles=_closed(_closed_form),
               monte_carlo=MonteCarlo(estimators.estimate_stratified, _grid_arguments, _closed_form)),
    Derivation("sec-4.2.1-importance-estimator", "§4.2.1", "Importance-sampled estimators (cosine, BRDF lobe)",
               "implemented", reference=_cosine,
               fast=_fast_cosine, fast_tolerance=Tolerance(1e-12, "the same samples, drjit warps: rounding"),
               functions=("fgraphics.rendering.estimators.estimate_cosine",
                          "fgraphics.fast.estimators.estimate_cosine"),
               cases=_estimator_cases, tolerance=Tolerance(1e-15, "the same samples from the same seed"),
               oracles=_closed(_closed_form),
               monte_carlo=MonteCarlo(estimators.estimate_cosine, _scene_arguments, _closed_form)),
    Derivation("sec-4.2.1-lobe-estimator", "§4.2.1", "BRDF importance sampling of the notes' lobe",
               "implemented", reference=_lobe_estimate(estimators.estimate_lobe),
               functions=("fgraphics.rendering.estimators.estimate_lobe", "fgraphics.fast.estimators.estimate_lobe",
                          "fgraphics.fast.sampling.sample_lobe"),
               fast=_lobe_estimate(fast_estimators.estimate_lobe), fast_tolerance=_SAME_SAMPLES,
               cases=_lobe_cases, tolerance=Tolerance(1e-15, "the same samples from the same seed"),
               oracles=_closed(_lobe_closed_form),
               monte_carlo=MonteCarlo(estimators.estimate_lobe, _lobe_arguments, _lobe_closed_form)),
    Derivation("sec-4.2.1-emitter-estimator", "§4.2.1", "Emitter sampling of an area light (p_ω = p_A r²/|cos θ_s|)",
               "implemented", reference=_light_estimate(estimators.estimate_emitter),
               functions=("fgraphics.rendering.estimators.estimate_emitter",
                          "fgraphics.fast.estimators.estimate_emitter", "fgraphics.fast.sampling.sample_parallelogram"),
               fast=_light_estimate(fast_estimators.estimate_emitter), fast_tolerance=_SAME_SAMPLES,
               cases=_light_cases, tolerance=Tolerance(1e-15, "the same samples from the same seed"),
               oracles=_closed(_light_closed_form),
               monte_carlo=MonteCarlo(estimators.estimate_emitter, _light_arguments, _light_closed_form)),
    Derivation("sec-4.2.1-mis-estimator", "§4.2.1", "Multiple importance sampling of direct light (balance heuristic)",
               "implemented", reference=_light_estimate(estimators.estimate_mis),
               functions=("fgraphics.rendering.estimators.estimate_mis", "fgraphics.fast.estimators.estimate_mis"),
               fast=_light_estimate(fast_estimators.estimate_mis), fast_tolerance=_SAME_SAMPLES,
               cases=_light_cases, tolerance=Tolerance(1e-15, "the same samples from the same seed"),
               oracles=_closed(_light_closed_form),
               monte_carlo=MonteCarlo(estimators.estimate_mis, _light_arguments, _light_closed_form)),
    _render_item("sec-4.2.2-recursive-ray-tracing", "§4.2.2", "Recursive ray tracing: N scatter rays, depth M",
                 _render_cases("recursive", (("bsdf", 2), ("bsdf", 3), ("emitter", 2)), room=(("emitter", 3, 512),),
                               N=3)),
    _render_item("sec-4.2.2-path-tracing", "§4.2.2", "Path tracing (N = 1), with and without accurate direct lighting",
                 _render_cases("path", (("bsdf", 1), ("bsdf", 4), ("emitter", 2)), room=(("emitter", 3, 512),)),
                 _RENDER_FUNCTIONS),
)
