"""lithe.run and lithe.load_results: a study driven and read from Python, as `lithe run` runs it."""

import os
import tempfile
import unittest

import numpy as np

import support

support.use_reference()
import lithe  # noqa: E402

SPEC = {"lithe": 1, "name": "from_python", "seed": 0, "study": "scratch",
        "activities": ["locking_every_window", "cleaning_microwave_oven"],
        "simulator": {"name": "symbolic"}, "encoder": {"name": "hashing"},
        "learner": {"name": "random"}, "train": {"episodes": 4, "runs": 1}}


class StudyTest(unittest.TestCase):
    def test_run_and_load_results(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out")
            summary = lithe.run(SPEC, out, train__runs=2, set={"train.episodes": 5})
            self.assertEqual(summary["runs_total"], 4)
            self.assertEqual(summary["runs_done"], 4)
            # The references beside Table 1, per activity: counted apart from the runs.
            self.assertEqual(summary["references_total"], 2)
            self.assertEqual(summary["references_done"], 2)
            self.assertEqual([s["activity"] for s in summary["summary"]], SPEC["activities"])
            again = lithe.run(SPEC, out, train__runs=2, set={"train.episodes": 5})
            self.assertEqual(again["runs_resumed"], 4)  # resumed, nothing redone
            self.assertEqual(again["references_resumed"], 2)
            results = lithe.load_results(out, dataframe=False)
            self.assertIn("scratch", results)
            self.assertEqual(sorted(results["episodes"]),
                             [f"reference/{a}" for a in sorted(SPEC["activities"])] +
                             [f"runs/{a}/run_{k}" for a in sorted(SPEC["activities"])
                              for k in (0, 1)])
            self.assertEqual(len(results["episodes"]["reference/locking_every_window"]["reward"]),
                             5)  # the random policy over the scratch budget
            ep = results["episodes"]["runs/locking_every_window/run_0"]
            self.assertEqual(len(ep["reward"]), 5)
            self.assertIsInstance(ep["reward"], np.ndarray)
            try:
                import pandas  # noqa: F401
            except ImportError:
                return
            frame = lithe.load_results(out)["episodes"]["runs/locking_every_window/run_0"]
            self.assertTrue(np.array_equal(frame["reward"].to_numpy(), ep["reward"]))

    def test_spec_errors(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "bad.yaml")
            with open(path, "w") as f:
                f.write("lithe: 1\nname: bad\nstudy: scratch\nactivities: [storing_food]\n"
                        "simulator: {name: symbolic}\n"
                        "encoder: {name: hashing}\nlearner: {name: rando}\n"
                        "train: {episodes: 2}\n")
            with self.assertRaisesRegex(lithe.Error, r"bad.yaml:7.*random"):
                lithe.run(path, os.path.join(tmp, "out"))
            with self.assertRaisesRegex(lithe.SpecError, "train.episodez"):
                lithe.run(SPEC, os.path.join(tmp, "out"), set={"train.episodez": 3})


if __name__ == "__main__":
    support.main()
