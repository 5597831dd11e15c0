"""Case families for chapter 4: points and directions for the warps and BRDFs, radiometric configurations (spectra,
photons, cones, spheres, polygons, point sources, radiosity), estimator scenes (the white furnace, a sky, the lobe
under a sky, square and triangle lights), and the scenes the renderer items draw: the glowing box (a closed form at
every depth) and a Cornell-like room as plain arrays."""

from __future__ import annotations

import numpy as np

from ...fast import estimators as fast_estimators
from ...fast import falls_back_to
from ...fast import integrators as fast_integrators
from ...mesh import generate
from ...oracles.mitsuba import render as mitsuba_render
from ...rendering import brdf, estimators, integrators, radiometry, sampling, scene
from ..core import Case


def square_cases(n: int = 20, seed: int = 0, **extra) -> list[Case]:
    """Uniform [0, 1]² samples: the corners, the centre, the diagonals (where the concentric map switches), random."""
    rng = np.random.default_rng(seed)
    fixed = np.array([[0.5, 0.5], [0.0, 0.0], [1.0, 1.0], [0.3, 0.7], [0.7, 0.3], [0.25, 0.25], [0.9, 0.1]])
    out = [Case(f"u = {tuple(u)}", {"u": u, **extra}) for u in fixed]
    out.append(Case(f"batch of {max(n, 2)} random u", {"u": rng.uniform(size=(max(n, 2), 2)), **extra}))
    out.append(Case("u outside [0, 1]²", {"u": np.array([1.5, 0.2]), **extra}, undefined=True))
    return out


def triangle_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    corners = {"p0": np.array([0.0, 0, 0]), "p1": np.array([2.0, 0, 1]), "p2": np.array([0.0, 1, -1])}
    out = square_cases(n, seed, **corners)
    out.append(Case("a degenerate triangle", {"u": rng.uniform(size=2), "p0": np.zeros(3), "p1": np.ones(3),
                                              "p2": 2 * np.ones(3)}, undefined=True))
    return out


def mirror_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("normal viewing, ρ = 1", {"rho": 1.0, "wr": np.array([0, 0, 1.0])})]
    out.append(Case(f"{max(n, 2)} random viewing directions, ρ = 0.6",
                    {"rho": 0.6, "wr": sampling.sample_cosine_hemisphere(rng.uniform(size=(max(n, 2), 2)))}))
    out.append(Case("grazing view, ρ = 0.9", {"rho": 0.9, "wr": np.array([np.sqrt(1 - 1e-4), 0.0, 1e-2])}))
    out.append(Case("a black mirror, ρ = 0", {"rho": 0.0, "wr": np.array([0.6, 0.0, 0.8])}))
    out.append(Case("viewing from below the mirror", {"rho": 0.5, "wr": np.array([0, 0, -1.0])}, undefined=True))
    return out


def diffuse_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(4, n // 4)):
        wi = sampling.sample_uniform_sphere(rng.uniform(size=(6, 2)))  # half below the horizon: f_r = 0 there
        wr = sampling.sample_cosine_hemisphere(rng.uniform(size=(6, 2)))
        if i % 2:  # ω_r below the horizon too: f_r = 0 there whichever side ω_i is
            wr = sampling.sample_uniform_sphere(rng.uniform(size=(6, 2)))
        out.append(Case(f"ρ random, 6 direction pairs #{i}{', ω_r on the whole sphere' if i % 2 else ''}",
                        {"rho": float(rng.uniform()), "wi": wi, "wr": wr}))
    out.append(Case("ρ = 1.2 (not an albedo)", {"rho": 1.2, "wi": np.array([0, 0, 1.0]), "wr": np.array([0, 0, 1.0])},
                    undefined=True))
    return out


#: The estimator scenes: a diffuse f_r = ρ/π at the origin (n̂ = z) under a sky L_f(ω); ``case.data`` carries these
#: parameters, from which the closed form (:mod:`fgraphics.oracles.closed_form.rendering`) computes L_r.
SKIES = {"furnace": {"rho": 0.7, "sky": "constant"}, "sky": {"rho": 0.5, "sky": "1 + cos θ"},
         "tilted sky": {"rho": 0.6, "sky": "1 + (ω_x + ω_y)/2"}}
_SKY_RADIANCE = {"constant": lambda wi: np.ones(wi.shape[:-1]), "1 + cos θ": lambda wi: 1 + wi[..., 2],
                 "1 + (ω_x + ω_y)/2": lambda wi: 1 + (wi[..., 0] + wi[..., 1]) / 2}


def diffuse_under_sky(scene: str):
    """(f_r(ω_i), L_f(ω_i)) of the named scene of :data:`SKIES`."""
    rho, sky = SKIES[scene]["rho"], SKIES[scene]["sky"]
    return (lambda wi: brdf.diffuse(rho, wi, np.broadcast_to([0.0, 0, 1], wi.shape)), _SKY_RADIANCE[sky])


def estimator_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = []
    for k in range(max(2, n // 10)):
        out.append(Case(f"white furnace ρ = 0.7 (L_r = ρ), seed {seed + k}", {"scene": "furnace", "seed": seed + k},
                        data=SKIES["furnace"]))
        out.append(Case(f"sky L_f = 1 + cos θ, ρ = 0.5 (L_r = 5/6), seed {seed + k}",
                        {"scene": "sky", "seed": seed + k}, data=SKIES["sky"]))
        out.append(Case(f"tilted sky L_f = 1 + (ω_x + ω_y)/2, not symmetric about n̂, ρ = 0.6 (L_r = ρ), seed "
                        f"{seed + k}", {"scene": "tilted sky", "seed": seed + k}, data=SKIES["tilted sky"]))
    out.append(Case("N = 1 sample (no variance)", {"scene": "furnace", "seed": 0, "n": 1}, data=SKIES["furnace"],
                    undefined=True))
    return out


def ao_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = []
    for k in range(max(2, n // 10)):
        for alpha in (0.0, 0.4, 1.0):
            out.append(Case(f"open only beyond θ > {alpha} (A = cos²{alpha}), cosine, seed {seed + k}",
                            {"alpha": alpha, "seed": seed + k, "sampling_kind": "cosine"}))
        out.append(Case(f"half space x < 0 occluded (A = 1/2), uniform, seed {seed + k}",
                        {"alpha": -1.0, "seed": seed + k, "sampling_kind": "uniform"}))
        out.append(Case(f"open only beyond θ > 0.7 (A = cos²0.7), uniform: the cos θ weight matters, seed {seed + k}",
                        {"alpha": 0.7, "seed": seed + k, "sampling_kind": "uniform"}))
    out.append(Case("unknown sampling", {"alpha": 0.0, "seed": 0, "sampling_kind": "stratified"}, undefined=True))
    return out


#: the lobe's albedo ρ in the lobe cases
LOBE_RHO = 0.4


def lobe_under_unit_sky(exponent: float):
    """(f_r(ω_i), L_f(ω_i)): the notes' lobe with ρ = :data:`LOBE_RHO` seen from the normal (ω_r = n̂, so
    R(ω_i)·ω_r = cos θ_i) under a unit sky."""
    return (lambda wi: brdf.lobe(LOBE_RHO, exponent, wi, np.broadcast_to([0.0, 0, 1], wi.shape)),
            lambda wi: np.ones(wi.shape[:-1]))


def lobe_cases(n: int = 20, seed: int = 0) -> list[Case]:
    out = [Case(f"lobe ρ = 0.4, n = {e}, seen from n̂, unit sky (L_r = 2πρ/(n + 2)), seed {seed + k}",
                {"exponent": e, "seed": seed + k}, data={"rho": LOBE_RHO})
           for k in range(max(2, n // 10)) for e in (0.0, 10.0, 60.0)]
    out.append(Case("N = 1 sample (no variance)", {"exponent": 10.0, "seed": 0, "n": 1}, data={"rho": LOBE_RHO},
                    undefined=True))
    return out


#: parallelogram lights (corner c, edges e1, e2) over a diffuse ρ at the origin, n̂ = z, with their emitted L_e
LIGHTS = {"square overhead": (np.array([-0.5, -0.5, 1.0]), np.array([0.0, 1, 0]), np.array([1.0, 0, 0])),
          "tilted, off to one side": (np.array([0.5, -0.3, 0.4]), np.array([0.6, 0, 0.5]), np.array([0.0, 0.7, 0]))}
LIGHT_RHO, LIGHT_LE = 0.6, 2.0


def light_cases(n: int = 20, seed: int = 0) -> list[Case]:
    def data(name):
        c, e1, e2 = LIGHTS[name]
        return {"corner": c, "e1": e1, "e2": e2, "rho": LIGHT_RHO, "L_e": LIGHT_LE}

    out = [Case(f"diffuse ρ = 0.6 under a {name} light, L_e = 2, seed {seed + k}", {"light": name, "seed": seed + k},
                data=data(name)) for k in range(max(2, n // 10)) for name in LIGHTS]
    out.append(Case("N = 1 sample (no variance)", {"light": "square overhead", "seed": 0, "n": 1},
                    data=data("square overhead"), undefined=True))
    return out


def planck(lam, T):
    """Blackbody spectral radiance B_λ(T) in W m⁻³ sr⁻¹."""
    h, c, k = radiometry.PLANCK, radiometry.LIGHT_SPEED, 1.380649e-23
    with np.errstate(over="ignore"):  # e^(hc/λkT) overflows far in the UV: B_λ = 0 there
        return 2 * h * c**2 / lam**5 / np.expm1(h * c / (lam * k * T))


def spectrum_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Planck spectra of a few temperatures on a fine log-spaced grid (10 nm – 1 m), and bad grids."""
    out = []
    for T in (300.0, 1000.0, 5778.0, 10_000.0)[: max(1, min(4, n))]:
        lam = np.geomspace(1e-8, 1.0, 40_000)
        out.append(Case(f"blackbody T = {T} K", {"wavelengths": lam, "values": planck(lam, T)}, {"T": T}))
    out.append(Case("decreasing wavelengths", {"wavelengths": np.array([2.0, 1.0]), "values": np.ones(2)},
                    undefined=True))
    return out


def band_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Spectral densities Q_λ over a band [λ₀, λ₁] of the visible (380–780 nm) on non-uniform grids: linear ones
    Q_λ = a + bλ (``case.data`` holds a, b: Q[λ₀, λ₁] = a(λ₁ − λ₀) + b(λ₁² − λ₀²)/2, which the trapezoid rule
    gives exactly), measured-like positive samples, and bad grids."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(max(2, n // 4)):
        lo, hi = np.sort(rng.uniform(380e-9, 780e-9, 2))
        lam = np.sort(np.r_[lo, hi, rng.uniform(lo, hi, 30)])
        a, b = float(rng.uniform(0, 2)), float(rng.uniform(-1, 1) / (hi - lo))
        out.append(Case(f"linear Q_λ = a + bλ on [{lo * 1e9:.0f}, {hi * 1e9:.0f}] nm, 32 uneven samples #{k}",
                        {"wavelengths": lam, "values": a + b * lam}, {"a": a, "b": b}))
        out.append(Case(f"measured-like Q_λ on [{lo * 1e9:.0f}, {hi * 1e9:.0f}] nm, 32 uneven samples #{k}",
                        {"wavelengths": lam, "values": rng.uniform(0.1, 3.0, len(lam))}))
    out.append(Case("a repeated wavelength", {"wavelengths": np.array([4e-7, 5e-7, 5e-7]), "values": np.ones(3)},
                    undefined=True))
    out.append(Case("one sample", {"wavelengths": np.array([5e-7]), "values": np.ones(1)}, undefined=True))
    return out


def photon_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case("green, 550 nm", {"wavelength": 550e-9}), Case("visible band", {"wavelength": np.linspace(380e-9,
                                                                                                        780e-9, 9)})]
    out.append(Case(f"{n} random wavelengths", {"wavelength": rng.uniform(1e-9, 1e-3, max(n, 1))}))
    out.append(Case("an X-ray photon, 0.1 nm", {"wavelength": 1e-10}))
    out.append(Case("a radio photon, 1 km", {"wavelength": 1e3}))
    out.append(Case("zero wavelength", {"wavelength": 0.0}, undefined=True))
    return out


def radiosity_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    return [Case("L = 1", {"radiance": 1.0}), Case("random radiances", {"radiance": rng.uniform(0, 100, 5)}),
            Case("L = 0 (black)", {"radiance": 0.0}), Case("L = 1e6 (a lamp filament)", {"radiance": 1e6}),
            Case("NaN radiance", {"radiance": np.nan}, undefined=True)]


def cone_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(4, n // 5)):
        L, R, d = rng.uniform(0.5, 5), rng.uniform(0.1, 2), rng.uniform(0.2, 3)
        out.append(Case(f"disk #{i}", {"radiance": L, "radius": R, "distance": d}, "disk"))
    out.append(Case("disk at distance 0", {"radiance": 1.0, "radius": 1.0, "distance": 0.0}, "disk", undefined=True))
    return out


def sphere_cases(n: int = 20, seed: int = 0) -> list[Case]:
    """Spheres near and far (r/d from 0.95 to 1e-4, where π L (1 − cos²α) cancels), and one around the point."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(max(4, n // 5)):
        r = rng.uniform(0.1, 1)
        out.append(Case(f"sphere #{i}", {"radiance": rng.uniform(0.5, 5), "radius": r,
                                         "distance": r + rng.uniform(0.05, 3)}, "sphere"))
    for ratio in (0.95, 1e-2, 1e-4):
        out.append(Case(f"a sphere at r/d = {ratio:g}", {"radiance": 2.0, "radius": ratio * 3.0, "distance": 3.0},
                        "sphere"))
    out.append(Case("inside the sphere", {"radiance": 1.0, "radius": 1.0, "distance": 0.5}, "sphere", undefined=True))
    return out


def sphere_conditioning(inputs: dict) -> float:
    """(d/r)²: how many times π L (1 − cos²α), a right form of π L (r/d)², amplifies rounding (1 − cos²α cancels
    as cos α → 1)."""
    return float(np.max((np.asarray(inputs["distance"]) / np.asarray(inputs["radius"])) ** 2))


def polygon_cases(n: int = 20, seed: int = 0) -> list[Case]:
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
    for i in range(max(3, n // 5)):  # the same polygons seen from a receiver anywhere, facing anywhere
        base = out[i % len(out)].inputs
        R = np.linalg.qr(rng.normal(size=(3, 3)))[0]
        R *= np.sign(np.linalg.det(R))  # a rotation: the polygon stays counter-clockwise seen from x
        x = rng.uniform(-3, 3, 3)
        out.append(Case(f"{base['vertices'].shape[0]}-gon seen from a receiver at {np.round(x, 2)} facing "
                        f"{np.round(R[:, 2], 2)} #{i}", {"radiance": base["radiance"], "vertices": base["vertices"] @ R.T + x,
                                                          "x": x, "n": R[:, 2]}))
    out.append(Case("a vertex at the receiving point", {"radiance": 1.0, "vertices": np.array(
        [[0.0, 0, 0], [1, 0, 1], [0, 1, 1]]), "x": np.zeros(3), "n": np.array([0, 0, 1.0])}, undefined=True))
    out.append(Case("a triangle across the receiver's horizon (Lambert's formula needs it clipped)",
                    {"radiance": 1.0, "vertices": np.array([[0.0, 0, 1], [1, 0, -0.5], [0, 1, 1]]), "x": np.zeros(3),
                     "n": np.array([0, 0, 1.0])}, undefined=True))
    return out


def point_cases(n: int = 20, seed: int = 0) -> list[Case]:
    rng = np.random.default_rng(seed)
    out = [Case(f"I, d, θ random #{i}", {"intensity": rng.uniform(0.1, 10), "distance": rng.uniform(0.1, 5),
                                         "cos_theta": rng.uniform(0, 1)}) for i in range(max(4, n // 4))]
    out.append(Case("distance 0", {"intensity": 1.0, "distance": 0.0, "cos_theta": 1.0}, undefined=True))
    return out


def area_form_cases(n: int = 20, seed: int = 0) -> list[Case]:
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


#: the glowing box's albedo ρ and emitted radiance L_e (grey): L = L_e Σ ρʲ in every direction
GLOW_RHO, GLOW_LE = 0.6, 0.5
#: the room's image size (pixels a side) and field of view (degrees)
ROOM_PIXELS, ROOM_FOV = 8, 40.0


def glowing_box() -> scene.Scene:
    """The inside of a closed cube whose walls emit L_e and reflect ρ, seen from its centre (numpy only). Each of
    its 12 triangles is split in four twice (192 coplanar triangles, more than ``ONE_LEAF``), so that the BVH has
    many leaves and a ray its traversal loses escapes and darkens a pixel."""
    V, F = generate.cube(1.0, inward=True)
    triangles = V[F]
    for _ in range(2):  # midpoint subdivision; (a + b)/2 is the same number from either side of an edge
        a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
        ab, bc, ca = (a + b) / 2, (b + c) / 2, (c + a) / 2
        triangles = np.concatenate([np.stack(t, 1) for t in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])
    camera = scene.Camera(np.diag([-1.0, 1.0, -1.0, 1.0]), 60.0, 4, 4)  # at the origin, looking along −z
    return scene.Scene(triangles, np.zeros(len(triangles), dtype=int), ("box",), [0], [[GLOW_RHO] * 3], [0.0], [False],
                       [[GLOW_LE] * 3], [0.0] * 3, camera)


def quad(corner, u, v) -> list:
    """Two triangles of the parallelogram corner + [0, 1]² (u, v), counter-clockwise about u × v (its front)."""
    c, u, v = (np.asarray(x, dtype=np.float64) for x in (corner, u, v))
    return [[c, c + u, c + u + v], [c, c + u + v, c + v]]


#: A Cornell-like room [−1, 1]³ open at z = +1: white floor, ceiling and back wall, a red left and a green right
#: wall, a small light under the ceiling, a white block on the floor that casts shadows; (name, albedo, radiance,
#: quads), every front facing into the room (towards the camera for the block). The light is a trapezoid of two
#: triangles of areas 0.18 and 0.06 (:data:`ROOM_LIGHT`), so that an emitter triangle chosen uniformly instead of
#: by area darkens and shifts its light. Its 22 triangles are one BVH leaf
#: (``raycast.ONE_LEAF``): the traversal is checked against brute force in tests/rendering/test_raycast.py and on
#: the 2208-triangle furnace against Mitsuba (a 2 × 2 grid per quad, 88 triangles, made each room case 4× slower).
ROOM = (
    ("white", (0.7, 0.7, 0.7), 0.0, [((-1, -1, -1), (0, 0, 2), (2, 0, 0)),  # floor, +y
                                     ((-1, 1, -1), (2, 0, 0), (0, 0, 2)),  # ceiling, −y
                                     ((-1, -1, -1), (2, 0, 0), (0, 2, 0))]),  # back wall, +z
    ("red", (0.6, 0.1, 0.1), 0.0, [((-1, -1, -1), (0, 2, 0), (0, 0, 2))]),  # left, +x
    ("green", (0.1, 0.6, 0.1), 0.0, [((1, -1, -1), (0, 0, 2), (0, 2, 0))]),  # right, −x
    ("light", (0.0, 0.0, 0.0), 6.0, []),  # the trapezoid ROOM_LIGHT, facing −y
    ("block", (0.7, 0.7, 0.7), 0.0, [((-0.6, -0.1, -0.7), (0, 0, 0.5), (0.5, 0, 0)),  # top, +y
                                     ((-0.6, -1, -0.2), (0.5, 0, 0), (0, 0.9, 0)),  # front, +z
                                     ((-0.6, -1, -0.7), (0, 0.9, 0), (0.5, 0, 0)),  # back, −z
                                     ((-0.6, -1, -0.7), (0, 0, 0.5), (0, 0.9, 0)),  # left, −x
                                     ((-0.1, -1, -0.7), (0, 0.9, 0), (0, 0, 0.5))]),  # right, +x
)


ROOM_CAMERA = np.array([[-1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, 3.4], [0, 0, 0, 1]])  # at z = 3.4, looking −z


#: the room's light: a trapezoid under the ceiling as two triangles of unequal area (0.18 and 0.06), facing −y
_A, _B, _C, _D = (-0.3, 0.98, -0.3), (0.3, 0.98, -0.3), (0.1, 0.98, 0.3), (-0.1, 0.98, 0.3)
ROOM_LIGHT = [[_A, _B, _C], [_A, _C, _D]]


def room() -> scene.Scene:
    triangles, shape = [], []
    for k, (name, _, _, quads) in enumerate(ROOM):
        for q in quads:
            triangles += quad(*q)
            shape += [k, k]
        if name == "light":
            triangles += ROOM_LIGHT
            shape += [k] * len(ROOM_LIGHT)
    S = len(ROOM)
    camera = scene.Camera(ROOM_CAMERA, ROOM_FOV, ROOM_PIXELS, ROOM_PIXELS)
    return scene.Scene(np.array(triangles), shape, tuple(name for name, *_ in ROOM), [0] * S,
                       [rho for _, rho, _, _ in ROOM], [0.0] * S, [False] * S, [[le] * 3 for _, _, le, _ in ROOM],
                       [0.0] * 3, camera)


def arrays(name: str, s: scene.Scene) -> dict:
    """A diffuse scene as the plain arrays from which the Mitsuba side builds its own (``triangle_scene``)."""
    c = s.camera
    return {"name": name, "triangles": s.triangles, "shape": s.shape, "reflectance": s.reflectance,
            "emission": s.emission, "to_world": c.to_world, "x_fov": c.x_fov, "resolution": c.width}


def render_cases(integrator: str, runs, room_runs, N: int = 1):
    """Cases on the glowing box for (strategy, max_depth) pairs, and on the room for ``room_runs`` (strategy,
    max_depth, spp) triples. The notes' accurate direct lighting (``emitter``) appears in the glowing box only at
    max_depth 2: deeper, its shadow rays from points near the box's edges to the adjacent wall (G ∝ 1/r²) give an
    estimator of unbounded variance — MIS bounds it. BSDF sampling alone is not judged in the room: its pixels
    that find the small light are heavy-tailed, and a few hundred samples underestimate their variance."""

    def cases(n: int = 20, seed: int = 0) -> list[Case]:
        glowing, room_scene = glowing_box(), room()
        glowing_data, room_data = arrays("glowing-box", glowing), arrays("room", room_scene)
        out = []
        for k, (strategy, depth) in enumerate(runs):
            spp = {"bsdf": 16, "mis": 1024}.get(strategy, 4096)  # cosine sampling is exact here: 16 suffice
            out.append(Case(f"glowing box: {integrator}, {strategy}, max_depth {depth}, {spp} spp, seed {seed + k}",
                            {"scene": glowing, "integrator": integrator, "spp": spp, "seed": seed + k,
                             "max_depth": depth, "strategy": strategy, "N": N, "color": "xyz"}, glowing_data))
        for k, (strategy, depth, spp) in enumerate(room_runs):
            out.append(Case(f"room: {integrator}, {strategy}, max_depth {depth}, {spp} spp, seed {seed + k}",
                            {"scene": room_scene, "integrator": integrator, "spp": spp, "seed": seed + k,
                             "max_depth": depth, "strategy": strategy, "N": N, "color": "xyz"}, room_data))
        out.append(Case("spp = 0", {"scene": glowing, "integrator": integrator, "spp": 0, "seed": 0, "max_depth": 2,
                                    "strategy": "bsdf", "N": N, "color": "xyz"}, glowing_data, undefined=True))
        return out

    return cases


# ------------------------------------------- how a case is evaluated: the estimators on the scenes above
# each returns the estimator's Estimate (value, variance σ²/N, N) with N = 10⁶, judged against the closed form by
# its own z (Tolerance(measure="z")); the fast path's Estimate must agree with it in all three


def on_sky(function):
    """The ``Estimate`` of ``function(brdf, radiance, n, rng)`` on a named scene, from the case's seed."""

    def estimate(scene, seed, n=1_000_000):
        f, L = diffuse_under_sky(scene)
        return function(f, L, n, np.random.default_rng(seed))

    return estimate


def on_square_grid(estimate_stratified):
    """``estimate_stratified(f, L, n_u, n_v, rng)`` called with n samples as a √n × √n grid."""

    def estimate(f, L, n, rng):
        side = int(np.sqrt(n))
        return estimate_stratified(f, L, side, side, rng)

    return estimate


uniform_on_sky = on_sky(estimators.estimate_uniform)
fast_uniform_on_sky = on_sky(fast_estimators.estimate_uniform)
cosine_on_sky = on_sky(estimators.estimate_cosine)
fast_cosine_on_sky = on_sky(fast_estimators.estimate_cosine)
stratified_on_sky = on_sky(on_square_grid(estimators.estimate_stratified))
fast_stratified_on_sky = on_sky(on_square_grid(fast_estimators.estimate_stratified))


def visible_outside_cone(alpha: float):
    """V(ωᵢ) of an AO case: open outside the cone of half-angle α about the normal (α < 0: the half-space x ≥ 0)."""

    def visible(wi):
        if alpha < 0:
            return wi[..., 0] >= 0
        return np.arccos(np.clip(wi[..., 2], -1, 1)) > alpha

    return visible


def ao_with(function):
    """The AO ``Estimate`` of ``function(visible, n, rng, sampling_kind=…)`` on a case's cone, from its seed."""

    def ao(alpha, seed, sampling_kind, n=1_000_000):
        return function(visible_outside_cone(alpha), n, np.random.default_rng(seed), sampling_kind=sampling_kind)

    return ao


ao_on_cone = ao_with(estimators.ambient_occlusion)
fast_ao_on_cone = ao_with(fast_estimators.ambient_occlusion)


def on_lobe_sky(function):
    """The ``Estimate`` of ``function(brdf, radiance, wr, n_lobe, n, rng)`` for the lobe under a unit sky."""

    def estimate(exponent, seed, n=1_000_000):
        f, L = lobe_under_unit_sky(exponent)
        return function(f, L, np.array([0.0, 0, 1]), exponent, n, np.random.default_rng(seed))

    return estimate


def diffuse_under_light(light: str):
    """(f_r(ωᵢ), the :class:`~fgraphics.rendering.estimators.AreaLight`) of a diffuse receiver at the origin facing
    +z under the named light of :data:`LIGHTS`."""
    c, a, b = LIGHTS[light]
    return (lambda wi: brdf.diffuse(LIGHT_RHO, wi, np.broadcast_to([0.0, 0, 1], wi.shape)),
            estimators.AreaLight(c, a, b, LIGHT_LE))


def on_light(function):
    """The ``Estimate`` of ``function(brdf, light, n, rng)`` for a diffuse receiver under a named area light."""

    def estimate(light, seed, n=1_000_000):
        f, emitter = diffuse_under_light(light)
        return function(f, emitter, n, np.random.default_rng(seed))

    return estimate


def fast_integrator(inputs) -> dict:
    """Our fg_* Mitsuba integrator with the case's estimator (the fast path's side of the comparison)."""
    if inputs["integrator"] == "direct":
        return {"type": "fg_direct", "strategy": inputs["strategy"]}
    if inputs["integrator"] == "recursive":
        return {"type": "fg_recursive", "max_depth": inputs["max_depth"], "N": inputs.get("N", 1),
                "strategy": inputs["strategy"]}
    return {"type": "fg_path", "max_depth": inputs["max_depth"], "strategy": inputs["strategy"]}


@falls_back_to(integrators.render)
def fast_render_image(scene, integrator, spp, *, seed, max_depth, strategy, N=1, color="xyz"):
    """The same estimator as a Mitsuba integrator (fg_path / fg_direct / fg_recursive) on the same diffuse scene,
    in XYZ."""
    import mitsuba as mi

    if color != "xyz":
        raise ValueError("the fg_* integrators are compared in XYZ (Mitsuba's moments): color='xyz'")
    mi.set_variant(fast_integrators.variant())
    fast_integrators.register()
    inputs = dict(integrator=integrator, max_depth=max_depth, strategy=strategy, seed=seed, N=N)
    return mitsuba_render.render_moments(mitsuba_render.scene_from_arrays(arrays("", scene)),
                                         fast_integrator(inputs), spp, seed + 1)


# ------------------------------------- Monte Carlo items: the arguments an estimator written by someone else gets

#: samples per run when a subject's estimator is judged (32 runs per case: 6.4·10⁵ samples, standard errors ~5e-4)
SUBJECT_N = 20_000


def scene_arguments(case: Case) -> dict:
    """brdf(ωᵢ), radiance(ωᵢ) and n of the case's named scene (n = 1 on the case that must be refused)."""
    f, L = diffuse_under_sky(case.inputs["scene"])
    return {"brdf": f, "radiance": L, "n": case.inputs.get("n", SUBJECT_N)}


def grid_arguments(case: Case) -> dict:
    args = scene_arguments(case)
    side = int(np.sqrt(args.pop("n")))
    return {**args, "n_u": side, "n_v": side}


def lobe_arguments(case: Case) -> dict:
    f, L = lobe_under_unit_sky(case.inputs["exponent"])
    return {"brdf": f, "radiance": L, "wr": np.array([0.0, 0, 1]), "n_lobe": case.inputs["exponent"],
            "n": case.inputs.get("n", SUBJECT_N)}


def light_arguments(case: Case) -> dict:
    f, emitter = diffuse_under_light(case.inputs["light"])
    return {"brdf": f, "light": emitter, "n": case.inputs.get("n", SUBJECT_N)}


def ao_arguments(case: Case) -> dict:
    return {"visible": visible_outside_cone(case.inputs["alpha"]), "n": case.inputs.get("n", SUBJECT_N), "sampling_kind": case.inputs["sampling_kind"]}
