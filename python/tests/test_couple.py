"""The coupled loop against the independent-joint design from Python: ``linearize`` gives the
CLI's JSON keys and shapes, ``couple`` the workspace study; bad input is an InputError."""

import math
from pathlib import Path

import pytest

import servolab

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def test_linearize_has_the_cli_keys():
    r = servolab.linearize(str(EXAMPLES / "scenarios" / "puma-pd-step.toml"), at=[0, 0.5, -2, 0, 0.5, 0])
    for key in ["states", "A", "B", "eigenvalues", "independent_poles", "min_damping_ratio"]:
        assert key in r
    assert len(r["states"]) == 12 and len(r["A"]) == 12 and len(r["B"][0]) == 6
    # q̇ = q̇: row 0 of A is the unit vector of q̇_1
    assert r["A"][0][6] == 1.0
    assert len(r["independent_poles"]) == 12
    # the damping ratio of the least damped eigenvalue: −Re λ / |λ|
    re, im = r["least_damped"]
    assert math.isclose(r["min_damping_ratio"], -re / math.hypot(re, im), rel_tol=1e-12)


def test_couple_approaches_the_design_with_the_gear_ratio():
    m = servolab.load("builtin:puma560")
    r = servolab.couple(m, omega=20, zeta=0.7, samples=5, gear_ratios=[1, 100, 400])
    shifts = [g["max_relative_pole_shift"] for g in r["gear_sweep"]]
    assert shifts[0] > shifts[1] > shifts[2]
    assert r["min_damping_ratio"]["min"] <= r["min_damping_ratio"]["median"] <= r["min_damping_ratio"]["max"]


def test_bad_input_is_an_input_error():
    with pytest.raises(servolab.InputError, match="at"):
        servolab.linearize(str(EXAMPLES / "scenarios" / "puma-pd-step.toml"), at=[0, 1])
    m = servolab.load("builtin:puma560")
    with pytest.raises(servolab.InputError, match="controller"):
        servolab.couple(m, omega=20, controller="computed-torque")
    with pytest.raises(servolab.InputError, match="omega"):
        servolab.couple(m, omega=-1)
