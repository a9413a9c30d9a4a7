"""servo-figures (servo_tools.paper_figures): the reference derivatives it draws, the summary
it prints, and the figures it writes, from an fmpy run and from a servo-sim CSV."""
import numpy as np
import pytest
from fmpy import read_model_description

from servo_tools import paper_figures as pf

from conftest import run_servo_sim


def test_reference_derivatives_match_finite_differences():
    t = np.linspace(0.05, 12.0, 20001)
    dt = t[1] - t[0]
    r = pf.reference(t, 40.0, 0.4 * np.pi)
    for n in (1, 2, 3):
        fd = np.gradient(r[n - 1], dt, edge_order=2)
        scale = np.max(np.abs(r[n]))
        assert np.max(np.abs(fd[5:-5] - r[n][5:-5])) < 1e-5 * scale, n
    # yd(0) = 0 and yd'(0) = 0 (the factor 1 - e^-t), yd''(0) = 2 Ad wd
    r0 = pf.reference(np.array([0.0]), 40.0, 0.4 * np.pi)
    assert r0[0][0] == 0.0 and abs(r0[1][0]) < 1e-12
    assert r0[2][0] == pytest.approx(2 * 40.0 * 0.4 * np.pi)


def test_reference_is_the_fmus_yd(fmu_path):
    """The analytic y_d drawn in Figures 1-3 is the FMU's own y_d output."""
    res = pf.simulate(fmu_path("PaperExample"), 2.0)
    sv = pf.start_values(fmu_path("PaperExample"))
    r = pf.reference(res["time"], float(sv["reference.Ad"]), float(sv["reference.wd"]))
    np.testing.assert_allclose(res["yd"], r[0], atol=1e-9 * 40)


def test_summary_margins():
    t = np.linspace(0, 1, 11)
    z = 0.1 * np.sin(t)
    rec = {"time": t, "u": -3 * t, "z1": z, "z2": 2 * z, "z3": 3 * z}
    for i in (1, 2, 3):
        rec[f"x{i}"] = i * np.cos(t)
        rec[f"kb{i}"] = np.full_like(t, 2.0 * i)
        rec[f"ka{i}"] = np.full_like(t, 1.0)
    s = pf.summary(rec, "PaperExample")
    assert s["min(kb2 - abs(x2))"] == pytest.approx(4.0 - 2.0)
    assert s["min(ka3 - abs(z3))"] == pytest.approx(1.0 - 0.3 * np.sin(1.0))
    assert s["max abs(z1)"] == pytest.approx(0.1 * np.sin(1.0))
    assert s["RMS z1 over 0..1 s"] == pytest.approx(np.sqrt(np.mean(z ** 2)))
    assert not any(k.startswith("RMS z1 over") and k != "RMS z1 over 0..1 s" for k in s)
    assert s["max abs(u) [V]"] == pytest.approx(3.0)
    # ServoLoop is SI: positions are reported in mm
    s2 = pf.summary(rec, "ServoLoop")
    assert s2["max abs(z1)"] == pytest.approx(1e3 * s["max abs(z1)"])
    table = pf.summary_table({"PaperExample": s, "ServoLoop": s2})
    lines = table.splitlines()
    assert all(line.count("|") == 4 for line in lines), table  # no stray '|' in a cell
    assert "| RMS z1 over 0..1 s [mm] |" in table


def test_summary_labels_the_rms_windows():
    """A 50 s run: RMS z1 over the whole run and over 40..50 s, each labelled."""
    t = np.linspace(0.0, 50.0, 5001)
    z = np.where(t > 40.0, 0.1, 1.0)
    rec = {"time": t, "u": 0 * t, "z1": z, "z2": z, "z3": z}
    for i in (1, 2, 3):
        rec[f"x{i}"] = 0 * t
        rec[f"kb{i}"] = rec[f"ka{i}"] = np.full_like(t, 5.0)
    s = pf.summary(rec, "PaperExample")
    assert s["RMS z1 over 40..50 s"] == pytest.approx(np.sqrt(np.mean(z[t >= 40.0] ** 2)))
    assert s["RMS z1 over 0..50 s"] == pytest.approx(np.sqrt(np.mean(z ** 2)))
    assert s["RMS z1 over 40..50 s"] < 0.2 < s["RMS z1 over 0..50 s"]
    assert pf.zoom_start(t) == 1.0 and pf.zoom_start(np.linspace(0, 2, 5)) == pytest.approx(0.2)


def test_figures_from_fmpy_and_from_servo_sim(fmu_dir, tmp_path):
    out = tmp_path / "out"
    assert pf.main(["--fmu-dir", str(fmu_dir), "--out", str(out), "--stop-time", "2"]) == 0
    for model in ("PaperExample", "ServoLoop"):
        data = np.genfromtxt(out / f"{model}.csv", delimiter=",", names=True)
        assert data["time"][-1] == pytest.approx(2.0)
        md = read_model_description(str(fmu_dir / f"{model}.fmu"))
        assert {"x1", "z3", "W3", "u"} <= set(data.dtype.names)
        assert md.modelName == model
    figs = sorted(p.name for p in (out / "figures").glob("*.png"))
    for prefix in ("paper", "servo"):
        for n in range(1, 7):
            assert any(f.startswith(f"{prefix}_fig{n}_") for f in figs), (prefix, n, figs)
    assert all((out / "figures" / f).stat().st_size > 10_000 for f in figs)
    assert "min(ka1 - abs(z1))" in (out / "summary.md").read_text()
    # the same figures from servo-sim's CSV (column t, same names)
    sim = tmp_path / "sim"
    sim.mkdir()
    run_servo_sim(sim, "paper", "--stop", "2", "--every", "0.01")
    out2 = tmp_path / "out2"
    assert pf.main(["--fmu-dir", str(fmu_dir), "--out", str(out2), "--csv",
                    str(sim / "paper.csv"), "--model", "PaperExample"]) == 0
    assert len(list((out2 / "figures").glob("paper_fig*.png"))) >= 6
    a = np.genfromtxt(out / "PaperExample.csv", delimiter=",", names=True)
    b = pf.read_csv(sim / "paper.csv")
    dev = pf.compare(a, b)
    assert dev["x1"] < 1e-6 * 40 and dev["z3"] < 1e-6 * 150, dev
