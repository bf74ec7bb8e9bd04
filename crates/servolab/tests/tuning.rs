//! PD/PID design (docs/theory.md §4–5) checked against independent computations: the designed
//! poles against the closed form −ζω ± ω√(ζ² − 1); e_ss against a long simulation of the
//! loop (RK4 written here, not the library's); the Routh bound by the poles crossing the
//! imaginary axis between 0.99 and 1.01 of it and by simulation; the peak voltage against
//! the simulated command; and the Puma 560's independent-joint numbers.

use servolab::control::tuning::{
    characteristic, closed_loop, design, ess_per_unit_disturbance, ki_bound, pd_gains, peak_command, Derivative,
    DesignOptions, Gains, Plant,
};
use servolab::joint::{self, inertia_stats};
use servolab::{model, Data};

/// A seeded random plant with B < 2ζωJ (so K_d > 0).
fn plants() -> Vec<(Plant, f64, f64)> {
    let mut rng = servolab::rng::SplitMix64::new(3);
    (0..30)
        .map(|_| {
            let j = 10f64.powf(rng.range(-4.0, 0.0));
            let k = 10f64.powf(rng.range(-2.0, 1.0));
            let w = 10f64.powf(rng.range(0.0, 2.0));
            let z = rng.range(0.4, 1.8);
            let b = rng.range(0.0, 0.9) * 2.0 * z * w * j;
            let mut p = Plant::new(j, b, k).unwrap();
            p.gear_ratio = rng.range(-120.0, 120.0);
            if p.gear_ratio.abs() < 1.0 {
                p.gear_ratio = 1.0;
            }
            (p, z, w)
        })
        .collect()
}

/// RK4 simulation of the loop with a constant disturbance `d` at the joint and a step
/// `target` in θ_d; returns (θ, θ̇, max |V|) at `t_end`. State (θ, θ̇, ∫e).
fn simulate(p: &Plant, g: &Gains, target: f64, d: f64, t_end: f64, steps: usize) -> (f64, f64, f64) {
    let r = 1.0 / p.gear_ratio;
    let volts = |x: &[f64; 3]| g.kp * (target - x[0]) - g.kd * x[1] + g.ki * x[2];
    let f = |x: &[f64; 3]| -> [f64; 3] {
        let v = volts(x);
        [x[1], (-p.damping * x[1] + p.gain * v - r * d) / p.inertia, target - x[0]]
    };
    let h = t_end / steps as f64;
    let mut x = [0.0; 3];
    let mut vmax = volts(&x).abs();
    for _ in 0..steps {
        let k1 = f(&x);
        let a = |k: &[f64; 3], s: f64| [x[0] + s * k[0], x[1] + s * k[1], x[2] + s * k[2]];
        let k2 = f(&a(&k1, h / 2.0));
        let k3 = f(&a(&k2, h / 2.0));
        let k4 = f(&a(&k3, h));
        for i in 0..3 {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        vmax = vmax.max(volts(&x).abs());
    }
    (x[0], x[1], vmax)
}

#[test]
fn pd_poles_are_the_designed_pair() {
    for (p, z, w) in plants() {
        let g = pd_gains(&p, z, w);
        let mut poles = closed_loop(&p, &g, Derivative::Measurement).poles();
        poles.sort_by(|a, b| (a.re, a.im).partial_cmp(&(b.re, b.im)).unwrap());
        // closed form: s = −ζω ± ω √(ζ² − 1)
        let disc = z * z - 1.0;
        let want = if disc >= 0.0 {
            [(-z * w - w * disc.sqrt(), 0.0), (-z * w + w * disc.sqrt(), 0.0)]
        } else {
            [(-z * w, -w * (-disc).sqrt()), (-z * w, w * (-disc).sqrt())]
        };
        for (a, b) in poles.iter().zip(want) {
            assert!((a.re - b.0).abs() + (a.im - b.1).abs() < 1e-7 * w, "ζ {z} ω {w}: {poles:?} vs {want:?}");
        }
    }
}

#[test]
fn pd_steady_state_error_matches_a_long_simulation() {
    for (p, z, w) in plants().into_iter().take(10) {
        let g = pd_gains(&p, z, w);
        let d = 2.5; // N·m at the joint
        let t_end = 40.0 / (z * w).min(w / z);
        let (theta, _, _) = simulate(&p, &g, 1.0, d, t_end, 40_000);
        let want = d * ess_per_unit_disturbance(&p, &g); // r D / (K K_p)
        let got = 1.0 - theta;
        assert!((got - want).abs() <= 1e-6 * want.abs() + 1e-12, "simulated e_ss {got}, predicted {want}");
        // and the final value of the disturbance-to-error transfer function
        let fv = servolab::control::tuning::disturbance_to_error(&p, &g).dc_gain() * d;
        assert!((fv - want).abs() <= 1e-12 * want.abs());
    }
}

#[test]
fn pid_removes_the_error_and_the_routh_bound_is_where_poles_cross() {
    for (p, z, w) in plants() {
        let pd = pd_gains(&p, z, w);
        let bound = ki_bound(&p, &pd);
        for (frac, stable) in [(0.99, true), (1.01, false)] {
            let g = Gains { ki: frac * bound, ..pd };
            let poles = characteristic(&p, &g).roots();
            let max_re = poles.iter().map(|s| s.re).fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(max_re < 0.0, stable, "K_i = {frac} × bound: poles {poles:?}");
            let table = servolab::analysis::routh_table(&characteristic(&p, &g));
            assert_eq!(table.is_stable(), stable);
            assert_eq!(table.sign_changes(), if stable { 0 } else { 2 });
        }
    }
    // e_ss = 0 under a constant disturbance, by simulation
    let (p, z, w) = plants()[0].clone();
    let pd = pd_gains(&p, z, w);
    let g = Gains { ki: 0.1 * ki_bound(&p, &pd), ..pd };
    let slow = characteristic(&p, &g).roots().iter().map(|s| -s.re).fold(f64::INFINITY, f64::min);
    let (theta, _, _) = simulate(&p, &g, 1.0, 3.0, 40.0 / slow, 200_000);
    assert!((1.0 - theta).abs() < 1e-9, "PID steady-state error {}", 1.0 - theta);
}

#[test]
fn peak_voltage_matches_the_simulated_command() {
    for (p, z, w) in plants().into_iter().take(12) {
        for ki_frac in [0.0, 0.3] {
            let pd = pd_gains(&p, z, w);
            let g = Gains { ki: ki_frac * ki_bound(&p, &pd), ..pd };
            let step = 0.7;
            let predicted = peak_command(&p, &g, step).unwrap();
            // V(0⁺) = K_p Δθ with the derivative on the measurement
            assert!(predicted >= g.kp * step * (1.0 - 1e-12));
            let (tf, _) = servolab::analysis::step::default_time_grid(&closed_loop(&p, &g, Derivative::Measurement));
            let (_, _, simulated) = simulate(&p, &g, step, 0.0, tf, 40_000);
            assert!((predicted - simulated).abs() <= 1e-3 * simulated, "{predicted} vs {simulated}");
        }
    }
}

#[test]
fn design_reports_the_largest_omega_within_the_voltage_limit() {
    let mut p = Plant::new(5e-4, 0.02, 0.1).unwrap();
    p.voltage_limit = Some(24.0);
    p.gear_ratio = 100.0;
    let mut opts = DesignOptions::new(30.0);
    opts.step = 0.5; // joint side: 50 rad at the motor
    let d = design(&p, &opts).unwrap();
    let w = d.omega_max.unwrap();
    let at = peak_command(&p, &pd_gains(&p, 1.0, w), 50.0).unwrap();
    assert!((at - 24.0).abs() < 1e-4, "peak at ω_max: {at}"); // bisection to 1e-7 in ω
    assert!(d.warnings.iter().any(|x| x.limit == "voltage"));
    let step_max = d.step_max.unwrap();
    let v = peak_command(&p, &d.pd.gains, 100.0 * step_max).unwrap();
    assert!((v - 24.0).abs() < 1e-9);
}

#[test]
fn puma560_independent_joint_story() {
    // The lecture's point in numbers: J_eff = J_m + d_kk / N² over the workspace. The wrist
    // joints' links are light, so their J_eff barely moves; the arm joints 1–3 carry the
    // heavy upper arm and forearm whose d_kk changes with q2 and q3, so they see the
    // largest variation — but the reduction (N = 53 … 108) divides it by N².
    let m = model::load("builtin:puma560", &Default::default()).unwrap();
    let mut data = Data::new(&m);
    let stats = inertia_stats(&m, &mut data, 2000, 1);
    let var: Vec<f64> = stats.iter().map(|s| s.variation()).collect();
    let link_var: Vec<f64> = stats.iter().map(|s| s.link_max - s.link_min).collect();
    // the arm joints' link inertia changes by far more than the wrist joints'
    let arm_min = link_var[..3].iter().cloned().fold(f64::INFINITY, f64::min);
    let wrist_max = link_var[3..].iter().cloned().fold(0.0, f64::max);
    assert!(arm_min > 10.0 * wrist_max, "link inertia ranges {link_var:?}");
    // joint 1 sees the whole arm swing in and out (q2, q3 set its reach): the largest range
    assert!(link_var[0] >= link_var.iter().cloned().fold(0.0, f64::max));
    // why the wrist-side joints barely change: d_kk depends only on the joints outboard of k
    // (moving q_1 … q_k moves everything outboard rigidly about axis k)
    let q = [0.3, -0.4, 0.8, 0.5, -0.7, 0.2];
    for k in 0..6 {
        let (_, d_kk) = joint::effective_inertia(&m, &mut data, k, &q);
        for j in 0..=k {
            let mut p = q;
            p[j] += 0.9;
            let (_, moved) = joint::effective_inertia(&m, &mut data, k, &p);
            assert!((moved - d_kk).abs() < 1e-12 * d_kk.max(1.0), "d_{k}{k} changed with q_{j}");
        }
    }
    // J_eff ratio max/min: joints 1–3 above every wrist joint
    let arm_var_min = var[..3].iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(var[3..].iter().all(|&v| v < arm_var_min), "J_eff max/min {var:?}");
    // joint 1 about the vertical: d_11 does not depend on q1, and gravity never loads it
    assert!(stats[0].gravity_max < 1e-9);
    // the rotor's share of J_eff (high reduction): over 10 % even on joint 1 (the whole arm
    // swings about it, N = 62.6), over 40 % on joints 2–3, over 95 % on the wrist
    for s in &stats {
        let floor = match s.joint {
            0 => 0.10,
            1 | 2 => 0.40,
            _ => 0.95,
        };
        assert!(s.rotor_share_min() > floor, "joint {}: rotor share {:.3}", s.joint + 1, s.rotor_share_min());
        // identity: J_eff = J_m + d_kk / N² at the sampled extremes
        let (j, d) = joint::effective_inertia(&m, &mut data, s.joint, &s.q_max);
        assert!((j - (s.rotor_inertia + d / (s.gear_ratio * s.gear_ratio))).abs() < 1e-18);
    }
    // without the gearbox (N = 1) the same joint's inertia would change by the full d_kk range:
    // the reduction is what makes J_eff nearly constant
    let s2 = &stats[1];
    assert!(s2.variation() < (s2.rotor_inertia + s2.link_max) / (s2.rotor_inertia + s2.link_min));
}
