//! `servolab::control::lqr`: the continuous algebraic Riccati equation and the per-joint LQR,
//! against the closed form of the second-order plant (derived in `control::lqr::closed_form`'s
//! docs and restated below), against python-control 0.10.2's `control.lqr` on generated plants,
//! and against identities that need no reference (the CARE's residual, K = R⁻¹ Bᵀ X, the
//! closed-loop poles are eig(A − B K) and stable).
//!
//! Sources: `tests/data/analysis/lqr.jsonl` holds python-control 0.10.2's own outputs (scipy
//! 1.17.1's `solve_continuous_are` underneath), made by `tools/reference/gen_lqr.py`; the
//! closed form k_θ = √(q_θ/r), k_θ̇ = (√(B² + 2JK k_θ + K² q_θ̇/r) − B)/K is solved entry by
//! entry from the 2×2 CARE; the double integrator's ζ = 1/√2 with q_θ̇ = 0 is the classic
//! result (e.g. Anderson & Moore, Optimal Control: Linear Quadratic Methods, §3.4; Franklin,
//! Powell & Emami-Naeini, Feedback Control of Dynamic Systems, §7.6's symmetric root locus).

use nalgebra::DMatrix;
use servolab::control::lqr::{care, closed_form, eigenvalues, joint_lqr, sorted, JointWeights, LqrError};
use servolab::control::tuning::Plant;
use servolab::rng::SplitMix64;

const DATA: &str = include_str!("data/analysis/lqr.jsonl");

fn mat(v: &serde_json::Value) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = serde_json::from_value(v.clone()).unwrap();
    let (r, c) = (rows.len(), rows.first().map_or(0, Vec::len));
    DMatrix::from_fn(r, c, |i, j| rows[i][j])
}

fn cases() -> Vec<serde_json::Value> {
    DATA.lines().skip(1).map(|l| serde_json::from_str(l).unwrap()).collect()
}

fn rel(a: &DMatrix<f64>, b: &DMatrix<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

#[test]
fn the_gains_match_python_control_on_every_generated_plant() {
    let all = cases();
    assert_eq!(all.len(), 34);
    for (i, c) in all.iter().enumerate() {
        let (a, b, q, r) = (mat(&c["A"]), mat(&c["B"]), mat(&c["Q"]), mat(&c["R"]));
        let s = care(&a, &b, &q, &r).unwrap_or_else(|e| panic!("case {i}: {e}"));
        let (k, x) = (mat(&c["K"]), mat(&c["X"]));
        assert!(rel(&s.k, &k) < 1e-6, "case {i} ({}): K off by {:e}", c["family"], rel(&s.k, &k));
        // entry by entry too, relative to the gain's scale
        let scale = k.amax();
        for (g, w) in s.k.iter().zip(k.iter()) {
            assert!((g - w).abs() <= 1e-6 * scale, "case {i}: {g} vs {w}");
        }
        assert!(rel(&s.x, &x) < 1e-6, "case {i}: X off by {:e}", rel(&s.x, &x));
        let e: Vec<[f64; 2]> = serde_json::from_value(c["E"].clone()).unwrap();
        assert_eq!(s.poles.len(), e.len());
        let pole_scale = e.iter().fold(0.0f64, |m, p| m.max(p[0].hypot(p[1])));
        for (p, w) in s.poles.iter().zip(&e) {
            assert!((p.re - w[0]).hypot(p.im - w[1]) < 1e-6 * pole_scale, "case {i}: pole {p} vs {w:?}");
        }
        assert!(s.residual < 1e-12, "case {i}: residual {:e}", s.residual);
    }
}

#[test]
fn the_closed_form_of_the_second_order_plant_is_the_riccati_solution() {
    // the generated joint plants (python-control agrees with the closed form to 1e-9: the
    // generator checks it) and a few by hand
    let mut plants: Vec<(Plant, JointWeights)> = cases()
        .iter()
        .filter(|c| c["family"] == "joint")
        .map(|c| {
            let p = &c["plant"];
            let w: Vec<f64> = serde_json::from_value(c["weights"].clone()).unwrap();
            (
                Plant::new(p["inertia"].as_f64().unwrap(), p["damping"].as_f64().unwrap(), p["gain"].as_f64().unwrap())
                    .unwrap(),
                JointWeights { q_pos: w[0], q_vel: w[1], r: w[2] },
            )
        })
        .collect();
    assert_eq!(plants.len(), 20);
    plants.push((Plant::new(1.0, 0.0, 1.0).unwrap(), JointWeights { q_pos: 1.0, q_vel: 0.0, r: 1.0 }));
    plants.push((Plant::new(2e-3, 1e-2, 0.5).unwrap(), JointWeights { q_pos: 400.0, q_vel: 3.0, r: 0.01 }));
    for (p, w) in &plants {
        let l = joint_lqr(p, w).unwrap();
        let want = closed_form(p, w);
        for i in 0..2 {
            assert!((l.k[i] - want[i]).abs() < 1e-9 * want[i].abs(), "{p:?} {w:?}: {:?} vs {want:?}", l.k);
        }
        // X = [x₁, x₂; x₂, x₃] with x₂ = √(q_θ r)/k and x₃ = r k_θ̇ / k (k = K/J)
        let k = p.gain / p.inertia;
        assert!((l.x[0][1] - (w.q_pos * w.r).sqrt() / k).abs() < 1e-9 * l.x[0][1].abs());
        assert!((l.x[1][1] - w.r * want[1] / k).abs() < 1e-9 * l.x[1][1].abs());
        // the closed loop is the PD's J s² + (B + K k_θ̇) s + K k_θ
        let (b1, b0) = ((p.damping + p.gain * want[1]) / p.inertia, p.gain * want[0] / p.inertia);
        let sum: f64 = l.poles.iter().map(|z| z.re).sum();
        let prod = l.poles[0] * l.poles[1];
        assert!((sum + b1).abs() < 1e-9 * b1, "{:?}", l.poles);
        assert!((prod.re - b0).abs() < 1e-9 * b0 && prod.im.abs() < 1e-9 * b0);
    }
    // the double integrator, no velocity weight: k_θ = 1, k_θ̇ = √2, poles (−1 ± i)/√2, ζ = 1/√2
    let l = joint_lqr(&Plant::new(1.0, 0.0, 1.0).unwrap(), &JointWeights { q_pos: 1.0, q_vel: 0.0, r: 1.0 }).unwrap();
    assert!((l.k[0] - 1.0).abs() < 1e-12 && (l.k[1] - 2f64.sqrt()).abs() < 1e-12, "{:?}", l.k);
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert!((l.poles[0].re + h).abs() < 1e-12 && (l.poles[0].im + h).abs() < 1e-12, "{:?}", l.poles);
}

#[test]
fn brysons_rule_weights_the_motor_side_error_and_the_volts() {
    // N = 50, e = 0.01 rad at the joint: 0.5 rad at the motor, q_θ = 4; V_max = 20 V: r = 1/400
    let w = JointWeights::bryson(50.0, 0.01, None, 20.0);
    assert!((w.q_pos - 4.0).abs() < 1e-12 && w.q_vel == 0.0 && (w.r - 1.0 / 400.0).abs() < 1e-15);
    // k_θ = √(q_θ/r) = V_max / e_θ: the largest error alone asks for the largest voltage
    let l = joint_lqr(&Plant::new(1e-3, 1e-3, 0.2).unwrap(), &w).unwrap();
    assert!((l.k[0] - 20.0 / 0.5).abs() < 1e-9);
    let w = JointWeights::bryson(-2.0, 0.1, Some(1.0), 10.0);
    assert!((w.q_pos - 25.0).abs() < 1e-12 && (w.q_vel - 0.25).abs() < 1e-15);
}

/// A seeded n-state, m-input problem with unstable modes.
fn random_problem(seed: u64, n: usize, m: usize) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let mut rng = SplitMix64::new(seed);
    let mut u = || rng.range(-1.0, 1.0);
    let a = DMatrix::from_fn(n, n, |i, j| 2.0 * u() / (n as f64).sqrt() + if i == j { 0.3 } else { 0.0 });
    let b = DMatrix::from_fn(n, m, |_, _| u());
    let c = DMatrix::from_fn(n, n, |_, _| u());
    let q = c.transpose() * &c / n as f64 + DMatrix::identity(n, n) * 0.01;
    let q = (&q + q.transpose()) * 0.5;
    let d = DMatrix::from_fn(m, m, |_, _| u());
    let r = d.transpose() * &d + DMatrix::identity(m, m) * 0.1;
    let r = (&r + r.transpose()) * 0.5;
    (a, b, q, r)
}

#[test]
fn a_hundred_states_meet_the_riccati_equation_and_are_stabilized() {
    for (seed, n, m) in [(1, 40, 10), (2, 100, 25)] {
        let (a, b, q, r) = random_problem(seed, n, m);
        let s = care(&a, &b, &q, &r).unwrap();
        assert!(s.residual < 1e-11, "n = {n}: residual {:e}", s.residual);
        // K = R⁻¹ Bᵀ X, X symmetric ⪰ 0, poles = eig(A − B K) all stable
        let k = r.clone().try_inverse().unwrap() * b.transpose() * &s.x;
        assert!(rel(&s.k, &k) < 1e-10, "n = {n}: {:e}", rel(&s.k, &k));
        assert!(rel(&s.x.transpose(), &s.x) < 1e-14);
        assert!(s.x.clone().symmetric_eigenvalues().min() > -1e-9 * s.x.norm());
        let poles = sorted(eigenvalues(&(&a - &b * &s.k)));
        assert_eq!(poles, s.poles);
        assert!(poles.iter().all(|p| p.re < 0.0));
        assert!(eigenvalues(&a).iter().any(|p| p.re > 0.0), "the open loop has unstable modes");
    }
}

#[test]
fn problems_without_a_stabilizing_solution_are_refused_with_the_reason() {
    let a = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
    let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
    let eye = DMatrix::<f64>::identity(2, 2);
    let one = DMatrix::from_element(1, 1, 1.0);
    // the unstable mode s = 1 is not reachable from B
    let e = care(&a, &b, &eye, &one).unwrap_err();
    assert!(matches!(e, LqrError::Unstabilizable { eigenvalue } if eigenvalue.re == 1.0), "{e}");
    assert!(e.to_string().contains("not stabilizable") && e.to_string().contains("λ = 1"), "{e}");
    // B = I reaches it, but Q does not see it
    let q = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, 1.0]);
    let e = care(&a, &eye, &q, &eye).unwrap_err();
    assert!(matches!(e, LqrError::Undetectable { .. }), "{e}");
    assert!(e.to_string().contains("not detectable"), "{e}");
    // the joint plant without a position weight: its s = 0 mode is undetectable
    let p = Plant::new(1.0, 0.1, 1.0).unwrap();
    let e = joint_lqr(&p, &JointWeights { q_pos: 0.0, q_vel: 1.0, r: 1.0 }).unwrap_err();
    assert!(e.to_string().contains("q_pos > 0"), "{e}");
    let ss = servolab::control::lqr::joint_state_space(&p);
    let q0 = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, 1.0]);
    assert!(matches!(care(&ss.0, &ss.1, &q0, &one), Err(LqrError::Undetectable { .. })));
    // R ≤ 0, Q indefinite, R asymmetric, wrong shapes, NaN
    let r0 = DMatrix::from_element(1, 1, 0.0);
    assert!(matches!(care(&ss.0, &ss.1, &eye, &r0), Err(LqrError::RNotPositive { .. })));
    let rn = DMatrix::from_element(1, 1, -2.0);
    let e = care(&ss.0, &ss.1, &eye, &rn).unwrap_err();
    assert!(e.to_string().starts_with("R: expected a positive definite weight"), "{e}");
    let qi = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
    assert!(matches!(care(&ss.0, &ss.1, &qi, &one), Err(LqrError::QNotSemidefinite { .. })));
    let ra = DMatrix::from_row_slice(2, 2, &[1.0, 0.5, 0.0, 1.0]);
    assert!(matches!(care(&a, &eye, &eye, &ra), Err(LqrError::NotSymmetric { what: "R", .. })));
    let e = care(&a, &b, &DMatrix::identity(3, 3), &one).unwrap_err();
    assert_eq!(e.to_string(), "Q: expected a 2×2 matrix, found 3×3");
    let mut an = a.clone();
    an[(0, 1)] = f64::NAN;
    assert!(matches!(care(&an, &b, &eye, &one), Err(LqrError::NotFinite { what: "A", row: 0, col: 1, .. })));
    for w in [
        JointWeights { q_pos: 1.0, q_vel: -1.0, r: 1.0 },
        JointWeights { q_pos: 1.0, q_vel: 0.0, r: 0.0 },
        JointWeights { q_pos: f64::NAN, q_vel: 0.0, r: 1.0 },
    ] {
        let e = joint_lqr(&p, &w).unwrap_err();
        assert!(matches!(e, LqrError::Weight(_)), "{w:?}: {e}");
    }
}

// ---------------------------------------------------------------------------------------
// type = "lqr" in a scenario: the weights, the gains, the run, the refusals

use servolab::control::ControllerKind;
use servolab::scenario::{parse_scenario, Scenario};
use std::path::Path;

/// The Puma moving every joint a little, tuned at ω = 40 (as tests/scenario.rs's MINIMAL),
/// with `extra` appended (a `[controller]` table, `[controller.lqr]`).
fn puma_text(controller: &str) -> String {
    format!(
        "model = \"builtin:puma560\"\n[simulation]\nduration = 1.5\n[reference]\ntarget = [0.03, 0.02, -0.04, 0.05, \
         0.0, -0.05]\n{controller}"
    )
}

fn parse(text: &str) -> Result<Scenario, servolab::InputError> {
    parse_scenario(text, Path::new(".")).map_err(|e| match e {
        servolab::Error::Input(e) => e,
        e => panic!("{e}"),
    })
}

#[test]
fn a_scenario_lqr_takes_the_riccati_gains_on_each_joints_plant() {
    let s = parse(&puma_text("[controller]\ntype = \"lqr\"\n[controller.lqr]\nq = [1e4, 0.5]\nr = 0.25\n")).unwrap();
    assert_eq!(s.controller.kind, ControllerKind::Lqr);
    // the same plants a tuned PD's design takes (J_eff at the mean of the default sample)
    let pd = parse(&puma_text("[controller]\ntype = \"pd\"\n[controller.tune]\nomega = 40.0\n")).unwrap();
    let w = JointWeights { q_pos: 1e4, q_vel: 0.5, r: 0.25 };
    for k in 0..6 {
        let plant = &pd.controller.designs[k].as_ref().unwrap().plant;
        assert_eq!(&s.controller.designs[k].as_ref().unwrap().plant, plant);
        let want = closed_form(plant, &w);
        let g = s.controller.gains[k];
        assert!((g.kp - want[0]).abs() < 1e-9 * want[0] && (g.kd - want[1]).abs() < 1e-9 * want[1], "joint {k}");
        assert_eq!(g.ki, 0.0);
        assert_eq!(s.controller.lqr[k].weights, w);
        // the analysis of the loop is the PD's with these gains: its poles are the LQR's
        let d = s.controller.designs[k].as_ref().unwrap();
        for (a, b) in sorted(d.pd.poles.clone()).iter().zip(&s.controller.lqr[k].poles) {
            assert!((a - b).norm() < 1e-9 * b.norm(), "joint {k}: {a} vs {b}");
        }
    }
    // per joint: q_pos, q_vel, r lists
    let s2 = parse(&puma_text(
        "[controller]\ntype = \"lqr\"\n[controller.lqr]\nq_pos = [1e4, 1e4, 1e4, 1e4, 1e4, 4e4]\nq_vel = 0.5\nr = 0.25\n",
    ))
    .unwrap();
    assert_eq!(s2.controller.gains[..5], s.controller.gains[..5]);
    assert!((s2.controller.gains[5].kp - 2.0 * s.controller.gains[5].kp).abs() < 1e-9 * s2.controller.gains[5].kp);
}

#[test]
fn brysons_rule_and_the_tuned_default_give_the_expected_stiffness() {
    // max_error 0.01 rad at the joint, the drive's V_max = 40 V: k_θ = V_max / (|N| e)
    let s = parse(&puma_text("[controller]\ntype = \"lqr\"\n[controller.lqr]\nmax_error = 0.01\n")).unwrap();
    for k in 0..6 {
        let n = s.actuators[k].actuator().linear().gear_ratio;
        let want = 40.0 / (n.abs() * 0.01);
        assert!((s.controller.gains[k].kp - want).abs() < 1e-9 * want, "joint {k}");
    }
    // no [controller.lqr]: from [controller.tune]'s ω, k_θ = the PD design's K_p
    let text = puma_text("[controller]\ntype = \"lqr\"\n[controller.tune]\nomega = 40.0\n");
    let s = parse(&text).unwrap();
    let pd = parse(&text.replace("\"lqr\"", "\"pd\"")).unwrap();
    for k in 0..6 {
        let (a, b) = (s.controller.gains[k].kp, pd.controller.gains[k].kp);
        assert!((a - b).abs() < 1e-9 * b, "joint {k}: {a} vs {b}");
        assert_eq!(s.controller.lqr[k].weights.q_vel, 0.0);
    }
}

#[test]
fn bad_lqr_keys_are_named_with_their_line() {
    let bad = |controller: &str, key: &str, line: usize, word: &str| {
        let e = parse(&puma_text(controller)).unwrap_err();
        assert_eq!((e.item.as_str(), e.line), (key, Some(line)), "{e}");
        assert!(e.message.contains(word), "expected '{word}' in: {e}");
    };
    // lines: 6 [controller], 7 type, 8 [controller.lqr], 9 …
    bad("[controller]\ntype = \"lqr\"\nkp = 3.0\n", "controller.kp", 8, "Riccati");
    bad("[controller]\ntype = \"lqr\"\n", "controller.lqr", 6, "found neither");
    bad(
        "[controller]\ntype = \"pid\"\nkp = 1\nkd = 1\nki = 1\n[controller.lqr]\nr = 1\n",
        "controller.lqr",
        11,
        "\"lqr\" only",
    );
    bad("[controller]\ntype = \"lqr\"\n[controller.lqr]\nq = [1.0, 2.0, 3.0]\n", "controller.lqr.q", 9, "list of 3");
    bad("[controller]\ntype = \"lqr\"\n[controller.lqr]\nq = [0.0, 2.0]\n", "controller.lqr.q", 9, "q_pos > 0");
    bad("[controller]\ntype = \"lqr\"\n[controller.lqr]\nq = [1.0, 0.0]\nr = -1\n", "controller.lqr.r", 10, "> 0");
    bad(
        "[controller]\ntype = \"lqr\"\n[controller.lqr]\nq = [1.0, 0.0]\nq_pos = 1\n",
        "controller.lqr.q_pos",
        10,
        "both",
    );
    bad(
        "[controller]\ntype = \"lqr\"\n[controller.lqr]\nq = [1.0, 0.0]\nmax_error = 1\n",
        "controller.lqr.max_error",
        10,
        "both",
    );
    bad(
        "[controller]\ntype = \"lqr\"\n[controller.lqr]\nmax_error = 0.1\nr = 2\n",
        "controller.lqr.r",
        10,
        "max_voltage",
    );
    bad(
        "[controller]\ntype = \"lqr\"\n[controller.lqr]\nmax_voltage = 10\n",
        "controller.lqr.max_voltage",
        9,
        "max_error",
    );
    bad(
        "[controller]\ntype = \"lqr\"\nderivative = \"error\"\n[controller.lqr]\nr = 1\n",
        "controller.derivative",
        8,
        "only",
    );
    bad("[controller]\ntype = \"lqr\"\n[controller.lqr]\nq_pos = [1, 2]\n", "controller.lqr.q_pos", 9, "6 values");
}

#[test]
fn an_lqr_run_settles_and_its_summary_holds_the_gains() {
    let s = parse(&puma_text("[controller]\ntype = \"lqr\"\n[controller.tune]\nomega = 40.0\n")).unwrap();
    let out = servolab::sim::Simulator::new(&s).run();
    assert!(out.failure.is_none(), "{:?}", out.failure);
    let rows = servolab::study::summarize(&s, &out);
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.controller, "lqr");
        let l = r.lqr.as_ref().unwrap();
        assert_eq!(l.k, [r.kp, r.kd]);
        assert_eq!(l.poles.len(), 2);
        assert!(l.poles.iter().all(|p| p[0] < 0.0));
        assert_eq!(r.status, servolab::analysis::sampled::JointStatus::Settled, "joint {k}: {r:?}");
    }
    let json = serde_json::to_value(&rows).unwrap();
    assert!(json[0]["lqr"]["k"].is_array() && json[0]["lqr"]["poles"][0].is_array());
    // the other types keep their summary as it was: no lqr key
    let pd = parse(&puma_text("[controller]\ntype = \"pd\"\n[controller.tune]\nomega = 40.0\n")).unwrap();
    let rows = servolab::study::summarize(&pd, &servolab::sim::Simulator::new(&pd).run());
    assert!(serde_json::to_value(&rows).unwrap()[0].get("lqr").is_none());
}

// ---------------------------------------------------------------------------------------
// The multivariable LQR on the coupled model at a pose

#[test]
fn the_coupled_lqr_is_stable_at_its_pose_and_its_poles_are_eig_a_minus_bk() {
    let at = "[0.0, 0.7853981633974483, -3.141592653589793, 0.0, 0.7853981633974483, 0.0]";
    let text = format!(
        "model = \"builtin:puma560\"\n[simulation]\nduration = 1.0\n[initial]\nq = {at}\n[reference]\ntarget = [0.03, \
         0.805, -3.18, 0.05, 0.785, -0.05]\n[controller]\ntype = \"lqr\"\n[controller.lqr]\nmax_error = 0.01\ncoupled = \
         true\n"
    );
    let s = parse(&text).unwrap();
    let c = s.controller.lqr_coupled.as_ref().expect("the coupled design");
    assert_eq!((c.k.nrows(), c.k.ncols()), (6, 12));
    // the design pose defaults to the initial q
    assert_eq!(c.at, s.initial_q);
    // A, B are the open-loop linearization of robot + drives there (analysis::linearize)
    let lin = servolab::analysis::linearize::plant(
        &s.model,
        &s.actuators,
        &servolab::analysis::linearize::OperatingPoint::at_rest(&c.at),
    )
    .unwrap();
    assert_eq!((&lin.a, &lin.b), (&c.a, &c.b));
    // its closed loop: eig(A − B K) (the linearization module's own eigenvalue routine), all stable
    let want = sorted(servolab::analysis::linearize::eigenvalues(&(&c.a - &c.b * &c.k)));
    assert_eq!(want.len(), 12);
    for (p, w) in c.poles.iter().zip(&want) {
        assert!((p - w).norm() < 1e-9 * w.norm(), "{p} vs {w}");
    }
    assert!(c.poles.iter().all(|p| p.re < 0.0), "{:?}", c.poles);
    // every joint's command sees the others' errors: K is not block diagonal
    let off: f64 =
        (0..6).flat_map(|i| (0..6).filter(move |&j| j != i).map(move |j| (i, j))).map(|(i, j)| c.k[(i, j)].abs()).sum();
    assert!(off > 0.0);
    // it runs and settles on the small move from the design pose
    let out = servolab::sim::Simulator::new(&s).run();
    assert!(out.failure.is_none(), "{:?}", out.failure);
    for r in servolab::study::summarize(&s, &out) {
        assert_eq!(r.status, servolab::analysis::sampled::JointStatus::Settled, "{r:?}");
    }
    // at without coupled
    let e = parse(&text.replace("coupled = true", "at = [0, 0, 0, 0, 0, 0]")).unwrap_err();
    assert_eq!(e.item, "controller.lqr.at", "{e}");
}

#[test]
fn without_coupling_the_coupled_lqr_is_the_per_joint_one() {
    // a bare [plant] K / (J s² + B s) (one joint, N = 1, nothing to couple): the coupled
    // model is the joint's own plant, so K is the per-joint closed form and so are the poles
    let text =
        "[plant]\ninertia = 0.01\ndamping = 0.1\ngain = 2.0\n[simulation]\nduration = 0.5\n[reference]\ntarget = \
                0.1\n[controller]\ntype = \"lqr\"\n[controller.lqr]\nq = [100.0, 0.1]\nr = 0.01\ncoupled = true\n";
    let s = parse(text).unwrap();
    let c = s.controller.lqr_coupled.as_ref().unwrap();
    let p = Plant::new(0.01, 0.1, 2.0).unwrap();
    let want = closed_form(&p, &JointWeights { q_pos: 100.0, q_vel: 0.1, r: 0.01 });
    assert!(
        (c.k[(0, 0)] - want[0]).abs() < 1e-9 * want[0] && (c.k[(0, 1)] - want[1]).abs() < 1e-9 * want[1],
        "{}",
        c.k
    );
    for (a, b) in c.poles.iter().zip(&s.controller.lqr[0].poles) {
        assert!((a - b).norm() < 1e-9 * b.norm(), "{a} vs {b}");
    }
    assert_eq!(c.u0, vec![0.0]);
}

#[test]
fn linearize_sees_the_per_joint_lqr_as_its_law_and_refuses_the_coupled_one() {
    use servolab::analysis::linearize::{closed_loop, OperatingPoint};
    let s = parse(&puma_text("[controller]\ntype = \"lqr\"\n[controller.lqr]\nq = [1e4, 0.5]\nr = 0.25\n")).unwrap();
    let op = OperatingPoint::at_rest(&s.initial_q);
    let cl = closed_loop(&s.model, &s.actuators, &s.controller, &op).unwrap();
    assert!(cl.stable);
    // u = k_θ N (r − q) + k_θ̇ N (ṙ − q̇): the reference rate enters with k_θ̇ N (∂u/∂ṙ ≠ 0)
    assert!(cl.b_rate.iter().any(|x| *x != 0.0));
    let text = puma_text("[controller]\ntype = \"lqr\"\n[controller.lqr]\nq = [1e4, 0.5]\nr = 0.25\ncoupled = true\n");
    let s = parse(&text).unwrap();
    let e = closed_loop(&s.model, &s.actuators, &s.controller, &op).unwrap_err();
    assert_eq!(e.item, "controller.lqr.coupled");
}
