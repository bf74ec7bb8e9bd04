//! The simulator against the linear theory and against itself (issue: "the linear theory is
//! the test oracle"): a single joint with constant J and no coupling must reproduce the
//! design's step metrics and e_ss within 1 %; the current-state motor must converge to the
//! reduced one as L_a → 0; RK4 must show 4th-order convergence; energy must be conserved
//! without damping, control or gravity; divergence must stop the run with its cause; the
//! adaptive integrator must get through Coulomb friction.

mod common;

use servolab::analysis::{step_info, StepInfoOptions, StepRule};
use servolab::control::tuning::{closed_loop, Derivative};
use servolab::dynamics;
use servolab::scenario::{parse_scenario, ActuatorSpec, Scenario};
use servolab::sim::Simulator;
use servolab::study::summarize;
use servolab::Data;
use std::path::{Path, PathBuf};

/// A one-joint arm turning about the vertical: J is constant and gravity does nothing.
fn one_joint_text() -> String {
    common::dh::vertical_arm(
        "one-joint",
        "gravity = [0.0, 0.0, -9.81]\n",
        "[links.drive]\nrotor_inertia = 2e-4\nviscous_friction = 8e-4\ngear_ratio = 50.0\ntorque_constant = 0.2\n\
         back_emf = 0.2\nresistance = 2.0\nINDUCTANCE\nVLIMIT\n",
    )
}

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("servolab-sim-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn one_joint_scenario(tag: &str, inductance: f64, body: &str) -> Scenario {
    one_joint_limited(tag, inductance, Some(1000.0), body)
}

fn one_joint_limited(tag: &str, inductance: f64, vmax: Option<f64>, body: &str) -> Scenario {
    let d = dir(tag);
    let model = one_joint_text()
        .replace("INDUCTANCE", &format!("inductance = {inductance:e}"))
        .replace("VLIMIT", &vmax.map_or(String::new(), |v| format!("voltage_limit = {v:e}")));
    std::fs::write(d.join("one.toml"), model).unwrap();
    parse_scenario(&format!("model = \"one.toml\"\n{body}"), &d).unwrap()
}

fn close(what: &str, got: f64, want: f64, rel: f64) {
    assert!((got - want).abs() <= rel * want.abs(), "{what}: simulated {got}, predicted {want}");
}

#[test]
fn single_joint_step_metrics_match_the_linear_design_within_one_percent() {
    for zeta in [0.5, 1.0] {
        let s = one_joint_scenario(
            &format!("metrics{zeta}"),
            0.0,
            &format!(
                r#"
[simulation]
duration = 1.0
dt = 1e-5
control_rate = "continuous"
record_rate = 1e5
[controller]
type = "pd"
[controller.tune]
omega = 20.0
zeta = {zeta}
[reference]
target = 0.1
"#
            ),
        );
        let out = Simulator::new(&s).run();
        assert!(out.failure.is_none(), "{:?}", out.failure);
        let row = &summarize(&s, &out)[0];
        let design = s.controller.designs[0].as_ref().unwrap();
        let cl = closed_loop(&design.plant, &design.pd.gains, Derivative::Measurement);
        let exact = StepInfoOptions { rule: StepRule::Exact, t_final: Some(1.0), ..StepInfoOptions::default() };
        let m = step_info(&cl, &exact).unwrap();
        close("rise time", row.rise_time.unwrap(), m.rise_time.unwrap(), 0.01);
        close("settling time", row.settling_time.unwrap(), m.settling_time.unwrap(), 0.01);
        if zeta < 1.0 {
            // 100 exp(−πζ/√(1−ζ²)) = 16.3 % for ζ = 0.5
            close("overshoot", row.overshoot.unwrap(), m.overshoot, 0.01);
        } else {
            assert!(row.overshoot.unwrap() < 1e-6 && m.overshoot == 0.0);
        }
    }
}

#[test]
fn pd_steady_state_error_under_a_constant_disturbance_is_the_final_value() {
    let s = one_joint_scenario(
        "ess",
        0.0,
        r#"
[simulation]
duration = 1.5
dt = 1e-4
[controller]
type = "pd"
[controller.tune]
omega = 20.0
[reference]
target = 0.1
[disturbance]
torque = 3.0
"#,
    );
    let out = Simulator::new(&s).run();
    let row = &summarize(&s, &out)[0];
    // r² d / (K K_p), joint side
    let ActuatorSpec::Motor(m) = &s.actuators[0] else { panic!("a DC motor") };
    let r = 1.0 / m.gear_ratio;
    let want = r * r * 3.0 / (m.torque_constant / m.resistance * row.kp);
    close("predicted e_ss", row.ess_predicted, want, 1e-12);
    close("simulated e_ss", row.ess_simulated, want, 0.01);
}

#[test]
fn current_state_motor_converges_to_the_reduced_one_as_inductance_vanishes() {
    let body = r#"
[simulation]
duration = 0.3
dt = 1e-5
[controller]
type = "pd"
[controller.tune]
omega = 20.0
[reference]
target = 0.1
"#;
    let reduced = {
        let s = one_joint_scenario("la0", 0.0, body);
        Simulator::new(&s).run().trace.q[0].clone()
    };
    let mut diffs = Vec::new();
    for (i, la) in [1e-3, 1e-4].into_iter().enumerate() {
        let s = one_joint_scenario(&format!("la{i}"), la, body);
        let out = Simulator::new(&s).run();
        assert!(out.failure.is_none());
        let d = out.trace.q[0].iter().zip(&reduced).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        diffs.push(d);
    }
    // the difference shrinks with L_a (first order in the electrical time constant L_a/R_a)
    assert!(diffs[1] < diffs[0] / 5.0, "max |Δq| for L_a = 1e-3, 1e-4: {diffs:?}");
    eprintln!("L_a convergence: max |Δq| {diffs:?}");
    assert!(diffs[1] < 1e-3 * 0.1, "{diffs:?}");
}

/// No control at all: the commands stay zero (the torque sources apply nothing).
struct Off;

impl servolab::control::Controller for Off {
    fn name(&self) -> &str {
        "off"
    }
    fn update(&mut self, _: &servolab::control::ControlInput, _: f64, u: &mut [f64]) {
        u.fill(0.0);
    }
    fn reset(&mut self) {}
}

fn planar2(tag: &str, body: &str) -> Scenario {
    parse_scenario(&format!("model = \"builtin:planar2\"\n{body}"), &dir(tag)).unwrap()
}

#[test]
fn rk4_converges_at_fourth_order() {
    // an uncontrolled double pendulum swinging under gravity: smooth, no friction
    let run = |dt: f64| {
        let s = planar2(
            "rk4",
            &format!(
                r#"
[simulation]
duration = 2.0
dt = {dt:e}
integrator = "rk4"
control_rate = 10.0
[initial]
q = [0.3, -0.2]
qd = [0.5, 0.0]
[controller]
type = "p"
kp = 1.0
[reference]
target = [0.0, 0.0]
"#
            ),
        );
        let out = Simulator::with_controller(&s, Box::new(Off)).run();
        assert!(out.failure.is_none());
        out.trace.q.concat()
    };
    let reference = run(1e-4);
    // the largest error over the recorded samples (every 0.1 s)
    let err = |dt: f64| run(dt).iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    // (at dt = 0.02 … 0.005 the ratios are still pre-asymptotic: 16, 10, 13)
    let (e1, e2, e3) = (err(0.0025), err(0.00125), err(0.000625));
    let order1 = (e1 / e2).log2();
    let order2 = (e2 / e3).log2();
    assert!((order1 - 4.0).abs() < 0.3 && (order2 - 4.0).abs() < 0.3, "orders {order1} {order2} ({e1} {e2} {e3})");
}

#[test]
fn energy_is_conserved_without_damping_control_or_gravity() {
    for (integrator, tol) in [("rk4", 1e-9), ("semi-implicit-euler", 2e-3), ("dormand-prince45", 1e-6)] {
        let s = planar2(
            "energy",
            &format!(
                r#"
gravity = [0.0, 0.0, 0.0]
[simulation]
duration = 2.0
dt = 1e-3
integrator = "{integrator}"
[initial]
q = [0.3, -0.2]
qd = [1.5, -2.0]
[controller]
type = "p"
kp = 1.0
[reference]
target = [0.0, 0.0]
"#
            ),
        );
        let out = Simulator::with_controller(&s, Box::new(Off)).run();
        assert!(out.failure.is_none());
        let mut data = Data::new(&s.model);
        let tr = &out.trace;
        let mut energy = |i: usize| {
            let q = [tr.q[0][i], tr.q[1][i]];
            let qd = [tr.qd[0][i], tr.qd[1][i]];
            dynamics::kinetic_energy(&s.model, &mut data, &q, &qd, true)
        };
        let e0 = energy(0);
        let drift = (0..tr.len()).map(|i| (energy(i) / e0 - 1.0).abs()).fold(0.0, f64::max);
        assert!(drift < tol, "{integrator}: relative energy drift {drift:e}");
    }
}

#[test]
fn an_unstable_gain_set_stops_the_run_with_its_cause_and_keeps_the_trace() {
    // K_i far beyond the Routh–Hurwitz bound, and no voltage limit to hold it in a limit cycle
    let s = one_joint_limited(
        "unstable",
        0.0,
        None,
        r#"
[simulation]
duration = 20.0
dt = 1e-4
[controller]
type = "pid"
anti_windup = "none"
kp = 1.0
kd = 0.01
ki = 500.0
[reference]
target = 0.1
"#,
    );
    let d = s.controller.gains[0];
    let ActuatorSpec::Motor(m) = &s.actuators[0] else { panic!() };
    let (k, b) = (m.torque_constant / m.resistance, m.viscous_friction + m.torque_constant * m.back_emf / m.resistance);
    let mut data = Data::new(&s.model);
    let j = m.rotor_inertia + dynamics::crba(&s.model, &mut data, &[0.0])[(0, 0)] / (m.gear_ratio * m.gear_ratio);
    assert!(d.ki > (b + k * d.kd) * d.kp / j, "the gains must break the Routh bound");
    let out = Simulator::new(&s).run();
    let f = out.failure.expect("diverges");
    assert_eq!(f.joint, Some(0));
    assert!(f.time > 0.0 && f.time < 20.0);
    assert!(!out.trace.is_empty() && out.trace.time.last().unwrap() <= &f.time);
}

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios").join(name)
}

#[test]
fn adaptive_integration_gets_through_coulomb_friction() {
    let text = std::fs::read_to_string(example("puma-pd-step.toml")).unwrap();
    let base = example("");
    let rk4 = parse_scenario(&text, &base).unwrap();
    let dp = parse_scenario(
        &servolab::scenario::with_override(&text, "simulation.rtol", 1e-8)
            .unwrap()
            .replace("integrator = \"rk4\"", "integrator = \"dormand-prince45\""),
        &base,
    )
    .unwrap();
    assert_eq!(dp.simulation.integrator, servolab::sim::IntegratorKind::DormandPrince45);
    let a = Simulator::new(&rk4).run();
    let b = Simulator::new(&dp).run();
    assert!(a.failure.is_none() && b.failure.is_none(), "{:?} {:?}", a.failure, b.failure);
    // bounded work: far fewer steps than a stalled integrator would take
    assert!(b.stats.steps < 200_000, "{:?}", b.stats);
    for k in 0..6 {
        let (qa, qb) = (a.trace.q[k].last().unwrap(), b.trace.q[k].last().unwrap());
        assert!((qa - qb).abs() < 1e-4, "joint {k}: rk4 {qa}, dopri {qb}");
    }
}

/// Runs `reference` (a `[reference]` table) on the one-joint arm (no gravity, no Coulomb
/// friction) with a PD tuned at ω = 30 rad/s, ζ = 1, derivative on the measurement, and checks
/// the recorded reference is the scenario's trajectory at the recorded times, the arm ends at
/// the target, and its lag stays below 2 v_peak/ω, `v_peak` the motion's peak speed. The
/// bound: the loop's error is E = s(s + 2ω)/(s + ω)² R = (s + 2ω)/(s + ω)² · (velocity), whose
/// impulse response e^{−ωt}(1 + ωt) is positive, so its L1 norm is its DC gain 2/ω and
/// |e(t)| ≤ 2/ω · max |q̇_ref| for any reference (a long ramp comes close to it), plus the
/// sampled controller's delay. Returns the largest tracking error [rad].
fn tracks(tag: &str, reference: &str, duration: f64, v_peak: f64) -> f64 {
    let (omega, zeta) = (30.0, 1.0);
    let s = one_joint_scenario(
        tag,
        0.0,
        &format!(
            "[simulation]\nduration = {duration}\ndt = 1e-4\n[controller]\ntype = \"pd\"\n[controller.tune]\n\
             omega = {omega}\nzeta = {zeta}\nsamples = 50\n{reference}"
        ),
    );
    let traj = &s.reference.trajectory;
    assert!(traj.duration() < duration - 0.3, "{tag}: the run should outlast the motion");
    let out = Simulator::new(&s).run();
    assert!(out.failure.is_none(), "{tag}: {:?}", out.failure);
    let tr = &out.trace;
    let (mut q, mut qd, mut qdd) = ([0.0], [0.0], [0.0]);
    let (mut worst, mut fastest) = (0.0f64, 0.0f64);
    for (i, &t) in tr.time.iter().enumerate() {
        traj.sample(t, &mut q, &mut qd, &mut qdd);
        assert_eq!(tr.reference[0][i], q[0], "{tag}: reference at t = {t}");
        worst = worst.max((tr.q[0][i] - q[0]).abs());
        fastest = fastest.max(qd[0].abs());
    }
    assert!(fastest <= v_peak * (1.0 + 1e-12), "{tag}: the reference reaches {fastest} rad/s");
    // plus one control period of the zero-order hold at the peak speed
    let period = s.simulation.control_period.unwrap();
    let bound = 2.0 * v_peak / omega + v_peak * period;
    assert!(worst < bound, "{tag}: largest tracking error {worst} rad, bound {bound} rad");
    let end = tr.q[0].last().unwrap();
    assert!((end - s.reference.target[0]).abs() < 1e-3, "{tag}: ends at {end}, target {:?}", s.reference.target);
    // the summary measures the response to the final target from t = 0
    let row = &summarize(&s, &out)[0];
    assert!(row.ess_simulated.abs() < 1e-3, "{tag}: {row:?}");
    worst
}

#[test]
fn lspb_and_via_references_are_recorded_as_sampled_and_tracked() {
    // a 0.5 rad trapezoid in 0.6 s with 0.2 s blends: cruise Δ/(T − t_b) = 1.25 rad/s
    let lspb = tracks("lspb", "[reference]\ntype = \"lspb\"\nduration = 0.6\nblend = 0.2\ntarget = 0.5", 1.0, 1.25);
    // out and back through three points at 1.5 rad/s (segments of 0.2, 0.33 and 0.4 s)
    let via = tracks(
        "via",
        "[reference]\ntype = \"via\"\npoints = [[0.3], [-0.2], [0.4]]\nmax_velocity = 1.5\nacceleration_time = 0.2",
        1.6,
        1.5,
    );
    assert!(lspb > 0.0 && via > 0.0, "the reference moves ahead of the arm");
}
