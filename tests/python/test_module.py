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


def cli_blend(inputs, args, out, session=None):
    """Runs kosei-cli blend and returns its JSON summary (optionally from a session dict)."""
    cmd = [CLI, "blend", *inputs, *args, "-o", out]
    if session is not None:
        path = os.path.join(os.path.dirname(out), "session.json")
        with open(path, "w") as f:
            json.dump(session, f)
        cmd += ["--session", path]
    done = subprocess.run(cmd, check=True, capture_output=True, text=True)
    return json.loads(done.stdout)


def rotation_distance(a, b):
    """Per (frame, joint): min(|a - b|, |a + b|), 0 for the same rotation (q and -q alike)."""
    return np.minimum(np.linalg.norm(a - b, axis=-1), np.linalg.norm(a + b, axis=-1))


def entries(weights, count):
    """`count` copies of one weight vector, as a session's ratio arrays."""
    return [list(weights) for _ in range(count)]


def cli_json(*args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "a.json")
        subprocess.run([CLI, "analyse", *args, "-o", out], check=True, capture_output=True)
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
        a = kosei.analyse([kosei.load(p) for p in SALSA], names=SALSA, mirror=[1])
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
        a = kosei.analyse([kosei.load(p) for p in WAVE], names=WAVE, reference=1,
                          effector="right_hand", alpha=0.3)
        self.assertEqual(json.loads(a.to_json()), cli)

    def test_timeline_and_performer_speeds_make_the_speed_curve(self):
        require(WAVE)
        a = kosei.analyse([kosei.load(p) for p in WAVE], names=WAVE, reference=1)
        cli = cli_json(*WAVE, "--reference", "1")
        t = a.timeline
        self.assertEqual((t.dtype, t.shape), (np.int32, (len(a.speed_curve), 3)))
        self.assertFalse(t.flags.writeable)
        self.assertTrue(np.all(np.diff(t, axis=0) >= 0))  # every performer's frames advance
        self.assertEqual(t[0].tolist(), [0, 0, 0])
        speeds = a.performer_speeds
        self.assertEqual(t[-1].tolist(), [len(s) - 1 for s in speeds])
        summed = sum(speeds[k][t[:, k]] for k in range(3))
        np.testing.assert_array_equal(summed, a.speed_curve)
        self.assertEqual(a.background_level, cli["background_level"])
        self.assertGreater(a.background_level, 0.0)

    def test_views_outlive_the_analysis_object(self):
        require(WAVE[:2])
        curve = kosei.analyse([kosei.load(p) for p in WAVE[:2]]).speed_curve
        self.assertTrue(np.all(np.isfinite(curve)))  # the view keeps its analysis alive

    def test_bad_options_raise_not_crash(self):
        require(WAVE[:2])
        ms = [kosei.load(p) for p in WAVE[:2]]
        with self.assertRaisesRegex(kosei.Error, "alpha"):
            kosei.analyse(ms, alpha=1.0)
        with self.assertRaisesRegex(kosei.Error, "effector must be"):
            kosei.analyse(ms, effector="tail")
        with self.assertRaisesRegex(kosei.Error, "mirror needs performer indices"):
            kosei.analyse(ms, mirror=[2])
        with self.assertRaises(kosei.Error):
            kosei.analyse(ms[:1])


class SynthesisTest(unittest.TestCase):
    """kosei.blend() against kosei-cli blend: the same motion and the same contact report."""

    def assert_same_blend(self, blend, cli_out, summary, names):
        # The CLI's file, read back. BVH numbers are written as the shortest text that reads back
        # as the same double, so the only difference from the module's in-memory blend is one
        # quaternion -> Euler -> quaternion round trip, a few ulps (1e-12 leaves room for joints
        # near gimbal lock, where that round trip loses more); the root translation is a position
        # channel, written and read exactly. GLB stores float32: 1e-6 covers its 6e-8 rounding
        # of a unit quaternion's components and of positions of a few metres.
        back = kosei.load(cli_out)
        m = blend.motion
        bvh = cli_out.endswith(".bvh")
        tol_q, tol_p = (1e-12, 0.0) if bvh else (
            1e-6, 1e-6 * max(1.0, np.abs(m.root_translation).max()))
        self.assertEqual((back.frame_count, back.joint_count), (m.frame_count, m.joint_count))
        self.assertEqual(back.names, m.names)
        self.assertLessEqual(rotation_distance(back.rotations, m.rotations).max(), tol_q)
        np.testing.assert_allclose(back.root_translation, m.root_translation, rtol=0, atol=tol_p)
        self.assertEqual(summary["frames"], m.frame_count)
        # Saved by the module with the same writer, the file is the CLI's byte for byte.
        copy = cli_out + ".module" + os.path.splitext(cli_out)[1]
        m.save(copy)
        with open(copy, "rb") as f, open(cli_out, "rb") as g:
            self.assertEqual(f.read(), g.read())
        # The contact report equals the CLI's but for the clean-up's time and the inputs' names
        # (the CLI names them by path).
        mine, theirs = dict(blend.contacts), dict(summary["contacts"])
        for d in (mine, theirs):
            d.pop("cleanup_ms")
            for i in d["inputs"]:
                i.pop("name")
        self.assertEqual(mine, theirs)
        self.assertEqual([i["name"] for i in blend.contacts["inputs"]], names)

    def analysis_and_session(self, inputs, args, d):
        """The module's analysis of `inputs` with `args`, and the CLI's saved session for it."""
        session = os.path.join(d, "saved.json")
        cli_blend(inputs, [*args, "--save-session", session], os.path.join(d, "first.bvh"))
        with open(session) as f:
            return json.load(f)

    def test_salsa_uniform_ratios_equal_the_cli(self):
        require(SALSA)
        a = kosei.analyse([kosei.load(p) for p in SALSA], names=SALSA, mirror=[1])
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "blend.bvh")
            summary = cli_blend(SALSA, ["--mirror", "1", "--stop-time", "0.8", "--stop-pose",
                                        "0.3", "--style", "0.6", "--style-gain", "1.5"], out)
            r = kosei.Ratios(stop_time=0.8, stop_pose=0.3, style=0.6, style_gain=1.5)
            blend = kosei.blend(a, r)
            self.assert_same_blend(blend, out, summary, SALSA)
            self.assertTrue(blend.contacts["cleanup"])
            self.assertGreater(blend.contacts["cleanup_strength"], 0.0)
            # synthesise() and its alias give that motion; analyze is analyse.
            self.assertIs(kosei.analyze, kosei.analyse)
            for f in (kosei.synthesise, kosei.synthesize):
                np.testing.assert_array_equal(f(a, r).rotations, blend.motion.rotations)

    def test_salsa_per_segment_ratios_equal_a_cli_session(self):
        require(SALSA)
        a = kosei.analyse([kosei.load(p) for p in SALSA], names=SALSA, mirror=[1])
        b = a.ratio_shape["body_segments"]
        self.assertGreaterEqual(b, 4)
        r = (kosei.Ratios(stop_time=0.7, stop_pose=[0.4, 0.6], style=0.5, contact_cleanup=False)
             .set("style", 1, 0.0).set("stop_pose", 2, [1.5, -0.5]).set("stop_time", 3, 0.95)
             .set("style", b - 1, [0.9, 0.1]))
        with tempfile.TemporaryDirectory() as d:
            session = self.analysis_and_session(SALSA, ["--mirror", "1"], d)
            blend_ratios = {"stop_time": entries([0.7, 1 - 0.7], b + 1),
                            "stop_pose": entries([0.4, 0.6], b + 1),
                            "style": entries([0.5, 0.5], b)}
            blend_ratios["style"][1] = [0.0, 1.0]
            blend_ratios["stop_pose"][2] = [1.5, -0.5]
            blend_ratios["stop_time"][3] = [0.95, 1 - 0.95]
            blend_ratios["style"][b - 1] = [0.9, 0.1]
            session["blend"] = {"style_gain": 1.0, "body": blend_ratios}
            session["contact_cleanup"] = False
            out = os.path.join(d, "blend.glb")
            summary = cli_blend([], [], out, session=session)
            blend = kosei.blend(a, r)
            self.assert_same_blend(blend, out, summary, SALSA)
            self.assertFalse(blend.contacts["cleanup"])
            self.assertEqual(blend.contacts["cleanup_strength"], 0.0)
            # The overrides matter: without them the blend is another motion.
            other = kosei.synthesise(a, kosei.Ratios(stop_time=0.7, stop_pose=[0.4, 0.6],
                                                     style=0.5, contact_cleanup=False))
            self.assertFalse(other.frame_count == blend.motion.frame_count and
                             np.array_equal(other.rotations, blend.motion.rotations))

    def test_wave_takes_equal_the_cli(self):
        require(WAVE[:2])
        pair = WAVE[:2]
        a = kosei.analyse([kosei.load(p) for p in pair], names=pair)
        b = a.ratio_shape["body_segments"]
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "equal.bvh")
            summary = cli_blend(pair, [], out)  # the equal blend, the default of both
            self.assert_same_blend(kosei.blend(a), out, summary, pair)

            session = self.analysis_and_session(pair, [], d)
            ratios = {"stop_time": entries([0.2, 0.8], b + 1),
                      "stop_pose": entries([0.5, 0.5], b + 1),
                      "style": entries([1.0, 0.0], b)}
            ratios["stop_time"][b] = [1.0, 0.0]
            ratios["style"][0] = [0.25, 0.75]
            session["blend"] = {"style_gain": 0.5, "body": ratios}
            out = os.path.join(d, "segments.bvh")
            summary = cli_blend([], [], out, session=session)
            r = (kosei.Ratios(stop_time=[0.2, 0.8], stop_pose=0.5, style=1.0, style_gain=0.5)
                 .set("stop_time", b, 1.0).set("style", 0, [0.25, 0.75]))
            self.assert_same_blend(kosei.blend(a, r), out, summary, pair)

    def test_per_part_limb_overrides_and_three_performers_equal_cli_sessions(self):
        require(WAVE)
        with tempfile.TemporaryDirectory() as d:
            # Per-part: a limb's list is addressed by its name, as the session's "limbs" are.
            pair = WAVE[:2]
            a = kosei.analyse([kosei.load(p) for p in pair], names=pair, per_part=True)
            limbs = a.ratio_shape["limb_segments"]
            self.assertEqual(len(limbs), 4)
            session = self.analysis_and_session(pair, ["--per-part"], d)
            blend_ratios = session["blend"]  # the CLI's equal blend, every list filled in
            blend_ratios["limbs"]["right_hand"]["style"][limbs[1] - 1] = [1.0, 0.0]
            blend_ratios["limbs"]["left_foot"]["stop_pose"][1] = [0.2, 0.8]
            out = os.path.join(d, "parts.bvh")
            summary = cli_blend([], [], out, session=session)
            r = (kosei.Ratios().set("style", limbs[1] - 1, 1.0, part="right_hand")
                 .set("stop_pose", 1, [0.2, 0.8], part="left_foot"))
            blend = kosei.blend(a, r)
            self.assert_same_blend(blend, out, summary, pair)
            # The overrides move the right hand's chain and the left foot's, and only those.
            equal = kosei.synthesise(a)
            moved = np.abs(equal.rotations - blend.motion.rotations).max(axis=(0, 2)) > 1e-12
            moved_names = {blend.motion.names[j] for j in np.flatnonzero(moved)}
            self.assertTrue({"LowerArm_R", "LowerLeg_L"} <= moved_names, moved_names)
            self.assertFalse({"LowerArm_L", "LowerLeg_R"} & moved_names, moved_names)
            with self.assertRaisesRegex(kosei.Error, "style: segment %d of the right hand's list "
                                        "does not exist" % limbs[1]):
                kosei.blend(a, kosei.Ratios().set("style", limbs[1], 0.5, part="right_hand"))

            # Three performers: one weight each.
            a3 = kosei.analyse([kosei.load(p) for p in WAVE], names=WAVE)
            b = a3.ratio_shape["body_segments"]
            session = self.analysis_and_session(WAVE, [], d)
            session["blend"] = {"style_gain": 1.0, "body": {
                "stop_time": entries([0.2, 0.3, 0.5], b + 1),
                "stop_pose": entries([0.6, 0.2, 0.2], b + 1),
                "style": entries([0.0, 0.0, 1.0], b)}}
            out = os.path.join(d, "three.bvh")
            summary = cli_blend([], [], out, session=session)
            r = kosei.Ratios(stop_time=[0.2, 0.3, 0.5], stop_pose=[0.6, 0.2, 0.2],
                             style=[0.0, 0.0, 1.0])
            self.assert_same_blend(kosei.blend(a3, r), out, summary, WAVE)
            with self.assertRaisesRegex(kosei.Error, "got 2"):
                kosei.blend(a3, kosei.Ratios(style=[0.5, 0.5]))

    def test_ratio_one_gives_back_the_performer(self):
        require(WAVE[:2])
        a = kosei.analyse([kosei.load(p) for p in WAVE[:2]])
        m = kosei.synthesise(a, kosei.Ratios(stop_time=1.0, stop_pose=1.0, style=1.0))
        first = kosei.load(WAVE[0])
        self.assertEqual(m.frame_count, first.frame_count)
        self.assertLess(rotation_distance(m.rotations, first.rotations).max(), 1e-9)

    def test_bad_ratios_raise_not_crash(self):
        require(WAVE[:2])
        a = kosei.analyse([kosei.load(p) for p in WAVE[:2]])
        b = a.ratio_shape["body_segments"]
        bad = [
            (kosei.Ratios().set("style", b, 0.5),
             "style: segment %d of the body does not exist, it has %d segments" % (b, b)),
            (kosei.Ratios().set("stop_pose", -1, 0.5), "boundary -1 of the body does not exist"),
            (kosei.Ratios(style=[0.2, 0.3, 0.5]),
             r"style needs one ratio \(performer 0's weight\) or 2 weights \(one per "
             r"performer\), got 3"),
            (kosei.Ratios().set("stop_time", 1, [1.0, 0.0, 0.0]),
             "stop time of boundary 1 of the body needs"),
            (kosei.Ratios(stop_time=float("nan")), "stop time: weight 0 is not a finite number"),
            (kosei.Ratios().set("style", 0, [float("inf"), 0.0]),
             "style of segment 0 of the body: weight 0 is not a finite number"),
            (kosei.Ratios(style_gain=float("nan")), "style gain is not a finite number"),
            (kosei.Ratios(stop_pose=5.0),
             r"body stop_pose 0: weight 5 is not a number in \[-1, 2\]"),
            (kosei.Ratios(style=[0.7, 0.7]), "body style 0: weights sum to 1.4, not 1"),
            (kosei.Ratios(style_gain=4.0), r"style gain 4 is not a number in \[0, 3\]"),
            (kosei.Ratios().set("style", 0, 0.5, part="left_hand"), "list 1 does not exist"),
        ]
        for ratios, message in bad:
            with self.subTest(message=message):
                with self.assertRaisesRegex(kosei.Error, message):
                    kosei.blend(a, ratios)
        with self.assertRaisesRegex(kosei.Error, "aspect must be stop_time, stop_pose or style"):
            kosei.Ratios().set("speed", 0, 0.5)
        with self.assertRaisesRegex(kosei.Error, "part must be body, left_hand"):
            kosei.Ratios().set("style", 0, 0.5, part="tail")
        with self.assertRaisesRegex(kosei.Error, "must be a number or a sequence"):
            kosei.Ratios(style="half")
        with self.assertRaises(TypeError):
            kosei.blend("not an analysis")


SMPL_FPS = 60.0
# Five arm movements, each 0.6 s of minimum-jerk motion between 0.5 s holds (seconds).
SMPL_MOVES = [(0.5 + 1.1 * i, 1.1 + 1.1 * i) for i in range(5)]
SMPL_JOINT = {n: j for j, n in enumerate(
    ["pelvis", "l_hip", "r_hip", "spine1", "l_knee", "r_knee", "spine2", "l_ankle", "r_ankle",
     "spine3", "l_foot", "r_foot", "neck", "l_collar", "r_collar", "head", "l_shoulder",
     "r_shoulder", "l_elbow", "r_elbow", "l_wrist", "r_wrist", "l_hand", "r_hand"])}


def min_jerk(u):
    u = np.clip(u, 0.0, 1.0)
    return u ** 3 * (10 - 15 * u + 6 * u ** 2)


def smpl_dance(delay=0.0, amplitude=1.0, frames=400):
    """Synthetic SMPL parameters: both arms and knees move in SMPL_MOVES (shifted by `delay`
    seconds, scaled by `amplitude`: a second dancer's timing and style), holding still between."""
    t = np.arange(frames) / SMPL_FPS
    progress = sum(min_jerk((t - a - delay) / (b - a)) for a, b in SMPL_MOVES)
    swing = amplitude * (1.0 - np.abs(progress % 2.0 - 1.0))  # 0, 1, 0, ... at the holds
    poses = np.zeros((frames, 24, 3))
    poses[:, SMPL_JOINT["l_shoulder"], 2] = 1.2 * swing       # raise the left arm
    poses[:, SMPL_JOINT["r_shoulder"], 2] = -1.0 * swing      # and the right
    poses[:, SMPL_JOINT["l_elbow"], 1] = 0.8 * swing
    poses[:, SMPL_JOINT["r_elbow"], 1] = -0.6 * swing
    poses[:, SMPL_JOINT["l_knee"], 0] = 0.5 * swing           # bend the knees
    poses[:, SMPL_JOINT["r_knee"], 0] = 0.4 * swing
    poses[:, SMPL_JOINT["l_hip"], 0] = -0.3 * swing
    trans = np.zeros((frames, 3))
    trans[:, 1] = 0.95 - 0.05 * swing
    return poses, trans


class SmplTest(unittest.TestCase):
    def test_builds_the_standard_skeleton_from_both_pose_shapes(self):
        poses, trans = smpl_dance()
        m = kosei.smpl_motion(poses, trans, SMPL_FPS)
        self.assertEqual(m.names, list(SMPL_JOINT))
        self.assertEqual((m.frame_count, m.joint_count), (len(poses), 24))
        self.assertEqual(m.parents[:4], [-1, 0, 0, 0])
        self.assertAlmostEqual(m.fps, SMPL_FPS)
        np.testing.assert_array_equal(m.offsets[SMPL_JOINT["l_knee"]],
                                      [0.04345142, -0.38646945, 0.008037])
        np.testing.assert_array_equal(m.root_translation, trans)
        flat = kosei.smpl_motion(poses.reshape(len(poses), 72), trans, SMPL_FPS)
        np.testing.assert_array_equal(flat.rotations, m.rotations)
        # Axis-angle (x, y, z) * angle becomes (sin(a/2) axis, cos(a/2)) in (x, y, z, w) order.
        f, j = 200, SMPL_JOINT["l_shoulder"]
        angle = poses[f, j, 2]
        np.testing.assert_allclose(m.rotations[f, j], [0, 0, np.sin(angle / 2), np.cos(angle / 2)],
                                   atol=1e-15)

    def test_save_load_round_trip_within_file_precision(self):
        poses, trans = smpl_dance()
        m = kosei.smpl_motion(poses, trans, SMPL_FPS)
        with tempfile.TemporaryDirectory() as d:
            # BVH: shortest round-trip numbers, so only the quaternion -> Euler -> quaternion
            # conversion rounds (1e-12); GLB: float32 (1e-6, its rounding of unit components).
            for ext, tol in ((".bvh", 1e-12), (".glb", 1e-6)):
                path = os.path.join(d, "smpl" + ext)
                m.save(path)
                back = kosei.load(path)
                # BVH nests joints, so it holds them in depth-first order (l_hip, l_knee, ...),
                # not SMPL's (l_hip, r_hip, spine1, ...): compare joint by name.
                order = [back.names.index(n) for n in m.names]
                self.assertEqual([back.names[j] for j in order], m.names, ext)
                self.assertEqual([m.names.index(back.names[back.parents[j]]) if j else -1
                                  for j in order], m.parents, ext)
                self.assertEqual(back.frame_count, m.frame_count, ext)
                # (The root's rest offset is not kept by glTF, whose root node rests where the
                # first frame puts it; the root's path is compared below.)
                np.testing.assert_allclose(back.offsets[order][1:], m.offsets[1:], rtol=0,
                                           atol=tol)
                np.testing.assert_allclose(back.root_translation, m.root_translation, rtol=0,
                                           atol=tol)
                self.assertLessEqual(
                    rotation_distance(back.rotations[:, order], m.rotations).max(), tol, ext)

    def test_mirror_swaps_sides_and_reflects_across_x(self):
        poses, trans = smpl_dance()
        trans[:, 0] = 0.3  # off the sagittal plane
        m = kosei.smpl_motion(poses, trans, SMPL_FPS)
        mm = m.mirrored()
        # SMPL's left is +X: the mirror is a reflection in the YZ plane, which maps a rotation
        # (x, y, z, w) to (x, -y, -z, w), and joint l_ takes r_'s reflected data.
        reflect = np.array([1.0, -1.0, -1.0, 1.0])
        for left in ("l_shoulder", "l_elbow", "l_knee", "l_hip"):
            l, r = SMPL_JOINT[left], SMPL_JOINT["r" + left[1:]]
            self.assertLess(rotation_distance(mm.rotations[:, l], m.rotations[:, r] * reflect)
                            .max(), 1e-12, left)
            np.testing.assert_allclose(mm.offsets[l], m.offsets[r] * [-1, 1, 1], atol=1e-15)
        np.testing.assert_allclose(mm.root_translation[:, 0], -0.3, atol=1e-15)
        twice = mm.mirrored()
        self.assertLess(rotation_distance(twice.rotations, m.rotations).max(), 1e-12)
        np.testing.assert_allclose(twice.root_translation, m.root_translation, atol=1e-15)

    def test_two_smpl_dancers_analyse_with_boundaries_in_the_holds(self):
        a = kosei.smpl_motion(*smpl_dance(), SMPL_FPS)
        b = kosei.smpl_motion(*smpl_dance(delay=0.15, amplitude=0.8), SMPL_FPS)
        result = kosei.analyse([a, b])
        self.assertEqual(result.warnings, [])
        # Each hold between two movements holds exactly one stop time of each dancer, 0.1 s of
        # slack either side, and no stop time falls in the middle of a movement.
        for k, delay in ((0, 0.0), (1, 0.15)):
            stops = result.stop_frames[k] / SMPL_FPS - delay
            self.assertEqual(stops[0], -delay)
            self.assertEqual(result.stop_frames[k][-1], a.frame_count - 1)
            for (_, end), (start, _) in zip(SMPL_MOVES, SMPL_MOVES[1:]):
                inside = [t for t in stops if end - 0.1 <= t <= start + 0.1]
                self.assertEqual(len(inside), 1, "dancer %d, hold %.1f-%.1f s: %s"
                                 % (k, end, start, stops))
            for t in stops[1:-1]:
                moving = [m for m in SMPL_MOVES if m[0] + 0.1 < t < m[1] - 0.1]
                self.assertEqual(moving, [], "dancer %d stops at %.2f s" % (k, t))
        # And they blend: the equal blend is an SMPL motion again.
        blend = kosei.synthesise(result, kosei.Ratios())
        self.assertEqual(blend.names, a.names)

    def test_bad_smpl_input_raises(self):
        poses, trans = smpl_dance(frames=30)
        with self.assertRaisesRegex(kosei.Error, r"poses must have shape \(frames, 72\) or "
                                    r"\(frames, 24, 3\), got \(30, 24, 2\)"):
            kosei.smpl_motion(poses[:, :, :2], trans, 30.0)
        with self.assertRaisesRegex(kosei.Error,
                                    r"trans must have shape \(frames, 3\), got \(30,\)"):
            kosei.smpl_motion(poses, trans[:, 0], 30.0)
        with self.assertRaisesRegex(kosei.Error, "poses have 30 frames, trans 29"):
            kosei.smpl_motion(poses, trans[:29], 30.0)
        with self.assertRaisesRegex(kosei.Error, "must hold 72 numbers .* got 0 numbers"):
            kosei.smpl_motion(poses[:0], trans[:0], 30.0)
        bad = poses.copy()
        bad[4, 10, 1] = np.nan
        with self.assertRaisesRegex(kosei.Error,
                                    r"poses frame 4, joint 10 \(l_foot\) is not finite"):
            kosei.smpl_motion(bad, trans, 30.0)
        bad = trans.copy()
        bad[7, 2] = np.inf
        with self.assertRaisesRegex(kosei.Error, "trans frame 7 is not finite"):
            kosei.smpl_motion(poses, bad, 30.0)
        with self.assertRaisesRegex(kosei.Error, "fps must be a finite number > 0, got -1"):
            kosei.smpl_motion(poses, trans, -1.0)


if __name__ == "__main__":
    unittest.main()
