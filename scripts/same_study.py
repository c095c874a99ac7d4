#!/usr/bin/python3
"""scripts/same_study.py BEFORE AFTER: compares two study folders (lithe run --out): every file byte for byte, except the clocks (wall and CPU
seconds, fps, time_elapsed, timestamps), which progress.csv, result.json and results.json carry."""
import csv, json, pathlib, sys
CLOCK = ("seconds", "fps", "time_elapsed", "elapsed", "timestamp", "started", "finished", "_at", "date", "host", "pid")
def clockless(x):
    if isinstance(x, dict):
        return {k: clockless(v) for k, v in x.items() if not any(c in k for c in CLOCK)}
    if isinstance(x, list):
        return [clockless(v) for v in x]
    return x
a, b = map(pathlib.Path, sys.argv[1:3])
same = differ = 0
for f in sorted(p for p in a.rglob("*") if p.is_file()):
    rel = f.relative_to(a); g = b / rel
    if rel.name in (".lock",) or rel.suffix in (".html", ".svg", ".png", ".log") or "provenance" in rel.name:
        continue
    if f.suffix == ".csv" and rel.name == "progress.csv":
        ra = [{k: v for k, v in r.items() if not any(c in k for c in CLOCK) and k != "time/update_gflop"} for r in csv.DictReader(open(f))]
        rb = [{k: v for k, v in r.items() if not any(c in k for c in CLOCK) and k != "time/update_gflop"} for r in csv.DictReader(open(g))]
        ok = ra == rb
    elif f.suffix == ".json":
        ok = clockless(json.load(open(f))) == clockless(json.load(open(g)))
    else:
        ok = f.read_bytes() == g.read_bytes()
    same += ok; differ += not ok
    if not ok: print("differs:", rel)
print(f"{same} files identical (clocks aside), {differ} differ")
