#!/usr/bin/python3
"""Builds the bert encoder's reference fixtures: two small random checkpoints (BERT and
DistilBERT layouts) as Hugging Face writes them, and reference embeddings for every pooling.

The reference is independent of the C++ code: a model assembled from torch.nn modules, its own
safetensors writer, and its own BertTokenizer-style tokenizer (Python's unicodedata gives the
Unicode rules). Needs Debian's python3-torch only, not `transformers`. The outputs are committed,
so tests and CI never run this; run it again only to change the fixtures:

    plugins/encoder/bert/make_fixtures.py plugins/encoder/bert/fixtures

With `--base OUT --layout bert|distilbert` it writes instead a randomly initialised base-size
checkpoint (for `lithe bench encoder`), no references.
"""
import argparse
import json
import math
import os
import struct
import sys
import unicodedata

import torch
from torch import nn

SPECIALS = ["[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]"]
WORDS = ["the", "a", "is", "in", "inside", "on", "top", "of", "cabinet", "bowl", "cup", "sink",
         "window", "open", "not", "robot", "reach", "kitchen", "dish", "cafe", "put", "away",
         "clean", "food", "store", "every", "for", "un", "##s", "##es", "##ing", "##ed", "##able",
         "##a", "##b", "##c", "##d", "##e", "##1", "##2", "_", ".", ",", "!", "?", "(", ")", "'",
         "-", "\u4e2d", "\u6587", "1", "2", "3", "x", "y", "z", "##x", "##y", "##z", "ab", "abc"]
LETTERS = [chr(c) for c in range(ord("a"), ord("z") + 1)]
VOCAB = SPECIALS + WORDS + [l for l in LETTERS if l not in WORDS]

TEXTS = [
    "The cup is inside the cabinet.",
    "bowl_1 is on top of sink_2. window_3 is NOT open!",
    "Caf\u00e9 dishes: un-cleanable (cabinets) \u4e2d\u6587?",
    "robot  in\treach\nof cup_12",
    "a",
    "",
    "for every cabinet the cabinet is open " * 6,
]


# ---- tokenizer (the rules of Hugging Face's BertTokenizer, uncased) -------------------------
def is_control(ch):
    if ch in "\t\n\r":
        return False
    return unicodedata.category(ch).startswith("C")


def is_whitespace(ch):
    return ch in " \t\n\r" or unicodedata.category(ch) == "Zs"


def is_punct(ch):
    cp = ord(ch)
    if 33 <= cp <= 47 or 58 <= cp <= 64 or 91 <= cp <= 96 or 123 <= cp <= 126:
        return True
    return unicodedata.category(ch).startswith("P")


def is_cjk(cp):
    return any(a <= cp <= b for a, b in [(0x4E00, 0x9FFF), (0x3400, 0x4DBF), (0x20000, 0x2A6DF),
                                         (0x2A700, 0x2B73F), (0x2B740, 0x2B81F),
                                         (0x2B820, 0x2CEAF), (0xF900, 0xFAFF),
                                         (0x2F800, 0x2FA1F)])


def basic_tokens(text):
    text = "".join(" " if is_whitespace(c) else c for c in text
                   if ord(c) not in (0, 0xFFFD) and not is_control(c))
    text = "".join(f" {c} " if is_cjk(ord(c)) else c for c in text)
    text = unicodedata.normalize("NFC", text)
    out = []
    for tok in text.split():
        if tok not in SPECIALS:
            tok = "".join(c for c in unicodedata.normalize("NFD", tok.lower())
                          if unicodedata.category(c) != "Mn")
            pieces, cur = [], ""
            for c in tok:
                if is_punct(c):
                    if cur:
                        pieces.append(cur)
                    pieces.append(c)
                    cur = ""
                else:
                    cur += c
            if cur:
                pieces.append(cur)
            out.extend(pieces)
        else:
            out.append(tok)
    return out


def wordpiece(word, vocab):
    if len(word) > 100:
        return ["[UNK]"]
    start, pieces = 0, []
    while start < len(word):
        end = len(word)
        while end > start:
            piece = ("##" if start else "") + word[start:end]
            if piece in vocab:
                break
            end -= 1
        if end == start:
            return ["[UNK]"]
        pieces.append(piece)
        start = end
    return pieces


def token_ids(text, vocab, max_length):
    toks = [p for w in basic_tokens(text) for p in wordpiece(w, vocab)]
    toks = ["[CLS]"] + toks[:max_length - 2] + ["[SEP]"]
    return [vocab[t] for t in toks]


# ---- the model, from torch.nn modules --------------------------------------------------------
class Block(nn.Module):
    def __init__(self, h, heads, inter):
        super().__init__()
        self.heads = heads
        self.q, self.k, self.v, self.o = (nn.Linear(h, h) for _ in range(4))
        self.ln1, self.ln2 = nn.LayerNorm(h, eps=1e-12), nn.LayerNorm(h, eps=1e-12)
        self.up, self.down = nn.Linear(h, inter), nn.Linear(inter, h)

    def forward(self, x, pad=None):  # x: [B, L, H]; pad: [B, L] True at padding, or None
        B, L, H = x.shape
        d = H // self.heads

        def split(t):
            return t.view(B, L, self.heads, d).transpose(1, 2)

        scores = split(self.q(x)) @ split(self.k(x)).transpose(2, 3) / math.sqrt(d)
        if pad is not None:
            scores = scores.masked_fill(pad[:, None, None, :], float("-inf"))
        ctx = (torch.softmax(scores, -1) @ split(self.v(x))).transpose(1, 2).reshape(B, L, H)
        x = self.ln1(self.o(ctx) + x)
        return self.ln2(self.down(nn.functional.gelu(self.up(x))) + x)


class Model(nn.Module):
    def __init__(self, vocab, h, layers, heads, inter, positions, types):
        super().__init__()
        self.word = nn.Embedding(vocab, h)
        self.pos = nn.Embedding(positions, h)
        self.token_type = nn.Embedding(types, h) if types else None
        self.ln = nn.LayerNorm(h, eps=1e-12)
        self.blocks = nn.ModuleList(Block(h, heads, inter) for _ in range(layers))
        self.pooler = nn.Linear(h, h) if types else None
        for p in self.parameters():  # LayerNorm too, so a wrong gamma/beta shows
            nn.init.normal_(p, std=0.5 if p.dim() == 1 else 0.3)

    def hidden(self, ids):
        return self.hidden_batch([ids])[0]

    def hidden_batch(self, batch):  # texts padded to the longest, padding masked
        L = max(len(ids) for ids in batch)
        ids = torch.tensor([ids + [0] * (L - len(ids)) for ids in batch])
        pad = torch.tensor([[i >= len(t) for i in range(L)] for t in batch])
        x = self.word(ids) + self.pos(torch.arange(L))[None]
        if self.token_type is not None:
            x = x + self.token_type(torch.zeros_like(ids))
        x = self.ln(x)
        for b in self.blocks:
            x = b(x, pad if pad.any() else None)
        return x

    def pooled(self, ids, pooling):
        x = self.hidden(ids)
        if pooling == "mean":
            return x.mean(0)
        if pooling == "cls_before_pooler":
            return x[0]
        return torch.tanh(self.pooler(x[0]))

    def state(self, layout, legacy_layernorm, prefix):
        ln_w, ln_b = ("gamma", "beta") if legacy_layernorm else ("weight", "bias")
        t = {}

        def lin(name, m):
            t[name + ".weight"], t[name + ".bias"] = m.weight, m.bias

        def norm(name, m):
            t[f"{name}.{ln_w}"], t[f"{name}.{ln_b}"] = m.weight, m.bias

        t["embeddings.word_embeddings.weight"] = self.word.weight
        t["embeddings.position_embeddings.weight"] = self.pos.weight
        norm("embeddings.LayerNorm", self.ln)
        names = BLOCK_NAMES[layout]
        for i, b in enumerate(self.blocks):
            p = names[0].format(i)
            for name, m in zip(names[1:], [b.q, b.k, b.v, b.o, b.ln1, b.up, b.down, b.ln2]):
                (norm if isinstance(m, nn.LayerNorm) else lin)(p + name, m)
        if layout == "bert":
            t["embeddings.token_type_embeddings.weight"] = self.token_type.weight
            lin("pooler.dense", self.pooler)
        t = {prefix + k: v for k, v in t.items()}
        # A head the encoder must ignore, as the published checkpoints carry one.
        head = "cls.predictions.bias" if layout == "bert" else "vocab_projector.bias"
        t[head] = torch.zeros(self.word.weight.shape[0])
        return t


# A block's tensor names per layout: query, key, value, attention output, its LayerNorm,
# feed-forward in, out, its LayerNorm.
BLOCK_NAMES = {
    "bert": ["encoder.layer.{}.", "attention.self.query", "attention.self.key",
             "attention.self.value", "attention.output.dense", "attention.output.LayerNorm",
             "intermediate.dense", "output.dense", "output.LayerNorm"],
    "distilbert": ["transformer.layer.{}.", "attention.q_lin", "attention.k_lin",
                   "attention.v_lin", "attention.out_lin", "sa_layer_norm", "ffn.lin1",
                   "ffn.lin2", "output_layer_norm"],
}


def write_safetensors(path, tensors):
    header, blobs, offset = {}, [], 0
    for name in sorted(tensors):
        data = tensors[name].detach().contiguous().to(torch.float32).numpy().tobytes()
        header[name] = {"dtype": "F32", "shape": list(tensors[name].shape),
                        "data_offsets": [offset, offset + len(data)]}
        blobs.append(data)
        offset += len(data)
    header["__metadata__"] = {"format": "pt"}
    raw = json.dumps(header, separators=(",", ":")).encode()
    raw += b" " * (-len(raw) % 8)
    with open(path, "wb") as f:
        f.write(struct.pack("<Q", len(raw)))
        f.write(raw)
        for b in blobs:
            f.write(b)


def config(layout, vocab, h, layers, heads, inter, positions):
    if layout == "bert":
        return {"architectures": ["BertModel"], "model_type": "bert", "vocab_size": vocab,
                "hidden_size": h, "num_hidden_layers": layers, "num_attention_heads": heads,
                "intermediate_size": inter, "hidden_act": "gelu",
                "max_position_embeddings": positions, "type_vocab_size": 2,
                "layer_norm_eps": 1e-12, "position_embedding_type": "absolute"}
    return {"architectures": ["DistilBertModel"], "model_type": "distilbert", "vocab_size": vocab,
            "dim": h, "n_layers": layers, "n_heads": heads, "hidden_dim": inter,
            "activation": "gelu", "max_position_embeddings": positions,
            "sinusoidal_pos_embds": False}


def write_checkpoint(folder, layout, model, vocab, cfg, legacy_layernorm, prefix):
    os.makedirs(folder, exist_ok=True)
    write_safetensors(os.path.join(folder, "model.safetensors"),
                      model.state(layout, legacy_layernorm, prefix))
    with open(os.path.join(folder, "config.json"), "w") as f:
        json.dump(cfg, f, indent=2)
    with open(os.path.join(folder, "vocab.txt"), "w", encoding="utf-8") as f:
        f.write("".join(t + "\n" for t in vocab))
    with open(os.path.join(folder, "tokenizer_config.json"), "w") as f:
        json.dump({"do_lower_case": True}, f)


def fixtures(out):
    torch.manual_seed(11)
    vocab = {t: i for i, t in enumerate(VOCAB)}
    max_length = 32
    reference = {"max_length": max_length, "texts": TEXTS, "models": {}}
    # BERT: the "bert." prefix and the older gamma/beta LayerNorm names; DistilBERT: no prefix.
    for layout, legacy, prefix in [("bert", True, "bert."), ("distilbert", False, "")]:
        h, layers, heads, inter, positions = 16, 2, 2, 32, 40
        types = 2 if layout == "bert" else 0
        model = Model(len(VOCAB), h, layers, heads, inter, positions, types).eval()
        cfg = config(layout, len(VOCAB), h, layers, heads, inter, positions)
        folder = os.path.join(out, f"tiny_{layout}")
        write_checkpoint(folder, layout, model, VOCAB, cfg, legacy, prefix)
        poolings = ["cls", "cls_before_pooler", "mean"] if layout == "bert" else \
            ["cls_before_pooler", "mean"]
        entry = {"ids": [], "embeddings": {p: [] for p in poolings}}
        with torch.no_grad():
            for text in TEXTS:
                ids = token_ids(text, vocab, max_length)
                entry["ids"].append(ids)
                for p in poolings:
                    entry["embeddings"][p].append([round(float(x), 7)
                                                   for x in model.pooled(ids, p)])
        reference["models"][f"tiny_{layout}"] = entry
    with open(os.path.join(out, "reference.json"), "w") as f:
        json.dump(reference, f, indent=1)


def base(out, layout):
    torch.manual_seed(0)
    layers = 12 if layout == "bert" else 6
    model = Model(30522, 768, layers, 12, 3072, 512, 2 if layout == "bert" else 0)
    with torch.no_grad():
        for p in model.parameters():  # BERT's initialiser: N(0, 0.02), LayerNorm 1 and 0
            p.normal_(std=0.02)
        for m in model.modules():
            if isinstance(m, nn.LayerNorm):
                m.weight.fill_(1.0)
                m.bias.zero_()
    vocab = SPECIALS + [f"w{i}" for i in range(30522 - len(SPECIALS))]
    vocab[5:5 + len(VOCAB) - 5] = VOCAB[5:]
    write_checkpoint(out, layout, model, vocab, config(layout, 30522, 768, layers, 12, 3072, 512),
                     False, "bert." if layout == "bert" else "distilbert.")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("--base", action="store_true", help="a base-size random checkpoint")
    ap.add_argument("--layout", choices=["bert", "distilbert"], default="bert")
    a = ap.parse_args()
    if a.base:
        base(a.out, a.layout)
    else:
        fixtures(a.out)
    sys.exit(0)
