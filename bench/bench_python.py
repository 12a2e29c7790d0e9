#!/usr/bin/python3
"""The cost of driving fracdem from Python (docs/performance.md, "Python").

    PYTHONPATH=build/release/python /usr/bin/python3 bench/bench_python.py [--steps N] [--repeat R]

1. Stepping: the 40k-particle spring lattice (scenes/lattice_tension.yaml at
   200 x 200, no output), N steps taken as one call into the kernel
   (Session._step(N), the C++ loop alone) against N/100 calls of step(100) from
   Python, on two sessions of the scene stepped alike, interleaved, best of R; and `fracdem run` on the same scene for
   scale (it includes the set-up).
2. Reading a column: s.particles["x"] for 4k and 40k particles; a view costs
   the same whatever the size (no copy), a copy grows with it.
Prints particle-steps per second and the overhead in per cent. Not a test: the
figures depend on the machine and on what else it runs.
"""

import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import fracdem

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
SCENE = os.path.join(ROOT, "scenes", "lattice_tension.yaml")


def lattice(n):
    return fracdem.load(SCENE, set={"model.nx": n, "model.ny": n, "loading[1].group.x_above": n - 1.25,
                                    "output": "[]", "stop.broken_in_two": "false", "stop.max_steps": 10**9})


def timed(f):
    t0 = time.perf_counter()
    f()
    return time.perf_counter() - t0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--runner", default=os.path.join(ROOT, "build", "release", "bin", "fracdem"))
    args = ap.parse_args()
    n_steps, chunk = args.steps, 100
    scene = lattice(200)
    # Two sessions of the same scene, stepped alike: each measurement finds both in
    # the same state (the lattice breaks as it is pulled, and a broken lattice steps faster).
    a, b = fracdem.Session(scene), fracdem.Session(scene)
    for s in (a, b):
        s.prepare()
        s.step(200)  # warm: caches, the first neighbour rebuilds
    particles = len(a.particles["x"])
    one_call, chunked = [], []
    for _ in range(args.repeat):
        one_call.append(timed(lambda: a._step(n_steps, 1)))
        chunked.append(timed(lambda: [b.step(chunk) for _ in range(n_steps // chunk)]))
    assert np.array_equal(a.particles["x"], b.particles["x"])  # the same steps, bit for bit
    best_one, best_chunked = min(one_call), min(chunked)
    print(f"lattice of {particles} particles, {n_steps} steps, best of {args.repeat}, one thread")
    print(f"  one call into the kernel:  {best_one:.3f} s  {particles * n_steps / best_one / 1e6:.2f} M particle-steps/s")
    print(f"  step({chunk}) from Python:   {best_chunked:.3f} s  "
          f"{particles * n_steps / best_chunked / 1e6:.2f} M particle-steps/s")
    print(f"  overhead of stepping from Python in chunks of {chunk}: {100 * (best_chunked / best_one - 1):+.2f} %")
    if os.path.exists(args.runner):
        with tempfile.TemporaryDirectory() as out:
            cmd = [args.runner, "run", SCENE, "--quiet", "--out", out, "--threads", "1",
                   "--set", "model.nx=200", "--set", "model.ny=200", "--set", "loading[1].group.x_above=198.75",
                   "--set", "output=[]", "--set", "stop.broken_in_two=false", "--set", f"stop.max_steps={n_steps}"]
            wall = min(timed(lambda: subprocess.run(cmd, check=True)) for _ in range(args.repeat))
        print(f"  fracdem run, same steps:   {wall:.3f} s (with set-up: generation, the time-step probe)")

    print("reading a column (s.particles['x']), best of 2000 calls:")
    for n in (63, 200):
        t = fracdem.Session(lattice(n))
        t.prepare()
        view = min(timed(lambda: t.particles["x"]) for _ in range(2000))
        copy = min(timed(lambda: np.array(t.particles["x"])) for _ in range(2000))
        print(f"  {len(t.particles['x']):6d} particles: view {view * 1e6:6.2f} µs, copy {copy * 1e6:6.2f} µs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
