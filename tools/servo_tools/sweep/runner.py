"""Dask orchestration: a LocalCluster on this machine or an existing scheduler.

The FMU's bytes are broadcast to every worker once (`Client.scatter(broadcast=True)`), so
workers on other machines need no shared file system; each worker extracts them once (see
`simulate`). The samples go out in chunks (one task per chunk) so that Dask's per-task cost
stays small next to the simulations, with several chunks per worker thread for balance.
Results come back in completion order and are sorted by sample index, so the output does
not depend on the number of workers or on scheduling.
"""
from __future__ import annotations

import logging
import math
import os
import sys
import tempfile
import time
import zipfile
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import simulate

SWEEP_DIR = Path(__file__).resolve().parent        # servo_tools/sweep
TOP_DIR = SWEEP_DIR.parent                         # servo_tools


@dataclass
class SweepResult:
    records: list           # per sample, sorted by sample index (deterministic)
    timings: list           # per sample wall-clock data (not deterministic)
    wall_seconds: float     # from the first submitted task to the last result
    setup_seconds: float    # cluster start/connect + upload + broadcast
    n_workers: int
    n_threads: int


def _package_zip(directory: str) -> str:
    """Zip servo_tools/__init__.py and this subpackage so `Client.upload_file` can ship them
    to the workers (the worker imports `servo_tools` from the zip, which then comes first
    on its path)."""
    path = os.path.join(directory, f"{TOP_DIR.name}.zip")
    with zipfile.ZipFile(path, "w") as z:
        z.write(TOP_DIR / "__init__.py", f"{TOP_DIR.name}/__init__.py")
        for f in sorted(SWEEP_DIR.glob("*.py")):
            z.write(f, f"{TOP_DIR.name}/{SWEEP_DIR.name}/{f.name}")
    return path


@contextmanager
def dask_client(scheduler: str | None = None, workers: int | None = None):
    """A connected `distributed.Client`: to `scheduler` if given, else to a new
    `LocalCluster` of `workers` single-threaded worker processes (default: the number of
    cores). A LocalCluster with processes must be created under an
    `if __name__ == '__main__'` guard (the workers are spawned)."""
    from distributed import Client, LocalCluster

    if scheduler:
        client = Client(scheduler)
        try:
            yield client
        finally:
            client.close()
        return
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(
        n_workers=n,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.ERROR,
    )
    client = Client(cluster)
    try:
        yield client
    finally:
        client.close()
        cluster.close()


def _chunks(n: int, n_threads: int, chunk: int | None) -> list[np.ndarray]:
    if chunk is None:  # about 8 tasks per worker thread, at most 50 samples per task
        chunk = max(1, min(50, math.ceil(n / (8 * max(1, n_threads)))))
    return [np.arange(a, min(n, a + chunk)) for a in range(0, n, chunk)]


def run_sweep(
    client,
    fmu: str,
    names: list[str],
    values: np.ndarray,
    stop_time: float,
    interval: float,
    chunk: int | None = None,
    progress=None,
) -> SweepResult:
    """Run sample i = row i of `values` (columns in the order of `names`) on the client's
    workers. Never raises for a failing sample (it is a record with ok = False)."""
    from distributed import as_completed

    t_setup = time.perf_counter()
    fmu_bytes = Path(fmu).read_bytes()
    key = simulate.fmu_key(fmu_bytes)
    with tempfile.TemporaryDirectory() as tmp:
        client.upload_file(_package_zip(tmp))
    info = client.scheduler_info()
    n_workers = len(info["workers"])
    n_threads = sum(w.get("nthreads", 1) for w in info["workers"].values())
    if n_workers == 0:
        raise RuntimeError("the Dask cluster has no workers")
    data = client.scatter(fmu_bytes, broadcast=True, hash=False)
    setup = time.perf_counter() - t_setup

    n = len(values)
    t0 = time.perf_counter()
    futures = []
    for idx in _chunks(n, n_threads, chunk):
        futures.append(client.submit(
            simulate.run_chunk, data, key, idx.tolist(), list(names), values[idx].tolist(),
            float(stop_time), float(interval), pure=False,
        ))
    records, timings = [], []
    done = 0
    for fut in as_completed(futures):
        recs, tims = fut.result()
        records.extend(recs)
        timings.extend(tims)
        done += len(recs)
        if progress:
            progress(done, n)
    wall = time.perf_counter() - t0
    records.sort(key=lambda r: r["sample"])
    timings.sort(key=lambda r: r["sample"])
    if [r["sample"] for r in records] != list(range(n)):
        raise RuntimeError("lost or duplicated samples")  # cannot happen unless Dask misbehaves
    return SweepResult(records, timings, wall, setup, n_workers, n_threads)


class progress_printer:
    """The sweep's progress: a tqdm bar over the samples on the client (tqdm is imported
    here only: the workers never import this), called as show(done, total); close() ends
    it (also when all samples are done)."""

    def __init__(self, stream=sys.stderr):
        self.stream = stream
        self.bar = None

    def __call__(self, done, total):
        if self.bar is None:
            from tqdm import tqdm
            self.bar = tqdm(total=total, desc="samples", unit="sim", file=self.stream,
                            mininterval=0.5 if self.stream.isatty() else 10.0)
        self.bar.update(done - self.bar.n)
        if done == total:
            self.close()

    def close(self):
        if self.bar is not None:
            self.bar.close()
            self.bar = None
