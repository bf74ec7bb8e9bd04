#!/usr/bin/env python3
"""LQR gains from python-control 0.10.2 (`control.lqr`, scipy's solve_continuous_are).

Writes (or --out DIR):
    crates/servolab/tests/data/analysis/lqr.jsonl
        line 1   header (versions, seed, key meanings)
        then     one seeded problem per line: A (n x n), B (n x m), Q (n x n), R (m x m),
                 all row-major nested lists, and python-control's K (m x n), X (n x n) and
                 the closed-loop eigenvalues E as [re, im] pairs sorted by (re, im).
                 families: "joint" (the motor-side plant J th'' + B th' = K u with
                 Q = diag(q_pos, q_vel), R = r), "random" (dense A with unstable modes,
                 B, Q = C^T C + diag, R = D^T D + 0.1 I; n up to 30, m up to 3), "chain"
                 (a lightly damped mass-spring chain forced at one end)

Run with the venv that has control==0.10.2 (numpy 2.4.6, scipy 1.17.1, no slycot):
    /tmp/pyenv/bin/python tools/reference/gen_lqr.py

The script checks the closed form of the "joint" family
(k_pos = sqrt(q_pos / r), k_vel = (sqrt(B^2 + 2 J K k_pos + K^2 q_vel / r) - B) / K)
against python-control to 1e-9 and exits non-zero if it fails.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import control as ct
import numpy as np
import scipy

GENERATOR = "tools/reference/gen_lqr.py"
SEED = 1818
TOOL_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_OUT = TOOL_ROOT / "crates" / "servolab" / "tests" / "data" / "analysis"


def rows(m: np.ndarray) -> list:
    return [[float(x) for x in r] for r in np.atleast_2d(m)]


def case(family: str, a, b, q, r, extra=None) -> dict:
    k, x, e = ct.lqr(a, b, q, r)
    e = [complex(z) for z in np.atleast_1d(e)]
    e = sorted(e, key=lambda z: (z.real, z.imag))
    out = {
        "family": family,
        "A": rows(a), "B": rows(b), "Q": rows(q), "R": rows(r),
        "K": rows(k), "X": rows(x),
        "E": [[z.real, z.imag] for z in e],
    }
    if extra:
        out.update(extra)
    return out


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("--out", type=Path, default=DEFAULT_OUT)
    args = p.parse_args()
    rng = np.random.default_rng(SEED)
    cases = []
    failures = 0
    # the motor-side joint plant
    for _ in range(20):
        j = 10 ** rng.uniform(-5, 0)
        bb = 10 ** rng.uniform(-6, -1) if rng.uniform() < 0.8 else 0.0
        kk = 10 ** rng.uniform(-3, 1)
        q_pos = 10 ** rng.uniform(-2, 6)
        q_vel = 0.0 if rng.uniform() < 0.3 else 10 ** rng.uniform(-4, 2)
        r = 10 ** rng.uniform(-3, 1)
        a = np.array([[0.0, 1.0], [0.0, -bb / j]])
        b = np.array([[0.0], [kk / j]])
        c = case("joint", a, b, np.diag([q_pos, q_vel]), np.array([[r]]),
                 {"plant": {"inertia": j, "damping": bb, "gain": kk}, "weights": [q_pos, q_vel, r]})
        k_pos = math.sqrt(q_pos / r)
        k_vel = (math.sqrt(bb * bb + 2 * j * kk * k_pos + kk * kk * q_vel / r) - bb) / kk
        got = c["K"][0]
        for want, g in [(k_pos, got[0]), (k_vel, got[1])]:
            if abs(want - g) > 1e-9 * abs(want):
                print(f"closed form {want} vs python-control {g}", file=sys.stderr)
                failures += 1
        cases.append(c)
    # dense random plants
    for n, m in [(1, 1), (2, 1), (3, 1), (3, 2), (4, 2), (5, 1), (6, 3), (8, 2), (10, 3), (12, 2), (16, 3),
                 (20, 2), (30, 3)]:
        a = rng.normal(size=(n, n)) / math.sqrt(n) + 0.3 * np.eye(n)
        b = rng.normal(size=(n, m))
        cq = rng.normal(size=(n, n))
        q = cq.T @ cq / n + 0.01 * np.eye(n)
        q = 0.5 * (q + q.T)
        dr = rng.normal(size=(m, m))
        r = dr.T @ dr + 0.1 * np.eye(m)
        r = 0.5 * (r + r.T)
        cases.append(case("random", a, b, q, r))
    # a lightly damped chain of 4 masses, forced at the first
    nm = 4
    kspring, damp = 100.0, 0.05
    kmat = np.zeros((nm, nm))
    for i in range(nm):
        kmat[i, i] = 2 * kspring if i < nm - 1 else kspring
        if i > 0:
            kmat[i, i - 1] = kmat[i - 1, i] = -kspring
    a = np.block([[np.zeros((nm, nm)), np.eye(nm)], [-kmat, -damp * np.eye(nm)]])
    b = np.zeros((2 * nm, 1))
    b[nm, 0] = 1.0
    cases.append(case("chain", a, b, np.eye(2 * nm), np.array([[0.01]])))
    if failures:
        return 1
    header = {
        "generator": GENERATOR, "peer": f"python-control {ct.__version__} (control.lqr)",
        "numpy": np.__version__, "scipy": scipy.__version__, "seed": SEED,
        "keys": "A, B, Q, R row-major; K = R^-1 B^T X (u = -K x); X the stabilizing CARE solution; "
                "E = eig(A - B K) as [re, im] sorted by (re, im)",
    }
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / "lqr.jsonl"
    with open(path, "w") as f:
        f.write(json.dumps(header) + "\n")
        for c in cases:
            f.write(json.dumps(c) + "\n")
    print(f"wrote {len(cases)} problems to {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
