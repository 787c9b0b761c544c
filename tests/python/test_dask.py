"""kosei_dask.run_manifest on a two-worker LocalCluster against a single-process kosei-cli batch.

Run by ctest (tests/CMakeLists.txt, test python_dask) with PYTHONPATH at build/python, KOSEI_CLI
the CLI and KOSEI_SHARED_DATA_DIR the shared data. Without dask.distributed (Debian
python3-distributed) or the shared data it exits 77, which ctest counts as skipped; with CI=true
either is a failure.
"""
import filecmp
import glob
import json
import os
import subprocess
import tempfile
import unittest

import support

DATA = os.environ.get("KOSEI_SHARED_DATA_DIR", "../shared/data")
CLI = os.environ.get("KOSEI_CLI", "build/cli/kosei-cli")
BANDAI = os.path.join(DATA, "bandai-styles")
WALKS = sorted(glob.glob(os.path.join(BANDAI, "dataset-2_walk_*.bvh")))
WAVES = [os.path.join(BANDAI, "wave-both-hands", "dataset-2_wave-both-hands_normal_0%d.bvh" % i)
         for i in (20, 21, 22)]


def skip_or_fail(reason):
    support.skip_or_fail("python_dask", reason)


try:
    from dask.distributed import Client, LocalCluster
except ImportError as e:
    skip_or_fail("dask.distributed is not installed (Debian python3-distributed): %s" % e)
if len(WALKS) != 3 or not all(os.path.exists(p) for p in WAVES):
    skip_or_fail("missing shared data under " + BANDAI)

import kosei_dask  # noqa: E402  (after the checks above)


def read_lines(path):
    with open(path) as f:
        return f.read().splitlines()


def write_manifest(folder):
    """Every pair of the three walks, every pair of three wave takes and one task whose second
    input does not exist (7 tasks, the missing one in the middle)."""
    walks, waves = os.path.join(folder, "walks.jsonl"), os.path.join(folder, "waves.jsonl")
    subprocess.run([CLI, "manifest", "pairs", *WALKS, "-o", walks], check=True,
                   capture_output=True)
    subprocess.run([CLI, "manifest", "pairs", *WAVES, "-o", waves, "--", "--segments", "6"],
                   check=True, capture_output=True)
    missing = json.dumps({"id": "walk--missing", "command": "analyse",
                          "inputs": [WALKS[0], os.path.join(folder, "no-such-take.bvh")],
                          "args": []})
    lines = read_lines(walks) + [missing] + read_lines(waves)
    manifest = os.path.join(folder, "corpus.jsonl")
    with open(manifest, "w") as f:
        f.write("\n".join(lines) + "\n\n")  # a blank line at the end is not a task
    return manifest


def outputs(outdir):
    """{id: analysis.json mtime in ns} of every task folder with an analysis."""
    return {os.path.basename(os.path.dirname(p)): os.stat(p).st_mtime_ns
            for p in glob.glob(os.path.join(outdir, "*", "analysis.json"))}


class DaskTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.manifest = write_manifest(cls.tmp.name)
        cls.tasks = kosei_dask.read_manifest(cls.manifest)
        # The single-process reference run (exit 1: one task fails).
        cls.single = os.path.join(cls.tmp.name, "single")
        done = subprocess.run([CLI, "batch", cls.manifest, "-o", cls.single],
                              capture_output=True, text=True)
        assert done.returncode == 1, done.stderr
        cls.dask_out = os.path.join(cls.tmp.name, "dask")
        cls.cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
        cls.client = Client(cls.cluster)
        cls.client.wait_for_workers(2)
        cls.first = kosei_dask.run_manifest(cls.manifest, cls.dask_out, cls.client, CLI)
        cls.first_outputs = outputs(cls.dask_out)
        cls.second = kosei_dask.run_manifest(cls.manifest, cls.dask_out, cls.client, CLI)

    @classmethod
    def tearDownClass(cls):
        cls.client.close()
        cls.cluster.close()
        cls.tmp.cleanup()
        assert cls.cluster.status.name == "closed", cls.cluster.status

    def test_manifest_has_seven_tasks_in_order(self):
        self.assertEqual([t.index for t in self.tasks], list(range(7)))
        self.assertEqual(self.tasks[3].id, "walk--missing")
        self.assertEqual([r.id for r in self.first], [t.id for t in self.tasks])
        self.assertEqual([r.index for r in self.first], list(range(7)))

    def test_results_equal_the_single_process_batch_byte_for_byte(self):
        ok = [r for r in self.first if r.id != "walk--missing"]
        self.assertEqual(len(ok), 6)
        for r in ok:
            self.assertEqual((r.run, r.status, r.error, r.returncode), ("done", "ok", "", 0),
                             r)
            a = os.path.join(self.dask_out, r.id, "analysis.json")
            b = os.path.join(self.single, r.id, "analysis.json")
            self.assertTrue(filecmp.cmp(a, b, shallow=False), r.id)
            self.assertEqual(r.record["status"], "ok")
            self.assertEqual(r.record["id"], r.id)
            self.assertGreater(r.record["figures"]["segment_count"], 0)
            self.assertGreater(r.wall_s, 0.0)

    def test_both_workers_ran_tasks(self):
        self.assertEqual(len({r.worker for r in self.first}), 2)

    def test_missing_file_fails_its_task_alone(self):
        r = self.first[3]
        self.assertEqual((r.run, r.status, r.returncode), ("failed", "failed", 1))
        self.assertIn("no-such-take.bvh", r.error)
        with open(os.path.join(self.single, r.id, "task.json")) as f:
            self.assertEqual(r.error, json.load(f)["error"])
        self.assertFalse(os.path.exists(os.path.join(self.dask_out, r.id, "analysis.json")))

    def test_rerun_skips_finished_tasks_and_retries_the_failed_one(self):
        runs = [r.run for r in self.second]
        self.assertEqual(runs, ["skipped"] * 3 + ["failed"] + ["skipped"] * 3)
        self.assertEqual(outputs(self.dask_out), self.first_outputs)  # nothing rewritten
        self.assertEqual([r.status for r in self.second], [r.status for r in self.first])

    def test_selected_indices_and_bad_index(self):
        again = kosei_dask.run_manifest(self.manifest, self.dask_out, self.client, CLI,
                                        indices=[5])
        self.assertEqual([(r.index, r.run) for r in again], [(5, "skipped")])
        with self.assertRaises(IndexError):
            kosei_dask.run_manifest(self.manifest, self.dask_out, self.client, CLI, indices=[7])

    def test_a_manifest_kosei_cli_refuses_fails_every_task_without_a_record(self):
        bad = os.path.join(self.tmp.name, "duplicate.jsonl")
        line = read_lines(self.manifest)[0]
        with open(bad, "w") as f:
            f.write(line + "\n" + line + "\n")  # the same id twice: kosei-cli refuses the whole manifest
        results = kosei_dask.run_manifest(bad, os.path.join(self.tmp.name, "dup"), self.client,
                                          CLI)
        self.assertEqual([(r.run, r.status) for r in results], [("failed", "no record")] * 2)
        self.assertIn("duplicate.jsonl:2", results[1].error)

    def test_shards_equal_the_single_process_batch_and_skip_when_run_again(self):
        out = os.path.join(self.tmp.name, "shards")
        first = kosei_dask.run_manifest(self.manifest, out, self.client, CLI, shards=3)
        self.assertEqual([r.index for r in first], list(range(7)))
        self.assertEqual([r.run for r in first], ["done"] * 3 + ["failed"] + ["done"] * 3)
        self.assertIn("no-such-take.bvh", first[3].error)
        for r in first:
            if r.run == "done":
                self.assertTrue(filecmp.cmp(os.path.join(out, r.id, "analysis.json"),
                                            os.path.join(self.single, r.id, "analysis.json"),
                                            shallow=False), r.id)
        before = outputs(out)
        again = kosei_dask.run_manifest(self.manifest, out, self.client, CLI, shards=3)
        self.assertEqual([r.run for r in again], ["skipped"] * 3 + ["failed"] + ["skipped"] * 3)
        self.assertEqual(outputs(out), before)
        with self.assertRaises(ValueError):
            kosei_dask.run_manifest(self.manifest, out, self.client, CLI, shards=2, indices=[0])
        with self.assertRaises(ValueError):
            kosei_dask.run_manifest(self.manifest, out, self.client, CLI, shards=0)

    def test_a_missing_kosei_cli_raises(self):
        with self.assertRaises(FileNotFoundError):
            kosei_dask.run_manifest(self.manifest, self.dask_out, self.client,
                                    os.path.join(self.tmp.name, "no-kosei-cli"), indices=[0])


class ManifestReadingTest(unittest.TestCase):
    def test_bad_lines_name_file_and_line(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "m.jsonl")
            with open(path, "w") as f:
                f.write('{"id": "a"}\n   \n{"id": 3}\n')
            with self.assertRaisesRegex(ValueError, "m.jsonl:3: "):
                kosei_dask.read_manifest(path)
            with open(path, "w") as f:
                f.write('{"id": "a"}\n\n{"id": "b"}\n')
            self.assertEqual(kosei_dask.read_manifest(path),
                             [kosei_dask.ManifestTask(0, "a", 1),
                              kosei_dask.ManifestTask(1, "b", 3)])


if __name__ == "__main__":
    unittest.main(verbosity=2)
