#!/usr/bin/env python3
"""The review page of `ovoid check --html DIR` in a real browser (headless Chromium).

Checks, on the shipped arm-swing clip (a collision and contacts) and the clean walk (none):
- the page loads from the file system with no console error and no failed request;
- the pairs table (tr.pair rows of the DOM Chromium builds) equals the JSON report's pairs, in
  order (collisions, then contacts), names and kind;
- every <img> has loaded in the browser (complete, naturalWidth > 0, read by a check script added
  to a copy of the page) and its file decodes as a PNG of the size the page states;
- the screenshot is not blank (many distinct colours, red among them).
Exit 77 (skipped) with a message when chromium is not installed (Debian: chromium).
Usage: report_page_test.py OVOID_EXE SOURCE_DIR WORK_DIR
"""
import html.parser
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib

SKIP = 77


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


def read_png(path):
    """(width, height, rows of RGB(A) bytes) of an 8-bit RGB or RGBA, non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path + ": not a PNG"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", chunk)
        elif kind == b"IDAT":
            idat += chunk
        pos += 12 + length
    width, height, depth, color, _, _, interlace = header
    assert depth == 8 and color in (2, 6) and interlace == 0, path + ": unsupported PNG"
    channels = 3 if color == 2 else 4
    raw, stride = zlib.decompress(idat), width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        previous = line
    return width, height, channels, rows


class Dom(html.parser.HTMLParser):
    """The pair rows, the images and the body's attributes of a dumped DOM."""

    def __init__(self):
        super().__init__()
        self.rows, self.images, self.body = [], [], {}
        self._row = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "tr" and "pair" in a.get("class", "").split():
            kind = "collision" if "collision" in a["class"].split() else "contact"
            self.rows.append((a.get("data-a"), a.get("data-b"), kind))
        elif tag == "img":
            self.images.append(a)
        elif tag == "body":
            self.body = a


CHECK_SCRIPT = """<script>
window.addEventListener('load', function () {
  var images = Array.prototype.slice.call(document.images);
  var ok = images.filter(function (i) { return i.complete && i.naturalWidth > 0; });
  document.body.setAttribute('data-images', String(images.length));
  document.body.setAttribute('data-images-loaded', String(ok.length));
});
</script>"""


def browse(browser, args, work):
    command = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
               "--allow-file-access-from-files", "--enable-logging=stderr", "--v=0",
               "--user-data-dir=" + os.path.join(work, "chromium-profile")] + args
    return subprocess.run(command, capture_output=True, text=True, timeout=120)


def check_page(ovoid, browser, clip, work, name):
    out = os.path.join(work, name)
    shutil.rmtree(out, ignore_errors=True)
    report = os.path.join(work, name + ".json")
    run = subprocess.run([ovoid, "check", clip, "--html", out, "--json", report],
                         capture_output=True, text=True)
    assert run.returncode in (0, 1), run.stderr
    with open(report) as f:
        doc = json.load(f)
    index = os.path.join(out, "index.html")
    assert index in run.stderr, "the page's path is not printed: " + run.stderr

    # The DOM as Chromium built it, from a copy of the page with the image check added.
    with open(index) as f:
        page = f.read()
    checked = os.path.join(out, "checked.html")
    with open(checked, "w") as f:
        f.write(page.replace("</body>", CHECK_SCRIPT + "</body>"))
    dumped = browse(browser, ["--dump-dom", "file://" + checked], work)
    assert dumped.returncode == 0, dumped.stderr
    dom = Dom()
    dom.feed(dumped.stdout)
    errors = [line for line in dumped.stderr.splitlines()
              if "CONSOLE" in line or "Failed to load" in line or "ERR_FILE_NOT_FOUND" in line]
    assert not errors, "console errors: " + "\n".join(errors)

    expected = [(p["a"], p["b"], "collision") for p in doc["collisions"]] + \
               [(p["a"], p["b"], "contact") for p in doc["contacts"]]
    assert dom.rows == expected, "table rows %r != JSON pairs %r" % (dom.rows, expected)
    assert dom.body.get("data-images") == str(len(dom.images)), dom.body
    assert dom.body.get("data-images-loaded") == str(len(dom.images)), \
        "images not loaded in the browser: %r" % dom.body
    for img in dom.images:
        width, height, _, _ = read_png(os.path.join(out, img["src"]))
        assert (str(width), str(height)) == (img["width"], img["height"]), img
    if expected:
        assert dom.images, "no picture for a reported pair"

    shot = os.path.join(work, name + "-screenshot.png")
    taken = browse(browser, ["--screenshot=" + shot, "--window-size=1200,1600",
                             "--hide-scrollbars", "file://" + index], work)
    assert taken.returncode == 0 and os.path.exists(shot), taken.stderr
    width, height, channels, rows = read_png(shot)
    colours = set()
    red = 0
    for row in rows[::4]:
        for x in range(0, width * channels, channels * 4):
            px = row[x:x + 3]
            colours.add(px)
            red += px[0] > 180 and px[1] < 80 and px[2] < 80
    assert len(colours) > 50, "screenshot looks blank (%d colours)" % len(colours)
    if doc["collisions"]:
        assert red > 0, "no red in the screenshot of a page with a collision"
    print("%s: %d pairs, %d images, screenshot %dx%d with %d colours" %
          (name, len(expected), len(dom.images), width, height, len(colours)))


def main():
    ovoid, source, work = sys.argv[1:4]
    browser = chromium()
    if browser is None:
        print("SKIP: chromium is not installed (Debian: chromium; scripts/setup.sh installs it)")
        return SKIP
    os.makedirs(work, exist_ok=True)
    clips = os.path.join(source, "assets", "clips")
    check_page(ovoid, browser, os.path.join(clips, "demo_arm_swing.json"), work, "arm-swing")
    check_page(ovoid, browser, os.path.join(clips, "demo_walk.json"), work, "walk")
    return 0


if __name__ == "__main__":
    sys.exit(main())
