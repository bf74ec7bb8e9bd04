"""Studies from Python: sweeps and Monte-Carlo draws on the local cores and on a local Ray
cluster give identical summaries; the keys are the sweep's."""

import math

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
