#!/usr/bin/env python3
"""Event-driven reference simulation of Coulomb friction with stiction (stick-slip).

Writes `crates/servolab/tests/data/stiction/NAME.reference.json` for the scenarios in that
folder. It reads servolab's model, drives and scenario files but never calls servolab's
simulator: the closed loop is integrated here from the equations below, with

- Pinocchio 4.1.0 (Carpentier et al., "The Pinocchio C++ library", SII 2019; PyPI `pin`) for
  the rigid body: D(q) = crba(q) (symmetrized), h(q, q̇) = rnea(q, q̇, 0), gravity included;
- SciPy's `solve_ivp(method="DOP853", rtol=1e-12, atol=1e-12)` (Hairer, Nørsett & Wanner's
  8(5,3) Dormand–Prince pair; Virtanen et al., "SciPy 1.0", Nature Methods 2020) with
  terminal events for every friction switch.

The model (servolab's: README.md, crates/servolab/src/sim/plant.rs, actuator/motor.rs,
control/pid.rs, model/drives.rs). Per joint k, a DC motor through gear ratio N (θ_m = N q),
L_a = 0:

    V_k = clamp(u_k, ±V_max),  i_k = (V_k − K_b N q̇_k) / R_a,  τ_k = N K_t i_k
    D_tot(q) q̈ + h(q, q̇) + N² B_m q̇ + f = τ,     D_tot = D(q) + diag(N² J_m)

f is zero except on the ONE joint c that has Coulomb friction (every other T_c is 0):

    moving:  f_c = F+ = |N| T_c+ (q̇_c > 0),  f_c = F− = |N| T_c− (q̇_c < 0)   (T_c− ≤ 0)
    stuck:   q̇_c = 0, q̈_c = 0, f_c = λ with F− ≤ λ ≤ F+

With a = D_tot⁻¹ (τ − h − N² B_m q̇) the acceleration with joint c's friction removed (the
other joints free), holding joint c needs

    λ = a_c / (D_tot⁻¹)_cc      (= τ_c − h_c − Σ_j D_cj q̈_j of the locked solve)

While stuck, the locked system is integrated: q̈_c = 0 and the free joints from the reduced
equations D_ff q̈_f = (τ − h − N² B_m q̇)_f (rows and columns of c removed). Events:

- stuck, λ reaches F+ (or F−): *breakaway*, the joint slips forward (backward) with f_c = F±;
  its acceleration a_c − F± (D_tot⁻¹)_cc then has the sign of the slip;
- moving, q̇_c reaches 0: *stick* if F− ≤ λ ≤ F+ there (q̇_c set to 0), else *reversal*
  (it moves on the other way, friction switched);
- at every control sample the command changes, so a stuck joint's λ is checked right there
  (a new command can break it away at the sample time exactly); at t = 0 the joint starts at
  rest and the same test decides (an event at t = 0).

The wrong rule servolab applied before issue 20 (plant.rs: `stuck_inertia[k] * accel[k]`, D_kk a_k) is
evaluated along the exact trajectory for contrast only; it never enters the dynamics here.

The controller is servolab's independent-joint PID on the motor side, sampled at the
scenario's control rate (zero-order hold), derivative on the measurement, no filter, no
anti-windup: e_m = N (q_d − q), u = K_p e_m + I + D, D = −K_d N q̇; the integral is forward
Euler counting the first sample, I_0 = 0, I_k = I_{k−1} + K_i (t_k − t_{k−1}) e_{m,k−1}, as
servolab's pid.rs documents it (servolab before issue 20 skipped the first sample; both
scenarios start at rest on the reference, e_{m,0} = 0, where the two agree).

Before simulating, the rigid-body and drive terms are checked against servolab's own
`servolab dynamics MODEL --drives FILE --with-actuators` at seeded random states (τ with
friction, D_tot, g, and forward dynamics), to 1e-9 relative; pass `--servolab PATH` (default:
$SERVOLAB, else target/release/servolab) or `--no-servolab-check`.

Usage (from the repository root):

    ~/.cache/servolab-peers/venv/bin/python tools/reference/gen_stiction.py            # writes
    ~/.cache/servolab-peers/venv/bin/python tools/reference/gen_stiction.py --check-only
    ... --out DIR   (write elsewhere)
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
import time
import tomllib
from pathlib import Path

import numpy as np
import pinocchio as pin
import scipy
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "crates/servolab/tests/data/stiction"
PUMA_DH = ROOT / "crates/servolab/src/model/builtin/puma560.toml"  # builtin:puma560, read only
CASES = ["ur5-elbow-holds", "puma-pid-j2-sticks"]
RTOL = ATOL = 1e-12
DECIMATE = 10  # keep every 10th control sample (10 ms at 1 kHz) in the JSON
CHECK_TOL = 1e-9
SEED = 20240611

DRIVE_FIELDS = {
    "rotor_inertia": 0.0, "viscous_friction": 0.0, "coulomb_pos": 0.0, "coulomb_neg": 0.0,
    "gear_ratio": None, "torque_constant": None, "back_emf": None, "resistance": None,
    "inductance": 0.0, "voltage_limit": None, "current_limit": None,
}


# ---------------------------------------------------------------------------------------
# the robot: Pinocchio rigid body + servolab's drives
# ---------------------------------------------------------------------------------------

def puma_from_dh(dh: dict) -> pin.Model:
    """The standard-DH table as a Pinocchio model: joint i turns about z of F_{i−1} Rz(θ_i);
    link i's frame F_i is Tz(d) Tx(a) Rx(α) in that joint frame, its inertia given in F_i."""
    assert dh["convention"] == "standard"
    model = pin.Model()
    model.gravity = pin.Motion(np.array([0.0, 0.0, -9.81, 0.0, 0.0, 0.0]))
    assert dh["gravity"] == [0.0, 0.0, -9.81]
    parent, placement = 0, pin.SE3.Identity()
    for i, link in enumerate(dh["links"]):
        assert link.get("joint", "revolute") == "revolute" and link.get("theta", 0.0) == 0.0
        jid = model.addJoint(parent, pin.JointModelRZ(), placement, link.get("joint_name", f"joint{i + 1}"))
        a, alpha, d = link["a"], link["alpha"], link["d"]
        ca, sa = math.cos(alpha), math.sin(alpha)
        rot_x = np.array([[1.0, 0.0, 0.0], [0.0, ca, -sa], [0.0, sa, ca]])
        f_i = pin.SE3(rot_x, np.array([a, 0.0, d]))  # Tz(d) Tx(a) Rx(α)
        inertia = np.diag(link.get("inertia", [0.0, 0.0, 0.0]))
        assert len(link.get("inertia", [])) in (0, 3)
        body = pin.Inertia(link.get("mass", 0.0), np.array(link.get("com", [0.0] * 3)), inertia)
        model.appendBodyToJoint(jid, body, f_i)
        parent, placement = jid, f_i
    return model


def merge_drives(drives: dict[str, dict], path: Path) -> None:
    """Applies a servolab drives file: each [drives.NAME] (with [default]) replaces that
    joint's drive as a whole; joints it does not list keep theirs (model/drives.rs)."""
    doc = tomllib.loads(path.read_text())
    default = doc.get("default", {})
    for name, table in doc.get("drives", {}).items():
        assert name in drives, f"{path}: unknown joint {name}"
        d = dict(DRIVE_FIELDS)
        d.update(default)
        d.update(table)
        drives[name] = d


class Robot:
    """D_tot(q), h(q, q̇), the drives and the one joint with Coulomb friction."""

    def __init__(self, scenario_path: Path):
        sc = tomllib.loads(scenario_path.read_text())
        self.scenario = sc
        here = scenario_path.parent
        if sc["model"] == "builtin:puma560":
            dh = tomllib.loads(PUMA_DH.read_text())
            self.model = puma_from_dh(dh)
            names = [l.get("joint_name", f"joint{i + 1}") for i, l in enumerate(dh["links"])]
            drives = {}
            for n, l in zip(names, dh["links"]):
                d = dict(DRIVE_FIELDS)
                d.update(l["drive"])
                drives[n] = d
        else:
            self.model = pin.buildModelFromUrdf(str(here / sc["model"]))
            names = [self.model.names[j] for j in range(1, self.model.njoints)]
            drives = {k: None for k in names}  # a URDF has no drives
        if "drives" in sc:
            merge_drives(drives, here / sc["drives"])
        self.names = names
        self.n = n = self.model.nv
        assert n == len(names) and self.model.nq == n
        assert list(self.model.gravity.linear) == [0.0, 0.0, -9.81]
        self.data = self.model.createData()
        assert all(drives[k] is not None for k in names), "every joint needs a DC motor"
        self.drives = [drives[k] for k in names]
        f = lambda key: np.array([d[key] for d in self.drives], dtype=float)
        for d in self.drives:
            assert d["inductance"] in (0, 0.0) and d["current_limit"] is None
            assert d["torque_constant"] is not None and d["resistance"] is not None
            if d["back_emf"] is None:
                d["back_emf"] = d["torque_constant"]
        self.N, self.Jm, self.Bm = f("gear_ratio"), f("rotor_inertia"), f("viscous_friction")
        self.Kt, self.Kb, self.Ra, self.Vmax = f("torque_constant"), f("back_emf"), f("resistance"), f("voltage_limit")
        self.armature = self.N ** 2 * self.Jm
        self.viscous = self.N ** 2 * self.Bm
        fpos, fneg = np.abs(self.N) * f("coulomb_pos"), np.abs(self.N) * f("coulomb_neg")
        with_friction = [k for k in range(n) if fpos[k] != 0.0 or fneg[k] != 0.0]
        assert len(with_friction) == 1, "exactly one joint with Coulomb friction (λ scalar)"
        self.c = with_friction[0]
        self.fpos, self.fneg = float(fpos[self.c]), float(fneg[self.c])
        assert self.fneg < 0.0 < self.fpos

    def mass(self, q):
        """D_tot(q) = D(q) + diag(N² J_m), symmetrized from Pinocchio's crba."""
        m = pin.crba(self.model, self.data, q).copy()
        m = np.triu(m) + np.triu(m, 1).T
        return m + np.diag(self.armature)

    def bias(self, q, qd):
        """h(q, q̇) = C(q, q̇) q̇ + g(q) = rnea(q, q̇, 0)."""
        return pin.rnea(self.model, self.data, q, qd, np.zeros(self.n)).copy()

    def motor_torque(self, u, qd):
        v = np.clip(u, -self.Vmax, self.Vmax)
        i = (v - self.Kb * self.N * qd) / self.Ra
        return self.N * self.Kt * i, v, i

    def free_terms(self, q, qd, u):
        """D_tot and r = τ − h − N² B_m q̇ (no Coulomb friction anywhere)."""
        tau, _, _ = self.motor_torque(u, qd)
        return self.mass(q), tau - self.bias(q, qd) - self.viscous * qd

    def check_holding(self, q, qd, u, mode_after):
        """The two forms of λ agree (a_c/(D⁻¹)_cc and τ_c − h_c − N² B_m q̇_c − Σ_j D_cj q̈_j of the
        locked solve), and a slip's acceleration under kinetic friction has its direction."""
        lam, _ = self.holding(q, qd, u)
        m, r = self.free_terms(q, qd, u)
        locked = self.accel(q, qd, u, 0)
        c = self.c
        lam2 = r[c] - m[c] @ locked
        assert abs(lam - lam2) <= 1e-9 * max(1.0, abs(lam)), (lam, lam2)
        if mode_after != 0:
            # at a located breakaway λ = F± and the slip starts from q̈_c = 0 (to rounding)
            qdd_c = self.accel(q, qd, u, mode_after)[c]
            assert qdd_c * mode_after > -1e-9, (mode_after, qdd_c)

    def holding(self, q, qd, u):
        """(λ, D_cc a_c): the exact holding torque a_c/(D_tot⁻¹)_cc and servolab's rule."""
        m, r = self.free_terms(q, qd, u)
        minv = np.linalg.inv(m)
        a = minv @ r
        c = self.c
        return a[c] / minv[c, c], m[c, c] * a[c]

    def accel(self, q, qd, u, mode):
        """q̈ in friction mode +1 / −1 (moving) or 0 (stuck: the locked, reduced system)."""
        m, r = self.free_terms(q, qd, u)
        c = self.c
        if mode == 0:
            free = [k for k in range(self.n) if k != c]
            qdd = np.zeros(self.n)
            qdd[free] = np.linalg.solve(m[np.ix_(free, free)], r[free])
            return qdd
        r[c] -= self.fpos if mode > 0 else self.fneg
        return np.linalg.solve(m, r)

    def rhs(self, t, x, u, mode):
        n = self.n
        q, qd = x[:n], x[n:]
        dx = np.concatenate([qd, self.accel(q, qd, u, mode)])
        if mode == 0:
            dx[self.c] = 0.0
            dx[n + self.c] = 0.0
        return dx


# ---------------------------------------------------------------------------------------
# check against servolab's own dynamics (servolab dynamics --with-actuators)
# ---------------------------------------------------------------------------------------

def check_against_servolab(robot: Robot, scenario_path: Path, exe: Path, rng) -> float:
    """τ = D_tot q̈ + h + N² B_m q̇ + |N| T_c(sign q̇), D_tot, g and forward dynamics at seeded
    random states vs `servolab dynamics`; returns the largest relative difference."""
    n = robot.n
    states = []
    for s in range(4):
        q = rng.uniform(-1.5, 1.5, n)
        qd = rng.uniform(-1.0, 1.0, n) if s != 3 else np.zeros(n)
        qdd = rng.uniform(-1.0, 1.0, n)
        tau_in = rng.uniform(-5.0, 5.0, n)
        states.append((q, qd, qdd, tau_in))
    sc = robot.scenario
    model_arg = sc["model"] if sc["model"].startswith("builtin:") else str(scenario_path.parent / sc["model"])
    with tempfile.TemporaryDirectory() as tmp:
        inp, out = Path(tmp) / "in.jsonl", Path(tmp) / "out.jsonl"
        inp.write_text("".join(json.dumps({"q": list(q), "qd": list(qd), "qdd": list(qdd), "tau": list(ti)}) + "\n"
                               for q, qd, qdd, ti in states))
        cmd = [str(exe), "dynamics", model_arg, "--with-actuators", "--input", str(inp), "--output", str(out)]
        if "drives" in sc:
            cmd[3:3] = ["--drives", str(scenario_path.parent / sc["drives"])]
        subprocess.run(cmd, check=True, capture_output=True)
        rows = [json.loads(l) for l in out.read_text().splitlines() if l.strip()]
    assert len(rows) == len(states)
    fpos = np.abs(robot.N) * np.array([d["coulomb_pos"] for d in robot.drives])
    fneg = np.abs(robot.N) * np.array([d["coulomb_neg"] for d in robot.drives])
    worst = 0.0

    def cmp(mine, theirs, what):
        nonlocal worst
        mine, theirs = np.asarray(mine, float), np.asarray(theirs, float)
        rel = np.max(np.abs(mine - theirs)) / max(1.0, np.max(np.abs(theirs)))
        assert rel <= CHECK_TOL, f"{what}: servolab and Pinocchio differ by {rel:.3e}"
        worst = max(worst, rel)

    for (q, qd, qdd, tau_in), row in zip(states, rows):
        m = robot.mass(q)
        fric = robot.viscous * qd + np.where(qd > 0, fpos, np.where(qd < 0, fneg, 0.0))
        h = robot.bias(q, qd)
        cmp(m @ qdd + h + fric, row["tau"], "tau")
        cmp(m, row["mass"], "mass")
        cmp(pin.computeGeneralizedGravity(robot.model, robot.data, q), row["gravity"], "gravity")
        cmp(np.linalg.solve(m, tau_in - h - fric), row["qdd"], "qdd")
    return worst


# ---------------------------------------------------------------------------------------
# scenario: reference and controller
# ---------------------------------------------------------------------------------------

class Reference:
    def __init__(self, sc: dict, q0):
        r = sc["reference"]
        self.kind = r.get("type", "step")
        self.q0 = np.array(q0, float)
        self.q1 = np.array(r["target"], float)
        self.at = r.get("at", 0.0)
        self.duration = r.get("duration")
        assert self.kind in ("step", "quintic")

    def __call__(self, t):
        if self.kind == "step":
            return self.q1.copy() if t >= self.at else self.q0.copy()
        if t >= self.duration:
            return self.q1.copy()
        x = t / self.duration
        s = x * x * x * (10.0 - 15.0 * x + 6.0 * x * x)
        return self.q0 + (self.q1 - self.q0) * s


class Pid:
    """servolab's JointPid, every joint: derivative on the measurement, no filter, no
    anti-windup; the integral forward Euler: at each sample, first the previous sample's
    K_i e_m dt, then the command."""

    def __init__(self, robot: Robot, ctl: dict):
        n = robot.n
        vec = lambda v: np.full(n, float(v)) if not isinstance(v, list) else np.array(v, float)
        self.kp, self.kd, self.ki = vec(ctl["kp"]), vec(ctl["kd"]), vec(ctl.get("ki", 0.0))
        assert ctl["type"] in ("pd", "pid") and ctl.get("derivative", "measurement") == "measurement"
        assert ctl.get("derivative_filter", 0.0) == 0.0
        assert ctl["type"] == "pd" or ctl.get("anti_windup") == "none"
        self.N, self.vmax = robot.N, robot.Vmax
        self.integral = np.zeros(n)
        self.e_prev = None

    def update(self, q, qd, q_ref, dt):
        e = self.N * (q_ref - q)
        if self.e_prev is not None and dt > 0.0:
            self.integral = self.integral + self.ki * self.e_prev * dt
        self.e_prev = e
        u = self.kp * e + self.integral - self.kd * self.N * qd
        return np.clip(u, -self.vmax, self.vmax)  # JointPid returns the saturated command


# ---------------------------------------------------------------------------------------
# the event-driven simulation
# ---------------------------------------------------------------------------------------

def simulate(robot: Robot):
    sc = robot.scenario
    sim = sc["simulation"]
    n, c = robot.n, robot.c
    period = 1.0 / sim["control_rate"]
    steps = int(round(sim["duration"] / period))
    assert abs(steps * period - sim["duration"]) < 1e-12 and sim.get("record_rate", sim["control_rate"]) == sim["control_rate"]
    q0 = np.array(sc["initial"]["q"], float)
    qd0 = sc["initial"].get("qd", 0.0)
    assert qd0 == 0.0
    x = np.concatenate([q0, np.zeros(n)])
    ref = Reference(sc, q0)
    pid = Pid(robot, sc["controller"])

    events, wrong_at_events, samples = [], [], {"t": [], "q": [], "qd": [], "u": [], "q_ref": []}
    lam_max = {"abs": -1.0}
    wrong_max = {"abs": -1.0}
    mode = None  # set at t = 0 by the rest test
    stats = {"segments": 0, "rhs": 0}

    def event(t, x, kind, u, mode_after):
        lam, wrong = robot.holding(x[:n], x[n:], u)
        q_ref = ref(t)
        events.append({"t": t, "joint": c, "kind": kind, "q": list(x[:n]),
                       "error": float(q_ref[c] - x[c]), "holding_torque": float(lam)})
        wrong_at_events.append(float(wrong))
        robot.check_holding(x[:n], x[n:], u, mode_after)

    def rest_test(t, x, u, moving_from):
        """Joint c at q̇_c = 0: stick if F− ≤ λ ≤ F+, else slip the way λ pushes."""
        lam, _ = robot.holding(x[:n], x[n:], u)
        if robot.fneg <= lam <= robot.fpos:
            new = 0
        else:
            new = 1 if lam > robot.fpos else -1
        if new == 0:
            kind = "stick"
        elif moving_from in (None, 0):
            kind = "breakaway"
        else:
            kind = "reversal" if new != moving_from else None
        return new, kind

    def track(t, x, u):
        lam, wrong = robot.holding(x[:n], x[n:], u)
        if mode == 0 and abs(lam) > lam_max["abs"]:
            lam_max.update({"abs": abs(lam), "value": float(lam), "t": float(t), "q": list(x[:n])})
        if mode == 0 and abs(wrong) > wrong_max["abs"]:
            wrong_max.update({"abs": abs(wrong), "value": float(wrong), "t": float(t)})

    t = 0.0
    for k in range(steps + 1):
        t = k * period
        q_ref = ref(t)
        u = pid.update(x[:n], x[n:], q_ref, period if k > 0 else 0.0)
        if k % DECIMATE == 0:
            samples["t"].append(t)
            samples["q"].append(list(x[:n]))
            samples["qd"].append(list(x[n:]))
            samples["u"].append(list(u))
            samples["q_ref"].append(list(q_ref))
        if k == steps:
            break
        # a stuck joint (or the start at rest) is tested with the new command
        if mode is None or mode == 0:
            new, kind = rest_test(t, x, u, mode)
            if new != mode and kind:
                event(t, x, kind, u, new)
            mode = new
        t_end = (k + 1) * period
        while True:
            track(t, x, u)
            if mode == 0:
                def g_hi(tt, xx): return robot.holding(xx[:n], xx[n:], u)[0] - robot.fpos
                def g_lo(tt, xx): return robot.holding(xx[:n], xx[n:], u)[0] - robot.fneg
                g_hi.terminal, g_hi.direction = True, 1.0
                g_lo.terminal, g_lo.direction = True, -1.0
                evs = [g_hi, g_lo]
            else:
                def g_v(tt, xx): return xx[n + c]
                g_v.terminal, g_v.direction = True, -float(mode)
                evs = [g_v]
            m = mode

            def f(tt, xx):
                stats["rhs"] += 1
                return robot.rhs(tt, xx, u, m)

            sol = solve_ivp(f, (t, t_end), x, method="DOP853", rtol=RTOL, atol=ATOL, events=evs,
                            dense_output=True)
            assert sol.success, sol.message
            stats["segments"] += 1
            # λ and the wrong rule on a 0.1 ms grid within the segment (stuck only)
            if mode == 0:
                for tt in np.linspace(t, sol.t[-1], max(2, int(math.ceil((sol.t[-1] - t) / (period / 10))) + 1))[1:]:
                    track(tt, sol.sol(tt), u)
            x = sol.y[:, -1].copy()
            if sol.status == 1:  # an event
                te = float(sol.t[-1])
                t = te
                if mode == 0:
                    new = 1 if sol.t_events[0].size else -1
                    event(te, x, "breakaway", u, new)
                    mode = new
                else:
                    x[n + c] = 0.0
                    new, kind = rest_test(te, x, u, mode)
                    if kind is None:  # λ pushes on the same way: keep moving (not expected)
                        raise RuntimeError(f"t = {te}: velocity zero but pushed on")
                    event(te, x, kind, u, new)
                    mode = new
                continue
            t = t_end
            break
    stats["wrong_at_events"] = wrong_at_events
    return samples, events, lam_max, wrong_max, stats, pid


# ---------------------------------------------------------------------------------------
# output
# ---------------------------------------------------------------------------------------

def case_json(name: str, servolab: Path | None) -> tuple[dict, dict]:
    scenario_path = DATA / f"{name}.toml"
    robot = Robot(scenario_path)
    info = {}
    if servolab is not None:
        info["servolab_check"] = check_against_servolab(robot, scenario_path, servolab,
                                                        np.random.default_rng(SEED + len(name)))
    t0 = time.perf_counter()
    samples, events, lam_max, wrong_max, stats, pid = simulate(robot)
    info["seconds"] = time.perf_counter() - t0
    wrong_at_events = stats.pop("wrong_at_events")
    info.update(stats)
    c = robot.c
    sc = robot.scenario
    q0 = np.array(sc["initial"]["q"], float)
    summary = {
        "friction_joint": c,
        "friction_joint_name": robot.names[c],
        "limit_pos": robot.fpos,
        "limit_neg": robot.fneg,
        "events": len(events),
    }
    if name == "ur5-elbow-holds":
        q_all = np.array(samples["q"])
        summary.update({
            "max_abs_q_minus_q0": float(np.max(np.abs(q_all[:, c] - q0[c]))),
            "max_abs_holding_torque": lam_max["abs"],
            "max_holding_torque": {"value": lam_max["value"], "t": lam_max["t"], "q": lam_max["q"]},
            "max_holding_fraction_of_limit": lam_max["abs"] / (robot.fpos if lam_max["value"] > 0 else -robot.fneg),
            "max_abs_wrong_rule_Dkk_ak": wrong_max["abs"],
            "max_wrong_rule": {"value": wrong_max["value"], "t": wrong_max["t"]},
            "stuck_throughout": [e["kind"] for e in events] == ["stick"],
        })
    else:
        sticks = [e for e in events if e["kind"] == "stick"]
        breaks = [e for e in events if e["kind"] == "breakaway" and e["t"] > 0.0]
        q_all = np.array(samples["q"])
        qr = np.array(samples["q_ref"])
        summary.update({
            "first_stick": {"t": sticks[0]["t"], "error": sticks[0]["error"],
                            "holding_torque": sticks[0]["holding_torque"]} if sticks else None,
            "breakaway_times": [e["t"] for e in breaks],
            "stick_times": [e["t"] for e in sticks],
            "stick_errors": [e["error"] for e in sticks],
            "stick_holding_torques": [e["holding_torque"] for e in sticks],
            "stick_wrong_rule_Dkk_ak": [w for e, w in zip(events, wrong_at_events) if e["kind"] == "stick"],
            "reversal_times": [e["t"] for e in events if e["kind"] == "reversal"],
            "final_error": list(qr[-1] - q_all[-1]),
            "final_integral": list(pid.integral),
        })
    doc = {
        "case": name,
        "scenario": f"{name}.toml",
        "generator": "tools/reference/gen_stiction.py",
        "peer": {"pinocchio": pin.__version__, "scipy": scipy.__version__, "numpy": np.__version__,
                 "method": "DOP853", "rtol": RTOL, "atol": ATOL},
        "joint_names": robot.names,
        "gains": {"kp": list(pid.kp), "kd": list(pid.kd), "ki": list(pid.ki), "side": "motor",
                  "type": sc["controller"]["type"]},
        "friction": {"joint": c, "joint_side_pos": robot.fpos, "joint_side_neg": robot.fneg},
        "sample_period": DECIMATE / sc["simulation"]["control_rate"],
        "samples": {"t": samples["t"], "q": samples["q"], "qd": samples["qd"], "u": samples["u"],
                    "q_ref": samples["q_ref"]},
        "events": events,
        "summary": summary,
    }
    return doc, info


def dumps(doc: dict) -> str:
    """Compact JSON (floats as repr, which round-trips), one top-level key per line."""
    parts = [f"  {json.dumps(k)}: {json.dumps(v, separators=(',', ':'))}" for k, v in doc.items()]
    return "{\n" + ",\n".join(parts) + "\n}\n"


def compare(a, b, path="") -> list[str]:
    """Where two JSON values differ beyond CHECK_TOL (relative to max(1, |b|))."""
    if isinstance(a, dict) and isinstance(b, dict):
        if a.keys() != b.keys():
            return [f"{path}: keys {sorted(a)} vs {sorted(b)}"]
        return [d for k in a for d in compare(a[k], b[k], f"{path}.{k}")]
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{path}: length {len(a)} vs {len(b)}"]
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in compare(x, y, f"{path}[{i}]")]
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return [] if abs(a - b) <= CHECK_TOL * max(1.0, abs(b)) else [f"{path}: {a!r} vs {b!r}"]
    return [] if a == b else [f"{path}: {a!r} vs {b!r}"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=DATA, help="folder for NAME.reference.json")
    ap.add_argument("--check-only", action="store_true", help="recompute, compare with the committed JSON")
    ap.add_argument("--servolab", type=Path, default=Path(os.environ.get("SERVOLAB", ROOT / "target/release/servolab")))
    ap.add_argument("--no-servolab-check", action="store_true", help="skip the dynamics check against servolab")
    ap.add_argument("--case", action="append", choices=CASES, help="only this case (repeatable)")
    args = ap.parse_args()
    exe = None
    if not args.no_servolab_check:
        exe = args.servolab
        if not exe.is_file():
            print(f"servolab binary not found at {exe} (--servolab PATH, or --no-servolab-check)", file=sys.stderr)
            return 2
    failed = False
    for name in args.case or CASES:
        doc, info = case_json(name, exe)
        text = dumps(doc)
        extra = f", servolab dynamics agree to {info['servolab_check']:.1e}" if "servolab_check" in info else ""
        print(f"{name}: {len(doc['events'])} events, {info['segments']} segments, {info['rhs']} rhs, "
              f"{info['seconds']:.1f} s{extra}")
        target = DATA / f"{name}.reference.json"
        if args.check_only:
            if not target.is_file():
                print(f"  missing {target}", file=sys.stderr)
                failed = True
                continue
            diffs = compare(json.loads(text), json.loads(target.read_text()))
            if diffs:
                failed = True
                print(f"  {len(diffs)} differences beyond {CHECK_TOL}, first: " + "; ".join(diffs[:5]), file=sys.stderr)
            else:
                print(f"  matches {target.relative_to(ROOT)} to {CHECK_TOL}")
        else:
            args.out.mkdir(parents=True, exist_ok=True)
            (args.out / f"{name}.reference.json").write_text(text)
            print(f"  wrote {args.out / (name + '.reference.json')} ({len(text) / 1e3:.0f} kB)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
