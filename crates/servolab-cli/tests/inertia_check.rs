//! `--inertia-check` on the command line and `inertia_check` in scenarios: round-off is
//! never an error; what is physically impossible but simulates loads with one warning line
//! per link (file:line, link, what is wrong); what cannot be simulated is refused by
//! default with a one-line error that says how to load it anyway.

mod common;
use common::{servolab_bounded, tmpdir, write, HANG_LIMIT};

/// A two-link arm whose second link has `inertia` (the attributes) and `mass`.
fn arm(mass: &str, inertia: &str) -> String {
    format!(
        r#"<robot name="arm">
  <link name="base"/>
  <link name="l1"><inertial><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
  <link name="l2">
    <inertial><origin xyz="0.2 0 0"/><mass value="{mass}"/><inertia {inertia}/></inertial>
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="3"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="3"/></joint>
</robot>
"#
    )
}

const TRIANGLE: &str = r#"ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.01""#;
const INDEFINITE: &str = r#"ixx="-0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01""#;
const SOUND: &str = r#"ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01""#;
const ROUND_OFF: &str = r#"ixx="3e-6" ixy="0" ixz="0" iyy="-2.220446e-22" iyz="0" izz="3e-6""#;

fn model(file: &str, extra: &[&str]) -> (Option<i32>, String) {
    let mut args = vec!["model", file];
    args.extend_from_slice(extra);
    let out = servolab_bounded(&args, None, HANG_LIMIT);
    (out.status.code(), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn impossible_but_simulable_loads_with_one_warning() {
    let dir = tmpdir("inertia-warn");
    for (name, mass, inertia, what) in [
        ("triangle.urdf", "1", TRIANGLE, "triangle inequality"),
        ("massless.urdf", "0", r#"ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01""#, "non-zero inertia"),
    ] {
        let f = write(&dir, name, &arm(mass, inertia));
        let (code, err) = model(&f, &[]);
        assert_eq!(code, Some(0), "{err}");
        let lines: Vec<&str> = err.lines().collect();
        assert_eq!(lines.len(), 1, "{err}");
        assert!(lines[0].starts_with(&format!("warning: {f}:5: link 'l2' <inertial>")), "{err}");
        assert!(lines[0].contains(what), "{err}");
        // strict refuses it, off is silent, warn says it once
        let (code, err) = model(&f, &["--inertia-check", "strict"]);
        assert_eq!(code, Some(2), "{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(err.starts_with(&format!("error: {f}:5: link 'l2'")) && err.contains(what), "{err}");
        assert_eq!(model(&f, &["--inertia-check", "off"]), (Some(0), String::new()));
        assert_eq!(model(&f, &["--inertia-check", "warn"]).1.lines().count(), 1);
    }
}

#[test]
fn what_cannot_be_simulated_is_refused_by_default() {
    let dir = tmpdir("inertia-refuse");
    for (name, mass, inertia, what) in [
        ("indefinite.urdf", "1", INDEFINITE, "positive semi-definite"),
        ("negative-mass.urdf", "-1", SOUND, "≥ 0"),
        ("nan.urdf", "NaN", SOUND, "finite"),
        ("nan-tensor.urdf", "1", r#"ixx="nan" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01""#, "finite"),
    ] {
        let f = write(&dir, name, &arm(mass, inertia));
        let (code, err) = model(&f, &[]);
        assert_eq!(code, Some(2), "{name}: {err}");
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        assert!(err.contains(&format!("{f}:5: link 'l2'")) && err.contains(what), "{name}: {err}");
        if what != "finite" {
            assert!(err.contains("--inertia-check warn"), "{name}: {err}");
            let (code, err) = model(&f, &["--inertia-check", "warn"]);
            assert_eq!(code, Some(0), "{name}: {err}");
            assert_eq!(err.lines().count(), 1, "{name}: {err}");
        } else {
            // nothing loads a NaN
            assert_eq!(model(&f, &["--inertia-check", "off"]).0, Some(2), "{name}");
        }
    }
}

#[test]
fn round_off_is_not_an_error() {
    let dir = tmpdir("inertia-roundoff");
    let f = write(&dir, "roundoff.urdf", &arm("1", ROUND_OFF));
    assert_eq!(model(&f, &["--inertia-check", "strict"]), (Some(0), String::new()));
}

#[test]
fn every_model_command_takes_the_flag_and_scenarios_the_key() {
    let dir = tmpdir("inertia-commands");
    let f = write(&dir, "indefinite.urdf", &arm("1", INDEFINITE));
    for args in [
        vec!["dynamics", &f, "--input", "/dev/null"],
        vec!["joints", &f],
        vec!["ik", &f, "--target", "0.1,0,0.3"],
        vec!["tune", &f, "--joint", "1", "--omega", "10"],
    ] {
        let out = servolab_bounded(&args, None, HANG_LIMIT);
        assert_eq!(out.status.code(), Some(2), "{args:?} refuses by default");
        let mut warn = args.clone();
        warn.extend(["--inertia-check", "warn"]);
        let out = servolab_bounded(&warn, None, HANG_LIMIT);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.starts_with("warning: ") && err.contains("link 'l2'"), "{warn:?}: {err}");
        // loaded: whatever follows is not about the inertia (tune needs drives here)
        assert!(err.lines().filter(|l| l.starts_with("error:")).all(|l| !l.contains("<inertia>")), "{warn:?}: {err}");
    }
    // a scenario says how its model loads
    let scenario = |check: &str| {
        format!(
            "model = \"indefinite.urdf\"\n{check}\n[simulation]\nduration = 0.05\ndt = 1e-3\n\
             [controller]\ntype = \"pd\"\n[controller.tune]\nomega = 10.0\n[reference]\ntarget = [0.1, 0.1]\n"
        )
    };
    let s = write(&dir, "refused.toml", &scenario(""));
    let out = servolab_bounded(&["run", &s, "--out", dir.join("out1").to_str().unwrap()], None, HANG_LIMIT);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("inertia_check = \"warn\""), "{err}");
    let s = write(&dir, "warned.toml", &scenario("inertia_check = \"warn\""));
    let out = servolab_bounded(&["run", &s, "--out", dir.join("out2").to_str().unwrap()], None, HANG_LIMIT);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(err.contains("warning:") && err.contains("link 'l2'"), "{err}");
    let s = write(&dir, "typo.toml", &scenario("inertia_check = \"lenient\""));
    let out = servolab_bounded(&["run", &s], None, HANG_LIMIT);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("inertia_check") && err.contains("strict"), "{err}");
}
