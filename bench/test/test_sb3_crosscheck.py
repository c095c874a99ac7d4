"""bench/sb3_crosscheck.py's bookkeeping, without SB3 or lithe: the order of SB3's runs, the
job runner's width and failure, and the report (finals, solved fractions, figures) read from
episode files written here."""

import csv
import os
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
import sb3_crosscheck as xc  # noqa: E402


def write(path, rows, header):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


class OrderTest(unittest.TestCase):
    def test_first_activities_complete_then_seed_by_seed(self):
        order = xc.sb3_order(["a", "b", "c", "d"], 2, ["b"])
        self.assertEqual(order, [("b", 0), ("b", 1), ("a", 0), ("c", 0), ("d", 0), ("a", 1),
                                 ("c", 1), ("d", 1)])


class JobsTest(unittest.TestCase):
    def test_width_bounds_the_processes_running_at_once(self):
        with tempfile.TemporaryDirectory() as tmp:
            # each job records its start and end; with width 2, no three overlap
            jobs = [(f"j{i}", [sys.executable, "-c", "import sys, time; "
                               "open(sys.argv[1], 'w').write(f'{time.time()}\\n'); "
                               "time.sleep(0.3); open(sys.argv[1], 'a').write(f'{time.time()}')",
                               os.path.join(tmp, f"j{i}")]) for i in range(4)]
            start = time.time()
            xc.run_jobs(jobs, 2)
            spans = [tuple(map(float, open(os.path.join(tmp, f"j{i}")).read().split()))
                     for i in range(4)]
            for t in (s for s, _ in spans):
                self.assertLessEqual(sum(s <= t < e for s, e in spans), 2)
            self.assertGreater(time.time() - start, 0.55)  # two rounds of 0.3 s, not one

    def test_a_failing_job_stops_the_queue_and_is_named(self):
        with tempfile.TemporaryDirectory() as tmp:
            after = os.path.join(tmp, "after")
            jobs = [("bad", [sys.executable, "-c", "raise SystemExit(3)"]),
                    ("later", [sys.executable, "-c", f"open({after!r}, 'w')"])]
            with self.assertRaises(SystemExit) as e:
                xc.run_jobs(jobs, 1)
            self.assertIn("bad", str(e.exception.code))
            self.assertFalse(os.path.exists(after))


class ReportTest(unittest.TestCase):
    def test_finals_solved_and_figure_from_both_sides(self):
        with tempfile.TemporaryDirectory() as out:
            act = "locking_every_window"
            # seed k: 64 episodes, rewards k..k+63; the last 10% (6 episodes) solved when k == 0
            for k in range(2):
                rows = [(k + i, 30 if (k == 0 and i >= 58) else 64) for i in range(64)]
                write(os.path.join(out, "sb3", act, f"seed_{k}.csv"), rows, ["reward", "length"])
                run = os.path.join(out, "lithe", "runs", act, f"run_{k}")
                write(os.path.join(run, "episodes.csv"),
                      [(i, -r, 64) for i, (r, _) in enumerate(rows)],
                      ["episode", "reward", "length"])
                open(os.path.join(run, "result.json"), "w").write("{}")
            # a lithe run without result.json is unfinished and not counted
            write(os.path.join(out, "lithe", "runs", act, "run_2", "episodes.csv"),
                  [(0, 1000, 64)], ["episode", "reward", "length"])
            xc.report(out, [act, "storing_food"], 3)
            table = open(os.path.join(out, "table.md")).read()
            # finals: mean of rewards 58..63 (+k): 60.5 and 61.5
            self.assertIn(f"| {act} | 196.0 | 64 | 61.0 (2: 60.5 to 61.5) | "
                          "-61.0 (2: -61.5 to -60.5) | 50% / 0% |", table)
            self.assertIn("| storing_food | -8.5 | 0 | not run | not run | - / - |", table)
            svg = open(os.path.join(out, f"curves_{act}.svg")).read()
            self.assertIn("SB3 PPO (2 seeds)", svg)
            self.assertFalse(os.path.exists(os.path.join(out, "curves_storing_food.svg")))


if __name__ == "__main__":
    unittest.main()
