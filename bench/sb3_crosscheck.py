#!/usr/bin/env python3
"""Stable-Baselines3's PPO against lithe's ppo on lithe's own activities (docs/benchmarks.md).

Both sides get the paper's setting: SB3 2.4.1 PPO with its defaults (MlpPolicy, n_steps 2048,
batch 64, 10 epochs, lr 3e-4), MultiDiscrete([7, objects]), no mask, the `hashing` encoder's
vectors of the state and goal texts concatenated (lithe.make(..., encoder="hashing"), what
lithe's ppo sees by default); lithe's ppo with its defaults (SB3's) through `lithe run`. The
symbolic simulator, EPISODES episodes, seeds 0..SEEDS-1 each, in the same run.

    bench/sb3_crosscheck.py --out /tmp/xcheck [--episodes 512] [--seeds 5] [--activities A,B]
    bench/sb3_crosscheck.py --out /tmp/xcheck --report   # the tables and the figure only

Each SB3 run writes <out>/sb3/<activity>/seed_<k>.csv (one line per episode: reward, length)
when it finishes; a rerun skips the runs already there, and --report uses what is there, so a
partial run reports partial figures (the table says how many seeds each side has).
Needs PYTHONPATH with the lithe module and the SB3 / Gymnasium sources (the reference folder),
and for SB3's speed an OpenBLAS on LD_LIBRARY_PATH as <reference>/sb3_ppo.sh unpacks it
(Debian's torch without recommends falls back to the reference BLAS: 12x slower products
measured here). --partial reports SB3 runs still going (their .partial files, written after
every rollout), every run of an activity cut to the fewest episodes any has.
"""

import argparse
import csv
import json
import os
import subprocess
import sys
import time

import numpy as np

PAPER = ("cleaning_microwave_oven", "locking_every_window", "storing_food",
         "cleaning_kitchen_cupboard", "putting_away_Halloween_decorations",
         "collect_misplaced_items", "putting_dishes_away_after_cleaning")
PAPER_TABLE1 = {"storing_food": -8.5, "cleaning_kitchen_cupboard": -34.5,
                "putting_away_Halloween_decorations": 1.1, "collect_misplaced_items": 4.0,
                "putting_dishes_away_after_cleaning": -7.0, "locking_every_window": 196.0,
                "cleaning_microwave_oven": 189.0}


def sb3_run(activity, seed, episodes, path):
    """One SB3 PPO run; writes its episodes to path (atomically, when done)."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback

    import lithe
    torch.set_num_threads(1)
    env = lithe.make(activity, simulator="symbolic", encoder="hashing", seed=seed)
    model = PPO("MlpPolicy", env, seed=seed, device="cpu")
    rows = []

    class Episodes(BaseCallback):
        def _on_step(self):
            for info in self.locals["infos"]:
                if "episode" in info:
                    rows.append((info["episode"]["r"], info["episode"]["l"]))
            return len(rows) < episodes

        def _on_rollout_end(self):  # what is done so far, for a report of partial runs
            write_episodes(path + ".partial", rows)

    start = time.time()
    model.learn(episodes * env.spec_info["max_episode_steps"] + model.n_steps,
                callback=Episodes())
    seconds = time.time() - start
    write_episodes(path, rows[:episodes])
    steps = sum(l for _, l in rows)
    print(f"sb3 {activity} seed {seed}: {len(rows)} episodes, {steps} steps, {seconds:.0f} s "
          f"({steps / seconds:.0f} steps/s), final {final(np.array([r for r, _ in rows])):.1f}",
          flush=True)


def write_episodes(path, rows):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write("reward,length\n")
        for r, l in rows:
            f.write(f"{r},{l}\n")
    os.replace(tmp, path)


def lithe_runs(lithe_bin, activities, episodes, seeds, out):
    spec = os.path.join(out, "lithe_spec.yaml")
    with open(spec, "w") as f:
        f.write(f"lithe: 1\nname: sb3_crosscheck\nseed: 0\nstudy: scratch\n"
                f"activities: [{', '.join(activities)}]\nsimulator: {{name: symbolic}}\n"
                f"encoder: {{name: hashing}}\nlearner: {{name: ppo}}\n"
                f"train: {{episodes: {episodes}, runs: {seeds}}}\n")
    start = time.time()
    subprocess.run([lithe_bin, "-q", "run", spec, "--out", os.path.join(out, "lithe")],
                   check=True, stdout=subprocess.DEVNULL)
    print(f"lithe ppo: {len(activities)} activities x {seeds} runs in {time.time() - start:.0f} s",
          flush=True)


def final(rewards):
    """The study's final reward: the mean of the last 10% of episodes."""
    k = max(1, len(rewards) // 10)
    return float(np.mean(rewards[-k:]))


def read_rewards(path, column="reward"):
    with open(path) as f:
        return np.array([float(r[column]) for r in csv.DictReader(f)])


def curves(out, activity, seeds, partial=False):
    """{side: [rewards of each seed's run]} for the runs that are there. With partial, SB3 runs
    still going count with the episodes they have, and every run of the activity (both sides)
    is cut to the fewest episodes any has, so the two sides are compared at the same budget."""
    sides = {"sb3": [], "lithe": []}
    for k in range(seeds):
        p = os.path.join(out, "sb3", activity, f"seed_{k}.csv")
        if os.path.exists(p):
            sides["sb3"].append(read_rewards(p))
        elif partial and os.path.exists(p + ".partial"):
            sides["sb3"].append(read_rewards(p + ".partial"))
        p = os.path.join(out, "lithe", "runs", activity, f"run_{k}", "episodes.csv")
        if os.path.exists(os.path.join(os.path.dirname(p), "result.json")):
            sides["lithe"].append(read_rewards(p))
    if partial and sides["sb3"]:
        n = min(len(r) for rs in sides.values() for r in rs)
        sides = {side: [r[:n] for r in rs] for side, rs in sides.items()}
    return sides


def binned(rewards, width):
    n = len(rewards) // width
    return rewards[: n * width].reshape(n, width).mean(axis=1)


def report(out, activities, seeds, episodes, width=32, partial=False):
    lines = ["| activity | paper (Table 1) | episodes | SB3 PPO final (seeds: range) | lithe ppo "
             "final (seeds: range) |", "|---|---:|---:|---:|---:|"]
    data = os.path.join(out, "curves.dat")
    plotted = []
    with open(data, "w") as f:
        for activity in activities:
            sides = curves(out, activity, seeds, partial)
            cells = []
            for side in ("sb3", "lithe"):
                finals = [final(r) for r in sides[side]]
                cells.append(f"{np.mean(finals):.1f} ({len(finals)}: {min(finals):.1f} to "
                             f"{max(finals):.1f})" if finals else "not run")
            n = min((len(r) for rs in sides.values() for r in rs), default=0)
            lines.append(f"| {activity} | {PAPER_TABLE1[activity]} | {n} | {cells[0]} | "
                         f"{cells[1]} |")
            if not (sides["sb3"] and sides["lithe"]):
                continue
            f.write(f"# {activity}\n")
            means = {s: np.mean([binned(r, width) for r in sides[s]], axis=0) for s in sides}
            for i in range(min(len(means["sb3"]), len(means["lithe"]))):
                f.write(f"{(i + 1) * width} {means['sb3'][i]:.3f} {means['lithe'][i]:.3f}\n")
            f.write("\n\n")
            plotted.append(activity)
    table = "\n".join(lines)
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(table + "\n")
    print(table)
    if plotted:
        plot(out, data, plotted, width)


def plot(out, data, activities, width):
    cols = min(4, len(activities))
    rows = (len(activities) + cols - 1) // cols
    script = [f"set terminal svg size {360 * cols},{280 * rows} font 'sans,11'",
              f"set output '{os.path.join(out, 'curves.svg')}'",
              f"set multiplot layout {rows},{cols}", "set key bottom right",
              "set xlabel 'episode'", "set ylabel 'mean reward'"]
    for i, a in enumerate(activities):
        script += [f"set title '{a}' noenhanced",
                   f"plot '{data}' index {i} using 1:2 with lines lw 2 title 'SB3 PPO', "
                   f"'' index {i} using 1:3 with lines lw 2 title 'lithe ppo'"]
    script.append("unset multiplot")
    subprocess.run(["gnuplot"], input="\n".join(script), text=True, check=True)
    print(f"figure: {os.path.join(out, 'curves.svg')} (means over seeds of {width}-episode bins)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--episodes", type=int, default=512)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--activities", default=",".join(PAPER))
    ap.add_argument("--lithe", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                    "release", "bin", "lithe"))
    ap.add_argument("--report", action="store_true", help="only the tables and the figure")
    ap.add_argument("--partial", action="store_true",
                    help="report: include SB3 runs still going, every run cut to the same length")
    ap.add_argument("--sb3-only", action="store_true", help="skip lithe's runs")
    ap.add_argument("--lithe-only", action="store_true", help="skip SB3's runs")
    ap.add_argument("--one", help="internal: ACTIVITY,SEED,PATH: one SB3 run in this process")
    a = ap.parse_args()
    if a.one:
        activity, seed, path = a.one.split(",", 2)
        sb3_run(activity, int(seed), a.episodes, path)
        return
    activities = a.activities.split(",")
    os.makedirs(a.out, exist_ok=True)
    if not a.report:
        if not a.sb3_only:
            lithe_runs(a.lithe, activities, a.episodes, a.seeds, a.out)
        for activity in [] if a.lithe_only else activities:
            os.makedirs(os.path.join(a.out, "sb3", activity), exist_ok=True)
            for k in range(a.seeds):
                path = os.path.join(a.out, "sb3", activity, f"seed_{k}.csv")
                if not os.path.exists(path):  # each run in its own process: torch's state
                    subprocess.run([sys.executable, __file__, "--out", a.out, "--episodes",
                                    str(a.episodes), "--one", f"{activity},{k},{path}"],
                                   check=True)
    report(a.out, activities, a.seeds, a.episodes, partial=a.partial)
    with open(os.path.join(a.out, "settings.json"), "w") as f:
        json.dump(vars(a), f)


if __name__ == "__main__":
    main()
