"""ovoid.classify, classify_pair, contact, fit and Ellipsoid against the C++ answers.

classify on numpy arrays must give, row for row, the words `ovoid classify FILE.csv` prints for the
same numbers (written with repr, so the CSV holds exactly the doubles of the arrays); errors are
ovoid.Error carrying ovoid's message. Run by /usr/bin/python3 from ctest with PYTHONPATH set to
the build tree's python/ folder and OVOID_EXE to the `ovoid` binary.
"""
import os
import subprocess
import tempfile
import threading
import unittest

import numpy as np

import ovoid

OVOID_EXE = os.environ["OVOID_EXE"]
PAIRS_CSV = os.environ["OVOID_PAIRS_CSV"]


def read_pairs(path):
    with open(path) as f:
        rows = [line for line in f if line.strip() and not line.startswith("#")]
    data = np.array([[float(x) for x in line.split(",")] for line in rows[1:]])
    return data[:, :10], data[:, 10:]


def cli_classify(a, b):
    header = "ax,ay,az,aqw,aqx,aqy,aqz,ara,arb,arc,bx,by,bz,bqw,bqx,bqy,bqz,bra,brb,brc\n"
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
        f.write(header)
        for ra, rb in zip(a, b):
            f.write(",".join(repr(float(x)) for x in list(ra) + list(rb)) + "\n")
        path = f.name
    try:
        out = subprocess.run([OVOID_EXE, "classify", path], capture_output=True, text=True,
                             check=True)
    finally:
        os.unlink(path)
    return out.stdout.split()


def random_pairs(seed, n):
    """The thesis's generic pairs (semi-axes in [0.5, 3], centres in a 4.5 cube), unit and
    non-unit quaternions."""
    rng = np.random.default_rng(seed)
    def ellipsoids():
        c = rng.uniform(0, 4.5, (n, 3))
        q = rng.normal(size=(n, 4)) * rng.uniform(0.5, 2, (n, 1))
        r = rng.uniform(0.5, 3, (n, 3))
        return np.hstack([c, q, r])
    return ellipsoids(), ellipsoids()


class Classify(unittest.TestCase):
    def test_demo_pairs_are_the_cli_answers_and_the_oracle_labels(self):
        a, b = read_pairs(PAIRS_CSV)
        words = ovoid.classify(a, b)
        self.assertEqual(words, cli_classify(a, b))
        with open(PAIRS_CSV.replace(".csv", ".expected")) as f:
            expected = f.read().split()
        self.assertEqual(words, expected)
        # All three answers occur: the set means something.
        self.assertEqual(set(words), {"separated", "touching", "overlapping"})

    def test_random_pairs_are_the_cli_answers(self):
        a, b = random_pairs(15001, 3000)
        words = ovoid.classify(a, b)
        self.assertEqual(words, cli_classify(a, b))
        share = words.count("separated") / len(words)
        self.assertTrue(0.2 < share < 0.8, share)

    def test_classify_pair_agrees_with_the_arrays(self):
        a, b = random_pairs(15002, 200)
        words = ovoid.classify(a, b)
        for i in range(len(words)):
            ea = ovoid.Ellipsoid(a[i, :3], a[i, 3:7], a[i, 7:])
            eb = ovoid.Ellipsoid(b[i, :3], b[i, 3:7], b[i, 7:])
            self.assertEqual(ovoid.classify_pair(ea, eb), words[i])

    def test_classify_from_threads_gives_the_same_answers(self):
        # The GIL is released around the C++ work: threads run it side by side.
        a, b = random_pairs(15003, 20000)
        expected = ovoid.classify(a, b)
        results = [None] * 4
        def work(k):
            results[k] = ovoid.classify(a, b)
        threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        for r in results:
            self.assertEqual(r, expected)

    def test_lists_are_converted(self):
        a, b = read_pairs(PAIRS_CSV)
        self.assertEqual(ovoid.classify(a.tolist(), b.tolist()), ovoid.classify(a, b))

    def test_bad_rows_raise_ovoid_error_naming_the_row(self):
        a, b = random_pairs(15004, 5)
        b[3, 8] = -1.0
        with self.assertRaises(ovoid.Error) as caught:
            ovoid.classify(a, b)
        self.assertIn("b row 3", str(caught.exception))
        self.assertIn("semi-ax", str(caught.exception))
        with self.assertRaises(ovoid.Error) as caught:
            ovoid.classify(a[:, :9], b)
        self.assertIn("(n, 10)", str(caught.exception))
        with self.assertRaises(ovoid.Error):
            ovoid.classify(a[:4], b)
        self.assertTrue(issubclass(ovoid.Error, ValueError))


class ContactFitEllipsoid(unittest.TestCase):
    def test_contact_of_two_spheres_is_analytic(self):
        # Unit spheres 3 apart: they touch when scaled by s = 1.5; the depth estimate is exact
        # for spheres, r_A + r_B - d = -1 (a gap).
        a = ovoid.Ellipsoid([0, 0, 0], [1, 0, 0, 0], [1, 1, 1])
        b = ovoid.Ellipsoid([3, 0, 0], [1, 0, 0, 0], [1, 1, 1])
        c = ovoid.contact(a, b)
        self.assertAlmostEqual(c["scale"], 1.5, places=12)
        self.assertAlmostEqual(c["depth"], -1.0, places=12)
        np.testing.assert_allclose(c["normal"], [1, 0, 0], atol=1e-12)
        np.testing.assert_allclose(c["point"], [1.5, 0, 0], atol=1e-12)
        self.assertTrue(c["converged"])

    def test_fit_holds_every_point(self):
        rng = np.random.default_rng(15005)
        points = rng.normal(size=(500, 3)) * [3.0, 1.0, 0.5]
        for method in ("mvee", "covariance-vertices"):
            f = ovoid.fit(points, method=method)
            w, x, y, z = f["rotation"]
            n = w * w + x * x + y * y + z * z
            r = np.array([[w*w + x*x - y*y - z*z, 2*(x*y - w*z), 2*(x*z + w*y)],
                          [2*(x*y + w*z), w*w - x*x + y*y - z*z, 2*(y*z - w*x)],
                          [2*(x*z - w*y), 2*(y*z + w*x), w*w - x*x - y*y + z*z]]) / n
            local = (points - f["center"]) @ r / f["radii"]
            self.assertLessEqual(np.max(np.sum(local * local, axis=1)), 1 + 1e-9)
            self.assertGreaterEqual(f["radii"][0], f["radii"][1])
            self.assertAlmostEqual(f["volume"], 4 / 3 * np.pi * np.prod(f["radii"]), places=9)
        with self.assertRaises(ovoid.Error):
            ovoid.fit(points, method="nonsense")

    def test_ellipsoid_rejects_bad_values_with_ovoids_message(self):
        with self.assertRaises(ovoid.Error) as caught:
            ovoid.Ellipsoid([0, 0, 0], [0, 0, 0, 0], [1, 1, 1])
        self.assertIn("quaternion", str(caught.exception))
        e = ovoid.Ellipsoid([1, 2, 3], [2, 0, 0, 0], [3, 2, 1])
        np.testing.assert_array_equal(e.center, [1, 2, 3])
        np.testing.assert_array_equal(e.rotation, [2, 0, 0, 0])
        self.assertAlmostEqual(e.volume, 4 / 3 * np.pi * 6, places=12)


if __name__ == "__main__":
    unittest.main()
