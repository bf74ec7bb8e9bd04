//! The exact linearization (`analysis::linearize`) against central finite differences of the
//! simulator's own right-hand side (`sim::plant::RobotPlant`, with the control law applied
//! continuously for the closed loop), on the Puma 560, the UR5 with its drives file and seeded
//! random chains; and its identities: with no coupling the coupled eigenvalues are the
//! designed poles, and on the Puma they approach them as the gear ratio grows.

mod common;

use common::{random_model, Rng};
use nalgebra::DMatrix;
use servolab::actuator::{ActuatorSpec, Drive};
use servolab::analysis::linearize::{self, ClosedLoop, Linearization, OperatingPoint};
use servolab::analysis::Complex;
use servolab::control::tuning::{Derivative, Gains};
use servolab::control::{ControllerKind, ControllerSpec, Tuning};
use servolab::model::{self, LoadOptions};
use servolab::sim::plant::RobotPlant;
use servolab::sim::{DisturbanceSettings, OdeSystem};
use servolab::Model;
use std::path::PathBuf;

/// Central-difference step. The error of (f(x+h) − f(x−h)) / 2h is h²/6 |f'''| (truncation)
/// plus about ε |f| / h (rounding): with |f''' | ≲ 1e4 and |f| ≲ 1e5 (the currents' di/dt)
/// on these models, h = 1e-5 gives ≲ 2e-7 + 2e-6 · 1e-5 relative; [`TOL`] = 1e-6 relative to
/// max(1, |entry|), the bound, leaves a margin, while a missing term is far beyond it.
const H: f64 = 1e-5;
const TOL: f64 = 1e-6;

fn puma() -> Model {
    model::load("builtin:puma560", &LoadOptions::default()).unwrap()
}

fn ur5() -> Model {
    let dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples"));
    let opts = LoadOptions { drives: Some(dir.join("drives/ur5-drives.toml")), ..Default::default() };
    model::load(&dir.join("urdf/ur5_robot.urdf").to_string_lossy(), &opts).unwrap()
}

/// A random chain with a DC-motor drive on every joint (gear ratios 5…100, some with L_a > 0).
fn random_driven(seed: u64, n: usize) -> Model {
    let mut m = random_model(seed, n, false);
    let mut rng = Rng::new(seed ^ 0xD21E);
    for k in 0..n {
        let mut d = Drive::with_gear(rng.range(5.0, 100.0) * if rng.uniform() < 0.3 { -1.0 } else { 1.0 });
        d.rotor_inertia = rng.range(1e-5, 1e-3);
        d.viscous_friction = rng.range(0.0, 1e-3);
        d.coulomb_pos = rng.range(0.0, 0.2);
        d.coulomb_neg = -rng.range(0.0, 0.2);
        d.torque_constant = Some(rng.range(0.05, 0.5));
        d.back_emf = Some(rng.range(0.05, 0.5));
        d.resistance = Some(rng.range(0.5, 5.0));
        d.inductance = Some(if rng.uniform() < 0.5 { rng.range(1e-4, 5e-3) } else { 0.0 });
        m.set_drive(k, Some(d));
    }
    m
}

/// The model's actuators without command or current limits: the linearization is of the
/// smooth part, inside the limits (a saturated command has zero derivative).
fn unlimited(model: &Model) -> Vec<ActuatorSpec> {
    ActuatorSpec::of_model(model)
        .unwrap()
        .into_iter()
        .map(|a| match a {
            ActuatorSpec::Motor(mut m) => {
                m.voltage_limit = None;
                m.current_limit = None;
                ActuatorSpec::Motor(m)
            }
            ActuatorSpec::Torque(_) => ActuatorSpec::Torque(Default::default()),
        })
        .collect()
}

/// Gives every motor of `acts` the inductance `l` [H].
fn with_inductance(acts: &mut [ActuatorSpec], l: f64) {
    for a in acts {
        if let ActuatorSpec::Motor(m) = a {
            m.inductance = l;
        }
    }
}

/// A moving operating point (q̇₀ away from 0 on every joint, so Coulomb friction keeps its
/// kinetic value across the differences).
fn moving_point(model: &Model, seed: u64) -> OperatingPoint {
    let mut rng = Rng::new(seed);
    let n = model.nv();
    let q = servolab::rng::SplitMix64::new(seed).configuration(model);
    let qd = (0..n).map(|_| rng.range(0.2, 1.0) * if rng.uniform() < 0.5 { -1.0 } else { 1.0 }).collect();
    OperatingPoint { q, qd, qdd: rng.vector(n, -1.0, 1.0) }
}

/// The plant with its friction modes set for `op`.
fn plant_at<'m>(model: &'m Model, acts: &[ActuatorSpec], op: &OperatingPoint, d: Vec<f64>) -> RobotPlant<'m> {
    let n = model.nv();
    let mut dist = DisturbanceSettings::zero(n);
    dist.torque = d;
    let mut p = RobotPlant::new(model, acts.to_vec(), dist);
    let mut x = vec![0.0; p.dim()];
    p.initial_state(&op.q, &op.qd, &mut x);
    p
}

/// Central differences of `f` at `x` (column k: ∂f/∂x_k).
fn jacobian(x: &[f64], rows: usize, mut f: impl FnMut(&[f64]) -> Vec<f64>) -> DMatrix<f64> {
    let mut j = DMatrix::zeros(rows, x.len());
    let mut xp = x.to_vec();
    for k in 0..x.len() {
        xp[k] = x[k] + H;
        let fp = f(&xp);
        xp[k] = x[k] - H;
        let fm = f(&xp);
        xp[k] = x[k];
        for r in 0..rows {
            j[(r, k)] = (fp[r] - fm[r]) / (2.0 * H);
        }
    }
    j
}

/// Largest |a − b| / max(1, |b|) over the entries.
fn rel(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    assert_eq!(a.shape(), b.shape());
    a.iter().zip(b.iter()).map(|(x, y)| (x - y).abs() / y.abs().max(1.0)).fold(0.0, f64::max)
}

/// The plant's ẋ at (x, u, d).
fn plant_rhs(model: &Model, acts: &[ActuatorSpec], op: &OperatingPoint, x: &[f64], u: &[f64], d: &[f64]) -> Vec<f64> {
    let mut p = plant_at(model, acts, op, d.to_vec());
    p.u.copy_from_slice(u);
    let mut dx = vec![0.0; p.dim()];
    p.rhs(0.0, x, &mut dx);
    dx
}

fn check_open_loop(name: &str, model: &Model, acts: &[ActuatorSpec], op: &OperatingPoint) -> Linearization {
    let n = model.nv();
    let lin = linearize::plant(model, acts, op).unwrap();
    let dim = lin.states.len();
    let zero = vec![0.0; n];
    // at the operating point the plant moves as it should: ẋ = (q̇₀, q̈₀, 0)
    let f0 = plant_rhs(model, acts, op, &lin.x0, &lin.u0, &zero);
    for k in 0..n {
        assert!((f0[k] - op.qd[k]).abs() < 1e-12, "{name}: q̇");
        assert!(
            (f0[n + k] - op.qdd[k]).abs() < 1e-8 * op.qdd[k].abs().max(1.0),
            "{name}: q̈ {} vs {}",
            f0[n + k],
            op.qdd[k]
        );
    }
    assert!(f0[2 * n..].iter().all(|d| d.abs() < 1e-8), "{name}: di/dt at the operating point");
    let a = jacobian(&lin.x0, dim, |x| plant_rhs(model, acts, op, x, &lin.u0, &zero));
    let e = rel(&lin.a, &a);
    assert!(e < TOL, "{name}: A off finite differences by {e:e}");
    let b = jacobian(&lin.u0, dim, |u| plant_rhs(model, acts, op, &lin.x0, u, &zero));
    let e = rel(&lin.b, &b);
    assert!(e < TOL, "{name}: B off finite differences by {e:e}");
    let bd = jacobian(&zero, dim, |d| plant_rhs(model, acts, op, &lin.x0, &lin.u0, d));
    let e = rel(&lin.b_d, &bd);
    assert!(e < TOL, "{name}: B_d off finite differences by {e:e}");
    lin
}

#[test]
fn open_loop_matches_finite_differences_on_the_puma() {
    let m = puma();
    let mut acts = unlimited(&m);
    for seed in 1..=3 {
        let lin = check_open_loop("puma", &m, &acts, &moving_point(&m, seed));
        assert_eq!(lin.states.len(), 12);
    }
    // and with armature inductance: three states more
    with_inductance(&mut acts, 2e-3);
    let lin = check_open_loop("puma L_a", &m, &acts, &moving_point(&m, 7));
    assert_eq!(lin.states.len(), 18);
    assert_eq!(lin.states[12], "i[joint1]");
}

#[test]
fn open_loop_matches_finite_differences_on_the_ur5_with_drives() {
    let m = ur5();
    let mut acts = unlimited(&m);
    check_open_loop("ur5", &m, &acts, &moving_point(&m, 11));
    with_inductance(&mut acts, 1e-3);
    check_open_loop("ur5 L_a", &m, &acts, &moving_point(&m, 12));
}

#[test]
fn open_loop_matches_finite_differences_on_random_chains() {
    for seed in 0..8 {
        let n = 2 + (seed as usize % 5);
        let m = random_driven(100 + seed, n);
        let acts = unlimited(&m);
        check_open_loop(&format!("random chain {seed}"), &m, &acts, &moving_point(&m, seed));
    }
    // joints without drives: ideal torque sources
    let m = random_model(42, 4, false);
    check_open_loop("random chain, torque sources", &m, &unlimited(&m), &moving_point(&m, 42));
}

/// The continuous control law of `spec` at closed-loop state `x` (the layout of
/// `linearize::closed_loop`'s states), reference r and rate ṙ: the commands.
fn law(cl: &ClosedLoop, spec: &ControllerSpec, acts: &[ActuatorSpec], x: &[f64], r: &[f64], rd: &[f64]) -> Vec<f64> {
    let n = r.len();
    (0..n)
        .map(|k| {
            let g = spec.gains[k];
            let nk = acts[k].actuator().linear().gear_ratio;
            let name = cl.linear.states[k].trim_start_matches("q[").trim_end_matches(']').to_string();
            let z = cl.linear.states.iter().position(|s| *s == format!("z[{name}]")).map_or(0.0, |i| x[i]);
            let raw_d = match spec.derivative {
                Derivative::Measurement => -g.kd * nk * x[n + k],
                Derivative::Error => g.kd * nk * (rd[k] - x[n + k]),
            };
            let d = cl.linear.states.iter().position(|s| *s == format!("D[{name}]")).map_or(raw_d, |i| x[i]);
            g.kp * nk * (r[k] - x[k]) + z + d
        })
        .collect()
}

/// The closed loop's ẋ: the plant with the law applied continuously, and the controller states.
#[allow(clippy::too_many_arguments)]
fn closed_rhs(
    model: &Model,
    acts: &[ActuatorSpec],
    spec: &ControllerSpec,
    cl: &ClosedLoop,
    op: &OperatingPoint,
    x: &[f64],
    r: &[f64],
    rd: &[f64],
) -> Vec<f64> {
    let n = model.nv();
    let u = law(cl, spec, acts, x, r, rd);
    let mut p = plant_at(model, acts, op, vec![0.0; n]);
    let np = p.dim();
    p.u.copy_from_slice(&u);
    let mut dx = vec![0.0; x.len()];
    p.rhs(0.0, &x[..np], &mut dx[..np]);
    for (i, s) in cl.linear.states.iter().enumerate().skip(np) {
        let name = &s[2..s.len() - 1];
        let k = model.joint_index(name).unwrap();
        let (g, nk) = (spec.gains[k], acts[k].actuator().linear().gear_ratio);
        dx[i] = if s.starts_with("z[") {
            g.ki * nk * (r[k] - x[k])
        } else {
            let raw_d = match spec.derivative {
                Derivative::Measurement => -g.kd * nk * x[n + k],
                Derivative::Error => g.kd * nk * (rd[k] - x[n + k]),
            };
            (raw_d - x[i]) / spec.derivative_filter
        };
    }
    dx
}

fn check_closed_loop(name: &str, model: &Model, acts: &[ActuatorSpec], spec: &ControllerSpec, op: &OperatingPoint) {
    let cl = linearize::closed_loop(model, acts, spec, op).unwrap();
    let dim = cl.linear.states.len();
    // at x₀ with r₀ the law applies u₀
    let u = law(&cl, spec, acts, &cl.linear.x0, &cl.r0, &op.qd);
    for (u, u0) in u.iter().zip(&cl.linear.u0) {
        assert!((u - u0).abs() < 1e-9 * u0.abs().max(1.0), "{name}: u₀");
    }
    let f = |x: &[f64], r: &[f64], rd: &[f64]| closed_rhs(model, acts, spec, &cl, op, x, r, rd);
    let a = jacobian(&cl.linear.x0, dim, |x| f(x, &cl.r0, &op.qd));
    let e = rel(&cl.linear.a, &a);
    assert!(e < TOL, "{name}: closed-loop A off finite differences by {e:e}");
    let b = jacobian(&cl.r0, dim, |r| f(&cl.linear.x0, r, &op.qd));
    let e = rel(&cl.linear.b, &b);
    assert!(e < TOL, "{name}: closed-loop B off finite differences by {e:e}");
    let br = jacobian(&op.qd, dim, |rd| f(&cl.linear.x0, &cl.r0, rd));
    let e = rel(&cl.b_rate, &br);
    assert!(e < TOL, "{name}: closed-loop B_rate off finite differences by {e:e}");
}

/// Tuned gains of `kind` for ζ, ω on `model`.
fn tuned(kind: ControllerKind, model: &Model, acts: &[ActuatorSpec], omega: f64, zeta: f64) -> ControllerSpec {
    let n = model.nv();
    let mut t = Tuning::new(n, omega, zeta);
    t.samples = 200;
    ControllerSpec::tuned(kind, model, acts, &t, &vec![0.01; n]).unwrap()
}

#[test]
fn closed_loop_matches_finite_differences() {
    let m = puma();
    let acts = unlimited(&m);
    for kind in [ControllerKind::P, ControllerKind::Pd, ControllerKind::Pid] {
        let spec = tuned(kind, &m, &acts, 30.0, 0.8);
        check_closed_loop(kind.name(), &m, &acts, &spec, &moving_point(&m, 3));
    }
    // the derivative on the error, with a filter, and currents
    let mut spec = tuned(ControllerKind::Pid, &m, &acts, 30.0, 0.8);
    spec.derivative = Derivative::Error;
    spec.derivative_filter = 2e-3;
    let mut la = acts.clone();
    with_inductance(&mut la, 1e-3);
    check_closed_loop("pid on the error, filtered, L_a", &m, &la, &spec, &moving_point(&m, 4));
    let u = ur5();
    let ua = unlimited(&u);
    check_closed_loop("ur5 pid", &u, &ua, &tuned(ControllerKind::Pid, &u, &ua, 20.0, 1.0), &moving_point(&u, 5));
    for seed in 0..4 {
        let r = random_driven(200 + seed, 3 + seed as usize % 3);
        let ra = unlimited(&r);
        let g = vec![Gains { kp: 5.0, kd: 0.2, ki: 3.0 }; r.nv()];
        let spec = ControllerSpec::given(ControllerKind::Pid, g);
        check_closed_loop(&format!("random {seed}"), &r, &ra, &spec, &moving_point(&r, seed));
    }
}

#[test]
fn model_based_controllers_are_refused_naming_the_type() {
    let m = puma();
    let acts = unlimited(&m);
    let spec = tuned(ControllerKind::ComputedTorque, &m, &acts, 30.0, 1.0);
    let e = linearize::closed_loop(&m, &acts, &spec, &OperatingPoint::at_rest(&[0.0; 6])).unwrap_err();
    assert_eq!(e.item, "controller.type");
    assert!(e.message.contains("computed-torque"), "{e}");
}

#[test]
fn bad_operating_points_are_errors_naming_the_entry() {
    let m = puma();
    let acts = unlimited(&m);
    let e = linearize::plant(&m, &acts, &OperatingPoint::at_rest(&[0.0; 5])).unwrap_err();
    assert_eq!(e.item, "q");
    let mut op = OperatingPoint::at_rest(&[0.0; 6]);
    op.qd[2] = f64::NAN;
    assert_eq!(linearize::plant(&m, &acts, &op).unwrap_err().item, "qd[2]");
}

/// Sorted copy of every joint's designed poles.
fn designed(cl: &ClosedLoop) -> Vec<Complex> {
    let mut p: Vec<Complex> = cl.independent_poles.iter().flatten().copied().collect();
    p.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    p
}

/// The largest distance from each designed pole to its paired eigenvalue, relative to |pole|.
fn worst_pair(cl: &ClosedLoop) -> f64 {
    assert_eq!(cl.pairs.len(), cl.eigenvalues.len(), "every eigenvalue paired");
    cl.max_relative_pole_shift
}

#[test]
fn without_coupling_the_eigenvalues_are_the_designed_poles() {
    // one revolute joint about the vertical: d_11 constant, gravity does no work on it, so
    // J_eff is exact at every pose and the loop is the design's, to rounding
    let mut m = random_driven(7, 1);
    m.set_gravity(servolab::spatial::Vec3::zeros());
    let mut acts = unlimited(&m);
    with_inductance(&mut acts, 0.0);
    for (kind, zeta) in [(ControllerKind::Pd, 0.6), (ControllerKind::Pid, 0.7), (ControllerKind::P, 1.5)] {
        let spec = tuned(kind, &m, &acts, 25.0, zeta);
        if kind != ControllerKind::Pid {
            // the designed poles are −ζω ± ω√(ζ² − 1) (P takes the PD design's K_p only, so
            // its ζ is B_eff / (2 J ω) instead: checked as roots below)
            let cl = linearize::closed_loop(&m, &acts, &spec, &OperatingPoint::at_rest(&[0.0])).unwrap();
            if kind == ControllerKind::Pd {
                let (w, z) = (25.0, zeta);
                let want =
                    [Complex::new(-z * w, -w * (1.0 - z * z).sqrt()), Complex::new(-z * w, w * (1.0 - z * z).sqrt())];
                for p in &want {
                    assert!(
                        cl.independent_poles[0].iter().any(|x| (x - p).norm() < 1e-9 * w),
                        "{:?}",
                        cl.independent_poles
                    );
                }
            }
        }
        for q in [-1.0, 0.3] {
            let cl = linearize::closed_loop(&m, &acts, &spec, &OperatingPoint::at_rest(&[q])).unwrap();
            let e = worst_pair(&cl);
            assert!(
                e < 1e-9,
                "{}: coupled vs designed {e:e}: {:?} vs {:?}",
                kind.name(),
                cl.eigenvalues,
                designed(&cl)
            );
        }
    }
    // a chain whose D is diagonal and constant: three prismatic joints along x, y, z carrying
    // point masses (a Cartesian robot), no gravity
    let mut b = servolab::ModelBuilder::new("cartesian");
    b.gravity(servolab::spatial::Vec3::zeros());
    let axes = [servolab::spatial::Vec3::x(), servolab::spatial::Vec3::y(), servolab::spatial::Vec3::z()];
    for (i, ax) in axes.iter().enumerate() {
        let parent = if i == 0 { None } else { Some(i - 1) };
        let mut spec = servolab::model::JointSpec::prismatic(
            &format!("j{i}"),
            parent,
            servolab::spatial::Transform::identity(),
            *ax,
        );
        spec.limits = servolab::model::Limits { lower: -1.0, upper: 1.0, velocity: 1.0, effort: 100.0 };
        let j = b.add_joint(spec).unwrap();
        b.add_inertia(
            Some(j),
            servolab::spatial::Transform::identity(),
            servolab::spatial::Inertia::from_com(
                2.0 + i as f64,
                servolab::spatial::Vec3::zeros(),
                servolab::spatial::Mat3::identity() * 0.01,
            ),
        );
    }
    let mut m = b.build().unwrap();
    let mut rng = Rng::new(3);
    for k in 0..3 {
        let mut d = Drive::with_gear(rng.range(2.0, 20.0));
        d.rotor_inertia = 1e-3;
        d.viscous_friction = 1e-4;
        d.torque_constant = Some(0.2);
        d.resistance = Some(1.5);
        m.set_drive(k, Some(d));
    }
    let acts = unlimited(&m);
    let spec = tuned(ControllerKind::Pid, &m, &acts, 15.0, 0.5);
    let cl = linearize::closed_loop(&m, &acts, &spec, &OperatingPoint::at_rest(&[0.2, -0.3, 0.1])).unwrap();
    let e = worst_pair(&cl);
    assert!(e < 1e-9, "cartesian: coupled vs designed {e:e}");
    assert!(cl.stable);
}

#[test]
fn on_the_puma_the_coupled_loop_approaches_the_design_as_the_gear_ratio_grows() {
    // N from direct drive to 400 on every joint (the Puma's own are 53 … 108), re-tuned for
    // the same ζ, ω at each N (as the lecture's independent-joint design is)
    let nominal = [0.0, std::f64::consts::FRAC_PI_4, -std::f64::consts::PI, 0.0, std::f64::consts::FRAC_PI_4, 0.0];
    let own = puma();
    let mut shifts = Vec::new();
    for n in [1.0, 10.0, 100.0, 400.0] {
        // every joint's |N| set to n, keeping its sign
        let mut m = own.clone();
        for k in 0..6 {
            let mut d = m.joint(k).drive.clone().unwrap();
            d.gear_ratio = n * d.gear_ratio.signum();
            m.set_drive(k, Some(d));
        }
        let acts = unlimited(&m);
        let spec = tuned(ControllerKind::Pd, &m, &acts, 20.0, 0.7);
        let cl = linearize::closed_loop(&m, &acts, &spec, &OperatingPoint::at_rest(&nominal)).unwrap();
        shifts.push((n, cl.max_relative_pole_shift, cl.min_damping_ratio));
    }
    println!("N, largest relative pole shift, worst damping ratio: {shifts:?}");
    for w in shifts.windows(2) {
        assert!(w[1].1 < w[0].1, "the pole shift grows from N = {} to {}: {shifts:?}", w[0].0, w[1].0);
    }
    // at N = 400 the design holds to a few per cent; at direct drive it does not
    assert!(shifts[3].1 < 0.05, "{shifts:?}");
    assert!(shifts[0].1 > 0.1, "{shifts:?}");
    // and the worst damping approaches the designed ζ = 0.7
    assert!((shifts[3].2 - 0.7).abs() < 0.05, "{shifts:?}");
}

#[test]
fn eigenvalues_of_a_known_matrix() {
    // the companion matrix of (s + 1)(s² + 2s + 5): −1, −1 ± 2i
    let a = DMatrix::from_row_slice(3, 3, &[-3.0, -7.0, -5.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]);
    let ev = linearize::eigenvalues(&a);
    let want = [Complex::new(-1.0, -2.0), Complex::new(-1.0, 0.0), Complex::new(-1.0, 2.0)];
    assert_eq!(ev.len(), 3);
    for w in &want {
        assert!(ev.iter().any(|e| (e - w).norm() < 1e-12), "{ev:?}");
    }
    assert_eq!(linearize::damping_ratio(Complex::new(-3.0, 4.0)), 0.6);
}
