//! The workspace study of the coupled loop against the independent-joint design
//! (`study::couple`): its spread is ordered and seeded, its worst poses are the least damped,
//! and along the gear ratio the Puma's loop approaches the design.

use servolab::model::{self, LoadOptions};
use servolab::study::couple::{couple, linearize_scenario, CoupleOptions, Spread};

fn puma() -> servolab::Model {
    model::load("builtin:puma560", &LoadOptions::default()).unwrap()
}

#[test]
fn the_spread_is_ordered_seeded_and_names_the_least_damped_poses() {
    let m = puma();
    let mut o = CoupleOptions::new(25.0);
    o.zeta = 0.7;
    o.samples = 30;
    o.gear_ratios = vec![107.815];
    let a = couple(&m, &o).unwrap();
    let b = couple(&m, &o).unwrap();
    assert_eq!(a, b, "the same seed gives the same study");
    o.seed = 2;
    assert_ne!(couple(&m, &o).unwrap().poses, a.poses);
    for s in [a.damping, a.shift, a.relative_shift] {
        assert!(s.min <= s.median && s.median <= s.max, "{s:?}");
    }
    // the least damped pose is the spread's minimum, and they come least first
    let worst: Vec<f64> = a.least_damped.iter().map(|&i| a.poses[i].min_damping_ratio).collect();
    assert_eq!(worst[0], a.damping.min);
    assert!(worst.windows(2).all(|w| w[0] <= w[1]));
    assert_eq!(a.unstable, a.poses.iter().filter(|p| !p.stable).count());
    // every pose within the joint limits
    for p in &a.poses {
        for (q, j) in p.q.iter().zip(m.joints()) {
            assert!(*q >= j.limits.lower && *q <= j.limits.upper);
        }
    }
}

#[test]
fn the_median_of_a_spread() {
    // (1, 2, 3, 10): the two middle values' mean
    let s = Spread::of(&[10.0, 1.0, 3.0, 2.0]);
    assert_eq!((s.min, s.median, s.max), (1.0, 2.5, 10.0));
    assert_eq!(Spread::of(&[3.0, 1.0, 2.0]).median, 2.0);
}

#[test]
fn along_the_gear_ratio_the_puma_approaches_the_design() {
    let mut o = CoupleOptions::new(20.0);
    o.zeta = 0.7;
    o.samples = 1;
    o.gear_ratios = vec![1.0, 10.0, 100.0, 400.0];
    o.at = Some(vec![0.0, std::f64::consts::FRAC_PI_4, -std::f64::consts::PI, 0.0, std::f64::consts::FRAC_PI_4, 0.0]);
    let s = couple(&puma(), &o).unwrap();
    let shifts: Vec<f64> = s.gear.iter().map(|g| g.max_relative_pole_shift).collect();
    assert!(shifts.windows(2).all(|w| w[1] < w[0]), "{shifts:?}");
    let last = &s.gear[3];
    assert!((last.pose.min_damping_ratio - 0.7).abs() < 0.05, "{:?}", last.pose);
    assert_eq!(last.independent_poles.len(), 12);
    assert_eq!(last.eigenvalues.len(), 12);
}

#[test]
fn bad_options_name_the_option() {
    let m = puma();
    let mut o = CoupleOptions::new(f64::NAN);
    assert_eq!(couple(&m, &o).unwrap_err().item, "omega");
    o.omega = 10.0;
    o.gear_ratios = vec![-1.0];
    assert_eq!(couple(&m, &o).unwrap_err().item, "gear_ratios");
    o.gear_ratios = vec![10.0];
    o.at = Some(vec![0.0; 2]);
    assert_eq!(couple(&m, &o).unwrap_err().item, "at");
}

#[test]
fn a_scenario_is_linearized_at_its_initial_pose_unless_told() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios/puma-pd-step.toml");
    let s = servolab::scenario::load_scenario(&path).unwrap();
    let cl = linearize_scenario(&s, None).unwrap();
    assert_eq!(&cl.linear.x0[..6], &s.initial_q[..]);
    assert!(cl.stable);
    let e = linearize_scenario(&s, Some(&[0.0; 3])).unwrap_err();
    assert_eq!(e.item, "at");
}
