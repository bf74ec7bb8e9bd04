"""Bad input through the bindings: each case raises servolab.InputError (a ValueError) with
the one-line message the CLI prints for the same input (compared with the built CLI when
there is one), and never takes the interpreter down."""

import pytest

import servolab
from conftest import cli_error

GOOD_LINK = '<link name="{n}"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>'


def urdf(body):
    return f'<robot name="r">{GOOD_LINK.format(n="base")}{body}</robot>'


JOINT = '<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'

MODEL_CASES = {
    "missing.urdf": None,
    "not-xml.urdf": "this is not xml <",
    "child-missing.urdf": urdf(JOINT),
    "negative-mass.urdf": urdf(JOINT + GOOD_LINK.format(n="l1").replace('value="1"', 'value="-2"')),
    "nan-inertia.urdf": urdf(JOINT + GOOD_LINK.format(n="l1").replace('ixx="0.1"', 'ixx="nan"')),
    "bad-axis.urdf": urdf(JOINT.replace('xyz="0 0 1"', 'xyz="0 0"') + GOOD_LINK.format(n="l1")),
    "dh-empty.toml": "",
    "dh-bad.toml": 'name = "x"\n[[links]]\na = "long"\n',
}


@pytest.mark.parametrize("name", sorted(MODEL_CASES))
def test_bad_models(tmp_path, name):
    path = tmp_path / name
    if MODEL_CASES[name] is not None:
        path.write_text(MODEL_CASES[name])
    with pytest.raises(servolab.InputError) as e:
        servolab.load(str(path))
    msg = str(e.value)
    assert "\n" not in msg and name in msg
    cli = cli_error("model", path)
    if cli is not None:
        assert cli == (msg, 2)


DRIVES_CASES = {
    "unknown-key.toml": '[joint2]\ngear_ratio = 50\nsparkle = 1\n',
    "unknown-joint.toml": '[elbow9]\ngear_ratio = 50\n',
    "negative-resistance.toml": '[joint2]\nresistance = -1\n',
    "not-toml.toml": '[joint2\n',
}


@pytest.mark.parametrize("name", sorted(DRIVES_CASES))
def test_bad_drives_files(tmp_path, name):
    path = tmp_path / name
    path.write_text(DRIVES_CASES[name])
    with pytest.raises(servolab.InputError) as e:
        servolab.load("builtin:puma560", drives=path)
    msg = str(e.value)
    assert "\n" not in msg and name in msg
    cli = cli_error("model", "builtin:puma560", "--drives", path)
    if cli is not None:
        assert cli == (msg, 2)


SCENARIO = 'model = "builtin:planar2"\n[simulation]\nduration = 0.1\n[controller]\ntype = "pd"\n[controller.tune]\nomega = 20.0\n[reference]\ntarget = [0.1, 0.0]\n'

SCENARIO_CASES = {
    "unknown-table.toml": SCENARIO + "[sparkle]\nx = 1\n",
    "unknown-key.toml": SCENARIO.replace("omega = 20.0", "omega = 20.0\nomegaa = 3"),
    "negative-duration.toml": SCENARIO.replace("duration = 0.1", "duration = -0.1"),
    "wrong-target-length.toml": SCENARIO.replace("[0.1, 0.0]", "[0.1]"),
    "bad-type.toml": SCENARIO.replace('"pd"', '"pdq"'),
    "missing-model.toml": SCENARIO.replace('model = "builtin:planar2"', 'model = "nowhere.urdf"'),
    "huge-rate.toml": SCENARIO + "",
}


@pytest.mark.parametrize("name", sorted(SCENARIO_CASES))
def test_bad_scenarios(tmp_path, name):
    path = tmp_path / name
    path.write_text(SCENARIO_CASES[name])
    if name == "huge-rate.toml":
        path.write_text(SCENARIO.replace("duration = 0.1", "duration = 0.1\ncontrol_rate = -5.0"))
    with pytest.raises(servolab.InputError) as e:
        servolab.run(path)
    msg = str(e.value)
    assert "\n" not in msg and name in msg
    cli = cli_error("run", path, "--out", tmp_path / "out")
    if cli is not None:
        assert cli == (msg, 2)
    assert not (tmp_path / "out").exists()


def test_state_guards_match_the_dynamics_command(tmp_path):
    m = servolab.load("builtin:puma560")
    d = servolab.Data(m)
    with pytest.raises(servolab.InputError) as e:
        servolab.rnea(m, d, [0.0] * 5, [0.0] * 6, [0.0] * 6)
    states = tmp_path / "states.jsonl"
    states.write_text('{"q": [0, 0, 0, 0, 0], "qd": [0, 0, 0, 0, 0, 0]}\n')
    cli = cli_error("dynamics", "builtin:puma560", "--input", states)
    if cli is not None:
        # the CLI adds the file and line in front of the same words
        assert cli[0].endswith(str(e.value)) and cli[1] == 2


def test_interpreter_survives_every_case(tmp_path):
    # many bad calls in a row: still alive, still right
    m = servolab.load("builtin:planar2")
    d = servolab.Data(m)
    for bad in ([float("nan")] * 2, [1e308 * 10] * 2, [0.0] * 3, []):
        with pytest.raises(ValueError):
            servolab.gravity(m, d, bad)
    assert servolab.gravity(m, d, [0.0, 0.0]).shape == (2,)
