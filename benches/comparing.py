"""Shared by the compare_*.py benchmarks: whole-process timing and the peer script
each one runs against versor."""
import importlib.util
import os
import subprocess
import sys
import time


def require(versor, modules, install):
    """Stops with one line and exit code 2, before anything is timed, where the versor
    binary is not built or a module the peer imports is not installed (`install`
    says how to get them)."""
    if not os.access(versor, os.X_OK):
        refuse(f"{versor}: not built; run `cargo build --release` first (or pass --versor PATH)")
    missing = [m for m in modules if importlib.util.find_spec(m) is None]
    if missing:
        refuse(f"the peer needs {', '.join(missing)}, not installed here: {install}")


def refuse(line):
    """One line on stderr, exit code 2."""
    print(line, file=sys.stderr)
    sys.exit(2)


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
