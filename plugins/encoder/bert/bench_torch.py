#!/usr/bin/python3
"""The PyTorch side of `lithe bench encoder --encoder bert`: the same checkpoint and texts, one
thread, batches padded to their longest text with the padding masked (as Hugging Face runs
BERT). Prints one JSON object: tokens per text, FLOPs of the forward pass, the single-core
GEMM peak torch reaches on this machine, and wall and CPU seconds per batch size.

    bench_torch.py CHECKPOINT TEXTS_FILE --batch 1 --batch 32
"""
import argparse
import json
import os
import struct
import sys
import time

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import make_fixtures as mf  # noqa: E402


def load(folder):
    cfg = json.load(open(os.path.join(folder, "config.json")))
    bert = cfg["model_type"] == "bert"
    get = (lambda a, b: cfg[a if bert else b])
    h, layers, heads, inter = (get("hidden_size", "dim"), get("num_hidden_layers", "n_layers"),
                               get("num_attention_heads", "n_heads"),
                               get("intermediate_size", "hidden_dim"))
    model = mf.Model(cfg["vocab_size"], h, layers, heads, inter, cfg["max_position_embeddings"],
                     cfg.get("type_vocab_size", 2) if bert else 0).eval()
    raw = open(os.path.join(folder, "model.safetensors"), "rb").read()
    (n,) = struct.unpack("<Q", raw[:8])
    header = json.loads(raw[8:8 + n])
    names = [k for k in header if k != "__metadata__"]
    prefix = next((p for p in ["bert.", "distilbert."]
                   if p + "embeddings.word_embeddings.weight" in header), "")
    legacy = any(k.endswith(".gamma") for k in names)
    wanted = model.state("bert" if bert else "distilbert", legacy, prefix)
    with torch.no_grad():
        for name, param in wanted.items():
            if name in header and param.requires_grad:
                e = header[name]
                a, b = e["data_offsets"]
                data = torch.frombuffer(bytearray(raw[8 + n + a:8 + n + b]), dtype=torch.float32)
                param.copy_(data.view(e["shape"]))
    vocab = {}
    for i, t in enumerate(open(os.path.join(folder, "vocab.txt"), encoding="utf-8")):
        vocab[t.rstrip("\n")] = i
    return model, vocab, (h, layers, inter), cfg["max_position_embeddings"]


def flops(lengths, h, layers, inter):
    # Multiply-adds of the products: QKV, attention output, feed-forward, scores and context.
    return sum(layers * (2 * L * h * (4 * h + 2 * inter) + 4 * L * L * h) for L in lengths)


def gemm_peak():
    a, b = torch.randn(256, 768), torch.randn(768, 3072)
    best = 0.0
    for _ in range(5):
        t = time.perf_counter()
        for _ in range(10):
            a @ b
        best = max(best, 10 * 2 * 256 * 768 * 3072 / (time.perf_counter() - t))
    return best / 1e9


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("checkpoint")
    ap.add_argument("texts")
    ap.add_argument("--batch", type=int, action="append", default=[])
    ap.add_argument("--max-length", type=int, default=0)
    a = ap.parse_args()
    torch.set_num_threads(1)
    model, vocab, (h, layers, inter), positions = load(a.checkpoint)
    texts = open(a.texts, encoding="utf-8").read().split("\n")[:-1]
    max_length = a.max_length or positions
    ids = [mf.token_ids(t, vocab, max_length) for t in texts]
    out = {"tokens": [len(i) for i in ids], "flops": flops([len(i) for i in ids], h, layers, inter),
           "gemm_peak_gflops": gemm_peak(), "torch_version": torch.__version__,
           "blas": os.environ.get("LD_LIBRARY_PATH", "").split(":")[0],
           "seconds": {}, "cpu_seconds": {}}
    with torch.no_grad():
        for batch in a.batch:
            t, cpu = time.perf_counter(), time.process_time()
            for first in range(0, len(ids), batch):
                model.hidden_batch(ids[first:first + batch])
            out["seconds"][str(batch)] = time.perf_counter() - t
            out["cpu_seconds"][str(batch)] = time.process_time() - cpu
    print(json.dumps(out))


if __name__ == "__main__":
    main()
