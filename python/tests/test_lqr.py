"""The per-joint LQR from Python: ``servolab.tune(lqr=(q_pos, q_vel, r))``, against the
closed form of the second-order plant (docs/theory.md §11):
k_θ = √(q_θ/r), k_θ̇ = (√(B² + 2JK k_θ + K² q_θ̇/r) − B)/K, and the keyword-named errors."""

import math

import pytest

import servolab


def test_tune_lqr_matches_the_closed_form():
    J, B, K, qp, qv, r = 2e-3, 1e-2, 0.5, 400.0, 3.0, 0.01
    d = servolab.tune(inertia=J, damping=B, gain=K, lqr=(qp, qv, r))
    k_pos = math.sqrt(qp / r)
    k_vel = (math.sqrt(B * B + 2 * J * K * k_pos + K * K * qv / r) - B) / K
    assert d["lqr"]["k"] == pytest.approx([k_pos, k_vel], rel=1e-9)
    # the poles are the roots of J s² + (B + K k_θ̇) s + K k_θ, and the PD analysis is that loop
    (a, b) = d["lqr"]["poles"]
    assert a[0] + b[0] == pytest.approx(-(B + K * k_vel) / J, rel=1e-9)
    assert d["kp"] == pytest.approx(k_pos, rel=1e-9) and d["kd"] == pytest.approx(k_vel, rel=1e-9)
    assert "lqr" not in servolab.tune(inertia=J, damping=B, gain=K, omega=40.0)


@pytest.mark.parametrize("lqr", [(1.0, 2.0), (-1.0, 0.0, 1.0), (1.0, 0.0, 0.0)])
def test_bad_lqr_weights_name_the_keyword(lqr):
    with pytest.raises(servolab.InputError, match="^lqr: "):
        servolab.tune(inertia=1.0, gain=1.0, lqr=lqr)
