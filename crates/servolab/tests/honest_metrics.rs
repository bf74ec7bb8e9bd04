//! Step metrics of simulated runs against the commanded step, and how each joint ended up
//! (issue 14, point 3): a load switched on later does not move the "final value", a limit
//! cycle past the Routh bound reads `oscillating`, a failed run has no metrics.

use servolab::scenario::{load_scenario, parse_scenario};
use servolab::sim::Simulator;
use servolab::study::{summarize, JointStatus};
use std::path::{Path, PathBuf};

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios")
}

#[test]
fn single_joint_overshoot_is_the_steps_not_the_loads() {
    // single-joint.toml: PD at ζ = 0.7 on an exact linear plant; the load comes on at 0.5 s.
    // The step's overshoot is 100 exp(−πζ/√(1 − ζ²)) = 4.599 % (second-order step response);
    // measured against the last sample (which the load moves by e_ss) it read 7.36 %.
    let s = load_scenario(&examples().join("single-joint.toml")).unwrap();
    let out = Simulator::new(&s).run();
    let r = &summarize(&s, &out)[0];
    let want = 100.0 * (-std::f64::consts::PI * 0.7 / (1.0f64 - 0.49).sqrt()).exp();
    let os = r.overshoot.unwrap();
    assert!((os - want).abs() < 0.05, "overshoot {os} %, the step's {want} %");
    assert_eq!(r.status, JointStatus::Settled);
    // rise 10–90 %: the same step's, ω t_r ≈ 2.12 for ζ = 0.7 (found on the closed form below)
    let rise = r.rise_time.unwrap();
    let tr = second_order_rise(0.7, 30.0);
    assert!((rise - tr).abs() < 0.02 * tr, "rise {rise} vs {tr}");
    // settled before the load: the step's settling time lies inside the window
    assert!(r.settling_time.unwrap() < 0.5);
    // e_ss after the load: r D/(K K_p), as predicted
    assert!((r.ess_simulated - r.ess_predicted).abs() < 0.01 * r.ess_predicted.abs());
}

/// The 10–90 % rise time of y = 1 − e^{−ζωt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t), by bisection.
fn second_order_rise(zeta: f64, w: f64) -> f64 {
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let y =
        |t: f64| 1.0 - (-zeta * w * t).exp() * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin());
    let cross = |level: f64| {
        let (mut lo, mut hi) = (0.0, std::f64::consts::PI / wd); // y rises monotonically to its peak
        for _ in 0..100 {
            let mid = 0.5 * (lo + hi);
            if y(mid) < level {
                lo = mid
            } else {
                hi = mid
            }
        }
        lo
    };
    cross(0.9) - cross(0.1)
}

fn puma_ki(margin: &str) -> servolab::scenario::Scenario {
    let text = std::fs::read_to_string(examples().join("puma-ki-sweep.toml")).unwrap();
    let text = text.replace("ki_margin = 10.0", &format!("ki_margin = {margin}"));
    parse_scenario(&text, &examples()).unwrap()
}

#[test]
fn the_ki_family_past_the_routh_bound_oscillates() {
    // puma-ki-sweep.toml: K_i = bound / ki_margin; past the bound (ki_margin < 1) the PID
    // loop is unstable and the 40 V limit holds its oscillation in a limit cycle
    for (margin, want) in
        [("0.5", JointStatus::Oscillating), ("0.8", JointStatus::Oscillating), ("10.0", JointStatus::Settled)]
    {
        let s = puma_ki(margin);
        let out = Simulator::new(&s).run();
        assert!(out.failure.is_none());
        let rows = summarize(&s, &out);
        let r = &rows[1];
        assert_eq!(r.status, want, "ki_margin {margin}: joint 2 {:?}", r);
        if want != JointStatus::Settled {
            assert!(r.settling_time.is_none() && r.ess_simulated.is_nan(), "nothing invented: {r:?}");
            assert!(r.ess_predicted.is_nan() && r.linear_stable == Some(false));
        } else {
            // PID stuck by static friction ~1e-4 rad off target: inside the 2 % band of 0.05 rad
            assert!(r.ess_simulated.abs() < 0.02 * 0.05, "{r:?}");
            assert!(r.settling_time.is_some());
        }
    }
}

/// One joint about the vertical with a motor that has no voltage limit (so nothing bounds
/// an unstable loop).
const UNLIMITED: &str = "convention = \"standard\"\n[[links]]\na = 0.5\nalpha = 0.0\nd = 0.0\ntheta = 0.0\nmass = 2.0\n\
    com = [-0.25, 0.0, 0.0]\ninertia = [0.01, 0.05, 0.05]\n[links.drive]\nrotor_inertia = 2e-4\nviscous_friction = 8e-4\n\
    gear_ratio = 50.0\ntorque_constant = 0.2\nresistance = 2.0\n";

#[test]
fn a_failed_run_prints_no_metrics() {
    // K_d = −1: B + K K_d < 0, Ω = J s² + (B + K K_d) s + K K_p has its poles in the right
    // half-plane, and without a voltage limit the joint runs off until the run stops
    let dir = std::env::temp_dir().join(format!("servolab-honest-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("one.toml"), UNLIMITED).unwrap();
    let text =
        "model = \"one.toml\"\n[simulation]\nduration = 10.0\n[controller]\ntype = \"pd\"\nkp = 1.0\nkd = -1.0\n\
                [reference]\ntarget = 0.1\n";
    let s = parse_scenario(text, &dir).unwrap();
    let out = Simulator::new(&s).run();
    assert!(out.failure.is_some(), "the run should fail");
    let r = &summarize(&s, &out)[0];
    assert_eq!(r.status, JointStatus::Failed);
    assert!(r.overshoot.is_none() && r.rise_time.is_none() && r.settling_time.is_none());
    assert!(r.ess_simulated.is_nan() && r.ess_predicted.is_nan());
    let table = servolab::report::run::summary_text(std::slice::from_ref(r));
    let row = table.lines().nth(1).unwrap();
    assert!(row.contains("failed"), "{row}");
    // the overshoot, rise and settling cells are '-'
    assert!(row.split_whitespace().filter(|c| *c == "-").count() >= 5, "{row}");
    let json = servolab::report::run::run_json(&s.name, &s, &out, std::slice::from_ref(r));
    let j = &json["joints"][0];
    assert_eq!(j["status"], "failed");
    for key in ["overshoot", "rise_time", "settling_time", "ess_simulated", "ess_predicted"] {
        assert!(j[key].is_null(), "{key}: {}", j[key]);
    }
}
