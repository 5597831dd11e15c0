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


@pytest.mark.notes("sec-4.2.2-recursive-ray-tracing", "sec-4.2.2-path-tracing")
def test_compare_judges_each_estimator_by_a_test_it_can_pass(capsys):
    # BSDF sampling alone misses the Cornell box's small light in most of a pixel's 16 samples, so its pixels
    # cannot estimate their own variance: 20 of 20 correct renders failed the per-pixel verdict at 16². The verdict
    # is now the image mean for it (the pixels are reported); MIS, Mitsuba's own estimator, is judged by every
    # pixel and every 8 × 8 tile
    pytest.importorskip("mitsuba")
    for integrator, strategy, judged in (("recursive", "bsdf", "the image mean"), ("path", "bsdf", "the image mean"),
                                         ("path", "mis", "every pixel and every tile")):
        code = cli.main(["render", "cornell", "--integrator", integrator, "--strategy", strategy, "--spp", "16",
                         "--resolution", "16", "--compare", "--json"])
        summary = json.loads(capsys.readouterr().out)
        assert code == 0 and summary["passed"] and summary["judged"].startswith(judged), summary
        assert summary["tiles"] == ([1, 1] if strategy == "bsdf" else [2, 2])
        assert summary["per_pixel_passed"] == (strategy == "mis")
