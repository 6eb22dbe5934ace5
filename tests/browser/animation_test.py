#!/usr/bin/env python3
"""Checks an IAC animation page (diagrams/animation/animation_page.h) in headless Chromium.

For each time T of --times, the page is opened at #t=T&slider&size=WxH (the time slider
moved to T by an input event, as a user's drag; drawn at the window's size whatever headless
Chromium's viewport) and three checks run:
  dom      --dump-dom: <body data-status="ready">, data-t = T, no error box, a title not
           starting with "ERROR", and a robot box (data-robot-box) that lies on the screen;
  console  the browser's log (--enable-logging=stderr) has no uncaught error;
  pixels   --screenshot at #t=T and at #t=T&robot=0: the robot is what differs, so enough
           pixels differ inside the robot box and few outside it. A page that draws no
           robot (no bodies, no WebGL, a script error) fails here;
  differs  with --differs-from OTHER (the same run's page drawn otherwise, e.g. without its
           meshes): the two screenshots at #t=T differ inside the robot box by enough pixels.
Exit status: 0 when every check passes (or, with --expect-fail CHECK, when that check
fails), 1 otherwise, 77 when no Chromium is found (ctest's SKIP_RETURN_CODE).
Python 3 standard library only.
"""

import argparse
import html.parser
import os
import pathlib
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

SKIP = 77
CHECKS = ("dom", "console", "pixels", "differs")
# Robot pixels: at least this many, and this share of the robot box's area.
MIN_ROBOT_PIXELS = 200
MIN_ROBOT_SHARE = 0.02
# At least this share of the changed pixels lies in the robot box grown by BOX_SLACK px.
MIN_INSIDE_SHARE = 0.9
BOX_SLACK = 6


def chromium_flags(profile, width, height, webgl):
    """Flags that work here: headless, no network, a fresh profile, SwiftShader WebGL."""
    flags = ["--headless", "--no-first-run", "--disable-background-networking",
             "--disable-component-update", "--disable-sync", "--hide-scrollbars",
             "--user-data-dir=" + profile, "--window-size=%d,%d" % (width, height),
             "--virtual-time-budget=5000", "--enable-logging=stderr", "--v=0"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        flags.append("--no-sandbox")
    # WebGL in headless Chromium draws only with SwiftShader and without --disable-gpu.
    flags += ["--enable-unsafe-swiftshader"] if webgl else ["--disable-gpu", "--disable-webgl"]
    return flags


class Browser:
    """Runs headless Chromium, one fresh profile per run."""

    def __init__(self, chromium, width, height, webgl, work_dir):
        self.chromium, self.width, self.height = chromium, width, height
        self.webgl, self.work_dir, self.runs = webgl, work_dir, 0

    def run(self, url, *mode):
        self.runs += 1
        profile = os.path.join(self.work_dir, "profile%d" % self.runs)
        command = [self.chromium] + chromium_flags(profile, self.width, self.height,
                                                   self.webgl) + list(mode) + [url]
        done = subprocess.run(command, capture_output=True, text=True, timeout=180)
        shutil.rmtree(profile, ignore_errors=True)
        return done.stdout, done.stderr

    def dump_dom(self, url):
        return self.run(url, "--dump-dom")

    def screenshot(self, url, name):
        path = os.path.join(self.work_dir, name)
        _, log = self.run(url, "--screenshot=" + path)
        if not os.path.exists(path):
            raise RuntimeError("Chromium wrote no screenshot for " + url + "\n" + log[-2000:])
        with open(path, "rb") as png:
            return decode_png(png.read())


# ---- PNG decoding (8-bit RGB or RGBA, non-interlaced: what Chromium writes) -------------

def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def unfilter_row(kind, row, previous, bpp):
    out = bytearray(row)
    for i in range(len(out)):
        left = out[i - bpp] if i >= bpp else 0
        up = previous[i]
        if kind == 1:
            out[i] = (out[i] + left) & 255
        elif kind == 2:
            out[i] = (out[i] + up) & 255
        elif kind == 3:
            out[i] = (out[i] + (left + up) // 2) & 255
        elif kind == 4:
            out[i] = (out[i] + paeth(left, up, previous[i - bpp] if i >= bpp else 0)) & 255
    return out


def decode_png(data):
    """(width, height, rows): rows[y] holds RGB(A) bytes; pixel x at [x * bpp, x * bpp + 3)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("not a PNG file")
    at, idat, header = 8, b"", None
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        at += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or colour not in (2, 6) or interlace:
        raise ValueError("unsupported PNG: depth %d colour type %d" % (depth, colour))
    bpp = 4 if colour == 6 else 3
    raw, stride = zlib.decompress(idat), width * bpp
    rows, previous = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        previous = unfilter_row(raw[start], raw[start + 1:start + 1 + stride], previous, bpp)
        rows.append(previous)
    return width, height, rows, bpp


# ---- The checks --------------------------------------------------------------------------

class BodyReader(html.parser.HTMLParser):
    """The <body> attributes, the <title> and the error box's text of a dumped DOM."""

    def __init__(self):
        super().__init__()
        self.body, self.title, self.error, self._in = {}, "", "", None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "body":
            self.body = attrs
        self._in = tag if tag == "title" else "error" if attrs.get("id") == "error-box" else None

    def handle_endtag(self, tag):
        self._in = None

    def handle_data(self, data):
        if self._in == "title":
            self.title += data
        elif self._in == "error":
            self.error += data


def check_dom(dom, t, width, height):
    """(problems, robot box or None) of a dumped DOM at #t=t."""
    reader = BodyReader()
    reader.feed(dom)
    body, problems = reader.body, []
    if reader.title.startswith("ERROR") or reader.error.strip():
        problems.append("the page reports an error: " + (reader.error.strip() or reader.title))
    if body.get("data-status") != "ready":
        problems.append("data-status is %r, not 'ready'" % body.get("data-status"))
    elif abs(float(body.get("data-t", "nan")) - t) > 1e-9:
        problems.append("drew t = %s s, not %s s" % (body.get("data-t"), t))
    box = [int(v) for v in body.get("data-robot-box", "").split()] or None
    if body.get("data-status") == "ready" and box is None:
        problems.append("no robot on screen (data-robot-box is empty)")
    if box:
        inside = (max(0, min(box[2], width) - max(box[0], 0)) *
                  max(0, min(box[3], height) - max(box[1], 0)))
        if inside < 0.5 * (box[2] - box[0]) * (box[3] - box[1]):
            problems.append("the robot box %s is mostly off the %dx%d screen" %
                            (box, width, height))
    return problems, box


def check_console(log):
    """Uncaught errors in Chromium's log, where every console message is an INFO:CONSOLE line
    (console.error too: the page's error guard puts those into the DOM for check_dom)."""
    return ["browser log: " + line.strip()[-300:] for line in log.splitlines()
            if "CONSOLE" in line and "Uncaught" in line]


def count_changes(shown, hidden, box):
    """(changed pixels inside the slack-grown box, changed pixels anywhere)."""
    width, height, rows_a, bpp = shown
    rows_b = hidden[2]
    left, top = box[0] - BOX_SLACK, box[1] - BOX_SLACK
    right, bottom = box[2] + BOX_SLACK, box[3] + BOX_SLACK
    inside = total = 0
    for y in range(height):
        a, b = rows_a[y], rows_b[y]
        if a == b:
            continue
        for x in range(width):
            i = x * bpp
            if a[i:i + 3] != b[i:i + 3]:
                total += 1
                inside += left <= x < right and top <= y < bottom
    return inside, total


def check_pixels(browser, url, t, box):
    shown = browser.screenshot(url, "t%s.png" % t)
    hidden = browser.screenshot(url + "&robot=0", "t%s-no-robot.png" % t)
    if shown[:2] != hidden[:2]:
        return ["screenshots of different sizes"]
    if box is None:
        box = [0, 0, shown[0], shown[1]]
    inside, total = count_changes(shown, hidden, box)
    area = max(1, (box[2] - box[0]) * (box[3] - box[1]))
    print("    robot pixels: %d in its box of %d px^2 (%.1f%%), %d changed in all" %
          (inside, area, 100.0 * inside / area, total))
    problems = []
    if inside < MIN_ROBOT_PIXELS or inside < MIN_ROBOT_SHARE * area:
        problems.append("the robot is not drawn: %d pixels change in its box, need %d" %
                        (inside, max(MIN_ROBOT_PIXELS, int(MIN_ROBOT_SHARE * area))))
    elif inside < MIN_INSIDE_SHARE * total:
        problems.append("the robot is drawn outside its box: %d of %d changed pixels inside" %
                        (inside, total))
    return problems


def page_url(browser, page, t):
    return pathlib.Path(page).resolve().as_uri() + "#t=%s&slider&size=%dx%d" % (
        t, browser.width, browser.height)


def check_differs(browser, url, other_url, t, box):
    """The robot box looks different on the other page (its meshes, say, are not drawn)."""
    shown = browser.screenshot(url, "t%s-this.png" % t)
    other = browser.screenshot(other_url, "t%s-other.png" % t)
    if shown[:2] != other[:2]:
        return ["screenshots of different sizes"]
    if box is None:
        box = [0, 0, shown[0], shown[1]]
    inside, total = count_changes(shown, other, box)
    print("    differs from the other page: %d pixels in the robot box, %d in all" %
          (inside, total))
    if inside < MIN_ROBOT_PIXELS:
        return ["the page looks like the other one: %d pixels differ in the robot box, need %d"
                % (inside, MIN_ROBOT_PIXELS)]
    return []


def check_time(browser, page, t, other=None):
    """{check: problems} at #t=t."""
    url = page_url(browser, page, t)
    dom, log = browser.dump_dom(url)
    dom_problems, box = check_dom(dom, t, browser.width, browser.height)
    checks = {"dom": dom_problems, "console": check_console(log),
              "pixels": check_pixels(browser, url, t, box)}
    if other:
        checks["differs"] = check_differs(browser, url, page_url(browser, other, t), t, box)
    return checks


def with_script_error(page, work_dir):
    """A copy of the page whose first script in <body> calls a missing function."""
    text = pathlib.Path(page).read_text(encoding="utf-8")
    at = text.index(">", text.index("<body", text.index("</head>"))) + 1
    broken = os.path.join(work_dir, "script_error.html")
    pathlib.Path(broken).write_text(
        text[:at] + "<script>window.iacNoSuchFunction();</script>" + text[at:], encoding="utf-8")
    return broken


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("page", help="the animation's HTML file")
    parser.add_argument("--chromium", default="", help="the browser (default: chromium on PATH)")
    parser.add_argument("--times", type=float, nargs="+", default=[0.0], help="s")
    parser.add_argument("--window", default="960x640", help="WIDTHxHEIGHT, px")
    parser.add_argument("--expect-fail", choices=CHECKS, help="pass only if this check fails")
    parser.add_argument("--inject-error", action="store_true",
                        help="check a copy of the page with a deliberate script error")
    parser.add_argument("--no-webgl", action="store_true", help="run Chromium without WebGL")
    parser.add_argument("--keep", help="a folder to keep the screenshots in")
    parser.add_argument("--differs-from", help="a page of the same run that must look different")
    args = parser.parse_args()
    chromium = args.chromium or shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium or not os.path.exists(chromium):
        print("SKIP: no Chromium found")
        return SKIP
    width, height = (int(v) for v in args.window.split("x"))
    with tempfile.TemporaryDirectory(prefix="iac-animation-test-") as work_dir:
        if args.keep:
            os.makedirs(args.keep, exist_ok=True)
            work_dir = args.keep
        page = with_script_error(args.page, work_dir) if args.inject_error else args.page
        browser = Browser(chromium, width, height, not args.no_webgl, work_dir)
        failed = set()
        for t in args.times:
            print("%s at t = %s s" % (page, t))
            for check, problems in check_time(browser, page, t, args.differs_from).items():
                print("  %-8s %s" % (check, "ok" if not problems else "FAIL"))
                for problem in problems:
                    print("    " + problem)
                if problems:
                    failed.add(check)
    if args.expect_fail:
        verdict = args.expect_fail in failed
        print("expected the %s check to fail: it %s" %
              (args.expect_fail, "did" if verdict else "did NOT"))
        return 0 if verdict else 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
