//! Scenario files (`servolab::scenario`): the examples load, a minimal file gets the
//! documented defaults, tuned gains are `control::tuning::design`'s for the joint's plant,
//! relative paths resolve against the file's directory, `with_override` edits keys for
//! sweeps, and every kind of bad input is an error naming the file, the key and the line.

use servolab::actuator::TorqueSource;
use servolab::control::tuning::{design, Derivative, DesignOptions, Plant};
use servolab::joint::{self, JointPlant};
use servolab::scenario::{
    load_scenario, parse_scenario, with_override, ActuatorSpec, AntiWindup, ControllerKind, DisturbanceSettings,
    InertiaAt, IntegratorKind, ReferenceKind, Scenario, DEFAULTS, NUMERIC_KEYS,
};
use servolab::trajectory::{PointToPoint, Profile, Trajectory, ViaPath};
use servolab::{model, Data, Error, InputError, Model};
use std::path::{Path, PathBuf};

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios")
}

fn ur5_urdf() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf/ur5_robot.urdf"))
}

/// A scratch directory for files the tests write, removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    /// A directory of its own: tests run in parallel and share tags, so each gets a number.
    fn new(tag: &str) -> Self {
        static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let k = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = std::env::temp_dir().join(format!("servolab-scenario-{tag}-{}-{k}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
    fn write(&self, name: &str, bytes: impl AsRef<[u8]>) -> PathBuf {
        let path = self.0.join(name);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, bytes).unwrap();
        path
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

fn parse(text: &str) -> Scenario {
    parse_scenario(text, &examples()).unwrap_or_else(|e| panic!("{e}\n---\n{text}"))
}

/// The minimal file: model, duration, target and ω; everything else default.
const MINIMAL: &str = r#"model = "builtin:puma560"
[simulation]
duration = 1.5
[reference]
target = [0.03, 0.02, -0.04, 0.05, 0.0, -0.05]
[controller.tune]
omega = 40.0
"#;

fn puma() -> Model {
    model::load("builtin:puma560", &Default::default()).unwrap()
}

/// The design `control::tuning::design` gives joint k with these settings, computed here
/// without the scenario code.
fn reference_design(
    m: &Model,
    k: usize,
    omega: f64,
    zeta: f64,
    step: f64,
    derivative: Derivative,
) -> servolab::control::Design {
    let mut data = Data::new(m);
    let stats = joint::inertia_stats(m, &mut data, 1000, 1);
    let motor = joint::dc_motor(m, k).unwrap();
    let plant = Plant::from_joint(&JointPlant::new(m, k, &motor, stats[k].link_mean));
    let mut opts = DesignOptions::new(omega);
    opts.zeta = zeta;
    opts.step = step;
    opts.pid_derivative = derivative;
    design(&plant, &opts).unwrap()
}

// ---------------------------------------------------------------------------------------
// The examples

const EXAMPLES: [&str; 5] = ["puma-pd-step", "puma-pid-step", "single-joint", "puma-cartesian", "puma-via"];

#[test]
fn every_example_loads() {
    for name in EXAMPLES {
        let path = examples().join(format!("{name}.toml"));
        let s = load_scenario(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(s.name, name);
        assert_eq!(s.path.as_deref(), Some(path.as_path()));
        let n = s.model.nv();
        for v in [&s.initial_q, &s.initial_qd, &s.reference.start, &s.reference.target, &s.disturbance.torque] {
            assert_eq!(v.len(), n, "{name}");
        }
        assert_eq!(s.actuators.len(), n);
        assert_eq!(s.controller.gains.len(), n);
        assert!(s.controller.designs.iter().all(Option::is_some), "{name}: tuned");
        assert_eq!(s.reference.start, s.initial_q);
        assert!(s.actuators.iter().all(|a| matches!(a, ActuatorSpec::Motor(_))), "{name}: drives are DC motors");
    }
}

#[test]
fn the_step_examples_stay_within_the_voltage_limit() {
    for name in ["puma-pd-step", "puma-pid-step"] {
        let s = load_scenario(&examples().join(format!("{name}.toml"))).unwrap();
        assert_eq!(s.simulation.integrator, IntegratorKind::Rk4);
        assert_eq!(s.simulation.dt, 1e-4);
        assert_eq!(s.simulation.control_period, Some(1e-3));
        for (k, d) in s.controller.designs.iter().enumerate() {
            let d = d.as_ref().unwrap();
            let step = s.reference.target[k] - s.reference.start[k];
            assert!(step.abs() <= 0.05 + 1e-12, "{name} joint {k}: {step}");
            assert_eq!(d.step, step);
            assert_eq!((d.zeta, d.omega), (1.0, 40.0));
            let report = if name == "puma-pd-step" { &d.pd } else { &d.pid };
            let v = report.peak_voltage.unwrap();
            assert!(v <= 40.0, "{name} joint {k}: peak {v} V");
            assert!(!d.warnings.iter().any(|w| w.limit == "voltage"), "{name} joint {k}: {:?}", d.warnings);
        }
    }
    let pd = load_scenario(&examples().join("puma-pd-step.toml")).unwrap();
    assert_eq!(pd.controller.kind, ControllerKind::Pd);
    assert_eq!(pd.simulation.duration, 1.0);
    assert!(pd.controller.gains.iter().all(|g| g.ki == 0.0));
    let pid = load_scenario(&examples().join("puma-pid-step.toml")).unwrap();
    assert_eq!(pid.controller.kind, ControllerKind::Pid);
    assert_eq!(pid.simulation.duration, 2.0);
    for (g, d) in pid.controller.gains.iter().zip(&pid.controller.designs) {
        let d = d.as_ref().unwrap();
        assert!((g.ki - d.ki_max / 10.0).abs() <= 1e-12 * g.ki);
    }
}

#[test]
fn the_single_joint_example_is_a_linear_oracle() {
    let s = load_scenario(&examples().join("single-joint.toml")).unwrap();
    let m = &s.model;
    assert_eq!(m.nv(), 1);
    // vertical axis: no gravity torque anywhere; constant J
    let mut data = Data::new(m);
    for q in [-2.0, 0.0, 0.7, 2.9] {
        assert!(servolab::dynamics::gravity(m, &mut data, &[q])[0].abs() < 1e-12);
    }
    let stats = joint::inertia_stats(m, &mut data, 100, 3);
    assert!((stats[0].max - stats[0].min).abs() <= 1e-12 * stats[0].max);
    // the Puma's joint-2 motor, without Coulomb friction
    let ActuatorSpec::Motor(motor) = &s.actuators[0] else { panic!("a DC motor") };
    assert_eq!((motor.gear_ratio, motor.torque_constant, motor.resistance), (107.815, 0.228, 2.1));
    assert_eq!(m.joint(0).drive.as_ref().map(|d| (d.coulomb_pos, d.coulomb_neg)), Some((0.0, 0.0)));
    assert_eq!(s.controller.kind, ControllerKind::Pd);
    assert_eq!(s.simulation.control_period, None);
    let d = s.controller.designs[0].as_ref().unwrap();
    assert_eq!((d.zeta, d.omega), (0.7, 30.0));
    assert!(d.pd.gains.kd > 0.0 && d.warnings.is_empty(), "{:?}", d.warnings);
    assert!(d.pd.peak_voltage.unwrap() < 40.0);
    assert_eq!(s.disturbance.torque, vec![10.0]);
    assert_eq!(s.disturbance.start, 0.5);
}

#[test]
fn the_cartesian_example_solves_its_target_and_carries_a_payload() {
    let s = load_scenario(&examples().join("puma-cartesian.toml")).unwrap();
    let ik = s.reference.ik.as_ref().expect("an IK report");
    assert_eq!(ik.frame, "link6");
    assert!(ik.position_error < 1e-9 && ik.orientation_error < 1e-9);
    let mut data = Data::new(&s.model);
    let x = servolab::kinematics::frame_pose(&s.model, &mut data, &s.reference.target, s.model.default_tool_frame());
    assert!((x.trans - servolab::spatial::Vec3::new(0.5963, -0.0501, 0.7075)).norm() < 1e-9);
    assert_eq!(s.reference.kind, ReferenceKind::Quintic);
    assert_eq!(s.reference.trajectory.duration(), 1.0);
    let p = s.payload.as_ref().unwrap();
    assert_eq!((p.frame.as_str(), p.mass, p.com), ("link6", 1.5, [0.0, 0.0, 0.08]));
    assert!((s.model.total_mass() - puma().total_mass() - 1.5).abs() < 1e-12);
}

// ---------------------------------------------------------------------------------------
// Defaults and resolution

#[test]
fn a_minimal_file_gets_the_documented_defaults() {
    let s = parse(MINIMAL);
    // the literal values of the DEFAULTS table, and the code's copy of it
    assert_eq!(s.name, "scenario");
    assert_eq!(DEFAULTS.name, "scenario");
    let sim = &s.simulation;
    assert_eq!((sim.duration, sim.dt, sim.rtol, sim.atol), (1.5, 1e-4, 1e-6, 1e-9));
    assert_eq!((DEFAULTS.dt, DEFAULTS.rtol, DEFAULTS.atol, DEFAULTS.control_rate), (1e-4, 1e-6, 1e-9, 1000.0));
    assert_eq!(sim.integrator, IntegratorKind::Rk4);
    assert_eq!(DEFAULTS.integrator, IntegratorKind::Rk4);
    assert_eq!(sim.control_period, Some(1e-3));
    assert_eq!(sim.record_period, 1e-3);
    assert_eq!(s.initial_q, vec![0.0; 6]);
    assert_eq!(s.initial_qd, vec![0.0; 6]);
    let c = &s.controller;
    assert_eq!(
        (c.kind, c.derivative, c.derivative_filter, c.anti_windup),
        (ControllerKind::Pid, Derivative::Measurement, 0.0, AntiWindup::Clamp)
    );
    assert_eq!(
        (DEFAULTS.controller, DEFAULTS.derivative, DEFAULTS.derivative_filter, DEFAULTS.anti_windup),
        (ControllerKind::Pid, Derivative::Measurement, 0.0, AntiWindup::Clamp)
    );
    assert_eq!((DEFAULTS.zeta, DEFAULTS.inertia_at, DEFAULTS.ki_margin), (1.0, InertiaAt::Mean, 10.0));
    assert_eq!((DEFAULTS.samples, DEFAULTS.seed), (1000, 1));
    assert_eq!(s.reference.kind, ReferenceKind::Step { at: 0.0 });
    assert_eq!(DEFAULTS.reference, ReferenceKind::Step { at: 0.0 });
    assert_eq!(s.reference.ik, None);
    assert_eq!(s.disturbance, DisturbanceSettings::zero(6));
    assert!(s.disturbance.is_zero());
    assert!(s.payload.is_none());
    assert_eq!(s.model.total_mass(), puma().total_mass());
    // tune defaults: ζ = 1, J_eff's mean over 1000 samples from seed 1, K_i = bound / 10
    for k in 0..6 {
        let d = s.controller.designs[k].as_ref().unwrap();
        assert_eq!(d.zeta, 1.0);
        assert!((c.gains[k].ki - d.ki_max / 10.0).abs() <= 1e-12 * c.gains[k].ki);
    }
}

#[test]
fn tuned_gains_are_the_designs_for_the_joint_plant() {
    let s = parse(MINIMAL);
    let m = puma();
    for k in 0..6 {
        let step = s.reference.target[k];
        let step = if step == 0.0 { 1.0 } else { step };
        let want = reference_design(&m, k, 40.0, 1.0, step, Derivative::Measurement);
        let got = s.controller.designs[k].as_ref().unwrap();
        assert_eq!(got.plant, want.plant, "joint {k}");
        assert_eq!(s.controller.gains[k], want.pid.gains, "joint {k}");
        assert_eq!(got.step, step);
        assert_eq!(got.pd.gains, want.pd.gains);
        assert_eq!(got.pid.derivative, Derivative::Measurement);
    }
    // per-joint ω and ζ, PD, derivative on the error
    let text = MINIMAL.replace("omega = 40.0", "omega = [40, 35, 30, 50, 45, 40]\nzeta = [1, 0.9, 0.8, 1, 1, 0.7]")
        + "[controller]\ntype = \"pd\"\nderivative = \"error\"\n";
    let s = parse(&text);
    let omega = [40.0, 35.0, 30.0, 50.0, 45.0, 40.0];
    let zeta = [1.0, 0.9, 0.8, 1.0, 1.0, 0.7];
    for k in 0..6 {
        let step = if s.reference.target[k] == 0.0 { 1.0 } else { s.reference.target[k] };
        let want = reference_design(&m, k, omega[k], zeta[k], step, Derivative::Error);
        assert_eq!(s.controller.gains[k], want.pd.gains, "joint {k}");
        assert_eq!(s.controller.designs[k].as_ref().unwrap().pid.derivative, Derivative::Error);
    }
    // "p": the PD design's K_p alone
    let s = parse(&(MINIMAL.to_string() + "[controller]\ntype = \"p\"\n"));
    for (g, d) in s.controller.gains.iter().zip(&s.controller.designs) {
        assert_eq!((g.kp, g.kd, g.ki), (d.as_ref().unwrap().pd.gains.kp, 0.0, 0.0));
    }
}

#[test]
fn inertia_at_picks_the_sampled_extreme() {
    let m = puma();
    let mut data = Data::new(&m);
    let stats = joint::inertia_stats(&m, &mut data, 200, 5);
    for (at, pick) in [("min", 0), ("mean", 1), ("max", 2)] {
        let text = MINIMAL.replace(
            "omega = 40.0",
            &format!("omega = 40.0\ninertia_at = \"{at}\"\nsamples = 200\nseed = 5\nki_margin = 4"),
        );
        let s = parse(&text);
        for (k, st) in stats.iter().enumerate() {
            let d = s.controller.designs[k].as_ref().unwrap();
            let want = [st.min, st.mean, st.max][pick];
            assert!((d.plant.inertia - want).abs() <= 1e-12 * want, "{at} joint {k}");
            assert!((s.controller.gains[k].ki - d.ki_max / 4.0).abs() <= 1e-12 * d.ki_max);
        }
    }
}

#[test]
fn joints_without_drives_get_torque_sources_tuned_on_j_equals_d_kk() {
    let dir = TempDir::new("ur5");
    let text = format!(
        "model = {:?}\n[simulation]\nduration = 1\n[reference]\ntarget = [0.1, -0.5, 0.5, 0, 0, 0]\n[controller]\ntype = \"pd\"\n[controller.tune]\nomega = 20\n",
        ur5_urdf().to_string_lossy()
    );
    let path = dir.write("ur5.toml", &text);
    let s = load_scenario(&path).unwrap_or_else(|e| panic!("{e}"));
    let mut data = Data::new(&s.model);
    let stats = joint::inertia_stats(&s.model, &mut data, 1000, 1);
    for (k, st) in stats.iter().enumerate() {
        let effort = s.model.joint(k).limits.effort;
        assert!(effort.is_finite());
        assert_eq!(s.actuators[k], ActuatorSpec::Torque(TorqueSource { limit: Some(effort) }));
        let d = s.controller.designs[k].as_ref().unwrap();
        assert_eq!((d.plant.damping, d.plant.gain, d.plant.gear_ratio), (0.0, 1.0, 1.0));
        assert_eq!(d.plant.inertia, st.link_mean);
        // K_p = ω² J / K with K = 1 [N·m/rad]
        assert!((s.controller.gains[k].kp - 400.0 * st.link_mean).abs() <= 1e-12 * s.controller.gains[k].kp);
    }
}

#[test]
fn given_gains_initial_state_disturbance_and_payload() {
    let text = r#"
model = "builtin:puma560"
gravity = [0.0, 0.0, -9.80665]
[simulation]
duration = 0.5
dt = 2e-4
integrator = "dopri5"
rtol = 1e-8
atol = 1e-10
control_rate = "continuous"
[initial]
q = [0.1, 0.2, -0.3, 0.0, 0.1, 0.0]
qd = 0.5
[controller]
type = "pid"
derivative_filter = 0.002
anti_windup = "back-calculation"
kp = 5.0
kd = [0.1, 0.1, 0.1, 0.02, 0.02, 0.02]
ki = [10, 10, 10, 0, 0, 0]
[reference]
type = "quintic"
duration = 0.3
target = [0.2, 0.3, -0.2, 0.1, 0.2, 0.1]
[disturbance]
torque = [1, 2, 3, 0, 0, 0]
start = 0.1
sine_amplitude = 0.5
sine_frequency = 2.0
[payload]
mass = 2
com = [0, 0, 0.05]
inertia = [1e-3, 1e-3, 1e-3, 0, 0, 0]
"#;
    let s = parse(text);
    assert_eq!(s.model.gravity().z, -9.80665);
    let sim = &s.simulation;
    assert_eq!((sim.integrator, sim.dt, sim.rtol, sim.atol), (IntegratorKind::DormandPrince45, 2e-4, 1e-8, 1e-10));
    assert_eq!(sim.control_period, None);
    assert_eq!(sim.record_period, 1e-3); // continuous: 1000 Hz
    assert_eq!(s.initial_q, vec![0.1, 0.2, -0.3, 0.0, 0.1, 0.0]);
    assert_eq!(s.initial_qd, vec![0.5; 6]);
    let c = &s.controller;
    assert!(c.designs.iter().all(Option::is_none));
    assert_eq!(c.gains[0].kp, 5.0);
    assert_eq!(c.gains[3].kd, 0.02);
    assert_eq!(c.gains[5].ki, 0.0);
    assert_eq!(c.derivative_filter, 0.002);
    // T_t = √(T_i T_d), T_i = K_p/K_i = 0.5 s, T_d = K_d/K_p = 0.02 s, smallest over joints 1–3
    let AntiWindup::BackCalculation { tracking_time } = c.anti_windup else { panic!("{:?}", c.anti_windup) };
    assert!((tracking_time - (0.5f64 * 0.02).sqrt()).abs() < 1e-15);
    assert_eq!(s.reference.kind, ReferenceKind::Quintic);
    assert_eq!(s.reference.trajectory.duration(), 0.3);
    // d(t): nothing before the start, then the constant and the sine from the start
    let d = &s.disturbance;
    assert_eq!(d.at(0.05, 1), 0.0);
    assert!((d.at(0.1, 1) - 2.0).abs() < 1e-15);
    let t = 0.2;
    let want = 3.0 + 0.5 * (std::f64::consts::TAU * 2.0 * (t - 0.1)).sin();
    assert!((d.at(t, 2) - want).abs() < 1e-15);
    let p = s.payload.as_ref().unwrap();
    assert_eq!((p.frame.as_str(), p.mass), ("link6", 2.0));
    assert!((s.model.total_mass() - puma().total_mass() - 2.0).abs() < 1e-12);

    // tracking_time given
    let s = parse(
        &text.replace("anti_windup = \"back-calculation\"", "anti_windup = \"back-calculation\"\ntracking_time = 0.05"),
    );
    assert_eq!(s.controller.anti_windup, AntiWindup::BackCalculation { tracking_time: 0.05 });
    // a default initial q outside 0 is moved into the limits
    let dh = "convention = \"standard\"\n[[links]]\na = 1\nqlim = [0.2, 1.0]\nmass = 1\n[[links]]\na = 1\nqlim = [-2.0, -0.5]\nmass = 1\n";
    let dir = TempDir::new("limits");
    dir.write("two.toml", dh);
    let sc = dir.write(
        "s.toml",
        "model = \"two.toml\"\n[simulation]\nduration = 1\n[reference]\ntarget = [0.5, -1]\n[controller]\ntype = \"pd\"\nkp = 1\nkd = 0.1\n",
    );
    let s = load_scenario(&sc).unwrap();
    assert_eq!(s.initial_q, vec![0.2, -0.5]);
    assert_eq!(s.name, "s");
}

#[test]
fn relative_paths_resolve_against_the_scenario_directory() {
    let dir = TempDir::new("paths");
    let one_joint = std::fs::read_to_string(examples().join("one-joint.toml")).unwrap();
    // the model one level down, the drives file beside it; the scenario in another folder
    dir.write("robots/one.toml", &one_joint);
    dir.write("robots/drives.toml", "[drives.joint1]\ngear_ratio = 50.0\ntorque_constant = 0.1\nresistance = 1.0\n");
    let text = "model = \"../robots/one.toml\"\ndrives = \"../robots/drives.toml\"\n[simulation]\nduration = 1\n\
                [reference]\ntarget = 0.1\n[controller.tune]\nomega = 30\n";
    let path = dir.write("runs/s.toml", text);
    let s = load_scenario(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.model.name(), "one-joint");
    let ActuatorSpec::Motor(m) = &s.actuators[0] else { panic!() };
    assert_eq!((m.gear_ratio, m.torque_constant), (50.0, 0.1)); // the drives file's
                                                                // parse_scenario with the directory given
    let s2 = parse_scenario(text, &dir.0.join("runs")).unwrap();
    assert_eq!(s2.controller.gains, s.controller.gains);
    assert_eq!(s2.path, None);
    // from another directory the same relative path is missing, and the error names it
    let e = input(parse_scenario(text, &dir.0).unwrap_err());
    assert_eq!((e.item.as_str(), e.line), ("model", Some(1)));
    assert!(e.message.contains("robots/one.toml") && e.message.contains("does not exist"), "{e}");
}

// ---------------------------------------------------------------------------------------
// with_override

#[test]
fn with_override_sets_nested_keys_and_lists() {
    let base = std::fs::read_to_string(examples().join("puma-pd-step.toml")).unwrap();
    let lines = base.lines().count();
    // a nested key written in the file
    let t = with_override(&base, "controller.tune.omega", 30.0).unwrap();
    assert_eq!(t.lines().count(), lines, "replaced in place");
    let s = parse(&t);
    assert!(s.controller.designs.iter().all(|d| d.as_ref().unwrap().omega == 30.0));
    // a number replaces a whole list
    let t = with_override(&base, "reference.target", 0.01).unwrap();
    assert_eq!(parse(&t).reference.target, vec![0.01; 6]);
    // simulation.dt, a float in exponent form
    let t = with_override(&base, "simulation.dt", 5e-5).unwrap();
    assert_eq!(parse(&t).simulation.dt, 5e-5);
    // a key the file lacks, in a table it has: added there, the rest of the text kept
    let t = with_override(&base, "controller.tune.ki_margin", 4.0).unwrap();
    assert_eq!(t.lines().count(), lines + 1);
    assert!(t.contains("# PD regulation of the Puma 560"));
    // a table the file lacks
    let t = with_override(&base, "disturbance.torque", 2.5).unwrap();
    assert_eq!(parse(&t).disturbance.torque, vec![2.5; 6]);
    // an integer key
    let t = with_override(&base, "controller.tune.samples", 300.0).unwrap();
    assert!(t.contains("samples = 300 ") && !t.contains("300.0"), "{t}");
    // gains given as a list: kd replaced
    let given = MINIMAL.replace(
        "[controller.tune]\nomega = 40.0\n",
        "[controller]\ntype = \"pd\"\nkp = 5\nkd = [0.1, 0.2, 0.3, 0.1, 0.1, 0.1]\n",
    );
    let t = with_override(&given, "controller.kd", 0.7).unwrap();
    assert!(parse(&t).controller.gains.iter().all(|g| g.kd == 0.7));
    // the line numbers of the rest stay: an error below the edit keeps its line
    let bad = given.replace("kp = 5", "kp = 5\nbogus = 1");
    let line = |t: &str| input(parse_scenario(t, &examples()).unwrap_err()).line;
    assert_eq!(line(&with_override(&bad, "controller.kd", 0.7).unwrap()), line(&bad));
    // every numeric key can be set in the minimal file
    for (key, _) in NUMERIC_KEYS {
        let t = with_override(MINIMAL, key, 1.0).unwrap_or_else(|e| panic!("{key}: {e}"));
        assert!(toml::from_str::<toml::Table>(&t).is_ok(), "{key}:\n{t}");
    }
}

#[test]
fn with_override_rejects_what_is_not_a_numeric_key() {
    for (key, words) in [
        ("simulation.integrator", "not a numeric key"),
        ("model", "not a numeric key"),
        ("reference.cartesian.position", "list of 3"),
        ("controller.foo", "expected a numeric key"),
        ("kd", "expected a numeric key"),
        ("", "expected a numeric key"),
    ] {
        let e = with_override(MINIMAL, key, 1.0).unwrap_err();
        assert_eq!(e.item, key);
        assert!(e.message.contains(words), "{key}: {e}");
        assert!(e.message.contains("controller.tune.omega"), "lists the keys: {e}");
    }
    let e = with_override(MINIMAL, "simulation.dt", f64::NAN).unwrap_err();
    assert!(e.message.contains("finite"), "{e}");
    let e = with_override(MINIMAL, "controller.tune.seed", 1.5).unwrap_err();
    assert!(e.message.contains("integer"), "{e}");
    let e = with_override("model = \n", "simulation.dt", 1.0).unwrap_err();
    assert_eq!(e.line, Some(1), "{e}");
    // a key whose table is not a table
    let e = with_override("simulation = 3\n", "simulation.dt", 1.0).unwrap_err();
    assert!(e.message.contains("not a table"), "{e}");
}

// ---------------------------------------------------------------------------------------
// Bad input: each error names the file, the key and the line

fn input(e: Error) -> InputError {
    match e {
        Error::Input(e) => e,
        other => panic!("expected an input error, found {other:?}"),
    }
}

/// Loads `text` from a file and returns the error, checking it names that file.
fn load_err(text: &[u8]) -> InputError {
    let dir = TempDir::new("bad");
    let path = dir.write("bad.toml", text);
    let e = input(load_scenario(&path).expect_err("bad input"));
    assert_eq!(e.file.as_deref(), Some(path.as_path()), "{e}");
    assert!(e.to_string().starts_with(&path.display().to_string()), "{e}");
    e
}

/// Checks the error of `text` is about `key` at `line` and says `words`.
fn bad(text: &str, key: &str, line: usize, words: &[&str]) {
    let e = load_err(text.as_bytes());
    assert_eq!(e.item, key, "{e}\n---\n{text}");
    assert_eq!(e.line, Some(line), "{e}\n---\n{text}");
    for w in words {
        assert!(e.message.contains(w), "expected '{w}' in: {e}");
    }
}

/// MINIMAL with `old` replaced by `new`.
fn minimal(old: &str, new: &str) -> String {
    assert!(MINIMAL.contains(old), "{old}");
    MINIMAL.replacen(old, new, 1)
}

#[test]
fn unknown_keys_are_named_with_their_line_and_the_allowed_keys() {
    bad(&minimal("[simulation]", "colour = 1\n[simulation]"), "colour", 2, &["unknown key `colour`", "`model`"]);
    bad(&(MINIMAL.to_string() + "[controller]\nkq = 1\n"), "controller.kq", 9, &["`kp`", "`tune`"]);
    bad(&minimal("omega = 40.0", "omega = 40.0\nzeta_ = 1"), "controller.tune.zeta_", 8, &["`zeta`", "`ki_margin`"]);
    bad(&(MINIMAL.to_string() + "[simulaton]\ndt = 1\n"), "simulaton", 8, &["`simulation`"]);
    bad(&minimal("duration = 1.5", "duration = 1.5\nstep = 1"), "simulation.step", 4, &["`dt`"]);
    bad(
        &(MINIMAL.to_string() + "[reference.cartesian]\npos = [1, 2, 3]\n"),
        "reference.cartesian.pos",
        9,
        &["`position`"],
    );
}

#[test]
fn wrong_types_and_values_are_named() {
    bad(&minimal("duration = 1.5", "duration = \"1.5\""), "simulation.duration", 3, &["invalid type", "string"]);
    bad(&minimal("omega = 40.0", "omega = \"fast\""), "controller.tune.omega", 7, &["a number", "list"]);
    bad(&minimal("duration = 1.5", "duration = 0"), "simulation.duration", 3, &["> 0", "found 0"]);
    bad(&minimal("duration = 1.5", "duration = -2"), "simulation.duration", 3, &["> 0"]);
    bad(&minimal("duration = 1.5", "duration = nan"), "simulation.duration", 3, &["finite"]);
    bad(&minimal("duration = 1.5", "duration = 1.5\ndt = 0.0"), "simulation.dt", 4, &["> 0", "found 0"]);
    bad(&minimal("duration = 1.5", "duration = 1.5\ndt = -1e-4"), "simulation.dt", 4, &["> 0"]);
    bad(&minimal("duration = 1.5", "duration = 1.5\ndt = 2"), "simulation.dt", 4, &["≤ duration"]);
    bad(
        &minimal("duration = 1.5", "duration = 1.5\ncontrol_rate = -100"),
        "simulation.control_rate",
        4,
        &["> 0", "continuous"],
    );
    bad(
        &minimal("duration = 1.5", "duration = 1.5\ncontrol_rate = \"fast\""),
        "simulation.control_rate",
        4,
        &["\"fast\""],
    );
    bad(&minimal("duration = 1.5", "duration = 1.5\nrecord_rate = -1"), "simulation.record_rate", 4, &["> 0"]);
    bad(&minimal("duration = 1.5", "duration = 1.5\nrtol = 1e-6"), "simulation.rtol", 4, &["adaptive", "\"rk4\""]);
    bad(&minimal("duration = 1.5", "duration = 1.5\nintegrator = \"dp45\"\natol = 0"), "simulation.atol", 5, &["> 0"]);
    bad(
        &minimal("duration = 1.5", "duration = 1.5\nintegrator = \"rk5\""),
        "simulation.integrator",
        4,
        &["\"rk4\"", "\"rk5\""],
    );
    bad(
        &(MINIMAL.to_string() + "[controller]\ntype = \"mpc\"\n"),
        "controller.type",
        9,
        &["\"pid\"", "\"lqr\"", "\"mpc\""],
    );
    bad(&minimal("omega = 40.0", "omega = 40.0\nzeta = -1"), "controller.tune.zeta", 8, &["> 0"]);
    bad(&minimal("omega = 40.0", "omega = 40.0\nsamples = 0"), "controller.tune.samples", 8, &["≥ 1"]);
    bad(
        &minimal("omega = 40.0", "omega = 40.0\ninertia_at = \"median\""),
        "controller.tune.inertia_at",
        8,
        &["\"mean\""],
    );
    bad(&minimal("target", "type = \"ramp\"\ntarget"), "reference.type", 5, &["\"quintic\""]);
    bad(&minimal("target", "type = \"quintic\"\ntarget"), "reference.duration", 4, &["quintic"]);
    bad(&minimal("target", "at = 1\nduration = 2\ntarget"), "reference.duration", 6, &["quintic"]);
    bad(
        &(MINIMAL.to_string() + "[disturbance]\nsine_amplitude = 1\n"),
        "disturbance.sine_frequency",
        9,
        &["sine_frequency"],
    );
    bad(&(MINIMAL.to_string() + "[disturbance]\nstart = -1\n"), "disturbance.start", 9, &["≥ 0"]);
    bad(&(MINIMAL.to_string() + "[payload]\nmass = -2\n"), "payload.mass", 9, &["≥ 0"]);
    bad(&(MINIMAL.to_string() + "[payload]\ncom = [0, 0, 1]\n"), "payload.mass", 8, &["mass"]);
    bad(&(MINIMAL.to_string() + "[payload]\nmass = 1\ninertia = [1, 1, 3]\n"), "payload.inertia", 10, &["triangle"]);
    bad(&(MINIMAL.to_string() + "[payload]\nmass = 1\nframe = \"hand\"\n"), "payload.frame", 10, &["link6", "'hand'"]);
    bad(
        &(MINIMAL.to_string() + "[payload]\nmass = 1\nframe = \"base\"\n"),
        "payload.frame",
        10,
        &["fixed to the base"],
    );
    bad(&minimal("[simulation]", "name = \"\"\n[simulation]"), "name", 2, &["non-empty"]);
    bad(&minimal("[simulation]", "gravity = [0, -9.81]\n[simulation]"), "gravity", 2, &["3 numbers"]);
}

#[test]
fn vectors_of_the_wrong_length_name_the_expected_count() {
    bad(
        &minimal("target = [0.03, 0.02, -0.04, 0.05, 0.0, -0.05]", "target = [0.1, 0.2]"),
        "reference.target",
        5,
        &["expected 6", "list of 2"],
    );
    bad(&minimal("omega = 40.0", "omega = [40, 40, 40]"), "controller.tune.omega", 7, &["expected 6", "list of 3"]);
    bad(
        &(MINIMAL.to_string() + "[initial]\nq = [0, 0, 0, 0, 0, 0, 0]\n"),
        "initial.q",
        9,
        &["expected 6", "list of 7"],
    );
    bad(
        &(MINIMAL.to_string() + "[disturbance]\ntorque = [1]\n"),
        "disturbance.torque",
        9,
        &["expected 6", "list of 1"],
    );
    let cartesian = "[reference.cartesian]\nposition = [1, 2]";
    bad(
        &minimal("target = [0.03, 0.02, -0.04, 0.05, 0.0, -0.05]", cartesian),
        "reference.cartesian.position",
        6,
        &["3 numbers"],
    );
}

#[test]
fn targets_and_initial_states_outside_the_limits_name_the_joint() {
    // joint 2's limits are [−45°, 225°]
    bad(
        &minimal("target = [0.03, 0.02, -0.04, 0.05, 0.0, -0.05]", "target = [0, -1.5, 0, 0, 0, 0]"),
        "reference.target",
        5,
        &["joint 2 'joint2'", "-1.5 rad", "[-0.7853981633974483, 3.9269908169872414]"],
    );
    bad(
        &(MINIMAL.to_string() + "[initial]\nq = [0, 0, 1.0, 0, 0, 0]\n"),
        "initial.q",
        9,
        &["joint 3 'joint3'", "found 1 rad"],
    );
}

#[test]
fn gains_must_be_given_or_tuned_not_both_nor_neither() {
    bad(
        &minimal("[controller.tune]", "[controller]\nkp = 5.0\n[controller.tune]"),
        "controller.kp",
        7,
        &["found both", "line 8"],
    );
    bad(&minimal("[controller.tune]\nomega = 40.0\n", ""), "controller", 1, &["found neither"]);
    bad(
        &minimal("[controller.tune]\nomega = 40.0\n", "[controller]\ntype = \"pd\"\n"),
        "controller",
        6,
        &["found neither"],
    );
    bad(&minimal("omega = 40.0", "zeta = 1.0"), "controller.tune.omega", 6, &["omega"]);
    // gains the type does not use, and missing ones
    let given = |gains: &str| minimal("[controller.tune]\nomega = 40.0\n", &format!("[controller]\n{gains}"));
    bad(&given("type = \"pd\"\nkp = 5\nkd = 0.1\nki = 3\n"), "controller.ki", 10, &["\"pd\" has no ki"]);
    bad(&given("type = \"pid\"\nkp = 5\nkd = 0.1\n"), "controller.ki", 6, &["expected ki"]);
    bad(&given("type = \"p\"\nkd = 0.1\n"), "controller.kp", 6, &["expected kp"]);
    bad(&given("type = \"p\"\nkp = 0\n"), "controller.kp", 8, &["> 0"]);
    bad(
        &given("type = \"pd\"\nkp = 5\nkd = 0.1\nanti_windup = \"clamp\"\n"),
        "controller.anti_windup",
        10,
        &["\"pid\" only"],
    );
    bad(
        &given("kp = 5\nkd = 0.1\nki = 1\ntracking_time = 0.1\n"),
        "controller.tracking_time",
        10,
        &["back-calculation"],
    );
    bad(&given("kp = 5\nkd = 0.1\nki = 1\nderivative_filter = -0.1\n"), "controller.derivative_filter", 10, &["≥ 0"]);
}

#[test]
fn missing_model_and_drives_files_are_named() {
    let e = load_err(minimal("builtin:puma560", "no/such/robot.urdf").as_bytes());
    assert_eq!((e.item.as_str(), e.line), ("model", Some(1)));
    assert!(e.message.contains("no/such/robot.urdf") && e.message.contains("does not exist"), "{e}");
    bad(
        &minimal("[simulation]", "drives = \"nope.toml\"\n[simulation]"),
        "drives",
        2,
        &["nope.toml", "does not exist"],
    );
    bad(&minimal("builtin:puma560", "builtin:puma600"), "model", 1, &["unknown built-in model 'puma600'"]);
    bad(&minimal("builtin:puma560", "robot.stl"), "model", 1, &["does not exist"]);
    bad(&minimal("model = \"builtin:puma560\"\n", ""), "model", 1, &["expected a model"]);
    // an error inside the model file names the model file and its line
    let dir = TempDir::new("modelfile");
    dir.write("broken.toml", "convention = \"standard\"\n[[links]]\nmass = -1\n");
    let path = dir.write("s.toml", minimal("builtin:puma560", "broken.toml"));
    let e = input(load_scenario(&path).unwrap_err());
    assert_eq!(e.file.as_deref(), Some(dir.0.join("broken.toml").as_path()), "{e}");
    assert_eq!((e.item.as_str(), e.line), ("links[0].mass", Some(3)));
}

#[test]
fn a_drive_without_electrical_constants_is_an_error_naming_the_joint() {
    let dir = TempDir::new("drive");
    dir.write(
        "geared.toml",
        "convention = \"standard\"\n[[links]]\na = 0.5\nmass = 1\n[links.drive]\ngear_ratio = 50\nrotor_inertia = 1e-4\n",
    );
    let text = "model = \"geared.toml\"\n[simulation]\nduration = 1\n[reference]\ntarget = 0.1\n[controller.tune]\nomega = 30\n";
    let path = dir.write("s.toml", text);
    let e = input(load_scenario(&path).unwrap_err());
    assert_eq!((e.item.as_str(), e.line, e.file.as_deref()), ("model", Some(1), Some(path.as_path())));
    assert!(
        e.message.contains("joint 1 'joint1'") && e.message.contains("drive lacks torque_constant and resistance"),
        "{e}"
    );
    // through a drives file: the error is about the drives key
    dir.write("d.toml", "[drives.joint1]\ngear_ratio = 20\n");
    let path = dir.write("s2.toml", text.replace("[simulation]", "drives = \"d.toml\"\n[simulation]"));
    let e = input(load_scenario(&path).unwrap_err());
    assert_eq!((e.item.as_str(), e.line), ("drives", Some(2)), "{e}");
    assert!(e.message.contains("drive lacks torque_constant and resistance"), "{e}");
}

#[test]
fn an_unreachable_cartesian_target_is_an_error_with_the_residual() {
    let text = minimal(
        "target = [0.03, 0.02, -0.04, 0.05, 0.0, -0.05]",
        "type = \"step\"\n[reference.cartesian]\nposition = [3.0, 0.0, 0.5]",
    );
    let e = load_err(text.as_bytes());
    assert_eq!((e.item.as_str(), e.line), ("reference.cartesian", Some(6)), "{e}");
    assert!(e.message.contains("cannot be reached") && e.message.contains("beyond the reach of frame"), "{e}");
    assert!(e.message.contains("misses by"), "{e}");
    // a point the arm reaches only with the elbow past its limit: the refusal names the joint
    let model = servolab::model::builtin::load("puma560").unwrap();
    let mut q = vec![0.0, 0.7, 0.0, 0.0, 0.5, 0.0];
    q[2] = model.joints()[2].limits.upper + 0.6;
    let mut data = servolab::Data::new(&model);
    servolab::kinematics::forward_kinematics(&model, &mut data, &q);
    let p = data.frame_pose[model.default_tool_frame()].trans;
    let text = minimal(
        "target = [0.03, 0.02, -0.04, 0.05, 0.0, -0.05]",
        &format!("type = \"step\"\n[reference.cartesian]\nposition = [{:?}, {:?}, {:?}]", p.x, p.y, p.z),
    );
    let e = load_err(text.as_bytes());
    assert!(e.message.contains("reachable only outside the joint limits") && e.message.contains("'joint3'"), "{e}");
    // both a joint target and a Cartesian one
    let text = minimal("[controller.tune]", "[reference.cartesian]\nposition = [0.5, 0, 0.5]\n[controller.tune]");
    bad(&text, "reference.target", 5, &["found both", "line 6"]);
    // a frame the model lacks
    let text = minimal(
        "target = [0.03, 0.02, -0.04, 0.05, 0.0, -0.05]",
        "[reference.cartesian]\nposition = [0.5, 0, 0.5]\nframe = \"gripper\"",
    );
    bad(&text, "reference.cartesian.frame", 7, &["'gripper'", "link6"]);
}

#[test]
fn garbage_and_empty_files_are_errors_not_panics() {
    let e = load_err(&[0xff, 0xfe, b'\n', 0x00, 0x9f, 0x92, 0x96]);
    assert_eq!((e.item.as_str(), e.line), ("file", Some(1)));
    assert!(e.message.contains("UTF-8"), "{e}");
    let e = load_err(b"model = \"builtin:puma560\"\n\xc3\x28 = 1\n");
    assert_eq!(e.line, Some(2), "{e}");
    let e = load_err(b"]]]} not toml {{\x01");
    assert_eq!(e.line, Some(1), "{e}");
    let e = load_err(b"model = \"builtin:puma560\"\n[simulation\nduration = 1\n");
    assert_eq!(e.line, Some(2), "{e}");
    bad("", "model", 1, &["expected a model"]);
    bad("# only a comment\n\n", "model", 1, &["expected a model"]);
    // a few thousand arbitrary inputs: never a panic
    let mut rng = servolab::rng::SplitMix64::new(3);
    let pieces = [
        "model = \"builtin:planar2\"\n",
        "[simulation]\n",
        "duration = 1\n",
        "dt = -1\n",
        "[reference]\n",
        "target = [0.1, 0.2]\n",
        "target = 1e300\n",
        "[controller.tune]\n",
        "omega = 0\n",
        "omega = 1e-300\n",
        "[controller]\n",
        "kp = 1\n",
        "type = \"p\"\n",
        "[payload]\n",
        "mass = 1e308\n",
        "[reference.cartesian]\n",
        "position = [1, 1, 1]\n",
        "[disturbance]\n",
        "torque = inf\n",
        "control_rate = 1e-300\n",
        "= =\n",
    ];
    for _ in 0..300 {
        let n = 1 + (rng.next_u64() % 10) as usize;
        let text: String = (0..n).map(|_| pieces[(rng.next_u64() % pieces.len() as u64) as usize]).collect();
        let _ = parse_scenario(&text, &examples());
    }
}

// ---------------------------------------------------------------------------------------
// Reference types: cubic, quintic, LSPB, via

/// MINIMAL's reference table with `keys` before `target = …` (or instead of it when `keys`
/// starts with `NO_TARGET`), tuned on 100 workspace samples (fast; the lines above stay).
fn with_reference(keys: &str) -> String {
    let target = "target = [0.03, 0.02, -0.04, 0.05, 0.0, -0.05]";
    let text = match keys.strip_prefix("NO_TARGET\n") {
        Some(k) => minimal(target, k.trim_end()),
        None => minimal(target, &format!("{}\n{target}", keys.trim_end())),
    };
    text.replacen("omega = 40.0", "omega = 40.0\nsamples = 100", 1)
}

/// MINIMAL's per-joint step (target − initial q = target).
const DELTA: [f64; 6] = [0.03, 0.02, -0.04, 0.05, 0.0, -0.05];

/// The point-to-point move of a resolved reference.
fn ptp(s: &Scenario) -> &PointToPoint {
    match &s.reference.trajectory {
        Trajectory::PointToPoint(m) => m,
        other => panic!("expected a point-to-point move, found {other:?}"),
    }
}

fn via_path(s: &Scenario) -> &ViaPath {
    match &s.reference.trajectory {
        Trajectory::Via(m) => m,
        other => panic!("expected a via path, found {other:?}"),
    }
}

fn near(what: &str, got: f64, want: f64) {
    assert!((got - want).abs() <= 1e-12 * want.abs().max(1.0), "{what}: got {got}, expected {want}");
}

#[test]
fn a_step_reference_is_a_sequence_holding_the_start_until_at() {
    let s = parse(&with_reference("at = 0.25"));
    assert_eq!(s.reference.kind, ReferenceKind::Step { at: 0.25 });
    assert_eq!(s.reference.kind.name(), "step");
    assert_eq!(s.reference.motion_start(), 0.25);
    let Trajectory::Sequence(seq) = &s.reference.trajectory else { panic!("{:?}", s.reference.trajectory) };
    assert_eq!(seq.starts(), &[0.25]);
    let Trajectory::PointToPoint(m) = &seq.pieces()[0] else { panic!("{:?}", seq.pieces()) };
    assert_eq!(m.profile(), Profile::Step);
    let tr = &s.reference.trajectory;
    assert_eq!(tr.duration(), 0.25);
    assert_eq!((tr.start(), tr.end()), (&[0.0; 6][..], &DELTA[..]));
    let (mut q, mut qd, mut qdd) = ([0.0; 6], [0.0; 6], [0.0; 6]);
    tr.sample(0.2499, &mut q, &mut qd, &mut qdd);
    assert_eq!(q, [0.0; 6]);
    tr.sample(0.25, &mut q, &mut qd, &mut qdd);
    assert_eq!((q, qd, qdd), (DELTA, [0.0; 6], [0.0; 6]));
}

#[test]
fn cubic_and_quintic_moves_take_the_given_or_the_shortest_time_within_the_limits() {
    // duration given
    for (name, kind, profile) in
        [("cubic", ReferenceKind::Cubic, Profile::Cubic), ("quintic", ReferenceKind::Quintic, Profile::Quintic)]
    {
        let s = parse(&with_reference(&format!("type = \"{name}\"\nduration = 0.8")));
        assert_eq!((s.reference.kind, s.reference.kind.name()), (kind, name));
        assert_eq!((ptp(&s).profile(), ptp(&s).duration()), (profile, 0.8));
        assert_eq!(s.reference.trajectory.end(), &DELTA[..]);
        assert_eq!(s.reference.motion_start(), 0.0);
    }
    // velocity limits only: peak q̇ of a cubic 3|Δ|/(2T), of a quintic 15|Δ|/(8T) (ptp.rs's table)
    let v = [1.0, 1.0, 1.0, 2.0, 2.0, 2.0];
    let vs = "max_velocity = [1.0, 1.0, 1.0, 2.0, 2.0, 2.0]";
    for (name, c_v) in [("cubic", 1.5), ("quintic", 15.0 / 8.0)] {
        let s = parse(&with_reference(&format!("type = \"{name}\"\n{vs}")));
        let want = (0..6).map(|i| c_v * DELTA[i].abs() / v[i]).fold(0.0, f64::max);
        near(name, s.reference.trajectory.duration(), want);
    }
    // and acceleration limits: peak |q̈| of a cubic 6|Δ|/T², of a quintic 10|Δ|/(√3 T²), so
    // T = max_i max(c_v |Δ_i| / v_i, √(c_a |Δ_i| / a_i))
    let a = [4.0, 4.0, 4.0, 8.0, 8.0, 8.0];
    let accel = "max_acceleration = [4, 4, 4, 8, 8, 8]";
    for (name, c_v, c_a) in [("cubic", 1.5, 6.0), ("quintic", 15.0 / 8.0, 10.0 / 3f64.sqrt())] {
        let s = parse(&with_reference(&format!("type = \"{name}\"\n{vs}\n{accel}")));
        let want =
            (0..6).map(|i| (c_v * DELTA[i].abs() / v[i]).max((c_a * DELTA[i].abs() / a[i]).sqrt())).fold(0.0, f64::max);
        near(name, s.reference.trajectory.duration(), want);
        let m = ptp(&s);
        for i in 0..6 {
            assert!(m.peak_velocity(i) <= v[i] * (1.0 + 1e-12), "{name} joint {i}");
            assert!(m.peak_acceleration(i) <= a[i] * (1.0 + 1e-12), "{name} joint {i}");
        }
    }
    // one number for every joint: quintic, T = max(15|Δ|/(8v), √(10|Δ|/(√3 a))) with |Δ| = 0.05
    let s = parse(&with_reference("type = \"quintic\"\nmax_velocity = 0.5\nmax_acceleration = 2.0"));
    near("quintic", s.reference.trajectory.duration(), (15.0 * 0.05 / 4.0f64).max((0.5 / (3f64.sqrt() * 2.0)).sqrt()));
}

#[test]
fn lspb_moves_take_the_blend_given_or_a_third_or_the_limits() {
    let s = parse(&with_reference("type = \"lspb\"\nduration = 0.9"));
    assert_eq!(s.reference.kind, ReferenceKind::Lspb);
    let m = ptp(&s);
    assert_eq!((m.profile(), m.duration()), (Profile::Lspb, 0.9));
    near("default blend", m.blend(), 0.3);
    assert_eq!(DEFAULTS.blend_fraction, 1.0 / 3.0);
    // the alias, a blend given (t_b = T/2: the triangle)
    let s = parse(&with_reference("type = \"trapezoidal\"\nduration = 0.9\nblend = 0.45"));
    assert_eq!((s.reference.kind, ptp(&s).blend()), (ReferenceKind::Lspb, 0.45));
    // limits (ptp.rs): D_v = max |Δ|/v, D_a = max |Δ|/a; t_b = D_a/D_v, T = D_v + t_b when
    // √D_a < D_v, else the triangle t_b = √D_a, T = 2√D_a. |Δ|max = 0.05:
    // v = 0.1, a = 1: D_v = 0.5, D_a = 0.05 → t_b = 0.1, T = 0.6
    let s = parse(&with_reference("type = \"lspb\"\nmax_velocity = 0.1\nmax_acceleration = 1.0"));
    near("trapezoid T", ptp(&s).duration(), 0.6);
    near("trapezoid t_b", ptp(&s).blend(), 0.1);
    // v = 1, a = 1: D_v = 0.05 < √0.05 → triangle, T = 2√0.05
    let s = parse(&with_reference("type = \"lspb\"\nmax_velocity = 1\nmax_acceleration = 1"));
    near("triangle T", ptp(&s).duration(), 2.0 * 0.05f64.sqrt());
    near("triangle t_b", ptp(&s).blend(), 0.05f64.sqrt());
    // per joint: joint 4 (Δ = 0.05, v = 0.05) is the slowest: D_v = 1, D_a = 0.05/2 → T = 1.025
    let s = parse(&with_reference(
        "type = \"lspb\"\nmax_velocity = [1, 1, 1, 0.05, 1, 1]\nmax_acceleration = [2, 2, 2, 2, 2, 2]",
    ));
    near("per joint T", ptp(&s).duration(), 1.0 + 0.025);
}

#[test]
fn a_cartesian_target_works_for_every_point_to_point_type() {
    let cart = "NO_TARGET\n[reference.cartesian]\nposition = [0.5963, -0.1301, 0.6775]";
    let step = parse(&with_reference(cart));
    for keys in
        ["type = \"cubic\"\nduration = 1", "type = \"quintic\"\nmax_velocity = 0.5", "type = \"lspb\"\nduration = 1"]
    {
        let text = with_reference(&format!("NO_TARGET\n{keys}\n{}", &cart["NO_TARGET\n".len()..])).replace(
            "[simulation]",
            "[initial]\nq = [0.0, 0.7853981633974483, -3.141592653589793, 0.0, 0.7853981633974483, 0.0]\n[simulation]",
        );
        let s = parse(&text);
        assert!(s.reference.ik.is_some(), "{keys}");
        assert_eq!(s.reference.trajectory.end(), &s.reference.target[..], "{keys}");
        assert_eq!(s.reference.trajectory.start(), &s.initial_q[..], "{keys}");
    }
    assert!(step.reference.ik.is_some());
}

/// A via path for the Puma from zeros: three points, segment times from max_velocity.
const VIA: &str = r#"model = "builtin:puma560"
[simulation]
duration = 1.5
[reference]
type = "via"
points = [[0.03, 0.02, -0.04, 0.05, 0.0, -0.05], [0.06, -0.01, 0.0, 0.0, 0.02, 0.0], [0.0, 0.04, 0.02, 0.0, 0.0, 0.01]]
max_velocity = [0.2, 0.2, 0.2, 0.4, 0.4, 0.4]
[controller.tune]
omega = 40.0
samples = 100
"#;

const VIA_POINTS: [[f64; 6]; 3] =
    [[0.03, 0.02, -0.04, 0.05, 0.0, -0.05], [0.06, -0.01, 0.0, 0.0, 0.02, 0.0], [0.0, 0.04, 0.02, 0.0, 0.0, 0.01]];

fn via_text(old: &str, new: &str) -> String {
    assert!(VIA.contains(old), "{old}");
    VIA.replacen(old, new, 1)
}

#[test]
fn a_via_path_is_timed_by_the_slowest_joint_or_the_segment_times() {
    let s = parse(VIA);
    assert_eq!((s.reference.kind, s.reference.kind.name()), (ReferenceKind::Via, "via"));
    assert_eq!(s.reference.target, VIA_POINTS[2].to_vec());
    assert_eq!(s.reference.ik, None);
    let p = via_path(&s);
    assert_eq!(p.acceleration_time(), 0.2);
    assert_eq!(DEFAULTS.acceleration_time, 0.2);
    assert_eq!(p.points().len(), 3);
    // T_j = max(max_i |P_j,i − P_j−1,i| / v_i, t_a) (via.rs), duration Σ T_j + t_a
    let v = [0.2, 0.2, 0.2, 0.4, 0.4, 0.4];
    let mut prev = [0.0; 6];
    let mut total = 0.2;
    for (j, point) in VIA_POINTS.iter().enumerate() {
        let t = (0..6).map(|i| (point[i] - prev[i]).abs() / v[i]).fold(0.2, f64::max);
        near(&format!("segment {j}"), p.segment_times()[j], t);
        total += t;
        prev = *point;
    }
    near("duration", s.reference.trajectory.duration(), total);
    assert_eq!(s.reference.trajectory.end(), &VIA_POINTS[2][..]);
    // the tuning step: the via point farthest from the start, with its sign
    let want = [0.06, 0.04, -0.04, 0.05, 0.02, -0.05];
    for (k, w) in want.iter().enumerate() {
        assert_eq!(s.reference.step(k), *w, "joint {k}");
        assert_eq!(s.controller.designs[k].as_ref().unwrap().step, *w, "joint {k}");
    }
    // segment times given, and another acceleration time
    let s = parse(&via_text(
        "max_velocity = [0.2, 0.2, 0.2, 0.4, 0.4, 0.4]",
        "segment_times = [0.5, 0.4, 0.3]\nacceleration_time = 0.1",
    ));
    let p = via_path(&s);
    assert_eq!((p.segment_times(), p.acceleration_time()), (&[0.5, 0.4, 0.3][..], 0.1));
    near("duration", s.reference.trajectory.duration(), 1.3);
    // one via point, written as one number for every joint
    let s = parse(&via_text(VIA.lines().nth(5).unwrap(), "points = [0.02]"));
    assert_eq!(via_path(&s).points(), &[vec![0.02; 6]]);
}

#[test]
fn keys_of_another_reference_type_are_errors_naming_the_key_and_its_types() {
    // MINIMAL's reference: line 4 [reference], keys from line 5
    let step = "found type \"step\"";
    for (key, value, types) in [
        ("duration", "1.0", "\"cubic\", \"quintic\" or \"lspb\" only"),
        ("max_velocity", "1.0", "\"cubic\", \"quintic\", \"lspb\" or \"via\" only"),
        ("max_acceleration", "[1, 2, 3, 4, 5, 6]", "\"cubic\", \"quintic\" or \"lspb\" only"),
        ("blend", "0.1", "\"lspb\" only"),
        ("points", "[[0, 0, 0, 0, 0, 0]]", "\"via\" only"),
        ("segment_times", "[1.0]", "\"via\" only"),
        ("acceleration_time", "0.1", "\"via\" only"),
    ] {
        let text = with_reference(&format!("{key} = {value}"));
        bad(&text, &format!("reference.{key}"), 5, &[types, step]);
    }
    // two of them: the first written is named
    bad(&with_reference("blend = 0.1\nmax_velocity = 1"), "reference.blend", 5, &["\"lspb\" only"]);
    let q = "type = \"quintic\"\nduration = 1";
    bad(&with_reference(&format!("{q}\nat = 0.5")), "reference.at", 7, &["\"step\" only", "found type \"quintic\""]);
    bad(&with_reference(&format!("{q}\nblend = 0.2")), "reference.blend", 7, &["\"lspb\" only", "\"quintic\""]);
    bad(&with_reference("type = \"cubic\"\nduration = 1\npoints = [0.1]"), "reference.points", 7, &["\"via\" only"]);
    bad(
        &with_reference("type = \"lspb\"\nduration = 1\nsegment_times = [1]"),
        "reference.segment_times",
        7,
        &["\"via\" only", "\"lspb\""],
    );
    bad(
        &with_reference("type = \"lspb\"\nduration = 1\nacceleration_time = 0.2"),
        "reference.acceleration_time",
        7,
        &["\"via\" only"],
    );
    // a via path (line 5 type, 6 points, 7 max_velocity): the point-to-point keys
    let via = "found type \"via\"";
    for (key, value, types) in [
        ("at", "0.5", "\"step\" only"),
        ("duration", "1", "\"cubic\", \"quintic\" or \"lspb\" only"),
        ("max_acceleration", "2", "\"cubic\", \"quintic\" or \"lspb\" only"),
        ("blend", "0.1", "\"lspb\" only"),
    ] {
        let text = via_text("[controller.tune]", &format!("{key} = {value}\n[controller.tune]"));
        bad(&text, &format!("reference.{key}"), 8, &[types, via]);
    }
    let text = via_text("[controller.tune]", "target = 0.1\n[controller.tune]");
    bad(&text, "reference.target", 8, &["does not apply to type = \"via\"", "last of points"]);
    let text = via_text("[controller.tune]", "[reference.cartesian]\nposition = [0.5, 0, 0.5]\n[controller.tune]");
    bad(&text, "reference.cartesian", 8, &["does not apply to type = \"via\"", "joint angles"]);
}

#[test]
fn bad_reference_timings_are_named_with_their_line() {
    bad(
        &with_reference("type = \"ramp\""),
        "reference.type",
        5,
        &["\"lspb\"", "\"trapezoidal\"", "\"via\"", "\"ramp\""],
    );
    // neither or both of duration and max_velocity (line 4 is [reference])
    bad(&with_reference("type = \"cubic\""), "reference.duration", 4, &["found neither", "max_velocity"]);
    bad(
        &with_reference("type = \"quintic\"\nduration = 1\nmax_velocity = 1"),
        "reference.duration",
        6,
        &["found both", "max_velocity at line 7"],
    );
    bad(
        &with_reference("type = \"quintic\"\nduration = 1\nmax_acceleration = 1"),
        "reference.max_acceleration",
        7,
        &["with max_velocity only"],
    );
    bad(&with_reference("type = \"lspb\"\nduration = -1"), "reference.duration", 6, &["> 0"]);
    bad(
        &with_reference("type = \"lspb\"\nmax_velocity = 1"),
        "reference.max_acceleration",
        6,
        &["\"lspb\"", "needs both limits"],
    );
    bad(
        &with_reference("type = \"lspb\"\nmax_velocity = 1\nmax_acceleration = 1\nblend = 0.1"),
        "reference.blend",
        8,
        &["with duration only"],
    );
    for blend in ["0.6", "0", "-0.1", "nan"] {
        bad(
            &with_reference(&format!("type = \"lspb\"\nduration = 1\nblend = {blend}")),
            "reference.blend",
            7,
            &["0 < blend ≤ duration/2 = 0.5 s"],
        );
    }
    bad(&with_reference("type = \"cubic\"\nmax_velocity = 0"), "reference.max_velocity", 6, &["> 0", "joint 1"]);
    bad(
        &with_reference("type = \"cubic\"\nmax_velocity = [1, 1, 1, -1, 1, 1]"),
        "reference.max_velocity",
        6,
        &["> 0", "found -1 for joint 4"],
    );
    bad(
        &with_reference("type = \"cubic\"\nmax_velocity = [1, 2]"),
        "reference.max_velocity",
        6,
        &["expected 6", "list of 2"],
    );
    bad(
        &with_reference("type = \"quintic\"\nmax_velocity = 1\nmax_acceleration = [1, 1, 1, 1, 1, inf]"),
        "reference.max_acceleration",
        7,
        &["finite", "joint 6"],
    );
    // a trajectory constructor's error lands on the key it names: a speed limit so small the
    // move would take forever
    bad(&with_reference("type = \"quintic\"\nmax_velocity = 1e-310"), "reference.max_velocity", 6, &["max_velocity"]);
    bad(
        &via_text("max_velocity = [0.2, 0.2, 0.2, 0.4, 0.4, 0.4]", "max_velocity = 1e-310"),
        "reference.max_velocity",
        7,
        &["segment"],
    );
}

#[test]
fn bad_via_points_and_segment_times_are_named_with_their_line() {
    let mv = "max_velocity = [0.2, 0.2, 0.2, 0.4, 0.4, 0.4]";
    let points_line = VIA.lines().nth(5).unwrap();
    // no points, none in the list
    bad(&via_text(&format!("{points_line}\n"), ""), "reference.points", 4, &["expected points"]);
    bad(&via_text(points_line, "points = []"), "reference.points", 6, &["at least one via point"]);
    // each point on its own line: the error names the point and its line
    let multi = "points = [\n  [0.03, 0.02, -0.04, 0.05, 0.0, -0.05],\n  [0.1, 0.2],\n]";
    bad(&via_text(points_line, multi), "reference.points[1]", 8, &["expected 6", "list of 2"]);
    let multi = "points = [\n  [0.03, 0.02, -0.04, 0.05, 0.0, -0.05],\n  [0, -1.5, 0, 0, 0, 0],\n]";
    bad(&via_text(points_line, multi), "reference.points[1]", 8, &["joint 2 'joint2'", "-1.5 rad"]);
    let multi = "points = [\n  [0.03, 0.02, -0.04, 0.05, 0.0, nan],\n]";
    bad(&via_text(points_line, multi), "reference.points[0]", 7, &["finite", "joint 6"]);
    // timing: neither, both, wrong counts and values
    bad(&via_text(&format!("{mv}\n"), ""), "reference.max_velocity", 4, &["found neither", "segment_times"]);
    bad(
        &via_text(mv, &format!("{mv}\nsegment_times = [1, 1, 1]")),
        "reference.max_velocity",
        7,
        &["found both", "segment_times at line 8"],
    );
    bad(&via_text(mv, "segment_times = [1.0]"), "reference.segment_times", 7, &["expected 3 values", "list of 1"]);
    bad(
        &via_text(mv, "segment_times = [1.0, 0.1, 1.0]"),
        "reference.segment_times",
        7,
        &["≥ acceleration_time = 0.2 s", "segment 2"],
    );
    bad(
        &via_text(mv, "segment_times = [1.0, 0.3, 1.0]\nacceleration_time = 0.4"),
        "reference.segment_times",
        7,
        &["≥ acceleration_time = 0.4 s", "found 0.3 s"],
    );
    bad(&via_text(mv, "max_velocity = [0.2, 0.2]"), "reference.max_velocity", 7, &["expected 6", "list of 2"]);
    bad(&via_text(mv, &format!("{mv}\nacceleration_time = 0")), "reference.acceleration_time", 8, &["> 0"]);
    bad(&via_text(points_line, "points = [[\"a\"]]"), "reference.points", 6, &["number"]);
}

#[test]
fn reference_limits_can_be_overridden_and_via_lists_cannot() {
    let t = with_override(VIA, "reference.max_velocity", 0.1).unwrap();
    let s = parse(&t);
    assert_eq!(
        via_path(&s).segment_times().iter().sum::<f64>(),
        (0.05f64 / 0.1).max(0.2) + (0.05f64 / 0.1).max(0.2) + (0.06f64 / 0.1).max(0.2)
    );
    let t = with_override(VIA, "reference.acceleration_time", 0.15).unwrap();
    assert_eq!(via_path(&parse(&t)).acceleration_time(), 0.15);
    let lspb = with_reference("type = \"lspb\"\nduration = 1");
    let t = with_override(&lspb, "reference.blend", 0.2).unwrap();
    assert_eq!(ptp(&parse(&t)).blend(), 0.2);
    let limits = with_reference("type = \"lspb\"\nmax_velocity = 1\nmax_acceleration = [1, 1, 1, 1, 1, 1]");
    let t = with_override(&limits, "reference.max_acceleration", 2.0).unwrap();
    near("triangle T", ptp(&parse(&t)).duration(), 2.0 * (0.05f64 / 2.0).sqrt());
    for key in ["reference.points", "reference.segment_times"] {
        let e = with_override(VIA, key, 1.0).unwrap_err();
        assert!(e.message.contains("not a numeric key") && e.message.contains("via point"), "{key}: {e}");
    }
}

// ---------------------------------------------------------------------------------------
// Model-based controllers: types, gains, the controller's own model, a type replaced, speed

use servolab::scenario::{load_scenario_as, parse_scenario_as, ModelError};

/// MINIMAL with `[controller]` keys (before its `[controller.tune]`).
fn minimal_controller(keys: &str) -> String {
    minimal("[controller.tune]", &format!("[controller]\n{keys}\n[controller.tune]"))
}

#[test]
fn the_model_based_types_take_the_designs_pd_gains_or_omega_squared() {
    assert_eq!(ControllerKind::ALL.len(), 7);
    for kind in ControllerKind::ALL {
        assert_eq!(ControllerKind::parse(kind.name()), Some(kind));
        assert_eq!(kind.is_model_based(), ControllerKind::MODEL_BASED.contains(&kind));
    }
    assert!(!ControllerKind::Pid.is_model_based());
    let m = puma();
    for (name, kind) in [("pd-gravity", ControllerKind::PdGravity), ("feedforward", ControllerKind::Feedforward)] {
        let s = parse(&minimal_controller(&format!("type = \"{name}\"")));
        assert_eq!(s.controller.kind, kind);
        for k in 0..6 {
            let step = if s.reference.target[k] == 0.0 { 1.0 } else { s.reference.target[k] };
            let want = reference_design(&m, k, 40.0, 1.0, step, Derivative::Measurement);
            assert_eq!(s.controller.gains[k], want.pd.gains, "{name} joint {k}: the design's PD, K_i = 0");
            assert_eq!(s.controller.designs[k].as_ref().unwrap().pd.gains, want.pd.gains);
        }
        // joint 3's back-EMF damping exceeds 2ζωJ at ω = 40: its K_d < 0, as for "pd" (the
        // damping B_eff + K K_d is what must be positive), and the law takes it
        assert!(s.controller.gains[2].kd < 0.0, "{:?}", s.controller.gains[2]);
        // the exact model: the robot itself (no payload), masses × 1
        let cm = s.controller.model.as_ref().unwrap();
        assert_eq!(s.controller.model_error, ModelError { mass_scale: 1.0, payload_mass: 0.0 });
        assert_eq!(cm.total_mass(), s.model.total_mass());
        let q = [0.3, 0.5, -2.0, 0.1, 0.2, 0.3];
        assert_eq!(
            servolab::dynamics::rnea_with_drives(cm, &mut Data::new(cm), &q, &q, &q).to_vec(),
            servolab::dynamics::rnea_with_drives(&s.model, &mut Data::new(&s.model), &q, &q, &q).to_vec()
        );
    }
    // computed torque: K_p = ω², K_d = 2ζω per joint, the design kept
    let text = minimal("omega = 40.0", "omega = [40, 35, 30, 50, 45, 40]\nzeta = [1, 0.9, 0.8, 1, 1, 0.7]");
    let text = text.replace("[controller.tune]", "[controller]\ntype = \"computed-torque\"\n[controller.tune]");
    let s = parse(&text);
    for (k, (w, z)) in [40.0, 35.0, 30.0, 50.0, 45.0, 40.0].into_iter().zip([1.0, 0.9, 0.8, 1.0, 1.0, 0.7]).enumerate()
    {
        let g = s.controller.gains[k];
        assert_eq!((g.kp, g.kd, g.ki), (w * w, 2.0 * z * w, 0.0), "joint {k}");
        let d = s.controller.designs[k].as_ref().unwrap();
        assert_eq!((d.omega, d.zeta), (w, z));
    }
    // given: kp, kd as written (joint side for computed torque), no ki
    let s = parse(&minimal(
        "[controller.tune]\nomega = 40.0",
        "[controller]\ntype = \"computed-torque\"\nkp = 900\nkd = [60, 60, 60, 30, 30, 30]",
    ));
    assert_eq!(s.controller.gains[3], Gains { kp: 900.0, kd: 30.0, ki: 0.0 });
    assert!(s.controller.designs.iter().all(Option::is_none));
    // P, PD, PID carry no model
    let s = parse(MINIMAL);
    assert!(s.controller.model.is_none());
    assert_eq!(s.controller.model_error, ModelError { mass_scale: 1.0, payload_mass: 0.0 });
}

use servolab::control::tuning::Gains;

#[test]
fn the_controller_model_scales_masses_and_believes_its_payload() {
    let m = puma();
    let bare_mass = m.total_mass();
    let ct = |extra: &str| parse(&(minimal_controller("type = \"computed-torque\"") + extra));
    // mass_scale: every link × 1.2, the drives exact
    let s = ct("[controller.model]\nmass_scale = 1.2\n");
    assert_eq!(s.controller.model_error, ModelError { mass_scale: 1.2, payload_mass: 0.0 });
    let cm = s.controller.model.as_ref().unwrap();
    assert!((cm.total_mass() - 1.2 * bare_mass).abs() < 1e-12);
    assert_eq!(cm.armature(), s.model.armature());
    assert_eq!(s.model.total_mass(), bare_mass, "the simulated robot is the true one");
    // payload_mass without [payload]: a point mass at the default tool frame's origin
    let s = ct("[controller.model]\npayload_mass = 2.5\n");
    let cm = s.controller.model.as_ref().unwrap();
    let mut want = m.clone();
    let tool = want.default_tool_frame();
    servolab::model::payload::add_payload(&mut want, tool, 2.5, Vec3::zeros(), Mat3::zeros()).unwrap();
    let q = [0.3, 0.5, -2.0, 0.1, 0.2, 0.3];
    let g = |model: &Model| servolab::dynamics::gravity(model, &mut Data::new(model), &q).to_vec();
    assert_eq!(g(cm), g(&want));
    assert_eq!(s.model.total_mass(), bare_mass);
    // with a [payload]: exact by default; a believed mass keeps its frame and com, inertia × ratio
    let payload = "[payload]\nmass = 2.0\ncom = [0.0, 0.0, 0.05]\ninertia = [0.02, 0.02, 0.01]\n";
    let s = ct(payload);
    assert_eq!(s.controller.model_error, ModelError { mass_scale: 1.0, payload_mass: 2.0 });
    let cm = s.controller.model.as_ref().unwrap();
    assert_eq!(g(cm), g(&s.model));
    assert!(parse(&(MINIMAL.to_string() + payload)).controller.model_error.payload_mass == 2.0);
    let s = ct(&format!("{payload}[controller.model]\npayload_mass = 1.0\nmass_scale = 0.9\n"));
    let cm = s.controller.model.as_ref().unwrap();
    let mut want = m.clone();
    servolab::model::payload::scale_masses(&mut want, 0.9).unwrap();
    let inertia = Mat3::from_diagonal(&Vec3::new(0.01, 0.01, 0.005));
    servolab::model::payload::add_payload(&mut want, tool, 1.0, Vec3::new(0.0, 0.0, 0.05), inertia).unwrap();
    let rnea = |model: &Model| servolab::dynamics::rnea_with_drives(model, &mut Data::new(model), &q, &q, &q).to_vec();
    assert_eq!(rnea(cm), rnea(&want));
    assert!((cm.total_mass() - (0.9 * bare_mass + 1.0)).abs() < 1e-12);
    assert!((s.model.total_mass() - (bare_mass + 2.0)).abs() < 1e-12);
    // the keys are sweepable
    assert!(NUMERIC_KEYS.contains(&("controller.model.mass_scale", servolab::scenario::NumericKind::Number)));
    let text = with_override(&minimal_controller("type = \"pd-gravity\""), "controller.model.mass_scale", 0.8).unwrap();
    assert_eq!(parse(&text).controller.model_error.mass_scale, 0.8);
    let text = with_override(&text, "controller.model.payload_mass", 0.5).unwrap();
    assert_eq!(parse(&text).controller.model_error, ModelError { mass_scale: 0.8, payload_mass: 0.5 });
}

use servolab::spatial::{Mat3, Vec3};

#[test]
fn bad_model_based_keys_are_named_with_their_line() {
    bad(
        &minimal_controller("type = \"pid-gravity\""),
        "controller.type",
        7,
        &["expected one of \"p\", \"pd\", \"pid\", \"pd-gravity\", \"feedforward\", \"computed-torque\""],
    );
    bad(
        &minimal_controller("type = \"feedforward\"\ntracking_time = 0.1"),
        "controller.tracking_time",
        8,
        &["\"pid\" only"],
    );
    bad(
        &minimal_controller("type = \"pd\"\n[controller.model]\nmass_scale = 1.2"),
        "controller.model",
        8,
        &["found type \"pd\""],
    );
    bad(
        &minimal_controller("type = \"pd-gravity\"\n[controller.model]\nmass_scale = -1"),
        "controller.model.mass_scale",
        9,
        &["> 0"],
    );
    bad(
        &minimal_controller("type = \"pd-gravity\"\n[controller.model]\nmass_scale = nan"),
        "controller.model.mass_scale",
        9,
        &["> 0"],
    );
    let given = "[controller]\ntype = \"feedforward\"\nkp = 5.0\nkd = 0.1\nki = 1.0\n";
    bad(&minimal("[controller.tune]\nomega = 40.0", given), "controller.ki", 10, &["no ki", "integral"]);
    bad(
        &minimal("[controller.tune]\nomega = 40.0", "[controller]\ntype = \"pd-gravity\"\nkp = 5.0\n"),
        "controller.kd",
        6,
        &["expected kd"],
    );
}

#[test]
fn a_scenario_parses_as_another_controller_type_ignoring_the_keys_that_do_not_apply() {
    // the PID example (derivative, anti-windup) as every type
    let path = examples().join("puma-pid-step.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let pid = parse(&text);
    for kind in ControllerKind::ALL {
        let s = parse_scenario_as(&text, &examples(), kind).unwrap_or_else(|e| panic!("{}: {e}", kind.name()));
        assert_eq!(s.controller.kind, kind);
        assert_eq!(s.controller.model.is_some(), kind.is_model_based());
        assert_eq!(s.reference, pid.reference, "the same motion");
        let l = load_scenario_as(&path, kind).unwrap();
        assert_eq!((l.name.as_str(), l.controller.kind), ("puma-pid-step", kind));
        if kind == ControllerKind::Pid {
            assert_eq!(s.controller.gains, pid.controller.gains);
            assert_eq!(s.controller.anti_windup, pid.controller.anti_windup);
        }
    }
    // a computed-torque scenario with a wrong model, as PID: [controller.model] ignored
    let ct = minimal_controller("type = \"computed-torque\"") + "[controller.model]\nmass_scale = 1.2\n";
    let s = parse_scenario_as(&ct, &examples(), ControllerKind::Pid).unwrap();
    assert!(s.controller.model.is_none());
    assert_eq!(s.controller.model_error.mass_scale, 1.0);
    // still errors: an unknown type written, bad values of keys that do apply
    let e =
        input(parse_scenario_as(&minimal_controller("type = \"magic\""), &examples(), ControllerKind::Pd).unwrap_err());
    assert_eq!(e.item, "controller.type");
    let e = input(
        parse_scenario_as(&(ct.clone() + "payload_mass = -2\n"), &examples(), ControllerKind::Feedforward).unwrap_err(),
    );
    assert_eq!((e.item.as_str(), e.line), ("controller.model.payload_mass", Some(12)));
    // given motor-side gains cannot become computed torque's joint-side ones, and back
    let given = minimal("[controller.tune]\nomega = 40.0", "[controller]\ntype = \"pd\"\nkp = 5.0\nkd = 0.1\n");
    let e = input(parse_scenario_as(&given, &examples(), ControllerKind::ComputedTorque).unwrap_err());
    assert_eq!((e.item.as_str(), e.line), ("controller.kp", Some(8)), "{e}");
    assert!(e.message.contains("[controller.tune]"), "{e}");
    assert_eq!(parse_scenario_as(&given, &examples(), ControllerKind::PdGravity).unwrap().controller.gains[0].kp, 5.0);
    let p = parse_scenario_as(&given, &examples(), ControllerKind::P).unwrap();
    assert_eq!(p.controller.gains[0], Gains { kp: 5.0, kd: 0.0, ki: 0.0 }, "kd ignored for \"p\"");
    let given_ct = given.replace("type = \"pd\"", "type = \"computed-torque\"");
    assert!(parse_scenario_as(&given_ct, &examples(), ControllerKind::Pd).is_err());
}

#[test]
fn at_speed_runs_the_same_path_faster_and_keeps_the_hold() {
    let s = parse(&with_reference("type = \"quintic\"\nduration = 1.0"));
    let motion_end = s.reference.trajectory.duration();
    assert_eq!(motion_end, 1.0);
    let fast = s.at_speed(2.0).unwrap();
    assert_eq!(fast.name, format!("{} ×2", s.name));
    assert_eq!(fast.simulation.duration, motion_end / 2.0 + (s.simulation.duration - motion_end));
    assert_eq!(fast.reference.trajectory.duration(), 0.5);
    let n = s.model.nv();
    let sample = |s: &Scenario, t: f64| {
        let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        s.reference.trajectory.sample(t, &mut q, &mut qd, &mut qdd);
        (q, qd, qdd)
    };
    for t in [0.0, 0.1, 0.23, 0.4, 0.5, 0.7] {
        let (q2, qd2, qdd2) = sample(&fast, t);
        let (q1, qd1, qdd1) = sample(&s, 2.0 * t);
        for k in 0..n {
            assert!((q2[k] - q1[k]).abs() <= 1e-15, "q at {t}");
            assert!((qd2[k] - 2.0 * qd1[k]).abs() <= 1e-12, "q̇ doubles at {t}");
            assert!((qdd2[k] - 4.0 * qdd1[k]).abs() <= 1e-11, "q̈ × 4 at {t}");
        }
    }
    // slower, a step (its time scales), the run shorter than the motion, bad factors
    let slow = s.at_speed(0.5).unwrap();
    assert_eq!(slow.simulation.duration, 2.0 + (s.simulation.duration - 1.0));
    let step = parse(&with_reference("type = \"step\"\nat = 0.4"));
    let step2 = step.at_speed(2.0).unwrap();
    assert_eq!(step2.reference.kind, ReferenceKind::Step { at: 0.2 });
    assert_eq!(step2.simulation.duration, 0.2 + (step.simulation.duration - 0.4));
    let short = parse(&with_reference("type = \"quintic\"\nduration = 3.0"));
    assert!(short.simulation.duration < 3.0);
    assert_eq!(short.at_speed(2.0).unwrap().simulation.duration, short.simulation.duration / 2.0);
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = s.at_speed(bad).unwrap_err();
        assert_eq!(e.item, "speed", "{bad}");
    }
}
