"""Reference for `servolab tune --json`: python-control 0.10.2 on seeded random bare plants.

For each plant K / (J s^2 + B s) and design (zeta, omega), the gains follow docs/theory.md §4
(Kp = w^2 J / K, Kd = (2 zeta w J - B) / K), the PID's Ki is the Routh bound / 10 (the
default margin) or a given fraction of it, and python-control computes the closed loops'
poles and `step_info`:
  PD, derivative on the measurement:  K Kp / (J s^2 + (B + K Kd) s + K Kp)
  PID, derivative on the error:       K (Kd s^2 + Kp s + Ki) / (J s^3 + (B + K Kd) s^2 + K Kp s + K Ki)
Writes crates/servolab-cli/tests/data/tune_python_control.jsonl.

Run: ~/.cache/servolab-peers/pc/bin/python tools/reference/gen_tune.py
"""
import json
import os

import control as ct
import numpy as np

rng = np.random.default_rng(20261213)
out = os.path.join(os.path.dirname(__file__), "../../crates/servolab-cli/tests/data/tune_python_control.jsonl")
keys = ["RiseTime", "SettlingTime", "SettlingMin", "SettlingMax", "Overshoot", "Undershoot", "Peak", "PeakTime",
        "SteadyStateValue"]
with open(out, "w") as f:
    for i in range(40):
        J = float(10 ** rng.uniform(-4, 1))
        K = float(10 ** rng.uniform(-2, 1))
        w = float(10 ** rng.uniform(0, 2.3))
        zeta = float(rng.choice([1.0, float(rng.uniform(0.3, 2.0))]))
        # B below 2 zeta w J so that Kd > 0
        B = float(rng.uniform(0, 0.9) * 2 * zeta * w * J)
        kp = w * w * J / K
        kd = (2 * zeta * w * J - B) / K
        ki_max = (B + K * kd) * kp / J
        frac = 0.1 if i % 2 == 0 else float(rng.uniform(0.02, 0.8))
        ki = frac * ki_max
        pd = ct.tf([K * kp], [J, B + K * kd, K * kp])
        pid = ct.tf([K * kd, K * kp, K * ki], [J, B + K * kd, K * kp, K * ki])
        row = {
            "inertia": J, "damping": B, "gain": K, "omega": w, "zeta": zeta, "ki": ki if i % 2 else None,
            "kp": kp, "kd": kd, "ki_max": ki_max, "ki_used": ki,
            "ess_per_unit_disturbance": 1.0 / (K * kp),
            "poles": sorted([[p.real, p.imag] for p in pd.poles()]),
            "step": {k: float(v) for k, v in ct.step_info(pd).items() if k in keys},
            "pid_poles": sorted([[p.real, p.imag] for p in pid.poles()]),
            "pid_step": {k: float(v) for k, v in ct.step_info(pid).items() if k in keys},
        }
        f.write(json.dumps(row) + "\n")
print("wrote", out)
