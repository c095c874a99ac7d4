"""scripts/learning_gap.py on a real trace: `lithe run --trace` of the random learner on
cleaning_microwave_oven, then the --try and --holding figures against a count made here from
the same steps.csv.

    test_learning_gap.py LITHE_BIN
"""

import csv
import os
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "learning_gap.py")
LITHE = sys.argv.pop(1) if len(sys.argv) > 1 else "lithe"
EPISODES = 64


def count(steps_csv):
    """Executable TOGGLE_ON/OFF of sink_1, and those made with rag_1 in hand, in env 0."""
    executable = held_ok = 0
    held = {}
    with open(steps_csv, newline="") as f:
        for r in csv.DictReader(f):
            e, changes = r["episode"], r["changes"].split(";")
            if r["env"] == "0" and r["object"] == "sink_1" and r["primitive"].startswith("TOGGLE_") \
                    and r["executable"] == "1":
                executable += 1
                held_ok += held.get(e, False)
            if "+in_hand_of_robot(rag_1)" in changes:
                held[e] = True
            if "-in_hand_of_robot(rag_1)" in changes:
                held[e] = False
    return executable, held_ok


class LearningGapTest(unittest.TestCase):
    def test_holding_share_matches_the_trace(self):
        with tempfile.TemporaryDirectory() as tmp:
            spec = os.path.join(tmp, "spec.yaml")
            with open(spec, "w") as f:
                f.write("lithe: 1\nname: gap\nseed: 0\nstudy: scratch\n"
                        "activities: [cleaning_microwave_oven]\nsimulator: {name: symbolic}\n"
                        "encoder: {name: hashing}\n"
                        f"learner: {{name: random}}\ntrain: {{episodes: {EPISODES}, runs: 1}}\n")
            out = os.path.join(tmp, "out")
            subprocess.run([LITHE, "-q", "run", spec, "--out", out, "--trace"], check=True,
                           stdout=subprocess.DEVNULL)
            text = subprocess.run(
                [sys.executable, SCRIPT, out, "--block", str(EPISODES), "--try=TOGGLE_* sink_1",
                 "--holding", "rag_1"], check=True, capture_output=True, text=True).stdout
            self.assertIn("per ep. (executable; held)", text)
            cell = re.search(r"\| ([0-9.]+) \(([0-9]+)%; held ([0-9]+)%\) \|", text)
            self.assertIsNotNone(cell, text)
            executable, held_ok = count(os.path.join(
                out, "runs", "cleaning_microwave_oven", "run_0", "steps.csv"))
            self.assertGreater(executable, 0)
            self.assertGreater(held_ok, 0)  # the random policy toggles with the rag sometimes
            self.assertEqual(int(cell.group(3)), round(100 * held_ok / executable))
            without = subprocess.run([sys.executable, SCRIPT, out, "--block", str(EPISODES),
                                      "--try=TOGGLE_* sink_1"], check=True, capture_output=True,
                                     text=True).stdout
            self.assertNotIn("held", without)


if __name__ == "__main__":
    unittest.main()
