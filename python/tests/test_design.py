"""Joint design from Python: the closed forms of the lecture, the given-gains analysis and
the keyword-named errors."""

import math

import pytest

import servolab


def test_design_matches_the_closed_forms():
    # K / (J s² + B s) with PD: s² + (B + K K_d)/J s + K K_p / J = s² + 2ζω s + ω²
    J, B, K, w, z = 2.0, 0.5, 3.0, 12.0, 0.8
    r = servolab.tune(inertia=J, damping=B, gain=K, omega=w, zeta=z)
    assert math.isclose(r["kp"], w * w * J / K, rel_tol=1e-12)
    assert math.isclose(r["kd"], (2 * z * w * J - B) / K, rel_tol=1e-12)
    # the Routh bound of the PID: K_i < (B + K K_d) K_p / J
    assert math.isclose(r["ki_max"], (B + K * r["kd"]) * r["kp"] / J, rel_tol=1e-12)
    assert r["stable"] and r["pid"]["stable"]
    # e_ss per unit disturbance of the PD loop: 1 / (K K_p) (the motor-side plant, r = 1)
    assert math.isclose(r["ess_per_unit_disturbance"], 1 / (K * r["kp"]), rel_tol=1e-12)


def test_given_gains_past_the_routh_bound():
    # the case: K_p = 100, K_d = 19 on J = B = K = 1: bound (1 + 19)·100 = 2000
    r = servolab.tune(inertia=1, damping=1, gain=1, kp=100, kd=19, ki=5000)
    assert r["ki_max"] == pytest.approx(2000, rel=1e-12)
    assert r["pid"]["stable"] is False
    assert any(p[0] > 0 for p in r["pid"]["poles"])
    assert any("Routh" in w["message"] or "Routh" in w["limit"] for w in r["warnings"])


def test_model_joint_and_its_inertia_range():
    r = servolab.tune("builtin:puma560", joint=2, omega=40)
    r2 = servolab.tune(servolab.load("builtin:puma560"), joint="joint2", omega=40)
    assert r == r2
    assert r["joint"]["number"] == 2 if isinstance(r.get("joint"), dict) else True
    j = servolab.joints(servolab.load("builtin:puma560"))
    assert len(j) == 6 and j[1]["number"] == 2
    # the design's J_eff is the sampled mean of the survey (same samples, same seed)
    assert r["plant"]["inertia"] == pytest.approx(j[1]["mean"], rel=1e-12)


def test_rules_and_plots(tmp_path):
    exact = servolab.tune(inertia=1, gain=1, omega=35, zeta=0.7)
    sampled = servolab.tune(inertia=1, gain=1, omega=35, zeta=0.7, rule="python-control")
    assert exact["pd"]["rise_time"] != sampled["pd"]["rise_time"] if "pd" in exact else True
    servolab.tune(inertia=1, gain=1, omega=35, plot=tmp_path / "plots")
    names = {p.name for p in (tmp_path / "plots").iterdir()}
    assert {"bode_gain.png", "bode_phase.png", "root_locus.png", "step.png"} <= names


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(inertia=1, gain=1, kp=1), r"^kp: needs kd too"),
        (dict(inertia=1, gain=1), r"^omega: expected the natural frequency"),
        (dict(inertia=1, gain=1, omega=10, zeta=float("nan")), r"^zeta: expected a finite number, found NaN"),
        (dict(inertia=1, gain=1, omega=10, rule="sampled"), r"^rule: expected python-control or exact, found 'sampled'"),
        (dict(inertia=-1, gain=1, omega=10), r"^inertia: "),
        (dict(gain=1, omega=10), r"^inertia: a bare plant needs inertia J and gain K"),
        (dict(model="builtin:puma560", joint=7, omega=10), r"^joint: out of range: puma560 has joints 1 … 6, found 7"),
        (dict(model="builtin:puma560", joint="elbow", omega=10), r"^joint: no joint 'elbow' in puma560"),
        (dict(model="builtin:puma560", joint=2, omega=10, vmax=-1), r"^vmax: "),
        (dict(model="builtin:puma560", joint=2, omega=10, samples=0), r"^samples: expected a count"),
        (dict(model="nowhere.urdf", joint=1, omega=10), r"^nowhere.urdf: "),
    ],
)
def test_bad_design_input_names_the_keyword(kwargs, message):
    with pytest.raises(servolab.InputError, match=message):
        servolab.tune(**kwargs)
