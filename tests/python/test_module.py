"""The Python module against kosei-cli on the shared captures, and its errors.

Run by ctest (tests/CMakeLists.txt) with PYTHONPATH at build/python, KOSEI_CLI the CLI and
KOSEI_SHARED_DATA_DIR the shared data; a missing data file is a failure when CI=true.
"""
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import kosei

DATA = os.environ.get("KOSEI_SHARED_DATA_DIR", "../shared/data")
CLI = os.environ.get("KOSEI_CLI", "build/cli/kosei-cli")
SALSA = [os.path.join(DATA, "cmu-salsa", n) for n in ("60_10_scaled.bvh", "61_10_scaled.bvh")]
WAVE = [os.path.join(DATA, "bandai-styles", "wave-both-hands",
                     "dataset-2_wave-both-hands_normal_0%d.bvh" % i) for i in (20, 25, 26)]


def require(paths):
    for p in paths:
        if not os.path.exists(p):
            if os.environ.get("CI") == "true":
                raise AssertionError("missing shared data file " + p)
            raise unittest.SkipTest("missing shared data file " + p)


def cli_json(*args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "a.json")
        subprocess.run([CLI, "analyze", *args, "-o", out], check=True, capture_output=True)
        with open(out) as f:
            return json.load(f)


class MotionTest(unittest.TestCase):
    def test_load_gives_views_of_the_capture(self):
        require(SALSA[:1])
        m = kosei.load(SALSA[0])
        self.assertEqual(m.rotations.shape, (m.frame_count, m.joint_count, 4))
        self.assertEqual(m.root_translation.shape, (m.frame_count, 3))
        self.assertEqual(m.offsets.shape, (m.joint_count, 3))
        self.assertEqual(len(m.names), m.joint_count)
        self.assertEqual(m.parents[0], -1)
        self.assertAlmostEqual(m.fps, 120.0, places=2)
        # Unit quaternions, read-only views of the motion's own memory.
        np.testing.assert_allclose(np.linalg.norm(m.rotations, axis=2), 1.0, atol=1e-9)
        self.assertFalse(m.rotations.flags.writeable)
        self.assertFalse(m.rotations.flags.owndata)

    def test_from_arrays_and_save_round_trip(self):
        require(SALSA[:1])
        m = kosei.load(SALSA[0])
        copy = kosei.Motion.from_arrays(m.names, m.parents, m.offsets, m.rotations,
                                        m.root_translation, m.fps)
        np.testing.assert_array_equal(copy.rotations, m.rotations)
        np.testing.assert_array_equal(copy.root_translation, m.root_translation)
        with tempfile.TemporaryDirectory() as d:
            for ext in (".bvh", ".glb"):
                path = os.path.join(d, "copy" + ext)
                copy.save(path)
                back = kosei.load(path)
                self.assertEqual(back.frame_count, m.frame_count)
                # q and -q are one rotation: compare |dot|.
                dots = np.abs(np.sum(back.rotations * m.rotations, axis=2))
                self.assertGreater(dots.min(), 1 - 1e-6, ext)

    def test_bad_arrays_raise(self):
        with self.assertRaisesRegex(kosei.Error, "rotations must have shape"):
            kosei.Motion.from_arrays(["a"], [-1], np.zeros((1, 3)), np.zeros((5, 2, 4)),
                                     np.zeros((5, 3)), 30.0)
        with self.assertRaisesRegex(kosei.Error, "unit"):
            kosei.Motion.from_arrays(["a"], [-1], np.zeros((1, 3)), np.zeros((5, 1, 4)),
                                     np.zeros((5, 3)), 30.0)
        with self.assertRaisesRegex(kosei.Error, "fps must be > 0"):
            kosei.Motion.from_arrays(["a"], [-1], np.zeros((1, 3)), np.zeros((5, 1, 4)),
                                     np.zeros((5, 3)), 0.0)

    def test_a_bad_file_raises_with_file_and_line(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bad.bvh")
            with open(path, "w") as f:
                f.write("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n")
            with self.assertRaises(kosei.Error) as e:
                kosei.load(path)
            self.assertRegex(str(e.exception), "^" + path + ":4: ")
            self.assertIsInstance(e.exception, ValueError)
            with self.assertRaisesRegex(kosei.Error, "missing.bvh"):
                kosei.load(os.path.join(d, "missing.bvh"))


class AnalysisTest(unittest.TestCase):
    def test_salsa_equals_the_cli(self):
        require(SALSA)
        cli = cli_json(*SALSA, "--mirror", "1")
        a = kosei.analyze([kosei.load(p) for p in SALSA], names=SALSA, mirror=[1])
        self.assertEqual(json.loads(a.to_json()), cli)
        for k in range(2):
            np.testing.assert_array_equal(a.stop_frames[k], cli["performers"][k]["segment_frames"])
        np.testing.assert_array_equal(a.boundaries,
                                      [b["position"] for b in cli["segment_boundaries"]])
        np.testing.assert_array_equal(a.confidence,
                                      [b["confidence"] for b in cli["segment_boundaries"]])
        np.testing.assert_array_equal(a.speed_curve, cli["speed_curve"])
        self.assertEqual(a.segment_count, cli["segment_count"])
        self.assertEqual(len(a.gaussians["centre"]), len(cli["gaussians"]))
        self.assertEqual(a.paths[1].shape[1], 2)
        self.assertEqual(a.paths[1][-1].tolist(),
                         [a.stop_frames[0][-1], a.stop_frames[1][-1]])
        self.assertTrue(any("capture-glitch" in w for w in a.warnings))
        self.assertIn("total", a.timings)

    def test_three_performers_and_options_equal_the_cli(self):
        require(WAVE)
        cli = cli_json(*WAVE, "--reference", "1", "--effector", "right_hand", "--alpha", "0.3")
        a = kosei.analyze([kosei.load(p) for p in WAVE], names=WAVE, reference=1,
                          effector="right_hand", alpha=0.3)
        self.assertEqual(json.loads(a.to_json()), cli)

    def test_views_outlive_the_analysis_object(self):
        require(WAVE[:2])
        curve = kosei.analyze([kosei.load(p) for p in WAVE[:2]]).speed_curve
        self.assertTrue(np.all(np.isfinite(curve)))  # the view keeps its analysis alive

    def test_bad_options_raise_not_crash(self):
        require(WAVE[:2])
        ms = [kosei.load(p) for p in WAVE[:2]]
        with self.assertRaisesRegex(kosei.Error, "alpha"):
            kosei.analyze(ms, alpha=1.0)
        with self.assertRaisesRegex(kosei.Error, "effector must be"):
            kosei.analyze(ms, effector="tail")
        with self.assertRaisesRegex(kosei.Error, "mirror needs performer indices"):
            kosei.analyze(ms, mirror=[2])
        with self.assertRaises(kosei.Error):
            kosei.analyze(ms[:1])


if __name__ == "__main__":
    unittest.main()
