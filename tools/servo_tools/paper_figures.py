"""The paper's Figures 1-6 and a constraint summary, from PaperExample and ServoLoop runs.

    servo-figures [--fmu-dir target/fmu] [--out out] [--stop-time 50]
                  [--csv FILE.csv --model PaperExample|ServoLoop]

Without --csv it simulates PaperExample and ServoLoop through fmpy (0..stop time, output
interval 0.01 s), writes out/<Model>.csv, draws out/figures/<prefix>_fig<N>_*.png
(prefix "paper" for PaperExample, "servo" for ServoLoop) and prints the summary table,
also written to out/summary.md. With --csv it draws from an existing result file instead:
an fmpy CSV (column "time") or a servo-sim CSV (column "t"; model PaperExample for
--preset paper, ServoLoop for --preset physical).

Figures (paper.md):
  1  (a) x1 (dashed) and y_d (solid) with +-k_b1   (b) tracking error z1 with +-k_a1
  2  (a) x2 and y_d'  with +-k_b2                   (b) virtual-control error z2 with +-k_a2
  3  (a) x3 and y_d'' with +-k_b3                   (b) virtual-control error z3 with +-k_a3
  4  the phase portrait of the errors z1, z2, z3
  5  the adaptive weights W1, W2, W3
  6  the control u: (a) the whole run, (b) zoomed past the start-up transient
y_d's derivatives come from the reference of model.md [M7] (y_d = Ad atan(sin(wd t))
(1 - e^-t)) with Ad, wd read from the FMU's modelDescription.xml.
PaperExample is in mm, mm/s, mm/s^2; ServoLoop (SI) is drawn in the same mm units.
"""
from __future__ import annotations

import argparse
from math import comb
from pathlib import Path

import numpy as np

from .system import default_fmu_dir, project_root

OUTPUTS = ["yd", "x1", "x2", "x3", "z1", "z2", "z3", "ka1", "ka2", "ka3", "kb1", "kb2", "kb3",
           "u", "W1", "W2", "W3", "PL"]
# per model: factor from the FMU's units to the drawn units, and the drawn units
UNITS = {
    "PaperExample": (1.0, ("mm", "mm/s", "mm/s$^2$")),
    "ServoLoop": (1e3, ("mm", "mm/s", "mm/s$^2$")),
}
PREFIX = {"PaperExample": "paper", "ServoLoop": "servo"}
# what z_i is ([M10]-[M12]): z1 tracks the reference, z2 and z3 are the errors of the
# states against the virtual controls alpha1, alpha2 of the backstepping
ERROR_NAME = {1: "tracking error $z_1 = x_1 - y_d$",
              2: r"virtual-control error $z_2 = x_2 - \alpha_1$",
              3: r"virtual-control error $z_3 = x_3 - \alpha_2$"}
TITLE = {"PaperExample": "PaperExample (paper preset, model.md 4.1)",
         "ServoLoop": "ServoLoop (physical preset, model.md 4.2)"}


# --- the reference [M7] and its derivatives ----------------------------------------------

def reference(t, Ad, wd, order=3):
    """[yd, yd', yd'', yd'''] of yd = Ad atan(sin(wd t)) (1 - e^-t) (model.md [M7])."""
    t = np.asarray(t, dtype=float)
    s, c = np.sin(wd * t), np.cos(wd * t)
    q = 1.0 + s * s
    a = [Ad * np.arctan(s),
         Ad * wd * c / q,
         -Ad * wd**2 * s * (3.0 - s * s) / q**2,
         -Ad * wd**3 * c * (3.0 - 12.0 * s * s + s**4) / q**3]
    e = np.exp(-t)
    b = [1.0 - e, e, -e, e]
    return [sum(comb(n, k) * a[n - k] * b[k] for k in range(n + 1)) for n in range(order + 1)]


def start_values(fmu):
    from fmpy import read_model_description
    return {v.name: v.start for v in read_model_description(str(fmu)).modelVariables}


# --- runs ---------------------------------------------------------------------------------

def simulate(fmu, stop_time, interval=0.01, progress=False):
    """fmpy's simulate_fmu of the FMU over 0..stop_time; progress: a tqdm bar in simulated
    seconds."""
    from fmpy import simulate_fmu

    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=float(stop_time), desc=Path(fmu).stem, unit="s", leave=False,
                   mininterval=0.5, bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} s [{elapsed}]")

    def step(time, recorder):
        if bar is not None:
            bar.update(float(time) - bar.n)
        return True

    try:
        return simulate_fmu(str(fmu), stop_time=stop_time, output_interval=interval,
                            output=OUTPUTS + ["constraints_ok"],
                            step_finished=step if bar is not None else None)
    finally:
        if bar is not None:
            bar.close()


def write_csv(res, path):
    names = res.dtype.names
    cols = [np.asarray(res[n], dtype=float) for n in names]
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=",".join(names),
               comments="", fmt="%.17g")


def read_csv(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    if "time" not in data.dtype.names and "t" in data.dtype.names:
        names = ["time" if n == "t" else n for n in data.dtype.names]
        data.dtype.names = names
    return data


def rms_windows(t):
    """The windows the summary's RMS z1 is taken over, each with its label: the whole run
    0..T and, for runs longer than 10 s, the last 10 s (T-10..T, the window model.md and
    the README quote: 40..50 s of the default experiment)."""
    t = np.asarray(t, dtype=float)
    t0, t_end = float(t[0]), float(t[-1])
    out = [(f"RMS z1 over {t0:g}..{t_end:g} s", np.ones(len(t), dtype=bool))]
    if t_end - t0 > 10.0:
        out.append((f"RMS z1 over {t_end - 10.0:g}..{t_end:g} s", t >= t_end - 10.0 - 1e-9))
    return out


def summary(res, model):
    """Constraint margins and tracking figures, in the drawn units (mm for positions)."""
    f, _ = UNITS[model]
    row = {}
    for i in (1, 2, 3):
        row[f"min(kb{i} - abs(x{i}))"] = f * float(np.min(res[f"kb{i}"] - np.abs(res[f"x{i}"])))
    for i in (1, 2, 3):
        row[f"min(ka{i} - abs(z{i}))"] = f * float(np.min(res[f"ka{i}"] - np.abs(res[f"z{i}"])))
    row["max abs(z1)"] = f * float(np.max(np.abs(res["z1"])))
    for label, sel in rms_windows(res["time"]):
        row[label] = f * float(np.sqrt(np.mean(np.asarray(res["z1"])[sel] ** 2)))
    row["max abs(u) [V]"] = float(np.max(np.abs(res["u"])))
    row["t_end [s]"] = float(res["time"][-1])
    return row


def summary_table(rows):
    """Markdown table: one column per model."""
    models = list(rows)
    units = {"min(kb1 - abs(x1))": "mm", "min(kb2 - abs(x2))": "mm/s",
             "min(kb3 - abs(x3))": "mm/s^2", "min(ka1 - abs(z1))": "mm",
             "min(ka2 - abs(z2))": "mm/s", "min(ka3 - abs(z3))": "mm/s^2",
             "max abs(z1)": "mm"}
    lines = ["| quantity | " + " | ".join(models) + " |",
             "|---|" + "---:|" * len(models)]
    for key in rows[models[0]]:
        if any(key not in rows[m] for m in models):
            continue
        unit = units.get(key, "mm" if key.startswith("RMS z1") else None)
        label = f"{key} [{unit}]" if unit else key
        lines.append(f"| {label} | " + " | ".join(f"{rows[m][key]:.6g}" for m in models) + " |")
    return "\n".join(lines)


def compare(res, other, names=("x1", "x2", "x3", "z1", "z2", "z3", "u", "W1", "W2", "W3")):
    """max |res - other| per column on the common time grid (matched by time)."""
    t1, t2 = np.asarray(res["time"]), np.asarray(other["time"])
    idx = np.searchsorted(t2, t1 - 1e-9)
    ok = (idx < len(t2))
    idx, sel = idx[ok], np.flatnonzero(ok)
    match = np.abs(t2[idx] - t1[sel]) < 1e-9
    idx, sel = idx[match], sel[match]
    return {n: float(np.max(np.abs(np.asarray(res[n])[sel] - np.asarray(other[n])[idx])))
            for n in names if n in other.dtype.names}


# --- figures ------------------------------------------------------------------------------

def draw(res, model, fmu, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    f, units = UNITS[model]
    sv = start_values(fmu)
    t = np.asarray(res["time"])
    refs = reference(t, float(sv["reference.Ad"]), float(sv["reference.wd"]))
    pre = PREFIX[model]
    paths = []
    plt.rcParams.update({"font.size": 10, "axes.grid": True, "grid.alpha": 0.3})

    def save(fig, name):
        fig.tight_layout()
        p = out_dir / f"{pre}_{name}.png"
        fig.savefig(p, dpi=110)
        plt.close(fig)
        paths.append(p)

    sym_ref = ["$y_d$", r"$\dot y_d$", r"$\ddot y_d$"]
    for i in (1, 2, 3):
        fig, (a, b) = plt.subplots(2, 1, figsize=(8, 6.4), sharex=True)
        kb = f * np.asarray(res[f"kb{i}"])
        a.plot(t, f * refs[i - 1], "C0-", lw=1.6, label=f"{sym_ref[i - 1]} (reference)")
        a.plot(t, f * np.asarray(res[f"x{i}"]), "C1--", lw=1.4, label=f"$x_{i}$")
        a.plot(t, kb, "r:", lw=1.2, label=rf"$\pm k_{{b{i}}}$")
        a.plot(t, -kb, "r:", lw=1.2)
        a.set_ylabel(f"$x_{i}$ [{units[i - 1]}]")
        a.set_title(f"({chr(97)}) $x_{i}$ (dashed) and {sym_ref[i - 1]} (solid) within "
                    rf"$\pm k_{{b{i}}}(t)$")
        top = float(np.max(np.abs(kb)))
        a.set_ylim(-1.12 * top, 1.45 * top)  # headroom for the legend above the bound
        a.legend(loc="upper right", fontsize=8, ncol=3)
        ka = f * np.asarray(res[f"ka{i}"])
        z = f * np.asarray(res[f"z{i}"])
        b.plot(t, z, "C2-", lw=1.0, label=f"$z_{i}$")
        b.plot(t, ka, "r:", lw=1.2, label=rf"$\pm k_{{a{i}}}$")
        b.plot(t, -ka, "r:", lw=1.2)
        b.set_ylabel(f"$z_{i}$ [{units[i - 1]}]")
        b.set_xlabel("time $t$ [s]")
        zmax = float(np.max(np.abs(z)))
        b.set_title(f"(b) {ERROR_NAME[i]} (max $|z_{i}|$ = {zmax:.3g} {units[i - 1]}) "
                    rf"and its barrier $\pm k_{{a{i}}}(t)$", fontsize=9)
        top = float(np.max(ka))
        b.set_ylim(-1.12 * top, 1.45 * top)
        b.legend(loc="upper right", fontsize=8, ncol=2)
        fig.suptitle(f"Figure {i}: {TITLE[model]}", fontsize=11)
        save(fig, f"fig{i}_x{i}_z{i}")
        # an inset-free zoom of z_i alone reads better when the barrier dwarfs the error
        if zmax < 0.2 * float(np.min(ka)):
            fig, ax = plt.subplots(figsize=(8, 3.2))
            ax.plot(t, z, "C2-", lw=1.0)
            ax.set_xlabel("time $t$ [s]")
            ax.set_ylabel(f"$z_{i}$ [{units[i - 1]}]")
            ax.set_title(f"Figure {i}(b), zoomed: {ERROR_NAME[i]} "
                         rf"(the barrier $k_{{a{i}}} \geq$ {float(np.min(ka)):.3g} "
                         f"{units[i - 1]} is off scale)")
            save(fig, f"fig{i}b_z{i}_zoom")

    from mpl_toolkits.mplot3d import Axes3D  # noqa: F401  (registers the 3d projection)
    fig = plt.figure(figsize=(7, 6))
    ax = fig.add_subplot(projection="3d")
    z1, z2, z3 = (f * np.asarray(res[f"z{i}"]) for i in (1, 2, 3))
    ax.plot(z1, z2, z3, "C0-", lw=0.7)
    ax.scatter([z1[0]], [z2[0]], [z3[0]], color="C3", s=25, label="t = 0")
    ax.scatter([z1[-1]], [z2[-1]], [z3[-1]], color="k", s=25, label=f"t = {t[-1]:g} s")
    ax.set_xlabel(f"$z_1$ [{units[0]}]")
    ax.set_ylabel(f"$z_2$ [{units[1]}]")
    ax.set_zlabel(f"$z_3$ [{units[2]}]")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Figure 4: phase portrait of the errors: $z_1$ (tracking), $z_2$, $z_3$ "
                 f"(virtual-control)\n{TITLE[model]}", fontsize=10)
    save(fig, "fig4_phase_portrait")

    length = "mm" if model == "PaperExample" else "m"
    f_units = ["1/s$^2$", f"{length}/s$^3$", f"{length}/(V s$^3$)"]
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for i, ax in enumerate(axes, start=1):
        ax.plot(t, res[f"W{i}"], f"C{i - 1}-", lw=1.2)
        ax.set_ylabel(rf"$\hat W_{i}$")
        ax.set_title(rf"({chr(96 + i)}) adaptive weight $\hat W_{i}$ "
                     rf"($\hat W_{i}\Phi_{i}$ estimates $f_{i}$, in {f_units[i - 1]})",
                     fontsize=10)
    axes[-1].set_xlabel("time $t$ [s]")
    fig.suptitle(f"Figure 5: NN weight estimates, {TITLE[model]}", fontsize=11)
    save(fig, "fig5_weights")

    u = np.asarray(res["u"], dtype=float)
    t_zoom = zoom_start(t)
    late = t >= t_zoom
    fig, (a, b) = plt.subplots(2, 1, figsize=(8, 6.0))
    a.plot(t, u, "C0-", lw=1.0)
    a.set_ylabel("$u$ [V]")
    a.set_xlabel("time $t$ [s]")
    a.set_title(f"(a) the whole run (max $|u|$ = {float(np.max(np.abs(u))):.4g} V at "
                f"t = {float(t[np.argmax(np.abs(u))]):.3g} s)", fontsize=10)
    b.plot(t[late], u[late], "C0-", lw=1.0)
    b.set_ylabel("$u$ [V]")
    b.set_xlabel("time $t$ [s]")
    b.set_title(f"(b) zoomed: t >= {t_zoom:g} s, without the start-up transient "
                f"(max $|u|$ there = {float(np.max(np.abs(u[late]))):.4g} V)", fontsize=10)
    fig.suptitle(f"Figure 6: control input $u$, {TITLE[model]}", fontsize=11)
    save(fig, "fig6_u")
    return paths


def zoom_start(t):
    """Where Figure 6(b) starts: 1 s (past the start-up transient: the reference and the
    errors start at 0 with the weights far from their values, so u spikes at t = 0), or a
    tenth of a run shorter than 10 s."""
    t = np.asarray(t, dtype=float)
    return min(1.0, 0.1 * float(t[-1] - t[0])) + float(t[0])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu-dir", default=str(default_fmu_dir()))
    ap.add_argument("--out", default=str(project_root() / "out"))
    ap.add_argument("--stop-time", type=float, default=50.0)
    ap.add_argument("--csv", help="draw from this result file instead of simulating")
    ap.add_argument("--model", default="PaperExample", choices=list(UNITS))
    ap.add_argument("--compare", help="a servo-sim --preset paper CSV to compare PaperExample with")
    ap.add_argument("--quiet", "-q", action="store_true", help="no progress bars")
    a = ap.parse_args(argv)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    fmu_dir = Path(a.fmu_dir)
    rows = {}
    if a.csv:
        runs = [(a.model, read_csv(a.csv))]
    else:
        runs = []
        for model in ("PaperExample", "ServoLoop"):
            res = simulate(fmu_dir / f"{model}.fmu", a.stop_time, progress=not a.quiet)
            write_csv(res, out / f"{model}.csv")
            print(f"wrote {out / f'{model}.csv'} ({len(res)} rows, t_end = {res['time'][-1]:g} s)")
            runs.append((model, res))
    for model, res in runs:
        paths = draw(res, model, fmu_dir / f"{model}.fmu", out / "figures")
        for p in paths:
            print(f"wrote {p}")
        rows[model] = summary(res, model)
        if "constraints_ok" in res.dtype.names:
            ok = bool(np.all(np.asarray(res["constraints_ok"]) != 0))
            print(f"{model}: constraints_ok throughout: {ok}")
    if a.compare:
        paper = dict(runs).get("PaperExample")
        if paper is not None:
            print(f"\nPaperExample (fmpy) against {a.compare}:")
            for name, dev in compare(paper, read_csv(a.compare)).items():
                print(f"  max |difference| of {name:>3}: {dev:.3g}")
    table = summary_table(rows)
    print("\nConstraint margins and tracking (positions in mm; for both presets; RMS z1 over "
          "the whole run and over its last 10 s):\n")
    print(table)
    (out / "summary.md").write_text(table + "\n")
    return 0

