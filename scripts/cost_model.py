#!/usr/bin/env python3
"""The wall time of a study's runs on P workers, from measured per-step costs (docs/cluster.md,
"A cost model").

    scripts/cost_model.py --bench BENCH.jsonl --simulator symbolic --spec configs/behavior100.yaml \
        --workers 1 2 16 64 256 [--targets-kept 1.0] [--serial 30]

BENCH.jsonl: one `lithe bench learner --workload activity ...` JSON object a line (several
activities of different sizes, the study's simulator among them). The cost of one environment
step (simulator + learner, CPU seconds) is fitted per simulator as a power of the activity's
object count; a run costs episodes x max_steps steps (an upper bound: a solved episode ends
early). The study's activities and counts come from `lithe validate SPEC` and the object counts
from `lithe activities`. The wall time on P workers (ranks x threads, dynamic assignment) is, per
phase (scratch, then transfer: a transfer run needs its source's policy), the work divided by P
plus the tail (Graham's bound for greedy list scheduling: (1 - 1/P) x the longest run), plus the
serial part (start, screening, analysis: --serial seconds).
"""
import argparse
import json
import math
import re
import subprocess


def fit(points):
    """Least-squares line of log(cost per step) on log(objects): cost(n) = a * n^b."""
    xs = [math.log(n) for n, _ in points]
    ys = [math.log(c) for _, c in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    var = sum((x - mx) ** 2 for x in xs)
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / var if var else 0.0
    a = math.exp(my - b * mx)
    return lambda n: a * n**b, a, b


def study_of(lithe, spec, sets):
    """(activities, scratch runs, scratch episodes, transfer seeds, transfer episodes)."""
    cmd = [lithe, "validate", spec] + [x for s in sets for x in ("--set", s)]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    acts = re.search(r"^  activities: (.*)$", out, re.M).group(1).split()
    scratch = re.search(r"scratch: \d+ activit\w+ x (\d+) runs?, (\d+) episodes", out)
    transfer = re.search(r"variants? x (\d+) seeds .*?, (\d+) episodes each", out)
    return acts, int(scratch[1]), int(scratch[2]), int(transfer[1]), int(transfer[2])


def objects(lithe):
    out = subprocess.run([lithe, "activities"], check=True, capture_output=True, text=True).stdout
    sizes = {}
    for line in out.splitlines()[1:]:
        f = line.split()
        if len(f) >= 6 and f[1].isdigit():
            sizes[f[0]] = int(f[1])
    return sizes


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--lithe", default="build/release/bin/lithe")
    p.add_argument("--spec", required=True)
    p.add_argument("--set", action="append", default=[], help="passed to lithe validate")
    p.add_argument("--bench", required=True, help="lithe bench learner JSON lines")
    p.add_argument("--simulator", required=True)
    p.add_argument("--workers", type=int, nargs="+", default=[1, 2, 16, 64, 256])
    p.add_argument("--targets-kept", type=float, default=1.0,
                   help="fraction of the targets learned_below keeps (1: all)")
    p.add_argument("--max-steps", type=int, default=64)
    p.add_argument("--serial", type=float, default=0.0, help="serial seconds (start, analysis)")
    a = p.parse_args()

    points = []
    for line in open(a.bench):
        if "{" not in line:
            continue
        j = json.loads(line[line.index("{"):])
        if j.get("simulator") == a.simulator:
            points.append((j["activity"], j["cpu_seconds"] / j["steps"]))
    size = objects(a.lithe)
    cost, ca, cb = fit([(size[act], c) for act, c in points])
    acts, runs, episodes, seeds, t_episodes = study_of(a.lithe, a.spec, a.set)
    n = len(acts)
    run_s = {x: episodes * a.max_steps * cost(size[x]) for x in acts}
    run_t = {x: t_episodes * a.max_steps * cost(size[x]) for x in acts}
    work_s = runs * sum(run_s.values())
    # Each target: a baseline per seed and a transfer from every other activity per seed.
    work_t = a.targets_kept * seeds * n * sum(run_t.values())
    print(f"{a.simulator}: cost per step {ca * 1e6:.2f} us x objects^{cb:.2f} "
          f"(fit of {len(points)} bench runs); {n} activities, {runs * n} scratch runs of "
          f"{episodes} episodes, {round(a.targets_kept * seeds * n * n)} baseline + transfer runs "
          f"of {t_episodes}")
    print(f"work: scratch {work_s / 3600:.2f} CPU h, transfer {work_t / 3600:.2f} CPU h; "
          f"longest run {max(run_s.values()):.1f} s (scratch), {max(run_t.values()):.1f} s")
    print("workers  wall")
    for w in a.workers:
        tail = (1 - 1 / w) * (max(run_s.values()) + max(run_t.values()))
        wall = a.serial + (work_s + work_t) / w + tail
        print(f"{w:7d}  {wall / 3600:.2f} h ({wall / 60:.1f} min)")


if __name__ == "__main__":
    main()
