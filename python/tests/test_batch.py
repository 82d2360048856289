"""python3 -m ovoid.batch on a LocalCluster of 2 worker processes: one line per report, in input
order (a folder's files sorted in its place), each equal to ovoid.check's report of the file, a
missing file an error line while the others still run, exit status 2 for it.
Skipped (77) where Debian's python3-distributed is not installed.
"""
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

try:
    import distributed  # noqa: F401
except ImportError:
    print("python3-distributed is not installed: skipped")
    sys.exit(77)

import ovoid
from ovoid.batch import expand

SOURCE = os.environ["OVOID_SOURCE_DIR"]
CLIPS = os.path.join(SOURCE, "assets", "clips")


def without_seconds(report):
    report = json.loads(json.dumps(report))
    report.get("stats", {}).pop("seconds", None)
    return report


class Batch(unittest.TestCase):
    def test_local_cluster_lines_are_the_reports_in_input_order(self):
        clap = os.path.join(CLIPS, "demo_clap.bvh")
        with tempfile.TemporaryDirectory() as d:
            missing = os.path.join(d, "missing.bvh")
            out = os.path.join(d, "out.jsonl")
            inputs = [clap, missing, os.path.join(CLIPS, "demo_walk.json"), CLIPS]
            run = subprocess.run([sys.executable, "-m", "ovoid.batch", *inputs, "--scheduler",
                                  "local", "--workers", "2", "--json-lines", out,
                                  "--frames", "0:30"],
                                 capture_output=True, text=True, timeout=100)
            self.assertEqual(run.returncode, 2, run.stderr)
            with open(out) as f:
                text = f.read()
            lines = [json.loads(line) for line in text.splitlines()]
        files = expand(inputs)
        self.assertEqual(files[:3], inputs[:3])
        self.assertGreater(len(files), 6)  # the folder was searched
        self.assertEqual([line["file"] for line in lines], files)
        errors = 0
        for path, line in zip(files, lines):
            try:
                expected = ovoid.check(path, frames="0:30")
            except ovoid.Error as e:  # the missing file, and any file that is no clip or scene
                errors += 1
                self.assertEqual(line, {"file": path, "error": str(e)})
                continue
            self.assertEqual(without_seconds(line), without_seconds(expected), path)
        self.assertLess(errors, len(files) // 2)
        # The same bytes as `ovoid check --json-lines` (up to stats.seconds, the run time).
        with tempfile.TemporaryDirectory() as d:
            cli_out = os.path.join(d, "cli.jsonl")
            cli = subprocess.run([os.environ["OVOID_EXE"], "check", *inputs, "--json-lines",
                                  cli_out, "--frames", "0:30", "--jobs", "2"],
                                 capture_output=True, text=True, timeout=100)
            self.assertEqual(cli.returncode, 2, cli.stderr)
            with open(cli_out) as f:
                cli_text = f.read()
        seconds = re.compile(r'"seconds":[-+0-9.eE]+')
        self.assertEqual(seconds.sub("T", text), seconds.sub("T", cli_text))

if __name__ == "__main__":
    unittest.main()
