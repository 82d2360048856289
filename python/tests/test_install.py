"""`cmake --install` puts an importable ovoid package under <prefix>/OVOID_PYTHON_INSTALL_DIR: it
imports from there (not from the build tree) and classifies."""
import os
import subprocess
import sys
import tempfile
import unittest


class Install(unittest.TestCase):
    def test_the_installed_package_imports_and_classifies(self):
        with tempfile.TemporaryDirectory() as prefix:
            subprocess.run(["cmake", "--install", os.environ["OVOID_BUILD_DIR"], "--prefix", prefix],
                           check=True, capture_output=True)
            site = os.path.join(prefix, os.environ["OVOID_PYTHON_INSTALL_DIR"])
            code = ("import numpy as np, ovoid; print(ovoid.__file__); "
                    "print(ovoid.classify(np.array([[0, 0, 0, 1, 0, 0, 0, 1, 1, 1.0]]), "
                    "np.array([[3, 0, 0, 1, 0, 0, 0, 1, 1, 1.0]]))[0])")
            env = dict(os.environ, PYTHONPATH=site)
            out = subprocess.run([sys.executable, "-c", code], env=env, cwd=prefix, check=True,
                                 capture_output=True, text=True).stdout.split()
            self.assertTrue(out[0].startswith(site), out)
            self.assertEqual(out[1], "separated")


if __name__ == "__main__":
    unittest.main()
