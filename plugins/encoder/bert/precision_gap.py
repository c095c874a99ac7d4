#!/usr/bin/python3
"""How far bert's `precision: int8` vectors are from fp32's: `lithe encode` runs the texts of a
file through both precisions of one checkpoint and this prints, per pooling, the largest
difference of an element, the smallest and the mean cosine between a text's two vectors.

  precision_gap.py LITHE CHECKPOINT TEXTS_FILE [POOLING...]   (default: cls_before_pooler mean)
"""
import json
import math
import subprocess
import sys


def vectors(lithe, checkpoint, texts, pooling, precision):
    out = subprocess.run([lithe, "encode", "--encoder", "bert", "--file", texts, "--param",
                          f"checkpoint={checkpoint}", "--param", f"pooling={pooling}",
                          "--param", f"precision={precision}", "--param", "cache_size=0"],
                         check=True, capture_output=True, text=True).stdout
    return [json.loads(line)["vector"] for line in out.splitlines() if line.strip()]


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    lithe, checkpoint, texts = sys.argv[1:4]
    for pooling in sys.argv[4:] or ["cls_before_pooler", "mean"]:
        a = vectors(lithe, checkpoint, texts, pooling, "fp32")
        b = vectors(lithe, checkpoint, texts, pooling, "int8")
        worst, cosines = 0.0, []
        for u, v in zip(a, b):
            worst = max(worst, max(abs(x - y) for x, y in zip(u, v)))
            dot = sum(x * y for x, y in zip(u, v))
            cosines.append(dot / math.sqrt(sum(x * x for x in u) * sum(y * y for y in v)))
        scale = max(abs(x) for u in a for x in u)
        print(f"{pooling}: {len(a)} texts, max abs diff {worst:.4g} (largest |fp32 element| "
              f"{scale:.4g}), cosine min {min(cosines):.6f} mean {sum(cosines) / len(cosines):.6f}")


if __name__ == "__main__":
    main()
