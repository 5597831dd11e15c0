"""The figures of the item pages that have one: ``python docs/plots/items.py [FOLDER]`` writes, into FOLDER
(``docs/plots`` by default; matplotlib: ``pip install 'fgraphics[plots]'``):

- ``frenet-helix.png``: the Frenet frame {T̂, N̂, B̂} along the helix (2 cos t, 2 sin t, t) (§1.1.3);
- ``torus-principal.png``: principal directions e₁, e₂ on a torus coloured by K = κ₁κ₂ (Definitions 1.4.2, 1.4.3);
- ``candy-wrapper.png``: a cylinder twisted by π at one joint under LBS and DQS (§3.5.1, §3.5.3).

Every quantity drawn is computed by fgraphics' reference functions from the closed-form derivatives.
"""

import sys
from pathlib import Path

import numpy as np

from fgraphics import blending, curves, dualquat, quaternion, surfaces


def frenet_helix(ax, a=2.0, b=1.0):
    t = np.linspace(0, 4 * np.pi, 400)
    ax.plot(a * np.cos(t), a * np.sin(t), b * t, color="0.4", linewidth=1)
    s = np.linspace(0, 4 * np.pi, 14)
    d1 = np.stack([-a * np.sin(s), a * np.cos(s), np.full_like(s, b)], -1)
    d2 = np.stack([-a * np.cos(s), -a * np.sin(s), 0 * s], -1)
    d3 = np.stack([a * np.sin(s), -a * np.cos(s), 0 * s], -1)
    frame = curves.frenet_frame(d1, d2, d3)
    p = np.stack([a * np.cos(s), a * np.sin(s), b * s], -1)
    for vectors, colour, label in ((frame.T, "tab:red", "T̂"), (frame.N, "tab:green", "N̂"),
                                   (frame.B, "tab:blue", "B̂")):
        ax.quiver(*p.T, *vectors.T, length=1.2, color=colour, label=label, linewidth=1.2)
    kappa, tau = float(frame.kappa[0]), float(frame.tau[0])
    ax.set_title(f"helix a = {a:g}, b = {b:g}: κ = {kappa:.3f}, τ = {tau:.3f}")
    ax.legend(loc="upper left")
    ax.set_box_aspect((1, 1, 1.6))
    ax.set_axis_off()


def torus_principal(ax, R=2.0, r=0.7):
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 49), np.linspace(0, 2 * np.pi, 25), indexing="ij")

    def jet(u, v):
        c, s, cv, sv = np.cos(u), np.sin(u), np.cos(v), np.sin(v)
        w = R + r * cv
        psi = np.stack([w * c, w * s, r * sv], -1)
        psi_u = np.stack([-w * s, w * c, 0 * u], -1)
        psi_v = np.stack([-r * sv * c, -r * sv * s, r * cv], -1)
        psi_uu = np.stack([-w * c, -w * s, 0 * u], -1)
        psi_uv = np.stack([r * sv * s, -r * sv * c, 0 * u], -1)
        psi_vv = np.stack([-r * cv * c, -r * cv * s, -r * sv], -1)
        return psi, psi_u, psi_v, psi_uu, psi_uv, psi_vv

    psi, *derivatives = jet(u, v)
    K = surfaces.gaussian_curvature(*derivatives)
    bound = float(np.max(np.abs(K)))
    colours = __import__("matplotlib").colormaps["PiYG"]((K / bound + 1) / 2)
    ax.plot_surface(*np.moveaxis(psi, -1, 0), facecolors=colours, linewidth=0, antialiased=False, shade=False)
    us, vs = np.meshgrid(np.linspace(0, 2 * np.pi, 13)[:-1], np.linspace(0, 2 * np.pi, 9)[:-1], indexing="ij")
    p, *d = jet(us.ravel(), vs.ravel())
    principal = surfaces.principal_curvatures(*d)
    outward = p + 0.02 * np.cross(d[0], d[1]) / np.linalg.norm(np.cross(d[0], d[1]), axis=-1, keepdims=True)
    ax.quiver(*outward.T, *principal.e1.T, length=0.35, color="black", linewidth=1, label="e₁ (κ₁)")
    ax.quiver(*outward.T, *principal.e2.T, length=0.35, color="tab:orange", linewidth=1, label="e₂ (κ₂)")
    ax.set_title(f"torus R = {R:g}, r = {r:g}: K from {K.min():.2f} to {K.max():.2f}")
    ax.legend(loc="upper left")
    ax.set_box_aspect((1, 1, 0.4))
    ax.set_axis_off()


def candy_wrapper(axes, twist=np.pi):
    z, phi = np.meshgrid(np.linspace(-1, 1, 41), np.linspace(0, 2 * np.pi, 33), indexing="ij")
    rest = np.stack([0.3 * np.cos(phi), 0.3 * np.sin(phi), z], -1).reshape(-1, 3)
    w1 = np.clip((rest[:, 2] + 0.5), 0, 1)  # the upper joint's weight rises from z = -0.5 to z = 0.5
    weights = np.stack([1 - w1, w1], -1)
    q = np.stack([quaternion.quaternion_from_axis_angle([0, 0, 1.0], 0.0),
                  quaternion.quaternion_from_axis_angle([0, 0, 1.0], twist)])
    T = np.zeros((2, 4, 4))
    T[:, :3, :3] = quaternion.matrix_from_quaternion(q)
    T[:, 3, 3] = 1
    sigmas = dualquat.dualquat_from_rotation_translation(q, np.zeros((2, 3)))
    for ax, (name, skinned) in zip(axes, (("LBS", blending.linear_blend_skinning(rest, weights, T)),
                                          ("DQS", blending.dual_quaternion_skinning(rest, weights, sigmas)))):
        grid = skinned.reshape(z.shape + (3,))
        radius = np.linalg.norm(grid[..., :2], axis=-1)
        colours = __import__("matplotlib").colormaps["viridis"](radius / 0.3)
        ax.plot_surface(*np.moveaxis(grid, -1, 0), facecolors=colours, linewidth=0, antialiased=False,
                        shade=False)
        ax.set_title(f"{name}: smallest radius {radius.min():.3f} (rest 0.3)")
        ax.set_box_aspect((1, 1, 2.2))
        ax.set_axis_off()


def main(folder=Path(__file__).parent):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    for name, draw, size, panels in (("frenet-helix.png", frenet_helix, (5, 6), 1),
                                     ("torus-principal.png", torus_principal, (7, 4.5), 1),
                                     ("candy-wrapper.png", candy_wrapper, (8, 5), 2)):
        fig = plt.figure(figsize=size)
        axes = [fig.add_subplot(1, panels, k + 1, projection="3d") for k in range(panels)]
        draw(axes if panels > 1 else axes[0])
        fig.tight_layout()
        fig.savefig(folder / name, dpi=90)
        plt.close(fig)
        print(f"wrote {folder / name}")


if __name__ == "__main__":
    main(*sys.argv[1:2])
