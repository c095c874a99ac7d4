#!/usr/bin/python3
"""Summarises the traced runs of a study: what a learner did, block by block of episodes.

    scripts/learning_gap.py RESULTS_DIR [--activity NAME] [--block 64]
        [--watch '+soaked(rag_1)' ...] [--watch='-dusty(microwave_1)' ...]
        [--try 'TOGGLE_ON sink_1' ...] [--holding rag_1]

(a pattern that starts with '-' is given with '=', or it reads as an option)

RESULTS_DIR is a folder `lithe run SPEC --trace` wrote (docs/specs.md, "Traces"); every run of
it with a steps.csv is read: the scratch runs (runs/<activity>/run_<k>), the baselines and the
transfer runs. Per activity and block of episodes, over its runs together, it prints:

- subgoals: how many episodes ended with 0, 1, 2, ... subgoals satisfied (episodes.csv);
- invalid: mean non-executable actions per episode; success: the fraction of episodes solved;
- each --watch fact change (fnmatch pattern over steps.csv's `changes`, e.g. '+soaked(*)'):
  the fraction of episodes in which it happened at least once;
- each --try action ('PRIMITIVE object', fnmatch patterns): mean times it was chosen per
  episode, and the fraction of those choices that were executable; with --holding OBJECT, also
  the fraction of the executable ones made with OBJECT in the robot's hand (from the
  in_hand_of_robot changes; the hand is taken to be empty when an episode starts);

then, per run, the policy's entropy over its updates (progress.csv: -train/entropy_loss) with
rollout/ep_rew_mean. Standard library only; prints Markdown tables.
"""
import argparse
import csv
import fnmatch
import pathlib
import sys
from collections import defaultdict


def traced_runs(root, activity):
    """(activity, run folder) of every run under root with a steps.csv, sorted."""
    found = []
    for steps in sorted(root.rglob("steps.csv")):
        run = steps.parent
        name = run.parent.name if run.parts[-3] in ("runs", "baseline") else run.parts[-2]
        if activity is None or name == activity:
            found.append((name, run))
    return found


def episodes_of(run):
    """Per finished episode: subgoals at its end, invalid actions, success (episodes.csv)."""
    with open(run / "episodes.csv", newline="") as f:
        return [(int(r["subgoals_satisfied"]), int(r["invalid_actions"]), r["success"] == "1",
                 int(r["subgoals_total"])) for r in csv.DictReader(f)]


def steps_of(run, finished, holding=None):
    """Per episode of env 0 (the first `finished`): its steps as (action, executable, changes,
    whether `holding` was in hand before the action)."""
    per = defaultdict(list)
    gain, loss = f"+in_hand_of_robot({holding})", f"-in_hand_of_robot({holding})"
    held = {}
    with open(run / "steps.csv", newline="") as f:
        for r in csv.DictReader(f):
            e = int(r["episode"])
            if r["env"] == "0" and e < finished:
                changes = r["changes"].split(";") if r["changes"] else []
                per[e].append((r["primitive"] + " " + r["object"], r["executable"] == "1",
                               changes, held.get(e, False)))
                if gain in changes or loss in changes:
                    held[e] = gain in changes
    return [per[e] for e in range(finished)]


def block_rows(per_run, block, watch, tries, holding=None):
    """One row per block of episodes, pooling that block of every run."""
    rows = []
    width = min(len(eps) for eps, _ in per_run)
    for start in range(0, width, block):
        end = min(start + block, width)
        eps = [e for run_eps, _ in per_run for e in run_eps[start:end]]
        sts = [s for _, run_steps in per_run for s in run_steps[start:end]]
        n = len(eps)
        counts = [sum(1 for e in eps if e[0] == k) for k in range(eps[0][3] + 1)]
        row = [f"{start}-{end - 1}", " / ".join(map(str, counts)),
               f"{sum(e[1] for e in eps) / n:.1f}", f"{sum(e[2] for e in eps) / n:.2f}"]
        for w in watch:
            hit = sum(1 for s in sts if any(fnmatch.fnmatchcase(c, w) for _, _, cs, _ in s
                                            for c in cs))
            row.append(f"{hit / n:.2f}")
        for t in tries:
            chosen = [x for s in sts for x in s if fnmatch.fnmatchcase(x[0], t)]
            ok = sum(1 for x in chosen if x[1])
            cell = f"{len(chosen) / n:.2f} ({ok / len(chosen):.0%}" if chosen else "0"
            if chosen and holding:
                cell += f"; held {sum(1 for x in chosen if x[1] and x[3]) / max(ok, 1):.0%}"
            row.append(cell + ")" if chosen else cell)
        rows.append(row)
    return rows


def table(header, rows):
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join("---" for _ in header) + "|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    print()


def entropy_rows(run, every):
    with open(run / "progress.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    out = []
    for i, r in enumerate(rows):
        if i % every == 0 or i == len(rows) - 1:
            out.append([str(i + 1), r.get("time/total_timesteps", ""),
                        f"{-float(r['train/entropy_loss']):.3f}",
                        f"{float(r['rollout/ep_rew_mean']):.1f}"])
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results", type=pathlib.Path)
    ap.add_argument("--activity")
    ap.add_argument("--block", type=int, default=64)
    ap.add_argument("--watch", action="append", default=[])
    ap.add_argument("--try", dest="tries", action="append", default=[])
    ap.add_argument("--holding", help="--try: the share of executable choices made holding this")
    ap.add_argument("--every", type=int, default=1, help="entropy: every k-th update")
    a = ap.parse_args()
    runs = traced_runs(a.results, a.activity)
    if not runs:
        sys.exit(f"error: no run with a steps.csv under {a.results} (run `lithe run SPEC --trace`)")
    by_activity = defaultdict(list)
    for name, run in runs:
        by_activity[name].append(run)
    for name, folders in by_activity.items():
        groups = defaultdict(list)  # the kind of run: runs, baseline, transfer/<variant>/<source>
        for run in folders:
            groups[str(run.parent.relative_to(a.results))].append(run)
        for group, group_runs in groups.items():
            per_run = []
            for run in group_runs:
                eps = episodes_of(run)
                per_run.append((eps, steps_of(run, len(eps), a.holding)))
            print(f"## {group} ({len(group_runs)} runs)\n")
            header = ["episodes", "subgoals 0 / 1 / ...", "invalid", "success"] + \
                [f"`{w}`" for w in a.watch] + [f"`{t}` per ep. (executable{'; held' if a.holding else ''})"
                                                for t in a.tries]
            table(header, block_rows(per_run, a.block, a.watch, a.tries, a.holding))
            for run in group_runs:
                if (run / "progress.csv").exists():
                    print(f"{run.relative_to(a.results)}: entropy over updates\n")
                    table(["update", "steps", "entropy", "ep_rew_mean"], entropy_rows(run, a.every))


if __name__ == "__main__":
    main()
