#!/usr/bin/env python3
"""versor convert vs numpy + scipy, end to end, in one run.

Converts the same 1,000,000-row CSV of rotation matrices to ZYX Euler angles with
`versor convert --from matrix --to euler:ZYX` and with a numpy + scipy script
(loadtxt, Rotation.from_matrix, as_euler, savetxt), both as whole processes reading
and writing files, and prints the times and the ratio.

    cargo build --release
    pip install numpy scipy
    python3 benches/compare_convert.py [--rows N] [--versor target/release/versor]
"""
import argparse
import os
import subprocess
import sys
import tempfile

from comparing import best_of, command, require, write_peer

PEER = r"""
import sys
import numpy as np
from scipy.spatial.transform import Rotation
m = np.loadtxt(sys.argv[1], delimiter=",").reshape(-1, 3, 3)
angles = Rotation.from_matrix(m).as_euler("ZYX")
np.savetxt(sys.argv[2], angles, delimiter=",", fmt="%.17g")
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rows", type=int, default=1_000_000)
    ap.add_argument("--versor", default="target/release/versor")
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    require(args.versor, ["numpy", "scipy"], "pip install numpy scipy")
    # (here, not at the top, so that a missing one is said in one line)
    import numpy as np
    from scipy.spatial.transform import Rotation

    with tempfile.TemporaryDirectory() as d:
        src = os.path.join(d, "matrices.csv")
        m = Rotation.random(args.rows, random_state=1).as_matrix().reshape(-1, 9)
        np.savetxt(src, m, delimiter=",", fmt="%.17g")
        ours, theirs = os.path.join(d, "versor.csv"), os.path.join(d, "scipy.csv")
        peer = write_peer(d, PEER)

        def run_versor():
            with open(src) as i, open(ours, "w") as o:
                subprocess.run([args.versor, "convert", "--from", "matrix", "--to", "euler:ZYX"], stdin=i, stdout=o, check=True)

        t_versor = best_of(args.repeat, run_versor)
        t_scipy = best_of(args.repeat, command([sys.executable, peer, src, theirs], quiet=False))
        a = np.loadtxt(ours, delimiter=",")
        b = np.loadtxt(theirs, delimiter=",")
        agree = np.max((Rotation.from_euler("ZYX", a).inv() * Rotation.from_euler("ZYX", b)).magnitude())
        print(f"rows: {args.rows}")
        print(f"versor convert:  {t_versor:.3f} s")
        print(f"numpy + scipy:   {t_scipy:.3f} s")
        print(f"ratio (scipy / versor): {t_scipy / t_versor:.1f}x")
        print(f"largest rotation difference between the outputs: {agree:.2e} rad")


if __name__ == "__main__":
    main()
