"""ovoid.check(path, **options) is the report `ovoid check PATH --json -` prints, value for value.

Every shipped clip and scene (assets/clips), and the real clips of ../shared/data where it is
present, checked both ways: the parsed documents must be equal except "stats.seconds", the one
value that varies by run (anim/report.h). Errors are ovoid.Error with the message the CLI prints
after "ovoid check: error: ".
"""
import glob
import json
import os
import re
import subprocess
import tempfile
import unittest

import ovoid

OVOID_EXE = os.environ["OVOID_EXE"]
SOURCE = os.environ["OVOID_SOURCE_DIR"]
SHARED = os.environ.get("OVOID_SHARED_DATA", os.path.join(SOURCE, "..", "shared", "data"))


def without_seconds(doc):
    doc = json.loads(json.dumps(doc))
    for report in doc.get("animations", [doc]):
        report.get("stats", {}).pop("seconds", None)
    return doc


def cli_check(path, *options):
    out = subprocess.run([OVOID_EXE, "check", path, "--json", "-", *options], capture_output=True,
                         text=True)
    return out.returncode, out.stdout, out.stderr


class Check(unittest.TestCase):
    def assert_same_report(self, path, cli_options=(), **options):
        code, stdout, stderr = cli_check(path, *cli_options)
        self.assertIn(code, (0, 1), stderr)
        expected = json.loads(stdout)
        got = ovoid.check(path, **options)
        self.assertEqual(without_seconds(got), without_seconds(expected), path)
        # The CLI's formatting of the same document gives the same bytes (up to the seconds).
        self.assertEqual(json.dumps(without_seconds(got), indent=2),
                         json.dumps(without_seconds(expected), indent=2))
        return got

    def test_shipped_clips_and_scenes(self):
        paths = sorted(glob.glob(os.path.join(SOURCE, "assets", "clips", "demo_*.bvh")) +
                       glob.glob(os.path.join(SOURCE, "assets", "clips", "demo_*.json")))
        paths = [p for p in paths if not p.endswith("demo_expected.json")]
        self.assertGreaterEqual(len(paths), 6)
        collided = 0
        for path in paths:
            report = self.assert_same_report(path)
            collided += bool(report.get("collisions"))
        self.assertGreater(collided, 0)  # the set holds collisions, not only clean clips

    def test_options_are_the_cli_options(self):
        path = os.path.join(SOURCE, "assets", "clips", "demo_clap.bvh")
        report = self.assert_same_report(path, ("--frames", "3:20", "--tolerance", "0.5",
                                                "--clearance", "2"),
                                         frames="3:20", tolerance=0.5, clearance=2)
        self.assertEqual((report["first_frame"], report["last_frame"]), (3, 20))
        self.assertEqual(ovoid.check(path, frames=(3, 20), tolerance=0.5, clearance=2)["frames"],
                         report["frames"])
        self.assert_same_report(path, ("--fps", "12"), fps=12)

    def test_check_lines_are_the_cli_json_lines_byte_for_byte(self):
        paths = sorted(glob.glob(os.path.join(SOURCE, "assets", "clips", "demo_*.bvh")))
        robot = os.path.join(SHARED, "robot_expressive.glb")  # 14 animations: 14 lines
        if os.path.exists(robot):
            paths.append(robot)
        seconds = re.compile(r'"seconds":[-+0-9.eE]+')  # stats.seconds, the run time
        for path in paths:
            out = subprocess.run([OVOID_EXE, "check", path, "--json-lines", "-", "--frames",
                                  "0:5"], capture_output=True)
            self.assertIn(out.returncode, (0, 1), out.stderr)
            cli = out.stdout.decode("utf-8").splitlines()
            got = ovoid.check_lines(path, frames="0:5")
            self.assertEqual(len(got), len(cli), path)
            self.assertEqual([seconds.sub("T", line) for line in got],
                             [seconds.sub("T", line) for line in cli], path)

    def test_shared_clips(self):
        clips = sorted(glob.glob(os.path.join(SHARED, "*.bvh")))
        if not clips:
            self.skipTest("no shared data in " + SHARED)
        for path in clips[:4]:
            self.assert_same_report(path, ("--frames", "0:60", "--proxies"), frames="0:60",
                                    proxies=True)

    def test_a_bad_file_is_ovoid_error_with_the_cli_message(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.bvh")
            with open(bad, "w") as f:
                f.write("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 zero\n")
            code, _, stderr = cli_check(bad)
            self.assertEqual(code, 2)
            with self.assertRaises(ovoid.Error) as caught:
                ovoid.check(bad)
            message = str(caught.exception)
            self.assertIn("bad.bvh", message)
            self.assertEqual(stderr.strip(), "ovoid check: error: " + message)
            with self.assertRaises(ovoid.Error):
                ovoid.check(os.path.join(d, "missing.bvh"))

    def test_bad_options_raise(self):
        path = os.path.join(SOURCE, "assets", "clips", "demo_clap.bvh")
        for options in ({"frames": "5:2"}, {"fps": 0}, {"tolerance": -1}, {"colour": 1}):
            with self.assertRaises(ovoid.Error, msg=str(options)):
                ovoid.check(path, **options)


if __name__ == "__main__":
    unittest.main()
