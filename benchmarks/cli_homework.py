"""cli_homework: the seconds each command of the tutorial (docs/tutorial.md) takes as a student runs it — a fresh
``python -m fgraphics`` process, imports and exact work included.

The anchor is the floor any sympy-based answer has on this machine: a fresh Python process that imports sympy,
simplifies one trigonometric expression and evaluates it (sympy loads most of itself lazily on first use). A
ratio near 1 means the command costs little beyond sympy's own start.
"""

import re
import shlex
import subprocess
import sys
from pathlib import Path

from . import Benchmark, Implementation

TUTORIAL = Path(__file__).resolve().parents[1] / "docs" / "tutorial.md"
SYMPY_FLOOR = ("import sympy as sp; t = sp.Symbol('t', real=True); "
               "sp.N(sp.simplify(sp.sqrt(sp.cos(t)**2 + sp.sin(t)**2 + 1).subs(t, sp.pi/3)), 20)")


def commands() -> list[list[str]]:
    """The ``$ fgraphics …`` lines of the tutorial's console blocks, as argument lists."""
    text = TUTORIAL.read_text(encoding="utf-8")
    return [shlex.split(m.group(1), comments=True)[1:] for m in re.finditer(r"^\$ (fgraphics .*)$", text, re.M)]


def _process(argv):
    def run():
        subprocess.run([sys.executable, *argv], capture_output=True, check=False)
    return run


BENCHMARKS = (
    Benchmark(
        "cli_homework", len(commands()), lambda: (),
        (Implementation("python + sympy", "anchor", _process(["-c", SYMPY_FLOOR])),)
        + tuple(Implementation("fgraphics " + " ".join(argv)[:70], "ours", _process(["-m", "fgraphics", *argv]))
                for argv in commands()),
        "each tutorial command as a fresh process (seconds a student waits), against sympy's own cold start",
    ),
)
