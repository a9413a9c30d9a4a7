"""What to vary and the sample design.

A range is `Vary(name, lo, hi)`; the design is an `(N, d)` array whose row i holds the
values of sample i. It depends only on the seed, the method, N and the ordered list of
ranges, never on how the samples are later distributed over workers.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

# The default study: +-30 % on the plant's mass, bulk modulus, valve gain and supply
# pressure (a plant/model mismatch: the controller keeps its own g.Ps etc.), and the flow
# disturbance amplitude from 0 to 3x its nominal value.
DEFAULT_RELATIVE = {"load.m": 0.30, "oil.Bv": 0.30, "valve.Kf": 0.30, "supply.Ps": 0.30}
DEFAULT_SCALED = {"disturbance.w_amp": (0.0, 3.0)}

METHODS = ("lhs", "random")


@dataclass(frozen=True)
class Vary:
    name: str
    lo: float
    hi: float

    def __post_init__(self):
        if not (np.isfinite(self.lo) and np.isfinite(self.hi)):
            raise ValueError(f"{self.name}: range bounds must be finite, got {self.lo}:{self.hi}")
        if self.lo > self.hi:
            raise ValueError(f"{self.name}: empty range {self.lo}:{self.hi} (LO > HI)")


_NUM = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def parse_vary(spec: str, nominal: dict[str, float] | None = None) -> Vary:
    """Parse one `--vary` argument.

    Forms: `NAME=LO:HI` (absolute bounds; LO == HI fixes the value), `NAME=P%` (+-P percent
    around the nominal start value) and `NAME=*A:B` (A..B times the nominal value).
    """
    if "=" not in spec:
        raise ValueError(f"--vary {spec!r}: expected NAME=LO:HI, NAME=P% or NAME=*A:B")
    name, rng = (s.strip() for s in spec.split("=", 1))
    if not name:
        raise ValueError(f"--vary {spec!r}: missing parameter name")

    def nom() -> float:
        if nominal is None or name not in nominal:
            raise ValueError(f"--vary {spec!r}: relative form needs a nominal value of {name}")
        return nominal[name]

    m = re.fullmatch(rf"({_NUM})\s*%", rng)
    if m:
        p = float(m.group(1)) / 100.0
        if p < 0:
            raise ValueError(f"--vary {spec!r}: negative percentage")
        n = nom()
        return Vary(name, *sorted((n * (1 - p), n * (1 + p))))
    m = re.fullmatch(rf"\*\s*({_NUM})\s*:\s*({_NUM})", rng)
    if m:
        n = nom()
        a, b = float(m.group(1)) * n, float(m.group(2)) * n
        return Vary(name, min(a, b), max(a, b))
    m = re.fullmatch(rf"({_NUM})\s*:\s*({_NUM})", rng)
    if m:
        return Vary(name, float(m.group(1)), float(m.group(2)))
    raise ValueError(f"--vary {spec!r}: cannot read the range {rng!r}")


def default_ranges(nominal: dict[str, float]) -> list[Vary]:
    """The default study's ranges around the FMU's own start values."""
    out = []
    for name, p in DEFAULT_RELATIVE.items():
        n = nominal[name]
        out.append(Vary(name, *sorted((n * (1 - p), n * (1 + p)))))
    for name, (a, b) in DEFAULT_SCALED.items():
        n = nominal[name]
        out.append(Vary(name, *sorted((a * n, b * n))))
    return out


def build_ranges(specs: list[str], nominal: dict[str, float], use_defaults: bool = True) -> list[Vary]:
    """Defaults (unless disabled) updated by the `--vary` specs, in a fixed order: the
    defaults first (in their own order; a spec for one of them changes its range in place),
    then the other specs in command-line order. A name given twice is an error."""
    ranges = {v.name: v for v in default_ranges(nominal)} if use_defaults else {}
    seen = set()
    for s in specs:
        v = parse_vary(s, nominal)
        if v.name in seen:
            raise ValueError(f"--vary: {v.name} given twice")
        seen.add(v.name)
        ranges[v.name] = v  # dict keeps the first insertion position
    if not ranges:
        raise ValueError("nothing to vary: give --vary NAME=LO:HI (or keep the defaults)")
    return list(ranges.values())


def unit_design(n: int, d: int, seed: int, method: str = "lhs") -> np.ndarray:
    """An (n, d) design on [0, 1)^d from numpy's `Generator(PCG64(seed))`.

    `lhs`: a Latin hypercube: in each dimension, every one of the n strata [k/n, (k+1)/n)
    holds exactly one sample, at a uniform random position inside it; the strata are
    paired across dimensions by independent random permutations.
    `random`: independent uniform samples.
    """
    if n < 1:
        raise ValueError(f"the number of samples must be >= 1, got {n}")
    if method not in METHODS:
        raise ValueError(f"unknown sampling method {method!r} (choose from {', '.join(METHODS)})")
    rng = np.random.Generator(np.random.PCG64(seed))
    if method == "random":
        return rng.random((n, d))
    u = np.empty((n, d))
    for j in range(d):
        u[:, j] = (rng.permutation(n) + rng.random(n)) / n
    return u


def design(ranges: list[Vary], n: int, seed: int, method: str = "lhs") -> np.ndarray:
    """Sample values: row i = sample i, column j = ranges[j]."""
    u = unit_design(n, len(ranges), seed, method)
    lo = np.array([v.lo for v in ranges])
    hi = np.array([v.hi for v in ranges])
    x = lo + u * (hi - lo)
    # a degenerate range is exactly its bound (no rounding from lo + u*0)
    fixed = lo == hi
    x[:, fixed] = lo[fixed]
    return x
