"""``fgraphics render``: the image, the NPZ and the comparison with Mitsuba."""

import json

import numpy as np
import pytest

from fgraphics import cli


def test_render_writes_the_image_and_compares(tmp_path, capsys):
    pytest.importorskip("mitsuba")
    pytest.importorskip("matplotlib")
    out = tmp_path / "furnace.png"
    code = cli.main(["render", "furnace", "--integrator", "direct", "--spp", "16", "--resolution", "12",
                     "--compare", "--mitsuba-spp", "256", "--out", str(out), "--json"])
    summary = json.loads(capsys.readouterr().out)
    assert code == 0 and summary["passed"], summary
    assert out.exists() and (tmp_path / "furnace.npz").exists()
    data = np.load(tmp_path / "furnace.npz")
    assert data["mean"].shape == (12, 12, 3) and data["z"].shape == (12, 12, 3)


def test_render_rejects_bad_input(capsys):
    pytest.importorskip("mitsuba")
    assert cli.main(["render", "nowhere", "--spp", "4"]) == 2
    assert "scene" in capsys.readouterr().err
    assert cli.main(["render", "cornell", "--spp", "0", "--resolution", "4"]) == 2
