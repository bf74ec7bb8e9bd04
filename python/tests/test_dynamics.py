"""Dynamics from Python against Pinocchio (from PyPI, the test-only peer) on the UR5 and
the Panda, the batches against the single calls bit for bit, and the guards."""

import numpy as np
import pytest

import servolab
from conftest import PANDA, UR5

pin = pytest.importorskip("pinocchio")

TOL = 1e-9


def states(model, n, seed):
    rng = np.random.default_rng(seed)
    lo = np.array([max(j, -np.pi) for j in model_limits(model)[0]])
    hi = np.array([min(j, np.pi) for j in model_limits(model)[1]])
    for _ in range(n):
        yield (rng.uniform(lo, hi), rng.normal(size=model.nv), rng.normal(size=model.nv), rng.normal(size=model.nv) * 5)


def model_limits(model):
    joints = model.summary()["joints"]
    lo = [j["limits"]["lower"] if j["limits"]["lower"] is not None else -np.pi for j in joints]
    hi = [j["limits"]["upper"] if j["limits"]["upper"] is not None else np.pi for j in joints]
    return lo, hi


def close(a, b, tol=TOL):
    a, b = np.asarray(a), np.asarray(b)
    scale = max(1.0, float(np.max(np.abs(b))))
    return float(np.max(np.abs(a - b))) <= tol * scale


@pytest.mark.parametrize("urdf", [UR5, PANDA], ids=["ur5", "panda"])
def test_agrees_with_pinocchio(urdf):
    m = servolab.load(str(urdf))
    d = servolab.Data(m)
    pm = pin.buildModelFromUrdf(str(urdf))
    pd = pm.createData()
    assert pm.nv == m.nv
    # the same joints in the same order
    assert [pm.names[i] for i in range(1, pm.njoints)] == m.joint_names
    for q, v, a, tau in states(m, 25, 7):
        assert close(servolab.rnea(m, d, q, v, a), pin.rnea(pm, pd, q, v, a))
        D = servolab.crba(m, d, q)
        Dp = pin.crba(pm, pd, q)
        Dp = np.triu(Dp) + np.triu(Dp, 1).T  # Pinocchio fills the upper triangle
        assert close(D, Dp)
        assert np.array_equal(D, D.T)
        assert close(servolab.aba(m, d, q, v, tau), pin.aba(pm, pd, q, v, tau))
        assert close(servolab.coriolis(m, d, q, v), pin.computeCoriolisMatrix(pm, pd, q, v))
        assert close(servolab.gravity(m, d, q), pin.computeGeneralizedGravity(pm, pd, q))


@pytest.mark.parametrize("urdf", [UR5, PANDA], ids=["ur5", "panda"])
def test_frames_agree_with_pinocchio(urdf):
    m = servolab.load(str(urdf))
    d = servolab.Data(m)
    pm = pin.buildModelFromUrdf(str(urdf))
    pd = pm.createData()
    frame = m.tool_frame
    fid = pm.getFrameId(frame)
    for q, *_ in states(m, 10, 3):
        pin.framesForwardKinematics(pm, pd, q)
        assert close(servolab.fk(m, d, q, frame), pd.oMf[fid].homogeneous, 1e-12)
        J = pin.computeFrameJacobian(pm, pd, q, fid, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        assert close(servolab.jacobian(m, d, q, frame), J, 1e-12)


def test_returns_new_float64_arrays():
    m = servolab.load("builtin:puma560")
    d = servolab.Data(m)
    q = [0.0, 0.8, -2.0, 0.0, 0.5, 0.0]
    t1 = servolab.rnea(m, d, q, [0.1] * 6, [0.0] * 6)
    t2 = servolab.rnea(m, d, q, [0.1] * 6, [0.0] * 6)
    assert t1.dtype == np.float64 and t1.shape == (6,)
    assert t1 is not t2 and np.array_equal(t1, t2)
    t1[0] = 1e9  # a new array: changing it changes nothing else
    assert t2[0] != 1e9
    # aba inverts rnea: D q̈ + C q̇ + g = τ at q̈ = 0 gives q̈ = 0 back (identity)
    assert np.max(np.abs(servolab.aba(m, d, q, [0.1] * 6, t2))) < 1e-9
    # ints, lists and strided views are accepted and equal
    qa = np.array(q)
    strided = np.stack([qa, qa], axis=1)[:, 0]
    assert np.array_equal(servolab.gravity(m, d, strided), servolab.gravity(m, d, q))
    assert np.array_equal(servolab.gravity(m, d, [0, 1, 0, 0, 0, 0]), servolab.gravity(m, d, [0.0, 1.0, 0, 0, 0, 0]))


@pytest.mark.parametrize("urdf", [UR5, PANDA], ids=["ur5", "panda"])
def test_batches_equal_the_single_calls_bit_for_bit(urdf):
    m = servolab.load(str(urdf))
    d = servolab.Data(m)
    rng = np.random.default_rng(11)
    N = 257
    Q, V, A = (rng.normal(size=(N, m.nv)) for _ in range(3))
    T = servolab.rnea_batch(m, Q, V, A)
    assert T.shape == (N, m.nv)
    QDD = servolab.aba_batch(m, Q, V, T)
    M = servolab.crba_batch(m, Q)
    G = servolab.gravity_batch(m, Q)
    assert M.shape == (N, m.nv, m.nv)
    for i in range(N):
        assert np.array_equal(T[i], servolab.rnea(m, d, Q[i], V[i], A[i]))
        assert np.array_equal(QDD[i], servolab.aba(m, d, Q[i], V[i], T[i]))
        assert np.array_equal(M[i], servolab.crba(m, d, Q[i]))
        assert np.array_equal(G[i], servolab.gravity(m, d, Q[i]))
    # with drives too
    p = servolab.load("builtin:puma560")
    pd = servolab.Data(p)
    Q6 = rng.normal(size=(50, 6))
    T6 = servolab.rnea_batch(p, Q6, Q6, Q6, drives=True)
    assert all(np.array_equal(T6[i], servolab.rnea(p, pd, Q6[i], Q6[i], Q6[i], drives=True)) for i in range(50))
    # an empty batch is an empty result
    assert servolab.rnea_batch(m, Q[:0], V[:0], A[:0]).shape == (0, m.nv)


@pytest.mark.parametrize("source", ["builtin:planar2", "builtin:puma560", str(UR5), str(PANDA)],
                         ids=["planar2", "puma560", "ur5", "panda"])
def test_batches_on_four_lanes_are_the_single_calls_bit_for_bit(source):
    # the batch runs four rows at a time (the library's rnea_batch, aba_batch, crba_batch): every row count modulo
    # 4, rows past a block of 512, angles in every branch of the inline sin/cos (|q| <= pi/4,
    # the reduced range, multiples of pi/4, past 2**20), with and without drives
    m = servolab.load(source)
    d = servolab.Data(m)
    rng = np.random.default_rng(15)
    for N in [1, 2, 3, 4, 5, 7, 513, 1030]:
        Q = rng.uniform(-7, 7, size=(N, m.nv))
        pick = rng.integers(0, 4, size=Q.shape)
        Q[pick == 1] = np.pi / 4 * rng.integers(-8, 9, size=int((pick == 1).sum()))
        Q[pick == 2] = rng.uniform(-3e6, 3e6, size=int((pick == 2).sum()))
        V, A = rng.normal(size=(N, m.nv)) * 3, rng.normal(size=(N, m.nv)) * 10
        for drives in [False, True]:
            T = servolab.rnea_batch(m, Q, V, A, drives=drives)
            for i in range(N):
                one = servolab.rnea(m, d, Q[i], V[i], A[i], drives=drives)
                assert T[i].tobytes() == one.tobytes(), (source, N, i, drives)
            # the ABA on the same rows, with torques that are not those of any q̈ in particular
            QDD = servolab.aba_batch(m, Q, V, 0.5 * T + A, drives=drives)
            for i in range(N):
                one = servolab.aba(m, d, Q[i], V[i], 0.5 * T[i] + A[i], drives=drives)
                assert QDD[i].tobytes() == one.tobytes(), ("aba", source, N, i, drives)
            M = servolab.crba_batch(m, Q, drives=drives)
            for i in range(N):
                one = servolab.crba(m, d, Q[i], drives=drives)
                assert M[i].tobytes() == one.tobytes(), ("crba", source, N, i, drives)
        G = servolab.gravity_batch(m, Q)
        assert all(G[i].tobytes() == servolab.gravity(m, d, Q[i]).tobytes() for i in range(N)), (source, N)
    # a strided (non-contiguous) batch is the same
    Q2 = np.repeat(Q, 2, axis=0)[::2]
    assert servolab.rnea_batch(m, Q2, V, A).tobytes() == servolab.rnea_batch(m, Q, V, A).tobytes()


def test_wrong_lengths_and_nan_name_the_argument():
    m = servolab.load("builtin:puma560")
    d = servolab.Data(m)
    z = np.zeros(6)
    with pytest.raises(ValueError, match=r"^v: expected 6 numbers \(the model has 6 joints\), found 5$"):
        servolab.rnea(m, d, z, z[:5], z)
    with pytest.raises(servolab.InputError, match=r"^q\[2\]: expected a finite number, found NaN$"):
        servolab.rnea(m, d, [0, 0, np.nan, 0, 0, 0], z, z)
    with pytest.raises(servolab.InputError, match=r"^tau\[0\]: expected a finite number, found inf$"):
        servolab.aba(m, d, z, z, [np.inf, 0, 0, 0, 0, 0])
    with pytest.raises(servolab.InputError, match=r"A: expected shape \(N, 6\)"):
        servolab.rnea_batch(m, np.zeros((3, 6)), np.zeros((3, 6)), np.zeros((3, 5)))
    with pytest.raises(servolab.InputError, match=r"^V: expected 3 rows \(as Q\), found 2$"):
        servolab.rnea_batch(m, np.zeros((3, 6)), np.zeros((2, 6)), np.zeros((3, 6)))
    Q = np.zeros((4, 6))
    Q[3, 1] = np.nan
    with pytest.raises(servolab.InputError, match=r"^Q\[3, 1\]: expected a finite number, found NaN$"):
        servolab.gravity_batch(m, Q)
    # checked in the parallel pass: a NaN deep in a large batch, past the first block of
    # rows, is still named, and the first argument's bad entry is named before a later one's
    Q, V, A = np.zeros((3000, 6)), np.zeros((3000, 6)), np.zeros((3000, 6))
    V[1500, 4] = np.inf
    with pytest.raises(servolab.InputError, match=r"^V\[1500, 4\]: expected a finite number, found inf$"):
        servolab.rnea_batch(m, Q, V, A)
    Q[2999, 0] = np.nan
    with pytest.raises(servolab.InputError, match=r"^Q\[2999, 0\]: expected a finite number, found NaN$"):
        servolab.rnea_batch(m, Q, V, A)
    with pytest.raises(servolab.InputError, match=r"^Q\[2999, 0\]: expected a finite number, found NaN$"):
        servolab.aba_batch(m, Q, V, A)
    with pytest.raises(servolab.InputError, match="no frame 'hand'"):
        servolab.fk(m, d, z, "hand")
    other = servolab.load("builtin:planar2")
    with pytest.raises(ValueError, match="data: built for the model 'puma560'"):
        servolab.gravity(other, d, [0, 0])
    with pytest.raises((TypeError, ValueError), match="q"):
        servolab.rnea(m, d, "abc", z, z)


def test_ik_gives_the_cli_keys():
    m = servolab.load("builtin:puma560")
    d = servolab.Data(m)
    r = servolab.ik(m, [0.4, 0.1, 0.3])
    assert set(r) == {"q", "reached", "position_error", "orientation_error", "iterations", "frame"}
    assert r["reached"] and r["frame"] == m.tool_frame
    # the answer puts the frame at the target (fk is an independent check)
    assert np.allclose(servolab.fk(m, d, r["q"])[:3, 3], [0.4, 0.1, 0.3], atol=1e-9)
    far = servolab.ik(m, [5.0, 0.0, 0.0])
    assert not far["reached"] and "reach" in far["diagnosis"]
    with pytest.raises(servolab.InputError, match=r"^target: expected X,Y,Z or X,Y,Z,ROLL,PITCH,YAW, found 2 numbers$"):
        servolab.ik(m, [0.4, 0.1])
    with pytest.raises(servolab.InputError, match=r"^seed: "):
        servolab.ik(m, [0.4, 0.1, 0.3], seed=[0.0, 0.0])


def test_model_attributes():
    m = servolab.load("builtin:puma560")
    assert m.nv == 6 and m.nq == 6 and len(m.joint_names) == 6
    assert m.tool_frame in m.frames
    assert len(m.drives) == 6 and m.drives[1]["voltage_limit"] == 40.0
    assert m.summary()["nv"] == 6
    u = servolab.load(str(UR5))
    assert u.drives == [] and not u.has_drives
    g = servolab.load("builtin:planar2", gravity=(0.0, -9.81, 0.0))
    assert g.gravity == [0.0, -9.81, 0.0]
    assert "puma560" in servolab.builtins()


def test_every_array_like_state_gives_the_same_answer():
    # the in-place fast path (contiguous float64) and the copying path (lists, int and float32
    # arrays, strided views) must read the same numbers
    m = servolab.load("builtin:puma560")
    d = servolab.Data(m)
    q = np.array([0.0, 1.0, -1.0, 2.0, 0.0, 1.0])
    ref = servolab.rnea(m, d, q, q, q)
    wide = np.zeros(12)
    wide[::2] = q
    for x in (q.tolist(), q.astype(np.int64), q.astype(np.float32), wide[::2], np.asfortranarray(q)):
        assert np.array_equal(servolab.rnea(m, d, x, x, x), ref)
    with pytest.raises((TypeError, ValueError), match="q"):
        servolab.rnea(m, d, np.zeros((2, 3)), q, q)
