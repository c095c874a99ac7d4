"""Checks no one here wrote: Gymnasium 0.29.1's and Stable-Baselines3 2.4.1's env checkers on
the seven paper activities under both simulators."""

import unittest
import warnings

import support

if support.use_reference():
    import gymnasium
    from gymnasium.utils.env_checker import check_env as gym_check_env
    from stable_baselines3.common.env_checker import check_env as sb3_check_env
import lithe  # noqa: E402


class CheckEnvTest(unittest.TestCase):
    def test_gymnasium_and_sb3_checkers(self):
        for simulator in support.SIMULATORS:
            for activity in support.PAPER_ACTIVITIES:
                with self.subTest(simulator=simulator, activity=activity):
                    with warnings.catch_warnings():
                        warnings.simplefilter("error")  # a checker's warning fails the test
                        # Registered, so the checker also makes each render mode from the spec.
                        env = gymnasium.make(f"lithe/{activity}-v0", simulator=simulator,
                                             encoder="hashing", seed=0).unwrapped
                        gym_check_env(env)
                        texts = gymnasium.make(f"lithe/{activity}-v0",
                                               simulator=simulator).unwrapped
                        gym_check_env(texts)
                        flat = lithe.make(activity, simulator=simulator, encoder="hashing",
                                          action_format="flat")
                        sb3_check_env(flat)
                    sb3_check_env(env)  # warns about the unbounded Box, as for any such Box

    def test_a_gymnasium_wrapper_runs_it(self):
        env = gymnasium.wrappers.RecordEpisodeStatistics(
            gymnasium.make("lithe/locking_every_window-v0", simulator="symbolic",
                           encoder="hashing", max_steps=8))
        env.reset(seed=0)
        for _ in range(8):
            _, _, term, trunc, info = env.step(env.action_space.sample())
            if term or trunc:
                break
        self.assertIn("episode", info)


if __name__ == "__main__":
    support.main(needs_reference=True)
