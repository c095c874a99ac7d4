"""What the Python tests share: the reference sources (Gymnasium 0.29.1, Stable-Baselines3 2.4.1)
on sys.path, the lithe binary, and a skip (exit code 77, CTest's SKIP_RETURN_CODE) with a message
naming the folder when the sources are absent."""

import os
import subprocess
import sys
import unittest

PAPER_ACTIVITIES = ("storing_food", "cleaning_kitchen_cupboard",
                    "putting_away_Halloween_decorations", "collect_misplaced_items",
                    "putting_dishes_away_after_cleaning", "locking_every_window",
                    "cleaning_microwave_oven")
SIMULATORS = ("symbolic", "simbody")
# Configured (-DLITHE_PYTHON_REFERENCE=DIR) or from the environment ctest runs in.
REFERENCE = os.environ.get("LITHE_REFERENCE_SRC") or os.environ.get("LITHE_PYTHON_REFERENCE", "")
LITHE_BIN = os.environ.get("LITHE_BIN", "lithe")


def use_reference():
    """Puts the reference sources first on sys.path; False when the folder is absent."""
    if not os.path.isdir(os.path.join(REFERENCE, "gymnasium")):
        return False
    if REFERENCE not in sys.path:
        sys.path.insert(0, REFERENCE)
    return True


def main(needs_reference=False):
    """unittest.main, or exit 77 (skipped) when the test needs the reference sources and they
    are absent."""
    if needs_reference and not use_reference():
        print(f"skipped: the Gymnasium 0.29.1 and Stable-Baselines3 2.4.1 sources are not in "
              f"'{REFERENCE}': name a folder holding gymnasium/ and stable_baselines3/ in "
              f"LITHE_PYTHON_REFERENCE (environment, or configure with "
              f"-DLITHE_PYTHON_REFERENCE=DIR)")
        sys.exit(77)
    unittest.main(verbosity=2)


def lithe_cli(*args, cwd=None):
    """Runs the lithe binary of this build; returns its stdout."""
    return subprocess.run([LITHE_BIN, *args], check=True, capture_output=True, text=True,
                          cwd=cwd).stdout
