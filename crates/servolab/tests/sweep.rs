//! Gain sweeps (`servolab::study::sweep`): the grid's order and labels, results in variant
//! order whatever the threads do, an invalid variant that does not stop the others, the
//! lecture's K_i sweep across the Routh–Hurwitz bound, and a 200-variant sweep's time.

use servolab::control::tuning::{ki_bound, Gains};
use servolab::scenario::{load_scenario, parse_scenario};
use servolab::study::sweep::{grid, run_sweep, variant_scenario, Variant};
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

fn scenarios() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios")
}

/// single-joint.toml's plant with given PID gains: K_p, K_d of its tuned PD design, K_i = 0
/// (the sweep sets it), and the same load torque switched on at 0.5 s.
fn pid_text(kp: f64, kd: f64, duration: f64) -> String {
    format!(
        r#"
model = "one-joint.toml"
[simulation]
duration = {duration:?}
dt = 1e-4
integrator = "rk4"
control_rate = "continuous"
record_rate = 1000.0
[controller]
type = "pid"
derivative = "measurement"
kp = {kp:?}
kd = {kd:?}
ki = 0.0
[reference]
target = 0.05
[disturbance]
torque = 10.0
start = 0.5
"#
    )
}

/// The tuned PD design of single-joint.toml: its gains and the Routh bound on K_i.
fn single_joint_design() -> (Gains, f64) {
    let s = load_scenario(&scenarios().join("single-joint.toml")).unwrap();
    let d = s.controller.designs[0].clone().expect("single-joint.toml is tuned");
    let g = d.pd.gains;
    (g, ki_bound(&d.plant, &g))
}

#[test]
fn grid_is_the_cartesian_product_first_key_slowest() {
    let v = grid(&[("controller.kd".into(), vec![0.1, 0.2]), ("controller.ki".into(), vec![1.0, 10.0, 100.0])]);
    let labels: Vec<&str> = v.iter().map(|v| v.label.as_str()).collect();
    assert_eq!(
        labels,
        [
            "controller.kd = 0.1, controller.ki = 1",
            "controller.kd = 0.1, controller.ki = 10",
            "controller.kd = 0.1, controller.ki = 100",
            "controller.kd = 0.2, controller.ki = 1",
            "controller.kd = 0.2, controller.ki = 10",
            "controller.kd = 0.2, controller.ki = 100",
        ]
    );
    assert_eq!(v[4].params, vec![("controller.kd".to_string(), 0.2), ("controller.ki".to_string(), 10.0)]);
    assert_eq!(grid(&[("controller.ki".into(), vec![47.300000000000004])])[0].label, "controller.ki = 47.3");
    assert!(grid(&[("controller.kd".into(), vec![1.0]), ("controller.ki".into(), vec![])]).is_empty());
    let base = grid(&[]);
    assert_eq!((base.len(), base[0].label.as_str()), (1, "base"));
}

#[test]
fn results_keep_variant_order_and_an_invalid_variant_does_not_stop_the_others() {
    let (g, _) = single_joint_design();
    let text = pid_text(g.kp, g.kd, 0.3);
    // durations in a scrambled order, so that the finishing order differs from the grid's;
    // one negative dt in the middle
    let mut variants: Vec<Variant> = [0.3, 0.05, 0.25, 0.1, 0.2, 0.15, 0.02, 0.3]
        .iter()
        .map(|&d| grid(&[("simulation.duration".into(), vec![d])]).remove(0))
        .collect();
    variants.insert(3, grid(&[("simulation.dt".into(), vec![-1e-4])]).remove(0));
    let done = AtomicUsize::new(0);
    let results = run_sweep(&text, &scenarios(), &variants, &|| {
        done.fetch_add(1, Ordering::Relaxed);
    });
    assert_eq!(done.load(Ordering::Relaxed), variants.len(), "progress is called once per variant");
    assert_eq!(results.len(), variants.len());
    for (r, v) in results.iter().zip(&variants) {
        assert_eq!(&r.variant, v);
        if v.params[0].0 == "simulation.dt" {
            let e = r.outcome.as_ref().unwrap_err();
            assert!(e.contains("simulation.dt"), "the error names the key: {e}");
            assert!(!r.completed());
        } else {
            let (s, out, rows) = r.outcome.as_ref().unwrap_or_else(|e| panic!("{}: {e}", v.label));
            let d = v.params[0].1;
            assert_eq!(s.duration, d);
            assert!((out.trace.time.last().unwrap() - d).abs() < 1e-9, "{}: the trace ends at the duration", v.label);
            assert_eq!(rows.len(), 1);
            assert!(r.completed());
        }
    }
}

#[test]
fn ki_sweep_across_the_routh_bound_settles_below_and_does_not_above() {
    let (g, bound) = single_joint_design();
    println!("K_p = {:.4}, K_d = {:.4e}, Routh bound K_i < {bound:.4}", g.kp, g.kd);
    let text = pid_text(g.kp, g.kd, 2.0);
    let ratios = [0.1, 0.3, 0.6, 1.5, 2.0, 3.0];
    let variants = grid(&[("controller.ki".into(), ratios.iter().map(|r| r * bound).collect())]);
    let results = run_sweep(&text, &scenarios(), &variants, &|| {});
    for (r, ratio) in results.iter().zip(ratios) {
        let (_, out, rows) = r.outcome.as_ref().unwrap_or_else(|e| panic!("{}: {e}", r.variant.label));
        // the sweep keeps the overrides, not the scenario: rebuilt from the text and them
        let s = variant_scenario(&text, &scenarios(), &r.variant).unwrap();
        assert_eq!(s.controller.gains[0].ki, ratio * bound);
        let row = &rows[0];
        let tail_err = out.trace.error[0].iter().rev().take(200).fold(0.0f64, |m, e| m.max(e.abs()));
        println!(
            "K_i = {ratio:.1} × bound: settling {:?}, e_ss {:.3e}, |e| over the last 0.2 s ≤ {tail_err:.3e}, \
             peak V {:.1}, failure {:?}",
            row.settling_time,
            row.ess_simulated,
            row.peak_voltage,
            out.failure.as_ref().map(|f| f.to_string())
        );
        if ratio < 1.0 {
            assert!(out.failure.is_none(), "{}: {:?}", r.variant.label, out.failure);
            // at rest by the end (the step's own settling time is read before the load at
            // 0.5 s; at 0.6 × the bound the PID's pair has ζ ≈ 0.14 and rings past it)
            assert_eq!(row.status, servolab::study::JointStatus::Settled, "{}: stable, it settles", r.variant.label);
            assert!(row.ess_simulated.abs() < 1e-4, "{}: integral action removes the load's error", r.variant.label);
        }
        if ratio >= 1.5 {
            // past the bound: a limit cycle the voltage limit holds, or a failed run; never settled
            assert!(
                matches!(row.status, servolab::study::JointStatus::Oscillating | servolab::study::JointStatus::Failed),
                "{}: beyond the Routh bound the error must not settle, status {}",
                r.variant.label,
                row.status
            );
            assert!(row.settling_time.is_none() && row.ess_predicted.is_nan());
            assert!(tail_err > 1e-3, "{}: still oscillating or diverging at the end", r.variant.label);
        }
    }
}

#[test]
fn two_hundred_variants_run_in_parallel() {
    let (g, bound) = single_joint_design();
    let text = pid_text(g.kp, g.kd, 2.0);
    let kd: Vec<f64> = (0..10).map(|i| g.kd * (0.5 + 0.1 * i as f64)).collect();
    let ki: Vec<f64> = (0..20).map(|i| bound * 0.05 * i as f64).collect();
    let variants = grid(&[("controller.kd".into(), kd), ("controller.ki".into(), ki)]);
    assert_eq!(variants.len(), 200);
    let done = AtomicUsize::new(0);
    let start = Instant::now();
    let results = run_sweep(&text, &scenarios(), &variants, &|| {
        done.fetch_add(1, Ordering::Relaxed);
    });
    let secs = start.elapsed().as_secs_f64();
    println!(
        "200 variants of a 2 s single-joint scenario (dt 1e-4, RK4) on {} threads: {secs:.2} s",
        rayon::current_num_threads()
    );
    assert_eq!(done.load(Ordering::Relaxed), 200);
    assert!(results.iter().all(|r| r.outcome.is_ok()));
    // the last K_d row's K_i = 0 variant is a plain PD: its e_ss is the design's prediction
    let pd = results.iter().find(|r| r.variant.params[1].1 == 0.0).unwrap();
    let (_, _, rows) = pd.outcome.as_ref().unwrap();
    assert!(rows[0].ess_simulated.abs() > 1e-4);
    // a sanity check that the text is the scenario the test thinks it is
    assert!(parse_scenario(&text, &scenarios()).is_ok());
}
