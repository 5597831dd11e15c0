"""Run the ``fgraphics`` command for the CLI tests: in this process (``run``, the default: ``main(argv)`` with
stdout and stderr captured) or as a user runs it, in a process of its own (``spawn``).

A process of its own costs about a second of interpreter, numpy, scipy and sympy start-up per call, which the
CLI tests paid about a hundred times; in-process, the command still runs its budgeted work in forked children,
so the budget is exercised the same way. The tests that are about the process itself (a hang that the budget
must end, a crash that must not print a traceback) use ``spawn``.
"""

import contextlib
import io
import json
import subprocess
import sys


def run(*args):
    """``fgraphics ARGS`` in-process: a CompletedProcess with the exit status and the captured output."""
    from fgraphics.cli import main

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(list(args))
        except SystemExit as exc:  # argparse's usage errors and --help
            code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    return subprocess.CompletedProcess(["fgraphics", *args], code, out.getvalue(), err.getvalue())


def spawn(*args, timeout=120):
    """``python -m fgraphics ARGS`` in a process of its own, as a user runs it."""
    return subprocess.run([sys.executable, "-m", "fgraphics", *args], capture_output=True, text=True,
                          timeout=timeout)


def results(*args):
    """The ``results`` of ``--json`` output, after checking the command succeeded."""
    r = run(*args, "--json")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)["results"]
