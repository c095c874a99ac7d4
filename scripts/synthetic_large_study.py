#!/usr/bin/python3
"""Writes a synthetic all-pairs study folder (curves.csv, similarity.csv) that `lithe report DIR`
redraws: a test bed for the report at BEHAVIOR-100's size (issue 26) without running 25,000
policies. Activities are the first N names of data/behavior100/activity_manifest.txt; their
similarity has a group structure (same first word: more similar) so clustering has something to
find, and a transfer run's early advantage grows with the pair's similarity.

    scripts/synthetic_large_study.py /tmp/big --activities 91 --seeds 3
    time build/release/bin/lithe report /tmp/big --windows 80 160

Deterministic: the same arguments write the same files.
"""
import argparse
import math
import os
import random

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("out")
    p.add_argument("--activities", type=int, default=91)
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--episodes", type=int, default=160, help="transfer and baseline episodes")
    p.add_argument("--scratch-episodes", type=int, default=512)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    rng = random.Random(a.seed)
    with open(os.path.join(ROOT, "data", "behavior100", "activity_manifest.txt")) as f:
        names = [line.strip() for line in f if line.strip()][: a.activities]
    group = {n: n.split("_")[0] for n in names}
    sim = {}
    for i, s in enumerate(names):
        for t in names[i:]:
            v = 1.0 if s == t else 0.45 + (0.3 if group[s] == group[t] else 0) + rng.uniform(-0.1, 0.1)
            sim[s, t] = sim[t, s] = v
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "similarity.csv"), "w") as f:
        f.write("encoder,source,target,similarity\n")
        for s in names:
            for t in names:
                f.write("hashing,%s,%s,%r\n" % (s, t, sim[s, t]))
    level = {n: rng.uniform(-40, 20) for n in names}  # how far scratch gets

    def curve(out, study, source, target, variant, run, episodes, boost):
        steps = 0
        for e in range(episodes):
            r = level[target] * (1 - math.exp(-e / 60)) - 30 * math.exp(-e / 60)
            r += boost * math.exp(-0.02 * e) + rng.uniform(-8, 8)
            steps += 20 + rng.randrange(20)
            out.write("%s,%s,%s,%s,%d,%d,%.3f,%d\n" % (study, source, target, variant, run, e + 1, r, steps))

    with open(os.path.join(a.out, "curves.csv"), "w") as f:
        f.write("study,source,target,variant,run,episode,reward,steps\n")
        for n in names:
            for k in range(a.seeds):
                curve(f, "scratch", "", n, "scratch", k, a.scratch_episodes, 0)
        for t in names:
            for k in range(a.seeds):
                curve(f, "transfer", "", t, "scratch", k, a.episodes, 0)
                for s in names:
                    if s != t:
                        curve(f, "transfer", s, t, "default", k, a.episodes, 40 * (sim[s, t] - 0.55))


if __name__ == "__main__":
    main()
