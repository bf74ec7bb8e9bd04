"""Call overhead from Python, servolab against Pinocchio's own Python bindings, measured
side by side in one process on the same arrays (UR5):

- ``servolab.rnea(model, data, q, v, a)`` in a Python loop vs ``pinocchio.rnea(...)`` in the
  same loop: the ratio servolab/Pinocchio (the issue's bar: ≤ 1.0);
- ``servolab.rnea_batch`` on 100,000 states vs that Python loop of Pinocchio calls (bar:
  at least 10× faster);
- ``servolab.aba_batch`` on the same states (the third array as τ) vs a Python loop of
  ``pinocchio.aba`` (reported, no bar).

Rounds alternate between the two and the median of each is kept (this machine's clock is
noisy). Prints one JSON object; exits 1 when a bar is missed with --check.

    python python/bench/bench_rnea.py [--states 100000] [--rounds 5] [--check]
"""

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

import servolab

UR5 = Path(__file__).resolve().parents[2] / "crates/servolab/tests/data/example-robot-data/ur_description--ur5_robot.urdf"


def loop(f, model, data, Q, V, A):
    t = time.perf_counter()
    for i in range(len(Q)):
        f(model, data, Q[i], V[i], A[i])
    return time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--states", type=int, default=100_000)
    ap.add_argument("--loop-states", type=int, default=20_000)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()

    sm = servolab.load(str(UR5))
    sd = servolab.Data(sm)
    pm = pin.buildModelFromUrdf(str(UR5))
    pd = pm.createData()
    rng = np.random.default_rng(1)
    Q, V, A = (rng.uniform(-3, 3, size=(a.states, sm.nv)) for _ in range(3))
    L = a.loop_states
    # the same numbers first (so the loops time the same work)
    assert np.allclose(servolab.rnea(sm, sd, Q[0], V[0], A[0]), pin.rnea(pm, pd, Q[0], V[0], A[0]), rtol=1e-9, atol=1e-9)

    assert np.allclose(servolab.aba(sm, sd, Q[0], V[0], A[0]), pin.aba(pm, pd, Q[0], V[0], A[0]), rtol=1e-9, atol=1e-9)

    s_loop, p_loop, s_batch, p_aba_loop, s_aba_batch = [], [], [], [], []
    for _ in range(a.rounds):
        s_loop.append(loop(servolab.rnea, sm, sd, Q[:L], V[:L], A[:L]) / L)
        p_loop.append(loop(pin.rnea, pm, pd, Q[:L], V[:L], A[:L]) / L)
        t = time.perf_counter()
        servolab.rnea_batch(sm, Q, V, A)
        s_batch.append(time.perf_counter() - t)
        p_aba_loop.append(loop(pin.aba, pm, pd, Q[:L], V[:L], A[:L]) / L)
        t = time.perf_counter()
        servolab.aba_batch(sm, Q, V, A)
        s_aba_batch.append(time.perf_counter() - t)
    p_total = statistics.median(p_loop) * a.states  # the Python loop of Pinocchio over every state
    out = {
        "model": "ur5",
        "servolab_rnea_call_ns": statistics.median(s_loop) * 1e9,
        "pinocchio_rnea_call_ns": statistics.median(p_loop) * 1e9,
        "call_ratio": statistics.median(s_loop) / statistics.median(p_loop),
        "states": a.states,
        "servolab_rnea_batch_s": statistics.median(s_batch),
        "pinocchio_python_loop_s": p_total,
        "batch_speedup": p_total / statistics.median(s_batch),
        "servolab_aba_batch_s": statistics.median(s_aba_batch),
        "pinocchio_aba_python_loop_s": statistics.median(p_aba_loop) * a.states,
        "aba_batch_speedup": statistics.median(p_aba_loop) * a.states / statistics.median(s_aba_batch),
    }
    print(json.dumps(out, indent=2))
    if a.check and (out["call_ratio"] > 1.0 or out["batch_speedup"] < 10.0):
        sys.exit(1)


if __name__ == "__main__":
    main()
