#!/usr/bin/python3
"""The ONNX Runtime side of `lithe bench encoder --encoder bert --ort`: the same checkpoint and
texts as lithe, exported to ONNX with Debian's torch (make_fixtures' torch.nn model loaded by
bench_torch.py, so both layouts), then timed by bench_ort.js in ONNX Runtime (npm
onnxruntime-node) on one intra-op thread with every graph optimisation. Batches are sorted by
length, padded to their longest text and masked (ONNX Runtime's best case; lithe needs no
padding). Prints one JSON object: tokens per text, FLOPs of the products, wall and CPU seconds
per batch size.

    bench_ort.py CHECKPOINT TEXTS_FILE ORT_NODE_MODULES --batch 1 --batch 32 [--max-length N]
"""
import argparse
import json
import os
import subprocess
import sys

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_torch as bt  # noqa: E402
import make_fixtures as mf  # noqa: E402


class LastLayer(torch.nn.Module):
    """ids [B, L] int64 and pad [B, L] bool (True at padding) -> the last layer, [B, L, H]."""

    def __init__(self, model):
        super().__init__()
        self.m = model

    def forward(self, ids, pad):
        x = self.m.word(ids) + self.m.pos.weight[: ids.shape[1]][None]
        if self.m.token_type is not None:
            x = x + self.m.token_type.weight[0]
        x = self.m.ln(x)
        for b in self.m.blocks:
            x = b(x, pad)
        return x[:, 0]


def export(model, path):
    ids, pad = torch.ones(2, 7, dtype=torch.long), torch.zeros(2, 7, dtype=torch.bool)
    torch.onnx.export(LastLayer(model).eval(), (ids, pad), path, input_names=["ids", "pad"],
                      output_names=["cls"], opset_version=14,
                      dynamic_axes={"ids": {0: "b", 1: "n"}, "pad": {0: "b", 1: "n"},
                                    "cls": {0: "b"}})


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("checkpoint")
    ap.add_argument("texts")
    ap.add_argument("node_modules")
    ap.add_argument("--batch", type=int, action="append", default=[])
    ap.add_argument("--max-length", type=int, default=0)
    a = ap.parse_args()
    model, vocab, (h, layers, inter), positions = bt.load(a.checkpoint)
    texts = open(a.texts, encoding="utf-8").read().split("\n")[:-1]
    ids = [mf.token_ids(t, vocab, a.max_length or positions) for t in texts]
    onnx = os.path.join(a.checkpoint, "model.onnx")
    stamp = os.path.getmtime(os.path.join(a.checkpoint, "model.safetensors"))
    if not os.path.exists(onnx) or os.path.getmtime(onnx) < stamp:
        with torch.no_grad():
            export(model, onnx + ".tmp")
        os.replace(onnx + ".tmp", onnx)
    ids_file = os.path.join(os.path.dirname(os.path.abspath(a.texts)), "ort_ids.json")
    with open(ids_file, "w") as f:
        json.dump(ids, f)
    js = os.path.join(os.path.dirname(os.path.abspath(__file__)), "bench_ort.js")
    env = dict(os.environ, NODE_PATH=a.node_modules)
    run = subprocess.run(["node", js, onnx, ids_file] + [str(b) for b in a.batch], env=env,
                         capture_output=True, text=True)
    sys.stderr.write(run.stderr)
    if run.returncode != 0:
        sys.exit(run.returncode)
    ort = json.loads(run.stdout)
    lengths = [len(i) for i in ids]
    print(json.dumps({"tokens": lengths, "flops": bt.flops(lengths, h, layers, inter),
                      "onnxruntime_version": ort["version"], "seconds": ort["seconds"],
                      "cpu_seconds": ort["cpu_seconds"]}))


if __name__ == "__main__":
    main()
