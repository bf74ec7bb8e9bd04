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


def test_lqr_of_the_double_integrator_is_the_textbook_one():
    # ẍ = u with Q = I, R = 1: X = [[√3, 1], [1, √3]], K = [1, √3], the closed loop
    # s² + √3 s + 1 (ζ = √3/2, ω = 1) -- Anderson & Moore, Optimal Control, the double integrator.
    import numpy as np

    k, x, e = servolab.lqr([[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]], np.eye(2), [[1.0]])
    s3 = math.sqrt(3.0)
    assert k.shape == (1, 2) and x.shape == (2, 2) and e.dtype == np.complex128
    np.testing.assert_allclose(k, [[1.0, s3]], rtol=1e-12)
    np.testing.assert_allclose(x, [[s3, 1.0], [1.0, s3]], rtol=1e-12)
    np.testing.assert_allclose(sorted(e, key=lambda z: z.imag), [complex(-s3 / 2, -0.5), complex(-s3 / 2, 0.5)], atol=1e-12)


def test_lqr_solves_the_riccati_equation_of_a_random_plant():
    import numpy as np

    rng = np.random.default_rng(7)
    n, m = 8, 3
    a, b = rng.normal(size=(n, n)), rng.normal(size=(n, m))
    c = rng.normal(size=(n, n))
    q, r = c @ c.T, np.diag([1.0, 2.0, 0.5])
    k, x, e = servolab.lqr(a, b, q, r)
    # the identities: K = R⁻¹BᵀX, X symmetric, the CARE residual, E = eig(A − BK), all stable
    np.testing.assert_allclose(k, np.linalg.solve(r, b.T @ x), rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(x, x.T, atol=1e-9 * np.abs(x).max())
    res = a.T @ x + x @ a - x @ b @ np.linalg.solve(r, b.T @ x) + q
    assert np.abs(res).max() < 1e-9 * np.abs(q).max()
    np.testing.assert_allclose(np.sort_complex(e), np.sort_complex(np.linalg.eigvals(a - b @ k)), rtol=1e-8)
    assert (e.real < 0).all()
    control = pytest.importorskip("control")
    kc, xc, _ = control.lqr(a, b, q, r)
    np.testing.assert_allclose(k, kc, rtol=1e-6)
    np.testing.assert_allclose(x, xc, rtol=1e-6)


@pytest.mark.parametrize(
    "args, message",
    [
        (([[0.0, 1.0]], [[0.0], [1.0]], [[1.0]], [[1.0]]), r"^A: expected a"),
        (([[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0], [0.0, -1.0]], [[1.0]]), r"^Q: "),
        (([[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0], [0.0, 1.0]], [[0.0]]), r"^R: "),
        (([[1.0, 0.0], [0.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0], [0.0, 1.0]], [[1.0]]), r"stabiliz"),
        (([[float("nan"), 1.0], [0.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0], [0.0, 1.0]], [[1.0]]), r"^A: expected finite"),
    ],
)
def test_lqr_bad_input_names_the_matrix(args, message):
    with pytest.raises(servolab.InputError, match=message):
        servolab.lqr(*args)
