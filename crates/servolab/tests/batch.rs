//! The batch functions give each row bit for bit what the single call gives on it (issue 15:
//! "the results equal the single calls bit for bit"): random trees of 1 to 20 joints (chains
//! and branchy, prismatic joints among them), with and without drives, row counts that are
//! and are not multiples of the four lanes, states with angles past the inline sin/cos's
//! reduction range and on its quadrant boundaries.

mod common;

use common::{random_model, Rng};
use proptest::prelude::*;
use servolab::actuator::Drive;
use servolab::dynamics::{
    aba, aba_batch, aba_batch_with_drives, aba_with_drives, crba, crba_batch, crba_batch_with_drives, crba_with_drives,
    gravity, gravity_batch, rnea, rnea_batch, rnea_batch_with_drives, rnea_with_drives, BatchData,
};
use servolab::model::urdf::{load_urdf, UrdfOptions};
use servolab::{Data, Model};

/// `rows` random states of `model` (q, q̇, q̈ row-major), angles of every size the kernel
/// branches on: |q| ≤ π/4, the reduced range, multiples of π/4, and past 2²⁰.
fn states(model: &Model, rows: usize, seed: u64) -> [Vec<f64>; 3] {
    let n = model.nv();
    let mut rng = Rng::new(seed);
    let mut q = Vec::with_capacity(rows * n);
    for k in 0..rows * n {
        q.push(match rng.below(8) {
            0 => rng.range(-0.78, 0.78),
            1 => std::f64::consts::FRAC_PI_4 * (rng.below(17) as f64 - 8.0),
            2 => rng.range(-3e6, 3e6),
            3 if k % 5 == 0 => -0.0,
            _ => rng.range(-7.0, 7.0),
        });
    }
    let qd = (0..rows * n).map(|k| if k % 11 == 3 { 0.0 } else { rng.range(-6.0, 6.0) }).collect();
    let qdd = rng.vector(rows * n, -30.0, 30.0);
    [q, qd, qdd]
}

/// Drives with gears of both signs, rotor inertia, viscous and Coulomb friction.
fn with_drives(mut model: Model, seed: u64) -> Model {
    let mut rng = Rng::new(seed ^ 0xBA7C);
    for i in 0..model.nv() {
        let mut d = Drive::with_gear(rng.range(-120.0, 120.0));
        d.rotor_inertia = rng.range(0.0, 1e-4);
        d.viscous_friction = rng.range(0.0, 1e-3);
        d.coulomb_pos = rng.range(0.0, 0.3);
        d.coulomb_neg = -rng.range(0.0, 0.3);
        model.set_drive(i, Some(d));
    }
    model
}

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|x| x.to_bits()).collect()
}

/// Each row of the batch against the single call, to the bit.
fn check(model: &Model, rows: usize, seed: u64) {
    let n = model.nv();
    let [q, qd, qdd] = states(model, rows, seed);
    let mut batch = BatchData::new(model);
    let mut data = Data::new(model);
    let mut tau = vec![f64::NAN; rows * n];
    for drives in [false, true] {
        if drives {
            rnea_batch_with_drives(model, &mut batch, &q, &qd, &qdd, &mut tau);
        } else {
            rnea_batch(model, &mut batch, &q, &qd, &qdd, &mut tau);
        }
        for r in 0..rows {
            let row = r * n..(r + 1) * n;
            let (q, qd, qdd) = (&q[row.clone()], &qd[row.clone()], &qdd[row.clone()]);
            let one = if drives {
                rnea_with_drives(model, &mut data, q, qd, qdd)
            } else {
                rnea(model, &mut data, q, qd, qdd)
            };
            assert_eq!(bits(&tau[row]), bits(one), "{}: row {r} of {rows}, drives {drives}", model.name());
        }
    }
    // the ABA with the third array as τ (scaled to torques the size of the model's)
    let tau_in: Vec<f64> = qdd.iter().map(|x| 3.0 * x).collect();
    let mut acc = vec![f64::NAN; rows * n];
    for drives in [false, true] {
        if drives {
            aba_batch_with_drives(model, &mut batch, &q, &qd, &tau_in, &mut acc);
        } else {
            aba_batch(model, &mut batch, &q, &qd, &tau_in, &mut acc);
        }
        for r in 0..rows {
            let row = r * n..(r + 1) * n;
            let (q, qd, t) = (&q[row.clone()], &qd[row.clone()], &tau_in[row.clone()]);
            let one =
                if drives { aba_with_drives(model, &mut data, q, qd, t) } else { aba(model, &mut data, q, qd, t) };
            assert_eq!(bits(&acc[row]), bits(one), "{}: aba row {r} of {rows}, drives {drives}", model.name());
        }
    }
    // D: each block row-major (D is symmetric, both triangles stored, so also the column-major)
    let mut mass = vec![f64::NAN; rows * n * n];
    for drives in [false, true] {
        if drives {
            crba_batch_with_drives(model, &mut batch, &q, &mut mass);
        } else {
            crba_batch(model, &mut batch, &q, &mut mass);
        }
        for r in 0..rows {
            let q = &q[r * n..(r + 1) * n];
            let one = if drives { crba_with_drives(model, &mut data, q) } else { crba(model, &mut data, q) };
            let one: Vec<f64> = (0..n * n).map(|k| one[(k / n, k % n)]).collect();
            assert_eq!(
                bits(&mass[r * n * n..(r + 1) * n * n]),
                bits(&one),
                "{}: crba row {r} of {rows}, drives {drives}",
                model.name()
            );
        }
    }
    let mut g = vec![f64::NAN; rows * n];
    gravity_batch(model, &mut batch, &q, &mut g);
    for r in 0..rows {
        let row = r * n..(r + 1) * n;
        let one = gravity(model, &mut data, &q[row.clone()]);
        assert_eq!(bits(&g[row]), bits(one), "{}: gravity row {r} of {rows}", model.name());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn every_batch_row_is_the_single_call_to_the_bit(
        seed in any::<u64>(), n in 1usize..=20, rows in 0usize..=23, tree in any::<bool>(), drives in any::<bool>()
    ) {
        let model = random_model(seed, n.max(if tree { 2 } else { 1 }), tree);
        let model = if drives { with_drives(model, seed) } else { model };
        check(&model, rows, seed);
    }
}

#[test]
fn the_batches_on_the_ur5_and_the_panda_are_the_single_calls() {
    let urdf_dir = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf"));
    for (i, file) in ["ur5_robot.urdf", "panda.urdf"].into_iter().enumerate() {
        let model = load_urdf(&urdf_dir.join(file), &UrdfOptions::default()).unwrap();
        check(&model, 1001, i as u64);
        check(&with_drives(model, 3), 37, 3);
    }
    // a 60-joint chain: 1770 ancestor pairs, past the CRBA's switch to world coordinates
    // (24 a joint), where crba_batch makes one single call per row
    check(&with_drives(random_model(7, 60, false), 7), 6, 7);
}

/// A NaN in one row leaves the others exact (the lanes do not mix) and makes that row NaN.
#[test]
fn a_nan_stays_in_its_row() {
    let model = random_model(5, 6, false);
    let n = model.nv();
    let [mut q, qd, qdd] = states(&model, 8, 5);
    q[2 * n + 1] = f64::NAN;
    let mut tau = vec![0.0; 8 * n];
    let mut acc = vec![0.0; 8 * n];
    let mut batch = BatchData::new(&model);
    rnea_batch(&model, &mut batch, &q, &qd, &qdd, &mut tau);
    aba_batch(&model, &mut batch, &q, &qd, &qdd, &mut acc);
    let mut data = Data::new(&model);
    for r in 0..8 {
        let row = r * n..(r + 1) * n;
        if r == 2 {
            assert!(tau[row.clone()].iter().any(|t| t.is_nan()));
            assert!(acc[row].iter().any(|t| t.is_nan()));
        } else {
            let one = rnea(&model, &mut data, &q[row.clone()], &qd[row.clone()], &qdd[row.clone()]);
            assert_eq!(bits(&tau[row.clone()]), bits(one), "row {r}");
            let one = aba(&model, &mut data, &q[row.clone()], &qd[row.clone()], &qdd[row.clone()]);
            assert_eq!(bits(&acc[row]), bits(one), "aba row {r}");
        }
    }
}

#[test]
#[should_panic(expected = "qd: wrong length")]
fn rows_of_different_lengths_are_refused() {
    let model = random_model(1, 3, false);
    let mut tau = vec![0.0; 6];
    rnea_batch(&model, &mut BatchData::new(&model), &[0.0; 6], &[0.0; 3], &[0.0; 6], &mut tau);
}
