"""Draws the FMUs' model.png icons (matplotlib, 256 x 256 px) into build-fmu/assets/, where
the exporter picks them up as <modelIdentifier>.png.

    servo-icons [OUT_DIR]          (default: build-fmu/assets of the checkout)
"""
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Polygon, Rectangle  # noqa: E402

from .system import project_root  # noqa: E402
from .models import MODELS  # noqa: E402

STEEL, OIL, DARK, ACCENT, CTRL = "#9aa5b1", "#e0a32e", "#2b3440", "#c0392b", "#2e86c1"


def _canvas():
    fig = plt.figure(figsize=(2.56, 2.56), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_xlim(0, 100)
    ax.set_ylim(0, 100)
    ax.set_aspect("equal")
    ax.axis("off")
    ax.add_patch(FancyBboxPatch((3, 3), 94, 94, boxstyle="round,pad=0,rounding_size=10",
                                fc="white", ec=DARK, lw=2))
    return fig, ax


def _cylinder(ax, x0=12, y0=52, w=62, h=22, piston=0.45):
    """A double-rod cylinder: barrel, two oil chambers, piston, rods, a load block."""
    ax.add_patch(Rectangle((x0, y0), w, h, fc=OIL, ec=DARK, lw=2, alpha=0.85))
    px = x0 + piston * w
    ax.add_patch(Rectangle((px, y0 + 1), 6, h - 2, fc=STEEL, ec=DARK, lw=1.5))
    ax.add_patch(Rectangle((x0 - 8, y0 + h / 2 - 2.5), px - x0 + 8, 5, fc=STEEL, ec=DARK, lw=1))
    ax.add_patch(Rectangle((px + 6, y0 + h / 2 - 2.5), x0 + w - px + 4, 5, fc=STEEL, ec=DARK,
                           lw=1))
    ax.add_patch(Rectangle((x0 + w + 4, y0 + h / 2 - 8), 10, 16, fc=DARK, ec=DARK))
    # the valve under the barrel, with its two ports
    vx, vy = x0 + w / 2 - 14, y0 - 20
    ax.add_patch(Rectangle((vx, vy), 28, 11, fc="#d5dbe1", ec=DARK, lw=1.5))
    for dx in (6, 22):
        ax.plot([vx + dx, vx + dx], [vy + 11, y0], color=DARK, lw=1.5)
    ax.add_patch(Polygon([[vx + 9, vy + 3], [vx + 19, vy + 3], [vx + 14, vy + 8]], fc=DARK))
    return vx, vy


def _controller(ax, x0, y0, w, h, label="TVBLF"):
    ax.add_patch(FancyBboxPatch((x0, y0), w, h, boxstyle="round,pad=0,rounding_size=4",
                                fc=CTRL, ec=DARK, lw=2))
    # a small RBF network inside: 3 inputs -> 2 hidden -> 1 output
    xs = [x0 + 0.2 * w, x0 + 0.5 * w, x0 + 0.8 * w]
    layers = [[y0 + 0.25 * h, y0 + 0.5 * h, y0 + 0.75 * h], [y0 + 0.35 * h, y0 + 0.65 * h],
              [y0 + 0.5 * h]]
    for (xa, la), (xb, lb) in zip(zip(xs, layers), zip(xs[1:], layers[1:])):
        for ya in la:
            for yb in lb:
                ax.plot([xa, xb], [ya, yb], color="white", lw=0.8, alpha=0.8)
    for xl, ly in zip(xs, layers):
        for y in ly:
            ax.add_patch(plt.Circle((xl, y), 2.3, fc="white", ec=DARK, lw=0.8))
    ax.text(x0 + w / 2, y0 + h + 3, label, ha="center", va="bottom", fontsize=11,
            fontweight="bold", color=DARK)


def hydraulic_servo():
    fig, ax = _canvas()
    _cylinder(ax, y0=50)
    ax.text(50, 86, "HydraulicServo", ha="center", fontsize=10.5, fontweight="bold", color=DARK)
    ax.text(50, 12, "u  →  x, v, a, PL", ha="center", fontsize=9, color=DARK)
    return fig


def tvblf_controller():
    fig, ax = _canvas()
    _controller(ax, 22, 24, 56, 46)
    # a barrier: a curve that never reaches its time-varying bound
    ax.text(50, 10, "z → u,  |z| < kₐ(t)", ha="center", fontsize=9, color=DARK)
    return fig


def servo_loop():
    fig, ax = _canvas()
    vx, vy = _cylinder(ax, x0=10, y0=62, w=52, h=18)
    _controller(ax, 58, 14, 30, 26, label="")
    ax.add_patch(FancyArrowPatch((73, 62), (73, 42), arrowstyle="-|>", mutation_scale=12,
                                 color=ACCENT, lw=2))
    ax.add_patch(FancyArrowPatch((58, 27), (vx + 14, vy), arrowstyle="-|>", mutation_scale=12,
                                 color=ACCENT, lw=2, connectionstyle="arc3,rad=-0.3"))
    ax.text(32, 18, "ServoLoop", ha="center", fontsize=10, fontweight="bold", color=DARK)
    return fig


def paper_example():
    import numpy as np
    fig, ax = _canvas()
    t = np.linspace(0, 10, 400)
    yd = np.arctan(np.sin(0.4 * np.pi * t)) * (1 - np.exp(-t))
    kb = 1.25 + 0.06 * np.sin(5 * t)
    X = 10 + 8 * t
    ax.plot(X, 52 + 28 * yd, color=CTRL, lw=2.2)
    ax.plot(X, 52 + 28 * 0.97 * yd, color=ACCENT, lw=1.4, ls="--")
    ax.plot(X, 52 + 28 * kb, color=ACCENT, lw=1, ls=":")
    ax.plot(X, 52 - 28 * kb, color=ACCENT, lw=1, ls=":")
    ax.text(50, 9, "PaperExample", ha="center", fontsize=10.5, fontweight="bold", color=DARK)
    return fig


DRAW = {"HydraulicServo": hydraulic_servo, "TvblfController": tvblf_controller,
        "ServoLoop": servo_loop, "PaperExample": paper_example}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="draws the FMUs' model.png icons")
    ap.add_argument("out_dir", nargs="?", default=str(project_root() / "build-fmu" / "assets"))
    out = Path(ap.parse_args(argv).out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for model in MODELS:
        fig = DRAW[model]()
        p = out / f"{model}.png"
        fig.savefig(p, dpi=100)
        plt.close(fig)
        print(p)
    return 0
