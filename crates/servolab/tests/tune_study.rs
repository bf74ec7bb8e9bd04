//! The joint-design study (`study::tune`) and its tables, checked against computations made
//! here: d_k along a quintic move from the closed-form quintic and RNEA with the joint's own
//! d_kk q̈_k removed; a Bode magnitude against |C(jω) G(jω)| evaluated by hand; the root locus
//! over K_i starting at the PD's poles; the typed error fields; the JSON keys of the report.

use servolab::analysis::Complex;
use servolab::control::tuning::{bode_table, design, ki_root_locus, DesignOptions, Plant, BODE_POINTS, LOCUS_STEPS};
use servolab::joint::{self, JointPlant};
use servolab::report;
use servolab::study::tune::{
    design_joint, DesignInertia, JointDesignRequest, JointSource, MoveRequest, PlantSource, MOVE_STEPS,
};
use servolab::trajectory::{PointToPoint, Profile, Trajectory};
use servolab::{dynamics, model, Data, DesignField, Model};

fn puma() -> Model {
    model::load("builtin:puma560", &Default::default()).unwrap()
}

/// q, q̇, q̈ of the quintic rest-to-rest move q0 → q1 in time T at t, from
/// s(τ) = 10τ³ − 15τ⁴ + 6τ⁵ (τ = t/T), written out here.
fn quintic(q0: &[f64], q1: &[f64], big_t: f64, t: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let tau = (t / big_t).clamp(0.0, 1.0);
    let s = tau.powi(3) * (10.0 - 15.0 * tau + 6.0 * tau * tau);
    let ds = 30.0 * tau * tau * (1.0 - tau).powi(2) / big_t;
    let dds = 60.0 * tau * (1.0 - tau) * (1.0 - 2.0 * tau) / (big_t * big_t);
    let d: Vec<f64> = q0.iter().zip(q1).map(|(a, b)| b - a).collect();
    (
        q0.iter().zip(&d).map(|(a, d)| a + s * d).collect(),
        d.iter().map(|d| ds * d).collect(),
        d.iter().map(|d| dds * d).collect(),
    )
}

#[test]
fn disturbance_along_a_move_is_rnea_without_the_joints_own_acceleration_term() {
    let m = puma();
    let mut data = Data::new(&m);
    let (q0, q1, big_t) = ([0.1, 0.7, -2.9, 0.2, 0.6, -0.1], [0.9, 1.3, -2.3, -0.4, 1.1, 0.5], 0.6);
    let path = Trajectory::PointToPoint(PointToPoint::new(Profile::Quintic, &q0, &q1, big_t).unwrap());
    let steps = 50;
    for k in 0..m.nv() {
        let got = joint::disturbance_along_trajectory(&m, &mut data, k, &path, steps);
        assert_eq!(got.samples, steps + 1);
        let (mut max_total, mut t_max, mut sum_sq, mut max_gravity) = (0.0f64, 0.0, 0.0, 0.0f64);
        for i in 0..=steps {
            let t = big_t * i as f64 / steps as f64;
            let (q, qd, qdd) = quintic(&q0, &q1, big_t, t);
            let tau_k = dynamics::rnea(&m, &mut data, &q, &qd, &qdd)[k];
            let d_kk = dynamics::crba(&m, &mut data, &q)[(k, k)];
            let d = tau_k - d_kk * qdd[k];
            if i == 0 || d.abs() > max_total {
                max_total = d.abs();
                t_max = t;
            }
            sum_sq += d * d;
            max_gravity = max_gravity.max(dynamics::gravity(&m, &mut data, &q)[k].abs());
        }
        let rms = (sum_sq / (steps + 1) as f64).sqrt();
        let tol = 1e-9 * max_total.max(1.0);
        assert!((got.max_abs.total - max_total).abs() < tol, "joint {k}: {} vs {max_total}", got.max_abs.total);
        assert!((got.rms - rms).abs() < tol, "joint {k}: rms {} vs {rms}", got.rms);
        assert!((got.max_abs.gravity - max_gravity).abs() < tol, "joint {k}");
        assert_eq!(got.time_of_max, t_max, "joint {k}");
    }
}

#[test]
fn the_study_takes_d_k_along_the_requested_move_from_the_design_configuration() {
    let m = puma();
    let to = vec![0.5, 0.5, 0.5, 0.0, 0.0, 0.0];
    let mut src = JointSource::new(&m, 2).unwrap();
    src.inertia_at = DesignInertia::Max;
    src.motion = Some(MoveRequest { from: None, to: to.clone(), duration: 0.8 });
    let req = JointDesignRequest { plant: PlantSource::Joint(src), ..JointDesignRequest::bare(1.0, 0.0, 1.0, 20.0) };
    let d = design_joint(&req).unwrap();
    let c = d.joint.as_ref().unwrap();
    let mv = c.motion.as_ref().unwrap();
    // the move starts where J_eff is taken: the sampled maximum
    assert_eq!(Some(&mv.from), c.q.as_ref());
    assert_eq!(c.q.as_ref(), Some(&c.stats.q_max));
    assert_eq!(c.inertia_at, "max");
    let path = Trajectory::PointToPoint(PointToPoint::new(Profile::Quintic, &mv.from, &to, 0.8).unwrap());
    let want = joint::disturbance_along_trajectory(&m, &mut Data::new(&m), 2, &path, MOVE_STEPS);
    assert_eq!(mv.stats, want);
    // the plant is the independent-joint model at the largest sampled d_kk
    let motor = joint::dc_motor(&m, 2).unwrap();
    let plant = Plant::from_joint(&JointPlant::new(&m, 2, &motor, c.stats.link_max));
    assert_eq!(d.design.plant, plant);
    let by_hand = design(&plant, &DesignOptions::new(20.0)).unwrap();
    assert_eq!(d.design.pd.gains, by_hand.pd.gains);
    assert_eq!(d.design.pid.gains, by_hand.pid.gains);
}

fn bare_design() -> servolab::control::tuning::Design {
    let mut req = JointDesignRequest::bare(0.02, 0.05, 1.5, 12.0);
    req.options.zeta = 0.7;
    design_joint(&req).unwrap().design
}

#[test]
fn bode_magnitude_is_the_loop_gain_evaluated_by_hand() {
    let d = bare_design();
    let (j, b, k) = (d.plant.inertia, d.plant.damping, d.plant.gain);
    let rows = bode_table(&d);
    assert_eq!(rows.len(), BODE_POINTS);
    assert!((rows[0].omega - d.omega / 100.0).abs() < 1e-12 * d.omega);
    assert!((rows[BODE_POINTS - 1].omega - 100.0 * d.omega).abs() < 1e-9 * d.omega);
    for row in [&rows[37], &rows[200], &rows[311]] {
        let s = Complex::new(0.0, row.omega);
        let plant = Complex::new(k, 0.0) / (s * s * j + s * b);
        let (pd, pid) = (&d.pd.gains, &d.pid.gains);
        let c_pd = Complex::new(pd.kp, 0.0) + s * pd.kd;
        let c_pid = Complex::new(pid.kp, 0.0) + s * pid.kd + Complex::new(pid.ki, 0.0) / s;
        let db = |g: Complex| 20.0 * g.norm().log10();
        assert!((row.pd_loop.magnitude_db - db(c_pd * plant)).abs() < 1e-9, "{row:?}");
        assert!((row.pid_loop.magnitude_db - db(c_pid * plant)).abs() < 1e-9, "{row:?}");
        // PD closed loop, derivative on the measurement: K K_p / (J s² + (B + K K_d) s + K K_p)
        let closed = Complex::new(k * pd.kp, 0.0) / (s * s * j + s * (b + k * pd.kd) + k * pd.kp);
        assert!((row.pd_closed.magnitude_db - db(closed)).abs() < 1e-9, "{row:?}");
        let wrapped = (row.pd_loop.phase_deg - (c_pd * plant).arg().to_degrees()).rem_euclid(360.0);
        assert!(!(1e-9..=360.0 - 1e-9).contains(&wrapped), "{row:?}");
    }
}

#[test]
fn the_ki_root_locus_starts_at_the_pd_poles_and_crosses_at_the_routh_bound() {
    let d = bare_design();
    let rows = ki_root_locus(&d);
    assert_eq!(rows.len(), LOCUS_STEPS + 1);
    assert_eq!(rows[0].ki, 0.0);
    assert!((rows[LOCUS_STEPS].ki - 2.0 * d.ki_max).abs() < 1e-12 * d.ki_max);
    // K_i = 0: the PD's two poles and the integrator's s = 0
    let at_zero = &rows[0].poles;
    assert_eq!(at_zero.len(), 3);
    let mut want = d.pd.poles.clone();
    want.push(Complex::new(0.0, 0.0));
    let scale = d.omega;
    for w in &want {
        assert!(at_zero.iter().any(|p| (p - w).norm() < 1e-9 * scale), "{w} not in {at_zero:?}");
    }
    // K_i at the bound (row LOCUS_STEPS / 2): a pair on the imaginary axis at ±√(K K_p / J)
    let mid = &rows[LOCUS_STEPS / 2];
    assert!((mid.ki - d.ki_max).abs() < 1e-12 * d.ki_max);
    let w = (d.plant.gain * d.pd.gains.kp / d.plant.inertia).sqrt();
    assert!(mid.poles.iter().any(|p| p.re.abs() < 1e-7 * scale && (p.im.abs() - w).abs() < 1e-7 * scale), "{mid:?}");
}

#[test]
fn design_errors_carry_the_field_they_are_about() {
    let field = |req: &JointDesignRequest| design_joint(req).unwrap_err().field;
    let bare = |j, b, k| JointDesignRequest::bare(j, b, k, 10.0);
    assert_eq!(field(&bare(0.0, 0.0, 1.0)), Some(DesignField::Inertia));
    assert_eq!(field(&bare(1.0, -1.0, 1.0)), Some(DesignField::Damping));
    assert_eq!(field(&bare(1.0, 0.0, f64::NAN)), Some(DesignField::Gain));
    let with = |f: &dyn Fn(&mut JointDesignRequest)| {
        let mut r = bare(1.0, 0.1, 1.0);
        f(&mut r);
        field(&r)
    };
    assert_eq!(with(&|r| r.options.omega = -1.0), Some(DesignField::Omega));
    assert_eq!(with(&|r| r.options.omega = 1e150), Some(DesignField::Omega));
    assert_eq!(with(&|r| r.options.zeta = 0.0), Some(DesignField::Zeta));
    assert_eq!(with(&|r| r.options.ki = Some(-1.0)), Some(DesignField::Ki));
    assert_eq!(with(&|r| r.options.ki_margin = 0.0), Some(DesignField::KiMargin));
    assert_eq!(with(&|r| r.options.step = 0.0), Some(DesignField::Step));
    assert_eq!(with(&|r| r.voltage_limit = Some(0.0)), Some(DesignField::VoltageLimit));
    // the item stays the quantity's name: the text of the error is what it was
    let e = design_joint(&bare(0.0, 0.0, 1.0)).unwrap_err();
    assert_eq!(
        (e.item.as_str(), e.to_string().as_str()),
        ("inertia", "inertia: expected a finite number > 0, found 0")
    );

    let m = puma();
    assert_eq!(JointSource::new(&m, 6).unwrap_err().field, Some(DesignField::Joint));
    let planar = model::load("builtin:planar2", &Default::default()).unwrap();
    let e = JointSource::new(&planar, 0).unwrap_err();
    assert!(e.field.is_none() && e.message.contains("no drive"), "{e}");
    let joint = |f: &dyn Fn(&mut JointSource)| {
        let mut src = JointSource::new(&m, 1).unwrap();
        src.samples = 20;
        f(&mut src);
        let req = JointDesignRequest { plant: PlantSource::Joint(src), ..bare(1.0, 0.0, 1.0) };
        design_joint(&req).unwrap_err()
    };
    let e = joint(&|s| s.inertia_at = DesignInertia::At(vec![0.0, 1.0]));
    assert_eq!((e.field, e.message.as_str()), (Some(DesignField::InertiaAt), "expected 6 joint values, found 2"));
    assert_eq!(joint(&|s| s.samples = 0).field, Some(DesignField::Samples));
    let moving = |from: Option<Vec<f64>>, to: Vec<f64>, duration| Some(MoveRequest { from, to, duration });
    assert_eq!(joint(&|s| s.motion = moving(Some(vec![0.0]), vec![0.0; 6], 1.0)).field, Some(DesignField::MoveFrom));
    assert_eq!(joint(&|s| s.motion = moving(None, vec![f64::NAN; 6], 1.0)).field, Some(DesignField::MoveTo));
    assert_eq!(joint(&|s| s.motion = moving(None, vec![0.1; 6], -1.0)).field, Some(DesignField::MoveTime));
}

fn keys(v: &serde_json::Value) -> Vec<&str> {
    v.as_object().unwrap().keys().map(String::as_str).collect()
}

#[test]
fn the_json_keeps_the_keys_of_tune_json() {
    let m = puma();
    let mut src = JointSource::new(&m, 1).unwrap();
    src.motion = Some(MoveRequest { from: None, to: vec![0.3; 6], duration: 1.0 });
    let req = JointDesignRequest { plant: PlantSource::Joint(src), ..JointDesignRequest::bare(1.0, 0.0, 1.0, 20.0) };
    let v = report::tune::json(&design_joint(&req).unwrap());
    let loop_keys = [
        "closed_loop",
        "derivative",
        "kd",
        "ki",
        "kp",
        "margins",
        "modes",
        "peak_voltage",
        "poles",
        "stable",
        "step",
        "step_error",
        "zeros",
    ];
    let mut top: Vec<&str> = loop_keys.to_vec();
    top.extend([
        "ess_per_unit_disturbance",
        "given",
        "inertia_range",
        "joint",
        "ki_max",
        "omega",
        "omega_max",
        "pid",
        "plant",
        "rule",
        "step_max",
        "step_size",
        "step_size_motor",
        "warnings",
        "zeta",
    ]);
    top.sort();
    assert_eq!(keys(&v), top);
    let mut pid: Vec<&str> = loop_keys.to_vec();
    pid.extend(["ki_max", "routh_first_column", "routh_sign_changes", "step_max"]);
    pid.sort();
    assert_eq!(keys(&v["pid"]), pid);
    assert_eq!(v["rule"], "exact"); // the study's default (issue 14)
    assert_eq!(v["joint"]["inertia_at"], "mean");
    assert_eq!(v["joint"]["number"], 2);
    assert_eq!(
        keys(&v["joint"]["disturbance"]),
        [
            "max_coupling",
            "max_gravity",
            "max_total",
            "max_velocity",
            "move_from",
            "move_time",
            "move_to",
            "rms_total",
            "shape",
            "time_of_max"
        ]
    );
    // a bare plant has no joint
    let bare = report::tune::json(&design_joint(&JointDesignRequest::bare(0.01, 0.1, 1.0, 10.0)).unwrap());
    assert!(bare.get("joint").is_none());
}

#[test]
fn the_joints_survey_has_a_row_per_joint() {
    let m = puma();
    let s = joint::survey(&m, 50, 3);
    assert_eq!((s.stats.len(), s.motors.len()), (6, 6));
    assert_eq!(s.stats, joint::inertia_stats(&m, &mut Data::new(&m), 50, 3));
    assert!(s.motors.iter().all(Option::is_some));
    let text = report::joints::text(&s);
    assert!(text.starts_with("puma560: independent-joint model over 50 sampled configurations (seed 3)"), "{text}");
    assert_eq!(text.lines().filter(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit())).count(), 6, "{text}");
    let v = report::joints::json(&s);
    assert_eq!(v["joints"].as_array().unwrap().len(), 6);
    assert_eq!(v["joints"][1]["number"], 2);
}

/// A run of puma-pid-step.toml (PID tuned at ζ = 1, ω = 40 rad/s, K_i = bound/10, J_eff's mean
/// over 1000 configurations, seed 1 — `servolab tune`'s defaults) carries, per tuned joint, the
/// same `inertia_range` as `servolab tune` gives for that joint: the same function over the
/// same sample. At J_eff = mean (the design's own J_eff) the PD poles are the design's; a
/// bare `[plant]` (J_eff constant) and given gains have none; the run's report has the table.
#[test]
fn run_summary_has_tunes_inertia_range_per_tuned_joint() {
    use servolab::report::run::{report as run_report, run_json};
    use servolab::scenario::parse_scenario;
    use servolab::sim::Simulator;
    use servolab::study::summarize;
    let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios");
    let text =
        std::fs::read_to_string(dir.join("puma-pid-step.toml")).unwrap().replace("duration = 2.0 ", "duration = 0.01 ");
    let s = parse_scenario(&text, &dir).unwrap();
    let out = Simulator::new(&s).run();
    let rows = summarize(&s, &out);
    let v = run_json(&s.name, &s, &out, &rows);
    let mut req = JointDesignRequest::for_joint(&s.model, 1, 40.0).unwrap();
    req.options.zeta = 1.0;
    req.options.ki_margin = 10.0;
    let d = design_joint(&req).unwrap();
    let tuned = report::tune::inertia_range_json(d.joint.as_ref().unwrap(), &d.design);
    let range = &v["joints"][1]["inertia_range"];
    assert_eq!(range.as_array().map(Vec::len), Some(3), "{range}");
    for (a, b) in range.as_array().unwrap().iter().zip(tuned.as_array().unwrap()) {
        assert_eq!(a["at"], b["at"]);
        assert_eq!(a["j_eff"], b["j_eff"]);
        for l in ["pd", "pid"] {
            assert_eq!(a[l]["stable"], b[l]["stable"]);
            let (pa, pb) = (a[l]["poles"].as_array().unwrap(), b[l]["poles"].as_array().unwrap());
            assert_eq!(pa.len(), pb.len());
            for (x, y) in pa.iter().zip(pb) {
                for i in 0..2 {
                    let (x, y) = (x[i].as_f64().unwrap(), y[i].as_f64().unwrap());
                    assert!((x - y).abs() <= 1e-9 * y.abs().max(1.0), "{l} pole {x} vs tune's {y}");
                }
            }
        }
    }
    let design = s.controller.designs[1].as_ref().unwrap();
    let mean = &range[1];
    assert_eq!(mean["at"], "mean");
    // the mean of J_m + d_kk/N² against J_m + (mean d_kk)/N²: the same number to rounding
    let (jm, jd) = (mean["j_eff"].as_f64().unwrap(), design.plant.inertia);
    assert!((jm - jd).abs() <= 1e-12 * jd, "designed at the mean: {jm} vs {jd}");
    for (p, q) in mean["pd"]["poles"].as_array().unwrap().iter().zip(&design.pd.poles) {
        assert!(
            (p[0].as_f64().unwrap() - q.re).abs() <= 1e-9 * q.norm()
                && (p[1].as_f64().unwrap() - q.im).abs() <= 1e-9 * q.norm()
        );
    }
    let html = run_report(&s, &out, &rows, Vec::new()).render();
    assert!(html.contains("Joint 2: the PID gains across J_eff"), "the report's table");

    // a bare plant: J_eff = J everywhere, no range
    let plant = parse_scenario(
        "[plant]\ninertia = 1.0\ndamping = 1.0\ngain = 1.0\n[simulation]\nduration = 0.01\n\
         [controller]\ntype = \"pd\"\n[controller.tune]\nomega = 10.0\nzeta = 0.7\n[reference]\ntarget = [1.0]\n",
        &dir,
    )
    .unwrap();
    let out = Simulator::new(&plant).run();
    let v = run_json(&plant.name, &plant, &out, &summarize(&plant, &out));
    assert!(v["joints"][0]["inertia_range"].is_null(), "{}", v["joints"][0]);
}
