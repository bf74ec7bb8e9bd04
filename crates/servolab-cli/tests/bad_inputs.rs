//! The bad-input suite (issue 7): malformed and hostile inputs in every format the CLI
//! reads — URDF, DH tables, drives files, scenarios, sweep arguments, teach programs and
//! scripts, `dynamics` JSON lines, and plain arguments. Each case must exit with code 2
//! (never 0, never 101 = panic), print exactly one error line naming the file and the
//! problem, leave nothing under its output names, and finish within [`HANG_LIMIT`]. Large
//! but valid inputs (a 10,000-joint chain, a 10 MB URDF) must load, in bounded time.
//!
//! Every case of a format runs; the test then lists all that failed at once.

mod common;
use common::{assert_bad_input, servolab_bounded, tmpdir, write, HANG_LIMIT};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

// ---------------------------------------------------------------------------------------
// The harness

/// One bad input: the command line, its stdin, what the error line must contain, and the
/// output names that must not exist afterwards.
struct Case {
    label: String,
    args: Vec<String>,
    stdin: Option<Vec<u8>>,
    needles: Vec<String>,
    outputs: Vec<PathBuf>,
}

fn case(label: &str, args: &[&str], needles: &[&str]) -> Case {
    Case {
        label: label.to_string(),
        args: args.iter().map(|s| s.to_string()).collect(),
        stdin: None,
        needles: needles.iter().map(|s| s.to_string()).collect(),
        outputs: Vec::new(),
    }
}

impl Case {
    fn stdin(mut self, bytes: impl Into<Vec<u8>>) -> Self {
        self.stdin = Some(bytes.into());
        self
    }
    fn output(mut self, path: &Path) -> Self {
        self.outputs.push(path.to_path_buf());
        self
    }
}

/// Runs every case; fails listing each one that did not give exit 2 with one line naming
/// the problem, that wrote an output, or that ran into the hang limit.
/// The cases of what is physically impossible but simulates run under `--inertia-check
/// strict`: the default check loads them with a warning (`tests/inertia_check.rs`).
fn strict_for_impossible_inertias(cases: &mut [Case]) {
    for c in cases {
        if c.label.starts_with("triangle-inequality") || c.label.starts_with("zero-mass-with-inertia") {
            c.args.extend(["--inertia-check".to_string(), "strict".to_string()]);
        }
    }
}

fn check_all(format: &str, cases: Vec<Case>) {
    let mut failures = Vec::new();
    for c in &cases {
        for o in &c.outputs {
            let _ = std::fs::remove_dir_all(o);
            let _ = std::fs::remove_file(o);
        }
        let result = std::panic::catch_unwind(|| {
            let args: Vec<&str> = c.args.iter().map(String::as_str).collect();
            let started = Instant::now();
            let out = servolab_bounded(&args, c.stdin.as_deref(), HANG_LIMIT);
            let needles: Vec<&str> = c.needles.iter().map(String::as_str).collect();
            assert_bad_input(&out, &needles);
            for o in &c.outputs {
                assert!(!o.exists(), "{} was written", o.display());
            }
            started.elapsed()
        });
        match result {
            Ok(t) if t > Duration::from_secs(5) => println!("slow: {format}: {}: {t:?}", c.label),
            Ok(_) => {}
            Err(e) => {
                let msg = e
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                failures.push(format!("- {}: {msg}", c.label));
            }
        }
    }
    println!("bad inputs: {format}: {} cases", cases.len());
    assert!(
        failures.is_empty(),
        "{format}: {} of {} cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}

fn s(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

/// Seeded bytes (xorshift64*), the same on every run.
fn random_bytes(n: usize, mut seed: u64) -> Vec<u8> {
    (0..n)
        .map(|_| {
            seed ^= seed >> 12;
            seed ^= seed << 25;
            seed ^= seed >> 27;
            (seed.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 56) as u8
        })
        .collect()
}

const PNG_HEADER: &[u8] = b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x00\x10\x00\x00\x00\x10\x08\x06\x00\x00\x00";

/// `text` as UTF-16 (little endian) with its byte-order mark.
fn utf16_with_bom(text: &str) -> Vec<u8> {
    let mut out = vec![0xff, 0xfe];
    for u in text.encode_utf16() {
        out.extend_from_slice(&u.to_le_bytes());
    }
    out
}

fn write_bytes(dir: &Path, name: &str, bytes: &[u8]) -> String {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    s(&p)
}

/// `text` cut just before the first occurrence of `at` plus `keep` bytes of it.
fn cut(text: &str, at: &str, keep: usize) -> String {
    let k = text.find(at).expect("cut point") + keep;
    text[..k].to_string()
}

// ---------------------------------------------------------------------------------------
// URDF

/// A valid two-joint arm; `subs` replace the placeholders of link l2 and joint j2.
/// Lines: l2's `<inertial>` is on line 8, j2's `<joint>` on 14, its `<limit>` on 16.
/// `template` with each placeholder of `defaults` replaced by its entry in `subs`, else by
/// its default.
fn fill(mut t: String, defaults: &[(&str, &str)], subs: &[(&str, &str)]) -> String {
    for &(key, default) in defaults {
        let v = subs.iter().find(|(k, _)| *k == key).map_or(default, |(_, v)| v);
        t = t.replace(key, v);
    }
    t
}

fn arm(subs: &[(&str, &str)]) -> String {
    let t = r#"<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="l1">
    <inertial><origin xyz="0 0 0.1"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="L2">
    <inertial><origin xyz="0 0 0.1"/><mass value="MASS"/><inertia INERTIA/></inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="2"/>
  </joint>
  <joint name="J2" type="TYPE">
    <parent link="PARENT"/><child link="CHILD"/><origin xyz="ORIGIN"/><axis xyz="AXIS"/>
    <limit LIMIT/>
  </joint>
EXTRA</robot>
"#
    .to_string();
    let defaults = [
        ("MASS", "1"),
        ("INERTIA", r#"ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01""#),
        ("TYPE", "revolute"),
        ("PARENT", "l1"),
        ("CHILD", "L2"),
        ("ORIGIN", "0 0 0.2"),
        ("AXIS", "0 1 0"),
        ("LIMIT", r#"lower="-1" upper="1" effort="10" velocity="2""#),
        ("EXTRA", ""),
        ("L2", "l2"),
        ("J2", "j2"),
    ];
    fill(t, &defaults, subs)
}

/// A serial chain of `n` revolute joints, one element per line: joint k (1-based) on line
/// 2k + 2, link k on line 2k + 3.
fn chain(n: usize) -> String {
    let mut t = String::with_capacity(n * 330);
    t.push_str("<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for k in 1..=n {
        t.push_str(&format!(
            "<joint name=\"j{k}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{k}\"/><origin xyz=\"0 0 0.1\" rpy=\"0 0.1 0\"/><axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"2\"/></joint>\n",
            k - 1
        ));
        t.push_str(&format!(
            "<link name=\"l{k}\"><inertial><origin xyz=\"0 0 0.05\"/><mass value=\"0.5\"/><inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/></inertial></link>\n"
        ));
    }
    t.push_str("</robot>\n");
    t
}

/// The valid arm with `pad` inserted before `</robot>`, repeated until the file holds at
/// least `bytes`.
fn padded_arm(pad: &str, bytes: usize) -> String {
    let base = arm(&[]);
    let mut body = String::with_capacity(bytes + base.len());
    while body.len() < bytes {
        body.push_str(pad);
    }
    arm(&[("EXTRA", &body)])
}

#[test]
fn the_arm_itself_is_valid() {
    let dir = tmpdir("bad-arm-ok");
    let f = write(&dir, "arm.urdf", &arm(&[]));
    let out = servolab_bounded(&["model", &f, "--json"], None, HANG_LIMIT);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn bad_urdf_files() {
    let dir = tmpdir("bad-urdf");
    let mut cases = Vec::new();
    let mut add = |name: &str, text: &str, needles: &[&str]| {
        let f = write(&dir, name, text);
        let mut n = vec![name];
        n.extend_from_slice(needles);
        cases.push(case(name, &["model", &f], &n));
    };
    let ok = arm(&[]);
    // truncated
    add("truncated-element.urdf", &cut(&ok, "<joint name=\"j2\"", 9), &[":14", "unexpected end", "truncated"]);
    add("truncated-attribute.urdf", &cut(&ok, "value=\"1\"/><inertia ixx=\"0.01\"", 8), &["unexpected end"]);
    add("truncated-after-link.urdf", &cut(&ok, "  <joint name=\"j1\"", 0), &[":9", "unexpected end", "never closed"]);
    // numbers
    add("mass-1e400.urdf", &arm(&[("MASS", "1e400")]), &[":8", "link 'l2' <inertial><mass value>", "finite", "1e400"]);
    add("mass-minus-1e308.urdf", &arm(&[("MASS", "-1e308")]), &[":8", "<mass value>", "≥ 0", "-1e308"]);
    add("mass-nan.urdf", &arm(&[("MASS", "NaN")]), &[":8", "<mass value>", "finite", "NaN"]);
    add("origin-inf.urdf", &arm(&[("ORIGIN", "0 inf 0")]), &[":15", "joint 'j2' <origin xyz>", "finite"]);
    add(
        "inertia-huge.urdf",
        &arm(&[("INERTIA", r#"ixx="1e999" ixy="0" ixz="0" iyy="1" iyz="0" izz="1""#)]),
        &[":8", "<inertia ixx>", "finite"],
    );
    add("origin-two-numbers.urdf", &arm(&[("ORIGIN", "0 0")]), &["<origin xyz>", "3 finite numbers"]);
    add("mass-word.urdf", &arm(&[("MASS", "heavy")]), &[":8", "<mass value>", "\"heavy\""]);
    add(
        "limit-word.urdf",
        &arm(&[("LIMIT", r#"lower="low" upper="1" effort="1" velocity="1""#)]),
        &[":16", "joint 'j2' <limit lower>", "finite number"],
    );
    // physics
    // refused under --inertia-check strict (the default loads them with a warning)
    add(
        "zero-mass-with-inertia.urdf",
        &arm(&[("MASS", "0")]),
        &[":8", "link 'l2' <inertial>", "0 kg", "non-zero inertia"],
    );
    add(
        "not-positive-definite.urdf",
        &arm(&[("INERTIA", r#"ixx="-0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01""#)]),
        &[":8", "<inertia>", "positive semi-definite", "--inertia-check warn"],
    );
    add(
        "indefinite-by-10-percent.urdf",
        &arm(&[("INERTIA", r#"ixx="-0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01""#)]),
        &[":8", "<inertia>", "positive semi-definite"],
    );
    add(
        "triangle-inequality.urdf",
        &arm(&[("INERTIA", r#"ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.05""#)]),
        &[":8", "<inertia>", "triangle inequality"],
    );
    add(
        "lower-above-upper.urdf",
        &arm(&[("LIMIT", r#"lower="1" upper="-1" effort="10" velocity="2""#)]),
        &[":16", "joint 'j2' <limit>", "lower ≤ upper"],
    );
    add(
        "negative-velocity.urdf",
        &arm(&[("LIMIT", r#"lower="-1" upper="1" effort="10" velocity="-2""#)]),
        &[":16", "<limit>", "velocity ≥ 0"],
    );
    add(
        "negative-effort.urdf",
        &arm(&[("LIMIT", r#"lower="-1" upper="1" effort="-10" velocity="2""#)]),
        &[":16", "<limit>", "effort ≥ 0"],
    );
    add("zero-axis.urdf", &arm(&[("AXIS", "0 0 0")]), &[":15", "joint 'j2' <axis xyz>", "non-zero"]);
    // structure
    add("floating-joint.urdf", &arm(&[("TYPE", "floating")]), &[":14", "joint 'j2'", "'floating'", "revolute"]);
    add("duplicate-joint.urdf", &arm(&[("J2", "j1")]), &[":14", "joint 'j1'", "duplicate joint name", "line 10"]);
    add("duplicate-link.urdf", &arm(&[("L2", "l1")]), &[":7", "link 'l1'", "duplicate link name", "line 4"]);
    add(
        "missing-parent-link.urdf",
        &arm(&[("PARENT", "ghost")]),
        &[":15", "joint 'j2' <parent link>", "link 'ghost' does not exist"],
    );
    let looped = ok.replace("<parent link=\"base\"/>", "<parent link=\"l2\"/>");
    add("loop.urdf", &looped, &[":10", "joint 'j1'", "expected a tree", "cycle of links 'l2' → 'l1' → 'l2'"]);
    add(
        "two-roots.urdf",
        &arm(&[("EXTRA", "  <link name=\"stray\"/>\n")]),
        &[":18", "expected one root link", "'stray'"],
    );
    add("self-parent.urdf", &arm(&[("PARENT", "l2")]), &[":14", "joint 'j2'", "different parent and child"]);
    add("no-mass-element.urdf", &ok.replace("<mass value=\"1\"/><inertia ixx", "<inertia ixx"), &["<mass value>"]);
    add("not-a-robot.urdf", "<html><body>hello</body></html>\n", &[":1", "<robot>", "<html>"]);
    add("robot-without-links.urdf", "<robot name=\"r\"></robot>\n", &["at least one <link>"]);
    // not XML at all
    add("empty.urdf", "", &["XML"]);
    add("only-declaration.urdf", "<?xml version=\"1.0\"?>\n", &["XML"]);
    add("nul-bytes.urdf", &ok.replacen("<link name=\"l1\">", "<link name=\"l1\">\0\0\0", 1), &[":4"]);
    // hostile XML
    let deep =
        format!("<robot name=\"deep\"><link name=\"a\"/>{}{}</robot>\n", "<a>".repeat(100_000), "</a>".repeat(100_000));
    add("deep-nesting.urdf", &deep, &["XML", "nest"]);
    let mut laughs = String::from("<?xml version=\"1.0\"?>\n<!DOCTYPE robot [\n<!ENTITY l0 \"lol\">\n");
    for k in 1..10 {
        laughs.push_str(&format!("<!ENTITY l{k} \"{}\">\n", format!("&l{};", k - 1).repeat(10)));
    }
    laughs.push_str("]>\n<robot name=\"&l9;\"><link name=\"a\"/></robot>\n");
    add("billion-laughs.urdf", &laughs, &["XML", "entit"]);
    // big and bad: the error still names the line, in bounded time
    let mut long = chain(10_000);
    long = long.replacen("<child link=\"l10000\"/>", "<child link=\"missing\"/>", 1);
    add("chain-10000-bad-end.urdf", &long, &[":20002", "joint 'j10000' <child link>", "link 'missing' does not exist"]);
    let strays: String = (0..400_000).map(|k| format!("  <link name=\"stray{k}\"/>\n")).collect();
    let strays = arm(&[("EXTRA", &strays)]);
    assert!(strays.len() > 10 << 20);
    add("10mb-unconnected-links.urdf", &strays, &[":18", "expected one root link", "found 400001", "and 399991 more"]);
    let comment = padded_arm("<!-- padding padding padding padding padding padding padding -->\n", 10 << 20);
    let truncated = &comment[..comment.len() - 30];
    let last = format!(":{}", truncated.lines().count());
    add("10mb-truncated.urdf", truncated, &[&last, "expected '-->'"]);
    let f = write_bytes(&dir, "random-bytes.urdf", &random_bytes(4096, 7));
    cases.push(case("random-bytes.urdf", &["model", &f], &["random-bytes.urdf", "UTF-8"]));
    let f = write_bytes(&dir, "png.urdf", PNG_HEADER);
    cases.push(case("png.urdf", &["model", &f], &["png.urdf", "UTF-8", "offset 0"]));
    let f = write_bytes(&dir, "utf16.urdf", &utf16_with_bom(&ok));
    cases.push(case("utf16.urdf", &["model", &f], &["utf16.urdf", "UTF-8", "offset 0"]));
    // files that are not there, or not files
    let d = dir.join("a-directory.urdf");
    std::fs::create_dir_all(&d).unwrap();
    cases.push(case("directory.urdf", &["model", &s(&d)], &["a-directory.urdf"]));
    let missing = dir.join("missing.urdf");
    cases.push(case("missing.urdf", &["model", &s(&missing)], &["missing.urdf", "No such file"]));
    cases.push(case("unknown-extension", &["model", &write(&dir, "robot.stl", &ok)], &["robot.stl", ".urdf"]));
    strict_for_impossible_inertias(&mut cases);
    check_all("URDF", cases);
}

/// Big but valid files load, and in bounded time (the test profile, a loaded machine: the
/// bound has a wide margin; `tests/large_models.rs` times the parser itself).
#[test]
fn big_valid_urdfs_load_in_bounded_time() {
    let dir = tmpdir("big-urdf");
    let cases = [
        ("chain-10000.urdf", chain(10_000), 10_000),
        ("10mb-comment.urdf", padded_arm("<!-- padding padding padding padding padding padding -->\n", 10 << 20), 2),
        (
            "10mb-ignored-elements.urdf",
            padded_arm("  <gazebo reference=\"l1\"><material>Gazebo/Grey</material></gazebo>\n", 10 << 20),
            2,
        ),
    ];
    for (name, text, dof) in cases {
        let f = write(&dir, name, &text);
        let started = Instant::now();
        let out = servolab_bounded(&["model", &f, "--json"], None, HANG_LIMIT);
        let t = started.elapsed();
        assert!(out.status.success(), "{name}: {}", String::from_utf8_lossy(&out.stderr));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(v["dof"], dof, "{name}");
        println!("{name}: {} bytes, loaded and summarized in {t:?}", text.len());
        assert!(t < Duration::from_secs(10), "{name} took {t:?}");
    }
}

// ---------------------------------------------------------------------------------------
// DH tables

/// A valid two-link DH table; `subs` replace the placeholders of link 2 and its drive.
/// Lines: links[1]'s mass on 13, inertia 14, qlim 15, EXTRA 16; its drive's gear_ratio on
/// 19, resistance 21, voltage_limit 24, current_limit 25.
fn dh(subs: &[(&str, &str)]) -> String {
    let t = "name = \"two\"
convention = \"standard\"

[[links]]
a = 0.5
mass = 1.0
com = [-0.25, 0, 0]
inertia = [0.01, 0.02, 0.02]
qlim = [-2.0, 2.0]

[[links]]
a = 0.4
mass = MASS
inertia = INERTIA
qlim = QLIM
EXTRA

[links.drive]
gear_ratio = GEAR
rotor_inertia = 1e-4
resistance = RA
torque_constant = 0.1
back_emf = 0.1
voltage_limit = VMAX
current_limit = IMAX
"
    .to_string();
    let defaults = [
        ("MASS", "1.0"),
        ("INERTIA", "[0.01, 0.02, 0.02]"),
        ("QLIM", "[-2.0, 2.0]"),
        ("EXTRA", ""),
        ("GEAR", "50.0"),
        ("RA", "2.0"),
        ("VMAX", "24.0"),
        ("IMAX", "5.0"),
    ];
    fill(t, &defaults, subs)
}

#[test]
fn bad_dh_tables() {
    let dir = tmpdir("bad-dh");
    let ok = servolab_bounded(&["model", &write(&dir, "ok.toml", &dh(&[]))], None, HANG_LIMIT);
    assert!(ok.status.success(), "{}", String::from_utf8_lossy(&ok.stderr));
    let mut cases = Vec::new();
    let mut add = |name: &str, text: &str, needles: &[&str]| {
        let f = write(&dir, name, text);
        let mut n = vec![name];
        n.extend_from_slice(needles);
        cases.push(case(name, &["model", &f], &n));
    };
    let ok = dh(&[]);
    add(
        "truncated-mid-table.toml",
        &cut(&ok, "mass = 1.0\ninertia = [0.01, 0.02, 0.02]\nqlim = [-2.0, 2.0]\n\n\n", 21),
        &[":14", "links[1].inertia"],
    );
    add("truncated-header.toml", &cut(&ok, "[links.drive]", 8), &[":18"]);
    add("mass-nan.toml", &dh(&[("MASS", "nan")]), &[":13", "links[1].mass", "finite", "NaN"]);
    add("mass-inf.toml", &dh(&[("MASS", "inf")]), &[":13", "links[1].mass", "finite", "inf"]);
    add("mass-1e400.toml", &dh(&[("MASS", "1e400")]), &[":13", "links[1].mass"]);
    add("mass-minus-1e308.toml", &dh(&[("MASS", "-1e308")]), &[":13", "links[1].mass", "≥ 0"]);
    add("zero-mass-with-inertia.toml", &dh(&[("MASS", "0.0")]), &[":13", "links[1].mass", "non-zero inertia"]);
    add("mass-negative.toml", &dh(&[("MASS", "-1.0")]), &[":13", "links[1].mass", "≥ 0", "--inertia-check warn"]);
    add("unknown-key.toml", &dh(&[("EXTRA", "lenght = 0.3")]), &[":16", "links[1].lenght", "unknown field"]);
    add("wrong-type.toml", &dh(&[("MASS", "\"heavy\"")]), &[":13", "links[1].mass", "invalid type"]);
    add("qlim-reversed.toml", &dh(&[("QLIM", "[2.0, -2.0]")]), &[":15", "links[1].qlim", "lower ≤ upper"]);
    add("qlim-one-number.toml", &dh(&[("QLIM", "[2.0]")]), &[":15", "links[1].qlim"]);
    add("qlim-inf.toml", &dh(&[("QLIM", "[-inf, inf]")]), &[":15", "links[1].qlim", "finite"]);
    add(
        "not-positive-definite.toml",
        &dh(&[("INERTIA", "[-0.01, 0.02, 0.02]")]),
        &[":14", "links[1].inertia", "positive semi-definite"],
    );
    add(
        "triangle-inequality.toml",
        &dh(&[("INERTIA", "[0.01, 0.01, 0.05]")]),
        &[":14", "links[1].inertia", "triangle inequality"],
    );
    add(
        "inertia-four-numbers.toml",
        &dh(&[("INERTIA", "[0.01, 0.01, 0.01, 0.0]")]),
        &[":14", "links[1].inertia", "3 numbers", "found 4"],
    );
    add(
        "velocity-limit-negative.toml",
        &dh(&[("EXTRA", "velocity_limit = -1.0")]),
        &[":16", "links[1].velocity_limit", "≥ 0"],
    );
    add("gear-zero.toml", &dh(&[("GEAR", "0.0")]), &[":19", "links[1].drive.gear_ratio", "non-zero"]);
    add("gear-1e308.toml", &dh(&[("GEAR", "1e308")]), &[":19", "links[1].drive.gear_ratio", "1e308"]);
    add("resistance-zero.toml", &dh(&[("RA", "0.0")]), &[":21", "links[1].drive.resistance", "> 0"]);
    add("resistance-negative.toml", &dh(&[("RA", "-2.0")]), &[":21", "links[1].drive.resistance", "> 0"]);
    add("vmax-zero.toml", &dh(&[("VMAX", "0.0")]), &[":24", "links[1].drive.voltage_limit", "> 0"]);
    add("imax-negative.toml", &dh(&[("IMAX", "-5.0")]), &[":25", "links[1].drive.current_limit", "> 0"]);
    add("unknown-convention.toml", &ok.replace("\"standard\"", "\"sideways\""), &[":2", "convention", "standard"]);
    add("unknown-joint-type.toml", &dh(&[("EXTRA", "joint = \"spherical\"")]), &[":16", "links[1].joint", "revolute"]);
    add(
        "duplicate-joint-name.toml",
        &ok.replace("a = 0.4\n", "a = 0.4\njoint_name = \"joint1\"\n"),
        &["links[1].joint_name", "duplicate joint name"],
    );
    add("no-links.toml", "convention = \"standard\"\n", &["links", "at least one"]);
    add("empty.toml", "", &["convention"]);
    add("huge-integer.toml", &dh(&[("MASS", "99999999999999999999999")]), &[":13"]);
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    add("deep-arrays.toml", &dh(&[("MASS", &deep)]), &[":13", "links[1].mass", "recursion limit"]);
    let deep = format!("{}1{}", "{ a = ".repeat(100_000), " }".repeat(100_000));
    add("deep-inline-tables.toml", &dh(&[("MASS", &deep)]), &[":13", "links[1].mass.a.a", "…", "recursion limit"]);
    let dotted = format!("{}b = 1", "a.".repeat(50_000));
    add("long-dotted-key.toml", &dh(&[("EXTRA", &dotted)]), &[":16", "links[1].a.a", "…", "recursion limit"]);
    let f = write_bytes(&dir, "random-bytes.toml", &random_bytes(2048, 11));
    cases.push(case("random-bytes.toml", &["model", &f], &["random-bytes.toml", "UTF-8"]));
    let f = write_bytes(&dir, "utf16.toml", &utf16_with_bom(&ok));
    cases.push(case("utf16.toml", &["model", &f], &["utf16.toml", "UTF-8"]));
    let f = write_bytes(&dir, "nul.toml", b"convention = \"standard\"\0\n[[links]]\n");
    cases.push(case("nul.toml", &["model", &f], &["nul.toml", ":1"]));
    let d = dir.join("dir.toml");
    std::fs::create_dir_all(&d).unwrap();
    cases.push(case("directory.toml", &["model", &s(&d)], &["dir.toml"]));
    strict_for_impossible_inertias(&mut cases);
    check_all("DH table", cases);
}

// ---------------------------------------------------------------------------------------
// Drives files

#[test]
fn bad_drives_files() {
    let dir = tmpdir("bad-drives");
    let ok = "[default]\nrotor_inertia = 2e-4\ntorque_constant = 0.2\nback_emf = 0.2\nresistance = 2.0\nvoltage_limit = 40.0\n\n[drives.joint1]\ngear_ratio = 62.6\n";
    let f = write(&dir, "ok.toml", ok);
    let o = servolab_bounded(&["model", "builtin:planar2", "--drives", &f], None, HANG_LIMIT);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut cases = Vec::new();
    let mut add = |name: &str, text: &str, needles: &[&str]| {
        let f = write(&dir, name, text);
        let mut n = vec![name];
        n.extend_from_slice(needles);
        cases.push(case(name, &["model", "builtin:planar2", "--drives", &f], &n));
    };
    add("unknown-key.toml", &format!("{ok}gear = 3.0\n"), &[":10", "drives.joint1.gear", "unknown field"]);
    add("gear-zero.toml", &ok.replace("62.6", "0.0"), &[":9", "drives.joint1.gear_ratio", "non-zero"]);
    add("gear-1e308.toml", &ok.replace("62.6", "1e308"), &[":9", "drives.joint1.gear_ratio", "1e308"]);
    add("gear-word.toml", &ok.replace("62.6", "\"fast\""), &[":9", "drives.joint1.gear_ratio", "invalid type"]);
    add(
        "gear-missing.toml",
        &ok.replace("gear_ratio = 62.6\n", "rotor_inertia = 1e-4\n"),
        &[":8", "drives.joint1.gear_ratio", "found none"],
    );
    add(
        "resistance-zero.toml",
        &ok.replace("resistance = 2.0", "resistance = 0.0"),
        &[":5", "default.resistance", "> 0"],
    );
    add(
        "resistance-negative-here.toml",
        &format!("{ok}resistance = -1.0\n"),
        &[":10", "drives.joint1.resistance", "> 0"],
    );
    add(
        "vmax-zero.toml",
        &ok.replace("voltage_limit = 40.0", "voltage_limit = 0"),
        &[":6", "default.voltage_limit", "> 0"],
    );
    add("imax-negative.toml", &format!("{ok}current_limit = -3.0\n"), &[":10", "drives.joint1.current_limit", "> 0"]);
    add("rotor-nan.toml", &ok.replace("2e-4", "nan"), &[":2", "default.rotor_inertia", "finite"]);
    add("unknown-joint.toml", &ok.replace("joint1", "elbow"), &[":8", "drives.elbow", "joint1, joint2"]);
    add("truncated-header.toml", &cut(ok, "[drives.joint1]", 10), &[":8"]);
    add("truncated-value.toml", &cut(ok, "62.6", 0), &[":9", "drives.joint1.gear_ratio"]);
    add("table-as-number.toml", "drives = 3\n", &[":1", "drives", "invalid type"]);
    let f = write_bytes(&dir, "png.toml", PNG_HEADER);
    cases.push(case("png.toml", &["model", "builtin:planar2", "--drives", &f], &["png.toml", "UTF-8"]));
    let missing = s(&dir.join("none.toml"));
    cases.push(case(
        "missing.toml",
        &["model", "builtin:planar2", "--drives", &missing],
        &["none.toml", "No such file"],
    ));
    check_all("drives file", cases);
}

// ---------------------------------------------------------------------------------------
// Scenarios

/// A valid scenario on the two-link planar arm (torque sources, gains given); lines:
/// duration 5, dt 6, initial.q 9, kp 14, target 18.
fn scenario(subs: &[(&str, &str)]) -> String {
    let t = "name = \"bad\"
model = \"MODEL\"

[simulation]
duration = DURATION
dt = DT
EXTRA
[initial]
q = [0.0, 0.0]

[controller]
type = \"pd\"
kd = 10.0
kp = KP

[reference]
type = \"step\"
target = TARGET
"
    .to_string();
    let defaults = [
        ("MODEL", "builtin:planar2"),
        ("DURATION", "0.5"),
        ("DT", "1e-3"),
        ("EXTRA", ""),
        ("KP", "100.0"),
        ("TARGET", "[0.1, 0.2]"),
    ];
    fill(t, &defaults, subs)
}

#[test]
fn bad_scenarios() {
    let dir = tmpdir("bad-scenario");
    let out = dir.join("out");
    let f = write(&dir, "ok.toml", &scenario(&[]));
    let o = servolab_bounded(&["run", &f, "--out", &s(&dir.join("ok-out"))], None, HANG_LIMIT);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    write(&dir, "bad-model.urdf", &arm(&[("MASS", "-1")]));
    write(&dir, "bad-drives.toml", "[drives.joint1]\ngear_ratio = 10.0\nresistance = 0.0\n");
    let mut cases = Vec::new();
    let mut add = |name: &str, text: &str, needles: &[&str]| {
        let f = write(&dir, name, text);
        let mut n = vec![name];
        n.extend_from_slice(needles);
        cases.push(case(name, &["run", &f, "--out", &s(&out)], &n).output(&out));
    };
    let ok = scenario(&[]);
    // issue 14: the [drives] table and the bare plant (planar2 has no drives: a table's
    // fields make one, and it needs a gear ratio, K_t and R_a)
    add("drives-table-knee.toml", &format!("{ok}[drives.knee]\ngear_ratio = 3\n"), &[":19", "drives.knee", "joint1"]);
    add(
        "drives-table-scale.toml",
        &format!("{ok}[drives]\ncoulomb_scale = -1\n"),
        &[":20", "drives.coulomb_scale", "≥ 0"],
    );
    add(
        "drives-table-no-ratio.toml",
        &format!("{ok}[drives]\nrotor_inertia = 1e-4\n"),
        &[":20", "drives.rotor_inertia", "gear_ratio", "no drive"],
    );
    add("drives-table-no-kt.toml", &format!("{ok}[drives]\ngear_ratio = 10\n"), &["drives", "torque_constant"]);
    add(
        "plant-and-model.toml",
        &format!("{ok}[plant]\ninertia = 1\ndamping = 1\ngain = 1\n"),
        &[":2", "model", "[plant]", "both"],
    );
    let plant = ok
        .replace("model = \"builtin:planar2\"\n", "")
        .replace("q = [0.0, 0.0]", "q = 0.0")
        .replace("target = [0.1, 0.2]", "target = 0.1\n[plant]\ninertia = 1\ndamping = 0\ngain = 1\n");
    add("plant-damping-zero.toml", &plant, &["plant.damping", "> 0"]);
    add("truncated.toml", &cut(&ok, "kd = 10.0", 4), &[":13", "controller.kd"]);
    add("truncated-header.toml", &cut(&ok, "[reference]", 6), &[":16"]);
    add("dt-zero.toml", &scenario(&[("DT", "0.0")]), &[":6", "simulation.dt", "> 0", "found 0"]);
    add("dt-negative.toml", &scenario(&[("DT", "-1e-3")]), &[":6", "simulation.dt", "> 0"]);
    add("duration-zero.toml", &scenario(&[("DURATION", "0")]), &[":5", "simulation.duration", "> 0"]);
    add("duration-negative.toml", &scenario(&[("DURATION", "-2.0")]), &[":5", "simulation.duration", "> 0"]);
    add("duration-inf.toml", &scenario(&[("DURATION", "inf")]), &[":5", "simulation.duration", "finite"]);
    add("duration-nan.toml", &scenario(&[("DURATION", "nan")]), &[":5", "simulation.duration", "finite"]);
    add("duration-1e400.toml", &scenario(&[("DURATION", "1e400")]), &[":5", "simulation.duration"]);
    add("duration-string.toml", &scenario(&[("DURATION", "\"1.5\"")]), &[":5", "simulation.duration", "invalid type"]);
    add("duration-1e9.toml", &scenario(&[("DURATION", "1e9")]), &[":5", "simulation.duration", "trace"]);
    add("duration-1e300.toml", &scenario(&[("DURATION", "1e300"), ("DT", "1e-3")]), &[":5", "simulation.duration"]);
    add("dt-1e-12.toml", &scenario(&[("DT", "1e-12")]), &[":6", "simulation.dt", "steps"]);
    add(
        "record-rate-zero.toml",
        &scenario(&[("EXTRA", "record_rate = 0.0")]),
        &[":7", "simulation.record_rate", "> 0"],
    );
    add(
        "control-rate-negative.toml",
        &scenario(&[("EXTRA", "control_rate = -5.0")]),
        &[":7", "simulation.control_rate", "> 0"],
    );
    add(
        "unknown-integrator.toml",
        &scenario(&[("EXTRA", "integrator = \"leapfrog\"")]),
        &[":7", "simulation.integrator", "rk4"],
    );
    add("unknown-key.toml", &scenario(&[("EXTRA", "step = 1e-3")]), &[":7", "simulation.step", "unknown key", "dt"]);
    add(
        "q-wrong-length.toml",
        &ok.replace("q = [0.0, 0.0]", "q = [0.0, 0.0, 0.0]"),
        &[":9", "initial.q", "expected 2 values", "list of 3"],
    );
    add("kp-wrong-length.toml", &scenario(&[("KP", "[1.0, 2.0, 3.0]")]), &[":14", "controller.kp", "2", "3"]);
    add(
        "target-wrong-length.toml",
        &scenario(&[("TARGET", "[0.1]")]),
        &[":18", "reference.target", "expected 2 values", "list of 1"],
    );
    add("target-empty.toml", &scenario(&[("TARGET", "[]")]), &[":18", "reference.target"]);
    add("kp-nan.toml", &scenario(&[("KP", "nan")]), &[":14", "controller.kp", "finite"]);
    add("kp-negative.toml", &scenario(&[("KP", "-100.0")]), &[":14", "controller.kp", "> 0"]);
    add("kp-table.toml", &scenario(&[("KP", "{ a = 1 }")]), &[":14", "controller.kp"]);
    add(
        "tune-samples-huge.toml",
        &ok.replace("kd = 10.0\nkp = 100.0\n", "[controller.tune]\nomega = 20.0\nsamples = 1000000000000\n"),
        &[":15", "controller.tune.samples", "at most"],
    );
    add(
        "tune-omega-huge.toml",
        &ok.replace("kd = 10.0\nkp = 100.0\n", "[controller.tune]\nomega = 1e150\n"),
        &[":13", "controller.tune", "omega", "1e150"],
    );
    add("payload-negative.toml", &format!("{ok}\n[payload]\nmass = -2.0\n"), &[":21", "payload.mass", "≥ 0"]);
    add("empty.toml", "", &["model"]);
    let deep = format!("{}{}", "[".repeat(100_000), "]".repeat(100_000));
    add("deep-arrays.toml", &scenario(&[("TARGET", &deep)]), &[":18", "reference.target", "recursion limit"]);
    // the error is in a file the scenario names: that file, its line and key
    let f = write(&dir, "model-bad-urdf.toml", &scenario(&[("MODEL", "bad-model.urdf")]));
    cases.push(
        case("model-bad-urdf.toml", &["run", &f, "--out", &s(&out)], &["bad-model.urdf:8", "<mass value>", "≥ 0"])
            .output(&out),
    );
    let f = write(&dir, "model-missing.toml", &scenario(&[("MODEL", "nowhere.urdf")]));
    cases.push(
        case(
            "model-missing.toml",
            &["run", &f, "--out", &s(&out)],
            &["model-missing.toml:2", "model", "nowhere.urdf", "does not exist"],
        )
        .output(&out),
    );
    let with_drives =
        ok.replace("model = \"builtin:planar2\"", "model = \"builtin:planar2\"\ndrives = \"bad-drives.toml\"");
    let f = write(&dir, "drives-bad.toml", &with_drives);
    cases.push(
        case(
            "drives-bad.toml",
            &["run", &f, "--out", &s(&out)],
            &["bad-drives.toml:3", "drives.joint1.resistance", "> 0"],
        )
        .output(&out),
    );
    let f = write_bytes(&dir, "random.toml", &random_bytes(1000, 3));
    cases.push(case("random.toml", &["run", &f, "--out", &s(&out)], &["random.toml", "UTF-8"]).output(&out));
    let d = dir.join("dir.toml");
    std::fs::create_dir_all(&d).unwrap();
    cases.push(case("directory.toml", &["run", &s(&d), "--out", &s(&out)], &["dir.toml"]).output(&out));
    let missing = s(&dir.join("absent.toml"));
    cases.push(case("missing.toml", &["run", &missing, "--out", &s(&out)], &["absent.toml"]).output(&out));
    check_all("scenario", cases);
}

// ---------------------------------------------------------------------------------------
// Sweep arguments

#[test]
fn bad_sweep_arguments() {
    let dir = tmpdir("bad-sweep");
    let out = dir.join("out");
    let o = s(&out);
    let f = write(&dir, "base.toml", &scenario(&[]));
    let bad = write(&dir, "broken.toml", &scenario(&[("DT", "-1.0")]));
    let sweep = |label: &str, file: &str, key: &str, values: &str, needles: &[&str]| {
        case(label, &["sweep", file, "--param", key, "--values", values, "--out", &o], needles).output(&out)
    };
    let cases = vec![
        sweep("values-nan", &f, "controller.kp", "nan", &["--values 'nan'", "finite"]),
        sweep("values-1e400", &f, "controller.kp", "1e400", &["--values '1e400'", "finite"]),
        sweep("values-empty", &f, "controller.kp", "", &["--values ''", "found nothing"]),
        sweep("values-empty-item", &f, "controller.kp", "1,,2", &["--values '1,,2'"]),
        sweep("values-inf-range", &f, "controller.kp", "inf:1:3", &["--values 'inf:1:3'", "finite"]),
        sweep("values-huge-count", &f, "controller.kp", "1:2:1e12", &["--values '1:2:1e12'", "point count"]),
        sweep("values-too-many-points", &f, "controller.kp", "1:2:1000000", &["--values '1:2:1000000'", "at most"]),
        sweep("values-words", &f, "controller.kp", "fast,slow", &["--values 'fast,slow'", "'fast'"]),
        sweep("values-log-negative", &f, "controller.kp", "-1:1:3:log", &["log range"]),
        sweep("param-unknown", &f, "controller.gain", "1", &["--param controller.gain", "controller.kp"]),
        sweep("param-string-key", &f, "controller.type", "1", &["--param controller.type", "not a numeric key"]),
        sweep("param-integer-key", &f, "controller.tune.seed", "1.5", &["controller.tune.seed", "integer"]),
        // issue 14: per-joint keys KEY[N] and drive keys
        sweep("param-joint-range", &f, "controller.kd[3]", "1", &["--param controller.kd[3]", "1 … 2", "found 3"]),
        sweep("param-joint-name", &f, "controller.kd[knee]", "1", &["--param controller.kd[knee]", "joint1", "'knee'"]),
        sweep(
            "param-joint-not-per-joint",
            &f,
            "simulation.dt[1]",
            "1e-3",
            &["simulation.dt[1]", "not a per-joint key"],
        ),
        sweep("param-joint-unclosed", &f, "controller.kd[1", "1", &["controller.kd[1", "KEY[N]"]),
        sweep("param-drive-range", &f, "drives.gear_ratio[5]", "10", &["drives.gear_ratio[5]", "1 … 2"]),
        sweep(
            "param-drive-scale-joint",
            &f,
            "drives.coulomb_scale[1]",
            "0",
            &["drives.coulomb_scale[1]", "not a per-joint"],
        ),
        sweep("param-drive-unknown", &f, "drives.gear", "1", &["--param drives.gear", "drives.gear_ratio"]),
        sweep("grid-too-large", &f, "controller.kp", "0:1:100000,0:1:100000", &["variants", "at most"]),
        sweep("scenario-broken", &bad, "controller.kp", "1,2", &["broken.toml:6", "simulation.dt", "> 0"]),
        sweep("scenario-missing", &s(&dir.join("gone.toml")), "controller.kp", "1", &["gone.toml"]),
        case(
            "values-missing",
            &["sweep", &f, "--param", "controller.kp", "--param", "controller.kd", "--values", "1", "--out", &o],
            &["--param", "--values"],
        )
        .output(&out),
    ];
    check_all("sweep arguments", cases);
}

// ---------------------------------------------------------------------------------------
// Teach programs (playback)

/// A valid program on the planar arm; lines: joints 2, max_velocity 7, tolerance 9, the
/// first point's q 13, the second's 18, its dwell 19.
fn program(subs: &[(&str, &str)]) -> String {
    let t = "model = \"builtin:planar2\"
joints = JOINTS

[motion]
type = \"ptp\"
profile = \"quintic\"
max_velocity = VMAX
max_acceleration = 4.0
tolerance = TOL

[[points]]
name = \"a\"
q = [0.0, 0.0]
dwell = 0.1

[[points]]
name = \"b\"
q = QB
dwell = DWELL
"
    .to_string();
    let defaults = [
        ("JOINTS", "[\"joint1\", \"joint2\"]"),
        ("VMAX", "1.0"),
        ("TOL", "0.01"),
        ("QB", "[0.1, 0.2]"),
        ("DWELL", "0.1"),
    ];
    fill(t, &defaults, subs)
}

#[test]
fn bad_teach_programs() {
    let dir = tmpdir("bad-program");
    let out = dir.join("out");
    let o = s(&out);
    let f = write(&dir, "ok.toml", &program(&[]));
    let r = servolab_bounded(&["playback", &f, "--out", &s(&dir.join("ok-out"))], None, HANG_LIMIT);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let mut cases = Vec::new();
    let mut add = |name: &str, text: &str, needles: &[&str]| {
        let f = write(&dir, name, text);
        let mut n = vec![name];
        n.extend_from_slice(needles);
        cases.push(case(name, &["playback", &f, "--out", &o], &n).output(&out));
    };
    let ok = program(&[]);
    add("truncated.toml", &cut(&ok, "q = [0.1, 0.2]", 7), &[":18"]);
    add(
        "unknown-key.toml",
        &ok.replace("dwell = 0.1\n\n", "dwell = 0.1\nwait = 2\n\n"),
        &[":15", "wait", "unknown field"],
    );
    add("q-wrong-length.toml", &program(&[("QB", "[0.1, 0.2, 0.3]")]), &[":18", "q", "2", "3"]);
    add("q-nan.toml", &program(&[("QB", "[nan, 0.2]")]), &[":18", "q", "finite"]);
    add("q-string.toml", &program(&[("QB", "\"up\"")]), &[":18", "q"]);
    add("vmax-zero.toml", &program(&[("VMAX", "0.0")]), &[":7", "motion.max_velocity", "> 0"]);
    add("tolerance-negative.toml", &program(&[("TOL", "-0.01")]), &[":9", "motion.tolerance", "> 0"]);
    add("dwell-negative.toml", &program(&[("DWELL", "-1.0")]), &[":19", "dwell", "≥ 0"]);
    add("joints-unknown.toml", &program(&[("JOINTS", "[\"joint1\", \"elbow\"]")]), &[":2", "joints", "elbow"]);
    add("joints-missing-one.toml", &program(&[("JOINTS", "[\"joint1\"]")]), &[":2", "joints", "joint2"]);
    add("no-points.toml", &cut(&ok, "[[points]]", 0), &["points"]);
    add("empty.toml", "", &["model"]);
    let f = write(&dir, "model-missing.toml", &ok.replace("builtin:planar2", "nowhere.urdf"));
    cases.push(
        case("model-missing.toml", &["playback", &f, "--out", &o], &["nowhere.urdf", "No such file"]).output(&out),
    );
    let f = write_bytes(&dir, "random.toml", &random_bytes(3000, 5));
    cases.push(case("random.toml", &["playback", &f, "--out", &o], &["random.toml", "UTF-8"]).output(&out));
    let missing = s(&dir.join("absent.toml"));
    cases.push(case("missing.toml", &["playback", &missing, "--out", &o], &["absent.toml"]).output(&out));
    check_all("teach program", cases);
}

// ---------------------------------------------------------------------------------------
// Teach scripts (stdin of `servolab teach`)

#[test]
fn bad_teach_scripts() {
    let dir = tmpdir("bad-teach");
    let out = dir.join("prog.toml");
    let o = s(&out);
    let teach = |label: &str, script: &[u8], needles: &[&str]| {
        case(label, &["teach", "builtin:planar2", "--out", &o], needles).stdin(script.to_vec()).output(&out)
    };
    let cases = vec![
        teach("unknown-command", b"fly\n", &["line 1", "unknown command 'fly'"]),
        teach("joint-nan", b"j 1 = nan\n", &["line 1", "nan"]),
        teach("joint-1e400", b"step\nj 1 = 1e400\n", &["line 2", "1e400"]),
        teach("joint-out-of-range", b"j 9 = 0\n", &["line 1", "joint 9", "1 to 2"]),
        teach("step-huge", b"step tool 1e400\n", &["line 1", "1e400"]),
        teach("tolerance-negative", b"tolerance -1\n", &["line 1", "tolerance"]),
        teach("vmax-zero", b"vmax 0\n", &["line 1", "vmax"]),
        teach("record-negative-dwell", b"r a dwell=-1\n", &["line 1", "dwell", "≥ 0"]),
        teach("binary", &random_bytes(500, 9).into_iter().filter(|&b| b != b'\n').collect::<Vec<_>>(), &["line 1"]),
        teach("long-line", &[b"j 1 = ".as_slice(), &[b'9'; 1 << 20], b"\n"].concat(), &["line 1"]),
        case("start-nan", &["teach", "builtin:planar2", "--out", &o, "--start", "nan,0"], &["--start", "'nan'"])
            .stdin(b"r\n".to_vec())
            .output(&out),
        case("start-short", &["teach", "builtin:planar2", "--out", &o, "--start", "0"], &["start", "expected 2"])
            .stdin(b"r\n".to_vec())
            .output(&out),
    ];
    check_all("teach script", cases);
}

// ---------------------------------------------------------------------------------------
// dynamics JSON lines

#[test]
fn bad_dynamics_input() {
    let dir = tmpdir("bad-dynamics");
    let out = dir.join("out.jsonl");
    let o = s(&out);
    let mut cases = Vec::new();
    let mut add = |name: &str, bytes: &[u8], needles: &[&str]| {
        let f = write_bytes(&dir, name, bytes);
        let mut n = vec![name];
        n.extend_from_slice(needles);
        cases.push(case(name, &["dynamics", "builtin:planar2", "--input", &f, "--output", &o], &n).output(&out));
    };
    let good = b"{\"q\":[0,0],\"qd\":[0,0],\"qdd\":[0,0]}\n";
    add("truncated.jsonl", &[good.as_slice(), b"{\"q\":[0,0],\"qd\":[0,"].concat(), &[":2", "JSON"]);
    add("q-short.jsonl", b"{\"q\":[0]}\n", &[":1", "q", "expected 2", "found 1"]);
    add("qd-long.jsonl", b"{\"q\":[0,0],\"qd\":[0,0,0]}\n", &[":1", "qd", "expected 2", "found 3"]);
    add("nan.jsonl", b"{\"q\":[NaN,0]}\n", &[":1", "JSON"]);
    add("huge.jsonl", b"{\"q\":[1e400,0]}\n", &[":1"]);
    add("null.jsonl", b"{\"q\":[0,0],\"qdd\":[null,0]}\n", &[":1", "qdd[0]", "finite"]);
    add("q-string.jsonl", b"{\"q\":\"zero\"}\n", &[":1", "q", "list of 2 numbers"]);
    add("array-line.jsonl", b"[0,0]\n", &[":1", "JSON object", "a list"]);
    add("no-q.jsonl", b"{\"qd\":[0,0]}\n", &[":1", "q", "missing"]);
    add("deep.jsonl", format!("{{\"q\":{}{}}}\n", "[".repeat(100_000), "]".repeat(100_000)).as_bytes(), &[":1"]);
    add("random.jsonl", &random_bytes(2000, 13), &[]);
    add("utf16.jsonl", &utf16_with_bom("{\"q\":[0,0]}\n"), &[]);
    add("nul.jsonl", b"{\"q\":[0,0]}\0\n", &[":1", "JSON"]);
    let missing = s(&dir.join("absent.jsonl"));
    cases.push(
        case("missing.jsonl", &["dynamics", "builtin:planar2", "--input", &missing, "--output", &o], &["absent.jsonl"])
            .output(&out),
    );
    let d = s(&dir);
    cases.push(
        case("directory", &["dynamics", "builtin:planar2", "--input", &d, "--output", &o], &["bad-dynamics"])
            .output(&out),
    );
    check_all("dynamics JSON lines", cases);
}

// ---------------------------------------------------------------------------------------
// Command-line arguments

#[test]
fn bad_arguments() {
    let p = "builtin:puma560";
    let tune = |label: &str, extra: &[&str], needles: &[&str]| {
        let mut a = vec!["tune", p, "--joint", "2"];
        a.extend_from_slice(extra);
        case(label, &a, needles)
    };
    let cases = vec![
        case("ik-target-nan", &["ik", p, "--target", "nan,0,0"], &["--target", "'nan'"]),
        case("ik-target-1e400", &["ik", p, "--target", "1e400,0,0"], &["--target", "'1e400'"]),
        case("ik-target-two", &["ik", p, "--target", "0.3,0.1"], &["--target", "found 2"]),
        case("ik-target-empty", &["ik", p, "--target", ""], &["--target", "found 0"]),
        case("ik-target-word", &["ik", p, "--target", "up,0,0"], &["--target", "'up'"]),
        case("ik-seed-short", &["ik", p, "--target", "0.4,0.1,0.3", "--seed", "0,0"], &["seed", "6"]),
        case("ik-seed-inf", &["ik", p, "--target", "0.4,0.1,0.3", "--seed", "inf,0,0,0,0,0"], &["--seed", "'inf'"]),
        case(
            "ik-seed-outside",
            &["ik", p, "--target", "0.4,0.1,0.3", "--seed", "100,0,0,0,0,0"],
            &["joint1", "limits"],
        ),
        tune("tune-omega-1e150", &["--omega", "1e150"], &["--omega", "1e150"]),
        tune("tune-omega-inf", &["--omega", "inf"], &["--omega", "finite"]),
        tune("tune-omega-negative", &["--omega", "-10"], &["--omega", "> 0"]),
        tune("tune-omega-word", &["--omega", "fast"], &["--omega", "'fast'"]),
        tune("tune-zeta-nan", &["--omega", "10", "--zeta", "nan"], &["--zeta"]),
        tune("tune-samples-zero", &["--omega", "10", "--samples", "0"], &["--samples", "found 0"]),
        tune("tune-samples-huge", &["--omega", "10", "--samples", "100000000000"], &["--samples", "at most"]),
        tune("tune-seed-negative", &["--omega", "10", "--seed", "-1"], &["--seed", "'-1'"]),
        tune("tune-seed-huge", &["--omega", "10", "--seed", "99999999999999999999999"], &["--seed"]),
        tune("tune-inertia-at", &["--omega", "10", "--inertia-at", "q=nan,0,0,0,0,0"], &["--inertia-at"]),
        tune("tune-step-zero", &["--omega", "10", "--step", "0"], &["--step"]),
        case("tune-no-omega", &["tune", p, "--joint", "2"], &["--omega"]),
        case("joints-samples-zero", &["joints", p, "--samples", "0"], &["--samples", "found 0"]),
        case("model-gravity-nan", &["model", p, "--gravity", "nan,0,0"], &["--gravity", "'nan'"]),
        case("model-gravity-two", &["model", p, "--gravity", "0,-9.81"], &["--gravity", "three numbers"]),
        case("unknown-command", &["simulate", p], &["'simulate'"]),
        case("unknown-flag", &["model", p, "--colour"], &["--colour"]),
        case("builtin-unknown", &["model", "builtin:r2d2"], &["r2d2", "puma560"]),
    ];
    check_all("arguments", cases);
}

// ---------------------------------------------------------------------------------------
// Issue 19: guards every path goes through (run, compare, playback, bench), each a hang,
// a panic or a wrong word on the code before

/// A two-joint URDF whose D_11 = (sin q2)² is exactly 0 at q2 = 0 (a point mass on joint
/// 1's axis), with no drives (torque sources).
const TILT: &str = r#"<robot name="tilt">
  <link name="base"/>
  <link name="arm"/>
  <link name="tip"><inertial><origin xyz="0 0 1"/><mass value="1"/>
    <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="joint1" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="10"/></joint>
  <joint name="joint2" type="revolute"><parent link="arm"/><child link="tip"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="100" velocity="10"/></joint>
</robot>
"#;

#[test]
fn issue19_guards_on_every_path() {
    let d = tmpdir("bad-issue19");
    let single = std::fs::read_to_string(common::example("single-joint.toml"))
        .unwrap()
        .replace("model = \"one-joint.toml\"", &format!("model = {:?}", common::example("one-joint.toml")));
    let rate = |r: &str| {
        single
            .replace("control_rate = \"continuous\"", &format!("control_rate = {r}"))
            .replace("record_rate = 1000.0", "record_rate = 10")
    };
    let one_joint = std::fs::read_to_string(common::example("one-joint.toml")).unwrap();
    write(&d, "stiff-joint.toml", &one_joint.replacen("resistance = ", "inductance = 1e-9\nresistance = ", 1));
    let stiff = |integrator: &str| {
        single
            .replace("model = ", "model = \"stiff-joint.toml\"\n# ")
            .replace("integrator = \"rk4\"", &format!("integrator = \"{integrator}\""))
            .replace("duration = 1.0", "duration = 0.3")
    };
    let program = std::fs::read_to_string(common::repo("examples/programs/puma-pick-place.toml")).unwrap();
    let prog = |from: &str, to: &str| {
        assert!(program.contains(from));
        program.replacen(from, to, 1)
    };
    write(&d, "tilt.urdf", TILT);
    let ct = write(
        &d,
        "ct.toml",
        "model = \"tilt.urdf\"\n[simulation]\nduration = 1.0\n[initial]\nq = [0.0, 0.5]\n[controller]\n\
         type = \"computed-torque\"\nkp = 100.0\nkd = 20.0\n[reference]\ntarget = [0.1, 0.6]\n",
    );
    let tilt_program = write(
        &d,
        "tilt-program.toml",
        "model = \"tilt.urdf\"\nframe = \"tip\"\njoints = [\"joint1\", \"joint2\"]\n[motion]\ntype = \"ptp\"\n\
         profile = \"quintic\"\nmax_velocity = 1.0\nmax_acceleration = 4.0\n[[points]]\nname = \"up\"\n\
         q = [0.0, 0.0]\n[[points]]\nname = \"out\"\nq = [0.5, 0.5]\n",
    );
    let tracking = common::repo("examples/tracking.toml");
    let out = d.join("out");
    let o = s(&out);
    let files = [
        ("control-rate-1e10.toml", rate("1e10")),
        ("control-rate-1e300.toml", rate("1e300")),
        ("stiff-dopri.toml", stiff("dormand-prince45")),
        ("stiff-rk4.toml", stiff("rk4")),
        ("stiff-euler.toml", stiff("semi-implicit-euler")),
        ("dwell-1e5.toml", prog("dwell = 0.5\n", "dwell = 100000\n")),
        ("vmax-1e-300.toml", prog("max_velocity = 1.0\n", "max_velocity = 1e-300\n")),
        ("duration-1e300.toml", prog("dwell = 0.6\n", "dwell = 0.6\nduration = 1e300\n")),
        ("duration-1e-300.toml", single.replace("duration = 1.0", "duration = 1e-300")),
    ];
    let p: Vec<String> = files.iter().map(|(name, text)| write(&d, name, text)).collect();
    let mut cases = vec![
        case(
            "control-rate-1e10",
            &["run", &p[0], "--out", &o],
            &["control-rate-1e10.toml:16", "simulation.control_rate"],
        ),
        case("control-rate-1e300", &["run", &p[1], "--out", &o], &["control-rate-1e300.toml:16", "control_rate"]),
        case("stiff-dopri", &["run", &p[2], "--out", &o], &["stiff-dopri.toml", "drives.inductance[1]", "L_a/R_a"]),
        case("stiff-rk4", &["run", &p[3], "--out", &o], &["drives.inductance[1]", "dt > 2 τ_e"]),
        case("stiff-euler", &["run", &p[4], "--out", &o], &["drives.inductance[1]"]),
        case("playback-dwell-1e5", &["playback", &p[5], "--out", &o], &["dwell-1e5.toml", "program: simulation."]),
        case("playback-vmax-1e-300", &["playback", &p[6], "--out", &o], &["vmax-1e-300.toml", "program: simulation."]),
        case("playback-duration-1e300", &["playback", &p[7], "--out", &o], &["program: simulation."]),
        case(
            "playback-d11-zero-at-the-first-point",
            &["playback", &tilt_program, "--scenario", &ct, "--out", &o],
            &["point 'up'", "joint 1"],
        ),
        case(
            "compare-speeds-1e-4",
            &["compare", &tracking, "--speeds", "0.0001", "--out", &o],
            &["--speeds", "at most"],
        ),
        case(
            "compare-speeds-1e-300",
            &["compare", &tracking, "--speeds", "1e-300", "--out", &o],
            &["--speeds 1e-300", "at most"],
        ),
        // Rust prints 1e-300 as 302 characters; the message says 1e-300
        case("duration-1e-300-in-words", &["run", &p[8], "--out", &o], &["simulation.dt", "duration = 1e-300 s"]),
        case("bench-batches-max", &["bench", "builtin:planar2", "--batches", "18446744073709551615"], &["--batches"]),
        case("bench-batches-1e9", &["bench", "builtin:planar2", "--batches", "1000000000"], &["--batches", "1000"]),
        case("bench-batches-1e6", &["bench", "builtin:planar2", "--batches", "1000000"], &["--batches", "1000"]),
        case("bench-batches-zero", &["bench", "builtin:planar2", "--batches", "0"], &["--batches", "found 0"]),
        case(
            "tune-move-time-1e-300",
            &[
                "tune",
                "builtin:puma560",
                "--joint",
                "2",
                "--omega",
                "40",
                "--move-to",
                "0,0.5,-1,0,0,0",
                "--move-time",
                "1e-300",
            ],
            &["--move-time", "1e-300"],
        ),
        case(
            "tune-move-to-outside-the-limits",
            &["tune", "builtin:puma560", "--joint", "2", "--omega", "40", "--move-to", "0,4,-1,0,0,0"],
            &["--move-to", "joint 2", "limits"],
        ),
    ];
    for c in &mut cases {
        c.outputs.push(out.clone());
    }
    // an output directory that cannot be: a path through a regular file, refused before a
    // 2e4 s run (2e8 RK4 steps, minutes) — the old code ran it first, then failed to write
    let blocker = write(&d, "blocker", "a file, not a directory\n");
    let long = write(
        &d,
        "long.toml",
        &single.replace("duration = 1.0", "duration = 20000.0").replace("record_rate = 1000.0", "record_rate = 1.0"),
    );
    cases.push(case(
        "out-through-a-file",
        &["run", &long, "--out", &format!("{blocker}/run")],
        &["blocker", "directory"],
    ));
    cases.push(case("out-is-a-file", &["run", &long, "--out", &blocker], &["blocker"]));
    check_all("issue 19", cases);
    let _ = std::fs::remove_dir_all(&d);
}

/// `sweep` and `compare` exited 101 (rayon's global pool panicked) when the pool could not
/// start: `RAYON_NUM_THREADS` far above what `ulimit -v` leaves room for (each thread's stack
/// is mapped). Now fewer threads start, or none, and the study runs (exit 0). Each command
/// runs four times: with 256 threads on 2 cores, about one compare in six aborted (a new
/// thread found no room for its signal stack beside the stacks and malloc arenas); the pool
/// now starts at most 8 threads per core.
#[test]
fn issue19_a_thread_pool_that_cannot_start_is_no_panic() {
    let d = tmpdir("bad-issue19-pool");
    let bin = env!("CARGO_BIN_EXE_servolab");
    let scenario = common::example("single-joint.toml");
    let tracking = common::repo("examples/tracking.toml");
    for (what, args) in [
        (
            "sweep",
            format!("sweep '{scenario}' --param controller.tune.zeta --values 0.5,1 --out '{}'", s(&d.join("s"))),
        ),
        ("compare", format!("compare '{tracking}' --controllers pid --speeds 2 --out '{}'", s(&d.join("c")))),
    ]
    .iter()
    .flat_map(|c| std::iter::repeat_n(c.clone(), 4))
    {
        // 2000 threads of 2 MiB stacks need 4 GB of address space; 1.5 GB is left
        let mut child = std::process::Command::new("sh")
            .arg("-c")
            .arg(format!("ulimit -v 1500000 && RAYON_NUM_THREADS=2000 exec '{bin}' {args}"))
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let start = Instant::now();
        let status = loop {
            if let Some(st) = child.try_wait().unwrap() {
                break st;
            }
            if start.elapsed() > Duration::from_secs(120) {
                let _ = child.kill();
                panic!("hang: {what}");
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        let mut err = String::new();
        std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut err).unwrap();
        assert_eq!(status.code(), Some(0), "{what}: {err}");
        assert!(!err.contains("panicked") && !err.contains("ThreadPoolBuildError"), "{what}: {err}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

// ---------------------------------------------------------------------------------------
// Input limits (issue 19, bug 5, and the `dynamics` reader's weak spots)

/// Files that cannot be a model are refused unread: a FIFO (it blocked forever), a device
/// (`/dev/zero` filled memory at 1 GB/s), a file over the 256 MB cap (a sparse file: no disk
/// used; it was read whole). Every reader goes through one function: models, scenarios,
/// drives files, programs, `dynamics` states.
#[cfg(unix)]
#[test]
fn issue19_non_regular_and_oversized_files_are_refused_unread() {
    let dir = tmpdir("issue19-limits");
    let fifo = dir.join("pipe.urdf");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status().is_ok_and(|s| s.success());
    assert!(made, "mkfifo");
    let big = dir.join("big.urdf");
    std::fs::File::create(&big).unwrap().set_len(300_000_000).unwrap();
    let big_toml = dir.join("big.toml");
    std::fs::File::create(&big_toml).unwrap().set_len(300_000_000).unwrap();
    let (f, b, bt) = (s(&fifo), s(&big), s(&big_toml));
    let out = dir.join("out");
    let o = s(&out);
    let cases = vec![
        case("fifo-model", &["model", &f], &["pipe.urdf", "expected a regular file", "FIFO"]),
        case(
            "dev-zero-urdf-in-drives",
            &["model", "builtin:planar2", "--drives", "/dev/zero"],
            &["/dev/zero", "character device"],
        ),
        case("dev-urandom-scenario", &["run", "/dev/urandom"], &["/dev/urandom", "character device"]).output(&out),
        case("fifo-scenario", &["run", &f, "--out", &o], &["pipe.urdf", "FIFO"]).output(&out),
        case("fifo-sweep", &["sweep", &f, "--param", "controller.kp", "--values", "1"], &["pipe.urdf", "FIFO"]),
        case("fifo-program", &["playback", &f], &["pipe.urdf", "FIFO"]),
        case("fifo-states", &["dynamics", "builtin:planar2", "--input", &f, "--output", &o], &["pipe.urdf", "FIFO"])
            .output(&out),
        case(
            "dev-zero-states",
            &["dynamics", "builtin:planar2", "--input", "/dev/zero"],
            &["/dev/zero", "character device"],
        ),
        case("sparse-urdf", &["model", &b], &["big.urdf", "300000000 bytes", "256 MB"]),
        case("sparse-dh", &["model", &bt], &["big.toml", "300000000 bytes", "256 MB"]),
        case("sparse-scenario", &["run", &bt, "--out", &o], &["big.toml", "256 MB"]).output(&out),
    ];
    check_all("input limits", cases);
}

/// The `dynamics` reader: an unknown key (`"qdot"` silently meant q̇ = 0), a repeated key (the
/// last was taken), a result that overflows (it was written as `null`, exit 0), a line without
/// end from a pipe.
#[test]
fn issue19_dynamics_unknown_repeated_keys_and_overflow() {
    let dir = tmpdir("issue19-dynamics");
    let out = dir.join("out.jsonl");
    let o = s(&out);
    let mut cases = Vec::new();
    let mut add = |name: &str, bytes: &[u8], needles: &[&str]| {
        let f = write_bytes(&dir, name, bytes);
        let mut n = vec![name];
        n.extend_from_slice(needles);
        cases.push(case(name, &["dynamics", "builtin:planar2", "--input", &f, "--output", &o], &n).output(&out));
    };
    let good = b"{\"q\":[0,0]}\n";
    add("qdot.jsonl", &[good.as_slice(), b"{\"q\":[0,0],\"qdot\":[1,1]}\n"].concat(), &[":2", "qdot", "unknown key"]);
    add("twice.jsonl", b"{\"q\":[0,0],\"qd\":[1,1],\"qd\":[0,0]}\n", &[":1", "qd", "twice"]);
    add("overflow.jsonl", b"{\"q\":[0,0],\"qd\":[1e200,1e200]}\n", &[":1", "overflowed", "too large"]);
    cases.push(
        case("endless-stdin", &["dynamics", "builtin:planar2", "--input", "-"], &["<stdin>:1", "16 MB"])
            .stdin(vec![b' '; 16_000_001]),
    );
    check_all("dynamics reader", cases);
}

/// A UTF-8 byte-order mark (Windows editors write one) is read past, in every format.
#[test]
fn issue19_a_utf8_byte_order_mark_is_accepted() {
    let dir = tmpdir("issue19-bom");
    let bom = |t: &str| [b"\xef\xbb\xbf".as_slice(), t.as_bytes()].concat();
    let states = write_bytes(&dir, "s.jsonl", &bom("{\"q\":[0,0]}\n"));
    let out = common::servolab_bounded(&["dynamics", "builtin:planar2", "--input", &states], None, HANG_LIMIT);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("{\"tau\":[29.43,9.81]"));
    let urdf = write_bytes(&dir, "arm.urdf", &bom(&arm(&[])));
    let out = common::servolab_bounded(&["model", &urdf], None, HANG_LIMIT);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let dh = write_bytes(&dir, "arm.toml", &bom(&dh(&[])));
    let out = common::servolab_bounded(&["model", &dh], None, HANG_LIMIT);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

/// A negative number where a count or an index is expected is a bad value of that flag, not
/// an unknown argument with clap's tip "to pass '-2' as a value, use '-- -2'" (which no
/// servolab command reads).
#[test]
fn issue19_negative_values_are_named_without_a_wrong_tip() {
    for (args, needles) in [
        (vec!["tune", "builtin:puma560", "--joint", "-2", "--omega", "10"], vec!["--joint", "found -2"]),
        (vec!["bench", "builtin:planar2", "--batches", "-1"], vec!["--batches", "'-1'"]),
        (vec!["model", "builtin:planar2", "--colour"], vec!["--colour"]),
    ] {
        let out = servolab_bounded(&args, None, HANG_LIMIT);
        assert_bad_input(&out, &needles);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!err.contains("use '--"), "{args:?}: {err}");
    }
}

/// A link of 1e16 kg gave a wrong D(q) with no word (the sums of the CRBA lose the light
/// links' digits); masses and tensor entries past 10⁶ are refused, naming the link and line.
#[test]
fn issue19_masses_past_the_range_are_refused_naming_the_link() {
    let dir = tmpdir("issue19-mass");
    let cases = vec![
        case(
            "mass-1e16.urdf",
            &["model", &write(&dir, "mass-1e16.urdf", &arm(&[("MASS", "1e16")]))],
            &["mass-1e16.urdf:8", "link 'l2' <inertial><mass value>", "at most 1e6 kg", "1e16"],
        ),
        case(
            "inertia-1e12.urdf",
            &[
                "model",
                &write(
                    &dir,
                    "inertia-1e12.urdf",
                    &arm(&[("INERTIA", r#"ixx="1e12" ixy="0" ixz="0" iyy="1e12" iyz="0" izz="1e12""#)]),
                ),
            ],
            &["inertia-1e12.urdf:", "link 'l2'", "at most 1e6 kg·m²"],
        ),
        case(
            "mass-1e16.toml",
            &["model", &write(&dir, "mass-1e16.toml", &dh(&[("MASS", "1e16")]))],
            &["mass-1e16.toml:", "mass", "at most 1e6 kg"],
        ),
    ];
    check_all("mass range", cases);
}

/// A sweep's error names the lines of the scenario as written: setting `controller.ki`, which
/// the file does not have, inserts a line, and the errors pointed one line past the truth
/// ("line 24: controller.ki", "the table at line 28" for a table on line 27).
#[test]
fn issue19_sweep_errors_name_the_original_lines() {
    let s = common::example("puma-pd-step.toml");
    let text = std::fs::read_to_string(&s).unwrap();
    let table = text.lines().position(|l| l.starts_with("[controller.tune]")).unwrap() + 1;
    let dir = tmpdir("issue19-sweep-lines");
    let o = s_(&dir.join("out"));
    let out =
        servolab_bounded(&["sweep", &s, "--param", "controller.ki", "--values", "-1", "--out", &o], None, HANG_LIMIT);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(&format!("(the table at line {table})")), "{err}");
    assert!(err.contains("controller.ki: expected either gains") && err.contains("(a value the sweep set)"), "{err}");
}

fn s_(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}
