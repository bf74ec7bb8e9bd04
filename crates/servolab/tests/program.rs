//! Program files: parsing against a model, errors that name the point and key, the
//! round trip through `to_toml`, and the schedule's timing against the closed forms.

use servolab::model::builtin;
use servolab::program::{parse_program, MotionKind, Point, Program};
use servolab::trajectory::Profile;
use servolab::Model;

fn puma() -> Model {
    builtin::load("puma560").unwrap()
}

const HEADER: &str = r#"model = "builtin:puma560"
joints = ["joint1", "joint2", "joint3", "joint4", "joint5", "joint6"]

[motion]
type = "ptp"
profile = "quintic"
max_velocity = [1.0, 1.0, 1.0, 2.0, 2.0, 2.0]
max_acceleration = 4.0
tolerance = 0.002
"#;

fn program(points: &str) -> String {
    format!("{HEADER}{points}")
}

const TWO: &str = r#"
[[points]]
name = "home"
q = [0.0, 0.785, -3.14, 0.0, 0.785, 0.0]
dwell = 0.5

[[points]]
name = "pick"
q = [0.5, 0.6, -2.9, 0.1, 0.9, -0.2]
dwell = 0.25
"#;

#[test]
fn parses_points_and_motion() {
    let m = puma();
    let p = parse_program(&program(TWO), &m).unwrap();
    assert_eq!(p.points.len(), 2);
    assert_eq!(p.points[1].name, "pick");
    assert_eq!(p.points[1].q, vec![0.5, 0.6, -2.9, 0.1, 0.9, -0.2]);
    assert_eq!(p.motion.kind, MotionKind::PointToPoint);
    assert_eq!(p.motion.profile, Profile::Quintic);
    assert_eq!(p.motion.max_velocity, vec![1.0, 1.0, 1.0, 2.0, 2.0, 2.0]);
    assert_eq!(p.motion.tolerance, 0.002);
    assert_eq!(p.frame, m.frames()[m.default_tool_frame()].name);
}

#[test]
fn joints_in_another_order_are_mapped_to_the_model() {
    let m = puma();
    let text = program(TWO).replace(
        r#"joints = ["joint1", "joint2", "joint3", "joint4", "joint5", "joint6"]"#,
        r#"joints = ["joint2", "joint1", "joint3", "joint4", "joint5", "joint6"]"#,
    );
    let p = parse_program(&text, &m).unwrap();
    // the file's first value is joint2's
    assert_eq!(p.points[1].q[..2], [0.6, 0.5]);
    assert_eq!(p.motion.max_velocity[..2], [1.0, 1.0]);
}

#[test]
fn round_trip_through_to_toml_is_exact() {
    let m = puma();
    let mut p = Program::new("builtin:puma560", &m, m.default_tool_frame());
    let mut a = Point::new("a", vec![0.1, 0.2 + 1e-13, -3.0, 1.0 / 3.0, 0.5, std::f64::consts::PI]);
    a.tool = Some([0.5, -0.1, 0.3, 0.0, 1.25, -0.25]);
    a.dwell = 0.75;
    let mut b = Point::new("b \"quoted\"", vec![0.3, 0.4, -2.5, 0.2, 0.1, 0.0]);
    b.speed = 0.5;
    b.duration = Some(1.25);
    p.points = vec![a, b];
    p.motion.max_velocity[3] = 2.5;
    p.motion.profile = Profile::Lspb;
    let text = p.to_toml();
    let mut back = parse_program(&text, &m).unwrap();
    for pt in &mut back.points {
        pt.line = None;
    }
    assert_eq!(back, p, "{text}");
}

#[test]
fn schedule_matches_the_closed_forms() {
    let m = puma();
    let p = parse_program(&program(TWO), &m).unwrap();
    let s = p.schedule().unwrap();
    // quintic within limits: T = max_i max(15|Δ|/(8 v), sqrt(10|Δ|/(√3 a)))
    let d = [0.5f64, 0.185, 0.24, 0.1, 0.115, 0.2];
    let v = [1.0, 1.0, 1.0, 2.0, 2.0, 2.0];
    let t = (0..6)
        .map(|i| (15.0 * d[i] / (8.0 * v[i])).max((10.0 * d[i] / (3f64.sqrt() * 4.0)).sqrt()))
        .fold(0.0, f64::max);
    assert!((s.arrivals[1] - (0.5 + t)).abs() < 1e-12, "{} vs {}", s.arrivals[1], 0.5 + t);
    assert_eq!(s.departures, vec![0.0, 0.5]);
    assert!((s.checks[1] - (0.5 + t + 0.25)).abs() < 1e-12);
    assert_eq!(s.end, s.checks[1]);
    // the reference holds the first point through its dwell and ends at the second at rest
    let (mut q, mut qd, mut qdd) = ([0.0; 6], [0.0; 6], [0.0; 6]);
    s.trajectory.sample(0.4, &mut q, &mut qd, &mut qdd);
    assert_eq!(q.to_vec(), p.points[0].q);
    s.trajectory.sample(s.arrivals[1], &mut q, &mut qd, &mut qdd);
    assert_eq!(q.to_vec(), p.points[1].q);
    assert_eq!(qd, [0.0; 6]);
}

#[test]
fn speed_scales_the_move_time() {
    // half speed: velocity limits halved, accelerations quartered: the same move, twice as long
    let m = puma();
    let fast = parse_program(&program(TWO), &m).unwrap().schedule().unwrap();
    let slow = parse_program(&program(&TWO.replace("dwell = 0.25", "dwell = 0.25\nspeed = 0.5")), &m)
        .unwrap()
        .schedule()
        .unwrap();
    let t_fast = fast.arrivals[1] - fast.departures[1];
    let t_slow = slow.arrivals[1] - slow.departures[1];
    assert!((t_slow - 2.0 * t_fast).abs() < 1e-12);
}

#[test]
fn via_points_are_passed_at_their_knots() {
    let m = puma();
    let text = program(
        r#"
[[points]]
q = [0.0, 0.785, -3.14, 0.0, 0.785, 0.0]
[[points]]
q = [0.4, 0.785, -3.14, 0.0, 0.785, 0.0]
[[points]]
q = [0.4, 0.5, -3.14, 0.0, 0.785, 0.0]
dwell = 0.3
"#,
    )
    .replace("type = \"ptp\"\nprofile = \"quintic\"\n", "type = \"via\"\n")
    .replace("max_acceleration = 4.0\n", "acceleration_time = 0.1\n");
    let p = parse_program(&text, &m).unwrap();
    assert_eq!(p.points[0].name, "p1");
    let s = p.schedule().unwrap();
    // segment times from the slowest joint at its limit: 0.4 rad at 1 rad/s, then 0.285 rad
    let t1 = 0.4;
    let t2 = 0.285f64;
    assert!((s.arrivals[1] - (0.05 + t1)).abs() < 1e-12);
    assert!((s.arrivals[2] - (t1 + t2 + 0.1)).abs() < 1e-12);
    assert!((s.end - (t1 + t2 + 0.1 + 0.3)).abs() < 1e-12);
}

/// The error's text (`line N: item: message`).
fn err(text: &str) -> String {
    parse_program(text, &puma()).unwrap_err().to_string()
}

#[test]
fn bad_programs_name_the_point_and_key() {
    let cases: Vec<(String, &[&str])> = vec![
        (program(TWO).replace("\"joint6\"]", "\"wrist\"]"), &["line 2", "joints[5]", "no joint 'wrist'", "joint6"]),
        (program(TWO).replace(", \"joint6\"]", "]"), &["joints", "joint 'joint6' is not listed"]),
        (program(TWO).replace("\"joint2\", \"joint3\"", "\"joint2\", \"joint2\""), &["joints[2]", "twice"]),
        (
            program(TWO).replace("q = [0.5, 0.6, -2.9, 0.1, 0.9, -0.2]", "q = [0.5, 0.6, -2.9]"),
            &["points[1] ('pick').q", "expected 6 joint positions", "found 3"],
        ),
        (
            program(TWO).replace("q = [0.5, 0.6, -2.9,", "q = [0.5, 9.0, -2.9,"),
            &["points[1] ('pick').q[1]", "joint 'joint2'", "limits", "found 9"],
        ),
        (program(TWO).replace("name = \"pick\"", "name = \"home\""), &["points[1]", "already used"]),
        (program(TWO).replace("dwell = 0.25", "dwell = -1.0"), &["points[1] ('pick').dwell", "≥ 0"]),
        (program(TWO).replace("dwell = 0.25", "speed = 1.5"), &["points[1] ('pick').speed", "(0, 1]"]),
        (program(TWO).replace("dwell = 0.5", "speed = 0.5"), &["points[0] ('home').speed", "first point"]),
        (program(TWO).replace("dwell = 0.25", "colour = 1"), &["points[1].colour", "unknown field"]),
        (program(TWO).replace("profile = \"quintic\"", "profile = \"sigmoid\""), &["motion.profile", "sigmoid"]),
        (program(TWO).replace("type = \"ptp\"", "type = \"spline\""), &["motion.type", "spline"]),
        (program(TWO).replace("tolerance = 0.002", "tolerance = 0.0"), &["motion.tolerance", "> 0"]),
        (
            program(TWO).replace("max_acceleration = 4.0", "max_acceleration = [1.0, 2.0]"),
            &["motion.max_acceleration", "expected 6 values"],
        ),
        (program(TWO).replace("q = [0.0, 0.785,", "q = [\"a\", 0.785,"), &["points[0].q", "line"]),
        (
            program(TWO).replace("dwell = 0.25\n", "dwell = 0.25\ntool = [1.0, 2.0]\n"),
            &["points[1] ('pick').tool", "6 finite numbers"],
        ),
        (HEADER.to_string(), &["points", "at least one"]),
        (program(TWO)[..program(TWO).len() - 30].to_string(), &["line"]),
        (program(TWO).replace("model = \"builtin:puma560\"\n", ""), &["model", "found none"]),
    ];
    for (text, needles) in cases {
        let e = err(&text);
        assert!(!e.contains('\n'), "one line: {e}");
        for n in needles {
            assert!(e.contains(n), "'{n}' not in: {e}");
        }
    }
}

#[test]
fn binary_garbage_is_an_error_not_a_panic() {
    let garbage: String = (0u8..=255).map(|b| b as char).cycle().take(4000).collect();
    assert!(parse_program(&garbage, &puma()).is_err());
}
