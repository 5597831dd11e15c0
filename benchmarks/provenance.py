"""Where a benchmark record comes from: the machine, the date, the commit and the versions of what was timed
(shared by ``python -m benchmarks`` and its growth curves), and the record written with it."""

from __future__ import annotations

import datetime
import json
import os
import platform
import subprocess
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from fgraphics import fast


def provenance() -> dict:
    """Where the results come from: ``machine``, ``date``, ``commit`` and the ``versions`` of what was timed."""
    versions = {"python": platform.python_version()}
    for package in ("fgraphics", "numpy", "scipy", "drjit", "mitsuba", "libigl", "pymeshlab", "open3d", "pynanoflann",
                    "numpy-quaternion", "pytransform3d", "opencv-python-headless"):
        try:
            versions[package] = version(package)
        except PackageNotFoundError:
            pass
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=Path(__file__).parent, text=True,
                                capture_output=True, timeout=10).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        commit = None
    b = fast.backend()
    return {"machine": f"{platform.system()} {platform.machine()}, {os.cpu_count()} cores",
            "date": datetime.date.today().isoformat(), "commit": commit, "versions": versions,
            "fast_backend": {"name": b.name, "reason": b.reason}}


def write_record(path: str | Path, body: dict) -> None:
    """Write ``body`` and the :func:`provenance` as the JSON record at ``path`` (its folder made), and say so."""
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({**body, **provenance()}, indent=2) + "\n")
    print(f"wrote {out}")
