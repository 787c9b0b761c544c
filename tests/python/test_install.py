"""`cmake --install` of the module into a fresh prefix, then kosei imported from there alone.

Run by ctest (tests/CMakeLists.txt) with KOSEI_BUILD_DIR the build, KOSEI_CMAKE the cmake that
configured it and KOSEI_PYTHON_INSTALL_DIR the install folder relative to the prefix; the build
folder's own module is not on the path.
"""
import os
import subprocess
import sys
import tempfile
import unittest

BUILD = os.environ["KOSEI_BUILD_DIR"]
CMAKE = os.environ.get("KOSEI_CMAKE", "cmake")
SITE = os.environ["KOSEI_PYTHON_INSTALL_DIR"]

# Imports kosei and kosei_dask, prints where from, and uses kosei (an SMPL motion written and
# read back).
PROBE = """
import os, sys, numpy as np, kosei, kosei_dask
print(os.path.realpath(kosei.__file__))
print(os.path.realpath(kosei_dask.__file__))
m = kosei.smpl_motion(np.zeros((3, 72)), np.zeros((3, 3)), 30.0)
path = os.path.join(sys.argv[1], "probe.bvh")
m.save(path)
assert kosei.load(path).frame_count == 3
"""


class InstallTest(unittest.TestCase):
    def test_installed_module_imports_from_the_prefix(self):
        with tempfile.TemporaryDirectory() as prefix:
            subprocess.run([CMAKE, "--install", BUILD, "--prefix", prefix, "--component",
                            "python"], check=True, capture_output=True)
            site = os.path.join(prefix, SITE)
            installed = sorted(n for n in os.listdir(site) if n.startswith("kosei"))
            self.assertEqual(len(installed), 2, installed)
            self.assertTrue(installed[0].startswith("kosei."), installed)  # the extension
            self.assertEqual(installed[1], "kosei_dask.py")
            env = dict(os.environ, PYTHONPATH=site, PYTHONDONTWRITEBYTECODE="1")
            done = subprocess.run([sys.executable, "-c", PROBE, prefix], cwd=prefix, env=env,
                                  check=True, capture_output=True, text=True)
            where = done.stdout.split()
            self.assertEqual(where, [os.path.realpath(os.path.join(site, n)) for n in installed])


if __name__ == "__main__":
    unittest.main()
