#!/usr/bin/env python3
"""Gain and phase margins of open loops from python-control 0.10.2.

Writes (or --out DIR):
    crates/servolab/tests/data/analysis/margins.jsonl
        line 1   header (versions, seed, key meanings)
        then     one seeded open loop L = num/den per line (descending powers of s) with
                 control.stability_margins(L) (gm, pm, wpc, wgc) and
                 control.stability_margins(L, returnall=True) (all crossings)
                 families: docs/theory.md 4-5 loops (PD with the derivative on the error,
                 PID with the derivative on the error, plain P), generic delay-free lags
                 with 0-2 integrators, and named examples

Run with the venv that has control==0.10.2 (numpy 2.4.6, scipy 1.17.1, no slycot):
    ~/.cache/servolab-peers/pc/bin/python tools/reference/gen_margins.py

The script checks the conventions written in tools/reference/README.md (the choice
among crossings restated from the returnall arrays, inf <=> nan pairing, the closed
form GM = 6/K of K/(s(s+1)(s+2)), MATLAB's documented tf(1,[1 2 1 0]) numbers) and
exits non-zero if one fails.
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

GENERATOR = "tools/reference/gen_margins.py"
SEED = 707
TOOL_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_OUT = TOOL_ROOT / "crates" / "servolab" / "tests" / "data" / "analysis"


def finite_or_none(x):
    x = float(x)
    return x if math.isfinite(x) else None


def loguniform(rng, lo, hi):
    return float(10 ** rng.uniform(math.log10(lo), math.log10(hi)))


# ---------------------------------------------------------------- systems

def plant_and_tuning(rng):
    """docs/theory.md 3-4: J theta'' + B theta' = K V; PD tuned against s^2 + 2 zeta w s + w^2."""
    while True:
        J = loguniform(rng, 1e-4, 10.0)
        B = float(rng.uniform(0.0, 1.0))
        K = loguniform(rng, 0.01, 10.0)
        z = float(rng.uniform(0.3, 2.0))
        w = loguniform(rng, 1.0, 200.0)
        Kp = w * w * J / K
        Kd = (2 * z * w * J - B) / K
        if Kd >= 0 and B > 0:
            return dict(J=J, B=B, K=K, zeta=z, omega=w, Kp=Kp, Kd=Kd)


def pd_loop(rng):
    """L = (Kd s + Kp) K / (J s^2 + B s)."""
    p = plant_and_tuning(rng)
    J, B, K, Kp, Kd = p["J"], p["B"], p["K"], p["Kp"], p["Kd"]
    return p, [K * Kd, K * Kp], [J, B, 0.0]


def pid_loop(rng):
    """L = (Kd s^2 + Kp s + Ki)/s * K/(J s^2 + B s); Ki up to 3x the Routh bound (some unstable)."""
    p = plant_and_tuning(rng)
    J, B, K, Kp, Kd = p["J"], p["B"], p["K"], p["Kp"], p["Kd"]
    ki_max = (B + K * Kd) * Kp / J  # Routh: closed loop stable iff Ki < (B + K Kd) Kp / J
    frac = loguniform(rng, 1e-3, 3.0)
    Ki = frac * ki_max
    p.update(Ki=Ki, Ki_max=ki_max, Ki_fraction=frac)
    return p, [K * Kd, K * Kp, K * Ki], [J, B, 0.0, 0.0]


def plain_loop(rng):
    """L = K Kp / (J s^2 + B s)."""
    p = plant_and_tuning(rng)
    J, B, K, Kp = p["J"], p["B"], p["K"], p["Kp"]
    return p, [K * Kp], [J, B, 0.0]


def generic(rng):
    """k * prod(s - z) / (s^m prod(s - p)): m = 0..2 integrators, 1-4 lags (real or lightly to
    well damped pairs, a few unstable), 0..order-1 zeros (some RHP), a few biproper, gain
    scaled so that |L| = 10^U(-1, 1.5) at a random frequency among the poles, 10% negative."""
    m = int(rng.choice([0, 1, 2], p=[0.4, 0.45, 0.15]))
    n = int(rng.integers(1, 5))
    poles = []
    while len(poles) < n:
        w = loguniform(rng, 0.1, 100.0)
        if len(poles) <= n - 2 and rng.random() < 0.4:
            z = float(rng.uniform(0.02, 0.9))
            sgn = 1 if rng.random() < 0.95 else -1
            poles += [complex(-sgn * z * w, w * math.sqrt(1 - z * z)), complex(-sgn * z * w, -w * math.sqrt(1 - z * z))]
        else:
            poles.append(-w if rng.random() < 0.93 else w)
    order = n + m
    nz = int(rng.integers(0, order)) if rng.random() < 0.9 else order
    zeros = []
    while len(zeros) < nz:
        w = loguniform(rng, 0.1, 100.0)
        if len(zeros) <= nz - 2 and rng.random() < 0.25:
            zeros += [complex(-0.3 * w, w), complex(-0.3 * w, -w)]
        else:
            zeros.append(-w if rng.random() < 0.75 else w)
    den = np.polymul(np.real(np.poly(poles)), np.concatenate([[1.0], np.zeros(m)]))
    num = np.real(np.poly(zeros)) if zeros else np.array([1.0])
    mags = [abs(c) for c in poles]
    w_ref = loguniform(rng, min(mags) / 3, max(mags) * 3)
    g = np.polyval(num, 1j * w_ref) / np.polyval(den, 1j * w_ref)
    k = loguniform(rng, 0.1, 30.0) / abs(g) * (1 if rng.random() < 0.9 else -1)
    scale = loguniform(rng, 0.1, 10.0)
    num = num * k * scale
    den = den * scale
    params = {"integrators": m, "poles": [[c.real, c.imag] for c in poles], "zeros": [[c.real, c.imag] for c in zeros],
              "w_ref": w_ref}
    return params, [float(x) for x in num], [float(x) for x in den]


def named():
    p3 = [1.0, 3.0, 2.0, 0.0]  # s (s + 1) (s + 2)
    return [
        ("K/(s(s+1)(s+2)), K=1", [1.0], p3),
        ("K/(s(s+1)(s+2)), K=2", [2.0], p3),
        ("K/(s(s+1)(s+2)), K=0.5", [0.5], p3),
        ("K/(s(s+1)(s+2)), K=10 (unstable)", [10.0], p3),
        ("python-control margin docstring and MATLAB margin page: 1/(s^3+2s^2+s)", [1.0], [1.0, 2.0, 1.0, 0.0]),
        ("two phase crossovers: 100(s+1)^2/(s^3(s+10)^2)", [100.0, 200.0, 100.0], [1.0, 20.0, 100.0, 0.0, 0.0, 0.0]),
        ("one lower phase crossover: 30(s+1)^2/(s^3(s+10))", [30.0, 60.0, 30.0], [1.0, 10.0, 0.0, 0.0, 0.0]),
        ("300(s+0.1)^2/(s^2(s+1)(s+5)(s+10))", [300.0, 60.0, 3.0], [1.0, 16.0, 65.0, 50.0, 0.0, 0.0]),
        ("two gain crossovers: 0.5/(s^2+0.1s+1)", [0.5], [1.0, 0.1, 1.0]),
        ("negative DC gain, crossover at w=0: -2/(s+1)", [-2.0], [1.0, 1.0]),
        ("negative gain with an integrator: -1/(s(s+1))", [-1.0], [1.0, 1.0, 0.0]),
        ("unstable open loop: (s+1)/(s(s-1))", [1.0, 1.0], [1.0, -1.0, 0.0]),
        ("all-pass (1-s)/(1+s)", [-1.0, 1.0], [1.0, 1.0]),
        ("no crossing: 0.5/(s+1)", [0.5], [1.0, 1.0]),
        ("imaginary poles 1/(s^2+1)", [1.0], [1.0, 0.0, 1.0]),
        ("PD with B = 0: (0.2 s + 1)/(0.01 s^2)", [0.2, 1.0], [0.01, 0.0, 0.0]),
    ]


def systems(rng):
    out = []
    for name, num, den in named():
        out.append(dict(family="named", name=name, params={}, num=num, den=den))
    for i in range(50):
        p, num, den = pd_loop(rng)
        out.append(dict(family="pd", name=f"pd{i}", params=p, num=num, den=den))
    for i in range(80):
        p, num, den = pid_loop(rng)
        out.append(dict(family="pid", name=f"pid{i}", params=p, num=num, den=den))
    for i in range(30):
        p, num, den = plain_loop(rng)
        out.append(dict(family="plain", name=f"plain{i}", params=p, num=num, den=den))
    for i in range(160):
        p, num, den = generic(rng)
        out.append(dict(family="generic", name=f"generic{i}", params=p, num=num, den=den))
    return out


# ---------------------------------------------------------------- the choice, restated

def restated_choice(gm_all, pm_all, w180, wc):
    """stability_margins' choice from the returnall arrays (margins.py, the returnall=False
    branch): GM with the smallest |ln GM| (inf if none or all inf), first on ties; PM with the
    smallest |PM|, first on ties; frequencies nan where the margin is inf."""
    finite = [i for i, g in enumerate(gm_all) if not math.isinf(g)]
    if finite:
        key = [abs(math.log(g)) if g > 0 else math.inf for g in gm_all]
        i = min(range(len(key)), key=lambda j: (key[j], j))
        gm, wpc = gm_all[i], w180[i]
    else:
        gm, wpc = math.inf, math.nan
    if len(pm_all):
        i = min(range(len(pm_all)), key=lambda j: (abs(pm_all[j]), j))
        pm, wgc = pm_all[i], wc[i]
    else:
        pm, wgc = math.inf, math.nan
    return gm, pm, wpc, wgc


def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


# ---------------------------------------------------------------- main

def record(entry, failures):
    L = ct.tf(entry["num"], entry["den"])
    gm, pm, sm, wpc, wgc, wms = (float(x) for x in ct.stability_margins(L))
    gm_all, pm_all, sm_all, w180, wc, wstab = ct.stability_margins(L, returnall=True)
    gm_all, pm_all, w180, wc = (np.asarray(a, dtype=float) for a in (gm_all, pm_all, w180, wc))
    r = restated_choice(list(gm_all), list(pm_all), list(w180), list(wc))
    if not all(same(x, y) for x, y in zip(r, (gm, pm, wpc, wgc))):
        failures.append(f"{entry['name']}: restated choice {r} != {(gm, pm, wpc, wgc)}")
    if math.isinf(gm) != math.isnan(wpc) or math.isinf(pm) != math.isnan(wgc):
        failures.append(f"{entry['name']}: inf/nan pairing {(gm, pm, wpc, wgc)}")
    if gm == 0.0 or (math.isfinite(gm) and gm < 0):
        failures.append(f"{entry['name']}: gm = {gm}")
    return dict(entry, gm=finite_or_none(gm), pm=finite_or_none(pm), wpc=finite_or_none(wpc),
                wgc=finite_or_none(wgc),
                all_gm=[finite_or_none(x) for x in gm_all], all_wpc=[float(x) for x in w180],
                all_pm=[float(x) for x in pm_all], all_wgc=[float(x) for x in wc])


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

    # closed form: K/(s(s+1)(s+2)) crosses -180 deg at w = sqrt(2) with |L| = K/6
    for K in (0.5, 1.0, 2.0, 10.0):
        gm, _, _, wpc, _, _ = ct.stability_margins(ct.tf([K], [1, 3, 2, 0]))
        if abs(gm - 6 / K) > 1e-12 * 6 / K or abs(wpc - math.sqrt(2)) > 1e-12:
            failures.append(f"K/(s(s+1)(s+2)), K={K}: gm {gm} wpc {wpc}, want {6 / K}, sqrt(2)")
    # MATLAB's margin page, tf(1,[1 2 1 0]): Gm 6.02 dB, Pm 21.4 deg (printed on the plot)
    gm, pm, _, _, _, _ = ct.stability_margins(ct.tf([1], [1, 2, 1, 0]))
    if f"{20 * math.log10(gm):.2f}" != "6.02" or f"{pm:.1f}" != "21.4":
        failures.append(f"MATLAB margin example: {20 * math.log10(gm)} dB, {pm} deg")

    lines = [record(e, failures) for e in systems(rng)]

    for f in failures:
        print("CHECK FAILED:", f, file=sys.stderr)
    fam = {}
    for rec in lines:
        fam[rec["family"]] = fam.get(rec["family"], 0) + 1
    n_gm = sum(rec["gm"] is not None for rec in lines)
    n_pm = sum(rec["pm"] is not None for rec in lines)
    n_multi = sum(len(rec["all_wpc"]) > 1 or len(rec["all_wgc"]) > 1 for rec in lines)
    print(f"{len(lines)} open loops {fam}: finite gm {n_gm}, finite pm {n_pm}, several crossings {n_multi}; "
          f"{len(failures)} check failures")
    if failures:
        return 1
    if args.check_only:
        return 0

    versions = f"python-control {ct.__version__} (numpy {np.__version__}, scipy {scipy.__version__}, no slycot)"
    header = {
        "source": versions,
        "generator": f"{GENERATOR} (seed {SEED})",
        "call": "gm, pm, sm, wpc, wgc, wms = control.stability_margins(control.tf(num, den)); "
                "all_* = control.stability_margins(L, returnall=True)",
        "keys": {
            "num, den": "open loop L(s), coefficients in descending powers of s",
            "gm, wpc": "gain margin (linear) and its phase-crossover frequency [rad/s]; null where inf / nan",
            "pm, wgc": "phase margin [deg] and its gain-crossover frequency [rad/s]; null where inf / nan",
            "all_gm, all_wpc": "every phase crossing python-control keeps (w >= 0, L(jw) <= 0), sorted by w; "
                               "gm null where inf (L = 0 there)",
            "all_pm, all_wgc": "every gain crossing (w > 0, |L| = 1), sorted by w",
            "params": "pd / pid / plain: J [kg m^2], B [N m s/rad], K [N m/V], zeta, omega [rad/s], Kp, Kd, Ki "
                      "(THEORY.md 4-5); generic: integrators, poles, zeros [re, im], w_ref",
        },
    }
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "margins.jsonl", "w") as fh:
        fh.write(json.dumps(header) + "\n")
        for rec in lines:
            fh.write(json.dumps(rec) + "\n")
    print(f"wrote {args.out / 'margins.jsonl'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
