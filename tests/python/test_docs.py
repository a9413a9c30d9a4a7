"""The user documentation (README.md, docs/*.md) cannot go stale.

1. Every fenced code block names its language, and every ```sh, ```bash, ```console and
   ```python block runs, from the repository root, against the FMUs this session built
   (target/fmu, target/fmu3; conftest.py builds them), in the order of its page (a block
   may use what an earlier block of the same page wrote). A block that fails fails its
   test. A block that cannot run here is marked by an HTML comment on the line before its
   fence, `<!-- not-run: reason -->`; it is reported as skipped with that reason (`pytest
   -rs` lists them, and test_not_run_blocks_are_counted prints the count).
2. The figures that drift are checked against the code: the exported FMI functions of the
   library (nm -D), the platforms build-fmu knows, the state and event-indicator counts and
   the default experiments of the generated modelDescription.xml files, the crates' versions
   and descriptions in Cargo.toml, the pinned Python versions of requirements.txt.
3. No work history in user documentation (issue numbers, "rounds", "stop N"), README at
   most 300 lines, and every relative link resolves.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCS = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
RUN = {"sh", "bash", "console", "python"}
CI = os.environ.get("CI") == "true"
FENCE = re.compile(r"^(?P<indent>[ \t]*)(?P<fence>`{3,}|~{3,})\s*(?P<info>[^`\s]*)[^`]*$")
NOT_RUN = re.compile(r"^\s*<!--\s*not-run:\s*(?P<reason>.*?)\s*-->\s*$")
XML2 = ROOT / "modelDescription"
XML3 = XML2 / "fmi3"


class Block:
    def __init__(self, path, line, lang, code, not_run):
        self.path, self.line, self.lang, self.code, self.not_run = path, line, lang, code, not_run

    @property
    def id(self):
        return f"{self.path.relative_to(ROOT)}:{self.line}"


def blocks(path):
    """The fenced code blocks of a Markdown file (indented fences of list items included)."""
    lines = path.read_text(encoding="utf-8").split("\n")
    out, i = [], 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, fence, lang = m["indent"], m["fence"], m["info"].lower()
        prev = next((lines[k] for k in range(i - 1, -1, -1) if lines[k].strip()), "")
        nr = NOT_RUN.match(prev)
        body, j = [], i + 1
        while j < len(lines) and not (lines[j].strip().startswith(fence)
                                      and lines[j].strip().strip(fence[0]) == ""):
            line = lines[j]
            body.append(line[len(indent):] if line.startswith(indent) else line.lstrip())
            j += 1
        out.append(Block(path, i + 1, lang, "\n".join(body) + "\n", nr["reason"] if nr else None))
        i = j + 1
    return out


ALL = [b for p in DOCS for b in blocks(p)]
RUNNABLE = [b for b in ALL if b.lang in RUN]


def test_every_fence_names_its_language():
    """An untagged block could be a command no test runs: say what it is (```text, ```toml)."""
    bad = [b.id for b in ALL if not b.lang]
    assert not bad, f"code blocks without a language: {bad}"


def test_not_run_blocks_are_counted():
    marked = [b for b in RUNNABLE if b.not_run is not None]
    for b in marked:
        assert b.not_run, f"{b.id}: a not-run block needs its reason"
        print(f"not run: {b.id}: {b.not_run}")
    print(f"{len(RUNNABLE) - len(marked)} of {len(RUNNABLE)} shell/Python blocks run, "
          f"{len(marked)} marked not-run")
    assert len(RUNNABLE) > len(marked), "no block is run"


def _console_commands(code):
    """The commands of a console block: lines after `$ `, with their continuation lines."""
    cmds, cont = [], False
    for line in code.split("\n"):
        if line.startswith("$ ") or cont:
            cmds.append(line[2:] if line.startswith("$ ") and not cont else line)
            cont = line.rstrip().endswith("\\")
    return "\n".join(cmds) + "\n"


def _untracked():
    """The working tree's untracked, not ignored files (None where git cannot tell)."""
    if shutil.which("git") is None:
        return None
    r = subprocess.run(["git", "status", "--porcelain", "--untracked-files=all"], cwd=ROOT,
                       capture_output=True, text=True)
    if r.returncode != 0:
        return None
    return {line[3:] for line in r.stdout.splitlines() if line.startswith("??")}


@pytest.fixture(scope="module")
def docs_env(built_fmus, fmu_dir):
    """The environment of a block: the session's FMUs in target/fmu and target/fmu3, the
    virtual environment's commands on PATH, out/ present."""
    if Path(fmu_dir).resolve() != (ROOT / "target" / "fmu").resolve():
        pytest.skip(f"SKIPPED: the documentation uses target/fmu; this session's FMUs are in {fmu_dir}")
    (ROOT / "out").mkdir(exist_ok=True)
    env = dict(os.environ)
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    env.setdefault("MPLBACKEND", "Agg")
    return env


@pytest.mark.parametrize("block", RUNNABLE, ids=[b.id for b in RUNNABLE])
def test_block_runs(block, docs_env):
    if block.not_run is not None:
        pytest.skip(f"not-run: {block.not_run}")
    before = _untracked()
    with tempfile.TemporaryDirectory() as tmp:
        if block.lang == "python":
            script = Path(tmp) / "block.py"
            script.write_text(block.code)
            cmd = [sys.executable, str(script)]
        else:
            script = Path(tmp) / "block.sh"
            code = _console_commands(block.code) if block.lang == "console" else block.code
            script.write_text(code)
            cmd = ["bash", "-e", "-o", "pipefail", str(script)]
        r = subprocess.run(cmd, cwd=ROOT, env=docs_env, capture_output=True, text=True,
                           timeout=600)
    if r.returncode != 0 and not CI and "libtbb.so.12" in r.stderr:
        pytest.skip("SKIPPED: libtbb12 (ecospy's native library) not installed "
                    "(sudo bash scripts/system-deps.sh adds it; required under CI=true)")
    assert r.returncode == 0, (
        f"{block.id} ({block.lang}) failed with exit {r.returncode}:\n{block.code}\n"
        f"--- stdout\n{r.stdout[-3000:]}\n--- stderr\n{r.stderr[-3000:]}")
    after = _untracked()
    if before is not None and after is not None:
        new = sorted(after - before)
        assert not new, f"{block.id} left files in the working tree (write to out/): {new}"


# ---------------------------------------------------------------------------------------
# figures that drift


def _docs_text():
    return {p: p.read_text(encoding="utf-8") for p in DOCS}


# FMI 2.0's functions of one interface only (the standard's sections 3.2 and 4.2)
FMI2_ME_ONLY = {"fmi2EnterEventMode", "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode",
                "fmi2CompletedIntegratorStep", "fmi2SetTime", "fmi2SetContinuousStates",
                "fmi2GetEventIndicators", "fmi2GetContinuousStates", "fmi2GetDerivatives",
                "fmi2GetNominalsOfContinuousStates"}
FMI2_CS_ONLY = {"fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives", "fmi2DoStep",
                "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
                "fmi2GetBooleanStatus", "fmi2GetStringStatus"}


@pytest.fixture(scope="module")
def exported(built_fmus):
    lib = built_fmus[0]
    nm = shutil.which("nm")
    if nm is None:
        if CI:
            pytest.fail("nm (binutils) is required under CI")
        pytest.skip("SKIPPED: nm (binutils) not installed")
    r = subprocess.run([nm, "-D", "--defined-only", str(lib)], capture_output=True, text=True,
                       check=True)
    names = {line.split()[-1] for line in r.stdout.splitlines() if line.split()[-2:-1] == ["T"]}
    return {v: sorted(n for n in names if n.startswith(v)) for v in ("fmi2", "fmi3")}


def test_function_counts_in_the_docs_are_the_library_s(exported):
    n2, n3 = len(exported["fmi2"]), len(exported["fmi3"])
    me = len(FMI2_ME_ONLY & set(exported["fmi2"]))
    cs = len(FMI2_CS_ONLY & set(exported["fmi2"]))
    found = {"fmi2": 0, "fmi3": 0}
    for path, text in _docs_text().items():
        for m in re.finditer(r"\b(\d+) FMI ([23])\.0\s+functions", text):
            v = f"fmi{m[2]}"
            found[v] += 1
            assert int(m[1]) == len(exported[v]), (
                f"{path.name}: '{m[0]}', the library exports {len(exported[v])}")
        for m in re.finditer(r"\((\d+) common,? \+ (\d+) CS,? \+ (\d+) ME\)", text):
            assert (int(m[1]), int(m[2]), int(m[3])) == (n2 - cs - me, cs, me), (
                f"{path.name}: '{m[0]}', the library: {n2 - cs - me} common, {cs} CS, {me} ME")
    assert found["fmi2"] and found["fmi3"], f"the docs state no function count: {found}"
    assert n2 and n3


def _build_fmu_help():
    r = subprocess.run(["cargo", "run", "--release", "-q", "-p", "build-fmu", "--", "--help"],
                       cwd=ROOT, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout + r.stderr


def test_platforms_page_lists_build_fmu_s_platforms(built_fmus):
    m = re.search(r"--platforms LIST\s+([a-z0-9_,]+)", _build_fmu_help())
    assert m, "build-fmu --help names no platform list"
    known = set(m[1].split(","))
    text = (ROOT / "docs" / "platforms.md").read_text(encoding="utf-8")
    listed = set(re.findall(r"^\| `([a-z0-9_]+)` \|", text, re.M))
    assert listed == known, f"docs/platforms.md lists {sorted(listed)}, build-fmu {sorted(known)}"


def _models():
    return sorted(p.stem for p in XML2.glob("*.xml"))


def _xml(path):
    return ET.parse(path).getroot()


def _fmi2_counts(model):
    root = _xml(XML2 / f"{model}.xml")
    states = len(root.findall("./ModelStructure/Derivatives/Unknown"))
    return states, int(root.get("numberOfEventIndicators", "0"))


def _fmi3_counts(model):
    """The FMI 3.0 state count at the structural parameters' start values."""
    root = _xml(XML3 / f"{model}.xml")
    variables = {v.get("valueReference"): v for v in root.find("ModelVariables")}
    n = 0
    for d in root.findall("./ModelStructure/ContinuousStateDerivative"):
        size = 1
        for dim in variables[d.get("valueReference")].findall("Dimension"):
            size *= int(dim.get("start") or variables[dim.get("valueReference")].get("start"))
        n += size
    return n, len(root.findall("./ModelStructure/EventIndicator"))


def test_state_and_event_indicator_counts():
    text = (ROOT / "docs" / "fmi2.md").read_text(encoding="utf-8")
    rows = {m[1]: (int(m[2]), int(m[3]))
            for m in re.finditer(r"^\s*\| `(\w+)` \| [^\n]* \| (\d+) \| (\d+) \|\s*$", text, re.M)}
    assert set(rows) == set(_models()), f"docs/fmi2.md's state table lists {sorted(rows)}"
    for model, figures in rows.items():
        assert figures == _fmi2_counts(model), (
            f"docs/fmi2.md: {model} has {figures} (states, event indicators), "
            f"modelDescription/{model}.xml {_fmi2_counts(model)}")
    perf = (ROOT / "docs" / "performance.md").read_text(encoding="utf-8")
    seen = 0
    # the per-call table was measured on the default archives of both versions
    assert "states 2.0 / 3.0" in perf, "docs/performance.md's table header"
    for m in re.finditer(r"^\| (\w+) \((\d+) / (\d+)\) \|", perf, re.M):
        seen += 1
        want = (_fmi2_counts(m[1])[0], _fmi3_counts(m[1])[0])
        assert (int(m[2]), int(m[3])) == want, f"docs/performance.md: {m[0]} (XML: {want})"
    assert seen, "docs/performance.md states no state counts (2.0 / 3.0)"
    for model in _models():
        assert _fmi3_counts(model)[1] == _fmi2_counts(model)[1], model


def _num(text):
    return float(text)


def test_default_experiments_in_the_readme():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    rows = {m[1]: m for m in re.finditer(
        r"^\| \[?`(\w+)`(?:\]\([^)]*\))? \| [^\n]* \| (\S+)\.\.(\S+) s, step (\S+) s \| (\S+) s \|$",
        text, re.M)}
    assert set(rows) == set(_models()), f"README's FMU table lists {sorted(rows)}"
    for model, m in rows.items():
        for path in (XML2 / f"{model}.xml", XML3 / f"{model}.xml"):
            root = _xml(path)
            de = root.find("DefaultExperiment")
            assert (_num(m[2]), _num(m[3]), _num(m[4])) == (
                float(de.get("startTime")), float(de.get("stopTime")), float(de.get("stepSize"))
            ), f"README: {model} '{m[2]}..{m[3]} s, step {m[4]} s', {path.relative_to(ROOT)}: {de.attrib}"
            step = next(v for v in root.find("ModelVariables") if v.get("name") == "solver.step")
            start = step.get("start") or step.find("Real").get("start")
            assert _num(m[5]) == float(start), f"README: {model} solver.step {m[5]}, XML {start}"


def _crates():
    members = tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["members"]
    out = {}
    for member in members:
        pkg = tomllib.loads((ROOT / member / "Cargo.toml").read_text())["package"]
        out[pkg["name"]] = (pkg["version"], pkg["description"])
    return out


def test_crate_table_is_cargo_toml_s():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    section = text[text.index("## Crates"):]
    rows = {m[1]: (m[2], m[3].strip())
            for m in re.finditer(r"^\| `([\w-]+)` \| ([\d.]+) \| (.+) \|$", section, re.M)}
    assert rows == _crates(), f"README's crate table differs from the Cargo.toml files"


def test_generation_tool_version_is_build_fmu_s():
    version = _crates()["build-fmu"][0]
    for path in sorted(XML2.glob("*.xml")) + sorted(XML3.glob("*.xml")):
        tool = _xml(path).get("generationTool")
        assert tool.endswith(f"build-fmu {version}"), f"{path.name}: {tool}"


def _pins():
    pins = {}
    for line in (ROOT / "requirements.txt").read_text().splitlines():
        line = line.split("#")[0].strip()
        if not line:
            continue
        m = re.fullmatch(r"([A-Za-z0-9_.-]+)(\[[^\]]+\])?==([\w.]+)", line)
        assert m, f"requirements.txt: '{line}' is not pinned with =="
        pins[m[1].lower()] = m[3]
    return pins


def test_every_requirement_is_pinned_and_the_docs_name_the_pins():
    pins = _pins()
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text())
    for extra in pyproject["project"]["optional-dependencies"].values():
        for req in extra:
            assert "==" in req, f"pyproject.toml: '{req}' is not pinned"
    names = "|".join(re.escape(n) for n in pins)
    for path, text in _docs_text().items():
        for m in re.finditer(rf"\b({names}) (\d+\.\d+\.\d+)\b", text, re.I):
            assert m[2] == pins[m[1].lower()], (
                f"{path.name}: '{m[0]}', requirements.txt pins {pins[m[1].lower()]}")


# ---------------------------------------------------------------------------------------
# no work history, a short README, links that resolve

HISTORY = [
    re.compile(r"\bissues? #?\d+", re.I),
    re.compile(r"\b(?:first|second|third|fourth|fifth|previous|this|last|next|earlier|later)"
               r" rounds?\b", re.I),
    re.compile(r"\brounds? \d+\b", re.I),
    re.compile(r"(?<![-\w])stop \d+\b", re.I),   # not the option --stop T
]


def test_no_work_history_in_user_documentation():
    found = [f"{p.relative_to(ROOT)}:{text[:m.start()].count(chr(10)) + 1}: {m[0]}"
             for p, text in _docs_text().items() for rx in HISTORY for m in rx.finditer(text)]
    assert not found, f"issue numbers or work rounds in user documentation: {found}"


def test_readme_is_at_most_300_lines():
    n = len((ROOT / "README.md").read_text(encoding="utf-8").splitlines())
    assert n <= 300, f"README.md has {n} lines"


def test_relative_links_resolve():
    bad = []
    for path, text in _docs_text().items():
        for m in re.finditer(r"\]\(([^)\s]+)\)", text):
            target = m[1].split("#")[0]
            if not target or re.match(r"[a-z]+:", target):
                continue
            if not (path.parent / target).exists():
                bad.append(f"{path.relative_to(ROOT)}: {m[1]}")
    assert not bad, f"links to files that do not exist: {bad}"
