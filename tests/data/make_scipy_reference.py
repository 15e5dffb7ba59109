#!/usr/bin/env python3
"""Writes tests/data/scipy_reference.csv: reference values from scipy's Rotation.

The Rust tests read the CSV and need no Python. Run this script only to refresh it:

    pip install numpy scipy && python3 tests/data/make_scipy_reference.py

Every quaternion here is scalar first (w, x, y, z); scipy's own order is (x, y, z, w).
Rows:
  to_euler,  SEQ, w,x,y,z, a1,a2,a3, lock   -- Rotation.from_quat(q).as_euler(SEQ)
  from_euler,SEQ, a1,a2,a3, w,x,y,z          -- Rotation.from_euler(SEQ, a).as_quat()
  matrix,    -,   w,x,y,z, m00..m22          -- as_matrix (row-major)
  rotvec,    -,   w,x,y,z, rx,ry,rz          -- as_rotvec
  mrp,       -,   w,x,y,z, px,py,pz          -- as_mrp
"""
import csv
import os
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

SEQS = ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"]
SEQS = SEQS + [s.lower() for s in SEQS]


def wxyz(q_xyzw):
    x, y, z, w = q_xyzw
    return [w, x, y, z]


def xyzw(q_wxyz):
    w, x, y, z = q_wxyz
    return [x, y, z, w]


def fixtures(rng):
    """Quaternions (w, x, y, z) every sequence is tested on."""
    qs = [[1.0, 0.0, 0.0, 0.0]]
    for axis in ([1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, 1, 1], [-1, 2, 0.5]):
        a = np.array(axis, float) / np.linalg.norm(axis)
        qs.append([0.0, *a])  # half turn
        for angle in (1e-8, np.pi - 1e-6):
            qs.append([np.cos(angle / 2), *(np.sin(angle / 2) * a)])
    for _ in range(40):
        q = rng.normal(size=4)
        qs.append(list(q / np.linalg.norm(q)))
    return qs


def lock_rows(seq, rng):
    """Quaternions at and within 1e-9 of gimbal lock for `seq`."""
    proper = seq[0].lower() == seq[2].lower()
    locks = [0.0, np.pi] if proper else [-np.pi / 2, np.pi / 2]
    rows = []
    for lock in locks:
        inward = 1.0 if lock <= 0.0 else -1.0
        for second in (lock, lock + inward * 1e-9):
            for _ in range(3):
                a1, a3 = rng.uniform(-np.pi, np.pi, size=2)
                q = Rotation.from_euler(seq, [a1, second, a3]).as_quat()
                rows.append(wxyz(q))
    return rows


def main():
    rng = np.random.default_rng(20261213)
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scipy_reference.csv")
    rows = []
    base = fixtures(rng)
    for seq in SEQS:
        for q in base + lock_rows(seq, rng):
            r = Rotation.from_quat(xyzw(q))
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                angles = r.as_euler(seq)
            lock = int(any("Gimbal lock" in str(w.message) for w in caught))
            rows.append(["to_euler", seq, *q, *angles, lock])
        proper = seq[0].lower() == seq[2].lower()
        for _ in range(10):
            a1, a3 = rng.uniform(-np.pi, np.pi, size=2)
            a2 = rng.uniform(0, np.pi) if proper else rng.uniform(-np.pi / 2, np.pi / 2)
            q = wxyz(Rotation.from_euler(seq, [a1, a2, a3]).as_quat())
            rows.append(["from_euler", seq, a1, a2, a3, *q])
    for q in base:
        r = Rotation.from_quat(xyzw(q))
        rows.append(["matrix", "-", *q, *r.as_matrix().reshape(-1)])
        rows.append(["rotvec", "-", *q, *r.as_rotvec()])
        rows.append(["mrp", "-", *q, *r.as_mrp()])
    with open(out, "w", newline="") as f:
        f.write(f"# scipy {scipy.__version__}, numpy {np.__version__}; written by make_scipy_reference.py\n")
        w = csv.writer(f)
        for row in rows:
            w.writerow([x if isinstance(x, str) else repr(float(x)) for x in row])
    print(f"wrote {len(rows)} rows to {out}")


if __name__ == "__main__":
    main()
