"""The documentation runs: every ``console`` block of the docs and the README prints what it shows, every
``fgraphics`` line of an ``sh`` block and every example in the command line's help runs, the catalogue has an
anchor per notes id, and the site builds offline with ``mkdocs build --strict``. (The ``python`` blocks of the
docs and the README run as doctests: ``testpaths`` includes them.)"""

import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sympy")

ROOT = Path(__file__).resolve().parents[1]
PAGES = sorted((ROOT / "docs").rglob("*.md")) + [ROOT / "README.md"]
_BLOCK = re.compile(r"```console\n(.*?)```", re.S)
_NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:e[-+]?\d+)?")


def console_examples():
    """(page, command, expected lines, exit status) for every ``$ fgraphics …`` line of a console block."""
    out = []
    for page in PAGES:
        for block in _BLOCK.findall(page.read_text(encoding="utf-8")):
            for chunk in re.split(r"^\$ ", block, flags=re.M)[1:]:
                command, *shown = chunk.rstrip("\n").split("\n")
                status = re.search(r"#\s*exit (\d+)\s*$", command)
                out.append(pytest.param(shlex.split(command, comments=True), [s for s in shown if s.strip()],
                                        int(status.group(1)) if status else 0,
                                        id=f"{page.relative_to(ROOT)}: {command[:60]}"))
    return out


def _same_line(shown: str, printed: str) -> bool:
    """Equal up to whitespace, with the numbers equal to 1e-9 relative (1e-12 absolute): a last-digit difference
    between platforms is not a documentation error, a different answer is."""
    a, b = " ".join(shown.split()), " ".join(printed.split())
    if _NUMBER.sub("#", a) != _NUMBER.sub("#", b):
        return False
    x = np.array([float(n) for n in _NUMBER.findall(a)])
    y = np.array([float(n) for n in _NUMBER.findall(b)])
    return x.shape == y.shape and bool(np.allclose(x, y, rtol=1e-9, atol=1e-12))


def _run(argv, cwd=None):
    assert argv[0] == "fgraphics", argv
    return subprocess.run([sys.executable, "-m", "fgraphics", *argv[1:]], capture_output=True, text=True,
                          timeout=300, cwd=cwd)


@pytest.mark.parametrize("argv, shown, status", console_examples())
def test_console_examples_print_what_the_docs_show(argv, shown, status):
    r = _run(argv)
    assert r.returncode == status, r.stderr
    printed = r.stdout.splitlines()
    position = 0
    for line in shown:  # the shown lines appear in the output, in order (the docs may shorten a table)
        match = next((i for i in range(position, len(printed)) if _same_line(line, printed[i])), None)
        assert match is not None, f"not printed: {line!r}\n--- output ---\n{r.stdout}"
        position = match + 1


def test_the_docs_have_examples_for_every_homework_command():
    from fgraphics.cli import HOMEWORK_COMMANDS

    documented = {p.values[0][1] for p in console_examples()}
    assert set(HOMEWORK_COMMANDS) - {"icp"} <= documented  # icp needs two scans: its example is in the help


def _help_examples():
    """The example lines of the help texts (``fgraphics …`` before the explanation), full conformance runs aside."""
    from fgraphics.cli import EPILOG_CONFORMANCE, EPILOG_HOMEWORK

    out = []
    for epilog in (EPILOG_CONFORMANCE, EPILOG_HOMEWORK):
        for line in epilog.splitlines():
            if line.strip().startswith("fgraphics "):
                argv = shlex.split(re.split(r"\s{3,}", line.strip())[0])
                if argv[1] != "conformance" or {"--id", "--signature"} & set(argv):
                    out.append(argv)
    return out


def test_every_example_in_the_help_runs(workdir):
    examples = _help_examples()
    assert len(examples) >= 20
    for argv in examples:
        r = _run(argv, cwd=workdir)
        assert r.returncode == 0, (argv, r.stderr)


_SH = re.compile(r"```sh\n(.*?)```", re.S)
LONG = "a full conformance run (no --id) is `make conformance`, minutes long; it is not re-run here"


def shell_examples():
    """Every ``fgraphics …`` line of an ``sh`` block in the docs and the README (comments stripped)."""
    out = []
    for page in PAGES:
        for block in _SH.findall(page.read_text(encoding="utf-8")):
            for line in block.splitlines():
                if line.startswith("fgraphics "):
                    argv = shlex.split(line, comments=True)
                    full_run = argv[1] == "conformance" and not {"--id", "--signature"} & set(argv)
                    marks = [pytest.mark.skip(reason=LONG), pytest.mark.may_skip(LONG)] if full_run else []
                    out.append(pytest.param(argv, id=f"{page.relative_to(ROOT)}: {line[:60]}", marks=marks))
    return out


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    """A folder with the files the examples name: scans, a model, and a student's ``mymodule.curvature``."""
    pytest.importorskip("trimesh")
    from fgraphics.mesh import generate, io
    from fgraphics.registry.registration import random_motion

    d = tmp_path_factory.mktemp("examples")
    V, F = generate.bumpy_torus()
    moved = random_motion(np.random.default_rng(0), np.radians(3), 0.05)(V)
    for name, X in (("model.obj", V), ("target.ply", V), ("scan.ply", moved), ("source.ply", moved)):
        io.save_mesh(d / name, X, F)
    (d / "mymodule.py").write_text("import numpy as np\n\n\ndef curvature(gamma_prime, gamma_second):\n"
                                   "    c = np.cross(gamma_prime, gamma_second)\n"
                                   "    return np.linalg.norm(np.atleast_2d(c), axis=-1).reshape(np.shape(c)[:-1]) / "
                                   "np.linalg.norm(gamma_prime, axis=-1) ** 3\n")
    return d


@pytest.mark.parametrize("argv", shell_examples())
def test_shell_examples_run(argv, workdir):
    r = _run(argv, cwd=workdir)
    assert r.returncode == 0, (argv, r.stdout[-2000:], r.stderr[-2000:])


def test_every_catalogue_item_has_its_anchor():
    from fgraphics.catalogue import anchor
    from fgraphics.registry import derivations

    text = (ROOT / "docs" / "catalogue.md").read_text(encoding="utf-8")
    for d in derivations():
        assert f'<a id="{anchor(d.id)}"></a>' in text, d.id
    assert anchor("thm-3.4.2") == "thm-3-4-2"


def test_the_site_builds_offline(tmp_path):
    pytest.importorskip("mkdocs")
    pytest.importorskip("mkdocstrings")
    mkdocs = shutil.which("mkdocs", path=str(Path(sys.executable).parent))
    if mkdocs is None:
        pytest.skip("the mkdocs command is not installed beside this Python")
    r = subprocess.run([mkdocs, "build", "--strict", "--site-dir", str(tmp_path / "site")], cwd=ROOT,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-4000:]
    page = (tmp_path / "site" / "chapters" / "animation" / "index.html").read_text(encoding="utf-8")
    assert "fgraphics.dualquat.screw_from_dualquat" in page and "Theorem 3.4.2" in page
    catalogue = (tmp_path / "site" / "catalogue" / "index.html").read_text(encoding="utf-8")
    assert 'id="thm-3-4-2"' in catalogue
