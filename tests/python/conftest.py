"""Shared fixtures: the built FMUs (target/fmu, built by scripts/test.sh before pytest or on
demand here) and servo-sim reference runs."""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
FMU_DIR = Path(os.environ.get("SERVO_FMU_DIR", ROOT / "target" / "fmu"))
MODELS = ["HydraulicServo", "TvblfController", "ServoLoop", "PaperExample"]


def _build_fmus():
    subprocess.run(
        ["cargo", "run", "--release", "-q", "-p", "build-fmu", "--", "--out", str(FMU_DIR)],
        cwd=ROOT,
        check=True,
    )


@pytest.fixture(scope="session")
def fmu_dir():
    if not all((FMU_DIR / f"{m}.fmu").exists() for m in MODELS):
        _build_fmus()
    return FMU_DIR


@pytest.fixture(scope="session")
def fmu_path(fmu_dir):
    return lambda model: str(fmu_dir / f"{model}.fmu")


def run_servo_sim(tmp_path, preset, *extra):
    out = tmp_path / f"{preset}.csv"
    subprocess.run(
        ["cargo", "run", "--release", "-q", "--bin", "servo-sim", "--",
         "--preset", preset, "--out", str(out), *extra],
        cwd=ROOT,
        check=True,
        stdout=subprocess.DEVNULL,
    )
    return np.genfromtxt(out, delimiter=",", names=True)


@pytest.fixture(scope="session")
def paper_reference(tmp_path_factory):
    return run_servo_sim(tmp_path_factory.mktemp("sim"), "paper", "--every", "0.01")
