"""Functions a student might submit, and test-only oracles, for the conformance tests (importable by name)."""

import os

import numpy as np


def wrong_curvature(gamma_prime, gamma_second):
    """‖γ' × γ''‖ / ‖γ'‖² — one power of the speed short: right only at unit speed."""
    d1, d2 = np.asarray(gamma_prime), np.asarray(gamma_second)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.linalg.norm(np.cross(d1, d2), axis=-1) / np.linalg.norm(d1, axis=-1) ** 2


def right_curvature(gamma_prime, gamma_second):
    """‖γ' × γ''‖ / ‖γ'‖³ with NaN where the speed is zero."""
    d1, d2 = np.asarray(gamma_prime), np.asarray(gamma_second)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.linalg.norm(np.cross(d1, d2), axis=-1) / np.linalg.norm(d1, axis=-1) ** 3


def aborting_oracle(case):
    """Kills the interpreter, as pymeshlab's MLS filters and libigl's PLY reader do on some inputs."""
    os.abort()


def raising_oracle(case):
    raise RuntimeError("this oracle is broken")
