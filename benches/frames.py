#!/usr/bin/env python3
"""Frame times of `versor render --bench` for 1k, 10k and 100k random Hopf fibers,
at 1920x1080 and at the window's 1280x720, on whatever adapter versor picks, as the
rows of README's table (the adapter named). Each frame is the records prepared, drawn
and the picture read back, as `versor render` makes it (a window shows it instead).
The one command to run where a real GPU is at hand; on the software adapter the 100k
rows take minutes (--counts to leave them out).

    cargo build --release
    python3 benches/frames.py
    python3 benches/frames.py --counts 1000,10000 --frames 5
    WGPU_ADAPTER_NAME=... python3 benches/frames.py     (another adapter)
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

TIME = re.compile(r"median ([0-9.]+) ms, min ([0-9.]+) ms \((\d+) circles, (\d+) triangles\) on (.*)$")
MEMORY = re.compile(r"peak resident memory: (\d+) MiB")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--versor", default="target/release/versor")
    ap.add_argument("--counts", default="1000,10000,100000")
    ap.add_argument("--sizes", default="1920x1080,1280x720")
    ap.add_argument("--frames", type=int, default=20, help="frames timed after the first")
    ap.add_argument("--samples", default="4")
    args = ap.parse_args()
    adapter = None
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for size in args.sizes.split(","):
            width, height = size.split("x")
            for count in args.counts.split(","):
                cmd = [args.versor, "render", "--scene", "hopf", "--set", "hopf.pattern=random",
                       "--set", f"hopf.count={count}", "--width", width, "--height", height,
                       "--samples", args.samples, "--bench", str(args.frames),
                       "-o", os.path.join(d, "frame.png")]
                run = subprocess.run(cmd, capture_output=True, text=True)
                if run.returncode != 0:
                    sys.exit(f"{' '.join(cmd)}: exit {run.returncode}: {run.stderr.strip()}")
                t = next((TIME.search(l) for l in run.stderr.splitlines() if TIME.search(l)), None)
                m = MEMORY.search(run.stderr)
                if t is None or m is None:
                    sys.exit(f"{' '.join(cmd)}: no frame time in its output:\n{run.stderr}")
                adapter = t.group(5)
                median, fastest = float(t.group(1)), float(t.group(2))
                rows.append((size, int(count), median, fastest, 1000.0 / median, int(t.group(4)), int(m.group(1))))
                print(f"{size} {count} fibers: median {median:.2f} ms", file=sys.stderr)
    print(f"adapter: {adapter}; {args.samples} samples a pixel; median of {args.frames} frames")
    print("| size | fibers | frame (median) | fastest | fps | triangles | peak memory |")
    print("|---|---|---|---|---|---|---|")
    for size, count, median, fastest, fps, tris, mib in rows:
        rate = f"{fps:.1f}" if fps < 10 else f"{fps:.0f}"
        print(f"| {size} | {count:,} | {median:.2f} ms | {fastest:.2f} ms | {rate} | {tris:,} | {mib} MiB |")


if __name__ == "__main__":
    main()
