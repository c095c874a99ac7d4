"""lithe.VectorEnv as a Stable-Baselines3 VecEnv (needs stable_baselines3):

    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecMonitor
    import lithe, lithe.sb3
    venv = VecMonitor(lithe.sb3.VecEnv(lithe.VectorEnv("locking_every_window", 8,
                                                        simulator="symbolic", encoder="hashing")))
    PPO("MlpPolicy", venv).learn(20_000)
"""

import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv as _Sb3VecEnv


class VecEnv(_Sb3VecEnv):
    """SB3's VecEnv over a lithe.VectorEnv (with an encoder: Box observations). SB3's
    conventions: dones = terminated | truncated, info["terminal_observation"] and
    info["TimeLimit.truncated"] for ended episodes (from the vector env's same-step
    autoreset)."""

    def __init__(self, venv):
        self.venv = venv
        super().__init__(venv.num_envs, venv.single_observation_space, venv.single_action_space)
        self._actions = None

    def reset(self):
        seeds = [None if s is None else int(s) for s in self._seeds]
        if all(s is None for s in seeds):
            seeds = None
        obs, info = self.venv.reset(seed=seeds)
        self._reset_seeds()
        self.reset_infos = [self._row(info, i) for i in range(self.num_envs)]
        return obs

    def step_async(self, actions):
        self._actions = actions

    def step_wait(self):
        obs, rewards, terminated, truncated, info = self.venv.step(self._actions)
        dones = terminated | truncated
        infos = [self._row(info, i) for i in range(self.num_envs)]
        for i in np.flatnonzero(dones):
            infos[i]["terminal_observation"] = info["final_observation"][i]
            infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
        return obs, rewards.astype(np.float32), dones, infos

    @staticmethod
    def _row(info, i):
        return {k: v[i] for k, v in info.items()
                if not k.startswith("_") and not k.startswith("final_")}

    def close(self):
        self.venv.close()

    def get_attr(self, attr_name, indices=None):
        return [getattr(self.venv, attr_name) for _ in self._get_indices(indices)]

    def set_attr(self, attr_name, value, indices=None):
        setattr(self.venv, attr_name, value)

    def env_method(self, method_name, *args, indices=None, **kwargs):
        return [getattr(self.venv, method_name)(*args, **kwargs)
                for _ in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class, indices=None):
        return [False for _ in self._get_indices(indices)]
