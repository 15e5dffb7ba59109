#!/usr/bin/env python3
"""versor render vs matplotlib, whole processes, in one run.

Draws the same 1000 random Hopf fibers (128 points each, stereographic projection
from -1, coloured by base point) to a 1920x1080 PNG with
`versor render --scene hopf --set hopf.pattern=random --set hopf.count=1000` and with a
matplotlib (mplot3d) script, and prints both times and the ratio.

    cargo build --release
    pip install matplotlib numpy
    python3 benches/compare_render.py
    python3 benches/compare_render.py --samples 1    (versor's one-sample draft instead)
"""
import argparse
import os
import sys
import tempfile

from comparing import best_of, command, require, write_peer

PEER = r"""
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from mpl_toolkits.mplot3d.art3d import Line3DCollection

count, samples, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
rng = np.random.default_rng(1)
z = rng.uniform(-1, 1, count)
lon = rng.uniform(0, 2 * np.pi, count)
r = np.sqrt(1 - z * z)
p = np.stack([r * np.cos(lon), r * np.sin(lon), z], axis=1)
t = np.linspace(0, 2 * np.pi, samples + 1)
north = p[:, 2] >= 0
sn, ss = np.sqrt(2 * (1 + p[:, 2])), np.sqrt(2 * (1 - p[:, 2]))
sec = np.where(north[:, None],
               np.stack([(1 + p[:, 2]) / sn, -p[:, 1] / sn, p[:, 0] / sn, 0 * sn], axis=1),
               np.stack([-p[:, 1] / ss, (1 - p[:, 2]) / ss, 0 * ss, p[:, 0] / ss], axis=1))
w0, x0, y0, z0 = sec.T[:, :, None]
c, s = np.cos(t)[None, :], np.sin(t)[None, :]
# q = sec * (cos t + k sin t)
w = w0 * c - z0 * s
x = x0 * c + y0 * s
y = y0 * c - x0 * s
zz = z0 * c + w0 * s
pts = np.stack([x, y, zz], axis=-1) / (1 + w)[..., None]
pts = np.clip(pts, -9, 9)
hue = (lon / (2 * np.pi)) % 1.0
colors = matplotlib.colormaps["hsv"](hue)
fig = plt.figure(figsize=(19.2, 10.8), dpi=100)
fig.patch.set_facecolor("#15171d")
ax = fig.add_subplot(projection="3d")
ax.set_facecolor("#15171d")
ax.add_collection3d(Line3DCollection(pts, colors=colors, linewidths=1.5))
ax.set_xlim(-3, 3); ax.set_ylim(-3, 3); ax.set_zlim(-3, 3)
ax.set_axis_off()
fig.savefig(out, facecolor=fig.get_facecolor())
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--versor", default="target/release/versor")
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--samples", default="4", help="versor's --samples (4, or 1 for a draft)")
    args = ap.parse_args()
    require(args.versor, ["numpy", "matplotlib"], "pip install matplotlib numpy")
    with tempfile.TemporaryDirectory() as d:
        peer = write_peer(d, PEER)
        vcmd = [args.versor, "render", "--scene", "hopf", "--set", "hopf.pattern=random",
                "--set", f"hopf.count={args.count}", "--width", "1920", "--height", "1080",
                "--samples", args.samples, "-o", os.path.join(d, "versor.png")]
        pcmd = [sys.executable, peer, str(args.count), "128", os.path.join(d, "mpl.png")]
        tv = best_of(args.repeat, command(vcmd))
        tp = best_of(args.repeat, command(pcmd))
        print(f"{args.count} fibers at 1920x1080, versor with --samples {args.samples}")
        print(f"versor render: {tv:.3f} s")
        print(f"matplotlib:    {tp:.3f} s")
        print(f"ratio (matplotlib / versor): {tp / tv:.1f}x")


if __name__ == "__main__":
    main()
