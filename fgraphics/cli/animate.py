"""``fgraphics animate``: the animation loop of Def 3.0.1 on a demo scene, every frame rendered with Mitsuba
(``llvm_ad_rgb`` where drjit's LLVM backend is usable, ``scalar_rgb`` otherwise), written as PNG frames and an
animated GIF (or MP4 with imageio's ffmpeg plugin).

Demo scenes: ``twist`` — a tube on a two-joint skeleton whose second joint turns 180° about the tube's axis
(dual quaternion skinning keeps the tube's radius; ``--skinning lbs`` shows linear blend skinning's collapse);
``bend`` — the same tube bending 90°; ``cage`` — a sphere inside a cube cage whose top face rises and twists,
carried by 3-D mean value coordinates.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

__all__ = ["SCENES", "tube", "demo", "render_frames", "animate_command", "add_parser"]

SCENES = ("twist", "bend", "cage")


def tube(length: float = 2.0, radius: float = 0.25, nu: int = 40, nv: int = 24):
    """(V, F) of the demo's open tube along x: radius ``radius``, x ∈ [0, length], ``nu`` × ``nv`` vertices."""
    from ..mesh import generate

    return generate.grid_mesh(lambda u, w: np.stack([u, radius * np.cos(w), radius * np.sin(w)], -1),
                              (0.0, length), (0.0, 2 * np.pi), nu, nv, periodic_v=True)


def demo(name: str, n_frames: int, *, skinning: str = "dqs"):
    """(frames (n_frames, n, 3), faces) of a demo scene: the keyframed state driving its model over t ∈ [0, 1]."""
    from .. import (  # here, not at import: `fgraphics --help` need not load the animation stack
        animation,
        quaternion,
    )
    from ..mesh import generate

    if name not in SCENES:
        raise ValueError(f"scene: expected one of {', '.join(SCENES)}, got {name!r}")
    if isinstance(n_frames, bool) or not isinstance(n_frames, int) or n_frames < 2:
        raise ValueError(f"--frames: expected an integer ≥ 2, got {n_frames!r}")
    times = np.linspace(0.0, 1.0, n_frames)
    if name == "cage":
        V, F = generate.uv_sphere(0.6, 16, 32)
        cage_V, cage_F = generate.cube(1.0)
        top = cage_V[:, 2] > 0
        keys = []
        for s in (0.0, 0.5, 1.0):
            c, sn = np.cos(s * np.pi / 3), np.sin(s * np.pi / 3)
            moved = cage_V.copy()
            moved[top, :2] = cage_V[top, :2] @ np.array([[c, sn], [-sn, c]])  # twist the top face by up to 60°
            moved[top, 2] += 0.8 * s  # and lift it
            keys.append(moved)
        model = animation.CageMesh(V, cage_V, cage_F)
        return animation.animate(animation.keyframed_positions([0.0, 0.5, 1.0], np.stack(keys)), model, times), F
    V, F = tube()
    weights = 1 / (1 + np.exp(-(V[:, 0] - 1.0) / 0.12))  # the child joint's share, smooth around x = 1
    W = np.stack([1 - weights, weights], -1)
    axis, angle = ([1.0, 0, 0], np.pi) if name == "twist" else ([0.0, 0, 1], np.pi / 2)
    keys = np.stack([[[1.0, 0, 0, 0], quaternion.quaternion_from_axis_angle(axis, a * angle)] for a in (0, 0.5, 1)])
    model = animation.SkinnedMesh(V, W, [-1, 0], [[0.0, 0, 0], [1.0, 0, 0]], method=skinning)
    return animation.animate(animation.keyframed_joint_rotations([0.0, 0.5, 1.0], keys), model, times), F


def _variant():
    try:
        import mitsuba as mi
    except ImportError:
        raise ValueError("rendering the frames needs Mitsuba 3: pip install 'fgraphics[oracles]'") from None

    from .. import fast

    variant = "llvm_ad_rgb" if fast.available()[0] and "llvm_ad_rgb" in mi.variants() else "scalar_rgb"
    mi.set_variant(variant)
    return mi, variant


def render_frames(frames: np.ndarray, F: np.ndarray, *, resolution: int = 96, spp: int = 8, progress=None):
    """Render each frame's mesh with Mitsuba (path tracer, depth 3, two-sided diffuse under a white sky and a
    key light), one camera for the whole animation; returns (uint8 sRGB images (frames, H, W, 3), variant)."""
    mi, variant = _variant()
    from ..rendering.scenes import mitsuba_mesh

    lo, hi = frames.reshape(-1, 3).min(axis=0), frames.reshape(-1, 3).max(axis=0)
    centre, size = (lo + hi) / 2, float(np.linalg.norm(hi - lo))
    eye = centre + 1.6 * size * np.array([0.35, -0.8, 0.45]) / np.linalg.norm([0.35, -0.8, 0.45])
    mesh = mitsuba_mesh(mi, "mesh", frames[0], F, {"type": "twosided", "bsdf": {
        "type": "diffuse", "reflectance": {"type": "rgb", "value": [0.7, 0.45, 0.2]}}})
    scene = mi.load_dict({
        "type": "scene", "mesh": mesh,
        "sky": {"type": "constant", "radiance": {"type": "rgb", "value": [0.6, 0.65, 0.75]}},
        "sun": {"type": "directional", "direction": [-0.3, 0.6, -1.0], "irradiance": {"type": "rgb",
                                                                                      "value": [2.5] * 3}},
        "integrator": {"type": "path", "max_depth": 3},
        "camera": {"type": "perspective", "fov": 40.0,
                   "to_world": mi.ScalarTransform4f().look_at(origin=eye.tolist(), target=centre.tolist(),
                                                              up=[0, 0, 1]),
                   "film": {"type": "hdrfilm", "width": resolution, "height": resolution,
                            "rfilter": {"type": "box"}}}})
    params = mi.traverse(scene)
    images = []
    for k, X in enumerate(frames):
        params["mesh.vertex_positions"] = np.asarray(X, dtype=np.float32).ravel()
        params.update()
        image = mi.render(scene, spp=int(spp), seed=k)
        images.append(np.asarray(mi.util.convert_to_bitmap(image), dtype=np.uint8)[..., :3])
        if progress is not None:
            progress()
    return np.stack(images), variant


def _progress(total: int, enabled: bool):
    if not enabled:
        return None, (lambda: None)
    from rich.console import Console
    from rich.progress import Progress

    bar = Progress(console=Console(stderr=True), transient=True)
    task = bar.add_task("frames", total=total)
    bar.start()
    return (lambda: bar.update(task, advance=1)), bar.stop


def animate_command(scene: str, out: str, *, n_frames: int = 24, resolution: int = 96, spp: int = 8,
                    skinning: str = "dqs", frames_dir: str | None = None, fps: float = 12.0) -> dict:
    """Run the loop, render, and write ``out`` (.gif, or .mp4 with imageio-ffmpeg) and, with ``frames_dir``, the
    PNG frames; returns a summary for the command line."""
    try:
        import imageio.v3 as iio
    except ImportError:
        raise ValueError("writing the animation needs imageio: pip install 'fgraphics[animate]'") from None

    path = Path(out)
    if path.suffix.lower() not in (".gif", ".mp4"):
        raise ValueError(f"--out: expected a .gif or .mp4 file, got {out!r}")
    for name, value in (("--resolution", resolution), ("--spp", spp)):
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise ValueError(f"{name}: expected a positive integer, got {value!r}")
    if not fps > 0:
        raise ValueError(f"--fps: expected a positive number, got {fps}")
    start = time.perf_counter()
    frames, F = demo(scene, n_frames, skinning=skinning)
    advance, close = _progress(len(frames), sys.stderr.isatty())
    try:
        images, variant = render_frames(frames, F, resolution=resolution, spp=spp, progress=advance)
    finally:
        close()
    if frames_dir:
        folder = Path(frames_dir)
        folder.mkdir(parents=True, exist_ok=True)
        for k, image in enumerate(images):
            iio.imwrite(folder / f"frame_{k:04d}.png", image)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix.lower() == ".gif":
        iio.imwrite(path, images, duration=1000.0 / fps, loop=0)
    else:
        try:
            iio.imwrite(path, images, fps=fps, codec="libx264")
        except (ImportError, ValueError, OSError) as exc:
            raise ValueError(f"--out: MP4 needs imageio's ffmpeg plugin (pip install imageio-ffmpeg): {exc}") from None
    return {"scene": scene, "frames": len(images), "resolution": resolution, "spp": spp, "skinning": skinning,
            "variant": variant, "out": str(path), "frames_dir": frames_dir,
            "seconds": time.perf_counter() - start}


EXAMPLES = """\
examples:
  fgraphics animate twist --out twist.gif
  fgraphics animate twist --skinning lbs --out candy-wrapper.gif   the LBS collapse
  fgraphics animate cage --frames 36 --resolution 128 --frames-dir frames/"""


def add_parser(sub) -> None:
    from . import parsers

    an = parsers.command(sub, "animate", "the animation loop (Def 3.0.1): a keyframed demo rendered to a GIF",
                         EXAMPLES, homework=False)
    an.add_argument("scene", choices=SCENES, help="twist: a tube twisted 180° on two joints; bend: bent 90°; "
                    "cage: a sphere carried by a rising, twisting cube cage (3-D mean value coordinates)")
    an.add_argument("--out", required=True, metavar="F.gif", help="the animation (.gif, or .mp4 with imageio-ffmpeg)")
    an.add_argument("--frames", type=int, default=24, help="frames over t ∈ [0, 1] (default 24)")
    an.add_argument("--resolution", type=int, default=96, help="square image size in pixels (default 96)")
    an.add_argument("--spp", type=int, default=8, help="Mitsuba samples per pixel (default 8)")
    an.add_argument("--skinning", choices=("dqs", "lbs"), default="dqs", help="twist and bend: the blend (§3.5)")
    an.add_argument("--frames-dir", metavar="DIR", help="also write every frame as DIR/frame_NNNN.png")
    an.add_argument("--fps", type=float, default=12.0, help="frames per second of the animation (default 12)")
    an.add_argument("--json", action="store_true", help="print the summary as JSON")
    an.set_defaults(run=_run)


def _run(args) -> int:
    import json

    summary = animate_command(args.scene, args.out, n_frames=args.frames, resolution=args.resolution, spp=args.spp,
                              skinning=args.skinning, frames_dir=args.frames_dir, fps=args.fps)
    if args.json:
        json.dump(summary, sys.stdout, indent=2, ensure_ascii=False)
        print()
    else:
        print(f"{summary['scene']}: {summary['frames']} frames, {summary['resolution']}² px, {summary['spp']} spp "
              f"({summary['variant']}) in {summary['seconds']:.2f} s → {summary['out']}")
    return 0
