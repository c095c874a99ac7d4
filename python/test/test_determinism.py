"""The same seeds give the same episodes from Python as from `lithe run` with the `random`
learner: the learner's generator (std::mt19937_64 seeded with splitmix64(seed ^ 0x5eed)) is
replayed here, and env.reset(seed=s) then reset() gives its episode seeds splitmix64(s + k)."""

import csv
import os
import tempfile
import unittest

import support

support.use_reference()
import lithe  # noqa: E402

MASK64 = (1 << 64) - 1


def splitmix64(x):
    x = (x + 0x9E3779B97F4A7C15) & MASK64
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & MASK64
    return x ^ (x >> 31)


class MT19937_64:
    """The 64-bit Mersenne Twister (Matsumoto & Nishimura), as std::mt19937_64."""
    N, M = 312, 156

    def __init__(self, seed):
        self.mt = [seed & MASK64]
        for i in range(1, self.N):
            prev = self.mt[-1]
            self.mt.append((6364136223846793005 * (prev ^ (prev >> 62)) + i) & MASK64)
        self.index = self.N

    def __call__(self):
        if self.index >= self.N:
            upper, lower = MASK64 ^ ((1 << 31) - 1), (1 << 31) - 1
            for i in range(self.N):
                x = (self.mt[i] & upper) | (self.mt[(i + 1) % self.N] & lower)
                xa = (x >> 1) ^ (0xB5026F5AA96619E9 if x & 1 else 0)
                self.mt[i] = self.mt[(i + self.M) % self.N] ^ xa
            self.index = 0
        y = self.mt[self.index]
        self.index += 1
        y ^= (y >> 29) & 0x5555555555555555
        y ^= (y << 17) & 0x71D67FFFEDA60000
        y ^= (y << 37) & 0xFFF7EEE000000000
        return (y ^ (y >> 43)) & MASK64


SPEC = """lithe: 1
name: determinism
seed: {seed}
study: scratch
activities: [{activities}]
simulator: {{name: symbolic}}
encoder: {{name: hashing}}
learner: {{name: random}}
train: {{episodes: {episodes}, runs: {runs}}}
"""


class DeterminismTest(unittest.TestCase):
    def test_generator_is_std_mt19937_64(self):
        g = MT19937_64(5489)  # the C++ standard's check: the 10000th number
        for _ in range(9999):
            g()
        self.assertEqual(g(), 9981545732273789042)

    def python_episodes(self, activity, learner_seed, episodes):
        env = lithe.make(activity, simulator="symbolic", parts=[])
        n = int(env.action_space.nvec[1])
        rng = MT19937_64(splitmix64(learner_seed ^ 0x5EED))
        rows, total = [], 0
        for k in range(episodes):
            env.reset(seed=learner_seed if k == 0 else None)
            reward, length, invalid = 0.0, 0, 0
            while True:
                a = rng() % (7 * n)
                _, r, term, trunc, info = env.step([a // n, a % n])
                reward += r
                length += 1
                total += 1
                invalid += not info["action_executable"]
                if term or trunc:
                    break
            rows.append({"episode": k, "total_steps": total, "reward": reward, "length": length,
                         "success": int(info["success"]), "truncated": int(trunc),
                         "invalid_actions": invalid,
                         "subgoals_satisfied": info["subgoals_satisfied"],
                         "subgoals_total": info["subgoals_total"]})
        return rows

    def test_python_episodes_are_lithe_runs(self):
        activities, seed, runs, episodes = ["cleaning_microwave_oven", "storing_food"], 4, 2, 6
        with tempfile.TemporaryDirectory() as tmp:
            spec = os.path.join(tmp, "spec.yaml")
            with open(spec, "w") as f:
                f.write(SPEC.format(seed=seed, activities=", ".join(activities),
                                    episodes=episodes, runs=runs))
            out = os.path.join(tmp, "out")
            support.lithe_cli("-q", "run", spec, "--out", out)
            for activity in activities:
                for k in range(runs):
                    path = os.path.join(out, "runs", activity, f"run_{k}", "episodes.csv")
                    with open(path) as f:
                        cli = list(csv.DictReader(f))
                    mine = self.python_episodes(activity, seed + k, episodes)
                    self.assertEqual(len(cli), episodes)
                    for got, want in zip(mine, cli):
                        for key, value in got.items():
                            self.assertAlmostEqual(float(want[key]), float(value), places=6,
                                                   msg=f"{activity} run {k} {key}")


if __name__ == "__main__":
    support.main()
