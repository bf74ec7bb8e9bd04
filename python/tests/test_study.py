"""Studies from Python: sweeps and Monte-Carlo draws on the local cores and on a local Ray
cluster give identical summaries; the keys are the sweep's."""

import math
import time

import numpy as np
import pytest

import servolab
from conftest import SCENARIOS

SINGLE = SCENARIOS / "single-joint.toml"


@pytest.fixture(scope="module")
def ray_cluster():
    ray = pytest.importorskip("ray")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, configure_logging=False)
    yield ray
    ray.shutdown()


def test_sweep_of_200_variants_local_and_ray_agree(ray_cluster):
    grid = {"controller.tune.omega": list(np.linspace(20, 60, 40)), "controller.tune.zeta": [0.6, 0.8, 1.0, 1.2, 1.4]}
    local = servolab.sweep(SINGLE, grid)
    ray = servolab.sweep(SINGLE, grid, engine="ray")
    assert len(local) == len(ray) == 200
    assert local.runs == ray.runs  # every number of every summary
    assert [r["variant"] for r in local] == list(range(1, 201))
    # the first key varies slowest, as servolab sweep
    assert local[0]["params"] == {"controller.tune.omega": 20.0, "controller.tune.zeta": 0.6}
    assert local[1]["params"]["controller.tune.zeta"] == 0.8
    assert not local.failed
    # ζ = 0.6 … 1.4 tuned: the overshoot falls as ζ grows (exp(−πζ/√(1−ζ²)), none at ζ ≥ 1)
    over = {r["params"]["controller.tune.zeta"]: r["joints"][0]["overshoot"] for r in local.runs[:5]}
    assert over[0.6] > over[0.8] > over[1.0] - 1e-9
    df = local.to_pandas()
    assert len(df) == 200 and {"controller.tune.omega", "overshoot", "status"} <= set(df.columns)


def test_monte_carlo_is_reproducible_across_engines(ray_cluster):
    dists = {"drives.gear_ratio": ("normal", 100.0, 10.0), "controller.tune.omega": ("uniform", 20.0, 40.0)}
    a = servolab.monte_carlo(SINGLE, dists, n=40, seed=7)
    b = servolab.monte_carlo(SINGLE, dists, n=40, seed=7, engine="ray")
    c = servolab.monte_carlo(SINGLE, dists, n=40, seed=8)
    assert a.runs == b.runs
    assert a.variants == b.variants and a.variants != c.variants
    w = [v[0][1][1] for v in a.variants]
    assert all(20.0 <= x <= 40.0 for x in w)
    # a variant drawn alone equals its place in a larger draw (depends on seed and index)
    more = servolab.monte_carlo(SINGLE, dists, n=41, seed=7)
    assert more.variants[:40] == a.variants


def test_sweep_keys_and_errors():
    st = servolab.sweep(SCENARIOS / "puma-pd-step.toml", {"drives.gear_ratio[2]": [50, 100], "drives.coulomb_scale": [0]})
    assert len(st) == 2 and not st.failed
    # a string of the CLI's --values syntax works too
    assert len(servolab.sweep(SINGLE, {"controller.tune.omega": "10:40:4"})) == 4
    with pytest.raises(servolab.InputError, match="controller.nope: expected a numeric key"):
        servolab.sweep(SINGLE, {"controller.nope": [1, 2]})
    with pytest.raises(servolab.InputError, match="engine: expected one of local, ray"):
        servolab.sweep(SINGLE, {"controller.tune.omega": [10]}, engine="spark")
    with pytest.raises(servolab.InputError, match="grid: expected at least one key"):
        servolab.sweep(SINGLE, {})
    with pytest.raises(servolab.InputError, match="n: "):
        servolab.monte_carlo(SINGLE, {"controller.tune.omega": ("normal", 30, 1)}, n=0)
    with pytest.raises(servolab.InputError, match=r"controller.tune.omega: expected \(\"normal\""):
        servolab.monte_carlo(SINGLE, {"controller.tune.omega": ("lognormal", 30, 1)}, n=3)
    with pytest.raises(servolab.InputError, match="controller.tune.omega: "):
        servolab.monte_carlo(SINGLE, {"controller.tune.omega": ("normal", 30, -1)}, n=3)
    # a grid past the CLI's 100,000 variants is refused before any variant runs
    puma = SCENARIOS / "puma-pd-step.toml"
    with pytest.raises(servolab.InputError, match=r"^grid: more than 100000 variants"):
        servolab.sweep(puma, {"controller.tune.omega": "10:40:1000", "controller.tune.zeta": "0.5:1.5:1000"})



def chain_urdf(n):
    """A chain of n revolute joints, each link 0.5 kg (crates/servolab/tests/common/chain.rs's)."""
    t = '<?xml version="1.0"?>\n<robot name="chain">\n<link name="l0"/>\n'
    for k in range(1, n + 1):
        t += (
            f'<joint name="j{k}" type="revolute"><parent link="l{k - 1}"/><child link="l{k}"/>'
            '<origin xyz="0 0 0.1"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="100" velocity="2"/>'
            f'</joint>\n<link name="l{k}"><inertial><mass value="0.5"/><inertia ixx="1e-3" ixy="0" ixz="0" '
            'iyy="1e-3" iyz="0" izz="1e-3"/></inertial></link>\n'
        )
    return t + "</robot>\n"


def test_studies_past_the_clis_bounds_are_refused_before_they_run(tmp_path):
    # the CLI's guards (study::monte_carlo::check_samples, study::sweep::check_sweep_bytes),
    # before any variant is drawn or run: at once, not after 10^6 runs
    (tmp_path / "chain.urdf").write_text(chain_urdf(20))
    chain = tmp_path / "chain.toml"
    chain.write_text(
        'model = "chain.urdf"\n[simulation]\nduration = 0.002\ndt = 1e-3\n[controller]\ntype = "pd"\n'
        "kp = 10.0\nkd = 1.0\n[reference]\ntarget = 0.0\n"
    )
    kd = {"controller.kd": ("normal", 1, 0.1)}
    start = time.monotonic()
    with pytest.raises(servolab.InputError, match=r"^n: expected a sample count 1 … 100000, found 1000000$"):
        servolab.monte_carlo(chain, kd, n=1_000_000)
    # 10^5 variants of 20 joints keep 10^5 × (2 KiB + 20 × 2 KiB) ≈ 4.01 GiB, past 2 GiB
    with pytest.raises(servolab.InputError, match=r"^grid: expected a sweep whose results fit in 2 GiB, found 100000 variants of 20 joints ≈ 4\.01 GiB"):
        servolab.sweep(chain, {"controller.kp": "1:10:100000"})
    with pytest.raises(servolab.InputError, match=r"^n: expected a sweep whose results fit in 2 GiB, found 100000 variants of 20 joints ≈ 4\.01 GiB .*draw fewer$"):
        servolab.monte_carlo(chain, kd, n=100_000)
    assert time.monotonic() - start < 10

def test_gear_ratio_study_matches_the_closed_form():
    # PD e_ss on joint 2 of the Puma without Coulomb friction: r² g / (K K_p) on the joint side
    # falls as N grows; the lecture's claim "the higher the gear reduction the smaller the error"
    st = servolab.sweep(SCENARIOS / "puma-pd-step.toml", {"drives.gear_ratio[2]": [20, 50, 100, 200], "drives.coulomb_scale": [0]})
    ess = [abs(r["joints"][1]["ess_simulated"]) for r in st.runs]
    assert all(x > y for x, y in zip(ess, ess[1:]))
    for r in st.runs:
        j = r["joints"][1]
        assert math.isfinite(j["ess_predicted"])
        assert abs(j["ess_simulated"]) == pytest.approx(abs(j["ess_predicted"]), rel=0.01)
