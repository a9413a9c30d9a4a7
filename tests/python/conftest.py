"""Shared fixtures: the built FMUs and servo-sim reference runs.

The FMUs are (re)built by build-fmu at the start of every session, into target/fmu (or
$SERVO_FMU_DIR): cargo decides what is stale (the library, the exporter, their
dependencies), so the tests never see archives older than the sources, and the build
packages fresh archives from the library it just built. The list of models is the exporter's
(build-fmu reports every archive it writes); test_tooling.py checks it against
servo_tools.models.MODELS, the one Python copy."""
import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("SERVO_FMU_DIR", ROOT / "target" / "fmu"))
# build-fmu's line per archive: "built    <path> (<size> bytes, <platforms>, GUID <guid>)",
# and on stderr one line per platform library: "build-fmu: linux64  <path>"
_BUILT = re.compile(
    r"^built\s+(?P<path>.+) \((?P<size>\d+) bytes, (?P<platforms>[^,]+), GUID (?P<guid>\S+)\)$")
_LIBRARY = re.compile(r"^build-fmu: linux64\s+(?P<path>\S.*)$", re.M)


def build_fmus(out_dir) -> tuple:
    """Runs build-fmu into out_dir (every platform whose toolchain is installed): (the linux64
    library it packaged, {modelIdentifier: (archive path, GUID)} of the archives in out_dir,
    in the order the exporter wrote them)."""
    r = subprocess.run(
        ["cargo", "run", "--release", "-q", "-p", "build-fmu", "--", "--out", str(out_dir)],
        cwd=ROOT, capture_output=True, text=True,
    )
    if r.returncode != 0:
        raise RuntimeError(f"build-fmu failed ({r.returncode}):\n{r.stdout}{r.stderr}")
    built = {}
    for line in r.stdout.splitlines():
        m = _BUILT.match(line.strip())
        # archives of other sets (target/fmu-aarch64 beside out_dir) are not this set's
        if m and Path(m["path"]).parent == Path(out_dir):
            path = Path(m["path"])
            built[path.stem] = (path, m["guid"])
    lib = _LIBRARY.search(r.stderr)
    if not built or not lib:
        raise RuntimeError(f"build-fmu reported no library or no archive:\n{r.stdout}{r.stderr}")
    return Path(lib["path"]), built


@pytest.fixture(scope="session")
def built_fmus():
    """The session's build: (library, {modelIdentifier: (archive path, GUID)})."""
    return build_fmus(FMU_DIR)


@pytest.fixture(scope="session")
def fmu_dir(built_fmus):
    return FMU_DIR


@pytest.fixture(scope="session")
def fmu_path(fmu_dir):
    return lambda model: str(fmu_dir / f"{model}.fmu")


# build-fmu's FMI 3.0 set: the directory of the 2.0 set with "3" appended to its name
FMU3_DIR = FMU_DIR.with_name(FMU_DIR.name + "3")


@pytest.fixture(scope="session")
def fmu3_path(built_fmus):
    """The FMI 3.0 archive of a model (the session's build writes the 3.0 set beside the
    2.0 one)."""
    def path(model):
        p = FMU3_DIR / f"{model}.fmu"
        assert p.is_file(), f"build-fmu wrote no {p}"
        return str(p)
    return path


def run_servo_sim(tmp_path, preset, *extra):
    out = tmp_path / f"{preset}.csv"
    subprocess.run(
        ["cargo", "run", "--release", "-q", "-p", "servo-model", "--bin", "servo-sim", "--",
         "--preset", preset, "--out", str(out), *extra],
        cwd=ROOT,
        check=True,
        stdout=subprocess.DEVNULL,
    )
    return np.genfromtxt(out, delimiter=",", names=True)


@pytest.fixture(scope="session")
def paper_reference(tmp_path_factory):
    return run_servo_sim(tmp_path_factory.mktemp("sim"), "paper", "--every", "0.01")


# ecospy's native library links against libtbb.so.12, a system package
# (scripts/system-deps.sh). Where it is missing and cannot be installed (not root) a test that
# fails for that reason alone is reported as skipped, with the reason; under CI (CI=true) the
# package is required and the failure stands.
_CI = os.environ.get("CI") == "true"
_SYSTEM_LIBS = {"libtbb.so.12": "libtbb12 (ecospy's native library)"}


def _missing_system_lib(excinfo):
    if excinfo is None or not excinfo.errisinstance((OSError, ImportError)):
        return None
    text = str(excinfo.value)
    return next((what for lib, what in _SYSTEM_LIBS.items() if lib in text), None)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    rep = outcome.get_result()
    what = None if _CI or not rep.failed else _missing_system_lib(call.excinfo)
    if what:
        rep.outcome = "skipped"
        rep.longrepr = (str(item.path), item.location[1] or 0,
                        f"SKIPPED: {what} not installed (sudo bash scripts/system-deps.sh "
                        f"adds it; required under CI=true)")
