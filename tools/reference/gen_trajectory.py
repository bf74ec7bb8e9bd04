#!/usr/bin/env python3
"""Point-to-point reference moves from the Robotics Toolbox for Python 1.5.0.

Writes crates/servolab/tests/data/trajectory_rtb.json (or --out FILE): a header (source,
generator, conventions) and, for each of a few moves (q0, qf, T), the times t (41 samples
on [0, T]) and, per profile, q, qd, qdd as [time][joint]:

    quintic      roboticstoolbox.tools.trajectory.quintic(q0_i, qf_i, t) per joint:
                 rest to rest (qd0 = qdf = 0, zero end accelerations)
    trapezoidal  roboticstoolbox.tools.trajectory.trapezoidal(q0_i, qf_i, t) per joint,
                 default V = 1.5 (qf - q0) / T, so t_b = T/3 (also written, per joint)

Both toolbox functions are scalar, so each joint is a separate call with the same t.
The times avoid the trapezoid's switch points t_b and T - t_b, where the acceleration
jumps (the toolbox takes the blend's value at t = t_b, servolab the cruise's 0). At
t = 0 and t = T the toolbox's trapezoidal qdd is the blend's +-a (its q and qd are at
rest), servolab's the hold's 0: the Rust test compares qdd only inside (0, T).

Run with the venv that has roboticstoolbox-python==1.5.0:
    ~/.cache/servolab-peers/rtb/bin/python tools/reference/gen_trajectory.py
    ~/.cache/servolab-peers/rtb/bin/python tools/reference/gen_trajectory.py --check-only

The script checks the conventions above (rest at both ends, t_b = T/3, no sample on a
switch point, the quintic's lstsq and hermite methods agree) and exits non-zero if one
fails.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import roboticstoolbox as rtb
from roboticstoolbox.tools.trajectory import quintic, quintic_func, trapezoidal

GENERATOR = "tools/reference/gen_trajectory.py"
TOOL_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_OUT = TOOL_ROOT / "crates" / "servolab" / "tests" / "data" / "trajectory_rtb.json"
SAMPLES = 41

# (name, q0, qf, T): a 3-joint move, a Puma-like 6-joint move with one joint at rest,
# a short fast move and a long slow one
MOVES = [
    ("three joints", [0.5, -1.0, 0.0], [1.5, 2.0, -0.25], 2.0),
    ("puma-like, joint 3 at rest", [0.0, 0.8, -2.0, 0.0, 0.5, 0.0], [1.2, -0.3, -1.1, 0.0, -0.4, 2.5], 3.7),
    ("short", [-3.0], [3.0], 0.35),
    ("long", [10.0, -0.2], [10.001, 0.7], 50.0),
]


def tolist(x):
    return np.asarray(x, dtype=float).tolist()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    ap.add_argument("--check-only", action="store_true")
    args = ap.parse_args()
    if rtb.__version__ != "1.5.0":
        print(f"warning: roboticstoolbox {rtb.__version__}, the reference was made with 1.5.0", file=sys.stderr)

    failures = []
    moves = []
    for name, q0, qf, T in MOVES:
        t = np.linspace(0.0, T, SAMPLES)
        rec = {"name": name, "q0": q0, "qf": qf, "T": T, "t": tolist(t)}
        tb = []
        for profile, fn in (("quintic", quintic), ("trapezoidal", trapezoidal)):
            q, qd, qdd = [], [], []
            for i in range(len(q0)):
                tg = fn(q0[i], qf[i], t)
                q.append(tg.q)
                qd.append(tg.qd)
                qdd.append(tg.qdd)
                if profile == "trapezoidal":
                    tb.append(float(tg.tblend) if np.isfinite(tg.tblend) else None)
            q, qd, qdd = np.array(q).T, np.array(qd).T, np.array(qdd).T
            rec[profile] = {"q": tolist(q), "qd": tolist(qd), "qdd": tolist(qdd)}
            # ---- conventions: rest at both ends (the trapezoid's qdd excepted)
            ends = np.abs(q[0] - q0).max() + np.abs(q[-1] - qf).max() + np.abs(qd[[0, -1]]).max()
            if ends > 1e-12 * max(1.0, np.abs(qf).max()):
                failures.append(f"{name} {profile}: not at rest at the ends ({ends:.3g})")
            if profile == "quintic" and np.abs(qdd[[0, -1]]).max() > 1e-9:
                failures.append(f"{name} quintic: end accelerations {qdd[[0, -1]]}")
        rec["trapezoidal"]["tb"] = tb
        for i, b in enumerate(tb):
            moving = q0[i] != qf[i]
            if moving and abs(b - T / 3) > 1e-12 * T:
                failures.append(f"{name}: joint {i} t_b = {b}, expected T/3 = {T / 3}")
            if moving and min(np.abs(t - b).min(), np.abs(t - (T - b)).min()) < 1e-6 * T:
                failures.append(f"{name}: a sample on a switch point of joint {i}")
            # the quintic two ways (the toolbox's lstsq default and its hermite form)
            lo, he = quintic_func(q0[i], qf[i], T)(t), quintic_func(q0[i], qf[i], T, method="hermite")(t)
            d = max(np.abs(np.array(lo[k]) - np.array(he[k])).max() * T**k for k in range(3))
            if d > 1e-9 * max(1.0, abs(qf[i] - q0[i])):
                failures.append(f"{name}: joint {i} quintic lstsq vs hermite differ by {d:.3g}")
        moves.append(rec)

    doc = {
        "source": f"roboticstoolbox-python {rtb.__version__} (numpy {np.__version__}): "
                  "roboticstoolbox.tools.trajectory.quintic(q0, qf, t) and trapezoidal(q0, qf, t), per joint",
        "generator": GENERATOR,
        "convention": "rest-to-rest; trapezoidal with the default V = 1.5 (qf - q0)/T, t_b = T/3; "
                      "q, qd, qdd indexed [time][joint]; trapezoidal qdd at t = 0 and T is the "
                      "toolbox's blend value, not the hold's 0",
        "moves": moves,
    }
    for f in failures:
        print(f"FAIL {f}", file=sys.stderr)
    if failures:
        return 1
    if not args.check_only:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(doc) + "\n")
        print(f"wrote {args.out} ({len(moves)} moves, {SAMPLES} samples each)")
    else:
        print(f"checks passed ({len(moves)} moves)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
