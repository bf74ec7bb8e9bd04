//! Monte-Carlo studies (`servolab::study::monte_carlo`): reproducible draws (same seed, same
//! variants; another seed, others; variant i drawn alone equals the i-th of all), the
//! sample moments of the normal and uniform draws within their standard errors, the
//! parameters' streams independent, bad specs, keys and counts as errors naming the flag or
//! key, and a study run through the sweep whose spread follows the closed form
//! e_ss = r² d / (K K_p) (docs/theory.md §4) over the drawn load torques.

use servolab::scenario::load_scenario;
use servolab::study::monte_carlo::{
    check_params_in, draw, draw_one, drawn_values, resolve_params_in, spread, Distribution, Stats, MAX_SAMPLES,
};
use servolab::study::sweep::run_sweep;
use std::path::{Path, PathBuf};

fn scenarios() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios")
}

fn values(params: &[(String, Distribution)], n: usize, seed: u64, p: usize) -> Vec<f64> {
    draw(params, n, seed).unwrap().iter().map(|v| v.params[p].1).collect()
}

fn two_params() -> Vec<(String, Distribution)> {
    vec![
        ("controller.kd".into(), Distribution::normal(0.5, 0.05).unwrap()),
        ("drives.gear_ratio[1]".into(), Distribution::uniform(90.0, 110.0).unwrap()),
    ]
}

#[test]
fn same_seed_same_variants_other_seed_others() {
    let p = two_params();
    let a = draw(&p, 50, 1).unwrap();
    assert_eq!(a, draw(&p, 50, 1).unwrap());
    let b = draw(&p, 50, 2).unwrap();
    for (x, y) in a.iter().zip(&b) {
        assert_ne!(x.params[0].1, y.params[0].1);
        assert_ne!(x.params[1].1, y.params[1].1);
    }
    // keys in the order given, a label that names them
    assert_eq!(a[2].params[0].0, "controller.kd");
    assert_eq!(a[2].params[1].0, "drives.gear_ratio[1]");
    assert!(a[2].label.starts_with("#3: controller.kd = "), "{}", a[2].label);
    assert!(a[2].label.contains(", drives.gear_ratio[1] = "), "{}", a[2].label);
}

#[test]
fn a_variant_drawn_alone_equals_the_one_of_all() {
    let p = two_params();
    let all = draw(&p, 300, 42).unwrap();
    for i in [0, 1, 17, 299] {
        assert_eq!(draw_one(&p, i, 42), all[i], "variant {i}");
    }
    // a shorter study is a prefix of a longer one
    assert_eq!(draw(&p, 10, 42).unwrap()[..], all[..10]);
    // a parameter's values do not depend on the parameters after it
    let first = vec![p[0].clone()];
    assert_eq!(values(&first, 300, 42, 0), all.iter().map(|v| v.params[0].1).collect::<Vec<_>>());
}

#[test]
fn normal_draws_have_the_mean_and_sd_within_the_standard_errors() {
    // For n independent N(μ, σ²) draws the sample mean has standard error σ/√n and the
    // sample sd σ/√(2(n − 1)) (e.g. Kendall & Stuart, vol. 1, §10.5); the share within
    // ±1σ is 0.682689… (Φ(1) − Φ(−1)) with standard error √(p(1 − p)/n). Bounds: 3 SE.
    let n = 20_000;
    let (mu, sigma) = (40.0, 4.0);
    let p = vec![("controller.kd".to_string(), Distribution::normal(mu, sigma).unwrap())];
    for seed in [1, 2, 3] {
        let x = values(&p, n, seed, 0);
        let s = Stats::of(&x).unwrap();
        let nf = n as f64;
        assert!((s.mean - mu).abs() < 3.0 * sigma / nf.sqrt(), "seed {seed}: mean {}", s.mean);
        assert!((s.sd - sigma).abs() < 3.0 * sigma / (2.0 * (nf - 1.0)).sqrt(), "seed {seed}: sd {}", s.sd);
        let within = x.iter().filter(|v| (*v - mu).abs() < sigma).count() as f64 / nf;
        let p1 = 0.682_689_492_137_086;
        assert!((within - p1).abs() < 3.0 * (p1 * (1.0 - p1) / nf).sqrt(), "seed {seed}: within 1σ {within}");
        // symmetric: the median is μ to 3 SE of the median, σ √(π/(2n))
        assert!((s.p50 - mu).abs() < 3.0 * sigma * (std::f64::consts::PI / (2.0 * nf)).sqrt());
    }
    // sd = 0 is the mean itself
    let z = vec![("controller.kd".to_string(), Distribution::normal(1.5, 0.0).unwrap())];
    assert!(values(&z, 100, 1, 0).iter().all(|&v| v == 1.5));
}

#[test]
fn uniform_draws_stay_in_range_with_the_mean_and_sd_of_the_range() {
    // U[lo, hi): mean (lo + hi)/2, sd (hi − lo)/√12; the sample mean's SE is sd/√n.
    let n = 20_000;
    let (lo, hi) = (90.0, 110.0);
    let p = vec![("drives.gear_ratio".to_string(), Distribution::uniform(lo, hi).unwrap())];
    let x = values(&p, n, 9, 0);
    assert!(x.iter().all(|&v| (lo..hi).contains(&v)));
    let s = Stats::of(&x).unwrap();
    let sd = (hi - lo) / 12f64.sqrt();
    assert!((s.mean - 100.0).abs() < 3.0 * sd / (n as f64).sqrt(), "mean {}", s.mean);
    // the sample variance's SE for a uniform: σ² √((κ − 1)/n) with kurtosis κ = 9/5
    let var_se = sd * sd * (0.8f64 / n as f64).sqrt();
    assert!((s.sd * s.sd - sd * sd).abs() < 3.0 * var_se, "sd {}", s.sd);
    // a degenerate range is its end
    let one = vec![("payload.mass".to_string(), Distribution::uniform(2.0, 2.0).unwrap())];
    assert!(values(&one, 10, 1, 0).iter().all(|&v| v == 2.0));
}

#[test]
fn the_parameters_streams_are_uncorrelated() {
    // two keys with the same distribution: distinct values, sample correlation within 3/√n
    // of 0 (its SE for independent draws is 1/√n)
    let d = Distribution::normal(0.0, 1.0).unwrap();
    let p = vec![("controller.kd".to_string(), d), ("controller.kp".to_string(), d)];
    let n = 20_000;
    let v = draw(&p, n, 5).unwrap();
    let (a, b): (Vec<f64>, Vec<f64>) = v.iter().map(|v| (v.params[0].1, v.params[1].1)).unzip();
    assert_ne!(a, b);
    let (sa, sb) = (Stats::of(&a).unwrap(), Stats::of(&b).unwrap());
    let cov = a.iter().zip(&b).map(|(x, y)| (x - sa.mean) * (y - sb.mean)).sum::<f64>() / (n - 1) as f64;
    let r = cov / (sa.sd * sb.sd);
    assert!(r.abs() < 3.0 / (n as f64).sqrt(), "correlation {r}");
    // consecutive variants too (the streams of i and i + 1)
    let lag = a.windows(2).map(|w| (w[0] - sa.mean) * (w[1] - sa.mean)).sum::<f64>() / (n - 2) as f64;
    assert!((lag / (sa.sd * sa.sd)).abs() < 3.0 / (n as f64).sqrt(), "lag-1 correlation");
}

#[test]
fn bad_specs_are_errors_naming_dist_and_the_expected_form() {
    for bad in [
        "",
        "normal",
        "normal:1",
        "normal:1,2,3",
        "gauss:1,2",
        "normal:a,1",
        "normal:nan,1",
        "normal:1,inf",
        "normal:1,-0.5",
        "uniform:2,1",
        "uniform:1",
    ] {
        let e = Distribution::parse(bad).unwrap_err();
        assert_eq!(e.item, "--dist", "{bad}: {e}");
        assert!(!e.message.contains('\n'), "{bad}: {e}");
        assert!(e.message.contains(&format!("'{bad}'")), "{bad}: the message quotes the spec: {e}");
    }
    assert!(Distribution::parse("gauss:1,2").unwrap_err().message.contains("normal:MEAN,SD or uniform:LO,HI"));
    assert!(Distribution::parse("normal:1,-0.5").unwrap_err().message.contains("≥ 0"));
    assert!(Distribution::parse("uniform:2,1").unwrap_err().message.contains("lo ≤ hi"));
    assert_eq!(Distribution::parse(" normal: 40 , 4 ").unwrap(), Distribution::Normal { mean: 40.0, sd: 4.0 });
    assert_eq!(Distribution::parse("uniform:-1,1").unwrap(), Distribution::Uniform { lo: -1.0, hi: 1.0 });
    let d = Distribution::parse("normal:40,4").unwrap();
    assert_eq!(Distribution::parse(&d.spec()).unwrap(), d);
    assert_eq!(Distribution::normal(0.0, -1.0).unwrap_err().item, "sd");
    assert_eq!(Distribution::normal(f64::NAN, 1.0).unwrap_err().item, "mean");
    assert_eq!(Distribution::uniform(1.0, 0.0).unwrap_err().item, "hi");
    assert_eq!(Distribution::new("normal", 40.0, 4.0).unwrap(), d);
    assert_eq!(Distribution::new("uniform", 0.0, 1.0).unwrap(), Distribution::Uniform { lo: 0.0, hi: 1.0 });
    assert_eq!(Distribution::new("gauss", 0.0, 1.0).unwrap_err().item, "kind");
    assert_eq!(Distribution::new("normal", 0.0, -1.0).unwrap_err().item, "sd");
}

#[test]
fn bad_keys_and_counts_are_errors_naming_them() {
    let d = Distribution::normal(1.0, 0.1).unwrap();
    let one = |k: &str| vec![(k.to_string(), d)];
    for n in [0, MAX_SAMPLES + 1] {
        let e = draw(&one("controller.kd"), n, 1).unwrap_err();
        assert_eq!(e.item, "--samples");
        assert!(e.message.contains(&n.to_string()) && e.message.contains(&MAX_SAMPLES.to_string()), "{e}");
    }
    assert_eq!(draw(&[], 10, 1).unwrap_err().item, "--param");
    // the sweep's message for an unknown key: it lists the numeric keys
    let e = draw(&one("controller.nope"), 10, 1).unwrap_err();
    assert_eq!(e.item, "controller.nope");
    assert!(e.message.contains("controller.kd"), "{e}");
    let e = draw(&one("controller.tune.samples"), 10, 1).unwrap_err();
    assert!(e.message.contains("integer"), "{e}");
    let e = draw(&[one("controller.kd")[0].clone(), one("controller.kd")[0].clone()], 10, 1).unwrap_err();
    assert!(e.message.contains("twice"), "{e}");
    let e = draw(&one("simulation.dt[2]"), 10, 1).unwrap_err();
    assert!(e.message.contains("not a per-joint key"), "{e}");
    let wide = vec![("controller.kd".to_string(), Distribution::normal(0.0, 1e308).unwrap())];
    assert_eq!(draw(&wide, 1000, 1).unwrap_err().item, "controller.kd");
    // against the scenario: joints exist, the sweep's KEY[N] and drives.FIELD[N] work
    let path = scenarios().join("puma-pd-step.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let dir = scenarios();
    let ok = vec![
        ("controller.tune.omega[2]".to_string(), Distribution::normal(40.0, 2.0).unwrap()),
        ("drives.gear_ratio[joint3]".to_string(), Distribution::uniform(40.0, 60.0).unwrap()),
        ("drives.coulomb_scale".to_string(), Distribution::uniform(0.0, 1.0).unwrap()),
        ("payload.mass".to_string(), Distribution::uniform(0.0, 2.0).unwrap()),
    ];
    check_params_in(&text, &dir, &ok).unwrap();
    let e = check_params_in(&text, &dir, &one("controller.kd[7]")).unwrap_err();
    assert!(e.message.contains("1 … 6"), "{e}");
    // the CLI's flags
    let keys = |k: &[&str]| k.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let e = resolve_params_in(&keys(&["controller.kd"]), &keys(&["normal:1"]), &text, &dir).unwrap_err();
    assert_eq!(e.item, "--dist 'normal:1' of --param controller.kd");
    let e = resolve_params_in(&keys(&["controller.nope"]), &keys(&["normal:1,1"]), &text, &dir).unwrap_err();
    assert_eq!(e.item, "--param controller.nope");
    let e =
        resolve_params_in(&keys(&["controller.kd", "payload.mass"]), &keys(&["normal:1,1"]), &text, &dir).unwrap_err();
    assert!(e.to_string().contains("one --dist after each --param"), "{e}");
    let p = resolve_params_in(&keys(&["controller.tune.omega[2]"]), &keys(&["normal:1,0.1"]), &text, &dir).unwrap();
    assert_eq!(
        p,
        one("controller.tune.omega[2]")
            .into_iter()
            .map(|(k, _)| (k, Distribution::normal(1.0, 0.1).unwrap()))
            .collect::<Vec<_>>()
    );
}

#[test]
fn the_spread_of_e_ss_follows_the_drawn_load_by_the_closed_form() {
    // single-joint.toml: PD on one joint turning about the vertical (no gravity), a load d
    // switched on at 0.5 s. The PD loop holds it with e_ss = r² d / (K K_p) (docs/theory.md
    // §4; r = 1/N, K = K_t/R_a, K_p of the design, which d does not change), so over d ~
    // U[5, 15) N·m the |e_ss| of the runs are the drawn d times that constant: same mean,
    // median and extremes up to the simulation's own error.
    let path = scenarios().join("single-joint.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let base = load_scenario(&path).unwrap();
    let design = base.controller.designs[0].clone().unwrap();
    let (n_gear, k) = (107.815, 0.228 / 2.1);
    let c = 1.0 / (n_gear * n_gear * k * design.pd.gains.kp);
    let params = vec![("disturbance.torque".to_string(), Distribution::uniform(5.0, 15.0).unwrap())];
    check_params_in(&text, &scenarios(), &params).unwrap();
    let variants = draw(&params, 24, 3).unwrap();
    let results = run_sweep(&text, &scenarios(), &variants, &|| {});
    let s = spread(&results, 0);
    assert_eq!(s.count("settled"), 24, "{:?}", s.status);
    let d = Stats::of(&drawn_values(&params, &variants)[0].1).unwrap();
    let e = s.stats("ess_abs").unwrap();
    assert_eq!(e.count, 24);
    for (what, got, want) in [
        ("mean", e.mean, c * d.mean),
        ("sd", e.sd, c * d.sd),
        ("min", e.min, c * d.min),
        ("p50", e.p50, c * d.p50),
        ("p95", e.p95, c * d.p95),
        ("max", e.max, c * d.max),
    ] {
        assert!((got - want).abs() < 0.01 * want, "{what}: simulated {got}, r² d/(K K_p) gives {want}");
    }
    let predicted = s.stats("ess_predicted_abs").unwrap();
    assert!((predicted.mean - c * d.mean).abs() < 1e-9 * predicted.mean);
    // the step before the load is the same in every variant: no spread
    let o = s.stats("overshoot").unwrap();
    assert!(o.sd <= 1e-9 * o.mean.abs(), "{o:?}");
}

#[test]
fn the_spread_counts_every_outcome() {
    // simulation.dt ~ U[−1e-3, 1e-3): a non-positive dt cannot run (invalid), the others
    // do; the counts by status add up to the samples, the invalid ones are the dt ≤ 0.
    let path = scenarios().join("single-joint.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let params = vec![
        ("simulation.dt".to_string(), Distribution::uniform(-1e-3, 1e-3).unwrap()),
        ("simulation.duration".to_string(), Distribution::uniform(0.2, 0.3).unwrap()),
    ];
    let variants = draw(&params, 12, 4).unwrap();
    let results = run_sweep(&text, Path::new(&scenarios()), &variants, &|| {});
    let s = spread(&results, 0);
    let total: usize = s.status.iter().map(|(_, n)| n).sum();
    assert_eq!(total, 12);
    let non_positive = variants.iter().filter(|v| v.params[0].1 <= 0.0).count();
    assert!(non_positive > 0 && non_positive < 12, "the seed draws both signs");
    assert_eq!(s.count("invalid"), non_positive);
    let ran = 12 - non_positive;
    assert_eq!(s.stats("peak_voltage").unwrap().count, ran - s.count("failed"));
}

#[test]
fn the_linear_loops_found_unstable_are_those_past_the_routh_bound() {
    // plant-ki-sweep.toml: the lecture's bare plant J = B = K = 1 with K_p = 100, K_d = 19;
    // the PID loop is stable iff K_i < (B + K K_d) K_p / J = 2000 (Routh–Hurwitz,
    // docs/theory.md §5). Over K_i ~ U[500, 3000) the spread counts as unstable exactly the
    // draws above 2000.
    let path = scenarios().join("plant-ki-sweep.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let params = vec![
        ("controller.ki".to_string(), Distribution::uniform(500.0, 3000.0).unwrap()),
        ("simulation.duration".to_string(), Distribution::uniform(0.5, 0.5).unwrap()),
    ];
    check_params_in(&text, &scenarios(), &params).unwrap();
    let variants = draw(&params, 16, 1).unwrap();
    let above = variants.iter().filter(|v| v.params[0].1 > 2000.0).count();
    assert!(above > 0 && above < 16, "the seed draws both sides of the bound");
    let results = run_sweep(&text, &scenarios(), &variants, &|| {});
    let s = spread(&results, 0);
    assert_eq!(s.linear_stable, (16 - above, above));
    // no steady state is predicted for an unstable loop
    assert_eq!(s.stats("ess_predicted_abs").unwrap().count, 16 - above);
}
