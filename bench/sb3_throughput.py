#!/usr/bin/env python3
"""Training throughput on a real activity (docs/benchmarks.md): Stable-Baselines3 2.4.1's PPO
(defaults, one torch thread) on lithe.VectorEnv with n_envs 1 and 8 (lithe.sb3.VecEnv), against
lithe's ppo (`lithe bench learner --workload activity`, n_envs 1 and 8) in the same run: the
symbolic simulator, the hashing encoder (state + goal, 1024 inputs), the same step budget.
Prints one JSON object per line: steps per wall second and per CPU second of the process.

    PYTHONPATH=build/release/lib/python3/dist-packages:<reference>/src \
        bench/sb3_throughput.py [--activity locking_every_window] [--steps 16384]
"""

import argparse
import json
import os
import subprocess
import time


def sb3(activity, n_envs, steps):
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecMonitor

    import lithe
    import lithe.sb3
    torch.set_num_threads(1)
    venv = VecMonitor(lithe.sb3.VecEnv(lithe.VectorEnv(
        activity, n_envs, simulator="symbolic", encoder="hashing", seed=0, threads=1)))
    model = PPO("MlpPolicy", venv, seed=0, device="cpu", n_steps=2048 // n_envs)
    wall, cpu = time.perf_counter(), time.process_time()
    model.learn(steps)
    wall, cpu = time.perf_counter() - wall, time.process_time() - cpu
    done = model.num_timesteps
    return {"steps": done, "steps_per_s": round(done / wall), "steps_per_cpu_s": round(done / cpu)}


def lithe_ppo(lithe_bin, activity, n_envs, steps):
    out = subprocess.run([lithe_bin, "bench", "learner", "--workload", "activity", "--activity",
                          activity, "--simulator", "symbolic", "--encoder", "hashing", "--steps",
                          str(steps), "--ppo", f"n_envs={n_envs}", "--ppo",
                          f"n_steps={2048 // n_envs}"],
                         check=True, capture_output=True, text=True).stdout
    j = json.loads(out)
    return {"steps": j.get("steps"), "steps_per_s": round(j["steps_per_s"]),
            "steps_per_cpu_s": round(j["steps_per_cpu_s"])}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--activity", default="locking_every_window")
    ap.add_argument("--steps", type=int, default=16384)
    ap.add_argument("--lithe", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                    "release", "bin", "lithe"))
    a = ap.parse_args()
    for n_envs in (1, 8):
        for side, run in (("lithe ppo", lambda: lithe_ppo(a.lithe, a.activity, n_envs, a.steps)),
                          ("sb3 ppo on lithe.VectorEnv", lambda: sb3(a.activity, n_envs, a.steps))):
            print(json.dumps({"what": side, "n_envs": n_envs, "activity": a.activity, **run()}),
                  flush=True)


if __name__ == "__main__":
    main()
