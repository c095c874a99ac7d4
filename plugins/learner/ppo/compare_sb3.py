#!/usr/bin/env python3
"""Learning curves of lithe's ppo and SB3's PPO on the proxy workload, compared at fixed steps.

Reads SB3 Monitor CSVs (`sb3_ppo.sh --curve PREFIX` writes PREFIX.rep<k>.monitor.csv: r, l, t)
and lithe's episode CSVs (`lithe bench learner --curve FILE`: r, l, steps) and prints, for each
run and each step count S, the mean reward of the last --window episodes finished by step S
(SB3's rollout/ep_rew_mean with stats_window_size 100, taken at exactly S steps for both), then
each side's seed range and mean, and whether lithe's mean lies inside SB3's seed range.

    compare_sb3.py --sb3 'sb3.rep*.monitor.csv' --lithe 'lithe.seed*.csv' --at 25000,50000,100000
"""
import argparse
import csv
import glob
import json
import statistics


def read_episodes(path):
    """(reward, cumulative steps at the episode's end) for every episode of one run."""
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    rows = list(csv.DictReader(lines))
    out, steps = [], 0
    for row in rows:
        if None in row.values() or "" in row.values():
            continue  # a line still being written
        if "steps" in row:  # lithe: steps so far
            steps = int(float(row["steps"]))
        else:  # SB3 Monitor: lengths only
            steps += int(row["l"])
        out.append((float(row["r"]), steps))
    return out


def mean_at(episodes, at, window):
    done = [r for r, s in episodes if s <= at]
    if not done or episodes[-1][1] < at:
        return float("nan")  # the run has not reached this step (yet)
    last = done[-window:]
    return sum(last) / len(last)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sb3", required=True, help="glob of SB3 Monitor CSVs")
    ap.add_argument("--lithe", required=True, help="glob of lithe bench --curve CSVs")
    ap.add_argument("--at", default="25000,50000,100000")
    ap.add_argument("--window", type=int, default=100)
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    args = ap.parse_args()
    at = [int(x) for x in args.at.split(",")]
    sides = {}
    for name, pattern in (("sb3", args.sb3), ("lithe", args.lithe)):
        files = sorted(glob.glob(pattern))
        if not files:
            raise SystemExit(f"no files match {pattern}")
        sides[name] = {f: [mean_at(read_episodes(f), s, args.window) for s in at] for f in files}
    result = {"at": at, "runs": sides, "summary": {}}
    for k, s in enumerate(at):
        sb3 = [v[k] for v in sides["sb3"].values() if v[k] == v[k]]  # runs that got there
        li = [v[k] for v in sides["lithe"].values() if v[k] == v[k]]
        if not sb3 or not li:
            continue
        m = statistics.mean(li)
        result["summary"][s] = {"sb3_runs": len(sb3), "lithe_runs": len(li), "sb3_min": min(sb3), "sb3_max": max(sb3), "sb3_mean": statistics.mean(sb3),
                                "lithe_min": min(li), "lithe_max": max(li), "lithe_mean": m,
                                "lithe_mean_in_sb3_range": min(sb3) <= m <= max(sb3)}
    if args.json:
        print(json.dumps(result))
        return
    for name, runs in sides.items():
        for f, v in runs.items():
            print(f"{name:6s} {f}: " + "  ".join(f"{s}: {x:6.1f}" for s, x in zip(at, v)))
    for s, r in result["summary"].items():
        print(f"at {s}: SB3 ({r['sb3_runs']} runs) {r['sb3_min']:.1f}-{r['sb3_max']:.1f} (mean {r['sb3_mean']:.1f}), "
              f"lithe ({r['lithe_runs']} runs) {r['lithe_min']:.1f}-{r['lithe_max']:.1f} (mean {r['lithe_mean']:.1f}), "
              f"lithe mean inside SB3's range: {r['lithe_mean_in_sb3_range']}")


if __name__ == "__main__":
    main()
