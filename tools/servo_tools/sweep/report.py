"""The CSV, the summary table and the PNG.

The results CSV holds only deterministic columns (same seed => byte-identical file, whatever
the worker count); wall-clock data goes to a separate `<name>.timing.csv`.
Floats are written with `repr` (the shortest string that reads back to the same double).
"""
from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from .simulate import METRICS

MARGIN_COLUMNS = (
    "state_margin1", "state_margin2", "state_margin3",
    "error_margin1", "error_margin2", "error_margin3",
    "min_state_margin_rel", "min_error_margin_rel",
)
ERROR_COLUMNS = ("max_abs_z1", "rms_z1", "max_abs_u")
PERCENTILES = (5, 50, 95)


def columns(param_names) -> list[str]:
    return ["sample", *param_names, *METRICS]


def _fmt(v) -> str:
    if isinstance(v, bool) or isinstance(v, np.bool_):
        return "1" if v else "0"
    if isinstance(v, (float, np.floating)):
        v = float(v)
        if math.isnan(v):
            return "nan"
        return repr(v)
    return str(v)


def write_csv(path, records, param_names) -> None:
    cols = columns(param_names)
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for r in records:
            w.writerow([_fmt(r[c]) for c in cols])


def write_timing_csv(path, timings) -> None:
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["sample", "seconds", "cpu_seconds", "pid", "reused_instance"])
        for t in timings:
            w.writerow([t["sample"], f"{t['seconds']:.6f}", f"{t['cpu_seconds']:.6f}", t["pid"],
                        int(bool(t["reused"]))])


def read_csv(path) -> list[dict]:
    """Read a results CSV back: numbers as float (sample, n_warnings as int, ok as bool)."""
    out = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            r = {}
            for k, v in row.items():
                if k in ("sample", "n_warnings"):
                    r[k] = int(v)
                elif k == "ok":
                    r[k] = v == "1"
                elif k in ("status", "failed_call", "message", "warning"):
                    r[k] = v
                else:
                    r[k] = float(v)
            out.append(r)
    return out


def sidecar(out_csv, suffix: str) -> Path:
    """results.csv -> results<suffix> (e.g. results.png, results.timing.csv)."""
    p = Path(out_csv)
    return p.with_name(p.stem + suffix)


# --------------------------------------------------------------------------------------
# summary


def summarize(records) -> dict:
    n = len(records)
    ok = sum(1 for r in records if r["ok"])
    by_status: dict[str, int] = {}
    for r in records:
        by_status[r["status"]] = by_status.get(r["status"], 0) + 1
    stats = {}
    for c in MARGIN_COLUMNS + ERROR_COLUMNS:
        x = np.array([r[c] for r in records], dtype=float)
        x = x[np.isfinite(x)]
        stats[c] = {
            "n": int(x.size),
            **{f"p{p}": (float(np.percentile(x, p)) if x.size else math.nan) for p in PERCENTILES},
        }
    return {"n": n, "n_ok": ok, "fraction_ok": ok / n if n else math.nan, "by_status": by_status, "stats": stats}


def summary_text(summary: dict, ranges=None, extra: str = "") -> str:
    lines = []
    if ranges:
        lines.append("varied parameters:")
        for v in ranges:
            lines.append(f"  {v.name:<20} {v.lo:.6g} .. {v.hi:.6g}")
    n, k = summary["n"], summary["n_ok"]
    lines.append(
        f"samples: {n}   all constraints kept to the end: {k} ({100 * summary['fraction_ok']:.1f} %)"
    )
    lines.append("by status: " + ", ".join(f"{s} {c}" for s, c in sorted(summary["by_status"].items())))
    head = f"{'quantity':<22}{'n':>5}" + "".join(f"{'p' + str(p):>14}" for p in PERCENTILES)
    lines.append(head)
    lines.append("-" * len(head))
    for c, s in summary["stats"].items():
        lines.append(f"{c:<22}{s['n']:>5}" + "".join(f"{s['p' + str(p)]:>14.4g}" for p in PERCENTILES))
    lines.append(
        "margins: state_margin_i = min_t (k_bi - |x_i|), error_margin_i = min_t (k_ai - |z_i|) "
        "(SI units of x_i: m, m/s, m/s2); *_rel = min over i and t of 1 - |.|/k (unitless); "
        "percentiles over all samples with a finite value (failed samples included)"
    )
    if extra:
        lines.append(extra)
    return "\n".join(lines)


# --------------------------------------------------------------------------------------
# plot


def plot(path, records, ranges, title: str = "Monte Carlo sweep", units=None) -> list:
    """Per varied parameter (columns): the relative error margin, max|z1| and (if any sample
    failed) the time reached (rows) of every sample; failed samples as red crosses (at the
    bottom of the axis if the value is not finite, e.g. an initialization error; margins
    below -1 are drawn at -1). ``units``: {parameter: unit} for the x axes (the FMU's
    units; a parameter without one is marked [-]). Returns the axis labels (x of the
    bottom row, then y of the first column)."""
    units = units or {}
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    varied = [v for v in ranges if v.hi > v.lo] or list(ranges)
    ok = np.array([r["ok"] for r in records], dtype=bool)
    rows = [("min_error_margin_rel", "min rel. error margin\n1 - max |z_i|/k_ai [-]"),
            ("max_abs_z1", "max |z1| [mm]")]
    if (~ok).any():
        rows.append(("t_end", "time reached [s]"))
    fig, axes = plt.subplots(len(rows), len(varied), figsize=(3.2 * len(varied), 2.8 * len(rows)),
                             squeeze=False, sharey="row")
    for i, (col, label) in enumerate(rows):
        y = np.array([r[col] for r in records], dtype=float)
        if col == "max_abs_z1":
            y = y * 1e3
        fin = np.isfinite(y)
        bottom = np.nanmin(y[fin]) if fin.any() else 0.0
        if col == "min_error_margin_rel" and bottom < -1.0:
            bottom = -1.0  # far across a barrier: drawn at -1
            label += "\n(clipped at -1)"
        y_plot = np.where(fin, np.maximum(y, bottom), bottom)
        for j, v in enumerate(varied):
            ax = axes[i][j]
            x = np.array([r[v.name] for r in records], dtype=float)
            ax.scatter(x[ok], y_plot[ok], s=10, c="tab:blue", label="ok")
            if (~ok).any():
                ax.scatter(x[~ok], y_plot[~ok], s=22, c="tab:red", marker="x", label="failed")
            if col == "min_error_margin_rel":
                ax.axhline(0.0, color="k", lw=0.6)
            if i == len(rows) - 1:
                ax.set_xlabel(f"{v.name} [{units.get(v.name) or '-'}]")
            if j == 0:
                ax.set_ylabel(label)
            ax.grid(alpha=0.3)
    axes[0][0].legend(loc="best", fontsize=8)
    n_ok = int(ok.sum())
    fig.suptitle(f"{title}: {n_ok}/{len(records)} samples kept every constraint")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    labels = [ax.get_xlabel() for ax in axes[-1]] + [ax.get_ylabel() for ax in axes[:, 0]]
    plt.close(fig)
    return labels
