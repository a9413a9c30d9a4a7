"""Each archive's documentation pages, opened in headless Chromium (Debian's `chromium`):
documentation/index.html and documentation/model.html of every FMI 2.0 (target/fmu) and
FMI 3.0 (target/fmu3) archive.

From the DOM Chromium builds (--dump-dom) the tests fail on
- a broken link: every href and src must be an anchor of its page or a file inside the
  archive (and an anchor of that file, if it names one);
- a missing vr column: the variable table's first column is the value reference, and every
  row's vr is the one modelDescription.xml gives that variable;
- untypeset equations: every equation row holds a MathML <math> element, model.html has the
  anchors [M1]..[M14], and no raw `**`, backtick, `$` or `[[` markup is left in the text.
Screenshots of every page are saved under target/pages (or $SERVO_PAGES_OUT).

Without chromium the tests are SKIPPED with the reason; under CI=true (where
scripts/system-deps.sh installs it) its absence fails them."""
import os
import shutil
import subprocess
import xml.etree.ElementTree as ET
import zipfile
from html.parser import HTMLParser
from pathlib import Path, PurePosixPath

import pytest

from conftest import ROOT

MODELS = ["HydraulicServo", "TvblfController", "ServoLoop", "PaperExample"]
OUT = Path(os.environ.get("SERVO_PAGES_OUT", ROOT / "target" / "pages"))
RAW = ["**", "`", "$", "[[", "```"]


@pytest.fixture(scope="session")
def chromium():
    given = os.environ.get("SERVO_CHROMIUM")  # a chromium elsewhere (a path that does not
    if given is not None:                    # exist: as if chromium were absent)
        path = given if Path(given).is_file() else None
    else:
        path = shutil.which("chromium") or (
            "/usr/bin/chromium" if Path("/usr/bin/chromium").is_file() else None)
    if path is None:
        why = "chromium is not installed (Debian: apt-get install chromium)"
        if os.environ.get("CI") == "true":
            pytest.fail(f"{why}; under CI scripts/system-deps.sh installs it")
        pytest.skip(f"SKIPPED: {why}")
    return path


def run_chromium(chromium, tmp_path, url, *args):
    """Chromium headless with no network or background services; its stdout."""
    cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           "--no-first-run", f"--user-data-dir={tmp_path / 'chromium-profile'}", *args, url]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, f"{' '.join(cmd)}: {r.stderr[-2000:]}"
    return r.stdout


class Page(HTMLParser):
    """What the tests need of a DOM: ids, links, table rows, equation rows, visible text."""

    def __init__(self):
        super().__init__()
        self.ids, self.links, self.text = set(), [], []
        self.tables = []          # [[row cells]] per table
        self.eqrows = []          # per equation row: does it hold a <math>?
        self._stack = []
        self._cell = None
        self._in_code = 0
        self._eq_depth = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag not in ("meta", "br", "img", "link", "input"):
            self._stack.append(tag)
        if "id" in a:
            self.ids.add(a["id"])
        for key in ("href", "src"):
            if key in a:
                self.links.append(a[key])
        if tag == "table":
            self.tables.append([])
        elif tag == "tr" and self.tables:
            self.tables[-1].append([])
        elif tag in ("td", "th"):
            self._cell = []
        elif tag == "code":
            self._in_code += 1
        elif tag == "div" and "eqrow" in a.get("class", "").split():
            self.eqrows.append(False)
            self._eq_depth = len(self._stack)
        elif tag == "math" and self._eq_depth is not None:
            self.eqrows[-1] = True

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None and self.tables and self.tables[-1]:
            self.tables[-1][-1].append("".join(self._cell).strip())
            self._cell = None
        if tag == "code":
            self._in_code -= 1
        if self._eq_depth is not None and tag == "div" and len(self._stack) == self._eq_depth:
            self._eq_depth = None
        if self._stack and self._stack[-1] == tag:
            self._stack.pop()

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)
        if "style" not in self._stack:
            self.text.append(data)


def parse(html):
    p = Page()
    p.feed(html)
    return p


def value_references(xml, fmi3):
    """name -> value reference of modelDescription.xml."""
    root = ET.fromstring(xml)
    mv = root.find("ModelVariables")
    return {v.get("name"): int(v.get("valueReference")) for v in mv}


def check_links(page, name, unzipped, doms):
    """Every href/src resolves inside the archive."""
    here = PurePosixPath("documentation") / name
    for link in page.links:
        assert ":" not in link.split("#")[0], f"{name}: {link} leaves the archive"
        file, _, anchor = link.partition("#")
        if not file:
            assert anchor in page.ids, f"{name}: #{anchor} is no anchor of the page"
            continue
        target = PurePosixPath(os.path.normpath(str(here.parent / file)))
        assert not str(target).startswith(".."), f"{name}: {link} leaves the archive"
        path = unzipped / target
        assert path.is_file(), f"{name}: {link} -> {target} is not in the archive"
        if anchor:
            assert anchor in doms[target.name].ids, f"{name}: {link}: no #{anchor} in {target}"


def check_equations(page, name):
    assert page.eqrows, f"{name}: no equation rows"
    bare = [i for i, has_math in enumerate(page.eqrows) if not has_math]
    assert not bare, f"{name}: equation rows {bare} hold no MathML <math>"
    text = "".join(page.text)
    for raw in RAW:
        assert raw not in text, f"{name}: raw {raw!r} markup in the text"


@pytest.mark.parametrize("fmi", ["2.0", "3.0"])
@pytest.mark.parametrize("model", MODELS)
def test_pages_in_chromium(chromium, fmu_path, fmu3_path, tmp_path, fmi, model):
    fmu = Path(fmu_path(model) if fmi == "2.0" else fmu3_path(model))
    unzipped = tmp_path / "fmu"
    with zipfile.ZipFile(fmu) as z:
        z.extractall(unzipped)
        xml = z.read("modelDescription.xml")
    shots = OUT / f"fmi{fmi[0]}"
    shots.mkdir(parents=True, exist_ok=True)
    doms = {}
    for name in ("index.html", "model.html"):
        url = (unzipped / "documentation" / name).as_uri()
        doms[name] = parse(run_chromium(chromium, tmp_path, url, "--dump-dom"))
        shot = shots / f"{model}-{name.replace('.html', '')}.png"
        run_chromium(chromium, tmp_path, url, "--window-size=1280,4000", f"--screenshot={shot}")
        assert shot.is_file() and shot.stat().st_size > 10_000, f"no screenshot {shot}"
    for name, page in doms.items():
        check_links(page, name, unzipped, doms)
        check_equations(page, name)
    model_page = doms["model.html"]
    missing = [f"M{k}" for k in range(1, 15) if f"M{k}" not in model_page.ids]
    assert not missing, f"model.html: no anchors {missing}"
    # the variable table: vr first, and each row's vr is the XML's
    index = doms["index.html"]
    vrs = value_references(xml, fmi == "3.0")
    table = next((t for t in index.tables if t and t[0][:2] == ["vr", "Name"]), None)
    assert table is not None, f"{model}: no variable table with a vr column: " \
        f"{[t[0] for t in index.tables if t]}"
    rows = table[1:]
    assert len(rows) > 10, f"{model}: {len(rows)} rows"
    for row in rows:
        vr, name = row[0], row[1]
        if ".." in vr:  # a run of array elements: name[1..n], vr first..last
            base = name.split("[")[0] + "[1]"
            assert vrs.get(base, vrs.get(name.split("[")[0])) == int(vr.split("..")[0]), row
            continue
        assert name in vrs, f"{model}: {name} is not in modelDescription.xml"
        assert int(vr) == vrs[name], f"{model}: {name} shown with vr {vr}, the XML has {vrs[name]}"


def test_the_checks_catch_what_they_look_for(tmp_path):
    """The checkers fail on a link out of the archive, a dangling anchor, an equation row
    without MathML and raw markup (no chromium needed: the DOM of a hand-written page)."""
    (tmp_path / "documentation").mkdir()
    (tmp_path / "documentation" / "model.html").write_text("<p id='M1'></p>")
    good = parse("<a href='#a' id='a'></a><a href='model.html#M1'></a>"
                 "<div class='eqrow'><span>[M1]</span><math><mi>x</mi></math></div>")
    doms = {"model.html": parse("<p id='M1'></p>")}
    check_links(good, "index.html", tmp_path, doms)
    check_equations(good, "index.html")
    for bad in ["<a href='../paper.md'></a>", "<a href='#nowhere'></a>",
                "<a href='model.html#M9'></a>", "<a href='https://example.org/'></a>",
                "<img src='README'>"]:
        with pytest.raises(AssertionError):
            check_links(parse(bad), "index.html", tmp_path, doms)
    for bad in ["<div class='eqrow'><span>[M1]</span> m x'' = A PL</div>",
                "<div class='eqrow'><math></math></div><p>**Erratum:**</p>",
                "<div class='eqrow'><math></math></div><p>`code`</p>",
                "<p>no equations at all</p>"]:
        with pytest.raises(AssertionError):
            check_equations(parse(bad), "index.html")
