//! `servolab teach`: a scripted session and the file it writes, autosave (a session killed
//! after its records keeps them), failed lines (exit 2, earlier points kept), an existing
//! file continued or — when invalid — refused and left untouched, and playback of a taught
//! program.

mod common;
use common::{assert_bad_input, json_of, servolab, tmpdir, write};

use servolab::kinematics::frame_pose;
use servolab::program::{load_program, Program};
use servolab::spatial::{rot_rpy, Vec3};
use servolab::{Data, Model};
use std::io::Write;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The Puma's nominal configuration: Corke's `qn` = (0, π/4, π, 0, π/4, 0), joint 3 as −π,
/// the same angle within the model's range.
const QN: &str = "0,0.7853981633974483,-3.141592653589793,0,0.7853981633974483,0";

/// Runs `servolab teach ARGS…` with `script` on stdin (a pipe: scripted mode).
fn teach(args: &[&str], script: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .arg("teach")
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    // it may exit before reading (bad arguments): a closed pipe is fine
    let _ = child.stdin.take().unwrap().write_all(script.as_bytes());
    child.wait_with_output().expect("finishes")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn load(path: &Path) -> (Program, Model) {
    load_program(path, None).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn names(p: &Program) -> Vec<&str> {
    p.points.iter().map(|x| x.name.as_str()).collect()
}

/// Every point's recorded tool pose is FK of its q: position to 1e-12 m, rotation to 1e-12.
fn assert_tool_poses_are_fk(program: &Program, model: &Model) {
    let frame = model.frame_index(&program.frame).unwrap();
    let mut data = Data::new(model);
    for p in &program.points {
        let pose = frame_pose(model, &mut data, &p.q, frame);
        let t = p.tool.unwrap_or_else(|| panic!("point '{}' has no tool pose", p.name));
        assert!((Vec3::new(t[0], t[1], t[2]) - pose.trans).norm() < 1e-12, "point '{}'", p.name);
        assert!((rot_rpy(t[3], t[4], t[5]) - pose.rot).norm() < 1e-12, "point '{}'", p.name);
    }
}

#[test]
fn a_scripted_session_writes_the_program_it_taught() {
    let dir = tmpdir("teach-session");
    let out = dir.join("pick.toml");
    let script = "\
# a pick on the Puma: jog the joints, then the tool
j 2 +
j 3 -
x+
r home dwell=0.5
z-
z-
r approach
z-
r pick dwell=0.5 speed=0.5
y+
r junk
u
show
s
q
r after_quit
";
    let o = teach(&["builtin:puma560", "--out", out.to_str().unwrap(), "--start", QN], script);
    assert!(o.status.success(), "exit {:?}: {}", o.status.code(), text(&o.stderr));
    assert_eq!(text(&o.stderr), "");
    let stdout = text(&o.stdout);
    assert!(stdout.contains("recorded point 3 'pick', dwell 0.5 s, speed 0.5"), "{stdout}");
    assert!(stdout.contains("removed point 'junk' (3 points left)"), "{stdout}");
    assert!(stdout.contains("saved 3 points to"), "{stdout}");
    assert!(!stdout.contains("teach>"), "no prompt on a pipe: {stdout}");

    let (program, model) = load(&out);
    assert_eq!(program.model, "builtin:puma560");
    assert_eq!(program.frame, "link6");
    assert_eq!(names(&program), ["home", "approach", "pick"]);
    let [home, approach, pick] = &program.points[..] else { unreachable!() };
    assert_eq!((home.dwell, approach.dwell, pick.dwell, pick.speed), (0.5, 0.0, 0.5, 0.5));
    assert_tool_poses_are_fk(&program, &model);
    // the cartesian jogs: approach is 2 cm below home, pick 1 cm below approach, same orientation
    let (h, a, p) = (home.tool.unwrap(), approach.tool.unwrap(), pick.tool.unwrap());
    let d = |u: [f64; 6], v: [f64; 6]| [v[0] - u[0], v[1] - u[1], v[2] - u[2]];
    for (got, want) in [(d(h, a), [0.0, 0.0, -0.02]), (d(a, p), [0.0, 0.0, -0.01])] {
        assert!(got.iter().zip(want).all(|(g, w)| (g - w).abs() < 1e-9), "{got:?} vs {want:?}");
    }
    let (rh, rp) = (rot_rpy(h[3], h[4], h[5]), rot_rpy(p[3], p[4], p[5]));
    assert!((rh - rp).norm() < 1e-9);
    // home: joint 2 up and joint 3 down a step from the start, then 1 cm in x
    let mut q: Vec<f64> = QN.split(',').map(|x| x.parse().unwrap()).collect();
    let mut data = Data::new(&model);
    q[1] += 0.05;
    q[2] -= 0.05;
    let before = frame_pose(&model, &mut data, &q, model.frame_index("link6").unwrap());
    assert!((Vec3::new(h[0], h[1], h[2]) - before.trans - Vec3::new(0.01, 0.0, 0.0)).norm() < 1e-9);
}

#[test]
fn every_record_is_saved_at_once() {
    // a session that dies after two records (no `s`, no EOF) still has both in the file
    let dir = tmpdir("teach-autosave");
    let out = dir.join("auto.toml");
    let mut child = Command::new(env!("CARGO_BIN_EXE_servolab"))
        .args(["teach", "builtin:puma560", "--out", out.to_str().unwrap(), "--start", QN])
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    stdin.write_all(b"r first dwell=1\nj 1 +\nr second\n").unwrap();
    stdin.flush().unwrap();
    let t0 = Instant::now();
    let saved = loop {
        if let Ok(s) = std::fs::read_to_string(&out) {
            if s.matches("[[points]]").count() == 2 {
                break true;
            }
        }
        if t0.elapsed() > Duration::from_secs(30) {
            break false;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    child.kill().unwrap();
    let _ = child.wait();
    drop(stdin);
    assert!(saved, "the two points were not saved while the session ran");
    let (program, model) = load(&out);
    assert_eq!(names(&program), ["first", "second"]);
    assert_eq!(program.points[0].dwell, 1.0);
    assert_tool_poses_are_fk(&program, &model);
    // no temporary file is left next to it
    let files: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(files, ["auto.toml"]);

    // and a script that ends without `s` or `q` saves too
    let out2 = dir.join("eof.toml");
    let o = teach(&["builtin:puma560", "--out", out2.to_str().unwrap(), "--start", QN], "r a\nj 1 +\nr b");
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(names(&load(&out2).0), ["a", "b"]);
}

#[test]
fn a_failed_line_exits_2_and_keeps_the_points() {
    let dir = tmpdir("teach-fail");
    let out = dir.join("f.toml");
    let script = "r a\nj 1 +\nfly away\nr b\nj 9 +\nr a\n";
    let o = teach(&["builtin:puma560", "--out", out.to_str().unwrap(), "--start", QN], script);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(lines.len(), 4, "{err}");
    assert!(lines[0].starts_with("teach: line 3: unknown command 'fly'"), "{err}");
    assert!(lines[1].starts_with("teach: line 5: joint 9: expected a joint number 1 to 6"), "{err}");
    assert!(lines[2].starts_with("teach: line 6: a point named 'a' exists already"), "{err}");
    assert!(lines[3].starts_with("error: 3 of 6 command lines failed") && lines[3].contains("2 points"), "{err}");
    assert!(!err.contains("panicked"));
    // the lines after a failure ran; the file has both points
    assert_eq!(names(&load(&out).0), ["a", "b"]);
}

#[test]
fn an_invalid_existing_program_is_refused_and_left_untouched() {
    let dir = tmpdir("teach-invalid");
    for (name, body, needles) in [
        ("bad-q.toml", "model = \"builtin:puma560\"\n\n[[points]]\nq = [0.0, 1.0]\n", &["bad-q.toml:4", "q"][..]),
        ("not-toml.toml", "this is not a program\n", &["not-toml.toml"][..]),
        (
            "wrong-robot.toml",
            "model = \"builtin:planar2\"\njoints = [\"joint1\", \"joint2\"]\n\n[[points]]\nq = [0.0, 0.0]\n",
            &["wrong-robot.toml", "joint"][..],
        ),
    ] {
        let path = write(&dir, name, body);
        let o = teach(&["builtin:puma560", "--out", &path, "--start", QN], "r a\ns\n");
        assert_bad_input(&o, needles);
        assert_eq!(std::fs::read_to_string(&path).unwrap(), body, "{name} was changed");
    }
}

#[test]
fn an_existing_program_is_continued_from_its_last_point() {
    let dir = tmpdir("teach-continue");
    let out = dir.join("c.toml");
    let o = teach(&["builtin:puma560", "--out", out.to_str().unwrap(), "--start", QN], "r a\nj 2 +\nr b\nvmax 0.5\n");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let o = teach(&["builtin:puma560", "--out", out.to_str().unwrap()], "j 1 -\nr c\ng b\nr d dwell=1\n");
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).starts_with(&format!("continuing {}: 2 points, the last 'b'", out.display())));
    let (program, _) = load(&out);
    assert_eq!(names(&program), ["a", "b", "c", "d"]);
    assert_eq!(program.motion.max_velocity, vec![0.5; 6]);
    // it started at b: c is b with joint 1 a step down
    let (b, c) = (&program.points[1].q, &program.points[2].q);
    assert!((c[0] - (b[0] - 0.05)).abs() < 1e-12 && c[1..] == b[1..]);
    assert_eq!(&program.points[3].q, b);
    // a different tool frame is refused
    let before = std::fs::read_to_string(&out).unwrap();
    let o = teach(&["builtin:puma560", "--out", out.to_str().unwrap(), "--frame", "link3"], "r e\n");
    assert_bad_input(&o, &["--frame link3", "taught with frame 'link6'"]);
    assert_eq!(std::fs::read_to_string(&out).unwrap(), before);
}

#[test]
fn a_model_file_is_named_relative_to_the_program() {
    let dir = tmpdir("teach-relative");
    std::fs::create_dir_all(dir.join("models")).unwrap();
    std::fs::create_dir_all(dir.join("programs")).unwrap();
    let model = write(&dir.join("models"), "arm.toml", servolab::model::builtin::source("planar3").unwrap());
    let out = dir.join("programs").join("p.toml");
    let o = teach(&[&model, "--out", out.to_str().unwrap(), "--start", "0.3,0.5,0.5"], "r a\nj 1 +\nr b\n");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (program, m) = load(&out);
    assert_eq!(program.model, "../models/arm.toml");
    assert_eq!(m.nv(), 3);
    assert_tool_poses_are_fk(&program, &m);
}

#[test]
fn bad_arguments_are_refused_before_anything_is_written() {
    let dir = tmpdir("teach-args");
    let out = dir.join("x.toml");
    let o = out.to_str().unwrap();
    assert_bad_input(&teach(&["builtin:puma560", "--out", o, "--start", "0,0"], "r\n"), &["start", "expected 6"]);
    assert_bad_input(&teach(&["builtin:puma560", "--out", o, "--start", "9,0,0,0,0,0"], "r\n"), &["joint1", "limits"]);
    assert_bad_input(&teach(&["builtin:puma560", "--out", o, "--start", "a,0"], "r\n"), &["--start"]);
    assert_bad_input(&teach(&["builtin:puma560", "--out", o, "--frame", "hand"], "r\n"), &["--frame", "hand"]);
    assert_bad_input(&teach(&["builtin:nope", "--out", o], "r\n"), &["nope"]);
    let missing = dir.join("no-such-dir").join("x.toml");
    assert_bad_input(&teach(&["builtin:puma560", "--out", missing.to_str().unwrap()], "r\n"), &["does not exist"]);
    assert_bad_input(&teach(&["builtin:puma560", "--out", dir.to_str().unwrap()], "r\n"), &["is a directory"]);
    assert!(!out.exists());
}

#[test]
fn a_session_without_points_writes_no_file() {
    let dir = tmpdir("teach-empty");
    let out = dir.join("e.toml");
    let o = teach(&["builtin:puma560", "--out", out.to_str().unwrap(), "--start", QN], "j 1 +\nshow\nq\n");
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("no points recorded"), "{}", text(&o.stdout));
    assert!(!out.exists());
    // undoing every point removes the file: an empty program is not a program
    // (a script's lines read ahead are saved once, after them: here nothing was ever written)
    let o = teach(&["builtin:puma560", "--out", out.to_str().unwrap(), "--start", QN], "r a\nu\n");
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("no points recorded"), "{}", text(&o.stdout));
    assert!(!out.exists());
    // a program written, then continued and emptied: the file goes
    let o = teach(&["builtin:puma560", "--out", out.to_str().unwrap(), "--start", QN], "r a\n");
    assert!(o.status.success() && out.exists(), "{}", text(&o.stderr));
    let o = teach(&["builtin:puma560", "--out", out.to_str().unwrap()], "u\n");
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("no points left: removed"), "{}", text(&o.stdout));
    assert!(!out.exists());
}

#[test]
fn a_taught_program_plays_back_reaching_every_point() {
    let dir = tmpdir("teach-playback");
    let out = dir.join("pp.toml");
    let script = "\
tolerance 0.01
r start dwell=0.5
j 2 +
z-
r down dwell=1
x+
r over dwell=1
";
    let o = teach(&["builtin:puma560", "--out", out.to_str().unwrap(), "--start", QN], script);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let res = dir.join("res");
    let v = json_of(&servolab(&["playback", out.to_str().unwrap(), "--json", "--out", res.to_str().unwrap()]));
    let points = v.as_array().expect("a list");
    let got: Vec<&str> = points.iter().map(|p| p["name"].as_str().unwrap()).collect();
    assert_eq!(got, ["start", "down", "over"]);
    for p in points {
        for key in ["arrival", "joint_error", "tool_error", "peak_voltage"] {
            assert!(p.get(key).is_some(), "{key} missing in {p}");
        }
        assert_eq!(p["reached"], true, "{p}");
        assert!(p["joint_error"].as_f64().unwrap() <= 0.01, "{p}");
    }
}
