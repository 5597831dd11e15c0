"""pymeshlab's MLS projection (``compute_mls_projection_apss``: algebraic point set surfaces, spheres fitted to
the samples and their normals — Guennebaud & Gross 2007) as an oracle for §2.1.4 on the sphere cases, where it
is exact and our plane-plus-quadratic MLS is within O(h²).

The filter (and its RIMLS sibling) kills the interpreter with SIGSEGV in pymeshlab 2025.7 on every input tried
— point clouds and meshes built from arrays, with and without normals, and the bundled sample meshes loaded from
file. So the oracle runs only in a child process (``isolate``), and :func:`unavailable` first probes the filter
on a tiny input in a throw-away process: while it crashes, the oracle is *skipped* with that reason; once a
pymeshlab release fixes it, the comparison runs by itself.
"""

from __future__ import annotations

import functools
import signal
import subprocess
import sys

import numpy as np

_PROBE = """
import numpy as np
from fgraphics.oracles.pymeshlab_mls import project
k = np.arange(200) + 0.5
z, phi = 1 - 2 * k / 200, np.pi * (1 + 5**0.5) * k
S = np.stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z], -1)
project(S, S, 1.05 * S[:3])
"""


def project(points, normals, r) -> np.ndarray:
    """APSS projection of the query points r onto the surface of the samples ``points`` with ``normals``."""
    import pymeshlab

    ms = pymeshlab.MeshSet()
    ms.add_mesh(pymeshlab.Mesh(np.asarray(points, dtype=np.float64), v_normals_matrix=np.asarray(normals)))
    r = np.atleast_2d(np.asarray(r, dtype=np.float64))
    ms.add_mesh(pymeshlab.Mesh(r, v_normals_matrix=r / np.linalg.norm(r, axis=1, keepdims=True)))
    ms.compute_mls_projection_apss(controlmesh=0, proxymesh=1)
    return ms.mesh(1).vertex_matrix()


def mls_apss(case):
    """The registry's MLS sphere case through APSS: the samples lie on the unit sphere, so their normals are
    the points themselves."""
    points = np.asarray(case.inputs["points"], dtype=np.float64)
    out = project(points, points, case.inputs["r"])
    return out.reshape(np.shape(case.inputs["r"]))


@functools.lru_cache(maxsize=None)
def unavailable() -> str | None:
    """Why the APSS oracle cannot run here (its filter crashes a probe process), or None."""
    try:
        done = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True, timeout=120)
    except subprocess.TimeoutExpired:
        return "pymeshlab's compute_mls_projection_apss did not finish its probe within 120 s"
    if done.returncode < 0:
        return (f"pymeshlab's compute_mls_projection_apss killed its probe process "
                f"({signal.Signals(-done.returncode).name}); known to crash, so not run")
    if done.returncode != 0:
        last = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit code {done.returncode}"
        return f"pymeshlab's APSS probe failed: {last}"
    return None
