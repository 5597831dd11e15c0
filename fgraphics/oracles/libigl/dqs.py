"""libigl's dual quaternion skinning, ``igl.dqs``, as an oracle for §3.5.3. libigl 2.6 dropped the binding;
2.5.1 has it, and cannot be installed beside 2.6 — so it lives in its own environment (``make igl251`` builds
``build/igl251``; ``FGRAPHICS_IGL251_PYTHON`` may name another interpreter) and runs in a subprocess.

Conventions at the boundary: ``igl.dqs(V, W, vQ, vT)`` takes **scalar-last** rotation quaternions and the
translations of x ↦ R x + t, one per bone, and does **no hemisphere alignment** (it blends the quaternions as
given): it equals our DQS where the bones' rotations lie in one hemisphere, which the registry's domain asks.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np

WORKER = Path(__file__).with_name("igl251_worker.py")


DEFAULT = Path(__file__).resolve().parents[3] / "build" / "igl251" / "bin" / "python"


def interpreter() -> Path:
    """The isolated environment's Python."""
    return Path(os.environ.get("FGRAPHICS_IGL251_PYTHON", DEFAULT))


def unavailable() -> str | None:
    """Why the oracle cannot run here, or None."""
    python = interpreter()
    if not python.exists():
        return f"no libigl 2.5.1 environment at {python} (make igl251 builds it)"
    return None


def _rotation_translation(sigmas: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """σ = p + εq with q = ½ t p (the notes' Theorem 3.4.1) → (p, t), t = 2 q p* as the vector part: written
    here, so the oracle's input is not converted by the code it checks."""
    p, q = sigmas[:, :4], sigmas[:, 4:]
    p0, pv = p[:, :1], -p[:, 1:]  # p* = (p0, −p⃗)
    q0, qv = q[:, :1], q[:, 1:]
    t = 2 * (q0 * pv + p0 * qv + np.cross(qv, pv))  # vector part of the Hamilton product q p*
    return p, t


def _run(vertices, weights, sigmas, repeats: int = 0):
    r, t = _rotation_translation(np.asarray(sigmas, dtype=np.float64))
    with tempfile.TemporaryDirectory() as folder:
        source, target = Path(folder) / "in.npz", Path(folder) / "out.npy"
        np.savez(source, V=vertices, W=weights, Q=np.asarray(r)[:, [1, 2, 3, 0]], T=t)
        done = subprocess.run([str(interpreter()), str(WORKER), str(source), str(target), str(repeats)],
                              capture_output=True, text=True, timeout=600)
        if done.returncode != 0:
            raise RuntimeError(f"libigl 2.5.1 worker failed: {done.stderr.strip()[-2000:]}")
        return np.load(target), (float(done.stdout.strip()) if repeats else None)


def dqs(vertices, weights, sigmas) -> np.ndarray:
    """``igl.dqs`` of rest vertices ``(m, 3)``, weights ``(m, n)`` and bone dual quaternions ``(n, 8)``."""
    return _run(vertices, weights, sigmas)[0]


def dqs_seconds(vertices, weights, sigmas, repeats: int) -> float:
    """The median time of one ``igl.dqs`` call, measured inside the isolated process."""
    return _run(vertices, weights, sigmas, repeats)[1]


def dqs_case(case):
    return dqs(case.inputs["vertices"], case.inputs["weights"], case.inputs["sigmas"])


def one_hemisphere(case) -> bool:
    """The cases libigl can answer: every pair of bone rotations has a non-negative 4-D dot product."""
    p = np.asarray(case.inputs["sigmas"])[:, :4]
    return bool(np.all(p @ p.T >= 0))
