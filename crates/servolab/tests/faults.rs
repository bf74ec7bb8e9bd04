//! Runs that stop early (issue 7, runtime faults): a singular D(q) (a massless chain end), a
//! controller that returns NaN, a reference that overflows, and a run or a sweep stopped on
//! request. Each must stop at the control sample where the fault starts (within one control
//! period), name the joint and the quantity, and keep a finite trace up to there.

mod common;

use servolab::control;
use servolab::control::{ControlInput, Controller};
use servolab::model::JointSpec;
use servolab::scenario::{parse_scenario, Scenario};
use servolab::sim::{Failure, RunOutput, Simulator};
use servolab::spatial::{Inertia, Mat3, Transform, Vec3};
use servolab::study::summarize;
use servolab::study::sweep::{grid, run_sweep_cancellable, NOT_RUN};
use servolab::trajectory::{PointToPoint, Profile, Sequence, Trajectory};
use servolab::ModelBuilder;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

/// A planar three-link arm turning about vertical axes (gravity does nothing), every link
/// with mass, no drives: the scenario's actuators are torque sources.
fn three_links() -> String {
    common::dh::vertical_arm("three-links", "", THREE_LINKS_REST)
}

/// Links 2 and 3 of [`three_links`].
const THREE_LINKS_REST: &str = r#"[[links]]
a = 0.4
alpha = 0.0
d = 0.0
theta = 0.0
mass = 1.5
com = [-0.2, 0.0, 0.0]
inertia = [0.01, 0.03, 0.03]
[[links]]
a = 0.2
alpha = 0.0
d = 0.0
theta = 0.0
mass = 0.5
com = [-0.1, 0.0, 0.0]
inertia = [0.001, 0.003, 0.003]
"#;

/// Control period of [`scenario`] [s] (500 Hz).
const PERIOD: f64 = 2e-3;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("servolab-faults-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// PD on the three-link arm at 500 Hz, a 1 s run with `integrator`, a step to a target.
fn scenario(tag: &str, integrator: &str) -> Scenario {
    let d = dir(tag);
    std::fs::write(d.join("arm.toml"), three_links()).unwrap();
    let text = format!(
        r#"
model = "arm.toml"
[simulation]
duration = 1.0
dt = 1e-3
integrator = "{integrator}"
control_rate = 500.0
record_rate = 500.0
[controller]
type = "pd"
kp = 10.0
kd = 1.0
[reference]
target = [0.2, -0.1, 0.3]
"#
    );
    parse_scenario(&text, &d).unwrap()
}

/// The arm of [`three_links`] built directly, the last body left without mass or inertia:
/// joint 3 moves nothing, so its articulated inertia — and D(q)'s last pivot — is 0.
fn massless_end() -> servolab::Model {
    let mut b = ModelBuilder::new("massless-end");
    let z = Vec3::new(0.0, 0.0, 1.0);
    let j1 = b.add_joint(JointSpec::revolute("joint1", None, Transform::identity(), z)).unwrap();
    let j2 = b.add_joint(JointSpec::revolute("joint2", Some(j1), Transform::translation(0.5, 0.0, 0.0), z)).unwrap();
    b.add_joint(JointSpec::revolute("joint3", Some(j2), Transform::translation(0.4, 0.0, 0.0), z)).unwrap();
    let rod = |m: f64, c: f64, i: f64| {
        Inertia::from_com(m, Vec3::new(c, 0.0, 0.0), Mat3::from_diagonal(&Vec3::new(i / 5.0, i, i)))
    };
    b.add_inertia(Some(j1), Transform::identity(), rod(2.0, 0.25, 0.05));
    b.add_inertia(Some(j2), Transform::identity(), rod(1.5, 0.2, 0.03));
    b.build().unwrap()
}

/// Every recorded q, q̇, reference and command is a number, and no sample is later than the
/// failure.
fn assert_trace_finite_up_to(out: &RunOutput, f: &Failure) {
    let tr = &out.trace;
    assert!(!tr.is_empty(), "the trace up to the failure is kept");
    assert!(
        *tr.time.last().unwrap() <= f.time + 1e-12,
        "a sample after the failure at {}: {:?}",
        f.time,
        tr.time.last()
    );
    assert!(tr.time.windows(2).all(|w| w[0] < w[1]), "times increase");
    for (what, sig) in [("q", &tr.q), ("qd", &tr.qd), ("reference", &tr.reference), ("command", &tr.command)] {
        for (k, v) in sig.iter().enumerate() {
            assert_eq!(v.len(), tr.len());
            assert!(v.iter().all(|x| x.is_finite()), "{what} of joint {} has a non-finite sample", k + 1);
        }
    }
}

#[test]
fn a_massless_chain_end_is_a_singular_mass_matrix_named_at_its_joint() {
    for integrator in ["rk4", "semi-implicit-euler", "dormand-prince45"] {
        let mut s = scenario("singular", integrator);
        s.model = massless_end();
        let out = Simulator::new(&s).run();
        let f = out.failure.clone().unwrap_or_else(|| panic!("{integrator}: a singular D(q) must stop the run"));
        // it is singular from the start: the first step fails
        assert_eq!(f.time, 0.0, "{integrator}: {f}");
        assert_eq!(f.joint, Some(2), "{integrator}: joint 3 has no inertia: {f}");
        assert_eq!(f.quantity, "acceleration", "{integrator}: {f}");
        assert!(f.cause.contains("mass matrix is singular"), "{integrator}: {f}");
        assert_eq!(
            f.to_string(),
            "at t = 0.000000 s, joint 3, acceleration: not finite — the mass matrix is singular (the links this \
             joint moves have no mass or inertia)"
        );
        assert_trace_finite_up_to(&out, &f);
        assert_eq!(out.trace.len(), 1, "{integrator}: one sample, the initial state, and no duplicate");
    }
    // the same arm with its last link's mass runs to the end
    let s = scenario("regular", "rk4");
    assert!(Simulator::new(&s).run().failure.is_none());
}

/// The scenario's own controller, but from `at` seconds on joint `joint`'s command is NaN.
struct NanAfter {
    inner: Box<dyn Controller>,
    at: f64,
    joint: usize,
}

impl Controller for NanAfter {
    fn name(&self) -> &str {
        "nan-after"
    }
    fn update(&mut self, input: &ControlInput, dt: f64, u: &mut [f64]) {
        self.inner.update(input, dt, u);
        if input.t >= self.at {
            u[self.joint] = f64::NAN;
        }
    }
    fn reset(&mut self) {
        self.inner.reset();
    }
}

#[test]
fn a_controller_that_returns_nan_stops_the_run_at_that_sample() {
    for (integrator, at) in [("rk4", 0.3), ("dormand-prince45", 0.4567), ("semi-implicit-euler", 0.001)] {
        let s = scenario("nan-command", integrator);
        let controller = Box::new(NanAfter {
            inner: control::build(&s.controller, &s.actuators, &s.initial_q).unwrap(),
            at,
            joint: 1,
        });
        let out = Simulator::with_controller(&s, controller).run();
        let f = out.failure.clone().expect("a NaN command stops the run");
        assert!(f.time >= at && f.time < at + PERIOD + 1e-9, "{integrator}: NaN from {at} s, detected {f}");
        assert_eq!((f.joint, f.quantity.as_str()), (Some(1), "command"), "{f}");
        assert!(f.cause.contains("'nan-after' returned no number"), "{f}");
        assert_trace_finite_up_to(&out, &f);
        // the samples before the fault are all there (the record rate is the control rate)
        assert!(*out.trace.time.last().unwrap() >= at - PERIOD - 1e-9, "{integrator}: {:?}", out.trace.time.last());
    }
    // NaN from the first sample on: nothing is recorded (no sample has a number), and the
    // summary of the empty run still comes out
    let s = scenario("nan-command-0", "rk4");
    let out = Simulator::with_controller(
        &s,
        Box::new(NanAfter {
            inner: control::build(&s.controller, &s.actuators, &s.initial_q).unwrap(),
            at: 0.0,
            joint: 0,
        }),
    )
    .run();
    let f = out.failure.clone().expect("a NaN command stops the run");
    assert_eq!((f.time, f.joint, f.quantity.as_str()), (0.0, Some(0), "command"));
    assert!(out.trace.is_empty());
    assert_eq!(summarize(&s, &out).len(), 3);
}

#[test]
fn a_reference_that_overflows_stops_the_run_at_that_sample() {
    // hold until 0.4 s, then a cubic move of 1e308 rad on joint 2: q̈_ref = 6 Δ / T² = ∞
    let start = 0.4;
    for integrator in ["rk4", "dormand-prince45"] {
        let mut s = scenario("nan-reference", integrator);
        let q0 = s.initial_q.clone();
        let mut far = q0.clone();
        far[1] = 1e308;
        let mv = PointToPoint::new(Profile::Cubic, &q0, &far, 1.0).unwrap();
        s.reference.trajectory = Trajectory::Sequence(Sequence::new(start, mv.into()).unwrap());
        let out = Simulator::new(&s).run();
        let f = out.failure.clone().expect("a reference with no number stops the run");
        assert!(f.time > start && f.time <= start + PERIOD + 1e-9, "{integrator}: from {start} s, detected {f}");
        assert_eq!((f.joint, f.quantity.as_str()), (Some(1), "reference"), "{f}");
        assert!(f.cause.contains("q̈_ref = inf"), "{f}");
        assert_trace_finite_up_to(&out, &f);
    }
}

#[test]
fn a_run_stops_on_request_with_its_trace() {
    let s = scenario("cancel", "rk4");
    // set before the start: stopped at t = 0, the initial sample kept
    let out = Simulator::new(&s).run_cancellable(&AtomicBool::new(true));
    let f = out.failure.clone().expect("interrupted");
    assert!(f.is_interruption() && f.time == 0.0, "{f}");
    assert_eq!(out.trace.len(), 1);

    // set from another thread part-way through a long run
    let mut long = scenario("cancel-long", "rk4");
    long.simulation.duration = 1e4;
    let cancel = Arc::new(AtomicBool::new(false));
    let setter = {
        let cancel = cancel.clone();
        std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(200));
            cancel.store(true, Ordering::Relaxed);
        })
    };
    let out = Simulator::new(&long).run_cancellable(&cancel);
    setter.join().unwrap();
    let f = out.failure.clone().expect("interrupted");
    assert!(f.is_interruption(), "{f}");
    assert!(f.time > 0.0 && f.time < 1e4, "{f}");
    assert_eq!(
        f.to_string(),
        format!("at t = {:.6} s, interrupted: stopped on request (Ctrl-C) before its end", f.time)
    );
    // the state where it stopped is the last sample, like the end of a run
    assert_eq!(*out.trace.time.last().unwrap(), f.time);
    assert_trace_finite_up_to(&out, &f);
}

#[test]
fn a_cancelled_sweep_skips_what_had_not_started() {
    let d = dir("sweep");
    std::fs::write(d.join("arm.toml"), three_links()).unwrap();
    let text = "model = \"arm.toml\"\n[simulation]\nduration = 0.2\n[controller]\ntype = \"pd\"\nkp = 50.0\nkd = 5.0\n\
                [reference]\ntarget = [0.2, -0.1, 0.3]\n";
    let variants = grid(&[("controller.kp".into(), vec![10.0, 20.0, 30.0])]);
    let results = run_sweep_cancellable(text, Path::new(&d), &variants, &|_| true, &|| {}, &AtomicBool::new(true));
    assert_eq!(results.len(), 3);
    for r in &results {
        assert!(r.interrupted && !r.finished() && !r.completed());
        assert_eq!(r.outcome.as_ref().err().map(String::as_str), Some(NOT_RUN));
    }
    let results = run_sweep_cancellable(text, Path::new(&d), &variants, &|_| true, &|| {}, &AtomicBool::new(false));
    assert!(results.iter().all(|r| r.finished() && r.completed()));
}
