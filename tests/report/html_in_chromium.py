#!/usr/bin/env python3
"""report.html in headless Chromium: the pages of real `snarc compare`, `montecarlo`, `sweep`
and `tune` outputs load from file:// with no console message, a screenshot of each is taken
(PNG, expected size, not blank), and every number a page shows equals the value its output's
JSON (indices.json, montecarlo.json, sweep.json, tune.json) holds at its data-path.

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


def load(folder, name):
    with open(os.path.join(folder, name)) as f:
        return json.load(f)


def check_page(work, folder, json_name, min_numbers, min_figures):
    """folder/report.html loads from file:// with no console message and nothing from outside,
    every data-raw equals json_name at its data-path (at least min_numbers of them), it holds
    min_figures inline SVG figures, and its screenshot has the window size and is not blank."""
    page = os.path.join(folder, "report.html")
    # One Chromium for both: the rendered DOM on stdout, the screenshot into shot.
    shot = os.path.join(work, os.path.basename(folder) + ".png")
    dom, console = chromium(work, "file://" + page, "--dump-dom", f"--window-size={WIDTH},{HEIGHT}",
                            "--screenshot=" + shot)
    if console:
        sys.exit(f"FAIL: {page}: console messages:\n" + "\n".join(console))
    cells = Cells()
    cells.feed(dom)
    if cells.urls:
        sys.exit(f"FAIL: {page} loads outside resources: {cells.urls}")
    doc = load(folder, json_name)
    checked = 0
    for path, raw in cells.cells:
        want = at(doc, path)
        got = None if raw == "null" else (raw == "true" if raw in ("true", "false") else float(raw))
        if got != want:
            sys.exit(f"FAIL: {page}: {path}: page {raw}, {json_name} {want}")
        checked += 1
    if checked < min_numbers:
        sys.exit(f"FAIL: {page}: only {checked} numbers in the page (expected at least {min_numbers})")
    if dom.count("data:image/svg+xml,") < min_figures:
        sys.exit(f"FAIL: {page}: fewer than {min_figures} figures in the page")
    # Every figure decodes to an image.
    if min_figures > 0:
        with open(page) as f:
            images = image_widths(work, f.read())
        if len(images) < min_figures or min(images) < 100:
            sys.exit(f"FAIL: {page}: figures that do not decode to an image (natural widths {images})")

    # Screenshot: a PNG of the window size that is not one flat colour.
    import matplotlib.image  # Debian python3-matplotlib
    img = matplotlib.image.imread(shot)
    if img.shape[0] != HEIGHT or img.shape[1] != WIDTH:
        sys.exit(f"FAIL: {page}: screenshot is {img.shape[1]}x{img.shape[0]}, expected {WIDTH}x{HEIGHT}")
    if float(img[..., :3].std()) < 0.02:
        sys.exit(f"FAIL: {page}: the screenshot is blank")
    print(f"{page}: {checked} numbers equal {json_name}, no console message, screenshot {WIDTH}x{HEIGHT} ok")


def main():
    snarc, work = sys.argv[1], sys.argv[2]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)

    # The console check must be able to fail: a page with a script error is caught.
    bad = os.path.join(work, "bad.html")
    with open(bad, "w") as f:
        f.write("<html><body><script>undefined_function();</script></body></html>")
    _, console = chromium(work, "file://" + bad, "--dump-dom", f"--window-size={WIDTH},{HEIGHT}",
                          "--screenshot=" + os.path.join(work, "bad.png"))
    if not console:
        sys.exit("FAIL: the console check does not see a script error on a bad page")

    # A real output: two joints, six controllers, figures.
    out = os.path.join(work, "out")
    subprocess.run([snarc, "compare", "--set", "timing.duration=2", "--set", "timing.final_window=1", "-o", out],
                   check=True, stdout=subprocess.DEVNULL)
    doc = load(out, "indices.json")
    joints, controllers = len(doc["controllers"][0]["joints"]), len(doc["controllers"])
    # The image check is first shown to catch a figure that does not decode.
    if image_widths(work, "<html><body><img src=\"data:image/svg+xml,%3Csvg xmlns\"></body></html>") != [0]:
        sys.exit("FAIL: the image check does not see a figure that does not decode")
    check_page(work, out, "indices.json", 8 * joints * controllers, controllers + 1)

    # The study outputs, each from a short real run: Monte Carlo, a 2 x 2 sweep, a tune.
    short = ["--set", "timing.duration=0.5", "--set", "timing.final_window=0.2"]
    mc = os.path.join(work, "mc")
    subprocess.run([snarc, "montecarlo", "--runs", "4", *short, "--set", "uncertainty.mass=0.2", "-o", mc],
                   check=True, stdout=subprocess.DEVNULL)
    doc = load(mc, "montecarlo.json")
    check_page(work, mc, "montecarlo.json", 25 * joints * len(doc["controllers"]), 0)
    sweep = os.path.join(work, "sweep")
    subprocess.run([snarc, "sweep", *short, "--grid", "trajectory.omega=[0.5,1]", "--grid",
                    "plant.joints[0].motor.u_max=[24,30]", "-o", sweep], check=True, stdout=subprocess.DEVNULL)
    doc = load(sweep, "sweep.json")
    heatmaps = len([f for f in os.listdir(sweep) if f.startswith("heatmap_") and f.endswith(".svg")])
    if heatmaps == 0:
        sys.exit("FAIL: the sweep drew no heat map")
    check_page(work, sweep, "sweep.json", 5 * joints * len(doc["rows"]), heatmaps)
    tune = os.path.join(work, "tune")
    subprocess.run([snarc, "tune", *short, "--evals", "4", "--draws", "1", "--holdout", "1", "--threads", "1",
                    "-o", tune], check=True, stdout=subprocess.DEVNULL)
    check_page(work, tune, "tune.json", 4 * 2 * joints * 2 + 3 * 4 * joints, 1)


if __name__ == "__main__":
    main()
