#!/usr/bin/env python3
"""report.html in headless Chromium: the page of a real `snarc compare` output loads from
file:// with no console message, a screenshot is taken (PNG, expected size, not blank), and
every number the page shows equals the value indices.json holds at its data-path.

usage: html_in_chromium.py SNARC_BINARY WORK_DIR
"""
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--enable-logging=stderr", "--v=0"]
WIDTH, HEIGHT = 1280, 2000


def chromium(work, url, *extra):
    """Runs Chromium on url with a fresh profile; returns (stdout, the console lines of its log)."""
    profile = os.path.join(work, "profile")
    shutil.rmtree(profile, ignore_errors=True)
    p = subprocess.run(["chromium", *CHROMIUM_FLAGS, "--user-data-dir=" + profile, *extra, url],
                       capture_output=True, text=True, timeout=120, check=False)
    if p.returncode != 0:
        sys.exit(f"FAIL: chromium exited {p.returncode}: {p.stderr[-2000:]}")
    console = [line for line in p.stderr.splitlines() if ":CONSOLE" in line]
    return p.stdout, console


class Cells(html.parser.HTMLParser):
    """Collects (data-path, data-raw) of every element that has both, and every URL it loads."""

    def __init__(self):
        super().__init__()
        self.cells, self.urls = [], []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "data-path" in a and "data-raw" in a:
            self.cells.append((a["data-path"], a["data-raw"]))
        for k in ("src", "href"):
            if k in a and not a[k].startswith(("#", "data:")):
                self.urls.append(a[k])


def image_widths(work, page_text):
    """The natural widths of a page's images once loaded (0: did not decode), read from a copy
    of the page with a script that writes them into the body (report.html itself has none)."""
    probe = os.path.join(work, "probe.html")
    script = ("<script>window.addEventListener('load', () => document.body.setAttribute('data-images', "
              "[...document.images].map(i => i.naturalWidth).join(' ')));</script></body>")
    with open(probe, "w") as g:
        g.write(page_text.replace("</body>", script))
    dom, _ = chromium(work, "file://" + probe, "--virtual-time-budget=10000", "--dump-dom")
    os.remove(probe)
    found = re.search(r'data-images="([^"]*)"', dom)
    if found is None:
        sys.exit("FAIL: the probe page did not report its images")
    return [int(w) for w in found.group(1).split()]


def at(doc, path):
    """The value at a dotted path ("controllers.0.joints.1.e_f")."""
    v = doc
    for part in path.split("."):
        v = v[int(part)] if isinstance(v, list) else v[part]
    return v


def main():
    snarc, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    # The console check must be able to fail: a page with a script error is caught.
    bad = os.path.join(work, "bad.html")
    with open(bad, "w") as f:
        f.write("<html><body><script>undefined_function();</script></body></html>")
    _, console = chromium(work, "file://" + bad, "--dump-dom")
    if not console:
        sys.exit("FAIL: the console check does not see a script error on a bad page")

    # A real output: two joints, six controllers, figures.
    out = os.path.join(work, "out")
    subprocess.run([snarc, "compare", "--set", "timing.duration=2", "--set", "timing.final_window=1", "-o", out],
                   check=True, stdout=subprocess.DEVNULL)
    page = os.path.join(out, "report.html")
    dom, console = chromium(work, "file://" + page, "--dump-dom")
    if console:
        sys.exit("FAIL: console messages:\n" + "\n".join(console))
    cells = Cells()
    cells.feed(dom)
    if cells.urls:
        sys.exit(f"FAIL: the page loads outside resources: {cells.urls}")
    with open(os.path.join(out, "indices.json")) as f:
        doc = json.load(f)
    checked = 0
    for path, raw in cells.cells:
        want = at(doc, path)
        got = None if raw == "null" else (raw == "true" if raw in ("true", "false") else float(raw))
        if got != want:
            sys.exit(f"FAIL: {path}: page {raw}, indices.json {want}")
        checked += 1
    joints = len(doc["controllers"][0]["joints"])
    if checked < 8 * joints * len(doc["controllers"]):
        sys.exit(f"FAIL: only {checked} numbers in the page")
    if dom.count("data:image/svg+xml,") < len(doc["controllers"]) + 1:
        sys.exit("FAIL: the figures are not in the page")

    # Every figure decodes to an image (the check is first shown to catch a broken one).
    if image_widths(work, "<html><body><img src=\"data:image/svg+xml,%3Csvg xmlns\"></body></html>") != [0]:
        sys.exit("FAIL: the image check does not see a figure that does not decode")
    with open(page) as f:
        images = image_widths(work, f.read())
    if len(images) < len(doc["controllers"]) + 1 or min(images) < 100:
        sys.exit(f"FAIL: figures that do not decode to an image (natural widths {images})")

    # Screenshot: a PNG of the window size that is not one flat colour.
    shot = os.path.join(work, "report.png")
    chromium(work, "file://" + page, f"--window-size={WIDTH},{HEIGHT}", "--screenshot=" + shot)
    import matplotlib.image  # Debian python3-matplotlib
    img = matplotlib.image.imread(shot)
    if img.shape[0] != HEIGHT or img.shape[1] != WIDTH:
        sys.exit(f"FAIL: screenshot is {img.shape[1]}x{img.shape[0]}, expected {WIDTH}x{HEIGHT}")
    if float(img[..., :3].std()) < 0.02:
        sys.exit("FAIL: the screenshot is blank")
    print(f"report.html: {checked} numbers equal indices.json, no console message, screenshot {WIDTH}x{HEIGHT} ok")


if __name__ == "__main__":
    main()
