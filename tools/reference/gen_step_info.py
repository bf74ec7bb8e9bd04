#!/usr/bin/env python3
"""Step-response metrics and default time grids from python-control 0.10.2.

Writes (or --out DIR):
    crates/servolab/tests/data/analysis/step_info.jsonl
        line 1   header (versions, seed, key meanings)
        then     one seeded system per line: num, den (descending powers),
                 python-control's step_info(sys) (9 metrics), the default grid
                 (tfinal = T[-1], n = len(T)), _ideal_tfinal_and_dt, and a few
                 samples of step_response(sys, T).y
                 families: docs/theory.md §4 PD loops, §5 PID loops (derivative on
                 the error and on the measurement), generic stable 2nd-4th
                 order TFs with zeros, first-order lags, and named examples
    crates/servolab/tests/data/analysis/default_grid.jsonl
        header, then random TFs (stable, unstable, integrators, imaginary and
        repeated poles) with _ideal_tfinal_and_dt and the default grid only

Run with the venv that has control==0.10.2 (numpy 2.4.6, scipy 1.17.1, no slycot):
    ~/.cache/servolab-peers/pc/bin/python tools/reference/gen_step_info.py

The script checks the conventions written in tools/reference/README.md (the
docstring example, T = linspace as i*(tfinal/(N-1)), and a restatement of
python-control's "relevant modes" rule in closed form against
_ideal_tfinal_and_dt on every system) and exits non-zero if one fails.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import warnings
from pathlib import Path

import control as ct
import numpy as np
import scipy
import scipy.linalg as sla
from control.statesp import _convert_to_statespace
from control.timeresp import _default_time_vector, _ideal_tfinal_and_dt

GENERATOR = "tools/reference/gen_step_info.py"
SEED = 606
TOOL_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_OUT = TOOL_ROOT / "crates" / "servolab" / "tests" / "data" / "analysis"
KEYS = ["RiseTime", "SettlingTime", "SettlingMin", "SettlingMax", "Overshoot", "Undershoot", "Peak", "PeakTime",
        "SteadyStateValue"]


def finite_or_none(x):
    x = float(x)
    return x if math.isfinite(x) else None


# ---------------------------------------------------------------- systems

def loguniform(rng, lo, hi):
    return float(10 ** rng.uniform(math.log10(lo), math.log10(hi)))


def plant_and_tuning(rng, zeta=None):
    """docs/theory.md §3-4: J θ'' + B θ' = K V; PD tuned against s² + 2ζω s + ω²."""
    while True:
        J = loguniform(rng, 1e-4, 10.0)
        B = float(rng.uniform(0.0, 1.0))
        K = loguniform(rng, 0.01, 10.0)
        z = float(rng.uniform(0.3, 2.0)) if zeta is None else zeta
        w = loguniform(rng, 1.0, 200.0)
        Kp = w * w * J / K
        Kd = (2 * z * w * J - B) / K
        if Kd >= 0:
            return dict(J=J, B=B, K=K, zeta=z, omega=w, Kp=Kp, Kd=Kd)


def pd_loop(rng, zeta=None):
    p = plant_and_tuning(rng, zeta)
    J, B, K, Kp, Kd = p["J"], p["B"], p["K"], p["Kp"], p["Kd"]
    return p, [K * Kp], [J, B + K * Kd, K * Kp]


def pid_loop(rng, on_error):
    p = plant_and_tuning(rng)
    J, B, K, Kp, Kd = p["J"], p["B"], p["K"], p["Kp"], p["Kd"]
    ki_max = (B + K * Kd) * Kp / J  # Routh: stable iff Ki < (B + K Kd) Kp / J
    frac = loguniform(rng, 1e-3, 0.95)
    Ki = frac * ki_max
    p.update(Ki=Ki, Ki_max=ki_max, Ki_fraction=frac)
    den = [J, B + K * Kd, K * Kp, K * Ki]
    num = [K * Kd, K * Kp, K * Ki] if on_error else [K * Kp, K * Ki]
    return p, num, den


def generic(rng):
    """Stable 2nd-4th order TF with 0..n zeros (some in the RHP), maybe biproper."""
    n = int(rng.integers(2, 5))
    poles = []
    while len(poles) < n:
        w = loguniform(rng, 0.1, 100.0)
        if len(poles) <= n - 2 and rng.random() < 0.5:
            z = float(rng.uniform(0.05, 0.95))
            poles += [complex(-z * w, w * math.sqrt(1 - z * z)), complex(-z * w, -w * math.sqrt(1 - z * z))]
        else:
            poles.append(-w)
    m = int(rng.integers(0, n + 1))
    zeros = []
    while len(zeros) < m:
        w = loguniform(rng, 0.1, 100.0)
        if len(zeros) <= m - 2 and rng.random() < 0.3:
            zeros += [complex(-0.3 * w, w), complex(-0.3 * w, -w)]
        else:
            zeros.append(w * (1 if rng.random() < 0.3 else -1))
    gain = loguniform(rng, 0.1, 10.0) * (1 if rng.random() < 0.8 else -1)
    den = np.real(np.poly(poles)) * loguniform(rng, 0.1, 10.0)
    num = np.real(np.poly(zeros)) * gain if zeros else np.array([gain])
    return {"poles": [[c.real, c.imag] for c in poles], "zeros": [[c.real, c.imag] for c in zeros]}, \
        [float(x) for x in num], [float(x) for x in den]


def named():
    return [
        ("python-control step_info docstring", [-1.0, 1.0], [1.0, 1.0, 1.0]),
        ("MATLAB 'Numeric Values of Time-Domain System Characteristics'", [8.0, 18.0, 32.0], [1.0, 6.0, 14.0, 24.0]),
        ("MATLAB stepinfo reference page", [1.0, 5.0, 5.0], [1.0, 1.65, 5.0, 6.5, 2.0]),
        ("1/(s+1)^2", [1.0], [1.0, 2.0, 1.0]),
        ("first order 1/(s+1)", [1.0], [1.0, 1.0]),
        ("overdamped 2/((s+1)(s+2))", [2.0], [1.0, 3.0, 2.0]),
        ("biproper (s+2)/(s+1)", [1.0, 2.0], [1.0, 1.0]),
        ("negative gain -3/(s^2+s+4)", [-3.0], [1.0, 1.0, 4.0]),
    ]


def systems(rng):
    out = []
    for name, num, den in named():
        out.append(dict(family="named", name=name, params={}, num=num, den=den))
    for i in range(70):
        p, num, den = pd_loop(rng, zeta=1.0 if i % 10 == 0 else None)
        out.append(dict(family="pd", name=f"pd{i}", params=p, num=num, den=den))
    for i in range(60):
        p, num, den = pid_loop(rng, on_error=True)
        out.append(dict(family="pid_error", name=f"pid_error{i}", params=p, num=num, den=den))
    for i in range(60):
        p, num, den = pid_loop(rng, on_error=False)
        out.append(dict(family="pid_measurement", name=f"pid_measurement{i}", params=p, num=num, den=den))
    for i in range(60):
        p, num, den = generic(rng)
        out.append(dict(family="generic", name=f"generic{i}", params=p, num=num, den=den))
    for i in range(40):
        # K/(tau s + 1), and (a s + K)/(tau s + 1) for every 4th
        tau, K = loguniform(rng, 1e-3, 100.0), loguniform(rng, 0.01, 100.0) * (1 if rng.random() < 0.7 else -1)
        a = float(rng.uniform(-2, 2)) * tau * abs(K) if i % 4 == 3 else 0.0
        num = [a, K] if a != 0.0 else [K]
        out.append(dict(family="first_order", name=f"first_order{i}", params=dict(tau=tau, K=K, a=a), num=num,
                        den=[tau, 1.0]))
    return out


def grid_systems(rng, count):
    """Random TFs for the default-grid file: any pole pattern python-control accepts."""
    out = []
    while len(out) < count:
        n = int(rng.integers(1, 6))
        poles = []
        while len(poles) < n:
            u = rng.random()
            w = 10 ** rng.uniform(-2, 3)
            if u < 0.45 and len(poles) <= n - 2:
                z = rng.uniform(0.01, 0.99) if rng.random() < 0.9 else 0.0
                re = -z * w if rng.random() < 0.95 else z * w
                poles += [complex(re, w * math.sqrt(1 - z * z)), complex(re, -w * math.sqrt(1 - z * z))]
            elif u < 0.55 and len(poles) <= n - 2:
                poles += [-w, -w]
            elif u < 0.6:
                poles.append(0.0)
            else:
                poles.append(-w if rng.random() < 0.95 else w)
        den = np.real(np.poly(poles)) * 10 ** rng.uniform(-3, 3)
        m = int(rng.integers(0, n + 1))
        zeros = []
        while len(zeros) < m:
            w = 10 ** rng.uniform(-2, 3)
            if rng.random() < 0.3 and len(zeros) <= m - 2:
                zeros += [complex(-0.3 * w, w), complex(-0.3 * w, -w)]
            else:
                zeros.append(w * rng.choice([-1, 1]))
        num = np.real(np.poly(zeros)) * 10 ** rng.uniform(-3, 3) if zeros else np.array([10 ** rng.uniform(-3, 3)])
        out.append(([float(x) for x in num], [float(x) for x in den]))
    return out


# ---------------------------------------------------------------- the grid rule, restated

def restated_ideal(num, den):
    """_ideal_tfinal_and_dt in closed form (what servolab's analysis::grid implements).

    Eigenvalues and the balanced matrix come from LAPACK here; servolab ports dgebal and
    dlanv2 instead.  Complex modes: never 'ok' (Re(l^T r) = 0 up to rounding), no size.
    Real modes: closed-form companion eigenvectors carried to b's coordinates, with the
    exact zeros of the block-triangular structure, and python-control's row-wise rescaling
    that leaves them in b's row order."""
    sys_ss = _convert_to_statespace(ct.tf(num, den))
    A, C = np.asarray(sys_ss.A), np.asarray(sys_ss.C).ravel()
    n = A.shape[0]
    if n == 0:
        return 5.0, 0.1
    a = np.concatenate([[1.0], -A[0, :]])
    sqrt_eps = np.sqrt(np.spacing(1.0))
    b, (sca, perm) = sla.matrix_balance(A, separate=True)
    _, lo, hi, _, _ = sla.lapack.dgebal(A, scale=1, permute=1)  # lo, hi 0-based
    p = sla.eigvals(b)
    iso = [j for j in range(n) if j < lo or j > hi]
    used = []
    sens, ok, dc = [], [], []
    for lam in p:
        if lam.imag != 0:
            sens.append(1e12)
            ok.append(False)
            dc.append(0.0)
            continue
        x = lam.real
        r = np.array([x ** (n - 1 - j) for j in range(n)])
        lv = np.zeros(n)
        acc = 0.0
        for j in range(n):
            acc = acc * x + a[j]
            lv[j] = acc
        rb, lb = r[perm] / sca, lv[perm] * sca
        pos = [j for j in iso if b[j, j] == x and j not in used]
        if pos:
            used.append(pos[0])
            rb[pos[0] + 1:] = 0
            lb[:pos[0]] = 0
        else:
            rb[hi + 1:] = 0
            lb[:lo] = 0
        dot = float(np.dot(rb, lb))
        q = abs(dot) / (np.linalg.norm(rb) * np.linalg.norm(lb))
        s = min(1e12, 1 / max(1e-12, q)) if np.isfinite(q) else 1e12
        sens.append(s)
        ok.append(s <= 1 / sqrt_eps)
        rp, lp = rb.copy(), lb.copy()
        rp[perm] *= sca
        lp[perm] /= sca
        dc.append(abs(np.dot(C, rp)) * abs(lp[0]) / abs(dot) if s <= 1 / sqrt_eps else 0.0)
    sens, ok, dc = np.array(sens), np.array(ok), np.array(dc)
    p = p.astype(complex)
    p[np.abs(p) < np.spacing(sens * np.linalg.norm(b, 1))] = 0.0
    wn = np.abs(p)
    origin = bool(np.any(wn == 0))
    dc[wn != 0] /= wn[wn != 0]
    dc[wn == 0] = 0
    rel = (dc > 0.1 * dc.max()) | ~ok
    tf, dt = [], []
    for lam, w in zip(p[rel], wn[rel]):
        if w == 0:
            continue
        if lam.imag != 0 and abs(lam.real) <= sqrt_eps:
            tf.append(5 * 2 * np.pi / w)
            dt.append(2 * np.pi / 25 / w)
        else:
            t = np.log(1000) / abs(lam.real)
            tf.append(t)
            dt.append(min(t / 50, 2 * np.pi / 25 / w))
    if not tf:
        return 25.0, 0.5
    return max(tf) * (5 if origin else 1), min(dt)


# ---------------------------------------------------------------- main

def record(entry):
    sys_ = ct.tf(entry["num"], entry["den"])
    T = _default_time_vector(sys_)
    ideal = _ideal_tfinal_and_dt(sys_)
    try:
        info = ct.step_info(sys_)
        info = {k: finite_or_none(info[k]) for k in KEYS}
        err = None
    except IndexError as e:  # a rise-time level never reached on the grid
        info, err = None, f"IndexError: {e}"
    resp = ct.step_response(sys_, T)
    y = np.asarray(resp.outputs).ravel()
    n = len(T)
    idx = sorted({0, 1, n // 7, n // 3, n // 2, (2 * n) // 3, n - 2, n - 1})
    return T, ideal, dict(entry, tfinal=float(T[-1]), n=n, ideal_tfinal=float(ideal[0]), ideal_dt=float(ideal[1]),
                          info=info, error=err,
                          y_samples=[[i, float(y[i])] for i in idx])


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=DEFAULT_OUT)
    ap.add_argument("--check-only", action="store_true", help="run the checks, write nothing")
    args = ap.parse_args()
    if ct.__version__ != "0.10.2":
        print(f"warning: python-control {ct.__version__}, the reference was made with 0.10.2", file=sys.stderr)
    warnings.simplefilter("ignore")
    rng = np.random.default_rng(SEED)
    failures = []

    # 1. python-control's docstring example, printed to 4 significant digits
    doc = ct.step_info(ct.tf([-1, 1], [1, 1, 1]))
    printed = dict(RiseTime=1.256, SettlingTime=9.071, SettlingMin=0.9011, SettlingMax=1.208, Overshoot=20.85,
                   Undershoot=27.88, Peak=1.208, PeakTime=4.187, SteadyStateValue=1.0)
    for k, v in printed.items():
        if f"{doc[k]:3.4}" != f"{v:3.4}":
            failures.append(f"docstring example {k}: {doc[k]} vs printed {v}")

    lines = []
    for entry in systems(rng):
        T, ideal, rec = record(entry)
        n = len(T)
        if not np.array_equal(T[:-1], (np.arange(n) * (ideal[0] / (n - 1)))[:-1]) or T[-1] != ideal[0]:
            failures.append(f"{entry['name']}: T is not i*(tfinal/(N-1))")
        if restated_ideal(entry["num"], entry["den"]) != tuple(map(float, ideal)):
            failures.append(f"{entry['name']}: restated grid rule {restated_ideal(entry['num'], entry['den'])} != {ideal}")
        if n != int(np.clip(np.ceil(ideal[0] / ideal[1]) + 1, 100, 5000)) or T[-1] != ideal[0]:
            failures.append(f"{entry['name']}: N/tfinal rule")
        if rec["error"]:
            print(f"note: {entry['name']}: step_info raised {rec['error']}", file=sys.stderr)
        lines.append(rec)

    grid_lines = []
    for num, den in grid_systems(rng, 600):
        sys_ = ct.tf(num, den)
        ideal = _ideal_tfinal_and_dt(sys_)
        T = _default_time_vector(sys_)
        if restated_ideal(num, den) != tuple(map(float, ideal)):
            failures.append(f"grid {num} {den}: restated {restated_ideal(num, den)} != {ideal}")
        grid_lines.append(dict(num=num, den=den, ideal_tfinal=float(ideal[0]), ideal_dt=float(ideal[1]),
                               tfinal=float(T[-1]), n=len(T)))

    for f in failures:
        print("CHECK FAILED:", f, file=sys.stderr)
    fam = {}
    for rec in lines:
        fam[rec["family"]] = fam.get(rec["family"], 0) + 1
    print(f"{len(lines)} step_info systems {fam}, {len(grid_lines)} grid systems, {len(failures)} check failures")
    if failures:
        return 1
    if args.check_only:
        return 0

    versions = f"python-control {ct.__version__} (numpy {np.__version__}, scipy {scipy.__version__}, no slycot)"
    header = {
        "source": versions,
        "generator": f"{GENERATOR} (seed {SEED})",
        "call": "S = control.step_info(control.tf(num, den)); T = control.timeresp._default_time_vector(sys)",
        "keys": {
            "num, den": "coefficients, descending powers of s",
            "info": "step_info's 9 metrics (null where python-control gives NaN)",
            "tfinal, n": "T[-1], len(T) of the default grid T = linspace(0, tfinal, n)",
            "ideal_tfinal, ideal_dt": "_ideal_tfinal_and_dt(sys)",
            "y_samples": "[i, y[i]] of step_response(sys, T).outputs",
            "params": "pd / pid: J [kg m^2], B [N m s/rad], K [N m/V], zeta, omega [rad/s], Kp, Kd, Ki (THEORY.md 4-5)",
        },
    }
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "step_info.jsonl", "w") as fh:
        fh.write(json.dumps(header) + "\n")
        for rec in lines:
            fh.write(json.dumps(rec) + "\n")
    gheader = dict(header, keys={"num, den": header["keys"]["num, den"],
                                 "ideal_tfinal, ideal_dt": header["keys"]["ideal_tfinal, ideal_dt"],
                                 "tfinal, n": header["keys"]["tfinal, n"]},
                   call="control.timeresp._ideal_tfinal_and_dt(sys), _default_time_vector(sys)")
    with open(args.out / "default_grid.jsonl", "w") as fh:
        fh.write(json.dumps(gheader) + "\n")
        for rec in grid_lines:
            fh.write(json.dumps(rec) + "\n")
    print(f"wrote {args.out / 'step_info.jsonl'} and {args.out / 'default_grid.jsonl'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
