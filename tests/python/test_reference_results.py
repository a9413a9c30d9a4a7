"""Every FMU's results over its default experiment stay what they were, bit for bit.

Each archive of the FMI 2.0 and FMI 3.0 sets is run through the C ABI by
tools/reference/results.c (Co-Simulation from the DefaultExperiment's startTime to stopTime
in steps of its stepSize; every Float64/Real output at every step) and compared with the
committed file tests/data/results/<set>/<modelIdentifier>.txt: the rows every 0.5 s as hex
floats (every bit) and a digest over every output at every step. On linux64 (the machine
the files were written on, and CI's) the comparison is exact; the tolerance on other
platforms is stated by the cross tests.

The files are written by `bash scripts/reference-results.sh` (which runs this module with
--write); they change only when a change of the results is intended, and the commit says
why.
"""
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "results"
HARNESS = ROOT / "tools" / "reference" / "results.c"
SAMPLE_EVERY = 0.5  # seconds between the rows kept in the files
SETS = {"fmi2": "binaries/linux64", "fmi3": "binaries/x86_64-linux"}


def compile_harness(out_dir):
    exe = Path(out_dir) / "results"
    subprocess.run(["gcc", "-O2", "-Wall", "-Werror", "-o", str(exe), str(HARNESS), "-ldl"],
                   check=True)
    return exe


def run(exe, fmu, work):
    """The harness's output for archive `fmu` (the binary and the description unpacked into
    `work`)."""
    work = Path(work)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(work)
    md = ET.parse(work / "modelDescription.xml").getroot()
    version = 3 if md.get("fmiVersion", "").startswith("3") else 2
    binary = next((work / SETS[f"fmi{version}"]).glob("*.so"))
    ex = md.find("DefaultExperiment")
    start, stop, step = (ex.get(k) for k in ("startTime", "stopTime", "stepSize"))
    every = max(1, round(SAMPLE_EVERY / float(step)))
    if version == 2:
        token = md.get("guid")
        vrs = [v.get("valueReference") for v in md.iter("ScalarVariable")
               if v.get("causality") == "output" and v.find("Real") is not None]
        nvalues = len(vrs)
    else:
        token = md.get("instantiationToken")
        outs = [v for v in md.find("ModelVariables")
                if v.tag == "Float64" and v.get("causality") == "output"]
        vrs = [v.get("valueReference") for v in outs]
        nvalues = sum(array_size(v, md) for v in outs)
    r = subprocess.run([str(exe), str(binary), str(version), token, start, stop, step,
                        str(every), str(nvalues), *vrs], capture_output=True, text=True)
    assert r.returncode == 0, f"{fmu}: results harness exited {r.returncode}: {r.stderr}"
    return r.stdout


def array_size(var, md):
    """Elements of an FMI 3.0 variable at the default structural parameters."""
    n = 1
    for d in var.findall("Dimension"):
        if d.get("start") is not None:
            n *= int(d.get("start"))
        else:
            ref = d.get("valueReference")
            sp = next(v for v in md.find("ModelVariables") if v.get("valueReference") == ref)
            n *= int(sp.get("start"))
    return n


def archives(fmu_dirs):
    for name, d in fmu_dirs.items():
        for fmu in sorted(Path(d).glob("*.fmu")):
            if "_" not in fmu.stem:  # the default archives, not the sized grids
                yield name, fmu


def shown(token):
    """A token of the files with its value when it is a hex float."""
    if token.lstrip("-").startswith("0x"):
        return f"{token} ({float.fromhex(token)!r})"
    return token


def first_difference(expected, got):
    """Where `got` first differs from `expected`: line, column and both tokens."""
    for i, (a, b) in enumerate(zip(expected.splitlines(), got.splitlines())):
        if a != b:
            x, y = a.split(), b.split()
            j = next((k for k, (p, q) in enumerate(zip(x, y)) if p != q), min(len(x), len(y)))
            want = shown(x[j]) if j < len(x) else "end of line"
            have = shown(y[j]) if j < len(y) else "end of line"
            return f"line {i + 1}, column {j}: expected {want}, got {have}"
    return f"{len(expected.splitlines())} lines expected, {len(got.splitlines())} got"


@pytest.fixture(scope="module")
def harness(tmp_path_factory):
    return compile_harness(tmp_path_factory.mktemp("harness"))


@pytest.mark.parametrize("fmi", ["fmi2", "fmi3"])
def test_default_experiments_give_the_committed_results(fmi, harness, fmu_dir, tmp_path,
                                                        fmu3_path):
    d = {"fmi2": fmu_dir, "fmi3": Path(fmu3_path("ServoLoop")).parent}[fmi]
    seen = []
    for _, fmu in archives({fmi: d}):
        expected_file = DATA / fmi / f"{fmu.stem}.txt"
        assert expected_file.is_file(), f"no committed results for {fmu.stem}: {expected_file}"
        got = run(harness, fmu, tmp_path / fmi / fmu.stem)
        expected = expected_file.read_text()
        assert got == expected, f"{fmi} {fmu.stem}: {first_difference(expected, got)}"
        seen.append(fmu.stem)
    assert sorted(seen) == sorted(p.stem for p in (DATA / fmi).glob("*.txt")), \
        f"{fmi}: archives {seen} against committed files"


def test_the_comparison_sees_one_bit(harness, fmu_dir, tmp_path):
    """A result that differs in one bit of one value is not the committed one."""
    fmu = Path(fmu_dir) / "PaperExample.fmu"
    got = run(harness, fmu, tmp_path / "w").splitlines()
    values = got[1].split()
    (bits,) = struct.unpack("<Q", struct.pack("<d", float.fromhex(values[1])))
    (values[1],) = struct.unpack("<d", struct.pack("<Q", bits ^ 1))
    values[1] = values[1].hex()
    changed = "\n".join([got[0], " ".join(values), *got[2:]]) + "\n"
    expected = (DATA / "fmi2" / "PaperExample.txt").read_text()
    assert changed != expected and "line 2, column 1" in first_difference(expected, changed)


def write(out, fmu_dirs):
    """Writes the files of every default archive in fmu_dirs ({set name: directory})."""
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        exe = compile_harness(tmp)
        for name, fmu in archives(fmu_dirs):
            dest = Path(out) / name / f"{fmu.stem}.txt"
            dest.parent.mkdir(parents=True, exist_ok=True)
            dest.write_text(run(exe, fmu, Path(tmp) / name / fmu.stem))
            print(f"wrote {dest}")


if __name__ == "__main__":
    # python3 tests/python/test_reference_results.py --write OUT FMU2_DIR FMU3_DIR
    if len(sys.argv) != 5 or sys.argv[1] != "--write":
        sys.exit(__doc__)
    write(sys.argv[2], {"fmi2": sys.argv[3], "fmi3": sys.argv[4]})
