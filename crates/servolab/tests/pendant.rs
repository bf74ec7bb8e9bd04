//! The teach pendant through its public API: jogging (joints, the tool through IK, the
//! limits), recording and editing points, the motion settings, and the program loading
//! after every change.

use servolab::kinematics::frame_pose;
use servolab::model::{builtin, JointKind};
use servolab::program::pendant::{
    Pendant, Reply, DEFAULT_JOINT_STEP, DEFAULT_PRISMATIC_STEP, DEFAULT_ROTATION_STEP, DEFAULT_TOOL_STEP, HELP,
    MAX_JOG_JUMP,
};
use servolab::program::{parse_program, teach, MotionKind, Program};
use servolab::spatial::{rot_axis_angle, rot_rpy, rpy_of, Transform, Vec3};
use servolab::trajectory::Profile;
use servolab::{Data, Model};
use std::f64::consts::{FRAC_PI_4, PI};

/// The Puma's nominal configuration: Corke's `qn` = (0, π/4, π, 0, π/4, 0), joint 3 as −π,
/// the same angle within the model's range.
const QN: [f64; 6] = [0.0, FRAC_PI_4, -PI, 0.0, FRAC_PI_4, 0.0];

fn puma() -> Model {
    builtin::load("puma560").unwrap()
}

fn pendant(model: &Model, start: Option<&[f64]>) -> Pendant {
    let program = Program::new("builtin:test", model, model.default_tool_frame());
    Pendant::new(model, program, start).unwrap()
}

fn run(p: &mut Pendant, line: &str) -> Reply {
    p.execute(line).unwrap_or_else(|e| panic!("`{line}`: {e}"))
}

/// The error of `line`; the pendant's q and program must be unchanged by it.
fn refused(p: &mut Pendant, line: &str) -> String {
    let (q, program) = (p.q().to_vec(), p.program().clone());
    let e = p.execute(line).expect_err(line);
    assert_eq!(p.q(), q, "`{line}` moved the robot");
    assert_eq!(p.program(), &program, "`{line}` changed the program");
    e
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// `x` with `digits` decimals, without the sign of a value that rounds to zero (as the
/// pendant prints numbers).
fn fixed(x: f64, digits: usize) -> String {
    let s = format!("{x:.digits$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|c| c == b'0' || c == b'.') => rest.to_string(),
        _ => s,
    }
}

fn assert_within_limits(m: &Model, q: &[f64]) {
    for (j, &x) in m.joints().iter().zip(q) {
        assert!(x >= j.limits.lower && x <= j.limits.upper, "joint '{}' = {x} beyond its limits", j.name);
    }
}

#[test]
fn joint_jog_moves_by_the_step_in_every_spelling() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    for (line, dq) in [
        ("j 2 +", 0.05),
        ("j2-", -0.05),
        ("+2", 0.05),
        ("-2", -0.05),
        ("J 2 +", 0.05),
        ("j joint2 -", -0.05),
        ("jog JOINT2 +", 0.05),
        ("j2 -", -0.05),
        ("j 2+", 0.05),
    ] {
        let before = p.q()[1];
        let r = run(&mut p, line);
        assert!(!r.changed && !r.quit, "{line}");
        assert!((p.q()[1] - before - dq).abs() < 1e-12, "{line}: {} → {}", before, p.q()[1]);
        assert!(r.text.contains("joint 2 'joint2'"), "{line}: {}", r.text);
        assert_eq!(&p.q()[2..], &QN[2..]);
    }
    run(&mut p, "step joint 0.1");
    let before = p.q()[5];
    run(&mut p, "j 6 -");
    assert!((p.q()[5] - before + 0.1).abs() < 1e-12);
}

#[test]
fn joint_jog_stops_at_the_limit_and_refuses_to_go_further() {
    let m = puma();
    let hi = m.joints()[0].limits.upper;
    let lo = m.joints()[0].limits.lower;
    let mut p = pendant(&m, Some(&QN));
    run(&mut p, &format!("j 1 = {}", hi - 0.02));
    let r = run(&mut p, "j 1 +");
    assert_eq!(p.q()[0], hi);
    assert!(r.text.contains("stopped at its upper limit"), "{}", r.text);
    let e = refused(&mut p, "j 1 +");
    assert!(e.contains("at its upper limit") && e.contains("cannot move further +"), "{e}");
    // the other way is free
    run(&mut p, "j 1 -");
    assert!((p.q()[0] - (hi - 0.05)).abs() < 1e-12);
    run(&mut p, &format!("j 1 = {lo}"));
    let e = refused(&mut p, "-1");
    assert!(e.contains("at its lower limit"), "{e}");
    assert!(run(&mut p, "show").text.contains("at lower limit"));
}

#[test]
fn set_joint_takes_radians_or_degrees_within_the_limits() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    run(&mut p, "j 2 = 0.5");
    assert_eq!(p.q()[1], 0.5);
    run(&mut p, "j2=30deg");
    assert!((p.q()[1] - 30f64.to_radians()).abs() < 1e-15);
    run(&mut p, "j joint3 = -90°");
    assert!((p.q()[2] + 90f64.to_radians()).abs() < 1e-15);
    let e = refused(&mut p, "j 2 = 10");
    assert!(e.contains("within its limits") && e.contains("found 10 rad"), "{e}");
    assert!(refused(&mut p, "j 2 = abc").contains("expected a number, found 'abc'"));
    assert!(refused(&mut p, "j 2 = nan").contains("expected a number"));
    assert!(refused(&mut p, "j 7 +").contains("1 to 6"));
    assert!(refused(&mut p, "j elbow +").contains("no joint 'elbow'"));
    assert!(refused(&mut p, "j 2").contains("expected `j N +`"));
    assert!(refused(&mut p, "j +").contains("expected a joint"));
}

#[test]
fn prismatic_joints_jog_by_the_prismatic_step() {
    let m = builtin::load("stanford").unwrap();
    let i = m.joints().iter().position(|j| j.kind == JointKind::Prismatic).unwrap();
    let lower = m.joints()[i].limits.lower;
    let mut p = pendant(&m, None);
    // the default start is 0 moved into the limits
    assert_eq!(p.q()[i], lower);
    let r = run(&mut p, &format!("j {} +", i + 1));
    assert!((p.q()[i] - lower - DEFAULT_PRISMATIC_STEP).abs() < 1e-15);
    assert!(r.text.contains(" m"), "{}", r.text);
    run(&mut p, "step prismatic 0.05");
    run(&mut p, &format!("j {} +", i + 1));
    assert!((p.q()[i] - lower - 0.06).abs() < 1e-12);
    // a revolute joint still takes the joint step
    let before = p.q()[0];
    run(&mut p, "j 1 +");
    assert!((p.q()[0] - before - DEFAULT_JOINT_STEP).abs() < 1e-12);
    // degrees are for angles only
    assert!(refused(&mut p, &format!("j {} = 3deg", i + 1)).contains("expected a number"));
}

/// ‖R_a − R_b‖_F (≈ √2 × the angle between them for small angles).
fn rot_distance(a: &Transform, b: &Transform) -> f64 {
    (a.rot - b.rot).norm()
}

#[test]
fn cartesian_jog_moves_the_tool_by_the_step_keeping_its_orientation() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    for step in [DEFAULT_TOOL_STEP, 0.05] {
        run(&mut p, &format!("step tool {step}"));
        for (line, axis, sign) in [
            ("x+", 0, 1.0),
            ("x-", 0, -1.0),
            ("y+", 1, 1.0),
            ("Y -", 1, -1.0),
            ("z +", 2, 1.0),
            ("z-", 2, -1.0),
            ("x -", 0, -1.0),
        ] {
            let (q0, t0) = (p.q().to_vec(), p.tool_pose());
            let r = run(&mut p, line);
            let t1 = p.tool_pose();
            let mut want = t0.trans;
            want[axis] += sign * step;
            assert!((t1.trans - want).norm() < 1e-9, "{line}: off by {:e} m", (t1.trans - want).norm());
            assert!(rot_distance(&t1, &t0) < 1e-9, "{line}: orientation off by {:e}", rot_distance(&t1, &t0));
            assert!(close(p.q(), &q0, MAX_JOG_JUMP), "{line}: {:?} → {:?}", q0, p.q());
            assert_ne!(p.q(), q0);
            assert!(!r.changed);
            assert_within_limits(&m, p.q());
        }
    }
}

#[test]
fn rotation_jog_turns_the_tool_about_a_base_axis_keeping_its_position() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    for (line, axis, sign) in [("rz+", 2, 1.0), ("rx -", 0, -1.0), ("RY+", 1, 1.0)] {
        let t0 = p.tool_pose();
        run(&mut p, line);
        let t1 = p.tool_pose();
        let mut e = Vec3::zeros();
        e[axis] = 1.0;
        let want = rot_axis_angle(&e, sign * DEFAULT_ROTATION_STEP) * t0.rot;
        assert!((t1.trans - t0.trans).norm() < 1e-9, "{line}");
        assert!((t1.rot - want).norm() < 1e-9, "{line}");
    }
}

#[test]
fn cartesian_jog_out_of_reach_is_refused_with_the_residual() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    run(&mut p, "step tool 3");
    let e = refused(&mut p, "x+");
    assert!(e.contains("cannot jog x+") && e.contains("best residual"), "{e}");
    // going up step by step, the arm stretches out and then refuses, where it is
    let mut p = pendant(&m, Some(&QN));
    run(&mut p, "step tool 0.05");
    let e = (0..100).find_map(|_| {
        let q = p.q().to_vec();
        let r = p.execute("z+").err();
        if r.is_some() {
            assert_eq!(p.q(), q);
        }
        r
    });
    let e = e.expect("the Puma's reach is finite");
    assert!(e.contains("cannot jog z+"), "{e}");
}

#[test]
fn a_planar_arm_jogs_its_position_when_it_cannot_hold_the_orientation() {
    let m = builtin::load("planar2").unwrap();
    let mut p = pendant(&m, Some(&[0.3, 1.0]));
    let t0 = p.tool_pose();
    let r = run(&mut p, "x+");
    assert!(r.text.contains("orientation not kept"), "{}", r.text);
    let t1 = p.tool_pose();
    assert!((t1.trans - t0.trans - Vec3::new(DEFAULT_TOOL_STEP, 0.0, 0.0)).norm() < 1e-9);
    // one of the base axes is the plane's normal: out of the plane is refused
    let refusals: Vec<String> = ["y+", "z+"].iter().filter_map(|l| p.execute(l).err()).collect();
    assert_eq!(refusals.len(), 1, "{refusals:?}");
    assert!(refusals[0].contains("cannot jog"), "{}", refusals[0]);
}

#[test]
fn show_gives_every_joint_and_the_tool_pose() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    let t = p.tool_pose();
    let text = run(&mut p, "show").text;
    for j in m.joints() {
        assert!(text.contains(&j.name), "{text}");
    }
    assert!(text.contains(&fixed(QN[1].to_degrees(), 3)), "{text}");
    let xyz = format!("x {} y {} z {} m", fixed(t.trans.x, 5), fixed(t.trans.y, 5), fixed(t.trans.z, 5));
    assert!(text.contains(&xyz), "{text}");
    let [r, pi, y] = rpy_of(&t.rot).map(|a| fixed(a, 5));
    assert!(text.contains(&format!("roll {r} pitch {pi} yaw {y} rad")), "{text}");
    assert!(!text.contains("-0.00000 "), "{text}");
    assert_eq!(run(&mut p, "p").text, text);
    assert!(p.execute("show all").unwrap_err().contains("takes no arguments"));
}

#[test]
fn record_stores_q_the_tool_pose_and_the_timing() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    let r = run(&mut p, "r");
    assert!(r.changed && r.text.contains("recorded point 1 'p1'"), "{}", r.text);
    run(&mut p, "j 1 +");
    run(&mut p, "R Pick dwell=0.5");
    run(&mut p, "j 1 +");
    run(&mut p, "record place dwell = 1.25 speed=0.5 duration = 2");
    run(&mut p, "j 1 +");
    run(&mut p, "r");
    let pts = &p.program().points;
    let names: Vec<&str> = pts.iter().map(|x| x.name.as_str()).collect();
    assert_eq!(names, ["p1", "Pick", "place", "p2"]);
    assert_eq!(pts[0].q, QN);
    assert_eq!((pts[1].dwell, pts[1].speed, pts[1].duration), (0.5, 1.0, None));
    assert_eq!((pts[2].dwell, pts[2].speed, pts[2].duration), (1.25, 0.5, Some(2.0)));
    assert_eq!(pts[3].q, p.q());
    // the tool pose is FK of q: x y z, then URDF rpy
    let mut data = Data::new(&m);
    for pt in pts {
        let pose = frame_pose(&m, &mut data, &pt.q, m.default_tool_frame());
        let t = pt.tool.unwrap();
        assert!((Vec3::new(t[0], t[1], t[2]) - pose.trans).norm() < 1e-15);
        assert!((rot_rpy(t[3], t[4], t[5]) - pose.rot).norm() < 1e-12);
    }
}

#[test]
fn record_refuses_duplicate_names_and_bad_timing() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    run(&mut p, "r a");
    run(&mut p, "j 1 +");
    let e = refused(&mut p, "r a");
    assert!(e.contains("'a' exists already") && e.contains("unique"), "{e}");
    assert!(refused(&mut p, "r b dwell=-1").contains("dwell: expected a time ≥ 0"));
    assert!(refused(&mut p, "r b dwell=x").contains("expected a number"));
    assert!(refused(&mut p, "r b speed=0").contains("(0, 1]"));
    assert!(refused(&mut p, "r b speed=1.5").contains("(0, 1]"));
    assert!(refused(&mut p, "r b duration=0").contains("> 0"));
    assert!(refused(&mut p, "r b wait=1").contains("unknown option 'wait='"));
    assert!(refused(&mut p, "r b c").contains("expected one name"));
    // the next default name skips the taken ones
    run(&mut p, "r p1");
    run(&mut p, "j 1 +");
    run(&mut p, "r");
    assert_eq!(p.program().points[2].name, "p2");
}

#[test]
fn the_first_point_takes_no_speed_or_duration() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    assert!(refused(&mut p, "r a speed=0.5").contains("first point"));
    assert!(refused(&mut p, "r a duration=1").contains("first point"));
    run(&mut p, "r a dwell=1");
    run(&mut p, "j 2 +");
    run(&mut p, "r b duration=2 speed=0.5");
    assert!(refused(&mut p, "edit a speed=0.5").contains("first point"));
    // deleting the first point makes b the first: its speed and duration go
    run(&mut p, "delete a");
    assert_eq!((p.program().points[0].speed, p.program().points[0].duration), (1.0, None));
}

#[test]
fn undo_removes_the_last_point() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    run(&mut p, "r a");
    run(&mut p, "j 3 -");
    run(&mut p, "r b");
    let q = p.q().to_vec();
    let r = run(&mut p, "u");
    assert!(r.changed && r.text.contains("removed point 'b' (1 point left)"), "{}", r.text);
    assert_eq!(p.program().points.len(), 1);
    assert_eq!(p.q(), q, "undo does not move the robot");
    run(&mut p, "undo");
    assert!(p.program().points.is_empty());
    assert!(refused(&mut p, "u").contains("nothing to undo"));
    assert!(refused(&mut p, "u 2").contains("takes no arguments"));
}

#[test]
fn goto_and_home_move_to_recorded_and_start_configurations() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    run(&mut p, "r a");
    run(&mut p, "j 1 +");
    run(&mut p, "x+");
    run(&mut p, "r b");
    let b = p.q().to_vec();
    let r = run(&mut p, "home");
    assert!(!r.changed);
    assert_eq!(p.q(), QN);
    run(&mut p, "g b");
    assert_eq!(p.q(), b);
    run(&mut p, "goto A");
    assert_eq!(p.q(), QN);
    let e = refused(&mut p, "g c");
    assert!(e.contains("no point 'c'; the points are: a, b"), "{e}");
    assert!(refused(&mut p, "g").contains("expected `g NAME`"));
}

#[test]
fn touchup_edit_and_delete_change_recorded_points() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    run(&mut p, "r a");
    run(&mut p, "j 1 +");
    run(&mut p, "r b");
    run(&mut p, "j 1 +");
    run(&mut p, "r c");
    run(&mut p, "j 2 +");
    assert!(run(&mut p, "touchup b").changed);
    assert_eq!(p.program().points[1].q, p.q());
    let pose = p.tool_pose();
    assert_eq!(p.program().points[1].tool.unwrap()[0], pose.trans.x);
    run(&mut p, "edit b dwell=2 speed=0.25");
    assert_eq!((p.program().points[1].dwell, p.program().points[1].speed), (2.0, 0.25));
    run(&mut p, "edit c duration=3");
    assert_eq!(p.program().points[2].duration, Some(3.0));
    run(&mut p, "edit c duration=none");
    assert_eq!(p.program().points[2].duration, None);
    assert!(refused(&mut p, "edit c").contains("found none"));
    assert!(refused(&mut p, "edit c x").contains("found 'x'"));
    assert!(refused(&mut p, "edit zz dwell=1").contains("no point 'zz'"));
    run(&mut p, "delete b");
    let names: Vec<&str> = p.program().points.iter().map(|x| x.name.as_str()).collect();
    assert_eq!(names, ["a", "c"]);
}

#[test]
fn motion_settings_are_checked_and_apply_to_their_motion_type() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    let r = run(&mut p, "profile cubic");
    assert!(r.changed && r.text.contains("profile cubic"));
    assert_eq!(p.program().motion.profile, Profile::Cubic);
    run(&mut p, "profile LSPB");
    assert_eq!(p.program().motion.profile, Profile::Lspb);
    assert!(refused(&mut p, "profile step").contains("expected cubic, quintic or lspb"));
    run(&mut p, "vmax 0.5");
    assert_eq!(p.program().motion.max_velocity, vec![0.5; 6]);
    run(&mut p, "vmax 2 0.25");
    assert_eq!(p.program().motion.max_velocity[1], 0.25);
    run(&mut p, "vmax joint6 0.75");
    assert_eq!(p.program().motion.max_velocity[5], 0.75);
    run(&mut p, "amax 2");
    assert_eq!(p.program().motion.max_acceleration, vec![2.0; 6]);
    run(&mut p, "tolerance 0.01");
    assert_eq!(p.program().motion.tolerance, 0.01);
    for bad in ["vmax -1", "vmax 0", "vmax nan", "amax x", "tolerance 0", "vmax 9 1", "vmax"] {
        refused(&mut p, bad);
    }
    assert!(refused(&mut p, "blend 0.3").contains("applies to motion via"));
    assert!(refused(&mut p, "motion spline").contains("expected ptp or via"));
    run(&mut p, "motion via");
    assert_eq!(p.program().motion.kind, MotionKind::Via);
    run(&mut p, "blend 0.3");
    assert_eq!(p.program().motion.acceleration_time, 0.3);
    assert!(refused(&mut p, "profile cubic").contains("applies to motion ptp"));
    assert!(refused(&mut p, "amax 1").contains("applies to motion ptp"));
    run(&mut p, "MOTION PTP");
    assert_eq!(p.program().motion.kind, MotionKind::PointToPoint);
}

#[test]
fn a_via_path_refuses_dwells_at_interior_points() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    run(&mut p, "motion via");
    run(&mut p, "r a dwell=1");
    run(&mut p, "j 1 +");
    run(&mut p, "r b dwell=1");
    run(&mut p, "j 1 +");
    // c would make b interior, and a via path does not stop there
    let e = refused(&mut p, "r c");
    assert!(e.contains("refused") && e.contains("'b'") && e.contains("dwell"), "{e}");
    run(&mut p, "edit b dwell=0");
    run(&mut p, "r c");
    // durations are ptp only
    assert!(refused(&mut p, "edit c duration=2").contains("duration"));
    run(&mut p, "motion ptp");
    run(&mut p, "edit b dwell=1 duration=2");
    assert!(refused(&mut p, "motion via").contains("refused"));
}

#[test]
fn the_program_loads_and_schedules_after_every_change() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    let script = [
        "r home",
        "j 2 +",
        "x+",
        "r approach speed=0.5",
        "z-",
        "r pick dwell=0.5",
        "r pick2", // the same position again: a zero-length move
        "z+",
        "y+",
        "r place dwell=1 duration=1.5",
        "u",
        "vmax 0.8",
        "profile lspb",
        "touchup pick2",
        "delete home",
        "edit pick dwell=0", // a via path stops at its ends only
        "motion via",
        "blend 0.1",
        "motion ptp",
    ];
    for line in script {
        let r = run(&mut p, line);
        if r.changed && !p.program().points.is_empty() {
            p.program().schedule().unwrap_or_else(|e| panic!("after `{line}`: {e}"));
            let back = parse_program(&p.program().to_toml(), &m).unwrap_or_else(|e| panic!("after `{line}`: {e}"));
            assert_eq!(back.points.len(), p.program().points.len());
            for (a, b) in back.points.iter().zip(&p.program().points) {
                assert_eq!(
                    (&a.name, &a.q, &a.tool, a.dwell, a.speed, a.duration),
                    (&b.name, &b.q, &b.tool, b.dwell, b.speed, b.duration)
                );
            }
            let (a, b) = (&back.motion, &p.program().motion);
            assert_eq!((a.kind, &a.max_velocity, a.tolerance), (b.kind, &b.max_velocity, b.tolerance));
            match b.kind {
                // a file has the settings of its motion type only
                MotionKind::PointToPoint => {
                    assert_eq!((a.profile, &a.max_acceleration), (b.profile, &b.max_acceleration))
                }
                MotionKind::Via => assert_eq!(a.acceleration_time, b.acceleration_time),
            }
        }
    }
    let names: Vec<&str> = p.program().points.iter().map(|x| x.name.as_str()).collect();
    assert_eq!(names, ["approach", "pick", "pick2"]);
}

#[test]
fn comments_empty_lines_and_case() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    assert_eq!(run(&mut p, ""), Reply::default());
    assert_eq!(run(&mut p, "   # a comment"), Reply::default());
    run(&mut p, "J 2 +   # up a little");
    assert!((p.q()[1] - QN[1] - 0.05).abs() < 1e-12);
    run(&mut p, "RECORD Pick#not part of the name");
    assert_eq!(p.program().points[0].name, "Pick");
}

#[test]
fn unknown_commands_list_the_commands() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    let e = refused(&mut p, "fly 3");
    assert!(e.starts_with("unknown command 'fly'") && e.contains("r [NAME]") && e.contains("tolerance"), "{e}");
    assert!(refused(&mut p, "x").contains("unknown command"));
    assert!(refused(&mut p, "x++").contains("unknown command"));
}

#[test]
fn save_quit_and_help() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    assert!(refused(&mut p, "s").contains("nothing to save"));
    run(&mut p, "r");
    assert_eq!(run(&mut p, "s"), Reply { save: true, ..Reply::default() });
    assert!(run(&mut p, "save").save);
    for q in ["q", "quit", "EXIT"] {
        let r = run(&mut p, q);
        assert!(r.quit && !r.changed, "{q}");
    }
    for h in ["h", "help", "?"] {
        assert_eq!(run(&mut p, h).text, HELP);
    }
    let l = run(&mut p, "l").text;
    assert!(l.starts_with("1 point, motion ptp, profile quintic") && l.contains("p1"), "{l}");
}

#[test]
fn new_checks_the_start_and_the_program() {
    let m = puma();
    let program = Program::new("builtin:puma560", &m, m.default_tool_frame());
    let e = Pendant::new(&m, program.clone(), Some(&[0.0; 5])).err().unwrap();
    assert!(e.contains("expected 6 joint positions"), "{e}");
    let e = Pendant::new(&m, program.clone(), Some(&[9.0, 0.0, 0.0, 0.0, 0.0, 0.0])).err().unwrap();
    assert!(e.contains("joint1") && e.contains("limits"), "{e}");
    let planar = builtin::load("planar2").unwrap();
    let other = Program::new("builtin:planar2", &planar, planar.default_tool_frame());
    assert!(Pendant::new(&m, other, None).err().unwrap().contains("not those of model"));
    // a continued program starts at its last point
    let mut p = Pendant::new(&m, program.clone(), Some(&QN)).unwrap();
    run(&mut p, "r a");
    run(&mut p, "j 1 +");
    run(&mut p, "r b");
    let last = p.q().to_vec();
    let p2 = Pendant::new(&m, p.program().clone(), None).unwrap();
    assert_eq!(p2.q(), &last[..]);
    assert_eq!(p2.frame(), m.default_tool_frame());
}

#[test]
fn the_teach_path_names_the_same_pendant() {
    let m = puma();
    let program = Program::new("builtin:test", &m, m.default_tool_frame());
    let mut p: teach::Pendant = Pendant::new(&m, program, Some(&QN)).unwrap();
    let r: teach::Reply = run(&mut p, "h");
    assert_eq!(r.text, teach::HELP);
    assert_eq!(teach::MAX_JOG_JUMP, MAX_JOG_JUMP);
    assert_eq!(teach::Command::parse("u"), Ok(teach::Command::Undo));
}

#[test]
fn checks_of_the_pendant_come_before_a_malformed_argument() {
    let m = puma();
    let mut p = pendant(&m, Some(&QN));
    run(&mut p, "r a");
    // the point before its timing
    assert_eq!(refused(&mut p, "edit zz dwell=x"), "no point 'zz'; the points are: a");
    assert_eq!(refused(&mut p, "edit a dwell=x"), "dwell: expected a number, found 'x'");
    // the joint before its value
    let e = refused(&mut p, "vmax 9 -1");
    assert_eq!(e, "joint 9: expected a joint number 1 to 6, or a joint name");
    assert_eq!(refused(&mut p, "vmax 2 -1"), "vmax: expected a finite number > 0, found -1");
    let e = refused(&mut p, "j elbow = x");
    assert!(e.starts_with("no joint 'elbow' in model"), "{e}");
    // the motion type before the profile or the arguments of amax
    run(&mut p, "motion via");
    assert!(refused(&mut p, "profile step").starts_with("profile applies to motion ptp"));
    assert!(refused(&mut p, "amax").starts_with("amax applies to motion ptp"));
    assert_eq!(refused(&mut p, "profile"), "expected `profile cubic|quintic|lspb`, found no cubic|quintic|lspb");
    assert_eq!(refused(&mut p, "blend 0"), "blend: expected a finite number > 0, found 0");
    run(&mut p, "motion ptp");
    assert_eq!(refused(&mut p, "profile step"), "profile: expected cubic, quintic or lspb, found 'step'");
    assert_eq!(refused(&mut p, "amax"), "expected `amax VALUE` or `amax N VALUE`");
    // a joint form that is none, with the model's joint count
    assert_eq!(
        refused(&mut p, "j 2"),
        "expected `j N +`, `j N -` or `j N = VALUE` (N = 1…6 or a joint name), found `j 2`"
    );
}
