"""Builds tools/load_fmu/RodLoad.py into RodLoad.fmu with `pythonfmu build` (a different
exporter than build-fmu), rebuilding only when the script changed.

    python tools/load_fmu/build_load.py [DEST_DIR]      (default: target/load)
"""
import hashlib
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
SCRIPT = HERE / "RodLoad.py"


def build_load_fmu(dest=ROOT / "target" / "load"):
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    fmu = dest / "RodLoad.fmu"
    stamp = dest / "RodLoad.sha256"
    want = hashlib.sha256(SCRIPT.read_bytes()).hexdigest()
    if fmu.exists() and stamp.exists() and stamp.read_text() == want:
        return fmu
    pythonfmu = Path(sys.executable).with_name("pythonfmu")
    cmd = [str(pythonfmu)] if pythonfmu.exists() else [sys.executable, "-m", "pythonfmu"]
    subprocess.run(cmd + ["build", "-f", str(SCRIPT), "-d", str(dest)], check=True,
                   stdout=subprocess.DEVNULL)
    stamp.write_text(want)
    return fmu


if __name__ == "__main__":
    print(build_load_fmu(*(sys.argv[1:2] or [])))
