"""lithe.make / lithe.Env: Gymnasium's API on one environment, actions, errors, version; and the
module without gymnasium."""

import os
import re
import subprocess
import sys
import unittest

import numpy as np

import support

support.use_reference()  # gymnasium when present; test_without_gymnasium runs without it
import lithe  # noqa: E402


class EnvTest(unittest.TestCase):
    def test_version_matches_the_cli(self):
        cli = support.lithe_cli("--version").splitlines()[0]
        self.assertEqual(cli, f"lithe {lithe.__version__}")

    def test_reset_step_and_info(self):
        env = lithe.make("locking_every_window", simulator="symbolic")
        n = len(env.object_names)
        self.assertEqual(list(env.action_space.nvec), [7, n])
        obs, info = env.reset(seed=3)
        self.assertEqual(set(obs), {"state", "goal", "facts"})
        self.assertIn("window", obs["state"])
        self.assertEqual(obs["facts"].dtype, np.int32)
        self.assertEqual(obs["facts"].shape[1], 3)
        self.assertEqual(info["action_mask"].dtype, np.bool_)
        self.assertEqual(info["action_mask"].shape, (7 * n,))
        for key in ("action_executable", "action_succeeded", "feedback", "subgoals_satisfied",
                    "subgoals_total", "success", "episode_step", "metrics"):
            self.assertIn(key, info)
        # An executable action (from the mask) is executed; the info says so.
        a = int(np.flatnonzero(info["action_mask"])[0])
        obs, reward, terminated, truncated, info = env.step([a // n, a % n])
        self.assertTrue(info["action_executable"])
        self.assertIsInstance(reward, float)
        self.assertEqual(info["episode_step"], 1)
        # A refused one costs and says why.
        b = int(np.flatnonzero(~info["action_mask"])[0])
        _, reward, _, _, info = env.step(np.array([b // n, b % n]))
        self.assertFalse(info["action_executable"])
        self.assertLess(reward, 0)
        self.assertNotEqual(info["feedback"], "")

    def test_episode_ends_and_step_after_it_raises(self):
        env = lithe.make("locking_every_window", simulator="symbolic", max_steps=5)
        env.reset(seed=0)
        truncated = False
        for _ in range(5):
            _, _, terminated, truncated, _ = env.step([0, 0])
            self.assertFalse(terminated)
        self.assertTrue(truncated)
        with self.assertRaises(lithe.StateError):
            env.step([0, 0])

    def test_same_seed_same_trajectory(self):
        def run(seed):
            env = lithe.make("cleaning_microwave_oven", simulator="symbolic", encoder="hashing")
            rng = np.random.default_rng(7)
            out = [env.reset(seed=seed)[0]]
            for _ in range(40):
                obs, r, term, trunc, _ = env.step(rng.integers([7, len(env.object_names)]))
                out.append(np.append(obs, r))
                if term or trunc:
                    out.append(env.reset()[0])
            return np.concatenate(out)
        self.assertTrue(np.array_equal(run(5), run(5)))
        self.assertFalse(np.array_equal(run(5), run(6)))

    def test_flat_actions_decode_as_behavior_mp_env(self):
        pair = lithe.make("storing_food", simulator="symbolic")
        flat = lithe.make("storing_food", simulator="symbolic", action_format="flat")
        n = len(pair.object_names)
        self.assertEqual(flat.action_space.n, 7 * n)
        pair.reset(seed=1)
        flat.reset(seed=1)
        for a in np.random.default_rng(0).integers(7 * n, size=50):
            p = pair.step([a // n, a % n])
            f = flat.step(int(a))
            self.assertEqual(p[0]["facts"].tolist(), f[0]["facts"].tolist())
            self.assertEqual(p[1:4], f[1:4])
            if p[2] or p[3]:
                break

    def test_encoder_observation(self):
        env = lithe.make("storing_food", simulator="symbolic", encoder="hashing")
        obs, _ = env.reset(seed=0)
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(obs.shape, env.observation_space.shape)
        enc = lithe.encoder("hashing")
        self.assertEqual(obs.shape, (2 * enc.dim,))
        state = env._core.texts()["state"]
        goal = env._core.texts()["goal"]
        self.assertTrue(np.array_equal(obs, np.concatenate([enc.encode(state), enc.encode(goal)])))
        summed = lithe.make("storing_food", simulator="symbolic", encoder="hashing",
                            observation="sum")
        s_obs, _ = summed.reset(seed=0)
        self.assertTrue(np.allclose(s_obs, enc.encode(state) + enc.encode(goal)))
        small = lithe.make("storing_food", simulator="symbolic",
                           encoder=lithe.encoder("hashing", dim=64))
        self.assertEqual(small.reset(seed=0)[0].shape, (128,))

    def test_bad_actions_raise_value_error_naming_the_space(self):
        env = lithe.make("locking_every_window", simulator="symbolic")
        env.reset(seed=0)
        n = len(env.object_names)
        space = re.escape(f"MultiDiscrete([7, {n}])")
        for bad in ([7, 0], [0, n], [-1, 0], [0, 0, 0], [[0, 0]], [0.5, 1.0], "GRASP", True):
            with self.assertRaisesRegex(ValueError, space):
                env.step(bad)
        flat = lithe.make("locking_every_window", simulator="symbolic", action_format="flat")
        flat.reset(seed=0)
        for bad in (7 * n, -1, 1.0, [1, 2]):
            with self.assertRaisesRegex(ValueError, re.escape(f"Discrete({7 * n})")):
                flat.step(bad)
        env.step([0, 0])  # still usable

    def test_errors_carry_the_cli_messages(self):
        with self.assertRaisesRegex(lithe.InvalidArgument, "storing_food"):
            lithe.make("storing_fod", simulator="symbolic")
        with self.assertRaisesRegex(lithe.UnknownPlugin, "did you mean 'symbolic'"):
            lithe.make("storing_food", simulator="symbolik")
        with self.assertRaisesRegex(lithe.InvalidArgument, "max_steps"):
            lithe.make("storing_food", simulator="symbolic", max_step=3)
        with self.assertRaisesRegex(lithe.InvalidArgument, "max_steps"):
            lithe.make("storing_food", simulator="symbolic", max_steps="many")
        with self.assertRaises(lithe.InvalidArgument):
            lithe.make("storing_food", simulator="symbolic", encoder="hashing", parts=["txt"])
        with self.assertRaisesRegex(ValueError, "action_format"):
            lithe.make("storing_food", simulator="symbolic", action_format="pairs")
        env = lithe.make("storing_food", simulator="symbolic")
        with self.assertRaises(lithe.StateError):
            env.step([0, 0])
        self.assertTrue(issubclass(lithe.SpecError, ValueError))

    def test_bddl_folder_and_plugin_path(self):
        folder = os.path.join(os.path.dirname(lithe.__file__), "..", "..", "..", "..", "share",
                              "lithe", "behavior100", "activities")
        env = lithe.make("storing_food", simulator="symbolic", bddl=folder)
        self.assertEqual(env.spec_info["activity"], "storing_food")
        with self.assertRaisesRegex(lithe.InvalidArgument, "no folder of bddl="):
            lithe.make("no_such_activity", simulator="symbolic", bddl=folder)
        self.assertIn("breakfast", " ".join(lithe.activities()))
        self.assertEqual(lithe.plugins("simulator")[:0], [])
        self.assertIn("symbolic", lithe.plugins("simulator"))
        names = [p["name"] for p in lithe.plugin_params("simulator", "symbolic")]
        self.assertIn("max_steps", names)

    def test_render_ansi_is_the_state_text(self):
        env = lithe.make("storing_food", simulator="symbolic", render_mode="ansi")
        obs, _ = env.reset(seed=0)
        self.assertEqual(env.render(), obs["state"])

    def test_step_metrics_reach_info(self):
        # Whatever metrics the simulator reports arrive in info["metrics"], with no code naming
        # them: simbody's scene geometry (reset option "geometry") here.
        env = lithe.make("storing_food", simulator="simbody")
        _, info = env.reset(seed=0, options={"geometry": True})
        self.assertTrue(any(k.startswith("scene/") for k in info["metrics"]), info["metrics"])
        self.assertTrue(all(isinstance(v, float) for v in info["metrics"].values()))
        _, info = env.reset(seed=0)
        self.assertFalse(any(k.startswith("scene/") for k in info["metrics"]))

    def test_render_scene(self):
        env = lithe.make("storing_food", simulator="simbody", render_mode="svg")
        env.reset(seed=0)
        svg = env.render()
        self.assertTrue(svg.startswith("<"), svg[:80])
        self.assertIn("countertop_1", svg)  # the labelled furniture
        rgb = lithe.make("storing_food", simulator="simbody", render_mode="rgb_array")
        rgb.reset(seed=0)
        image = rgb.render()
        self.assertEqual(image.dtype, np.uint8)
        self.assertEqual(image.ndim, 3)
        self.assertEqual(image.shape[2], 3)
        self.assertGreater(len(np.unique(image.reshape(-1, 3), axis=0)), 4)  # a drawing
        # No geometry (symbolic): the state text, as SVG.
        text = lithe.make("storing_food", simulator="symbolic", render_mode="svg")
        obs, _ = text.reset(seed=0)
        self.assertIn(obs["state"].split(".")[0], text.render())

    def test_help_names_the_parameters(self):
        doc = lithe.make.__doc__
        for word in ("activity", "simulator", "encoder", "seed", "bddl", "plugin_path",
                     "action_format", "render_mode", "params"):
            self.assertIn(word, doc)

    def test_without_gymnasium(self):
        # A fresh interpreter that cannot import gymnasium: the module imports and steps.
        code = ("import sys; sys.modules['gymnasium'] = None\n"
                "import lithe\n"
                "env = lithe.make('storing_food', simulator='symbolic', encoder='hashing')\n"
                "obs, info = env.reset(seed=0)\n"
                "assert obs in env.observation_space\n"
                "a = env.action_space.sample()\n"
                "assert a in env.action_space\n"
                "print(type(env).__mro__[1].__name__, env.step(a)[1])\n")
        path = [p for p in sys.path if p != support.REFERENCE]
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                             env={**os.environ, "PYTHONPATH": os.pathsep.join(path)})
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertTrue(out.stdout.startswith("object "), out.stdout)


if __name__ == "__main__":
    support.main()
