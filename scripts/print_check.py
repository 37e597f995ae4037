#!/usr/bin/env python3
"""Prints every rendered HTML document through headless Chromium and checks the PDF pages the
way a reader would look at them (issue 14, "Checked as a person would").

For each example specification the documents are rendered (and the first example once more with
--draft); each HTML page is printed with `chromium --print-to-pdf`, and every PDF page is read
back with poppler's `pdftotext -bbox-layout`. A page passes when:

- no word straddles the page margins that the document's own `@page` rule sets, so the running
  header and footer (CSS margin boxes) stay outside the body text;
- no two words of different lines overlap (text drawn over text, as a fixed-position header did);
- the top margin holds the running header and the bottom margin reads "page x of y" with the
  page's own number and the document's page count;
- the body holds text (no empty page);
- every page of the compliance matrix is landscape;
- every page of a --draft render says DRAFT in its margin.

`--self-test` first prints two pages built to fail (a fixed header drawn over the body; a
portrait "matrix") and exits 1 unless the checks catch both.

Only the standard library is used; chromium and pdftotext come from the system's packages
(scripts/print-check installs them).
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

XHTML = "{http://www.w3.org/1999/xhtml}"
MM = 72.0 / 25.4  # PDF points per millimetre
SLACK = 3.0  # points: a superscript's glyph box may rise this far above its line
INVISIBLE = "\u2061\u2062\u2063\u2064\u200b\u200c\u200d "
OVERLAP = 0.25  # share of the smaller box two words may overlap before one is drawn over the other

CHROMIUM_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-pdf-header-footer",
]


def margins_of(html_text):
    """The (top, bottom) page margins in points from the document's `@page` rule."""
    m = re.search(r"@page\s*\{[^}]*?margin:\s*([0-9.]+)mm\s+[0-9.]+mm\s+([0-9.]+)mm", html_text)
    if not m:
        raise SystemExit("print-check: the HTML has no '@page { margin: T R B }' rule in mm")
    return float(m.group(1)) * MM, float(m.group(2)) * MM


def print_pdf(chromium, html, pdf, profile):
    cmd = [chromium, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", f"--print-to-pdf={pdf}",
           "file://" + os.path.abspath(html)]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=180)
    if r.returncode != 0 or not os.path.exists(pdf):
        raise RuntimeError(f"chromium could not print {html}: {r.stderr.decode()[-400:]}")


class Word:
    __slots__ = ("text", "x0", "y0", "x1", "y1", "line")

    def __init__(self, el, line):
        self.text = el.text or ""
        self.x0, self.y0 = float(el.get("xMin")), float(el.get("yMin"))
        self.x1, self.y1 = float(el.get("xMax")), float(el.get("yMax"))
        self.line = line


def pages_of(pdf):
    """Each page as (width, height, words, lines), lines being (text, yMin, yMax)."""
    out = subprocess.run(["pdftotext", "-bbox-layout", pdf, "-"], check=True,
                         stdout=subprocess.PIPE).stdout
    root = ET.fromstring(out)
    pages = []
    for page in root.iter(XHTML + "page"):
        words, lines = [], []
        for n, line in enumerate(page.iter(XHTML + "line")):
            # Invisible operators (function application, invisible times) have boxes but no ink.
            ws = [Word(w, n) for w in line.iter(XHTML + "word")
                  if (w.text or "").strip(INVISIBLE)]
            words.extend(ws)
            lines.append((" ".join(w.text for w in ws), float(line.get("yMin")),
                          float(line.get("yMax"))))
        pages.append((float(page.get("width")), float(page.get("height")), words, lines))
    return pages


def overlaps(words):
    """Pairs of words of different lines whose boxes overlap by more than OVERLAP."""
    found = []
    ws = sorted(words, key=lambda w: w.y0)
    for i, a in enumerate(ws):
        for b in ws[i + 1:]:
            if b.y0 >= a.y1:
                break
            if a.line == b.line:
                continue
            w = min(a.x1, b.x1) - max(a.x0, b.x0)
            h = min(a.y1, b.y1) - max(a.y0, b.y0)
            if w <= 0 or h <= 0:
                continue
            smaller = min((a.x1 - a.x0) * (a.y1 - a.y0), (b.x1 - b.x0) * (b.y1 - b.y0))
            if smaller > 0 and w * h > OVERLAP * smaller:
                found.append((a.text, b.text))
    return found


def check_pdf(pdf, margins, landscape, draft):
    """The findings for one printed document, each naming its page."""
    top, bottom = margins
    pages = pages_of(pdf)
    findings = []
    if not pages:
        return [f"{pdf}: no pages"]
    total = len(pages)
    for p, (width, height, words, lines) in enumerate(pages, start=1):
        where = f"{os.path.basename(pdf)} page {p} of {total}"
        body_top, body_bottom = top - SLACK, height - bottom + SLACK
        body = [w for w in words if w.y0 >= body_top and w.y1 <= body_bottom]
        for w in words:
            inside = w.y0 >= body_top and w.y1 <= body_bottom
            above = w.y1 <= top + SLACK
            below = w.y0 >= height - bottom - SLACK
            if not (inside or above or below):
                findings.append(f"{where}: '{w.text}' crosses the page margin")
        for a, b in overlaps(words)[:5]:
            findings.append(f"{where}: '{a}' and '{b}' are drawn over each other")
        if not body:
            findings.append(f"{where}: the page has no body text")
        head = [t for t, y0, y1 in lines if y1 <= top + SLACK]
        foot = [t for t, y0, y1 in lines if y0 >= height - bottom - SLACK]
        if not head:
            findings.append(f"{where}: no running header in the top margin")
        numbers = [m for t in foot for m in re.findall(r"page (\d+) of (\d+)", t)]
        if (str(p), str(total)) not in numbers:
            findings.append(f"{where}: the bottom margin does not read 'page {p} of {total}' "
                            f"(it reads {foot!r})")
        if landscape and not width > height:
            findings.append(f"{where}: portrait ({width:.0f} x {height:.0f} pt); the matrix "
                            "prints landscape")
        if draft and not any("DRAFT" in t for t in head + foot):
            findings.append(f"{where}: a draft page without DRAFT in its margin")
    return findings


def check_html(chromium, html, workdir, draft):
    with open(html, encoding="utf-8") as f:
        margins = margins_of(f.read())
    pdf = os.path.join(workdir, os.path.basename(html)[:-5] + ".pdf")
    print_pdf(chromium, html, pdf, os.path.join(workdir, "chromium-profile"))
    landscape = os.path.basename(html).startswith("compliance-matrix")
    findings = check_pdf(pdf, margins, landscape, draft)
    pages = len(pages_of(pdf))
    print(f"print-check: {html}: {pages} pages, {'landscape' if landscape else 'portrait'}"
          f"{', draft' if draft else ''}: {'ok' if not findings else f'{len(findings)} findings'}")
    return findings


def render(cvgspec, spec, out, draft):
    cmd = [cvgspec, "render", spec, "--out", out] + (["--draft"] if draft else [])
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return sorted(os.path.join(out, n) for n in os.listdir(out) if n.endswith(".html"))


BROKEN = """<!DOCTYPE html><html><head><meta charset="utf-8"><style>
@page { size: A4; margin: 24mm 16mm 22mm;
  @top-left { content: "SPEC-1, revision A"; }
  @bottom-right { content: "page " counter(page) " of " counter(pages); } }
.running { position: fixed; top: 30mm; left: 0; font: 12pt serif; }
</style></head><body><div class="running">RUNNING HEADER DRAWN OVER THE BODY TEXT</div>
%s</body></html>"""


def self_test(chromium, workdir):
    """The checks must catch the faults they exist for."""
    body = "".join(f"<p>Body line {i} of the test page, long enough to fill it.</p>"
                   for i in range(60))
    html = os.path.join(workdir, "compliance-matrix-broken.html")
    with open(html, "w", encoding="utf-8") as f:
        f.write(BROKEN % body)
    pdf = html[:-5] + ".pdf"
    print_pdf(chromium, html, pdf, os.path.join(workdir, "chromium-profile"))
    findings = check_pdf(pdf, margins_of(BROKEN), landscape=True, draft=True)
    wanted = ["drawn over each other", "portrait", "draft page without DRAFT"]
    missed = [w for w in wanted if not any(w in f for f in findings)]
    if missed:
        print(f"print-check: self-test: the checks missed {missed}; found {findings[:5]}")
        return False
    print(f"print-check: self-test: a broken page gives {len(findings)} findings, as it must")
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cvgspec", default="target/release/cvgspec")
    ap.add_argument("--chromium", default="chromium")
    ap.add_argument("--out", help="folder for the renders and PDFs (default: a temporary one)")
    ap.add_argument("--self-test", action="store_true")
    ap.add_argument("specs", nargs="+")
    args = ap.parse_args()
    workdir = args.out or tempfile.mkdtemp(prefix="cvgspec-print-check-")
    os.makedirs(workdir, exist_ok=True)
    if args.self_test and not self_test(args.chromium, workdir):
        return 1
    findings = []
    for n, spec in enumerate(args.specs):
        name = os.path.splitext(os.path.basename(spec))[0]
        runs = [(name, False)] + ([(name + "-draft", True)] if n == 0 else [])
        for folder, draft in runs:
            out = os.path.join(workdir, folder)
            os.makedirs(out, exist_ok=True)
            for html in render(args.cvgspec, spec, out, draft):
                findings += check_html(args.chromium, html, out, draft)
    for f in findings:
        print(f"print-check: {f}")
    print(f"print-check: {len(findings)} findings; PDFs in {workdir}")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
