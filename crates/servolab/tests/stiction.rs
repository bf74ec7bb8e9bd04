//! Coulomb friction that sticks, and the current-limited amplifier (docs/theory.md §2),
//! against closed forms and identities:
//!
//! - one joint held by static friction under a slowly rising load breaks away exactly when
//!   the load reaches |N| T_c (λ = −d for one joint), the event located to the integrator's
//!   tolerance; before that it does not move at all;
//! - a step too small to overcome the friction leaves the joint exactly still;
//! - a breakaway caused by a new command starts at the command's time (the mode check after
//!   the command), not one integration step later;
//! - friction never does positive work: over random chains with random friction and random
//!   commands, ∫ −f_c q̇ dt ≤ 0;
//! - with L_a > 0 and I_max, the current never exceeds I_max and ∫V i = ∫R i² + ∫K_t i θ̇_m +
//!   Δ(½ L i²).

mod common;

use common::{random_model, Rng};
use servolab::actuator::{ActuatorSpec, Drive, TorqueSource};
use servolab::control::{ControlInput, Controller, ControllerKind, ControllerSpec, Gains};
use servolab::dynamics;
use servolab::model::dh::parse_dh;
use servolab::scenario::parse_scenario;
use servolab::sim::integrator::{new_integrator, IntegratorKind, IntegratorOptions};
use servolab::sim::plant::{FrictionMode, RobotPlant};
use servolab::sim::{DisturbanceSettings, OdeSystem, ReferenceSettings, Setup, SimulationSettings, Simulator};
use servolab::trajectory::Profile;
use servolab::{Data, Model};

/// A one-joint arm turning about the vertical (gravity does nothing): J constant. Its drive
/// has N = 50 and Coulomb friction T_c+ = 0.1, T_c− = −0.15 N·m (5 and −7.5 N·m at the
/// joint); MOTOR is replaced by the motor's constants or by nothing (a torque source).
fn one_joint_text() -> String {
    common::dh::vertical_arm(
        "one-joint",
        "gravity = [0.0, 0.0, -9.81]\n",
        "[links.drive]\ngear_ratio = 50.0\ncoulomb_pos = 0.1\ncoulomb_neg = -0.15\nMOTOR\n",
    )
}

const MOTOR: &str =
    "rotor_inertia = 2e-4\nviscous_friction = 8e-4\ntorque_constant = 0.2\nback_emf = 0.2\nresistance = 2.0\n";

fn one_joint(motor: &str) -> Model {
    parse_dh(&one_joint_text().replace("MOTOR", motor)).unwrap()
}

/// The plant with extra states integrated along: the work of the friction torques
/// W_f = ∫ −f_c·q̇, and per motor the electrical input ∫V i, the copper loss ∫R i² and the
/// mechanical power ∫K_t i θ̇_m; every located event and every accepted state recorded.
struct Probe<'m> {
    plant: RobotPlant<'m>,
    d: usize,
    events: Vec<(f64, usize)>,
    states: Vec<(f64, Vec<f64>)>,
}

const EXTRA: usize = 4;
const WORK: usize = 0;
const E_IN: usize = 1;
const E_R: usize = 2;
const E_M: usize = 3;

impl<'m> Probe<'m> {
    fn new(model: &'m Model, actuators: Vec<ActuatorSpec>, disturbance: DisturbanceSettings) -> Self {
        let plant = RobotPlant::new(model, actuators, disturbance);
        let d = plant.dim();
        Self { plant, d, events: Vec::new(), states: Vec::new() }
    }

    /// Runs from (q0, 0) for `duration` with commands `u(t)` held over `period`, by `kind`
    /// (rtol 1e-11 for the adaptive method); returns the final state with the extras.
    fn run(
        &mut self,
        q0: &[f64],
        kind: IntegratorKind,
        duration: f64,
        period: f64,
        mut u: impl FnMut(f64) -> Vec<f64>,
    ) -> Vec<f64> {
        let n = q0.len();
        let mut x = vec![0.0; self.d + EXTRA];
        self.plant.initial_state(q0, &vec![0.0; n], &mut x[..self.d]);
        let opts = IntegratorOptions { dt: 1e-4, rtol: 1e-11, atol: 1e-12, ..IntegratorOptions::default() };
        let mut integrator = new_integrator(kind, x.len(), &opts);
        let steps = (duration / period).round() as usize;
        for s in 0..steps {
            let t = s as f64 * period;
            self.plant.u.copy_from_slice(&u(t));
            let d = self.d;
            self.plant.on_command(t, &mut x[..d]);
            integrator.advance(self, t, &mut x, period).unwrap();
        }
        x
    }
}

impl OdeSystem for Probe<'_> {
    fn dim(&self) -> usize {
        self.d + EXTRA
    }
    fn positions(&self) -> usize {
        self.plant.positions()
    }
    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) {
        let d = self.d;
        self.plant.rhs(t, &x[..d], &mut dx[..d]);
        let n = self.plant.model().nv();
        let f = self.plant.friction_torques();
        dx[d + WORK] = -(0..n).map(|k| f[k] * x[n + k]).sum::<f64>();
        let (mut e_in, mut e_r, mut e_m) = (0.0, 0.0, 0.0);
        for k in 0..n {
            if let ActuatorSpec::Motor(m) = &self.plant.actuators()[k] {
                let (v, i, _) = self.plant.actuator_output(k, &x[..d]);
                e_in += v * i;
                e_r += m.resistance * i * i;
                e_m += m.torque_constant * i * m.gear_ratio * x[n + k];
            }
        }
        dx[d + E_IN] = e_in;
        dx[d + E_R] = e_r;
        dx[d + E_M] = e_m;
    }
    fn events(&self) -> usize {
        self.plant.events()
    }
    fn event_values(&mut self, t: f64, x: &[f64], g: &mut [f64]) {
        let d = self.d;
        self.plant.event_values(t, &x[..d], g);
    }
    fn on_step(&mut self, t: f64, x: &mut [f64], which: Option<usize>) {
        let d = self.d;
        self.plant.on_step(t, &mut x[..d], which);
        if let Some(i) = which {
            self.events.push((t, i));
        }
        self.states.push((t, x.to_vec()));
    }
    fn rhs_changed_on_step(&self) -> bool {
        self.plant.rhs_changed_on_step()
    }
}

#[test]
fn a_rising_load_breaks_the_joint_away_exactly_at_the_static_limit() {
    let model = one_joint("");
    let (amplitude, frequency, start) = (10.0, 0.5, 0.1);
    let disturbance =
        DisturbanceSettings { torque: vec![0.0], start, sine_amplitude: vec![amplitude], sine_frequency: frequency };
    let mut p = Probe::new(&model, vec![ActuatorSpec::Torque(TorqueSource { limit: None })], disturbance);
    // d pushes backward (τ − d); one joint: λ = −d, so it holds while d ≤ |N| |T_c−| = 7.5 N·m
    let limit = 50.0 * 0.15;
    let t_star = start + (limit / amplitude).asin() / (2.0 * std::f64::consts::PI * frequency);
    let q0 = 0.3;
    p.run(&[q0], IntegratorKind::DormandPrince45, 1.0, 1e-3, |_| vec![0.0]);
    let (t_e, joint) = p.events[0];
    assert_eq!(joint, 0);
    assert!((t_e - t_star).abs() < 1e-9, "breakaway at {t_e}, closed form {t_star}");
    for (t, x) in &p.states {
        if *t < t_star - 1e-9 {
            assert_eq!((x[0], x[1]), (q0, 0.0), "moved before the breakaway, at t = {t}");
        } else if *t > t_star + 1e-6 {
            assert!(x[1] < 0.0, "not slipping backward at t = {t}: q̇ = {}", x[1]);
        }
    }
    assert_eq!(p.plant.modes()[0], FrictionMode::Backward);
}

#[test]
fn a_step_too_small_for_the_friction_leaves_the_joint_still() {
    // PD, K_p = 0.5 V/rad on e_m = N Δq = 50 · 0.02 = 1 rad: 0.5 V, τ = N K_t V / R_a = 2.5 N·m,
    // below |N| T_c+ = 5 N·m
    let dir = std::env::temp_dir().join(format!("servolab-stiction-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("one.toml"), one_joint_text().replace("MOTOR", MOTOR)).unwrap();
    for integrator in ["semi-implicit-euler", "rk4", "dormand-prince45"] {
        let text = format!(
            "model = \"one.toml\"\n[simulation]\nduration = 0.5\nintegrator = \"{integrator}\"\n\
             [initial]\nq = 0.3\n[controller]\ntype = \"pd\"\nkp = 0.5\nkd = 0.01\n\
             [reference]\ntype = \"step\"\ntarget = 0.32\nat = 0.1\n"
        );
        let s = parse_scenario(&text, &dir).unwrap();
        let out = Simulator::new(&s).run();
        assert!(out.failure.is_none());
        assert!(out.trace.q[0].iter().all(|&q| q == 0.3), "{integrator}: the joint moved");
        assert!(out.trace.qd[0].iter().all(|&v| v == 0.0), "{integrator}");
        assert!((out.trace.command[0].last().unwrap() - 0.5).abs() < 1e-12, "{integrator}");
    }
}

/// Commands 0 before `at`, `u` from then on (a sample time).
struct StepCommand {
    at: f64,
    u: f64,
}

impl Controller for StepCommand {
    fn name(&self) -> &str {
        "step command"
    }
    fn update(&mut self, input: &ControlInput, _dt: f64, u: &mut [f64]) {
        u[0] = if input.t >= self.at { self.u } else { 0.0 };
    }
    fn reset(&mut self) {}
}

#[test]
fn a_new_command_frees_a_stuck_joint_at_the_command_not_a_step_later() {
    // a torque source, no damping: after the breakaway J q̈ = u − |N| T_c+, so
    // q − q0 = ½ (u − 5)/J (t − t_c)² and the motion's start can be read back from q
    let model = one_joint("");
    let actuators = vec![ActuatorSpec::Torque(TorqueSource { limit: None })];
    let (q0, at, u) = (0.3, 0.05, 8.0);
    let mut data = Data::new(&model);
    let j = dynamics::crba_with_drives(&model, &mut data, &[q0])[(0, 0)];
    for integrator in [IntegratorKind::Rk4, IntegratorKind::DormandPrince45] {
        let reference = ReferenceSettings::point_to_point(Profile::Step, &[q0], &[q0], 0.0).unwrap();
        let controller = ControllerSpec::given(ControllerKind::Pd, vec![Gains { kp: 0.0, kd: 0.0, ki: 0.0 }]);
        let mut sim = SimulationSettings::new(0.06);
        sim.integrator = integrator;
        sim.rtol = 1e-12;
        sim.atol = 1e-14;
        let setup = Setup::new(model.clone(), actuators.clone(), controller, reference, sim);
        let out = Simulator::with_controller(&setup, Box::new(StepCommand { at, u })).run();
        assert!(out.failure.is_none(), "{:?}", out.failure);
        let tr = &out.trace;
        let last = tr.time.len() - 1;
        assert!((tr.time[last] - 0.06).abs() < 1e-12);
        let moved = tr.q[0][last] - q0;
        let start = tr.time[last] - (2.0 * j * moved / (u - 5.0)).sqrt();
        assert!((start - at).abs() < 1e-9, "{integrator}: the motion starts at {start}, the command at {at}");
        // and not before it
        for (t, q) in tr.time.iter().zip(&tr.q[0]) {
            if *t <= at {
                assert_eq!(*q, q0, "{integrator}: moved at t = {t}");
            }
        }
    }
}

/// Random chains with friction on every drive and random torques held over 5 ms.
fn random_friction_case(seed: u64, n: usize) -> (Model, Vec<Vec<f64>>) {
    let mut model = random_model(seed, n, false);
    let mut rng = Rng::new(seed ^ 0xF21C);
    for k in 0..n {
        let mut d = Drive::with_gear(if rng.uniform() < 0.5 { -1.0 } else { 1.0 } * rng.range(1.0, 80.0));
        d.rotor_inertia = rng.range(0.0, 1e-5);
        d.viscous_friction = rng.range(0.0, 1e-4);
        d.coulomb_pos = rng.range(0.0, 0.05);
        d.coulomb_neg = -rng.range(0.0, 0.05);
        model.set_drive(k, Some(d));
    }
    let commands = (0..40).map(|_| rng.vector(n, -3.0, 3.0)).collect();
    (model, commands)
}

#[test]
fn friction_never_does_positive_work_on_random_chains() {
    let mut stuck_seen = 0;
    for seed in 0..24u64 {
        let n = 1 + (seed as usize % 6);
        let (model, commands) = random_friction_case(seed, n);
        let actuators = vec![ActuatorSpec::Torque(TorqueSource { limit: None }); n];
        let mut p = Probe::new(&model, actuators, DisturbanceSettings::zero(n));
        let q0 = Rng::new(seed).vector(n, -1.0, 1.0);
        let period = 5e-3;
        let x = p.run(&q0, IntegratorKind::DormandPrince45, 0.2, period, |t| {
            commands[((t / period).round() as usize).min(commands.len() - 1)].clone()
        });
        let work = x[p.d + WORK];
        // |work| is what the friction dissipated; a positive value beyond round-off is wrong
        let scale: f64 = p.states.len() as f64 * 1e-15;
        assert!(work <= scale, "seed {seed}, n = {n}: friction did work {work} J");
        stuck_seen += p.states.iter().filter(|(_, s)| (0..n).any(|k| s[n + k] == 0.0)).count().min(1);
    }
    assert!(stuck_seen > 0, "no case ever stuck: the property was not exercised");
}

#[test]
fn the_current_limit_holds_the_current_and_the_energy_balance_closes() {
    let (inductance, limit) = (2e-3, 1.5);
    let model =
        one_joint(&format!("{MOTOR}inductance = {inductance}\ncurrent_limit = {limit}\nvoltage_limit = 24.0\n"));
    let actuators = ActuatorSpec::of_model(&model).unwrap();
    let ActuatorSpec::Motor(m) = actuators[0].clone() else { panic!("a motor") };
    let mut p = Probe::new(&model, actuators, DisturbanceSettings::zero(1));
    // 24 V at rest would drive 12 A: the amplifier holds 1.5 A until the back-EMF brings the
    // current below it, then the commanded −24 V drives it to −1.5 A
    let x = p.run(&[0.0], IntegratorKind::DormandPrince45, 0.6, 1e-3, |t| vec![if t < 0.3 { 24.0 } else { -24.0 }]);
    let d = p.d;
    let i_index = 2;
    let (mut held_high, mut held_low) = (false, false);
    for (_, s) in &p.states {
        assert!(s[i_index].abs() <= limit, "i = {} above I_max", s[i_index]);
        held_high |= s[i_index] == limit;
        held_low |= s[i_index] == -limit;
    }
    assert!(held_high && held_low, "the limit was never reached: the test does not test it");
    // ∫V i = ∫R i² + ∫K_t i θ̇_m + ½ L i(T)² (i(0) = 0)
    let stored = 0.5 * m.inductance * x[i_index] * x[i_index];
    let (e_in, e_r, e_m) = (x[d + E_IN], x[d + E_R], x[d + E_M]);
    let gap = e_in - e_r - e_m - stored;
    assert!(gap.abs() < 1e-8 * e_in.abs(), "∫V i = {e_in}, ∫R i² = {e_r}, ∫K_t i θ̇ = {e_m}, ½ L i² = {stored}");
}

#[test]
fn the_simulated_current_never_passes_the_limit() {
    // the scenario path: PD steps on the one-joint arm with L_a > 0 and I_max
    let dir = std::env::temp_dir().join(format!("servolab-stiction-i-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let motor = format!("{MOTOR}inductance = 2e-3\ncurrent_limit = 1.5\nvoltage_limit = 24.0\n");
    std::fs::write(dir.join("one.toml"), one_joint_text().replace("MOTOR", &motor)).unwrap();
    for integrator in ["semi-implicit-euler", "rk4", "dormand-prince45"] {
        let text = format!(
            "model = \"one.toml\"\n[simulation]\nduration = 0.5\nintegrator = \"{integrator}\"\n\
             [initial]\nq = 0.0\n[controller]\ntype = \"pd\"\nkp = 20.0\nkd = 0.5\n\
             [reference]\ntype = \"step\"\ntarget = 1.0\n"
        );
        let s = parse_scenario(&text, &dir).unwrap();
        let out = Simulator::new(&s).run();
        assert!(out.failure.is_none(), "{integrator}: {:?}", out.failure);
        let peak = out.trace.current[0].iter().fold(0.0f64, |a, i| a.max(i.abs()));
        assert!(peak <= 1.5, "{integrator}: {peak} A");
        assert_eq!(peak, 1.5, "{integrator}: the limit was not reached");
        // where the current is at the limit, the voltage applied is what holds it, R_a i + K_b N q̇,
        // unless that is more than V_max: then the current is let go at V_max
        for (k, &i) in out.trace.current[0].iter().enumerate() {
            let (v, qd) = (out.trace.command[0][k], out.trace.qd[0][k]);
            let hold = 2.0 * i + 0.2 * 50.0 * qd;
            if i.abs() == 1.5 {
                let released = v.abs() == 24.0 && hold.abs() >= 24.0;
                assert!((v - hold).abs() < 1e-9 || released, "{integrator}: V = {v} at i = {i}, holding needs {hold}");
            }
        }
    }
}

/// The committed event-driven reference of `tools/reference/gen_stiction.py` (Pinocchio for
/// the rigid body, the motor and the sampled PID from the equations, SciPy's DOP853 at rtol
/// 1e-12 with terminal events; `tests/data/stiction/`): the scenario run by the simulator
/// agrees with it at every reference sample (every 10 ms), and the friction joint is at rest
/// exactly where the reference has it stuck.
fn check_against_reference(case: &str) -> (servolab::sim::RunOutput, serde_json::Value) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/stiction");
    let reference: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join(format!("{case}.reference.json"))).unwrap()).unwrap();
    let setup = servolab::scenario::load_scenario(&dir.join(format!("{case}.toml"))).unwrap();
    let out = Simulator::new(&setup).run();
    assert!(out.failure.is_none(), "{case}: {:?}", out.failure);
    let tr = &out.trace;
    let num = |v: &serde_json::Value| v.as_f64().unwrap();
    let samples = &reference["samples"];
    let times = samples["t"].as_array().unwrap();
    let n = setup.model.nv();
    let (mut worst_q, mut worst_u) = (0.0f64, 0.0f64);
    for (i, t) in times.iter().map(num).enumerate() {
        let row =
            tr.time.iter().position(|&s| (s - t).abs() < 1e-9).unwrap_or_else(|| panic!("{case}: no sample at {t}"));
        for k in 0..n {
            worst_q = worst_q.max((tr.q[k][row] - num(&samples["q"][i][k])).abs());
            worst_u = worst_u.max((tr.command[k][row] - num(&samples["u"][i][k])).abs());
        }
    }
    assert!(worst_q < 1e-9, "{case}: q differs from the reference by {worst_q:e} rad");
    assert!(worst_u < 1e-6, "{case}: u differs from the reference by {worst_u:e} V");
    // stuck from each "stick" to the next "breakaway" of the friction joint, moving otherwise
    let joint = reference["summary"]["friction_joint"].as_u64().unwrap() as usize;
    let events = reference["events"].as_array().unwrap();
    let mut stuck_from = None;
    let mut intervals = Vec::new();
    for e in events {
        match e["kind"].as_str().unwrap() {
            "stick" => stuck_from = Some(num(&e["t"])),
            "breakaway" => intervals.extend(stuck_from.take().map(|s| (s, num(&e["t"])))),
            _ => {}
        }
    }
    intervals.extend(stuck_from.map(|s| (s, f64::INFINITY)));
    for (row, &t) in tr.time.iter().enumerate() {
        let inside = intervals.iter().any(|&(a, b)| t > a + 1e-6 && t < b - 1e-6);
        let outside = intervals.iter().all(|&(a, b)| t < a - 1e-6 || t > b + 1e-6);
        let qd = tr.qd[joint][row];
        if inside {
            assert_eq!(qd, 0.0, "{case}: joint {} moves at t = {t} where the reference holds it", joint + 1);
        } else if outside && t > 0.0 {
            assert_ne!(qd, 0.0, "{case}: joint {} at rest at t = {t} where the reference moves it", joint + 1);
        }
    }
    (out, reference)
}

#[test]
fn the_ur5_elbow_held_by_static_friction_never_moves() {
    let (out, reference) = check_against_reference("ur5-elbow-holds");
    let q0 = out.trace.q[2][0];
    assert!(out.trace.q[2].iter().all(|&q| q == q0), "the elbow moved");
    // the reference's holding torque stays within 62 % of the limit; the diagonal rule would
    // have asked twice the limit (and freed the elbow)
    let s = &reference["summary"];
    assert!(s["max_holding_fraction_of_limit"].as_f64().unwrap() < 0.7);
    assert!(s["max_abs_wrong_rule_Dkk_ak"].as_f64().unwrap() > s["limit_pos"].as_f64().unwrap());
}

#[test]
fn puma_pid_with_friction_on_the_shoulder_sticks_where_and_when_the_reference_does() {
    let (out, reference) = check_against_reference("puma-pid-j2-sticks");
    // the long stick: the reference holds joint 2 at e = 1.14e-4 rad from 1.092 s to 2.642 s
    let stick = reference["summary"]["stick_times"][3].as_f64().unwrap();
    let error = reference["summary"]["stick_errors"][3].as_f64().unwrap();
    let row = out.trace.time.iter().position(|&t| t > stick + 0.01).unwrap();
    let e = out.trace.error[1][row];
    assert!((e - error).abs() < 1e-9, "joint 2 held at e = {e}, the reference at {error}");
    assert!(e.abs() > 1e-4, "PID does not take the error to zero under static friction");
}
