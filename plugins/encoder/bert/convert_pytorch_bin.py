#!/usr/bin/python3
"""Converts a Hugging Face checkpoint folder that has only pytorch_model.bin (torch's pickle
format, which the bert encoder does not read: loading a pickle runs code) into
model.safetensors beside it, with Debian's python3-torch and without `transformers`:

    convert_pytorch_bin.py CHECKPOINT_DIR

Floating-point tensors are written as float32 (the bert encoder reads F32, F16 and BF16; float32
keeps it simple), each its own copy, so tensors tied in the pickle (the decoder sharing the word
embeddings) become separate ranges as the safetensors format requires; integer buffers such as
`position_ids` are left out (the encoder derives them). The pickle is loaded with
weights_only=True: tensors and plain containers only, no code.
"""
import os
import sys

try:
    import torch
except ImportError:
    sys.exit("convert_pytorch_bin.py: needs Debian's python3-torch "
             "(apt-get install --no-install-recommends python3-torch)")

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
from make_fixtures import write_safetensors  # noqa: E402


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    folder = sys.argv[1]
    source = os.path.join(folder, "pytorch_model.bin")
    target = os.path.join(folder, "model.safetensors")
    if not os.path.isfile(source):
        sys.exit(f"convert_pytorch_bin.py: {source} does not exist")
    if os.path.exists(target):
        sys.exit(f"convert_pytorch_bin.py: {target} exists already; remove it to convert again")
    state = torch.load(source, map_location="cpu", weights_only=True)
    if isinstance(state, dict) and "state_dict" in state:
        state = state["state_dict"]
    tensors = {k: v.clone() for k, v in state.items()
               if isinstance(v, torch.Tensor) and v.is_floating_point()}
    skipped = sorted(k for k in state if k not in tensors)
    temporary = target + ".tmp"
    write_safetensors(temporary, tensors)
    os.replace(temporary, target)
    print(f"wrote {target}: {len(tensors)} tensors"
          + (f", left out {len(skipped)} non-float: {', '.join(skipped)}" if skipped else ""))


if __name__ == "__main__":
    main()
