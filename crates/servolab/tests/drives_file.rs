//! Drives files: DC-motor drives attached to the joints of a URDF (the UR5 of
//! example-robot-data with `examples/drives/ur5-drives.toml`) or laid over a DH model's
//! own drives (the built-in Puma 560), and one test per kind of bad input, each checking
//! that the error names the key path and the line.

use servolab::actuator::Drive;
use servolab::dynamics::{crba, crba_with_drives};
use servolab::model::drives::{apply_drives, load_drives, parse_drives, DrivesFile};
use servolab::model::{self, builtin, LoadOptions};
use servolab::{Data, Error, InputError, Model};
use std::path::{Path, PathBuf};

fn ur5_urdf() -> String {
    concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf/ur5_robot.urdf").to_string()
}

fn ur5_drives() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/drives/ur5-drives.toml")
}

const UR5_JOINTS: [&str; 6] =
    ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"];

fn load(spec: &str, drives: Option<PathBuf>) -> Result<Model, Error> {
    model::load(spec, &LoadOptions { drives, ..Default::default() })
}

fn ur5_bare() -> Model {
    load(&ur5_urdf(), None).unwrap_or_else(|e| panic!("{e}"))
}

/// A scratch directory for files the tests write, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("servolab-drives-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
    fn write(&self, name: &str, bytes: impl AsRef<[u8]>) -> PathBuf {
        let path = self.0.join(name);
        std::fs::write(&path, bytes).unwrap();
        path
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

/// The motor of the example file's `[default]` table with gear ratio `n`.
fn example_drive(n: f64) -> Drive {
    Drive {
        rotor_inertia: 1.0e-5,
        viscous_friction: 1.0e-5,
        coulomb_pos: 0.0,
        coulomb_neg: 0.0,
        gear_ratio: n,
        torque_constant: Some(0.1),
        back_emf: Some(0.1),
        resistance: Some(1.0),
        inductance: Some(0.0),
        voltage_limit: Some(48.0),
        current_limit: None,
    }
}

// ---------------------------------------------------------------------------------------
// The UR5 with the example drives

#[test]
fn ur5_gets_the_example_drives_with_the_defaults_merged() {
    let bare = ur5_bare();
    assert_eq!(bare.joints().iter().map(|j| j.name.as_str()).collect::<Vec<_>>(), UR5_JOINTS);
    assert!(bare.joints().iter().all(|j| j.drive.is_none()) && bare.armature().iter().all(|&a| a == 0.0));

    let file = load_drives(&ur5_drives()).unwrap();
    assert_eq!(file.drives.iter().map(|(n, _)| n.as_str()).collect::<Vec<_>>(), UR5_JOINTS, "file order");
    let model = load(&ur5_urdf(), Some(ur5_drives())).unwrap();
    assert!(model.has_drives());
    for (i, j) in model.joints().iter().enumerate() {
        let want = example_drive(101.0);
        assert_eq!(j.drive.as_ref(), Some(&want), "joint {i} ({})", j.name);
        assert_eq!(file.get(&j.name), Some(&want));
        // docs/theory.md §2: the reflected rotor inertia at the joint is N² J_m
        assert_eq!(model.armature()[i], 101.0 * 101.0 * 1.0e-5, "armature {i}");
    }
    // nothing but the drives changed
    assert_eq!(model.nv(), bare.nv());
    assert_eq!(model.total_mass(), bare.total_mass());
}

#[test]
fn reflected_rotor_inertia_adds_to_the_mass_matrix_diagonal() {
    let model = load(&ur5_urdf(), Some(ur5_drives())).unwrap();
    let mut data = Data::new(&model);
    let configurations = [[0.0; 6], [0.3, -1.2, 1.9, -0.4, 1.1, 2.5], [-2.0, 0.7, -0.2, 3.0, -1.5, 0.1]];
    for q in configurations {
        let rigid = crba(&model, &mut data, &q).clone();
        let driven = crba_with_drives(&model, &mut data, &q).clone();
        for i in 0..6 {
            for k in 0..6 {
                let n2jm = if i == k { 101.0 * 101.0 * 1.0e-5 } else { 0.0 };
                let want = rigid[(i, k)] + n2jm;
                assert!(
                    (driven[(i, k)] - want).abs() <= 1e-14 * want.abs().max(1.0),
                    "D[{i}][{k}] at q = {q:?}: {} vs rigid {} + N² J_m {n2jm}",
                    driven[(i, k)],
                    rigid[(i, k)]
                );
            }
        }
    }
    // without a drives file the URDF has no rotor inertia to add
    let bare = ur5_bare();
    let mut data = Data::new(&bare);
    let q = configurations[1];
    let rigid = crba(&bare, &mut data, &q).clone();
    assert_eq!(crba_with_drives(&bare, &mut data, &q), &rigid);
}

// ---------------------------------------------------------------------------------------
// What a file means

#[test]
fn joint_tables_override_the_defaults_field_by_field() {
    let text = "\
[default]
rotor_inertia = 2e-5
resistance = 0.5
gear_ratio = 50

[drives.wrist_2_joint]        # listed first: file order is kept
rotor_inertia = 3e-6
coulomb_pos = 0.01
coulomb_neg = -0.02

[drives.elbow_joint]
gear_ratio = -80              # integers are numbers; a negative ratio is allowed
current_limit = 5.0
";
    let file = parse_drives(text).unwrap();
    let mut wrist = Drive::with_gear(50.0);
    wrist.rotor_inertia = 3e-6;
    wrist.coulomb_pos = 0.01;
    wrist.coulomb_neg = -0.02;
    wrist.resistance = Some(0.5);
    let mut elbow = Drive::with_gear(-80.0);
    elbow.rotor_inertia = 2e-5;
    elbow.resistance = Some(0.5);
    elbow.current_limit = Some(5.0);
    assert_eq!(
        file.drives,
        vec![("wrist_2_joint".to_string(), wrist.clone()), ("elbow_joint".to_string(), elbow.clone())]
    );

    let mut model = ur5_bare();
    apply_drives(&mut model, &file).unwrap();
    for (i, j) in model.joints().iter().enumerate() {
        let want = match j.name.as_str() {
            "wrist_2_joint" => Some(&wrist),
            "elbow_joint" => Some(&elbow),
            _ => None, // not listed: keeps what it had (nothing); [default] is not applied
        };
        assert_eq!(j.drive.as_ref(), want, "{}", j.name);
        assert_eq!(model.armature()[i], want.map_or(0.0, |d| d.gear_ratio * d.gear_ratio * d.rotor_inertia));
    }
}

#[test]
fn inline_dotted_and_quoted_forms_are_the_same_tables() {
    let inline = parse_drives("drives.elbow_joint = { gear_ratio = 2.0, rotor_inertia = 1e-4 }\n").unwrap();
    let dotted = parse_drives("[drives]\nelbow_joint.gear_ratio = 2.0\nelbow_joint.rotor_inertia = 1e-4\n").unwrap();
    let mut want = Drive::with_gear(2.0);
    want.rotor_inertia = 1e-4;
    assert_eq!(inline.drives, vec![("elbow_joint".to_string(), want.clone())]);
    assert_eq!(dotted, inline);
    let quoted = parse_drives("[drives.\"arm/joint.1\"]\ngear_ratio = 2.0\nrotor_inertia = 1e-4\n").unwrap();
    assert_eq!(quoted.drives, vec![("arm/joint.1".to_string(), want)]);
}

#[test]
fn an_empty_file_changes_nothing() {
    let bare = ur5_bare();
    for text in ["", "# only a comment\n\n", "[drives]\n", "[default]\nrotor_inertia = 1e-5\n"] {
        let file = parse_drives(text).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert!(file.is_empty(), "{text:?}");
        let mut model = bare.clone();
        apply_drives(&mut model, &file).unwrap();
        assert_eq!(model.joints(), bare.joints());
        assert_eq!(model.armature(), bare.armature());
    }
    let dir = TempDir::new("empty");
    let model = load(&ur5_urdf(), Some(dir.write("empty.toml", ""))).unwrap();
    assert_eq!(model.joints(), bare.joints());
}

#[test]
fn a_dh_models_drives_are_overridden_only_where_the_file_says() {
    let puma = builtin::load("puma560").unwrap();
    assert!(puma.has_drives());
    let dir = TempDir::new("puma");
    let path = dir.write(
        "puma-drives.toml",
        "# a new motor on joint 3\n[drives.joint3]\ngear_ratio = 40.0\nrotor_inertia = 5e-4\n",
    );
    for model in [load("builtin:puma560", Some(path.clone())).unwrap(), {
        let mut m = builtin::load("puma560").unwrap();
        apply_drives(&mut m, &load_drives(&path).unwrap()).unwrap();
        m
    }] {
        for (i, j) in model.joints().iter().enumerate() {
            if j.name == "joint3" {
                // field by field: the table's N and J_m, the built-in's T_c±, B_m, K_t, …
                let mut want = puma.joint(i).drive.clone().unwrap();
                want.gear_ratio = 40.0;
                want.rotor_inertia = 5e-4;
                assert_eq!(j.drive.as_ref(), Some(&want));
                assert_eq!(model.armature()[i], 40.0 * 40.0 * 5e-4);
            } else {
                assert_eq!(j.drive, puma.joint(i).drive, "{} keeps its drive", j.name);
                assert_eq!(model.armature()[i], puma.armature()[i], "{} keeps its armature", j.name);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------
// Rejected input: the message names the key path, and the line

fn reject(text: &str) -> InputError {
    match parse_drives(text) {
        Ok(f) => panic!("accepted ({} drives):\n{text}", f.drives.len()),
        Err(e) => e,
    }
}

#[track_caller]
fn check(e: &InputError, item: &str, line: Option<usize>, says: &[&str]) {
    assert_eq!(e.item, item, "item of {e}");
    assert_eq!(e.line, line, "line of {e}");
    for s in says {
        assert!(e.message.contains(s), "message of {e}: expected it to say {s:?}");
    }
    let shown = e.to_string();
    assert!(shown.contains(item), "{shown}");
    if let Some(l) = line {
        assert!(shown.starts_with(&format!("line {l}: ")), "{shown}");
    }
}

#[track_caller]
fn expect(text: &str, item: &str, line: Option<usize>, says: &[&str]) {
    check(&reject(text), item, line, says);
}

#[track_caller]
fn expect_on_ur5(text: &str, item: &str, line: Option<usize>, says: &[&str]) {
    let file = parse_drives(text).unwrap_or_else(|e| panic!("{e}"));
    let bare = ur5_bare();
    let mut model = bare.clone();
    let e = apply_drives(&mut model, &file).expect_err("accepted");
    check(&e, item, line, says);
    assert_eq!(model.joints(), bare.joints(), "the model is untouched on error");
    assert_eq!(model.armature(), bare.armature());
}

#[test]
fn unknown_joints_are_rejected_with_the_names_the_model_has() {
    let mut says = vec!["'elbow'"];
    says.extend(UR5_JOINTS);
    expect_on_ur5("# drives\n\n[drives.elbow]\ngear_ratio = 2.0\n", "drives.elbow", Some(3), &says);
    // a fixed joint is not a joint of the model; a link's name is not a joint's
    expect_on_ur5("[drives.ee_fixed_joint]\ngear_ratio = 2.0\n", "drives.ee_fixed_joint", Some(1), &["fixed joints"]);
    expect_on_ur5(
        "[drives.elbow_joint]\ngear_ratio = 2.0\n[drives.forearm_link]\ngear_ratio = 2.0\n",
        "drives.forearm_link",
        Some(3),
        &["'forearm_link' is a link"],
    );
    expect_on_ur5("drives.\"no such\" = { gear_ratio = 2.0 }\n", "drives.\"no such\"", Some(1), &["'no such'"]);
    // built in code: no line to name
    let file = DrivesFile::new(vec![("knee".into(), Drive::with_gear(3.0))]);
    let e = apply_drives(&mut ur5_bare(), &file).unwrap_err();
    check(&e, "drives.knee", None, &["'knee'", "elbow_joint"]);
}

#[test]
fn unknown_keys_are_rejected_with_the_allowed_ones() {
    let allowed = ["gear_ratio", "rotor_inertia", "viscous_friction", "resistance", "current_limit"];
    let mut says = vec!["unknown field `ratio`"];
    says.extend(allowed);
    expect("[drives.elbow_joint]\ngear_ratio = 2.0\nratio = 3.0\n", "drives.elbow_joint.ratio", Some(3), &says);
    expect(
        "[default]\nrotor_inertia = 1e-5\nJm = 1e-5\n",
        "default.Jm",
        Some(3),
        &["unknown field `Jm`", "rotor_inertia"],
    );
    expect(
        "[motors.elbow_joint]\ngear_ratio = 2.0\n",
        "motors",
        Some(1),
        &["unknown field `motors`", "default", "drives"],
    );
    expect("# top\ngear_ratio = 2.0\n", "gear_ratio", Some(2), &["unknown field `gear_ratio`"]);
    expect(
        "drives.elbow_joint = { gear_ratio = 2.0, inertia = 1.0 }\n",
        "drives.elbow_joint.inertia",
        Some(1),
        &["unknown field `inertia`"],
    );
}

#[test]
fn wrong_types_are_rejected() {
    expect("[drives.elbow_joint]\ngear_ratio = \"101\"\n", "drives.elbow_joint.gear_ratio", Some(2), &["invalid type"]);
    expect("[default]\n\nresistance = true\n", "default.resistance", Some(3), &["invalid type"]);
    expect("[drives.elbow_joint]\ngear_ratio = [1.0]\n", "drives.elbow_joint.gear_ratio", Some(2), &["invalid type"]);
    expect("drives = 3\n", "drives", Some(1), &["invalid type"]);
    expect("[drives]\nelbow_joint = 3\n", "drives.elbow_joint", Some(2), &["invalid type"]);
}

#[test]
fn impossible_values_are_rejected() {
    let joint = "[drives.elbow_joint]\nrotor_inertia = 1e-5\n"; // lines 1–2
    let at3 = |field: &str, value: &str, says: &[&str]| {
        expect(&format!("{joint}{field} = {value}\n"), &format!("drives.elbow_joint.{field}"), Some(3), says);
    };
    at3("gear_ratio", "0.0", &["non-zero"]);
    at3("gear_ratio", "nan", &["finite"]);
    at3("gear_ratio", "inf", &["finite"]);
    expect(
        "[drives.elbow_joint]\ngear_ratio = 2.0\nrotor_inertia = -1e-5\n",
        "drives.elbow_joint.rotor_inertia",
        Some(3),
        &["≥ 0", "-0.00001"],
    );
    let with_ratio = |field: &str, value: &str, says: &[&str]| {
        expect(
            &format!("[drives.elbow_joint]\ngear_ratio = 2.0\n{field} = {value}\n"),
            &format!("drives.elbow_joint.{field}"),
            Some(3),
            says,
        );
    };
    with_ratio("resistance", "0.0", &["> 0", "found 0"]);
    with_ratio("viscous_friction", "-1.0", &["≥ 0"]);
    with_ratio("coulomb_pos", "-0.1", &["≥ 0"]);
    with_ratio("coulomb_neg", "0.1", &["≤ 0"]);
    with_ratio("torque_constant", "-0.1", &["> 0"]);
    with_ratio("inductance", "-1e-3", &["≥ 0"]);
    with_ratio("voltage_limit", "nan", &["> 0"]);
    // in [default]: named there, even with no joint listed
    expect("[default]\ngear_ratio = 100\nresistance = 0.0\n", "default.resistance", Some(3), &["> 0"]);
    expect("[default]\nrotor_inertia = 1e-5\ngear_ratio = 0\n", "default.gear_ratio", Some(3), &["non-zero"]);
}

#[test]
fn a_missing_gear_ratio_is_rejected() {
    // a joint without a drive in the model needs one (the UR5's URDF has none); a joint
    // with one keeps its ratio (see a_table_with_only_a_gear_ratio_modifies_the_drive)
    let says = ["gear ratio", "[default]", "found none", "has no drive"];
    expect_on_ur5(
        "[default]\nrotor_inertia = 1e-5\n\n[drives.elbow_joint]\nrotor_inertia = 2e-5\n",
        "drives.elbow_joint.gear_ratio",
        Some(4),
        &says,
    );
    expect_on_ur5("[drives.wrist_1_joint]\n", "drives.wrist_1_joint.gear_ratio", Some(1), &says);
    expect_on_ur5("[drives]\nwrist_1_joint = {}\n", "drives.wrist_1_joint.gear_ratio", Some(2), &says);
}

#[test]
fn a_table_with_only_a_gear_ratio_modifies_the_drive() {
    // issue 14: "a drives file with only gear_ratio is refused instead of modifying the
    // model's drive"
    let puma = builtin::load("puma560").unwrap();
    let mut model = puma.clone();
    apply_drives(&mut model, &parse_drives("[drives.joint2]\ngear_ratio = 20\n").unwrap()).unwrap();
    let mut want = puma.joint(1).drive.clone().unwrap();
    want.gear_ratio = 20.0;
    assert_eq!(model.joint(1).drive.as_ref(), Some(&want));
    // docs/theory.md §2: the armature is N² J_m with the new N
    assert_eq!(model.armature()[1], 20.0 * 20.0 * want.rotor_inertia);
    for k in [0, 2, 3, 4, 5] {
        assert_eq!(model.joint(k).drive, puma.joint(k).drive);
    }
    // [default] fields are fields given too: every listed joint's resistance, nothing else
    let mut model = puma.clone();
    let text = "[default]\nresistance = 3.0\n[drives.joint1]\n[drives.joint4]\nvoltage_limit = 24\n";
    apply_drives(&mut model, &parse_drives(text).unwrap()).unwrap();
    let mut j1 = puma.joint(0).drive.clone().unwrap();
    j1.resistance = Some(3.0);
    let mut j4 = puma.joint(3).drive.clone().unwrap();
    j4.resistance = Some(3.0);
    j4.voltage_limit = Some(24.0);
    assert_eq!((model.joint(0).drive.as_ref(), model.joint(3).drive.as_ref()), (Some(&j1), Some(&j4)));
    assert_eq!(model.joint(1).drive, puma.joint(1).drive);
    // a drive past the physical ranges is refused, naming the field and the line (J_m = 1e3,
    // the largest rotor inertia accepted, is possible with N = 107.8; N = 1e150 is past the
    // ranges of `DRIVE_RANGES`, whose products N² J_m stay finite, and refused as it is read)
    let mut model = puma.clone();
    apply_drives(&mut model, &parse_drives("[drives.joint2]\nrotor_inertia = 1e3\n").unwrap()).unwrap();
    let e = parse_drives("# N\n[drives.joint2]\ngear_ratio = 1e150\n").unwrap_err();
    check(&e, "drives.joint2.gear_ratio", Some(3), &["[1e-3, 1e5]", "1e150"]);
}

#[test]
fn text_that_is_not_toml_is_rejected_with_its_line() {
    let e = reject("[drives.elbow_joint]\ngear_ratio = 2.0\nthis is not TOML\n");
    assert_eq!(e.line, Some(3), "{e}");
    let e = reject("[drives.elbow_joint\ngear_ratio = 2.0\n");
    assert_eq!(e.line, Some(1), "{e}");
    let e = reject("[drives.elbow_joint]\ngear_ratio = 2.0\n[drives.elbow_joint]\ngear_ratio = 3.0\n");
    assert_eq!(e.line, Some(3), "duplicate table: {e}");
    assert!(e.message.contains("duplicate") || e.message.contains("redefin"), "{e}");
}

// ---------------------------------------------------------------------------------------
// Files: errors name the drives file

#[test]
fn errors_name_the_drives_file_and_line() {
    let dir = TempDir::new("files");
    let bad = dir.write("bad.toml", "[default]\nrotor_inertia = 1e-5\n[drives.elbow_joint]\ngear_ratio = 0\n");
    match load(&ur5_urdf(), Some(bad.clone())) {
        Err(Error::Input(e)) => {
            assert_eq!(e.file.as_deref(), Some(bad.as_path()));
            assert_eq!(
                e.to_string(),
                format!("{}:4: drives.elbow_joint.gear_ratio: expected a non-zero gear ratio, found 0", bad.display())
            );
        }
        other => panic!("expected an input error, got {other:?}"),
    }
    // a joint the model lacks: found when applying, still named in the drives file
    let unknown = dir.write("unknown.toml", "\n[drives.knee]\ngear_ratio = 2\n");
    match load(&ur5_urdf(), Some(unknown.clone())) {
        Err(Error::Input(e)) => {
            assert_eq!((e.file.as_deref(), e.line, e.item.as_str()), (Some(unknown.as_path()), Some(2), "drives.knee"));
            assert!(e.to_string().starts_with(&format!("{}:2: drives.knee: ", unknown.display())), "{e}");
        }
        other => panic!("expected an input error, got {other:?}"),
    }
    // not UTF-8
    let binary = dir.write("binary.toml", b"[drives.elbow_joint]\ngear_ratio = 2.0 # \xff\xfe\n");
    match load_drives(&binary) {
        Err(Error::Input(e)) => {
            assert_eq!((e.file.as_deref(), e.line, e.item.as_str()), (Some(binary.as_path()), Some(2), "file"));
            assert!(e.message.contains("UTF-8"), "{e}");
        }
        other => panic!("expected an input error, got {other:?}"),
    }
    // absent
    let missing = dir.0.join("missing.toml");
    match load(&ur5_urdf(), Some(missing)) {
        Err(e @ Error::Io { .. }) => assert!(e.is_input() && e.to_string().contains("missing.toml"), "{e}"),
        other => panic!("expected an I/O error, got {other:?}"),
    }
}
