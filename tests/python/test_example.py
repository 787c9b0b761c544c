"""examples/analyse_folder.py run headless (MPLBACKEND=Agg) on the shared captures.

Run by ctest (tests/CMakeLists.txt, test example_analyse_folder) with PYTHONPATH at build/python
and KOSEI_SHARED_DATA_DIR the shared data. Without matplotlib (Debian python3-matplotlib) or the
data it exits 77 (skipped); with CI=true either is a failure.
"""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import support

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "..", "examples", "analyse_folder.py")
DATA = os.environ.get("KOSEI_SHARED_DATA_DIR", "../shared/data")
WAVES = os.path.join(DATA, "bandai-styles", "wave-both-hands")
WALKS = os.path.join(DATA, "bandai-styles")
PNGS = ("figure7.png", "figure8.png", "corpus.png")


def skip_or_fail(reason):
    support.skip_or_fail("example_analyse_folder", reason)


try:
    import matplotlib.image
except ImportError as e:
    skip_or_fail("matplotlib is not installed (Debian python3-matplotlib): %s" % e)
if not os.path.isdir(WAVES) or len(os.listdir(WAVES)) != 11:
    skip_or_fail("missing shared data " + WAVES)


def run(*args):
    env = dict(os.environ, MPLBACKEND="Agg")
    return subprocess.run([sys.executable, EXAMPLE, *args], env=env, capture_output=True,
                          text=True)


class ExampleTest(unittest.TestCase):
    def check_pngs(self, outdir):
        for name in PNGS:
            path = os.path.join(outdir, name)
            self.assertGreater(os.path.getsize(path), 10_000, name)
            pixels = matplotlib.image.imread(path)[..., :3]
            colours = np.unique(pixels.reshape(-1, 3), axis=0)
            self.assertGreater(len(colours), 50, name)  # curves, text, colour maps
        self.assertEqual(sorted(n for n in os.listdir(outdir) if n.startswith(".")), [])

    def test_every_pair_of_the_wave_takes(self):
        with tempfile.TemporaryDirectory() as out:
            done = run(WAVES, "-o", out, "--pair", "dataset-2_wave-both-hands_normal_020.bvh",
                       "dataset-2_wave-both-hands_normal_025.bvh")
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertIn("11 takes, 55 analyses; figures of 020 and 025", done.stdout)
            self.check_pngs(out)
            with open(os.path.join(out, "corpus.csv")) as f:
                rows = list(csv.DictReader(f))
            self.assertEqual(len(rows), 55)
            for r in rows:
                self.assertGreater(float(r["dtw_cost"]), 0.0)
                self.assertEqual(len(r["boundaries_s"].split(";")), int(r["segments"]) + 1)

    def test_walks_against_a_reference(self):
        ref = os.path.join(WALKS, "dataset-2_walk_normal_001.bvh")
        with tempfile.TemporaryDirectory() as out:
            done = run(WALKS, "-o", out, "--reference", ref, "--segments", "4")
            self.assertEqual(done.returncode, 0, done.stderr)
            self.check_pngs(out)
            with open(os.path.join(out, "corpus.csv")) as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([r["take_a"] for r in rows], [os.path.basename(ref)] * 2)
            self.assertEqual({r["segments"] for r in rows}, {"4"})

    def test_bad_input_is_a_message_not_a_traceback(self):
        with tempfile.TemporaryDirectory() as d:
            open(os.path.join(d, "only.bvh"), "w").write("HIERARCHY\n")
            done = run(d, "-o", os.path.join(d, "out"))
            self.assertEqual(done.returncode, 1)
            self.assertIn("needs at least two takes", done.stderr)
            open(os.path.join(d, "second.bvh"), "w").write("HIERARCHY\nROOT\n")
            done = run(d, "-o", os.path.join(d, "out"))
            self.assertEqual(done.returncode, 1)
            self.assertIn("only.bvh", done.stderr)
            self.assertNotIn("Traceback", done.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "out")))


if __name__ == "__main__":
    unittest.main(verbosity=2)
