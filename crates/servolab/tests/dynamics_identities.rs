//! The dynamics algorithms checked against each other and against Lagrange's equations on
//! seeded random trees of 1–30 joints (STYLE.md §7: Pinocchio's unit tests run aba on
//! rnea's output; RigidBodyDynamics.jl builds random mechanisms).

mod common;

use common::{max_rel_err, random_model, Rng};
use nalgebra::{DMatrix, DVector};
use proptest::prelude::*;
use servolab::dynamics::*;
use servolab::{Data, Model};

struct State {
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
}

fn random_state(model: &Model, seed: u64) -> State {
    let mut rng = Rng::new(seed ^ 0xABCD);
    let n = model.nv();
    State { q: rng.vector(n, -2.0, 2.0), qd: rng.vector(n, -2.0, 2.0), qdd: rng.vector(n, -2.0, 2.0) }
}

fn mass_matrix(model: &Model, q: &[f64]) -> DMatrix<f64> {
    let mut data = Data::new(model);
    crba(model, &mut data, q).clone()
}

/// Central difference of D(q) along direction `dir`: Σ_i ∂D/∂q_i dir_i.
fn mass_derivative(model: &Model, q: &[f64], dir: &[f64]) -> DMatrix<f64> {
    let h = 1e-6;
    let qp: Vec<f64> = q.iter().zip(dir).map(|(a, b)| a + h * b).collect();
    let qm: Vec<f64> = q.iter().zip(dir).map(|(a, b)| a - h * b).collect();
    (mass_matrix(model, &qp) - mass_matrix(model, &qm)) / (2.0 * h)
}

fn unit(n: usize, k: usize) -> Vec<f64> {
    let mut e = vec![0.0; n];
    e[k] = 1.0;
    e
}

fn check_model(model: &Model, seed: u64) {
    let n = model.nv();
    let s = random_state(model, seed);
    let mut data = Data::new(model);
    let tau = rnea(model, &mut data, &s.q, &s.qd, &s.qdd).to_vec();

    // aba(rnea(q̈)) = q̈
    let qdd = aba(model, &mut data, &s.q, &s.qd, &tau).to_vec();
    assert!(max_rel_err(&qdd, &s.qdd) < 1e-9, "aba∘rnea: {qdd:?} vs {:?}", s.qdd);

    // D q̈ + C q̇ + g = rnea, and C q̇ + g = rnea(q, q̇, 0)
    let d = crba(model, &mut data, &s.q).clone();
    let c = coriolis(model, &mut data, &s.q, &s.qd).clone();
    let g = DVector::from_column_slice(gravity(model, &mut data, &s.q));
    let qd = DVector::from_column_slice(&s.qd);
    let lhs = &d * DVector::from_column_slice(&s.qdd) + &c * &qd + &g;
    assert!(max_rel_err(lhs.as_slice(), &tau) < 1e-9, "D q̈ + C q̇ + g vs rnea");
    let nle = nonlinear_effects(model, &mut data, &s.q, &s.qd).to_vec();
    assert!(max_rel_err((&c * &qd + &g).as_slice(), &nle) < 1e-9);
    let zero = vec![0.0; n];
    let g_rnea = rnea(model, &mut data, &s.q, &zero, &zero).to_vec();
    assert!(max_rel_err(g.as_slice(), &g_rnea) < 1e-10);

    // D symmetric positive definite
    assert!((&d - d.transpose()).amax() < 1e-12);
    assert!(d.clone().cholesky().is_some(), "D not positive definite");

    // Ḋ − 2C skew-symmetric
    let ddot = mass_derivative(model, &s.q, &s.qd);
    let n_mat = &ddot - 2.0 * &c;
    let skew_err = (&n_mat + n_mat.transpose()).amax();
    assert!(skew_err < 1e-5 * (1.0 + ddot.amax()), "Ḋ − 2C not skew: {skew_err}");

    // C from the Christoffel symbols of finite-differenced D
    let dd: Vec<DMatrix<f64>> = (0..n).map(|i| mass_derivative(model, &s.q, &unit(n, i))).collect();
    let mut c_fd = DMatrix::zeros(n, n);
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                c_fd[(k, j)] += 0.5 * (dd[i][(k, j)] + dd[j][(k, i)] - dd[k][(i, j)]) * s.qd[i];
            }
        }
    }
    let cerr = (&c_fd - &c).amax();
    assert!(cerr < 1e-5 * (1.0 + c.amax()), "Christoffel C: {cerr}");

    // energies: KE = ½ q̇ᵀ D q̇ ; g = ∂PE/∂q
    let ke = kinetic_energy(model, &mut data, &s.q, &s.qd, false);
    assert!((ke - 0.5 * qd.dot(&(&d * &qd))).abs() < 1e-10 * (1.0 + ke.abs()));
    let h = 1e-6;
    for k in 0..n {
        let mut qp = s.q.clone();
        let mut qm = s.q.clone();
        qp[k] += h;
        qm[k] -= h;
        let dpe = (potential_energy(model, &mut data, &qp) - potential_energy(model, &mut data, &qm)) / (2.0 * h);
        assert!((dpe - g[k]).abs() < 1e-6 * (1.0 + g[k].abs()), "∂PE/∂q_{k}: {dpe} vs {}", g[k]);
    }

    // Lagrange: τ = d/dt(D q̇) − ∂KE/∂q + ∂PE/∂q = D q̈ + Ḋ q̇ − ½ q̇ᵀ ∂D/∂q q̇ + g
    let mut lag = &d * DVector::from_column_slice(&s.qdd) + &ddot * &qd + &g;
    for k in 0..n {
        let mut qp = s.q.clone();
        let mut qm = s.q.clone();
        qp[k] += h;
        qm[k] -= h;
        let dke = (kinetic_energy(model, &mut data, &qp, &s.qd, false)
            - kinetic_energy(model, &mut data, &qm, &s.qd, false))
            / (2.0 * h);
        lag[k] -= dke;
    }
    let lag_err = max_rel_err(lag.as_slice(), &tau);
    assert!(lag_err < 1e-5, "Lagrange vs rnea: {lag_err}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn random_chains_satisfy_the_identities(seed in any::<u64>(), n in 1usize..=30) {
        check_model(&random_model(seed, n, false), seed);
    }

    #[test]
    fn random_trees_satisfy_the_identities(seed in any::<u64>(), n in 2usize..=20) {
        check_model(&random_model(seed, n, true), seed);
    }
}

#[test]
fn drive_terms_are_added_once() {
    use servolab::actuator::Drive;
    let mut model = random_model(7, 5, false);
    for i in 0..5 {
        let mut d = Drive::with_gear(if i % 2 == 0 { 50.0 } else { -80.0 });
        d.rotor_inertia = 2e-4;
        d.viscous_friction = 1e-3;
        d.coulomb_pos = 0.1;
        d.coulomb_neg = -0.2;
        model.set_drive(i, Some(d));
    }
    let s = random_state(&model, 7);
    let mut data = Data::new(&model);
    let rigid = rnea(&model, &mut data, &s.q, &s.qd, &s.qdd).to_vec();
    let driven = rnea_with_drives(&model, &mut data, &s.q, &s.qd, &s.qdd).to_vec();
    for i in 0..5 {
        let n: f64 = if i % 2 == 0 { 50.0 } else { -80.0 };
        let coulomb = if s.qd[i] > 0.0 { 0.1 } else { -0.2 };
        // docs/theory.md §2: N² J_m q̈ + N² B_m q̇ + |N| T_c±
        let extra = n * n * 2e-4 * s.qdd[i] + n * n * 1e-3 * s.qd[i] + n.abs() * coulomb;
        assert!((driven[i] - rigid[i] - extra).abs() < 1e-10);
    }
    let qdd = aba_with_drives(&model, &mut data, &s.q, &s.qd, &driven).to_vec();
    assert!(max_rel_err(&qdd, &s.qdd) < 1e-9);
    let d_rigid = crba(&model, &mut data, &s.q).clone();
    let d_drive = crba_with_drives(&model, &mut data, &s.q).clone();
    for i in 0..5 {
        let n: f64 = if i % 2 == 0 { 50.0 } else { -80.0 };
        assert!((d_drive[(i, i)] - d_rigid[(i, i)] - n * n * 2e-4).abs() < 1e-12);
    }
}

/// The locked-joint ABA against the inverse mass matrix: with a set S locked, the free joints
/// move as D's equations with q̈_S = 0 say, and the locks take up λ_S = [(D⁻¹)_SS]⁻¹ a_S, a
/// the free accelerations (docs/theory.md §2, the static friction stuck joints need).
fn check_locked(model: &Model, seed: u64) {
    let n = model.nv();
    let mut rng = Rng::new(seed ^ 0x10CC);
    let mut s = random_state(model, seed);
    let locked: Vec<bool> = (0..n).map(|_| rng.uniform() < 0.4).collect();
    for (v, _) in s.qd.iter_mut().zip(&locked).filter(|(_, &l)| l) {
        *v = 0.0; // a stuck joint is at rest
    }
    let tau = rng.vector(n, -3.0, 3.0);
    let mut data = Data::new(model);
    let a = aba_with_drives(model, &mut data, &s.q, &s.qd, &tau).to_vec();
    let qdd = aba_locked_with_drives(model, &mut data, &s.q, &s.qd, &tau, &locked).to_vec();
    let lambda = data.lock_torque.as_slice().to_vec();
    let d = crba_with_drives(model, &mut data, &s.q).clone();
    let dinv = d.clone().cholesky().expect("D positive definite").inverse();
    let stuck: Vec<usize> = (0..n).filter(|&k| locked[k]).collect();
    let m = stuck.len();
    let mut expect = vec![0.0; n];
    if m > 0 {
        let mss = DMatrix::from_fn(m, m, |r, c| dinv[(stuck[r], stuck[c])]);
        let a_s = DVector::from_iterator(m, stuck.iter().map(|&k| a[k]));
        let l = mss.cholesky().expect("(D⁻¹)_SS positive definite").solve(&a_s);
        for (r, &k) in stuck.iter().enumerate() {
            expect[k] = l[r];
        }
    }
    let scale = 1.0 + expect.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for k in 0..n {
        assert!((lambda[k] - expect[k]).abs() < 1e-9 * scale, "λ_{k}: {} vs {}", lambda[k], expect[k]);
    }
    // q̈ = a − D⁻¹ E_S λ_S: zero at the locked joints, the rest as the welded robot moves
    let lam = DVector::from_column_slice(&expect);
    let q_expect = DVector::from_column_slice(&a) - &dinv * lam;
    let qscale = 1.0 + q_expect.amax();
    for k in 0..n {
        let want = if locked[k] { 0.0 } else { q_expect[k] };
        assert!((qdd[k] - want).abs() < 1e-9 * qscale, "q̈_{k}: {} vs {want}", qdd[k]);
    }
}

fn with_drives(mut model: Model, seed: u64) -> Model {
    use servolab::actuator::Drive;
    let mut rng = Rng::new(seed ^ 0xD21E);
    for i in 0..model.nv() {
        let mut d = Drive::with_gear(rng.range(-120.0, 120.0));
        d.rotor_inertia = rng.range(0.0, 1e-4);
        d.viscous_friction = rng.range(0.0, 1e-3);
        model.set_drive(i, Some(d));
    }
    model
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn locked_joints_take_up_the_inverse_mass_matrix_torque(seed in any::<u64>(), n in 1usize..=12, tree in any::<bool>()) {
        let model = random_model(seed, n.max(if tree { 2 } else { 1 }), tree);
        check_locked(&with_drives(model, seed), seed);
    }
}
