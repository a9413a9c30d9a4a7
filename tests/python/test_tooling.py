"""The test setup itself and the package: the FMUs under test are built from the current
sources (issue 15 item 8: the fixture used to rebuild only missing archives), the model
list has one Python copy that matches the exporter, and the Python tooling is one installed
package that never edits sys.path (item 13)."""
import ast
import os
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

from servo_tools.models import MODELS

from conftest import ROOT, build_fmus

COMMITTED_XML = ROOT / "modelDescription"


def _guid(xml: bytes) -> str:
    m = re.search(rb'guid="([^"]+)"', xml)
    assert m, "no guid attribute"
    return m.group(1).decode()


def test_model_list_is_the_exporters(built_fmus):
    """servo_tools.models.MODELS is exactly what build-fmu writes (same order) and what is
    committed in modelDescription/."""
    assert tuple(built_fmus[1]) == MODELS
    assert sorted(p.stem for p in COMMITTED_XML.glob("*.xml")) == sorted(MODELS)


def test_session_archives_hold_the_library_cargo_just_built(built_fmus, fmu_dir):
    """Every archive under test carries the release library of the current sources and the
    GUID of the committed model description: stale archives cannot be tested."""
    library, built = built_fmus
    lib = library.read_bytes()
    for model in MODELS:
        with zipfile.ZipFile(fmu_dir / f"{model}.fmu") as z:
            assert z.read(f"binaries/linux64/{model}.so") == lib, f"{model}.fmu holds a stale library"
            guid = _guid(z.read("modelDescription.xml"))
        assert guid == built[model][1] == _guid((COMMITTED_XML / f"{model}.xml").read_bytes())


def test_stale_archives_are_rebuilt_even_when_newer_than_the_sources(tmp_path, fmu_dir):
    """Archives that exist but do not match the sources (one a truncated copy, one an old
    build of another model, one garbage; all with mtimes in the future, so no timestamp rule
    would touch them) are replaced by the fixture's build; a missing one is written."""
    good = {m: (fmu_dir / f"{m}.fmu").read_bytes() for m in MODELS}  # the session's build
    stale = {
        MODELS[0]: good[MODELS[0]][: len(good[MODELS[0]]) // 2],
        MODELS[1]: good[MODELS[2]],
        MODELS[2]: b"not an FMU",
    }
    future = 4102444800  # 2100-01-01
    for model, data in stale.items():
        p = tmp_path / f"{model}.fmu"
        p.write_bytes(data)
        os.utime(p, (future, future))
    _, built = build_fmus(tmp_path)
    assert tuple(built) == MODELS
    for model in MODELS:
        assert _members(tmp_path / f"{model}.fmu") == _members(fmu_dir / f"{model}.fmu"), \
            f"{model}.fmu was not rebuilt"


def _members(fmu) -> dict:
    """The archive's members and contents, without the build time (the exporter stamps the
    last commit's time, which may differ between two builds of the same sources)."""
    with zipfile.ZipFile(fmu) as z:
        return {n: re.sub(rb'generationDateAndTime="[^"]*"', b"", z.read(n)) for n in z.namelist()}


# ---------------------------------------------------------------------------------------
# the package


def _python_files():
    skip = {".venv", "target", ".git", "fuzz", "node_modules"}
    for dirpath, dirnames, filenames in os.walk(ROOT):
        dirnames[:] = [d for d in dirnames if d not in skip and not d.startswith(".")]
        for f in filenames:
            if f.endswith(".py"):
                yield Path(dirpath) / f


def test_no_python_file_manipulates_sys_path():
    """No module of the repository touches sys.path (no module reaches another through it):
    no `sys.path` expression and no site.addsitedir, found in the syntax trees."""
    offenders = []
    files = list(_python_files())
    assert any(p.name == "conftest.py" for p in files) and len(files) > 10
    for path in files:
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if (isinstance(node, ast.Attribute) and node.attr == "path"
                    and isinstance(node.value, ast.Name) and node.value.id == "sys") or (
                    isinstance(node, (ast.Attribute, ast.Name))
                    and getattr(node, "attr", getattr(node, "id", None)) == "addsitedir"):
                offenders.append(f"{path.relative_to(ROOT)}:{node.lineno}")
    assert offenders == [], offenders


def test_package_is_installed_from_this_checkout():
    import servo_tools

    assert Path(servo_tools.__file__).resolve().parent == ROOT / "tools" / "servo_tools"


@pytest.mark.parametrize("command", ["servo-sweep", "servo-ssp", "servo-osp", "servo-figures",
                                     "servo-load-fmu", "servo-icons", "servo-cosim",
                                     "servo-preset"])
def test_console_commands_are_installed_and_answer_help(command):
    exe = Path(sys.executable).with_name(command)
    r = subprocess.run([str(exe), "--help"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.startswith(f"usage: {command}"), r.stdout


def test_parse_sets_rejects_malformed_overrides():
    from servo_tools.cli import parse_sets

    assert parse_sets(["controller.constraint.c1=0.03", "load.on=true", "plant.n=3"]) == {
        "controller": {"constraint.c1": 0.03}, "load": {"on": True}, "plant": {"n": 3}}
    for bad in ("controller=1", "nodot", ".x=1"):
        with pytest.raises(ValueError, match="instance.variable=value"):
            parse_sets([bad])


def _package_imports():
    """{module: {modules of servo_tools it imports}} from the sources (relative imports,
    also those inside functions)."""
    top = ROOT / "tools"
    graph = {}
    for path in sorted((top / "servo_tools").rglob("*.py")):
        parts = list(path.relative_to(top).with_suffix("").parts)
        is_pkg = parts[-1] == "__init__"
        mod = ".".join(parts[:-1] if is_pkg else parts)
        package = mod.split(".") if is_pkg else mod.split(".")[:-1]
        deps = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.ImportFrom) and node.level:
                base = package[:len(package) - (node.level - 1)]
                if node.module:
                    deps.add(".".join(base + node.module.split(".")))
                else:
                    deps.update(".".join(base + [a.name]) for a in node.names)
        graph[mod] = deps
    return graph


def test_the_package_has_no_import_circles():
    """No module of servo_tools imports, directly or through others, one that imports it
    back (a package counts as its __init__)."""
    graph = _package_imports()
    assert "servo_tools.cosim" in graph and "servo_tools.system" in graph["servo_tools.cosim"]
    state, circles = {}, []

    def visit(m, path):
        state[m] = "open"
        for d in sorted(graph.get(m, ())):
            if d not in graph:
                continue
            if state.get(d) == "open":
                circles.append(path[path.index(d):] + [d])
            elif d not in state:
                visit(d, path + [d])
        state[m] = "done"

    for m in graph:
        if m not in state:
            visit(m, [m])
    assert circles == [], circles
