"""RodLoad, a third-party load FMU: the PythonFMU script RodLoad.py next to this file, built
into RodLoad.fmu with `pythonfmu build` (a different exporter than build-fmu), rebuilt only
when the script changed.

    servo-load-fmu [DEST_DIR]      (default: target/load of the checkout)

RodLoad.py is not imported by this package: pythonfmu copies it into the FMU's resources and
the FMU's embedded interpreter imports it there.
"""
from __future__ import annotations

import argparse
import hashlib
import subprocess
import sys
from pathlib import Path

from ..system import project_root

SCRIPT = Path(__file__).resolve().parent / "RodLoad.py"


def build_load_fmu(dest=None) -> Path:
    """DEST/RodLoad.fmu (default DEST: <checkout>/target/load), built unless a stamp shows it
    was built from the current script."""
    dest = Path(dest) if dest is not None else project_root() / "target" / "load"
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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="builds RodLoad.fmu with pythonfmu")
    ap.add_argument("dest_dir", nargs="?", default=None)
    print(build_load_fmu(ap.parse_args(argv).dest_dir))
    return 0
