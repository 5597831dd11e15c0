"""Run the ``fgraphics`` command as a user runs it (a subprocess), for the CLI tests."""

import json
import subprocess
import sys


def run(*args, timeout=120):
    return subprocess.run([sys.executable, "-m", "fgraphics", *args], capture_output=True, text=True,
                          timeout=timeout)


def results(*args):
    """The ``results`` of ``--json`` output, after checking the command succeeded."""
    r = run(*args, "--json")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)["results"]
