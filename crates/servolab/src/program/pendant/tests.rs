//! [`Command::parse`] form by form, and what needs the pendant's private state (the steps).
//! The pendant's behaviour through its public API is in `tests/pendant.rs`.

use super::display::COMMANDS;
use super::*;
use crate::model::builtin;
use crate::program::MotionKind;
use crate::trajectory::Profile;

fn parse(line: &str) -> Command {
    Command::parse(line).unwrap_or_else(|e| panic!("`{line}`: {e}"))
}

fn error(line: &str) -> String {
    match Command::parse(line) {
        Ok(c) => panic!("`{line}` parsed as {c:?}"),
        Err(e) => e,
    }
}

fn jog(joint: &str, sign: Sign) -> Command {
    Command::JogJoint { joint: joint.into(), sign }
}

fn set(joint: &str, value: &str) -> Command {
    Command::SetJoint { joint: joint.into(), value: value.into() }
}

#[test]
fn empty_lines_and_comments_are_nothing() {
    for line in ["", "   ", "# a comment", "  # j 1 +", "\t\n"] {
        assert_eq!(parse(line), Command::Nothing, "`{line}`");
    }
}

#[test]
fn joint_jogs_in_every_spelling() {
    for (line, want) in [
        ("j 2 +", jog("2", Sign::Plus)),
        ("j2-", jog("2", Sign::Minus)),
        ("+2", jog("2", Sign::Plus)),
        ("-12", jog("12", Sign::Minus)),
        ("J 2 +", jog("2", Sign::Plus)),
        ("j joint2 -", jog("joint2", Sign::Minus)),
        ("jog JOINT2 +", jog("JOINT2", Sign::Plus)),
        ("j2 -", jog("2", Sign::Minus)),
        ("j 2+", jog("2", Sign::Plus)),
        ("J2 + # up", jog("2", Sign::Plus)),
        ("j +", jog("", Sign::Plus)),
        ("j 2 = 0.5", set("2", "0.5")),
        ("j2=30deg", set("2", "30deg")),
        ("j joint3 = -90°", set("joint3", "-90°")),
        ("j 1 = 3 = 4", set("1", "3=4")),
        ("j 2", Command::BadJoint("2".into())),
        ("j", Command::BadJoint(String::new())),
        ("jog 2 * 3", Command::BadJoint("2*3".into())),
    ] {
        assert_eq!(parse(line), want, "`{line}`");
    }
    // `+N` takes no more words; `jx` is no joint form
    assert!(error("+2 x").starts_with("unknown command '+2'; "));
    assert!(error("jx +").starts_with("unknown command 'jx'; "));
}

#[test]
fn tool_jogs_along_and_about_the_base_axes() {
    for (line, axis, sign) in [
        ("x+", ToolAxis::X, Sign::Plus),
        ("x -", ToolAxis::X, Sign::Minus),
        ("Y -", ToolAxis::Y, Sign::Minus),
        ("z +", ToolAxis::Z, Sign::Plus),
        ("rx -", ToolAxis::Rx, Sign::Minus),
        ("RY+", ToolAxis::Ry, Sign::Plus),
        ("rz+ # turn", ToolAxis::Rz, Sign::Plus),
        // the words are joined before they are read
        ("r x +", ToolAxis::Rx, Sign::Plus),
    ] {
        assert_eq!(parse(line), Command::JogTool { axis, sign }, "`{line}`");
    }
    for (k, a) in ToolAxis::ALL.into_iter().enumerate() {
        assert_eq!(a.index(), k);
    }
    for line in ["x", "x++", "w+", "rw-"] {
        assert!(error(line).starts_with(&format!("unknown command '{}'", line)), "`{line}`");
    }
}

#[test]
fn steps() {
    assert_eq!(parse("step"), Command::ShowSteps);
    for (line, step, value) in [
        ("step joint 0.1", Step::Joint, 0.1),
        ("STEP JOINT 2deg", Step::Joint, 2f64.to_radians()),
        ("step prismatic 0.05", Step::Prismatic, 0.05),
        ("step tool 0.002", Step::Tool, 0.002),
        ("step rotation 0.01", Step::Rotation, 0.01),
        ("step rot 3°", Step::Rotation, 3f64.to_radians()),
    ] {
        assert_eq!(parse(line), Command::SetStep { step, value }, "`{line}`");
    }
    for (line, e) in [
        ("step tool", "expected `step joint|prismatic|tool|rotation VALUE`"),
        ("step tool 1 2", "expected `step joint|prismatic|tool|rotation VALUE`"),
        ("step speed 1", "step: expected joint, prismatic, tool or rotation, found 'speed'"),
        ("step tool 0", "step tool: expected a finite number > 0, found 0"),
        ("step tool -1", "step tool: expected a finite number > 0, found -1"),
        ("step tool nan", "step tool: expected a number, found 'nan'"),
        ("step tool inf", "step tool: expected a number, found 'inf'"),
        ("step tool 2deg", "step tool: expected a number, found '2deg'"),
        ("step ROT xdeg", "step rot: expected a number, found 'x'"),
    ] {
        assert_eq!(error(line), e, "`{line}`");
    }
}

#[test]
fn commands_without_arguments() {
    for (line, want) in [
        ("show", Command::Show),
        ("p", Command::Show),
        ("home", Command::Home),
        ("u", Command::Undo),
        ("UNDO", Command::Undo),
        ("l", Command::List),
        ("list", Command::List),
        ("s", Command::Save),
        ("save", Command::Save),
        ("q", Command::Quit),
        ("quit", Command::Quit),
        ("EXIT", Command::Quit),
        ("h", Command::Help),
        ("help", Command::Help),
        ("?", Command::Help),
    ] {
        assert_eq!(parse(line), want, "`{line}`");
    }
    assert_eq!(error("show all"), "`show` takes no arguments, found 'all'");
    assert_eq!(error("P x y"), "`p` takes no arguments, found 'x'");
    assert_eq!(error("u 2"), "`u` takes no arguments, found '2'");
    assert_eq!(error("Quit now"), "`quit` takes no arguments, found 'now'");
}

#[test]
fn point_commands() {
    assert_eq!(parse("g b"), Command::Goto("b".into()));
    assert_eq!(parse("goto A"), Command::Goto("A".into()));
    assert_eq!(parse("touchup b"), Command::Touchup("b".into()));
    assert_eq!(parse("delete b"), Command::Delete("b".into()));
    assert_eq!(parse("del B"), Command::Delete("B".into()));
    for (line, e) in [
        ("g", "expected `g NAME`, found no name"),
        ("goto a b", "expected `g NAME`, found 2 arguments"),
        ("touchup", "expected `touchup NAME`, found no name"),
        ("del", "expected `delete NAME`, found no name"),
        ("delete a b c", "expected `delete NAME`, found 3 arguments"),
    ] {
        assert_eq!(error(line), e, "`{line}`");
    }
}

#[test]
fn record_takes_a_name_and_timing() {
    let timing = |dwell, speed, duration| Timing { dwell, speed, duration };
    for (line, name, t) in [
        ("r", None, Timing::default()),
        ("R Pick dwell=0.5", Some("Pick"), timing(Some(0.5), None, None)),
        (
            "record place dwell = 1.25 speed=0.5 duration = 2",
            Some("place"),
            timing(Some(1.25), Some(0.5), Some(Some(2.0))),
        ),
        ("r speed=1 a", Some("a"), timing(None, Some(1.0), None)),
        ("r a DURATION=None", Some("a"), timing(None, None, Some(None))),
        ("RECORD Pick#not part of the name", Some("Pick"), Timing::default()),
    ] {
        assert_eq!(parse(line), Command::Record { name: name.map(String::from), timing: t }, "`{line}`");
    }
    for (line, e) in [
        ("r b dwell=-1", "dwell: expected a time ≥ 0 [s], found -1"),
        ("r b dwell=x", "dwell: expected a number, found 'x'"),
        ("r b speed=0", "speed: expected a fraction of the speed limits in (0, 1], found 0"),
        ("r b speed=1.5", "speed: expected a fraction of the speed limits in (0, 1], found 1.5"),
        ("r b duration=0", "duration: expected a finite number > 0, found 0"),
        ("r b wait=1", "unknown option 'wait=': expected dwell=SECONDS, speed=FRACTION or duration=SECONDS"),
        ("r b c", "expected one name, found 'b' and 'c' (a name has no spaces)"),
    ] {
        assert_eq!(error(line), e, "`{line}`");
    }
}

#[test]
fn edit_keeps_its_timing_error_for_after_the_point() {
    let edit = |name: &str, timing| Command::Edit { name: name.into(), timing };
    let t = Timing { dwell: Some(2.0), speed: Some(0.25), duration: None };
    assert_eq!(parse("edit b dwell=2 speed=0.25"), edit("b", Ok(t)));
    let t = Timing { duration: Some(None), ..Timing::default() };
    assert_eq!(parse("edit c duration=none"), edit("c", Ok(t)));
    for (line, name, e) in [
        ("edit c", "c", "edit c: expected dwell=S, speed=F or duration=S|none, found none"),
        ("edit c x", "c", "edit c: expected dwell=, speed= or duration=, found 'x'"),
        ("edit zz dwell=x", "zz", "dwell: expected a number, found 'x'"),
    ] {
        assert_eq!(parse(line), edit(name, Err(e.into())), "`{line}`");
    }
    assert_eq!(error("edit"), "expected `edit NAME [dwell=S] [speed=F] [duration=S|none]`, found no name");
}

#[test]
fn motion_settings() {
    assert_eq!(parse("motion via"), Command::Motion(MotionKind::Via));
    assert_eq!(parse("MOTION PTP"), Command::Motion(MotionKind::PointToPoint));
    assert_eq!(parse("profile cubic"), Command::Profile(Ok(Profile::Cubic)));
    assert_eq!(parse("profile LSPB"), Command::Profile(Ok(Profile::Lspb)));
    assert_eq!(parse("profile trapezoidal"), Command::Profile(Ok(Profile::Lspb)));
    assert_eq!(parse("profile quintic"), Command::Profile(Ok(Profile::Quintic)));
    let e = "profile: expected cubic, quintic or lspb, found 'step'";
    assert_eq!(parse("profile Step"), Command::Profile(Err(e.into())));
    assert_eq!(parse("blend 0.3"), Command::Blend(0.3));
    assert_eq!(parse("tolerance 0.01"), Command::Tolerance(0.01));
    assert_eq!(parse("tol 1e-4"), Command::Tolerance(1e-4));
    for (line, e) in [
        ("motion", "expected `motion ptp|via`, found no ptp|via"),
        ("motion spline", "motion: expected ptp or via, found 'spline'"),
        ("motion ptp via", "expected `motion ptp|via`, found 2 arguments"),
        ("profile", "expected `profile cubic|quintic|lspb`, found no cubic|quintic|lspb"),
        ("blend", "expected `blend VALUE`, found no value"),
        ("blend 0", "blend: expected a finite number > 0, found 0"),
        ("tolerance 0", "tolerance: expected a finite number > 0, found 0"),
        ("tol x", "tolerance: expected a number, found 'x'"),
        ("tol", "expected `tol VALUE`, found no value"),
    ] {
        assert_eq!(error(line), e, "`{line}`");
    }
}

#[test]
fn limits_keep_their_errors_for_after_the_motion_type_and_the_joint() {
    let limit = |limit, setting| Command::Limit { limit, setting };
    let all = |value| Ok(LimitSetting { joint: None, value });
    let one = |j: &str, value| Ok(LimitSetting { joint: Some(j.into()), value });
    assert_eq!(parse("vmax 0.5"), limit(Limit::Velocity, all(Ok(0.5))));
    assert_eq!(parse("vmax joint6 0.75"), limit(Limit::Velocity, one("joint6", Ok(0.75))));
    assert_eq!(parse("AMAX 2"), limit(Limit::Acceleration, all(Ok(2.0))));
    assert_eq!(parse("amax 9 1"), limit(Limit::Acceleration, one("9", Ok(1.0))));
    fn e<T>(s: &str) -> Parsed<T> {
        Err(s.to_string())
    }
    assert_eq!(parse("vmax -1"), limit(Limit::Velocity, all(e("vmax: expected a finite number > 0, found -1"))));
    assert_eq!(parse("amax 2 x"), limit(Limit::Acceleration, one("2", e("amax: expected a number, found 'x'"))));
    assert_eq!(parse("vmax"), limit(Limit::Velocity, e("expected `vmax VALUE` or `vmax N VALUE`")));
    assert_eq!(parse("amax 1 2 3"), limit(Limit::Acceleration, e("expected `amax VALUE` or `amax N VALUE`")));
}

#[test]
fn unknown_commands_list_the_commands() {
    assert_eq!(
        error("fly 3"),
        "unknown command 'fly'; the commands are: j N +|-|=, x± y± z±, rx± ry± rz±, step, show (p), home, \
         g NAME, r [NAME], u, touchup, edit, delete, l, motion, profile, vmax, amax, blend, tolerance, s, q, h \
         (h for details)"
    );
    assert_eq!(error("FLY"), format!("unknown command 'FLY'; the commands are: {COMMANDS} (h for details)"));
}

/// The Puma's nominal configuration: Corke's `qn` = (0, π/4, π, 0, π/4, 0), joint 3 as −π.
const QN: [f64; 6] = [0.0, std::f64::consts::FRAC_PI_4, -std::f64::consts::PI, 0.0, std::f64::consts::FRAC_PI_4, 0.0];

#[test]
fn steps_are_set_and_checked() {
    let m = builtin::load("puma560").unwrap();
    let program = Program::new("builtin:test", &m, m.default_tool_frame());
    let mut p = Pendant::new(&m, program, Some(&QN)).unwrap();
    fn run(p: &mut Pendant, line: &str) -> Reply {
        p.execute(line).unwrap_or_else(|e| panic!("`{line}`: {e}"))
    }
    run(&mut p, "step joint 0.1");
    assert_eq!(p.joint_step, 0.1);
    run(&mut p, "STEP JOINT 2deg");
    assert!((p.joint_step - 2f64.to_radians()).abs() < 1e-15);
    run(&mut p, "step tool 0.002");
    assert_eq!(p.tool_step, 0.002);
    run(&mut p, "step rotation 0.01");
    assert_eq!(p.rotation_step, 0.01);
    run(&mut p, "step prismatic 0.02");
    assert_eq!(p.prismatic_step, 0.02);
    assert!(run(&mut p, "step").text.contains("tool 0.002 m"));
    for bad in ["step tool 0", "step tool -1", "step tool nan", "step tool inf", "step tool x"] {
        let e = p.execute(bad).expect_err(bad);
        assert!(e.contains("step tool"), "{bad}: {e}");
    }
    assert!(p.execute("step speed 1").unwrap_err().contains("expected joint, prismatic, tool or rotation"));
    assert!(p.execute("step tool").unwrap_err().contains("expected `step"));
    assert_eq!(p.tool_step, 0.002);
}
