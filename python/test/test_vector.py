"""lithe.VectorEnv: bit-identical to n single environments with the same seeds, for any thread
count; same-step autoreset; batched spaces and errors."""

import unittest

import numpy as np

import support

support.use_reference()
import lithe  # noqa: E402

ACTIVITY = "cleaning_microwave_oven"


def random_actions(rng, n_envs, n_objects, steps):
    return rng.integers([7, n_objects], size=(steps, n_envs, 2))


def single_trajectories(seed, n_envs, actions, **kw):
    """Env i reset with seed + i, stepped with actions[:, i], reset on every end: the
    observation after each step (the next episode's first after an end), rewards, ends."""
    out = []
    for i in range(n_envs):
        env = lithe.make(ACTIVITY, simulator="symbolic", **kw)
        env.reset(seed=seed + i)
        obs, rewards, ends, finals = [], [], [], []
        for a in actions[:, i]:
            o, r, term, trunc, _ = env.step(a)
            if term or trunc:
                finals.append(o)
                o, _ = env.reset()
            obs.append(o)
            rewards.append(r)
            ends.append((term, trunc))
        out.append((obs, rewards, ends, finals))
    return out


class VectorEnvTest(unittest.TestCase):
    def check_against_single(self, threads, **kw):
        n, steps, seed = 5, 150, 11
        venv = lithe.VectorEnv(ACTIVITY, n, simulator="symbolic", threads=threads,
                               max_steps=16, **kw)
        self.assertEqual(venv.threads, threads)
        actions = random_actions(np.random.default_rng(3), n, len(venv.spec_info["object_names"]),
                                 steps)
        expected = single_trajectories(seed, n, actions, max_steps=16, **kw)
        venv.reset(seed=seed)
        finals = [[] for _ in range(n)]
        for t in range(steps):
            obs, rewards, term, trunc, info = venv.step(actions[t])
            for i in range(n):
                want_obs, want_r, want_end, _ = expected[i]
                self.assertEqual(rewards[i], want_r[t])
                self.assertEqual((bool(term[i]), bool(trunc[i])), want_end[t])
                if "encoder" in kw:
                    self.assertTrue(np.array_equal(obs[i], want_obs[t]))
                else:
                    self.assertEqual(obs["state"][i], want_obs[t]["state"])
                    self.assertEqual(obs["facts"][i].tolist(), want_obs[t]["facts"].tolist())
                if term[i] or trunc[i]:
                    self.assertTrue(info["_final_observation"][i])
                    finals[i].append(info["final_observation"][i])
                    self.assertIn("success", info["final_info"][i])
        for i in range(n):
            self.assertGreater(len(finals[i]), 0)
            for got, want in zip(finals[i], expected[i][3]):
                if "encoder" in kw:
                    self.assertTrue(np.array_equal(got, want))
                else:
                    self.assertEqual(got["state"], want["state"])

    def test_identical_to_single_envs_one_thread(self):
        self.check_against_single(1, encoder="hashing")

    def test_identical_to_single_envs_two_threads(self):
        self.check_against_single(2, encoder="hashing")

    def test_identical_to_single_envs_without_encoder(self):
        self.check_against_single(2)

    def test_batched_spaces_and_info(self):
        venv = lithe.VectorEnv(["locking_every_window", "cleaning_microwave_oven"],
                               simulator="symbolic", encoder="hashing", threads=2)
        self.assertEqual(venv.num_envs, 2)
        obs, info = venv.reset(seed=0)
        self.assertEqual(obs.shape, (2,) + venv.single_observation_space.shape)
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(info["action_mask"].shape, (2, 7 * 7))
        self.assertEqual(info["action_mask"].dtype, np.bool_)
        self.assertTrue(info["_action_mask"].all())
        _, rewards, term, trunc, info = venv.step(np.zeros((2, 2), dtype=np.int64))
        self.assertEqual(rewards.shape, (2,))
        self.assertEqual(term.dtype, np.bool_)
        self.assertEqual(info["feedback"].shape, (2,))
        if hasattr(venv, "action_space"):
            self.assertIn(venv.action_space.sample(), venv.action_space)
        self.assertIn("autoreset_mode", venv.metadata)

    def test_errors(self):
        with self.assertRaisesRegex(ValueError, "action spaces differ"):
            lithe.VectorEnv(["locking_every_window", "storing_food"], simulator="symbolic")
        venv = lithe.VectorEnv("locking_every_window", 3, simulator="symbolic")
        venv.reset(seed=0)
        with self.assertRaisesRegex(ValueError, r"shape \(3, 2\)"):
            venv.step(np.zeros((2, 2), dtype=np.int64))
        with self.assertRaisesRegex(ValueError, r"environment 1: .*MultiDiscrete\(\[7, 7\]\)"):
            venv.step(np.array([[0, 0], [0, 9], [0, 0]]))
        with self.assertRaisesRegex(ValueError, "integers"):
            venv.step(np.zeros((3, 2)))
        venv.step(np.zeros((3, 2), dtype=np.int32))  # still usable


if __name__ == "__main__":
    support.main()
