#!/usr/bin/env python3
"""versor record vs the Rerun Python SDK with numpy fibers, in one run.

Records the spinning Hopf fibration (1000 random fibers, S³ turning at 30°/s,
4 s at 30 fps, 128 points per fiber) to an .rrd file twice: with
`versor record` and with a Python script that samples the same fibers with numpy
and logs them through the `rerun` SDK of the same version. Prints times and ratio.

    cargo build --release
    pip install rerun-sdk==0.36.3 numpy
    python3 benches/compare_record.py
"""
import argparse
import os
import sys
import tempfile

from comparing import best_of, command, require, write_peer

PEER = r"""
import sys
import numpy as np
import rerun as rr

count, samples, seconds, fps, out = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
rr.init("versor-peer")
rr.save(out)
rng = np.random.default_rng(1)
z = rng.uniform(-1, 1, count)
lon = rng.uniform(0, 2 * np.pi, count)
r = np.sqrt(1 - z * z)
base = np.stack([r * np.cos(lon), r * np.sin(lon), z], axis=1)
colors = (np.stack([np.cos(lon) * 0.5 + 0.5, np.sin(lon) * 0.5 + 0.5, (z + 1) / 2], axis=1) * 255).astype(np.uint8)
t = np.linspace(0, 2 * np.pi, samples + 1)

def qmul(a, b):
    aw, ax, ay, az = np.moveaxis(a, -1, 0)
    bw, bx, by, bz = np.moveaxis(b, -1, 0)
    return np.stack([aw*bw - ax*bx - ay*by - az*bz, aw*bx + ax*bw + ay*bz - az*by,
                     aw*by - ax*bz + ay*bw + az*bx, aw*bz + ax*by - ay*bx + az*bw], axis=-1)

frames = int(np.floor(seconds * fps + 1e-9)) + 1
for i in range(frames):
    time_s = i / fps
    a = np.radians(30.0 * time_s)
    c, s = np.cos(a), np.sin(a)
    p = base @ np.array([[1, 0, 0], [0, c, s], [0, -s, c]])
    # section of the Hopf map h(q) = q k q*, both charts
    north = p[:, 2] >= 0
    sec = np.empty((count, 4))
    sn = np.sqrt(2 * (1 + p[:, 2]))
    ss = np.sqrt(2 * (1 - p[:, 2]))
    sec[north] = np.stack([(1 + p[:, 2]) / sn, -p[:, 1] / sn, p[:, 0] / sn, 0 * sn], axis=1)[north]
    sec[~north] = np.stack([-p[:, 1] / ss, (1 - p[:, 2]) / ss, 0 * ss, p[:, 0] / ss], axis=1)[~north]
    spin = np.stack([np.cos(t), 0 * t, 0 * t, np.sin(t)], axis=1)
    q = qmul(sec[:, None, :], spin[None, :, :])
    pts = q[..., 1:] / (1 + q[..., :1])
    rr.set_time("frame", sequence=i)
    rr.set_time("time", duration=time_s)
    rr.log("world/fibers", rr.LineStrips3D(pts.astype(np.float32), radii=0.025, colors=colors))
rr.disconnect()
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--versor", default="target/release/versor")
    ap.add_argument("--count", type=int, default=1000)
    ap.add_argument("--samples", type=int, default=128)
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--fps", type=float, default=30.0)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    require(args.versor, ["numpy", "rerun"], "pip install rerun-sdk==0.36.3 numpy")
    with tempfile.TemporaryDirectory() as d:
        peer = write_peer(d, PEER)
        ours, theirs = os.path.join(d, "versor.rrd"), os.path.join(d, "python.rrd")
        vcmd = [args.versor, "record", "--scene", "hopf", "--set", "hopf.pattern=random",
                "--set", f"hopf.count={args.count}", "--set", "hopf.spin_deg_per_s=30",
                "--set", f"hopf.samples={args.samples}", "-o", ours,
                "--duration", str(args.seconds), "--fps", str(args.fps)]
        pcmd = [sys.executable, peer, str(args.count), str(args.samples), str(args.seconds), str(args.fps), theirs]
        tv = best_of(args.repeat, command(vcmd))
        tp = best_of(args.repeat, command(pcmd))
        print(f"{args.count} fibers x {args.samples} points, {args.seconds} s at {args.fps} fps")
        print(f"versor record:        {tv:.3f} s  ({os.path.getsize(ours) / 1e6:.1f} MB)")
        print(f"rerun Python + numpy: {tp:.3f} s  ({os.path.getsize(theirs) / 1e6:.1f} MB)")
        print(f"ratio (python / versor): {tp / tv:.1f}x")


if __name__ == "__main__":
    main()
