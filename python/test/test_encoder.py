"""lithe.encoder: the CLI's encoder plugins and cache from Python."""

import json
import unittest

import numpy as np

import support

support.use_reference()
import lithe  # noqa: E402


class EncoderTest(unittest.TestCase):
    def test_encode_matches_the_cli(self):
        enc = lithe.encoder("hashing", dim=64)
        self.assertEqual(enc.dim, 64)
        texts = ["the robot opens the cabinet", "a plate is inside the sink"]
        batch = enc.encode(texts)
        self.assertEqual(batch.shape, (2, 64))
        self.assertEqual(batch.dtype, np.float32)
        self.assertTrue(np.array_equal(batch[1], enc.encode(texts[1])))
        out = support.lithe_cli("encode", "--encoder", "hashing", "--param", "dim=64", texts[0])
        cli = np.array(json.loads(out.splitlines()[0])["vector"], dtype=np.float32)
        self.assertTrue(np.allclose(cli, batch[0], atol=1e-6), out[:200])

    def test_similarity_and_cache(self):
        enc = lithe.encoder("hashing")
        sim = enc.similarity(["open the window", "close the window", "cook an egg"])
        self.assertEqual(sim.shape, (3, 3))
        self.assertTrue(np.allclose(np.diag(sim), 1.0))
        self.assertGreater(sim[0, 1], sim[0, 2])
        enc.encode("same text")
        enc.encode("same text")
        stats = enc.cache_stats()
        self.assertGreaterEqual(stats["hits"], 1)

    def test_errors(self):
        with self.assertRaisesRegex(lithe.UnknownPlugin, "hashing"):
            lithe.encoder("hashin")
        with self.assertRaisesRegex(lithe.InvalidArgument, "dim"):
            lithe.encoder("hashing", dimension=3)
        with self.assertRaisesRegex(lithe.InvalidArgument, "dim"):
            lithe.encoder("hashing", dim=-1)


if __name__ == "__main__":
    support.main()
