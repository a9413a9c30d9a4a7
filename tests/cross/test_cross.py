"""The FMUs where they will run: win64 under wine, aarch64 Linux under qemu-aarch64.

tests/cross/harness.c (one source) is built with gcc, x86_64-w64-mingw32-gcc and
aarch64-linux-gnu-gcc. For every platform it loads each FMU's binary from the unzipped
archive (target/fmu: linux64 + win64; target/fmu-aarch64/<id>-aarch64-linux.fmu: aarch64 in
binaries/aarch64-linux),
checks the exports, the full lifecycle and a bad-input subset, and runs the default
experiment of ServoLoop and PaperExample (0..50 s). The results are compared with linux64:

- aarch64 and win64: bit-identical. Rust's arithmetic is IEEE 754 without contraction on
  every target, and every transcendental function of the models is the libm crate's
  (src/math.rs), compiled into the library: no platform libm is called (the DLL imports no
  maths from msvcrt.dll, the .so none from glibc's libm: test_no_platform_maths). With the
  platform libm, win64 differed from linux64 by up to 8e-14 of a variable's range.

A crash, a missing symbol, a failed check or a differing number fails. Run by
scripts/cross-test.sh (after build-fmu); needs scripts/cross-toolchain.sh.
"""
import os
import shutil
import struct
import subprocess
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("SERVO_FMU_DIR", ROOT / "target" / "fmu"))
AARCH64_DIR = Path(os.environ.get("SERVO_FMU_AARCH64_DIR", f"{FMU_DIR}-aarch64"))
MODELS = ["HydraulicServo", "TvblfController", "ServoLoop", "PaperExample"]
EXPERIMENTS = ["ServoLoop", "PaperExample"]
TRANSCENDENTAL = {"sin", "cos", "tan", "exp", "log", "pow", "atan", "atan2", "tanh", "sinh",
                  "cosh", "log10", "exp2", "log2", "asin", "acos", "cbrt", "hypot", "expm1",
                  "log1p", "sincos"}

PLATFORMS = {
    # name: (compiler, extra flags, binary folder in archive, library extension)
    "linux64": ("gcc", ["-ldl", "-lm"], "linux64", "so"),
    "win64": ("x86_64-w64-mingw32-gcc", ["-static"], "win64", "dll"),
    "aarch64": ("aarch64-linux-gnu-gcc", ["-ldl", "-lm"], "aarch64-linux", "so"),
}


def archive_dir(platform):
    return AARCH64_DIR if platform == "aarch64" else FMU_DIR


def archive(platform, model):
    """The FMI 2.0 archive of `model` for `platform` (aarch64: <id>-aarch64-linux.fmu)."""
    suffix = "-aarch64-linux" if platform == "aarch64" else ""
    return archive_dir(platform) / f"{model}{suffix}.fmu"


@pytest.fixture(scope="session")
def work(tmp_path_factory):
    for p in ("linux64", "aarch64"):
        missing = [m for m in MODELS if not archive(p, m).is_file()]
        assert not missing, (
            f"{archive_dir(p)}: no archives for {missing}; build them with "
            "cargo run --release -p build-fmu -- --platforms linux64,win64,aarch64")
    return tmp_path_factory.mktemp("cross")


@pytest.fixture(scope="session")
def harness(work):
    """platform -> path of the harness built for it."""
    out = {}
    src = ROOT / "tests" / "cross" / "harness.c"
    for p, (cc, flags, _, _) in PLATFORMS.items():
        exe = work / ("harness-%s%s" % (p, ".exe" if p == "win64" else ""))
        subprocess.run([cc, "-std=c11", "-O2", "-Wall", "-Wextra", "-Werror", "-o", str(exe),
                        str(src), *flags], check=True)
        out[p] = exe
    return out


@pytest.fixture(scope="session")
def unzipped(work):
    """(platform, model) -> (library, modelDescription.xml) from the unzipped archive."""
    out = {}
    for p, (_, _, folder, ext) in PLATFORMS.items():
        for m in MODELS:
            d = work / p / m
            with zipfile.ZipFile(archive(p, m)) as z:
                z.extractall(d)
            out[p, m] = (d / "binaries" / folder / f"{m}.{ext}", d / "modelDescription.xml")
    return out


def host_path(platform, path):
    """The path as the harness on `platform` sees it (wine: drive Z: is /)."""
    path = str(Path(path).resolve())
    return "Z:" + path.replace("/", "\\") if platform == "win64" else path


def run_harness(harness, platform, *args):
    exe = str(harness[platform])
    cmd = {"linux64": [exe],
           "win64": ["bash", str(ROOT / "scripts" / "cross-wine.sh"), exe],
           # no -L: with the multiarch libc6:arm64 installed, -L /usr/aarch64-linux-gnu hangs
           "aarch64": ["qemu-aarch64", exe]}[platform]
    r = subprocess.run(cmd + [host_path(platform, a) if isinstance(a, Path) else a for a in args],
                       capture_output=True, text=True, timeout=900)
    return r


_runs = {}


def experiment(harness, unzipped, platform, model):
    """The parsed default-experiment run: (header, rows as tuples of floats, end line)."""
    if (platform, model) not in _runs:
        lib, xml = unzipped[platform, model]
        r = run_harness(harness, platform, "run", lib, xml)
        assert r.returncode == 0, f"{platform} {model}: exit {r.returncode}\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}"
        lines = r.stdout.splitlines()
        header, end = lines[0].split(), lines[-1]
        rows = [tuple(struct.unpack("<d", struct.pack("<Q", int(w, 16)))[0] for w in l.split()[1:])
                for l in lines[1:-1]]
        assert all(l.startswith("r ") for l in lines[1:-1]), f"{platform} {model}: {lines[-3:]}"
        _runs[platform, model] = (header, rows, end)
    return _runs[platform, model]


def test_archives_carry_the_platforms():
    from fmpy.validation import validate_fmu
    for m in MODELS:
        for p in ("linux64", "aarch64"):
            assert validate_fmu(str(archive(p, m))) == [], f"fmpy validate {archive(p, m)}"
        with zipfile.ZipFile(FMU_DIR / f"{m}.fmu") as z:
            names = z.namelist()
            xml = z.read("modelDescription.xml")
            dll = z.read(f"binaries/win64/{m}.dll")
            so = z.read(f"binaries/linux64/{m}.so")
        assert f"binaries/linux64/{m}.so" in names and f"binaries/win64/{m}.dll" in names
        assert so[:4] == b"\x7fELF" and struct.unpack_from("<H", so, 18)[0] == 62, "x86_64 ELF"
        pe = struct.unpack_from("<I", dll, 0x3C)[0]
        assert dll[:2] == b"MZ" and dll[pe:pe + 4] == b"PE\0\0"
        assert struct.unpack_from("<H", dll, pe + 4)[0] == 0x8664, "x86_64 PE"
        # no link time in the COFF header (--no-insert-timestamp): reproducible bytes
        assert struct.unpack_from("<I", dll, pe + 8)[0] == 0, "PE TimeDateStamp set"
        with zipfile.ZipFile(archive("aarch64", m)) as z:
            assert sorted(z.namelist()) == sorted(
                n.replace("/linux64/", "/aarch64-linux/") for n in names if "/win64/" not in n)
            assert z.read("modelDescription.xml") == xml, "same description in both sets"
            arm = z.read(f"binaries/aarch64-linux/{m}.so")
        assert struct.unpack_from("<H", arm, 18)[0] == 183, "aarch64 ELF in the aarch64 set"


@pytest.mark.parametrize("platform", list(PLATFORMS))
@pytest.mark.parametrize("model", MODELS)
def test_lifecycle_and_bad_input(harness, unzipped, platform, model):
    lib, xml = unzipped[platform, model]
    r = run_harness(harness, platform, "check", lib, xml)
    print(f"{platform} {model}: {r.stdout.splitlines()[-1] if r.stdout else ''}")
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout}\n{r.stderr[-3000:]}"
    checks = [l.split()[1] for l in r.stdout.splitlines() if l.startswith("check ")]
    failed = [l for l in r.stdout.splitlines() if l.startswith("check ") and not l.endswith(" ok")]
    assert not failed, failed
    assert {"exports", "initialize", "serialize", "bad-unknown-vr", "bad-corrupt-image",
            "usable-after-errors", "terminate"} <= set(checks)
    if platform != "linux64":
        native = run_harness(harness, "linux64", "check", *unzipped["linux64", model])
        assert native.stdout == r.stdout, "the same checks and counts as on linux64"


def compare(native, other):
    """Per output: (name, max |difference|, range of the native values)."""
    (h0, rows0, end0), (h1, rows1, end1) = native, other
    assert h0 == h1 and end0 == end1, (h0, h1, end0, end1)
    assert len(rows0) == len(rows1) > 1
    names = ["t"] + h0[h0.index("outputs") + 1:]
    out = []
    for j, name in enumerate(names):
        a = [r[j] for r in rows0]
        b = [r[j] for r in rows1]
        diff = max(abs(x - y) if x != y else 0.0 for x, y in zip(a, b))
        scale = max(abs(x) for x in a)
        out.append((name, diff, scale))
    return out


@pytest.mark.parametrize("platform", ["aarch64", "win64"])
@pytest.mark.parametrize("model", EXPERIMENTS)
def test_platform_reproduces_linux64_bit_for_bit(harness, unzipped, model, platform):
    native = experiment(harness, unzipped, "linux64", model)
    other = experiment(harness, unzipped, platform, model)
    stats = compare(native, other)
    differing = [s for s in stats if s[1] != 0.0]
    print(f"{platform} {model}: {len(native[1])} points x {len(stats)} values, "
          f"{'bit-identical' if not differing else 'DIFFERENT'}")
    assert len(native[1]) == len(other[1]) > 1000, "the whole experiment on both"
    assert native[1] == other[1], f"differs from linux64: {differing}"


def test_no_platform_maths(unzipped):
    """No transcendental function comes from the platform: the win64 DLL imports none from
    msvcrt.dll (or any DLL), the linux64 and aarch64 libraries none from libm.so (the
    models' maths is the libm crate's, compiled in)."""
    lib, _ = unzipped["win64", "ServoLoop"]
    dump = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", str(lib)], capture_output=True,
                          text=True, check=True).stdout
    imported, dll = set(), None
    for line in dump.splitlines():
        s = line.strip()
        if s.startswith("DLL Name:"):
            dll = s.split(":", 1)[1].strip().lower()
        elif s.startswith("The Export Tables"):
            dll = None
        elif dll is not None and len(s.split()) == 3 and s.split()[1].isdigit():
            imported.add(s.split()[2])
    assert "calloc" in imported, f"import table not parsed: {sorted(imported)}"
    assert not imported & TRANSCENDENTAL, f"win64 maths imports: {sorted(imported & TRANSCENDENTAL)}"
    for platform in ("linux64", "aarch64"):
        lib, _ = unzipped[platform, "ServoLoop"]
        dyn = subprocess.run(["objdump", "-T", str(lib)], capture_output=True, text=True,
                             check=True).stdout
        undefined = {l.split()[-1].split("@")[0] for l in dyn.splitlines() if "*UND*" in l}
        assert "calloc" in undefined or "malloc" in undefined, f"{platform}: {sorted(undefined)}"
        maths = undefined & TRANSCENDENTAL
        assert not maths, f"{platform} maths from the platform libm: {sorted(maths)}"


def test_tools_present():
    for tool in ("gcc", "x86_64-w64-mingw32-gcc", "aarch64-linux-gnu-gcc", "qemu-aarch64",
                 "x86_64-w64-mingw32-objdump"):
        assert shutil.which(tool), f"{tool} missing: bash scripts/cross-toolchain.sh"
