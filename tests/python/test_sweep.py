"""servo-sweep (servo_tools.sweep): the Monte Carlo sweep of ServoLoop on Dask.

Pure parts (ranges, design, CSV, summary) without an FMU; the worker side (one reused
FMU2Slave with fmi2Reset) against fmpy's own simulate_fmu; and the CLI end to end on a
LocalCluster and on a separately started `dask scheduler` + `dask worker`.
"""
import csv
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from servo_tools.sweep import report, sampling, simulate

# the installed console command, in the same environment as the tests
SWEEP = str(Path(sys.executable).with_name("servo-sweep"))
DEFAULTS = ["load.m", "oil.Bv", "valve.Kf", "supply.Ps", "disturbance.w_amp"]
MARGINS = [f"state_margin{i}" for i in (1, 2, 3)] + [f"error_margin{i}" for i in (1, 2, 3)]
NOMINAL = {"load.m": 40.0, "oil.Bv": 2e8, "valve.Kf": 1.2e-8, "supply.Ps": 7e6, "disturbance.w_amp": 2e-7}


# ---------------------------------------------------------------------------------------
# ranges and design


def test_parse_vary_absolute_percent_and_scaled_forms():
    assert sampling.parse_vary("load.m=20:60") == sampling.Vary("load.m", 20.0, 60.0)
    assert sampling.parse_vary("solver.step=1e-3:1e-3") == sampling.Vary("solver.step", 1e-3, 1e-3)
    v = sampling.parse_vary("supply.Ps=10%", NOMINAL)
    assert (v.lo, v.hi) == pytest.approx((6.3e6, 7.7e6))
    v = sampling.parse_vary("disturbance.w_amp=*0:3", NOMINAL)
    assert (v.lo, v.hi) == pytest.approx((0.0, 6e-7))
    v = sampling.parse_vary("x=-2.5e-1:+.5")
    assert (v.lo, v.hi) == (-0.25, 0.5)


@pytest.mark.parametrize("bad", ["load.m", "load.m=60:20", "load.m=a:b", "=1:2", "load.m=1:inf", "q=5%"])
def test_parse_vary_rejects_bad_specs(bad):
    with pytest.raises(ValueError):
        sampling.parse_vary(bad, NOMINAL)


def test_default_ranges_are_30_percent_and_0_to_3x_disturbance():
    r = {v.name: v for v in sampling.default_ranges(NOMINAL)}
    assert list(r) == DEFAULTS
    for n in ["load.m", "oil.Bv", "valve.Kf", "supply.Ps"]:
        assert (r[n].lo, r[n].hi) == pytest.approx((0.7 * NOMINAL[n], 1.3 * NOMINAL[n]))
    assert (r["disturbance.w_amp"].lo, r["disturbance.w_amp"].hi) == pytest.approx((0.0, 6e-7))


def test_vary_replaces_a_default_in_place_and_appends_others():
    r = sampling.build_ranges(["solver.step=1e-3:1e-3", "load.m=10:20"], NOMINAL)
    assert [v.name for v in r] == DEFAULTS + ["solver.step"]
    assert (r[0].lo, r[0].hi) == (10.0, 20.0)
    only = sampling.build_ranges(["load.m=10:20"], NOMINAL, use_defaults=False)
    assert [v.name for v in only] == ["load.m"]
    with pytest.raises(ValueError, match="twice"):
        sampling.build_ranges(["load.m=1:2", "load.m=3:4"], NOMINAL)
    with pytest.raises(ValueError, match="nothing to vary"):
        sampling.build_ranges([], NOMINAL, use_defaults=False)


@pytest.mark.parametrize("n", [1, 7, 200])
def test_latin_hypercube_has_one_sample_per_stratum_in_every_dimension(n):
    u = sampling.unit_design(n, 5, seed=3, method="lhs")
    assert u.shape == (n, 5)
    assert ((u >= 0) & (u < 1)).all()
    for j in range(5):
        assert sorted(np.floor(u[:, j] * n).astype(int)) == list(range(n))


def test_design_is_a_pure_function_of_seed_and_method():
    r = sampling.default_ranges(NOMINAL)
    a = sampling.design(r, 50, seed=11)
    assert np.array_equal(a, sampling.design(r, 50, seed=11))
    assert not np.array_equal(a, sampling.design(r, 50, seed=12))
    b = sampling.design(r, 50, seed=11, method="random")
    assert np.array_equal(b, sampling.design(r, 50, seed=11, method="random"))
    assert not np.array_equal(a, b)
    for j, v in enumerate(r):
        assert (a[:, j] >= v.lo).all() and (a[:, j] <= v.hi).all()
        assert (b[:, j] >= v.lo).all() and (b[:, j] <= v.hi).all()
    # plain random samples are not stratified (with 50 samples a gap is all but certain)
    assert any(len(set(np.floor(sampling.unit_design(50, 5, 11, "random")[:, j] * 50))) < 50 for j in range(5))


def test_degenerate_range_gives_exactly_its_value():
    r = [sampling.Vary("solver.step", 1e-3, 1e-3), sampling.Vary("load.m", 30.0, 50.0)]
    x = sampling.design(r, 9, seed=0)
    assert (x[:, 0] == 1e-3).all()
    with pytest.raises(ValueError):
        sampling.unit_design(0, 2, 0)
    with pytest.raises(ValueError):
        sampling.unit_design(3, 2, 0, method="sobol")


# ---------------------------------------------------------------------------------------
# CSV and summary


def _record(i, ok=True, **kw):
    r = {"sample": i, "load.m": 40.0 + i / 3, "ok": ok, "status": "ok" if ok else "discard",
         "failed_call": "" if ok else "fmi2DoStep", "t_end": 1.0, "n_warnings": 0,
         "message": "" if ok else 'barrier crossed, "z3" = 1e-1, k_a3', "warning": ""}
    for k, c in enumerate(report.MARGIN_COLUMNS + report.ERROR_COLUMNS):
        r[c] = 0.1 * (i + 1) + k * 1e-17 + 1 / 3
    r.update(kw)
    return r


def test_csv_round_trips_every_value_exactly(tmp_path):
    recs = [_record(0), _record(1, ok=False, error_margin3=-0.25), _record(2, ok=False, max_abs_u=math.nan)]
    path = tmp_path / "r.csv"
    report.write_csv(path, recs, ["load.m"])
    with open(path) as f:
        header = next(csv.reader(f))
    assert header == report.columns(["load.m"])
    back = report.read_csv(path)
    assert len(back) == 3
    for a, b in zip(recs, back):
        for k in header:
            if isinstance(a[k], float) and math.isnan(a[k]):
                assert math.isnan(b[k])
            else:
                assert a[k] == b[k], k
    assert report.sidecar(path, ".png") == tmp_path / "r.png"


def test_plot_axes_carry_units(tmp_path):
    recs = [_record(i, ok=i != 2, **{"load.m": 30.0 + i, "net.grid1": 1 + i, "t_end": 1.0})
            for i in range(4)]
    ranges = [sampling.Vary("load.m", 30, 33), sampling.Vary("net.grid1", 1, 4)]
    labels = report.plot(tmp_path / "p.png", recs, ranges, units={"load.m": "kg"})
    assert labels[:2] == ["load.m [kg]", "net.grid1 [-]"]
    assert any("[-]" in y for y in labels[2:]) and "max |z1| [mm]" in labels
    assert "time reached [s]" in labels  # a sample failed
    assert (tmp_path / "p.png").stat().st_size > 10_000


def test_summary_fraction_status_counts_and_percentiles():
    recs = [_record(i, ok=i % 4 != 0, rms_z1=float(i)) for i in range(101)]
    recs[3]["rms_z1"] = math.nan
    s = report.summarize(recs)
    assert s["n"] == 101 and s["n_ok"] == 75
    assert s["fraction_ok"] == pytest.approx(75 / 101)
    assert s["by_status"] == {"ok": 75, "discard": 26}
    st = s["stats"]["rms_z1"]
    assert st["n"] == 100
    x = np.array([i for i in range(101) if i != 3], dtype=float)
    assert st["p5"] == np.percentile(x, 5) and st["p50"] == np.percentile(x, 50) and st["p95"] == np.percentile(x, 95)
    text = report.summary_text(s, [sampling.Vary("load.m", 28, 52)])
    assert "75 (74.3 %)" in text and "rms_z1" in text and "load.m" in text


def test_a_reported_barrier_crossing_becomes_a_negative_margin():
    out = {"error_margin3": 0.001, "min_error_margin_rel": 0.01}
    simulate._fold_reported_crossing(
        out, "fmi2DoStep: step [0.19, 0.2] s stopped: barrier crossed at t = 0.193 s: |z3| >= k_a3 with "
             "z3 = 3.9029855922874235e-1, k_a3 = 2.0822048916409772e-1 (the sampled loop ...)")
    assert out["error_margin3"] == pytest.approx(2.0822048916409772e-1 - 3.9029855922874235e-1)
    assert out["min_error_margin_rel"] == pytest.approx(1 - 3.9029855922874235e-1 / 2.0822048916409772e-1)
    keep = {"error_margin1": 0.5, "min_error_margin_rel": 0.5}
    simulate._fold_reported_crossing(keep, "stroke limit at t = 1 s: chamber 1 volume V1 = 0e0 m3 <= 0")
    assert keep == {"error_margin1": 0.5, "min_error_margin_rel": 0.5}


# ---------------------------------------------------------------------------------------
# the worker side on the real FMU


@pytest.fixture(scope="module")
def loop_fmu(fmu_path):
    path = fmu_path("ServoLoop")
    data = Path(path).read_bytes()
    return path, data, simulate.fmu_key(data)


def _run(loop_fmu, params, stop=1.0, index=0):
    _, data, key = loop_fmu
    rec, timing = simulate.run_sample(data, key, index, params, stop, 1e-2)
    return rec, timing


def test_sample_metrics_agree_with_fmpy_simulate_fmu(loop_fmu):
    """The worker's own doStep/getReal loop against fmpy's simulate_fmu on a fresh
    extraction: same trajectories at the communication points => same metrics."""
    from fmpy import simulate_fmu

    params = {"load.m": 33.0, "supply.Ps": 8.1e6, "disturbance.w_amp": 5e-7}
    rec, _ = _run(loop_fmu, params, stop=2.0)
    outs = ["x1", "x2", "x3", "z1", "z2", "z3", "ka1", "ka2", "ka3", "kb1", "kb2", "kb3", "u", "constraints_ok"]
    r = simulate_fmu(loop_fmu[0], stop_time=2.0, output_interval=1e-2, start_values=params, output=outs)
    assert len(r) == 201 and r["time"][-1] == pytest.approx(2.0)
    assert rec["ok"] and rec["status"] == "ok" and rec["t_end"] == 2.0
    for i in (1, 2, 3):
        assert rec[f"state_margin{i}"] == pytest.approx(np.min(r[f"kb{i}"] - np.abs(r[f"x{i}"])), rel=1e-12, abs=1e-15)
        assert rec[f"error_margin{i}"] == pytest.approx(np.min(r[f"ka{i}"] - np.abs(r[f"z{i}"])), rel=1e-12, abs=1e-15)
    assert rec["max_abs_z1"] == pytest.approx(np.max(np.abs(r["z1"])), rel=1e-12)
    assert rec["rms_z1"] == pytest.approx(np.sqrt(np.mean(r["z1"] ** 2)), rel=1e-12)
    assert rec["max_abs_u"] == pytest.approx(np.max(np.abs(r["u"])), rel=1e-12)
    assert rec["load.m"] == 33.0 and rec["sample"] == 0


def test_reused_instance_after_failures_reproduces_a_fresh_instance(loop_fmu):
    """fmi2Reset between samples: after an init error and a barrier crossing the same
    instance gives bit-identical records; a brand-new instance gives the same too."""
    _, _, key = loop_fmu
    params = {"load.m": 47.0, "oil.Bv": 1.5e8, "valve.Kf": 1.45e-8, "disturbance.w_amp": 4e-7}
    simulate._drop_instance(key)
    first, t_first = _run(loop_fmu, params)
    assert first["ok"], first["message"]
    assert not t_first["reused"]
    # in range but against a cross-parameter check (A stroke < V01): refused at init
    bad_init, t_bad = _run(loop_fmu, {"cylinder.stroke": 1.0})
    assert t_bad["reused"]
    assert bad_init["status"] == "error" and not bad_init["ok"]
    assert bad_init["failed_call"] == "fmi2ExitInitializationMode"
    assert "invalid parameter" in bad_init["message"]
    crossing, _ = _run(loop_fmu, {"solver.step": 1e-3})
    assert crossing["status"] == "discard" and not crossing["ok"]
    again, t_again = _run(loop_fmu, params)
    assert t_again["reused"]
    assert again == first
    simulate._drop_instance(key)
    fresh, t_fresh = _run(loop_fmu, params)
    assert not t_fresh["reused"]
    assert fresh == first
    assert simulate.worker_stats()["extracted"] >= 1


def test_failures_are_records_with_status_call_and_message(loop_fmu):
    neg, _ = _run(loop_fmu, {"load.m": -5.0})
    assert (neg["ok"], neg["status"], neg["failed_call"]) == (False, "error", "fmi2SetReal")
    assert "load.m" in neg["message"] and "min" in neg["message"]
    assert all(math.isnan(neg[m]) for m in MARGINS)

    cross, _ = _run(loop_fmu, {"solver.step": 1e-3})
    assert (cross["ok"], cross["status"], cross["failed_call"]) == (False, "discard", "fmi2DoStep")
    assert 0.0 < cross["t_end"] < 1.0
    assert "barrier crossed" in cross["message"] and "fmi2Terminated = true" in cross["message"]
    assert min(cross[f"error_margin{i}"] for i in (1, 2, 3)) <= 0.0
    assert cross["min_error_margin_rel"] <= 0.0

    # an unknown value reference is an FMU error too, not an exception of the sweep
    stray, _ = simulate.run_sample(loop_fmu[1], loop_fmu[2], 5, {"no.such": 1.0}, 1.0, 1e-2)
    assert not stray["ok"] and stray["status"] == "exception" and "no.such" in stray["message"]
    ok, _ = _run(loop_fmu, {})
    assert ok["ok"] and ok["message"] == ""


# ---------------------------------------------------------------------------------------
# the CLI on a LocalCluster


def _sweep(tmp_path, name, *args, plot=False, timeout=120):
    out = tmp_path / f"{name}.csv"
    r = subprocess.run([SWEEP, "--out", str(out), "--quiet", *([] if plot else ["--no-plot"]),
                        *args], capture_output=True, text=True, timeout=timeout, cwd=tmp_path)
    assert r.returncode == 0, r.stdout + r.stderr
    return out, r.stdout


@pytest.fixture(scope="module")
def small_sweep(loop_fmu, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sweep")
    out, stdout = _sweep(tmp, "plot2", "--fmu", loop_fmu[0], "--samples", "8", "--workers", "2",
                         "--stop-time", "1", "--seed", "7", plot=True)
    return out, stdout


def test_cli_small_sweep_columns_ranges_and_consistency(small_sweep, loop_fmu):
    out, stdout = small_sweep
    with open(out) as f:
        header = next(csv.reader(f))
    assert header == ["sample", *DEFAULTS, *simulate.METRICS]
    rows = report.read_csv(out)
    assert [r["sample"] for r in rows] == list(range(8))
    nominal = simulate.nominal_values(simulate.read_model(loop_fmu[0]))
    for v in sampling.default_ranges(nominal):
        x = np.array([r[v.name] for r in rows])
        assert (x >= v.lo).all() and (x <= v.hi).all(), v
        assert len(set(np.floor((x - v.lo) / (v.hi - v.lo) * 8).astype(int))) == 8  # LHS strata
    for r in rows:
        margins = [r[m] for m in MARGINS]
        if r["ok"]:
            assert all(math.isfinite(m) for m in margins)
            assert r["t_end"] == 1.0 and r["status"] == "ok" and r["message"] == ""
            assert 0 < r["rms_z1"] <= r["max_abs_z1"] and r["max_abs_u"] > 0
        assert r["ok"] == all(m > 0 for m in margins), r
    assert "all constraints kept to the end" in stdout and "p50" in stdout
    assert out.with_name("plot2.png").stat().st_size > 10_000
    timing = list(csv.DictReader(open(out.with_name("plot2.timing.csv"))))
    assert len(timing) == 8 and len({t["pid"] for t in timing}) <= 2
    assert sum(t["reused_instance"] == "0" for t in timing) <= 2  # one instance per worker


def test_cli_same_seed_same_csv_with_1_and_2_workers(small_sweep, loop_fmu, tmp_path):
    out2, _ = small_sweep
    out1, _ = _sweep(tmp_path, "w1", "--fmu", loop_fmu[0], "--samples", "8", "--workers", "1",
                     "--stop-time", "1", "--seed", "7")
    assert out1.read_bytes() == out2.read_bytes()
    other, _ = _sweep(tmp_path, "seed8", "--fmu", loop_fmu[0], "--samples", "8", "--workers", "1",
                      "--stop-time", "1", "--seed", "8")
    assert other.read_bytes() != out2.read_bytes()


def test_cli_failing_samples_are_reported_not_fatal(loop_fmu, tmp_path):
    """At a 1 ms internal step the loop crosses its barrier in most samples; negative
    masses are rejected by fmi2SetReal and m = 0 by fmi2ExitInitializationMode. The sweep
    completes with a row per sample, each failure with its status and the FMU's message."""
    out, stdout = _sweep(tmp_path, "fail", "--fmu", loop_fmu[0], "--samples", "8", "--workers", "2",
                         "--stop-time", "1", "--seed", "7", "--vary", "solver.step=1e-3:1e-3",
                         "--vary", "load.m=-10:50")
    rows = report.read_csv(out)
    assert [r["sample"] for r in rows] == list(range(8))
    assert all(r["solver.step"] == 1e-3 for r in rows)
    by = {}
    for r in rows:
        by.setdefault(r["status"], []).append(r)
        assert r["ok"] == all(r[m] > 0 for m in MARGINS), r
        if not r["ok"]:
            assert r["message"]
    assert by.get("error") and by.get("discard"), {k: len(v) for k, v in by.items()}
    for r in by["error"]:
        assert r["load.m"] < 0 and r["failed_call"] == "fmi2SetReal" and "load.m" in r["message"]
    for r in by["discard"]:
        assert r["failed_call"] == "fmi2DoStep" and r["t_end"] < 1.0
        assert "barrier crossed" in r["message"]
    assert "by status:" in stdout and "discard" in stdout

    # in range (load.m = 0 is refused at fmi2SetReal now) but against A stroke < V01
    out0, _ = _sweep(tmp_path, "zero", "--fmu", loop_fmu[0], "--samples", "2", "--workers", "1",
                     "--stop-time", "1", "--no-defaults", "--vary", "cylinder.stroke=1:1")
    for r in report.read_csv(out0):
        assert (r["ok"], r["status"], r["failed_call"]) == (False, "error", "fmi2ExitInitializationMode")
        assert "invalid parameter" in r["message"]


def test_cli_rejects_unknown_parameters_and_bad_arguments(loop_fmu, tmp_path):
    r = subprocess.run([SWEEP, "--fmu", loop_fmu[0], "--samples", "2", "--out",
                        str(tmp_path / "x.csv"), "--vary", "load.mass=1:2"], capture_output=True, text=True)
    assert r.returncode != 0 and "load.mass" in r.stderr and "not a variable" in r.stderr
    r = subprocess.run([SWEEP, "--fmu", loop_fmu[0], "--samples", "2", "--out",
                        str(tmp_path / "x.csv"), "--vary", "yd=1:2"], capture_output=True, text=True)
    assert r.returncode != 0 and "only Real parameters" in r.stderr
    assert not (tmp_path / "x.csv").exists()


# ---------------------------------------------------------------------------------------
# an existing cluster: `dask scheduler` + `dask worker` started separately


def test_cli_against_an_existing_scheduler(loop_fmu, tmp_path, small_sweep):
    """The workers run in a directory without the project (sweep_lib reaches them by
    Client.upload_file, the FMU by a broadcast); the CSV equals the LocalCluster one."""
    dask = str(Path(sys.executable).with_name("dask"))
    sfile = tmp_path / "scheduler.json"
    env = {**os.environ, "PYTHONPATH": ""}
    procs = []
    try:
        procs.append(subprocess.Popen([dask, "scheduler", "--scheduler-file", str(sfile), "--port", "0",
                                       "--dashboard-address", ":0", "--no-show"], cwd=tmp_path, env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        deadline = time.time() + 30
        while not sfile.exists() and time.time() < deadline:
            time.sleep(0.1)
        address = json.loads(sfile.read_text())["address"]
        procs.append(subprocess.Popen([dask, "worker", address, "--nworkers", "2", "--nthreads", "1",
                                       "--no-dashboard"], cwd=tmp_path, env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        from distributed import Client

        with Client(address, timeout=30) as c:
            c.wait_for_workers(2, timeout=30)
        out, stdout = _sweep(tmp_path, "remote", "--fmu", loop_fmu[0], "--samples", "8", "--stop-time", "1",
                             "--seed", "7", "--scheduler", address)
        assert out.read_bytes() == small_sweep[0].read_bytes()
        assert "2 worker thread(s)" in stdout
        # what the workers ran came from the uploaded zip, not from this environment's install
        with Client(address, timeout=30) as c:
            where = c.run(lambda: __import__("servo_tools.sweep.simulate").sweep.simulate.__file__)
        assert len(where) == 2 and all(".zip" in f for f in where.values()), where
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in reversed(procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
