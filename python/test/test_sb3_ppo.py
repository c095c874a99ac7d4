"""Stable-Baselines3 2.4.1's PPO (MlpPolicy, its defaults, MultiDiscrete, one torch thread)
learns lithe's locking_every_window in the symbolic simulator: rollout/ep_rew_mean (the mean
reward of the last 100 episodes, as SB3 logs it after each rollout) passes 150 within 512
episodes. Stops as soon as it does."""

import time
import unittest

import numpy as np

import support

if support.use_reference():
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback
import lithe  # noqa: E402

TARGET, EPISODES = 150.0, 512


class SB3PpoTest(unittest.TestCase):
    def test_ppo_learns_locking_every_window(self):
        torch.set_num_threads(1)
        env = lithe.make("locking_every_window", simulator="symbolic", encoder="hashing", seed=0)
        model = PPO("MlpPolicy", env, seed=0, device="cpu")
        means = []  # (episodes finished, ep_rew_mean) at the end of each rollout

        class Watch(BaseCallback):
            episodes = 0

            def _on_step(self):
                self.episodes += sum("episode" in i for i in self.locals["infos"])
                # Stop once the budget is spent or the last rollout's mean passed the target.
                return self.episodes < EPISODES and not (means and means[-1][1] > TARGET)

            def _on_rollout_end(self):
                rewards = [e["r"] for e in self.model.ep_info_buffer]  # SB3's window of 100
                means.append((self.episodes, float(np.mean(rewards))))

        start = time.time()
        model.learn(EPISODES * 64, callback=Watch())
        seconds = time.time() - start
        print(f"SB3 PPO on locking_every_window: (episodes, ep_rew_mean) after each rollout "
              f"{[(e, round(m, 1)) for e, m in means]}; {seconds:.1f} s")
        reached = [(e, m) for e, m in means if m > TARGET]
        self.assertTrue(reached, f"ep_rew_mean never passed {TARGET}: {means}")
        self.assertLessEqual(reached[0][0], EPISODES)


if __name__ == "__main__":
    support.main(needs_reference=True)
