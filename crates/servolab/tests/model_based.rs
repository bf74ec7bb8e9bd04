//! Model-based control (issue 6) against the physics it claims: computed torque with the exact
//! model turns every joint into ë + K_d ė + K_p e = 0, so on a smooth quintic it tracks to the
//! simulator's accuracy (the zero-order hold of the command over a step, first order in the
//! step); with a 20 % mass error the PD's response to the unmodelled torque bounds the error;
//! PD + gravity holds a target with zero error while plain PD leaves docs/theory.md §4's
//! e_ss = r² g / (K K_p), and a wrong payload leaves the same formula with the unmodelled
//! gravity; feedforward + PD tracks better than PID of the same ζ, ω; bad input is named.
//!
//! The measured numbers are printed (`cargo test --test model_based -- --nocapture`).

use servolab::dynamics;
use servolab::scenario::{parse_scenario, ActuatorSpec, ControllerKind, Scenario};
use servolab::sim::{RunOutput, Simulator};
use servolab::study::summarize;
use servolab::{Data, Error, InputError};
use std::path::{Path, PathBuf};

// ---------------------------------------------------------------------------------------
// Robots and runs

/// A scratch directory for the files the tests write, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("servolab-model-based-{tag}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
    fn path(&self) -> &Path {
        &self.0
    }
    fn write(&self, name: &str, text: &str) -> PathBuf {
        let p = self.0.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

/// The UR5 of example-robot-data: no drives, so every joint is an ideal torque source
/// limited by its URDF effort (150 N·m for the first three joints, 28 N·m for the wrist).
fn ur5_head() -> String {
    let p = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf/ur5_robot.urdf"));
    format!("model = {:?}\n", p.to_string_lossy())
}

/// The UR5's start and quintic target [rad]: every joint moves 0.3–0.5 rad.
const UR5_Q0: &str = "[0.0, -1.2, 1.0, -1.0, -1.57, 0.0]";
const UR5_TARGET: &str = "[0.5, -0.8, 1.5, -0.5, -1.0, 0.5]";

/// The Puma 560's nominal pose (the toolbox's qn, joint 3 as −π) and a target 0.3–0.5 rad away.
const PUMA_Q0: &str = "[0.0, 0.7853981633974483, -3.141592653589793, 0.0, 0.7853981633974483, 0.0]";
const PUMA_TARGET: &str = "[0.4, 1.1, -2.7, 0.5, 1.2, 0.5]";

/// Writes into `dir` the drives file `puma-frictionless.toml`: the built-in Puma 560's own
/// drives (examples/puma560.toml: the Robotics Toolbox's J_m, B_m, N and the header's K_t, K_b,
/// R_a, V_max), each repeated with its Coulomb friction set to 0 (a drives file modifies the
/// model's drive field by field: T_c± = 0 must be written), and returns the scenario head
/// that loads the Puma with it.
fn frictionless_puma(dir: &TempDir) -> String {
    let m = servolab::model::load("builtin:puma560", &Default::default()).unwrap();
    let mut t = String::from("# the built-in Puma 560's drives without Coulomb friction\n");
    for j in m.joints() {
        let d = j.drive.as_ref().unwrap();
        assert!(d.coulomb_pos > 0.0 && d.coulomb_neg < 0.0, "the Puma's own drives have Coulomb friction");
        t += &format!(
            "[drives.{}]\nrotor_inertia = {:?}\nviscous_friction = {:?}\ngear_ratio = {:?}\ntorque_constant = {:?}\n\
             back_emf = {:?}\nresistance = {:?}\nvoltage_limit = {:?}\ncoulomb_pos = 0.0\ncoulomb_neg = 0.0\n\n",
            j.name,
            d.rotor_inertia,
            d.viscous_friction,
            d.gear_ratio,
            d.torque_constant.unwrap(),
            d.back_emf.unwrap(),
            d.resistance.unwrap(),
            d.voltage_limit.unwrap()
        );
    }
    dir.write("puma-frictionless.toml", &t);
    "model = \"builtin:puma560\"\ndrives = \"puma-frictionless.toml\"\n".into()
}

/// A scenario: `head` (model and drives), 1.5 s at `rate` ("1000.0" or "\"continuous\"") and
/// step `dt`, from `q0` along a 1 s quintic to `target` (then 0.5 s of hold), `law` tuned
/// with ω = 40 rad/s, ζ = 1, and `extra` appended (a `[controller.model]`, a `[payload]`).
fn quintic(head: &str, rate: &str, dt: f64, q0: &str, target: &str, law: &str, extra: &str) -> String {
    format!(
        "{head}[simulation]\nduration = 1.5\ndt = {dt:e}\ncontrol_rate = {rate}\nrecord_rate = 1000.0\n\
         [initial]\nq = {q0}\n[controller]\ntype = \"{law}\"\n[controller.tune]\nomega = 40.0\nzeta = 1.0\n\
         [reference]\ntype = \"quintic\"\ntarget = {target}\nduration = 1.0\n{extra}"
    )
}

fn parse_in(text: &str, dir: &Path) -> Scenario {
    parse_scenario(text, dir).unwrap_or_else(|e| panic!("{e}\n---\n{text}"))
}

/// Runs `s` to its end; the run must complete.
fn run(s: &Scenario) -> RunOutput {
    let out = Simulator::new(s).run();
    assert!(out.failure.is_none(), "{}: {:?}", s.name, out.failure);
    out
}

/// Largest |e_k| over the trace, per joint [rad].
fn max_error_joint(out: &RunOutput) -> Vec<f64> {
    out.trace.error.iter().map(|e| e.iter().fold(0.0f64, |a, x| a.max(x.abs()))).collect()
}

fn max_error(out: &RunOutput) -> f64 {
    max_error_joint(out).into_iter().fold(0.0, f64::max)
}

/// Nothing saturated: every command stayed strictly inside its limit.
fn assert_unsaturated(s: &Scenario, out: &RunOutput) {
    for (k, j) in summarize(s, out).iter().enumerate() {
        assert_eq!(j.saturated_fraction, 0.0, "{}: joint {} saturated", s.name, k + 1);
        if let Some(l) = out.trace.command_limit[k] {
            assert!(j.peak_voltage < 0.9 * l, "{}: joint {} peak {} near its limit {l}", s.name, k + 1, j.peak_voltage);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Computed torque, exact model

/// With the exact model the closed loop is ë + K_d ė + K_p e = 0 for e(0) = ė(0) = 0: e ≡ 0.
/// What is left is the simulator's: the command is computed once per step and held over it
/// (a zero-order hold, even with control_rate = "continuous", which samples at every
/// integrator step), so the held torque lags the reference's by about τ̇ h / 2 — an error
/// first order in the hold h, far above RK4's O(h⁴). Measured (max |e| over the run, rad):
///
/// | hold h | UR5 | Puma 560 (no Coulomb) |
/// |---|---|---|
/// | 1 kHz (h = 1 ms, dt = 1e-4) | 1.07e-5 | 4.76e-5 |
/// | continuous, dt = 1e-4 | 1.08e-6 | 4.77e-6 |
/// | continuous, dt = 1e-5 | 1.08e-7 | 4.77e-7 |
///
/// so 1e-6 rad needs the continuous controller at dt = 1e-5, and each tenfold shorter hold
/// gives a tenfold smaller error (checked: the ratios lie in [8, 12]).
#[test]
fn computed_torque_with_the_exact_model_tracks_a_quintic_to_the_simulators_accuracy() {
    let dir = TempDir::new("ct-exact");
    let puma = frictionless_puma(&dir);
    let ur5 = ur5_head();
    for (robot, head, q0, target) in [("ur5", &ur5, UR5_Q0, UR5_TARGET), ("puma", &puma, PUMA_Q0, PUMA_TARGET)] {
        let mut errors = Vec::new();
        for (rate, dt) in [("1000.0", 1e-4), ("\"continuous\"", 1e-4), ("\"continuous\"", 1e-5)] {
            let s = parse_in(&quintic(head, rate, dt, q0, target, "computed-torque", ""), dir.path());
            assert_eq!(s.controller.kind, ControllerKind::ComputedTorque);
            if robot == "ur5" {
                let limits: Vec<Option<f64>> = s
                    .actuators
                    .iter()
                    .map(|a| match a {
                        ActuatorSpec::Torque(t) => t.limit,
                        ActuatorSpec::Motor(_) => panic!("the UR5 has no drives"),
                    })
                    .collect();
                assert_eq!(limits, [150.0, 150.0, 150.0, 28.0, 28.0, 28.0].map(Some));
            } else {
                assert!(s.model.joints().iter().all(|j| j.drive.as_ref().unwrap().coulomb_pos == 0.0));
            }
            // the gains: K_p = ω², K_d = 2ζω per joint
            assert!(s.controller.gains.iter().all(|g| g.kp == 1600.0 && g.kd == 80.0 && g.ki == 0.0));
            let out = run(&s);
            assert_unsaturated(&s, &out);
            println!(
                "{robot}: computed torque, exact model, control_rate {rate}, dt {dt:e}: max |e| = {:.3e} rad",
                max_error(&out)
            );
            errors.push(max_error(&out));
        }
        assert!(errors[2] <= 1e-6, "{robot}: continuous at dt = 1e-5: max |e| = {:e} rad", errors[2]);
        for (coarse, fine) in [(errors[0], errors[1]), (errors[1], errors[2])] {
            let ratio = coarse / fine;
            assert!((8.0..=12.0).contains(&ratio), "{robot}: tenfold shorter hold, error ratio {ratio} (first order)");
        }
    }
}

// ---------------------------------------------------------------------------------------
// Computed torque, 20 % mass error

/// With every link mass and inertia × s in the controller's model (rotors exact), the loop is
///
///   ë + K_d ė + K_p e = w,   w = M̂(q)⁻¹ [(M − M̂) q̈ + (n − n̂)] = (1 − s) M̂(q)⁻¹ τ_rb(q, q̇, q̈)
///
/// (τ_rb the true rigid-body inverse dynamics: everything the links do is linear in their
/// inertias). For ζ = 1 the impulse response t e^{−ωt} is positive with integral 1/ω², so from
/// rest |e_k(t)| ≤ sup |w_k| / ω². The test evaluates w along the reference (q ≈ q_d to
/// ~1e-3 rad) and asserts max |e_k| ≤ 1.05 · sup |w_k| / ω² + the exact-model error of the
/// same run settings (the hold's share), per joint; that the error is more than 100× the
/// exact one; and that at rest at the end it matches `summarize`'s
/// e_ss = K_p⁻¹ M̂⁻¹ (g − ĝ) within 1 % of the largest joint's.
#[test]
fn a_twenty_percent_mass_error_keeps_the_computed_torque_error_bounded() {
    let dir = TempDir::new("ct-mass");
    let puma = frictionless_puma(&dir);
    let ur5 = ur5_head();
    for (robot, head, q0, target) in [("ur5", &ur5, UR5_Q0, UR5_TARGET), ("puma", &puma, PUMA_Q0, PUMA_TARGET)] {
        let text = |extra: &str| quintic(head, "\"continuous\"", 1e-4, q0, target, "computed-torque", extra);
        let exact = max_error(&run(&parse_in(&text(""), dir.path())));
        for scale in [1.2, 0.8] {
            let s = parse_in(&text(&format!("[controller.model]\nmass_scale = {scale}\n")), dir.path());
            assert_eq!(s.controller.model_error.mass_scale, scale);
            let cm = s.controller.model.as_ref().unwrap();
            assert!((cm.moving_mass() - scale * s.model.moving_mass()).abs() < 1e-9);
            let out = run(&s);
            assert_unsaturated(&s, &out);

            // sup |w_k| along the reference
            let n = s.model.nv();
            let (mut qd, mut qdd, mut q) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            let (mut dtrue, mut dctl) = (Data::new(&s.model), Data::new(cm));
            let mut w_max = vec![0.0f64; n];
            for &t in &out.trace.time {
                s.reference.trajectory.sample(t, &mut q, &mut qd, &mut qdd);
                let tau = nalgebra::DVector::from_column_slice(dynamics::rnea(&s.model, &mut dtrue, &q, &qd, &qdd));
                let m_hat = dynamics::crba_with_drives(cm, &mut dctl, &q).clone();
                let w = m_hat.lu().solve(&tau).unwrap() * (1.0 - scale);
                for k in 0..n {
                    w_max[k] = w_max[k].max(w[k].abs());
                }
            }
            let per_joint = max_error_joint(&out);
            let omega2 = 1600.0;
            for k in 0..n {
                let bound = 1.05 * w_max[k] / omega2 + exact;
                assert!(
                    per_joint[k] <= bound,
                    "{robot} × {scale}: joint {}: max |e| {:e} > bound {bound:e}",
                    k + 1,
                    per_joint[k]
                );
            }
            let worst = max_error(&out);
            assert!(worst > 100.0 * exact, "{robot} × {scale}: {worst:e} vs exact {exact:e}");
            // at rest: the summary's prediction, linear (M̂ and g − ĝ at the target, where the
            // arm rests ~1e-3 rad away), within 1 % of the largest error
            let rows = summarize(&s, &out);
            let largest = rows.iter().map(|r| r.ess_predicted.abs()).fold(0.0, f64::max);
            for (k, row) in rows.iter().enumerate() {
                assert_eq!(row.controller, "computed-torque");
                let got = out.trace.error[k].last().unwrap();
                assert!(
                    (got - row.ess_predicted).abs() <= 0.01 * largest,
                    "{robot} × {scale}: joint {}: e_ss {got:e}, predicted {:e}",
                    k + 1,
                    row.ess_predicted
                );
            }
            let bound_max = (0..n).map(|k| 1.05 * w_max[k] / omega2 + exact).fold(0.0, f64::max);
            println!(
                "{robot}: computed torque, mass × {scale}: max |e| = {worst:.3e} rad (exact model {exact:.3e}, bound \
                 {bound_max:.3e}), final |e| = {:.3e}",
                rows.iter().map(|r| r.ess_simulated.abs()).fold(0.0, f64::max)
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// PD + gravity at rest

/// A step of a few hundredths of a radian on every joint of the frictionless Puma, held for
/// 2 s at 1 kHz, tuned ω = 40 rad/s: `law` and `extra` (a payload, a `[controller.model]`).
fn puma_step(head: &str, law: &str, extra: &str) -> String {
    format!(
        "{head}[simulation]\nduration = 2.0\ndt = 1e-4\n[initial]\nq = {PUMA_Q0}\n[controller]\ntype = \"{law}\"\n\
         [controller.tune]\nomega = 40.0\n[reference]\ntype = \"step\"\n\
         target = [0.03, 0.8154, -3.1116, 0.03, 0.8154, 0.03]\n{extra}"
    )
}

/// e_ss = r² D / (K K_p) (docs/theory.md §4) for joint k of `s` with the DC motor's r = 1/N,
/// K = K_t / R_a and the scenario's K_p, D the load torque [N·m] the loop is left with.
fn theory_ess(s: &Scenario, k: usize, load: f64) -> f64 {
    let ActuatorSpec::Motor(m) = &s.actuators[k] else { panic!("the Puma has motors") };
    let r = 1.0 / m.gear_ratio;
    r * r * load / (m.torque_constant / m.resistance * s.controller.gains[k].kp)
}

#[test]
fn pd_gravity_holds_the_target_exactly_where_pd_leaves_the_predicted_error() {
    let dir = TempDir::new("pd-gravity");
    let head = frictionless_puma(&dir);
    let n = 6;

    // PD + gravity: zero error at rest
    let s = parse_in(&puma_step(&head, "pd-gravity", ""), dir.path());
    let out = run(&s);
    let rows = summarize(&s, &out);
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row.ess_predicted, 0.0, "exact model");
        assert!(row.ess_simulated.abs() <= 1e-6, "pd-gravity joint {}: final e = {:e}", k + 1, row.ess_simulated);
    }
    let final_pdg = rows.iter().map(|r| r.ess_simulated.abs()).fold(0.0, f64::max);

    // plain PD with the same gains: r² g / (K K_p)
    let pd = parse_in(&puma_step(&head, "pd", ""), dir.path());
    for k in 0..n {
        assert_eq!(pd.controller.gains[k], s.controller.gains[k], "the same design's PD gains");
    }
    let out = run(&pd);
    let rows = summarize(&pd, &out);
    let g = dynamics::gravity(&pd.model, &mut Data::new(&pd.model), &pd.reference.target).to_vec();
    let mut worst_pd: f64 = 0.0;
    for (k, row) in rows.iter().enumerate() {
        let want = theory_ess(&pd, k, g[k]);
        assert!((row.ess_predicted - want).abs() <= 1e-12 * want.abs().max(1e-12), "summary: {}", row.ess_predicted);
        // the prediction takes g at the target, the arm rests e away from it: 1 %
        if want.abs() > 1e-6 {
            assert!(
                (row.ess_simulated - want).abs() <= 0.01 * want.abs(),
                "pd joint {}: e_ss simulated {:e}, predicted {want:e}",
                k + 1,
                row.ess_simulated
            );
        } else {
            assert!(row.ess_simulated.abs() <= 1e-6, "pd joint {}: {:e}", k + 1, row.ess_simulated);
        }
        worst_pd = worst_pd.max(row.ess_simulated.abs());
    }

    // PD + gravity unaware of a 3 kg payload 0.1 m out on the tool frame: the payload's gravity
    // torque Δg is the load left, e_ss = r² Δg / (K K_p)
    let payload = "[payload]\nmass = 3.0\ncom = [0.0, 0.0, 0.1]\n[controller.model]\npayload_mass = 0.0\n";
    let wrong = parse_in(&puma_step(&head, "pd-gravity", payload), dir.path());
    assert_eq!(wrong.controller.model_error.payload_mass, 0.0);
    let bare = servolab::model::load("builtin:puma560", &Default::default()).unwrap();
    let g_with = dynamics::gravity(&wrong.model, &mut Data::new(&wrong.model), &wrong.reference.target).to_vec();
    let g_without = dynamics::gravity(&bare, &mut Data::new(&bare), &wrong.reference.target).to_vec();
    let out = run(&wrong);
    let rows = summarize(&wrong, &out);
    let mut worst_payload: f64 = 0.0;
    for (k, row) in rows.iter().enumerate() {
        let want = theory_ess(&wrong, k, g_with[k] - g_without[k]);
        assert!(
            (row.ess_predicted - want).abs() <= 1e-9 * want.abs().max(1e-9),
            "summary {:e} vs {want:e}",
            row.ess_predicted
        );
        if want.abs() > 1e-6 {
            assert!(
                (row.ess_simulated - want).abs() <= 0.01 * want.abs(),
                "wrong payload, joint {}: e_ss simulated {:e}, predicted {want:e}",
                k + 1,
                row.ess_simulated
            );
        } else {
            assert!(row.ess_simulated.abs() <= 1e-6);
        }
        worst_payload = worst_payload.max(row.ess_simulated.abs());
    }
    assert!(worst_payload > 1e-4, "the payload must show: {worst_payload:e}");
    // the same payload known to the controller (payload_mass defaults to the real one)
    let known = parse_in(&puma_step(&head, "pd-gravity", "[payload]\nmass = 3.0\ncom = [0.0, 0.0, 0.1]\n"), dir.path());
    assert_eq!(known.controller.model_error.payload_mass, 3.0);
    let rows = summarize(&known, &run(&known));
    assert!(rows.iter().all(|r| r.ess_simulated.abs() <= 1e-6 && r.ess_predicted == 0.0));
    println!(
        "puma step, frictionless: final |e| pd-gravity {final_pdg:.3e}, pd {worst_pd:.3e}, pd-gravity with an \
         unknown 3 kg payload {worst_payload:.3e} rad"
    );
}

// ---------------------------------------------------------------------------------------
// Feedforward + PD against PID

/// On the same quintic at 1 kHz, with the same ζ = 1, ω = 40 rad/s design: feedforward + PD
/// (the design's PD gains) beats the design's PID on the real Puma (Coulomb friction
/// included, compensated by the feedforward by the sign of q̇_d) and on the frictionless one,
/// where its error with the exact model is small.
#[test]
fn feedforward_tracks_better_than_pid_of_the_same_design() {
    let dir = TempDir::new("feedforward");
    let frictionless = frictionless_puma(&dir);
    let real = "model = \"builtin:puma560\"\n".to_string();
    for (robot, head, small) in [("puma", &real, None), ("puma without Coulomb friction", &frictionless, Some(1e-4))] {
        let mut errors = Vec::new();
        for law in ["pid", "feedforward", "pd-gravity", "computed-torque"] {
            let s = parse_in(&quintic(head, "1000.0", 1e-4, PUMA_Q0, PUMA_TARGET, law, ""), dir.path());
            let out = run(&s);
            assert_unsaturated(&s, &out);
            errors.push(max_error(&out));
            println!("{robot}, quintic at 1 kHz: {law}: max |e| = {:.3e} rad", max_error(&out));
        }
        assert!(errors[1] < errors[0] / 10.0, "{robot}: feedforward {:e} vs pid {:e}", errors[1], errors[0]);
        assert!(errors[3] < errors[0] / 10.0, "{robot}: computed torque {:e} vs pid {:e}", errors[3], errors[0]);
        if let Some(small) = small {
            assert!(errors[1] <= small, "{robot}: feedforward, exact model: {:e}", errors[1]);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Bad input

fn input(e: Error) -> InputError {
    match e {
        Error::Input(e) => e,
        other => panic!("expected an input error, got {other}"),
    }
}

/// The error of `text`: its key, line and words.
fn bad(text: &str, dir: &Path, key: &str, line: usize, words: &[&str]) {
    let e = input(parse_scenario(text, dir).expect_err(text));
    assert_eq!((e.item.as_str(), e.line), (key, Some(line)), "{e}");
    for w in words {
        assert!(e.message.contains(w), "'{w}' not in: {e}");
    }
}

/// A tuned 1 s Puma step with `controller` as the `[controller]` table's body (line 5 on).
fn puma_with(controller: &str) -> String {
    format!(
        "model = \"builtin:puma560\"\n[simulation]\nduration = 1.0\n[controller]\n{controller}\n\
         [reference]\ntarget = [0.02, 0.02, 0.02, 0.0, 0.0, 0.0]\n"
    )
}

#[test]
fn bad_model_based_input_is_named() {
    let dir = TempDir::new("bad");
    let d = dir.path();
    // an unknown type lists all six
    bad(
        &puma_with("type = \"computed_torque\"\n[controller.tune]\nomega = 40.0"),
        d,
        "controller.type",
        5,
        &["\"p\"", "\"pd\"", "\"pid\"", "\"pd-gravity\"", "\"feedforward\"", "\"computed-torque\"", "computed_torque"],
    );
    // ki: no integral action
    bad(
        &puma_with("type = \"computed-torque\"\nkp = 1600.0\nkd = 80.0\nki = 1.0"),
        d,
        "controller.ki",
        8,
        &["computed-torque", "no ki", "integral"],
    );
    // computed torque's kd is a damping: ≥ 0
    bad(&puma_with("type = \"computed-torque\"\nkp = 1600.0\nkd = -1.0"), d, "controller.kd", 7, &["≥ 0", "joint 1"]);
    // derivative with feedforward: the key, its line, the types it applies to
    bad(
        &puma_with("type = \"feedforward\"\nderivative = \"error\"\n[controller.tune]\nomega = 40.0"),
        d,
        "controller.derivative",
        6,
        &["applies to type = \"p\", \"pd\" or \"pid\" only", "found type \"feedforward\""],
    );
    bad(
        &puma_with("type = \"pd-gravity\"\nkp = 5.0\nkd = 0.1\nanti_windup = \"clamp\""),
        d,
        "controller.anti_windup",
        8,
        &["type = \"pid\" only", "pd-gravity"],
    );
    bad(
        &puma_with("type = \"computed-torque\"\nderivative_filter = 0.01\n[controller.tune]\nomega = 40.0"),
        d,
        "controller.derivative_filter",
        6,
        &["\"p\", \"pd\" or \"pid\""],
    );
    // [controller.model] with pid
    bad(
        &puma_with("type = \"pid\"\n[controller.tune]\nomega = 40.0\n[controller.model]\nmass_scale = 1.2"),
        d,
        "controller.model",
        8,
        &["\"pd-gravity\", \"feedforward\" or \"computed-torque\" only", "found type \"pid\""],
    );
    // mass_scale = 0, payload_mass < 0
    bad(
        &puma_with("type = \"computed-torque\"\n[controller.tune]\nomega = 40.0\n[controller.model]\nmass_scale = 0"),
        d,
        "controller.model.mass_scale",
        9,
        &["> 0", "found 0"],
    );
    bad(
        &puma_with("type = \"pd-gravity\"\n[controller.tune]\nomega = 40.0\n[controller.model]\npayload_mass = -1.0"),
        d,
        "controller.model.payload_mass",
        9,
        &["≥ 0"],
    );
    bad(
        &puma_with("type = \"pd-gravity\"\n[controller.tune]\nomega = 40.0\n[controller.model]\nmass = 1.0"),
        d,
        "controller.model.mass",
        9,
        &["unknown key `mass`", "mass_scale", "payload_mass"],
    );

    // a model whose last link is massless, with no drive (no rotor inertia): computed torque
    // and feedforward need M(q), whose last diagonal entry is 0; PD + gravity does not
    dir.write(
        "massless-tip.toml",
        "name = \"massless-tip\"\nconvention = \"standard\"\n\
         [[links]]\na = 1.0\nalpha = 0.0\nd = 0.0\ntheta = 0.0\nmass = 1.0\ncom = [-0.5, 0.0, 0.0]\ninertia = [0.0, 0.1, 0.1]\n\
         [[links]]\na = 0.5\nalpha = 0.0\nd = 0.0\ntheta = 0.0\nmass = 0.0\ncom = [0.0, 0.0, 0.0]\ninertia = [0.0, 0.0, 0.0]\n",
    );
    let tip = |law: &str| {
        format!(
            "model = \"massless-tip.toml\"\n[simulation]\nduration = 1.0\n[controller]\ntype = \"{law}\"\nkp = 100.0\nkd = 20.0\n\
             [reference]\ntarget = [0.1, 0.1]\n"
        )
    };
    for law in ["computed-torque", "feedforward"] {
        bad(&tip(law), d, "controller.type", 5, &["needs the inertia moved by joint 2", "rotor_inertia", law]);
    }
    assert!(parse_scenario(&tip("pd-gravity"), d).is_ok());
    assert!(parse_scenario(&tip("pd"), d).is_ok());
    // no type written, computed torque forced: the error is on the [controller] table
    let untyped = "model = \"massless-tip.toml\"\n[simulation]\nduration = 1.0\n[controller.tune]\nomega = 10.0\n\
                   [reference]\ntarget = [0.1, 0.1]\n";
    let e = input(servolab::scenario::parse_scenario_as(untyped, d, ControllerKind::ComputedTorque).unwrap_err());
    assert_eq!((e.item.as_str(), e.line), ("controller.type", Some(4)), "{e}");
    assert!(e.message.contains("needs the inertia moved by joint 2"), "{e}");
}
