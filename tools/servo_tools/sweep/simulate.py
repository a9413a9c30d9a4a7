"""Worker side: run samples on a reused FMU instance.

Each worker process keeps, in module-level state, one extracted copy of the FMU per FMU
content (keyed by the SHA-256 of the .fmu bytes, so a rebuilt FMU at the same path is not
mistaken for the old one) and one instantiated `fmpy.fmi2.FMU2Slave` per thread. A sample
is then: `fmi2Reset` (except right after `fmi2Instantiate`), `fmi2SetReal` of its
parameters, `fmi2SetupExperiment`, `fmi2EnterInitializationMode`,
`fmi2ExitInitializationMode`, `fmi2DoStep` to the stop time at the output interval with
`fmi2GetReal`/`fmi2GetBoolean` of the monitored outputs after each step, `fmi2Terminate`.
If anything goes wrong beyond what `fmi2Reset` recovers (an exception that is not an FMI
status, or a failing `fmi2Reset`), the instance is freed and a fresh one is made for the
next sample.

The FMU's logger callback appends to a per-instance list that is cleared at the start of
each sample, so every sample carries exactly its own messages.

Nothing here depends on Dask: `run_chunk` is a plain function (the runner maps it), and
`run_sample` can be called directly (the tests do).
"""
from __future__ import annotations

import atexit
import ctypes
import hashlib
import math
import os
import shutil
import tempfile
import threading
import time
import zipfile
from dataclasses import dataclass, field

import numpy as np

# monitored outputs, in the order of the rows recorded at each communication point
REAL_OUTPUTS = (
    "x1", "x2", "x3", "z1", "z2", "z3",
    "ka1", "ka2", "ka3", "kb1", "kb2", "kb3",
    "u", "barrier_usage",
)
BOOL_OUTPUTS = ("constraints_ok",)
_IX = {n: k for k, n in enumerate(REAL_OUTPUTS)}

# per-sample metrics, in CSV order (after the sample index and the parameters)
METRICS = (
    "ok", "status", "failed_call", "t_end",
    "state_margin1", "state_margin2", "state_margin3",
    "error_margin1", "error_margin2", "error_margin3",
    "min_state_margin_rel", "min_error_margin_rel",
    "max_abs_z1", "rms_z1", "max_abs_u",
    "n_warnings", "message", "warning",
)

FMI_STATUS = ("ok", "warning", "discard", "error", "fatal", "pending")


# --------------------------------------------------------------------------------------
# model description helpers (used by the client and by the workers)


def read_model(fmu: str):
    from fmpy import read_model_description

    return read_model_description(fmu)


def nominal_values(md) -> dict[str, float]:
    """Start values of the Real parameters."""
    out = {}
    for v in md.modelVariables:
        if v.type == "Real" and v.causality == "parameter" and v.start is not None:
            out[v.name] = float(v.start)
    return out


def check_parameters(md, names) -> None:
    """Raise ValueError unless every name is a Real parameter of the FMU (settable before
    initialization)."""
    by_name = {v.name: v for v in md.modelVariables}
    for n in names:
        v = by_name.get(n)
        if v is None:
            close = [k for k in by_name if n.split(".")[-1] in k][:5]
            hint = f" (did you mean {', '.join(close)}?)" if close else ""
            raise ValueError(f"{n!r} is not a variable of {md.modelName}{hint}")
        if v.causality != "parameter" or v.type != "Real":
            raise ValueError(
                f"{n!r} is a {v.type} {v.causality} of {md.modelName}; only Real parameters can be varied"
            )


# --------------------------------------------------------------------------------------
# per-worker state


@dataclass
class _Instance:
    slave: object
    callbacks: object          # keeps the ctypes callback structure alive
    logger: object             # keeps the CFUNCTYPE alive
    log: list = field(default_factory=list)
    fresh: bool = True         # just instantiated: no fmi2Reset needed
    samples: int = 0


@dataclass
class _Extracted:
    directory: str
    md: object
    real_vrs: object           # ctypes arrays of value references
    bool_vrs: object
    param_vr: dict


_lock = threading.Lock()
_extracted: dict[str, _Extracted] = {}
_tls = threading.local()
_counter = 0


def _work_dir() -> str:
    try:  # inside a Dask worker: its local directory, removed with the worker
        from distributed import get_worker

        base = get_worker().local_directory
    except Exception:  # noqa: BLE001 - plain process (tests, no Dask)
        base = None
    return tempfile.mkdtemp(prefix="sweep-fmu-", dir=base)


def _extract(fmu_bytes: bytes, key: str) -> _Extracted:
    with _lock:
        e = _extracted.get(key)
        if e is not None:
            return e
        from fmpy import read_model_description
        from fmpy.fmi2 import fmi2ValueReference

        directory = _work_dir()
        path = os.path.join(directory, "model.fmu")
        with open(path, "wb") as f:
            f.write(fmu_bytes)
        unzip = os.path.join(directory, "unzipped")
        with zipfile.ZipFile(path) as z:
            z.extractall(unzip)
        md = read_model_description(unzip)
        by_name = {v.name: v for v in md.modelVariables}
        missing = [n for n in REAL_OUTPUTS + BOOL_OUTPUTS if n not in by_name]
        if missing:
            raise ValueError(f"{md.modelName} lacks the monitored outputs {missing}")
        real = (fmi2ValueReference * len(REAL_OUTPUTS))(*[by_name[n].valueReference for n in REAL_OUTPUTS])
        boo = (fmi2ValueReference * len(BOOL_OUTPUTS))(*[by_name[n].valueReference for n in BOOL_OUTPUTS])
        pvr = {v.name: v.valueReference for v in md.modelVariables if v.causality == "parameter" and v.type == "Real"}
        e = _Extracted(unzip, md, real, boo, pvr)
        _extracted[key] = e
        atexit.register(shutil.rmtree, directory, True)
        return e


def _new_instance(e: _Extracted) -> _Instance:
    global _counter
    from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
    from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
    from fmpy import calloc, free

    with _lock:
        _counter += 1
        name = f"sweep{os.getpid()}_{_counter}"
    log: list = []

    def logger(env, instance_name, status, category, message):
        log.append((
            int(status),
            category.decode("utf-8", "replace") if category else "",
            message.decode("utf-8", "replace") if message else "",
        ))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    try:  # fmpy's native proxy formats printf-style messages before they reach Python
        from fmpy.logging import addLoggerProxy

        addLoggerProxy(ctypes.byref(cb))
    except Exception:  # noqa: BLE001 - messages then arrive unformatted
        pass
    slave = FMU2Slave(
        guid=e.md.guid,
        unzipDirectory=e.directory,
        modelIdentifier=e.md.coSimulation.modelIdentifier,
        instanceName=name,
    )
    slave.instantiate(callbacks=cb, loggingOn=False)
    return _Instance(slave, cb, cb.logger, log)


def _instance(fmu_bytes: bytes, key: str) -> tuple[_Extracted, _Instance]:
    e = _extract(fmu_bytes, key)
    per_thread = getattr(_tls, "instances", None)
    if per_thread is None:
        per_thread = _tls.instances = {}
    inst = per_thread.get(key)
    if inst is None:
        inst = per_thread[key] = _new_instance(e)
    return e, inst


def _drop_instance(key: str) -> None:
    per_thread = getattr(_tls, "instances", {})
    inst = per_thread.pop(key, None)
    if inst is not None:
        try:
            inst.slave.freeInstance()
        except Exception:  # noqa: BLE001 - it is being thrown away
            pass


def worker_stats() -> dict:
    """For diagnostics and tests: how many extractions and instances this process holds."""
    per_thread = getattr(_tls, "instances", {})
    return {
        "pid": os.getpid(),
        "extracted": len(_extracted),
        "instances_this_thread": len(per_thread),
        "samples_this_thread": {k[:12]: v.samples for k, v in per_thread.items()},
    }


def fmu_key(fmu_bytes: bytes) -> str:
    return hashlib.sha256(fmu_bytes).hexdigest()


# --------------------------------------------------------------------------------------
# one sample


def _time_grid(stop_time: float, interval: float) -> np.ndarray:
    """Communication points 0, h, 2h, ... and stop_time (a shorter last step if the stop
    time is not a multiple of h). Computed as k*h, not accumulated."""
    n = max(1, math.ceil(stop_time / interval - 1e-9))
    t = np.arange(n + 1, dtype=float) * interval
    t[-1] = stop_time
    return t


def _metrics(rows: np.ndarray, flags: np.ndarray) -> dict:
    """Margins and errors over the recorded communication points."""
    out = {}
    if len(rows) == 0:
        for i in (1, 2, 3):
            out[f"state_margin{i}"] = math.nan
            out[f"error_margin{i}"] = math.nan
        for k in ("min_state_margin_rel", "min_error_margin_rel", "max_abs_z1", "rms_z1", "max_abs_u"):
            out[k] = math.nan
        return out
    x = rows[:, [_IX["x1"], _IX["x2"], _IX["x3"]]]
    z = rows[:, [_IX["z1"], _IX["z2"], _IX["z3"]]]
    ka = rows[:, [_IX["ka1"], _IX["ka2"], _IX["ka3"]]]
    kb = rows[:, [_IX["kb1"], _IX["kb2"], _IX["kb3"]]]
    sm = (kb - np.abs(x)).min(axis=0)
    em = (ka - np.abs(z)).min(axis=0)
    for i in range(3):
        out[f"state_margin{i + 1}"] = float(sm[i])
        out[f"error_margin{i + 1}"] = float(em[i])
    with np.errstate(divide="ignore", invalid="ignore"):
        out["min_state_margin_rel"] = float((1.0 - np.abs(x) / kb).min())
        out["min_error_margin_rel"] = float((1.0 - np.abs(z) / ka).min())
    z1 = rows[:, _IX["z1"]]
    out["max_abs_z1"] = float(np.abs(z1).max())
    out["rms_z1"] = float(np.sqrt(np.mean(z1 * z1)))
    out["max_abs_u"] = float(np.abs(rows[:, _IX["u"]]).max())
    return out


def _fold_reported_crossing(out: dict, message: str) -> None:
    """A barrier crossing stops the FMU at its last consistent time, where every recorded
    margin is still positive; the crossing itself is only in the log message
    ("... |z3| >= k_a3 with z3 = 3.9e-1, k_a3 = 2.08e-1 ..."). Fold it into the margin of
    that index so that a crossed barrier shows as a margin <= 0."""
    import re

    m = re.search(
        r"\|z(\d)\| >= k_a\1 with z\1 = ([-+0-9.eE]+|NaN|-?inf), k_a\1 = ([-+0-9.eE]+|NaN|-?inf)",
        message,
    )
    if not m:
        return
    i, z, ka = int(m.group(1)), float(m.group(2)), float(m.group(3))
    if i not in (1, 2, 3):
        return
    margin = ka - abs(z)
    key = f"error_margin{i}"
    if not (out[key] <= margin):  # also replaces NaN
        out[key] = margin
    if ka != 0:
        rel = 1.0 - abs(z) / ka
        if not (out["min_error_margin_rel"] <= rel):
            out["min_error_margin_rel"] = rel


def _sample(e: _Extracted, inst: _Instance, params: dict[str, float], stop_time: float, interval: float) -> dict:
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import fmi2Boolean, fmi2LastSuccessfulTime, fmi2Real, fmi2Terminated

    s = inst.slave
    inst.log.clear()
    if not inst.fresh:
        s.reset()  # raises on failure; the caller then replaces the instance
    inst.fresh = False
    inst.samples += 1

    grid = _time_grid(stop_time, interval)
    nr, nb = len(REAL_OUTPUTS), len(BOOL_OUTPUTS)
    rows = np.empty((len(grid), nr))
    flags = np.empty((len(grid), nb), dtype=bool)
    rbuf = (fmi2Real * nr)()
    bbuf = (fmi2Boolean * nb)()
    rview = np.frombuffer(rbuf, dtype=np.float64)
    comp = s.component

    status, failed_call, t_end, k = "ok", "", 0.0, 0

    def record(j):
        s.fmi2GetReal(comp, e.real_vrs, nr, rbuf)
        s.fmi2GetBoolean(comp, e.bool_vrs, nb, bbuf)
        rows[j] = rview
        flags[j] = [bool(b) for b in bbuf]

    phase = "fmi2SetReal"
    try:
        if params:
            names = list(params)
            s.setReal([e.param_vr[n] for n in names], [float(params[n]) for n in names])
        phase = "fmi2SetupExperiment"
        s.setupExperiment(startTime=float(grid[0]), stopTime=float(grid[-1]))
        phase = "fmi2EnterInitializationMode"
        s.enterInitializationMode()
        phase = "fmi2ExitInitializationMode"
        s.exitInitializationMode()
        phase = "fmi2GetReal"
        record(0)
        k = 1
        do_step = s.fmi2DoStep
        for j in range(1, len(grid)):
            t0 = grid[j - 1]
            phase = "fmi2DoStep"
            do_step(comp, t0, grid[j] - t0, 1)
            phase = "fmi2GetReal"
            record(j)
            k = j + 1
        t_end = float(grid[-1])
        phase = "fmi2Terminate"
        s.terminate()
    except FMICallException as ex:
        status = FMI_STATUS[ex.status] if 0 <= ex.status < len(FMI_STATUS) else f"status{ex.status}"
        failed_call = ex.function
        if ex.function == "fmi2DoStep" and ex.status == 2:  # Discard
            try:
                terminated = s.getBooleanStatus(fmi2Terminated)
                t_end = float(s.getRealStatus(fmi2LastSuccessfulTime))
            except FMICallException:
                terminated, t_end = False, float(grid[k - 1])
            if not terminated:
                status = "discard-not-terminated"
            if k < len(rows):
                try:  # the outputs at the last successful time (readable in stepFailed)
                    record(k)
                    k += 1
                except FMICallException:
                    pass
            try:
                s.terminate()
            except FMICallException:
                pass
        elif k > 0:
            t_end = float(grid[k - 1])

    out = {"status": status, "failed_call": failed_call, "t_end": t_end}
    out.update(_metrics(rows[:k], flags[:k]))
    log = list(inst.log)
    bad = [m for (st, _, m) in log if st >= 2]
    warnings = [m for (st, _, m) in log if st == 1]
    message = " | ".join(bad)
    if status != "ok" and not message:
        message = f"{failed_call} returned {status} (the FMU logged nothing)"
    out["message"] = message
    out["n_warnings"] = len(warnings)
    out["warning"] = warnings[0] if warnings else ""
    if bad:
        _fold_reported_crossing(out, message)
    all_flags = bool(flags[:k].all()) if k else False
    out["ok"] = bool(status == "ok" and t_end == float(grid[-1]) and all_flags)
    if status == "ok" and not all_flags:
        out["status"] = "constraint"
        out["message"] = "constraints_ok was false at a communication point although every step returned OK"
    return out


def run_sample(fmu_bytes: bytes, key: str, index: int, params: dict[str, float], stop_time: float,
               interval: float) -> tuple[dict, dict]:
    """One sample on this thread's cached instance. Never raises: a failure of any kind is
    a result with `ok = False`. Returns (record, timing)."""
    t0, c0 = time.perf_counter(), time.thread_time()
    try:
        e, inst = _instance(fmu_bytes, key)
    except Exception as ex:  # noqa: BLE001 - cannot even load the FMU: report it per sample
        rec = {"status": "exception", "failed_call": "instantiate", "t_end": math.nan, "ok": False,
               "message": f"{type(ex).__name__}: {ex}", "n_warnings": 0, "warning": ""}
        rec.update(_metrics(np.empty((0, len(REAL_OUTPUTS))), np.empty((0, 1), dtype=bool)))
        return _finish(index, params, rec), _timing(index, t0, c0, False)
    reused = not inst.fresh
    try:
        rec = _sample(e, inst, params, stop_time, interval)
        if rec["status"] in ("fatal", "exception"):
            _drop_instance(key)
    except Exception as ex:  # noqa: BLE001 - reset failed or an unexpected error: new instance next time
        log = " | ".join(m for (st, _, m) in inst.log if st >= 2)
        _drop_instance(key)
        rec = {"status": "exception", "failed_call": "", "t_end": math.nan, "ok": False,
               "message": f"{type(ex).__name__}: {ex}" + (f" | {log}" if log else ""),
               "n_warnings": 0, "warning": ""}
        rec.update(_metrics(np.empty((0, len(REAL_OUTPUTS))), np.empty((0, 1), dtype=bool)))
    return _finish(index, params, rec), _timing(index, t0, c0, reused)


def _timing(index, t0, c0, reused):
    return {"sample": int(index), "seconds": time.perf_counter() - t0,
            "cpu_seconds": time.thread_time() - c0, "pid": os.getpid(), "reused": reused}


def _finish(index, params, rec):
    out = {"sample": int(index)}
    out.update({k: float(v) for k, v in params.items()})
    for m in METRICS:
        out[m] = rec[m]
    return out


def run_chunk(fmu_bytes: bytes, key: str, indices, names, values, stop_time: float, interval: float):
    """Run several samples in a row (one Dask task). `values[r]` holds the parameters of
    sample `indices[r]` in the order of `names`."""
    records, timings = [], []
    for idx, row in zip(indices, values):
        rec, tim = run_sample(fmu_bytes, key, int(idx), dict(zip(names, row)), stop_time, interval)
        records.append(rec)
        timings.append(tim)
    return records, timings
