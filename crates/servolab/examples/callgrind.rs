//! Calls one algorithm CALLS times on a fixed state, for instruction counts under callgrind:
//! run it twice (CALLS and 2·CALLS) and divide the difference by CALLS, so loading and
//! setup cancel out (README, Speed).
//!
//! ```sh
//! cargo build --release -p servolab --example callgrind
//! for c in 1000 2000; do valgrind --tool=callgrind --callgrind-out-file=/dev/null \
//!   target/release/examples/callgrind examples/urdf/ur5_robot.urdf crba $c 2>&1 | grep refs; done
//! ```
//!
//! ALGO: rnea, crba (crba_local, crba_world: either convention; crba_diagonal: the composites
//! without the carries up the ancestors), aba, aba_drives, coriolis, gravity, rnea_derivatives, aba_derivatives,
//! sim_step (the closed-loop step of `servolab bench`), rnea_batch, aba_batch and crba_batch (one batch call
//! over CALLS rows: the difference of the two runs over CALLS is the cost of a row).

use servolab::dynamics::*;
use servolab::model::InertiaCheck;
use servolab::study::bench::{SimBench, SIM_DT};
use servolab::Data;
use std::hint::black_box;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, model_path, algo, calls] = &args[..] else {
        eprintln!("usage: callgrind MODEL ALGO CALLS");
        std::process::exit(2);
    };
    let calls: usize = calls.parse().expect("CALLS: expected a count");
    if algo == "sim_step" {
        let bench = SimBench::new(model_path, servolab::sim::IntegratorKind::SemiImplicitEuler, InertiaCheck::Warn)
            .expect("model");
        let mut sim = bench.simulator();
        for _ in 0..calls {
            if sim.step(SIM_DT).is_err() {
                sim.reset();
            }
        }
        black_box(sim.state());
        return;
    }
    let model = servolab::model::load(model_path, &Default::default()).expect("model");
    let n = model.nv();
    let mut data = Data::new(&model);
    let q: Vec<f64> = (0..n).map(|i| 0.3 + 0.17 * i as f64).collect();
    let qd: Vec<f64> = (0..n).map(|i| 0.5 - 0.11 * i as f64).collect();
    let qdd: Vec<f64> = (0..n).map(|i| -0.2 + 0.07 * i as f64).collect();
    if algo == "rnea_batch" || algo == "aba_batch" || algo == "crba_batch" {
        // CALLS rows in one call; with BATCH_NS set, blocks of 1024 rows (in cache) called
        // until CALLS rows are done, and the time per row printed
        let timed = std::env::var_os("BATCH_NS").is_some();
        let (len, reps) = if timed { (1024.min(calls), calls.div_ceil(1024)) } else { (calls, 1) };
        let rows = |x: &[f64]| x.iter().cycle().take(len * n).copied().collect::<Vec<f64>>();
        let (q, qd, qdd) = (rows(&q), rows(&qd), rows(&qdd));
        let mut out = vec![0.0; len * n * if algo == "crba_batch" { n } else { 1 }];
        let mut batch = BatchData::new(&model);
        let start = std::time::Instant::now();
        for _ in 0..reps {
            if algo == "rnea_batch" {
                rnea_batch(&model, &mut batch, black_box(&q), black_box(&qd), black_box(&qdd), &mut out);
            } else if algo == "aba_batch" {
                aba_batch(&model, &mut batch, black_box(&q), black_box(&qd), black_box(&qdd), &mut out);
            } else {
                crba_batch(&model, &mut batch, black_box(&q), &mut out);
            }
            black_box(&out);
        }
        if timed {
            println!("{:.1} ns per row", start.elapsed().as_nanos() as f64 / (len * reps) as f64);
        }
        return;
    }
    let mut diagonal = vec![0.0; n];
    let d = &mut data;
    for _ in 0..calls {
        let (q, qd, qdd) = (black_box(&q[..]), black_box(&qd[..]), black_box(&qdd[..]));
        match algo.as_str() {
            "rnea" => drop(black_box(rnea(&model, d, q, qd, qdd))),
            "crba" => drop(black_box(crba(&model, d, q))),
            "crba_local" => drop(black_box(crba_in(&model, d, q, Convention::Local))),
            "crba_world" => drop(black_box(crba_in(&model, d, q, Convention::World))),
            "crba_diagonal" => {
                crba_diagonal(&model, d, q, &mut diagonal);
                black_box(&diagonal);
            }
            "aba" => drop(black_box(aba(&model, d, q, qd, qdd))),
            "aba_drives" => drop(black_box(aba_with_drives(&model, d, q, qd, qdd))),
            "coriolis" => drop(black_box(coriolis(&model, d, q, qd))),
            "gravity" => drop(black_box(gravity(&model, d, q))),
            "rnea_derivatives" => drop(black_box(rnea_derivatives(&model, d, q, qd, qdd))),
            "aba_derivatives" => drop(black_box(aba_derivatives(&model, d, q, qd, qdd))),
            other => {
                eprintln!("unknown ALGO {other}");
                std::process::exit(2);
            }
        }
    }
}
