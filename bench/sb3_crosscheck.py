#!/usr/bin/env python3
"""Stable-Baselines3's PPO against lithe's ppo on lithe's own activities (docs/benchmarks.md).

Both sides get the paper's setting: SB3 2.4.1 PPO with its defaults (MlpPolicy, n_steps 2048,
batch 64, 10 epochs, lr 3e-4), MultiDiscrete([7, objects]), no mask, the `hashing` encoder's
vectors of the state and goal texts concatenated (lithe.make(..., encoder="hashing"), what
lithe's ppo sees by default); lithe's ppo with its defaults (SB3's) through `lithe run`. The
symbolic simulator, EPISODES episodes, seeds 0..SEEDS-1 each, in the same run.
--flat changes the action space on both sides to one categorical over the (primitive, object)
pairs: SB3 on Discrete(7 * objects) (iGibson BehaviorMPEnv's), lithe's ppo with action_head:
joint (docs/findings.md, "Against the action space and the mask").

    bench/sb3_crosscheck.py --out /tmp/xcheck [--episodes 512] [--seeds 5] [--activities A,B]
        [--jobs 2] [--first cleaning_microwave_oven,locking_every_window]
    bench/sb3_crosscheck.py --out /tmp/xcheck --report   # the tables and the figures only

The runs go in --jobs processes at once: lithe's side as one `lithe run` on one thread, SB3's
one process per run, in this order: every seed of the --first activities, then the others seed
by seed (seed 0 of each, then seed 1...), so a run cut short by a deadline has the activities
that matter most complete and a few seeds of every other.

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


def sb3_run(activity, seed, episodes, path, flat=False):
    """One SB3 PPO run; writes its episodes to path (atomically, when done). flat: actions as
    Discrete(7 * objects), BehaviorMPEnv's, instead of the paper's MultiDiscrete pair."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback

    import lithe
    torch.set_num_threads(1)
    env = lithe.make(activity, simulator="symbolic", encoder="hashing", seed=seed,
                     action_format="flat" if flat else "multidiscrete")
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


def lithe_command(lithe_bin, activities, episodes, seeds, out, trace, flat):
    """`lithe run` of lithe's side on one thread (resumes what a previous call finished)."""
    spec = os.path.join(out, "lithe_spec.yaml")
    with open(spec, "w") as f:
        f.write(f"lithe: 1\nname: sb3_crosscheck\nseed: 0\nstudy: scratch\n"
                f"activities: [{', '.join(activities)}]\nsimulator: {{name: symbolic}}\n"
                f"encoder: {{name: hashing}}\n"
                f"learner: {{name: ppo{', action_head: joint' if flat else ''}}}\n"
                f"train: {{episodes: {episodes}, runs: {seeds}}}\n")
    return [lithe_bin, "-q", "run", spec, "--out", os.path.join(out, "lithe"), "--set",
            "threads=1"] + (["--trace"] if trace else [])


def sb3_order(activities, seeds, first):
    """(activity, seed) of SB3's runs: every seed of `first`, then the rest seed by seed."""
    head = [(a, k) for a in activities if a in first for k in range(seeds)]
    return head + [(a, k) for k in range(seeds) for a in activities if a not in first]


def run_jobs(jobs, width):
    """Runs the (name, command) jobs, `width` processes at once, in order; fails on the first
    that fails (after the others running end), naming it."""
    running, failed = [], []
    for name, command in jobs:
        while len(running) >= width:
            running, failed = wait_one(running, failed)
        if failed:
            break
        print(f"start {name}", flush=True)
        running.append((name, time.time(), subprocess.Popen(command)))
    while running:
        running, failed = wait_one(running, failed)
    if failed:
        sys.exit(f"sb3_crosscheck: failed: {', '.join(failed)}")


def wait_one(running, failed):
    pid, status = os.wait()
    for job in running:
        name, start, proc = job
        if proc.pid == pid:
            proc.returncode = os.waitstatus_to_exitcode(status)
            print(f"done {name} in {time.time() - start:.0f} s (exit {proc.returncode})",
                  flush=True)
            return [j for j in running if j is not job], failed + (
                [name] if proc.returncode else [])
    return running, failed


def final(rewards):
    """The study's final reward: the mean of the last 10% of episodes."""
    k = max(1, len(rewards) // 10)
    return float(np.mean(rewards[-k:]))


def solved(lengths, max_steps=64):
    """The fraction of the last 10% of episodes that ended before the step limit (the paper's
    activities stop at max_steps 64 and terminate only when the goal holds)."""
    k = max(1, len(lengths) // 10)
    return float(np.mean(lengths[-k:] < max_steps))


def read_rewards(path, column="reward"):
    with open(path) as f:
        return np.array([float(r[column]) for r in csv.DictReader(f)])


def curves(out, activity, seeds, partial=False, column="reward"):
    """{side: [rewards of each seed's run]} for the runs that are there. With partial, SB3 runs
    still going count with the episodes they have, and every run of the activity (both sides)
    is cut to the fewest episodes any has, so the two sides are compared at the same budget."""
    sides = {"sb3": [], "lithe": []}
    for k in range(seeds):
        p = os.path.join(out, "sb3", activity, f"seed_{k}.csv")
        if os.path.exists(p):
            sides["sb3"].append(read_rewards(p, column))
        elif partial and os.path.exists(p + ".partial"):
            sides["sb3"].append(read_rewards(p + ".partial", column))
        p = os.path.join(out, "lithe", "runs", activity, f"run_{k}", "episodes.csv")
        if os.path.exists(os.path.join(os.path.dirname(p), "result.json")):
            sides["lithe"].append(read_rewards(p, column))
    if partial and sides["sb3"]:
        n = min(len(r) for rs in sides.values() for r in rs)
        sides = {side: [r[:n] for r in rs] for side, rs in sides.items()}
    return sides


def binned(rewards, width):
    n = len(rewards) // width
    return rewards[: n * width].reshape(n, width).mean(axis=1)


def report(out, activities, seeds, width=32, partial=False, flat=False):
    lines = ["| activity | paper (Table 1) | episodes | SB3 PPO final (seeds: range) | lithe ppo "
             "final (seeds: range) | solved, last 10%: SB3 / lithe |",
             "|---|---:|---:|---:|---:|---:|"]
    for activity in activities:
        sides = curves(out, activity, seeds, partial)
        lengths = curves(out, activity, seeds, partial, column="length")
        cells, rates = [], []
        for side in ("sb3", "lithe"):
            finals = [final(r) for r in sides[side]]
            cells.append(f"{np.mean(finals):.1f} ({len(finals)}: {min(finals):.1f} to "
                         f"{max(finals):.1f})" if finals else "not run")
            rates.append(f"{100 * np.mean([solved(n) for n in lengths[side]]):.0f}%"
                         if lengths[side] else "-")
        n = min((len(r) for rs in sides.values() for r in rs), default=0)
        lines.append(f"| {activity} | {PAPER_TABLE1[activity]} | {n} | {cells[0]} | "
                     f"{cells[1]} | {rates[0]} / {rates[1]} |")
        if sides["sb3"] and sides["lithe"]:
            plot(out, activity, sides, width, flat)
    table = "\n".join(lines)
    with open(os.path.join(out, "table.md"), "w") as f:
        f.write(table + "\n")
    print(table)


def plot(out, activity, sides, width, flat=False):
    """<out>/curves_<activity>.svg: each side's mean over its seeds of width-episode bins, and
    the band from the lowest to the highest seed's bin (flat: the title says so)."""
    data = os.path.join(out, f"curves_{activity}.dat")
    bins = {s: np.array([binned(r, width) for r in rs]) for s, rs in sides.items()}
    n = min(b.shape[1] for b in bins.values())
    with open(data, "w") as f:
        f.write("# episode, then mean min max of SB3's seeds, then of lithe's\n")
        for i in range(n):
            cols = [f"{v:.3f}" for s in ("sb3", "lithe")
                    for v in (bins[s][:, i].mean(), bins[s][:, i].min(), bins[s][:, i].max())]
            f.write(f"{(i + 1) * width} {' '.join(cols)}\n")
    svg = os.path.join(out, f"curves_{activity}.svg")
    label = {s: f"{name} ({len(sides[s])} seeds)" for s, name in (("sb3", "SB3 PPO"),
                                                                  ("lithe", "lithe ppo"))}
    script = ["set terminal svg size 560,360 font 'sans,11'", f"set output '{svg}'",
              f"set title '{activity}{' (one categorical over the pairs)' if flat else ''}: "
              f"mean reward of {width}-episode bins' noenhanced",
              "set key top left noenhanced", "set xlabel 'episode'", "set ylabel 'reward'",
              "set style fill transparent solid 0.2 noborder",
              f"plot '{data}' using 1:3:4 with filledcurves lc rgb '#1f77b4' notitle, "
              f"'' using 1:6:7 with filledcurves lc rgb '#d62728' notitle, "
              f"'' using 1:2 with lines lw 2 lc rgb '#1f77b4' title '{label['sb3']}', "
              f"'' using 1:5 with lines lw 2 lc rgb '#d62728' title '{label['lithe']}'"]
    subprocess.run(["gnuplot"], input="\n".join(script), text=True, check=True)
    print(f"figure: {svg} (mean and seeds' range of {width}-episode bins)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--episodes", type=int, default=512)
    ap.add_argument("--seeds", type=int, default=5)
    ap.add_argument("--activities", default=",".join(PAPER))
    ap.add_argument("--first", default="cleaning_microwave_oven,locking_every_window",
                    help="activities whose SB3 seeds all run before the others'")
    ap.add_argument("--jobs", type=int, default=1, help="processes at once")
    ap.add_argument("--lithe", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                    "release", "bin", "lithe"))
    ap.add_argument("--report", action="store_true", help="only the tables and the figures")
    ap.add_argument("--partial", action="store_true",
                    help="report: include SB3 runs still going, every run cut to the same length")
    ap.add_argument("--trace", action="store_true",
                    help="lithe's runs also write steps.csv (scripts/learning_gap.py reads them)")
    ap.add_argument("--flat", action="store_true",
                    help="SB3 on Discrete(7 x objects), lithe's ppo with action_head: joint "
                    "(one categorical over the pairs, BehaviorMPEnv's action space)")
    ap.add_argument("--sb3-only", action="store_true", help="skip lithe's runs")
    ap.add_argument("--lithe-only", action="store_true", help="skip SB3's runs")
    ap.add_argument("--one", help="internal: ACTIVITY,SEED,PATH: one SB3 run in this process")
    a = ap.parse_args()
    if a.one:
        activity, seed, path = a.one.split(",", 2)
        sb3_run(activity, int(seed), a.episodes, path, a.flat)
        return
    activities = a.activities.split(",")
    os.makedirs(a.out, exist_ok=True)
    if not a.report:
        jobs = [] if a.sb3_only else [("lithe ppo", lithe_command(
            a.lithe, activities, a.episodes, a.seeds, a.out, a.trace, a.flat))]
        for activity, k in [] if a.lithe_only else sb3_order(activities, a.seeds,
                                                             a.first.split(",")):
            os.makedirs(os.path.join(a.out, "sb3", activity), exist_ok=True)
            path = os.path.join(a.out, "sb3", activity, f"seed_{k}.csv")
            if not os.path.exists(path):  # each run in its own process: torch's state
                jobs.append((f"sb3 {activity} seed {k}", [
                    sys.executable, __file__, "--out", a.out, "--episodes", str(a.episodes),
                    "--one", f"{activity},{k},{path}"] + (["--flat"] if a.flat else [])))
        run_jobs(jobs, a.jobs)
    report(a.out, activities, a.seeds, partial=a.partial, flat=a.flat)
    with open(os.path.join(a.out, "settings.json"), "w") as f:
        json.dump(vars(a), f)


if __name__ == "__main__":
    main()
