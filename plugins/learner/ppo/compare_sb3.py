#!/usr/bin/env python3
"""Learning curves of lithe's ppo and SB3's PPO on the proxy workload, compared at fixed steps.

Reads SB3 Monitor CSVs (`sb3_ppo.sh --curve PREFIX` writes PREFIX.rep<k>.monitor.csv: r, l, t)
and lithe's episode CSVs (`lithe bench learner --curve FILE`: r, l, steps) and prints, for each
run and each step count S, the mean reward of the last --window episodes finished by step S
(SB3's rollout/ep_rew_mean with stats_window_size 100, taken at exactly S steps for both), then
each side's seed range and mean, and whether lithe's mean lies inside SB3's seed range; then
both learning curves: the same mean every --every steps, averaged over each side's runs with
their minimum and maximum (--curve FILE writes them as CSV too). --markdown prints the two tables
in the form docs/benchmarks.md carries.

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


def spread(values):
    """(runs, mean, min, max) of the runs that reached a point; NaN-free."""
    v = [x for x in values if x == x]
    if not v:
        return 0, float("nan"), float("nan"), float("nan")
    return len(v), statistics.mean(v), min(v), max(v)


def curves(episodes, every, window):
    """For each side, rows (steps, runs, mean, min, max) every `every` steps up to the longest run."""
    longest = max(e[-1][1] for side in episodes.values() for e in side.values() if e)
    points = range(every, longest + 1, every)
    return {name: [(s, *spread([mean_at(e, s, window) for e in side.values()])) for s in points]
            for name, side in episodes.items()}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sb3", required=True, help="glob of SB3 Monitor CSVs")
    ap.add_argument("--lithe", required=True, help="glob of lithe bench --curve CSVs")
    ap.add_argument("--at", default="25000,50000,100000")
    ap.add_argument("--window", type=int, default=100)
    ap.add_argument("--every", type=int, default=5000, help="steps between the curves' points")
    ap.add_argument("--curve", help="write both mean curves (with min and max over runs) as CSV")
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    ap.add_argument("--markdown", action="store_true", help="print the tables as Markdown")
    args = ap.parse_args()
    at = [int(x) for x in args.at.split(",")]
    episodes, sides = {}, {}
    for name, pattern in (("sb3", args.sb3), ("lithe", args.lithe)):
        files = sorted(glob.glob(pattern))
        if not files:
            raise SystemExit(f"no files match {pattern}")
        episodes[name] = {f: read_episodes(f) for f in files}
        sides[name] = {f: [mean_at(e, s, args.window) for s in at] for f, e in episodes[name].items()}
    curve = curves(episodes, args.every, args.window)
    if args.curve:
        with open(args.curve, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["steps"] + [f"{n}_{c}" for n in curve for c in ("runs", "mean", "min", "max")])
            for rows in zip(*curve.values()):
                w.writerow([rows[0][0]] + [f"{x:.2f}" if isinstance(x, float) else x
                                           for row in rows for x in row[1:]])
    result = {"at": at, "runs": sides, "summary": {}, "curve": curve}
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
    if args.markdown:
        print_markdown(result, at)
        return
    for name, runs in sides.items():
        for f, v in runs.items():
            print(f"{name:6s} {f}: " + "  ".join(f"{s}: {x:6.1f}" for s, x in zip(at, v)))
    for s, r in result["summary"].items():
        print(f"at {s}: SB3 ({r['sb3_runs']} runs) {r['sb3_min']:.1f}-{r['sb3_max']:.1f} (mean {r['sb3_mean']:.1f}), "
              f"lithe ({r['lithe_runs']} runs) {r['lithe_min']:.1f}-{r['lithe_max']:.1f} (mean {r['lithe_mean']:.1f}), "
              f"lithe mean inside SB3's range: {r['lithe_mean_in_sb3_range']}")
    print(f"mean curves (mean of the last {args.window} episodes every {args.every} steps; "
          "mean over runs, min-max):")
    for rows in zip(*curve.values()):
        print(f"{rows[0][0]:7d}  " + "  ".join(f"{name} {r[2]:6.1f} ({r[3]:.1f}-{r[4]:.1f}, {r[1]} runs)"
                                               for name, r in zip(curve, rows)))


def print_markdown(result, at):
    def cell(x):
        return "" if x != x else f"{x:.1f}"

    n = max(len(r) for r in result["runs"].values())  # columns: run k is the k-th file by name
    print("| | " + " | ".join(f"run {k}" for k in range(n)) + " | range | mean | lithe's mean in SB3's range |")
    print("|---" * (n + 4) + "|")
    for k, s in enumerate(at):
        summary = result["summary"].get(s)
        for name, label in (("sb3", "SB3"), ("lithe", "lithe")):
            runs = [v[k] for v in result["runs"][name].values()]
            runs += [float("nan")] * (n - len(runs))
            if summary:
                lo, hi, m = (summary[f"{name}_{x}"] for x in ("min", "max", "mean"))
                rng, mean = f"{lo:.1f}-{hi:.1f}", f"**{m:.1f}**" if name == "lithe" else f"{m:.1f}"
                verdict = ("yes" if summary["lithe_mean_in_sb3_range"] else "**no**") if name == "lithe" else ""
            else:
                rng, mean, verdict = "", "", ""
            print(f"| {s // 1000}k {label} | " + " | ".join(cell(x) for x in runs) + f" | {rng} | {mean} | {verdict} |")
    print()
    curve = result["curve"]
    print("| steps | SB3 mean (min-max) | lithe mean (min-max) |")
    print("|---|---|---|")
    for sb3, li in zip(curve["sb3"], curve["lithe"]):
        print(f"| {sb3[0] // 1000}k | {cell(sb3[2])} ({cell(sb3[3])}-{cell(sb3[4])}) | "
              f"{cell(li[2])} ({cell(li[3])}-{cell(li[4])}) |")


if __name__ == "__main__":
    main()
