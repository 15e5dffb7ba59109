"""Shared by the compare_*.py benchmarks: whole-process timing and the peer script
each one runs against versor."""
import os
import subprocess
import time


def best_of(n, f):
    """The shortest of n timed calls of f(), in seconds."""
    times = []
    for _ in range(n):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def command(cmd, quiet=True):
    """A call that runs cmd to completion (failing loudly), its output discarded if quiet."""
    out = subprocess.DEVNULL if quiet else None
    return lambda: subprocess.run(cmd, check=True, stdout=out, stderr=out)


def write_peer(folder, text):
    """Writes the peer script into folder and returns its path."""
    path = os.path.join(folder, "peer.py")
    with open(path, "w") as f:
        f.write(text)
    return path
