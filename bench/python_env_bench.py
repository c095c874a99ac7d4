#!/usr/bin/env python3
"""Steps per second of a Python step loop on lithe's symbolic simulator (docs/benchmarks.md):
one lithe.make environment, and lithe.VectorEnv with n = 64 on 1 and 2 threads, observation
facts + action mask, no text, uniform random actions drawn before the loop; with the C++ loop
(`lithe bench simulator`, the same activity, facts + mask) measured in the same run as the
baseline. Prints one JSON object per line.

    PYTHONPATH=build/release/lib/python3/dist-packages bench/python_env_bench.py \
        [--activity locking_every_window] [--steps 400000] [--lithe build/release/bin/lithe]

"per_cpu_s" is over the process's CPU time (all its threads: the figure per core on a shared
machine), "per_s" over the wall time.
"""

import argparse
import json
import os
import subprocess
import time

import numpy as np

import lithe

PARTS = ["facts", "mask"]


def timed(loop):
    wall, cpu = time.perf_counter(), time.process_time()
    steps = loop()
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    return {"steps": steps, "per_s": round(steps / wall), "per_cpu_s": round(steps / cpu)}


def single(activity, steps):
    env = lithe.make(activity, simulator="symbolic", parts=PARTS)
    n = env.action_space.nvec[1]
    actions = np.random.default_rng(0).integers([7, n], size=(steps, 2))
    env.reset(seed=0)

    def loop():
        step, reset = env.step, env.reset
        for a in actions:
            _, _, term, trunc, _ = step(a)
            if term or trunc:
                reset()
        return steps
    return timed(loop)


def vector(activity, steps, n, threads):
    venv = lithe.VectorEnv(activity, n, simulator="symbolic", parts=PARTS, threads=threads)
    objects = venv.single_action_space.nvec[1]
    batches = steps // n
    actions = np.random.default_rng(0).integers([7, objects], size=(64, n, 2))
    venv.reset(seed=0)

    def loop():
        step = venv.step
        for t in range(batches):
            step(actions[t % 64])
        return batches * n
    out = timed(loop)
    out["threads"] = venv.threads
    return out


def cpp(lithe_bin, activity, steps):
    text = subprocess.run([lithe_bin, "bench", "simulator", "--simulator", "symbolic",
                           "--activity", activity, "--steps", str(steps)],
                          check=True, capture_output=True, text=True).stdout
    return json.loads(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--activity", default="locking_every_window")
    ap.add_argument("--steps", type=int, default=400_000)
    ap.add_argument("--n", type=int, default=64)
    ap.add_argument("--lithe", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                    "release", "bin", "lithe"))
    a = ap.parse_args()
    print(json.dumps({"what": "cpp lithe bench simulator", "activity": a.activity,
                      **cpp(a.lithe, a.activity, a.steps)}), flush=True)
    print(json.dumps({"what": "python single env", "activity": a.activity,
                      **single(a.activity, a.steps // 4)}), flush=True)
    for threads in (1, 2):
        print(json.dumps({"what": f"python VectorEnv n={a.n}", "activity": a.activity,
                          **vector(a.activity, a.steps, a.n, threads)}), flush=True)


if __name__ == "__main__":
    main()
