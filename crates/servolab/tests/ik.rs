//! Inverse kinematics on seeded random 6- and 7-joint chains with joint limits, and on the
//! Puma 560 and the UR5: targets made by forward kinematics of random configurations
//! within the limits, from random seeds. Every answer is checked by an independent forward
//! pass: `reached` must mean "within tolerance", and the reported errors must be the true
//! ones.
//!
//! Run with `--nocapture` to see success rates and times per solve.

mod common;

use common::Rng;
use servolab::ik::{explain_miss, solve_ik, IkMiss, IkMissKind, IkOptions, IkSolution, IkTarget};
use servolab::kinematics::forward_kinematics;
use servolab::model::{FrameKind, JointSpec, Limits, ModelBuilder};
use servolab::spatial::{rot_rpy, rot_x, Mat3, Transform, Vec3};
use servolab::{Data, Model};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::time::{Duration, Instant};

/// Counts this thread's allocations (the tests run in parallel threads).
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations `f` makes on this thread.
fn allocations<T>(f: impl FnOnce() -> T) -> (usize, T) {
    let before = ALLOCATIONS.with(|n| n.get());
    let out = f();
    (ALLOCATIONS.with(|n| n.get()) - before, out)
}

/// Tolerance the tests hold a `reached` answer to, by an independent forward pass [m, rad].
const ACCEPT: f64 = 1e-9;

/// A random serial arm of `n` joints in the pattern of `common::random_model` (random axes
/// and placements), with random limits (about one joint in ten unbounded), ~15 % prismatic,
/// and a tool frame at a random placement on the last body.
fn random_arm(seed: u64, n: usize) -> Model {
    let mut rng = Rng::new(seed);
    let mut b = ModelBuilder::new(&format!("arm{seed}"));
    let mut last = None;
    for i in 0..n {
        let axis = common::random_axis(&mut rng);
        let placement = Transform::new(rng.rotation(), rng.vec3(-0.4, 0.4));
        let name = format!("j{i}");
        let mut spec = if rng.uniform() < 0.15 {
            let mut s = JointSpec::prismatic(&name, last, placement, axis);
            s.limits = Limits { lower: rng.range(-0.4, -0.05), upper: rng.range(0.05, 0.4), ..Limits::unlimited() };
            s
        } else {
            let mut s = JointSpec::revolute(&name, last, placement, axis);
            if rng.uniform() < 0.1 {
                s.continuous = true;
            } else {
                s.limits = Limits { lower: rng.range(-3.0, -0.8), upper: rng.range(0.8, 3.0), ..Limits::unlimited() };
            }
            s
        };
        spec.limits.velocity = 3.0;
        let body = b.add_joint(spec).unwrap();
        b.add_inertia(Some(body), Transform::identity(), rng.inertia());
        last = Some(body);
    }
    b.add_frame("tool", last, Transform::new(rng.rotation(), rng.vec3(-0.2, 0.2)), FrameKind::Tool, 0.0);
    b.build().unwrap()
}

/// Standard DH, T_i = Rz(θ_i) Tz(d_i) Tx(a_i) Rx(α_i), as builder joints: joint i rotates
/// about z of frame i − 1, and Tz(d_i) Tx(a_i) Rx(α_i) places joint i + 1 (or the tool).
fn dh_arm(name: &str, rows: &[(f64, f64, f64, f64, f64)]) -> Model {
    let mut b = ModelBuilder::new(name);
    let mut last = None;
    let mut placement = Transform::identity();
    for (i, &(d, a, alpha, lo, hi)) in rows.iter().enumerate() {
        let mut spec = JointSpec::revolute(&format!("j{}", i + 1), last, placement, Vec3::z());
        spec.limits = Limits { lower: lo, upper: hi, ..Limits::unlimited() };
        last = Some(b.add_joint(spec).unwrap());
        placement = Transform::new(rot_x(alpha), Vec3::new(a, 0.0, d));
    }
    b.add_frame("tool", last, placement, FrameKind::Tool, 0.0);
    b.build().unwrap()
}

/// Puma 560, standard DH and joint limits from docs/puma560.md (Corke's
/// Robotics Toolbox `Puma560.py`; limits from Wang & Chen 1991).
fn puma560() -> Model {
    let deg = PI / 180.0;
    dh_arm(
        "puma560",
        &[
            (0.67183, 0.0, FRAC_PI_2, -160.0 * deg, 160.0 * deg),
            (0.0, 0.4318, 0.0, -45.0 * deg, 225.0 * deg),
            (0.15005, 0.0203, -FRAC_PI_2, -225.0 * deg, 45.0 * deg),
            (0.4318, 0.0, FRAC_PI_2, -110.0 * deg, 170.0 * deg),
            (0.0, 0.0, -FRAC_PI_2, -100.0 * deg, 100.0 * deg),
            (0.0, 0.0, 0.0, -266.0 * deg, 266.0 * deg),
        ],
    )
}

/// One UR5 joint: name, origin xyz [m], origin rpy [rad], axis, symmetric limit [rad].
type UrdfJoint = (&'static str, [f64; 3], [f64; 3], Vec3, f64);

/// UR5, joint origins, axes and limits from examples/urdf/ur5_robot.urdf
/// (example-robot-data), tool at `ee_link`; the file's 1.57079632679, 3.14159265359 and
/// 6.28318530718 are written as π/2, π and 2π.
fn ur5() -> Model {
    let mut b = ModelBuilder::new("ur5");
    let joints: [UrdfJoint; 6] = [
        ("shoulder_pan_joint", [0.0, 0.0, 0.089159], [0.0, 0.0, 0.0], Vec3::z(), TAU),
        ("shoulder_lift_joint", [0.0, 0.13585, 0.0], [0.0, FRAC_PI_2, 0.0], Vec3::y(), TAU),
        ("elbow_joint", [0.0, -0.1197, 0.425], [0.0, 0.0, 0.0], Vec3::y(), PI),
        ("wrist_1_joint", [0.0, 0.0, 0.39225], [0.0, FRAC_PI_2, 0.0], Vec3::y(), TAU),
        ("wrist_2_joint", [0.0, 0.093, 0.0], [0.0, 0.0, 0.0], Vec3::z(), TAU),
        ("wrist_3_joint", [0.0, 0.0, 0.09465], [0.0, 0.0, 0.0], Vec3::y(), TAU),
    ];
    let mut last = None;
    for (name, xyz, rpy, axis, limit) in joints {
        let mut spec = JointSpec::revolute(name, last, Transform::from_xyz_rpy(xyz, rpy), axis);
        spec.limits = Limits { lower: -limit, upper: limit, ..Limits::unlimited() };
        last = Some(b.add_joint(spec).unwrap());
    }
    b.add_frame(
        "ee_link",
        last,
        Transform::from_xyz_rpy([0.0, 0.0823, 0.0], [0.0, 0.0, FRAC_PI_2]),
        FrameKind::Tool,
        0.0,
    );
    b.build().unwrap()
}

/// A configuration uniform within the limits (unbounded joints in [−π, π]).
fn random_q(model: &Model, rng: &mut Rng) -> Vec<f64> {
    model
        .joints()
        .iter()
        .map(|j| if j.limits.is_bounded() { rng.range(j.limits.lower, j.limits.upper) } else { rng.range(-PI, PI) })
        .collect()
}

/// Sum of the link offsets and prismatic travels from the base to `frame`: no point the
/// frame reaches is farther than this from the world origin [m].
fn sum_of_link_lengths(model: &Model, frame: usize) -> f64 {
    let f = &model.frames()[frame];
    let mut len = f.placement.trans.norm();
    let mut body = f.body;
    let mut data = Data::new(model);
    let q0 = vec![0.0; model.nv()];
    forward_kinematics(model, &mut data, &q0);
    while let Some(i) = body {
        let parent = model.parent(i);
        // the link offset: the distance between the body origins at q = 0 (no travel)
        let from = parent.map_or(Vec3::zeros(), |p| data.body_pose[p].trans);
        len += (data.body_pose[i].trans - from).norm();
        let j = model.joint(i);
        if j.kind == servolab::model::JointKind::Prismatic {
            len += j.limits.lower.abs().max(j.limits.upper.abs());
        }
        body = parent;
    }
    len
}

/// The errors of `q` for `target` by an independent forward pass: |Δp| and the rotation
/// angle θ of M = R_tᵀ R from sin θ = ‖vee(M − Mᵀ)‖ / 2 and cos θ = (tr M − 1) / 2 (atan2 is
/// accurate at every angle, unlike acos of the trace).
fn true_errors(model: &Model, frame: usize, target: &IkTarget, q: &[f64]) -> (f64, f64) {
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, q);
    let pose = data.frame_pose[frame];
    let dp = (target.position - pose.trans).norm();
    let angle = target.orientation.map_or(0.0, |rt| {
        let m = rt.transpose() * pose.rot;
        let a = m - m.transpose();
        let sin = 0.5 * Vec3::new(a[(2, 1)], a[(0, 2)], a[(1, 0)]).norm();
        let cos = 0.5 * (m.trace() - 1.0);
        sin.atan2(cos)
    });
    (dp, angle)
}

/// The checks every answer must pass: q within the limits, the reported errors equal to
/// the true ones, and `reached` exactly when they are within tolerance.
fn check_solution(model: &Model, frame: usize, target: &IkTarget, sol: &IkSolution, opts: &IkOptions) {
    assert_eq!(sol.q.len(), model.nv());
    for (i, (&q, j)) in sol.q.iter().zip(model.joints()).enumerate() {
        assert!(q.is_finite() && q >= j.limits.lower && q <= j.limits.upper, "q[{i}] = {q} outside the limits");
    }
    let (dp, angle) = true_errors(model, frame, target, &sol.q);
    assert!((dp - sol.position_error).abs() <= 1e-12 * (1.0 + dp), "position error {} vs {dp}", sol.position_error);
    assert!((angle - sol.orientation_error).abs() <= 1e-12, "orientation error {} vs {angle}", sol.orientation_error);
    let within = sol.position_error <= opts.position_tolerance && sol.orientation_error <= opts.orientation_tolerance;
    assert_eq!(sol.reached, within, "reached = {} with errors {dp:e} m, {angle:e} rad", sol.reached);
    if sol.reached {
        assert!(dp <= ACCEPT && angle <= ACCEPT, "reached but {dp:e} m, {angle:e} rad");
    }
}

struct Stats {
    solves: usize,
    reached: usize,
    times: Vec<Duration>,
    /// Iterations of each solve (over all its starts).
    iterations: Vec<usize>,
}

impl Stats {
    fn new() -> Self {
        Self { solves: 0, reached: 0, times: Vec::new(), iterations: Vec::new() }
    }
    fn rate(&self) -> f64 {
        self.reached as f64 / self.solves as f64
    }
    fn add(&mut self, sol: &IkSolution, time: Duration) {
        self.solves += 1;
        self.reached += sol.reached as usize;
        self.iterations.push(sol.iterations);
        self.times.push(time);
    }
    fn report(&mut self, what: &str) {
        self.times.sort();
        self.iterations.sort();
        let median = self.times[self.times.len() / 2];
        let p99 = self.times[(self.times.len() * 99) / 100];
        let total = self.times.iter().sum::<Duration>();
        let mean = total / self.times.len() as u32;
        eprintln!(
            "{what}: {}/{} reached ({:.1} %), per solve median {:.1} µs, mean {:.1} µs, p99 {:.1} µs, max {:.1} µs, total {:.1} ms; iterations median {}, mean {:.1}, max {}",
            self.reached,
            self.solves,
            100.0 * self.rate(),
            median.as_secs_f64() * 1e6,
            mean.as_secs_f64() * 1e6,
            p99.as_secs_f64() * 1e6,
            self.times.last().unwrap().as_secs_f64() * 1e6,
            total.as_secs_f64() * 1e3,
            self.iterations[self.iterations.len() / 2],
            self.iterations.iter().sum::<usize>() as f64 / self.solves as f64,
            self.iterations.last().unwrap(),
        );
    }
}

/// Solves `count` reachable targets (FK of random q within limits) from random seeds.
fn reachable_targets(model: &Model, frame: usize, count: usize, seed: u64, pose: bool, stats: &mut Stats) {
    let mut rng = Rng::new(seed);
    let mut data = Data::new(model);
    for k in 0..count {
        let q_true = random_q(model, &mut rng);
        forward_kinematics(model, &mut data, &q_true);
        let p = data.frame_pose[frame];
        let target = if pose { IkTarget::pose(&p) } else { IkTarget::position(p.trans) };
        let seed_q = random_q(model, &mut rng);
        let opts = IkOptions { seed: seed ^ k as u64, ..IkOptions::default() };
        let t0 = Instant::now();
        let sol = solve_ik(model, &mut data, frame, &target, &seed_q, &opts).unwrap();
        stats.add(&sol, t0.elapsed());
        check_solution(model, frame, &target, &sol, &opts);
        if !pose {
            assert_eq!(sol.orientation_error, 0.0);
        }
        if !sol.reached {
            eprintln!(
                "  {}: not reached from seed {seed_q:?} (target q {q_true:?}): {:e} m, {:e} rad",
                model.name(),
                sol.position_error,
                sol.orientation_error
            );
        }
    }
}

#[test]
fn pose_targets_on_random_6_and_7_joint_arms() {
    for n in [6, 7] {
        let mut stats = Stats::new();
        for m in 0..10u64 {
            let model = random_arm(1000 * n as u64 + m, n);
            reachable_targets(&model, 0, 20, 77 + m, true, &mut stats);
        }
        stats.report(&format!("random {n}-joint arms, pose targets"));
        assert!(stats.rate() >= 0.99, "only {:.1} % reached", 100.0 * stats.rate());
    }
}

#[test]
fn position_targets_on_random_6_and_7_joint_arms() {
    for n in [6, 7] {
        let mut stats = Stats::new();
        for m in 0..10u64 {
            let model = random_arm(2000 * n as u64 + m, n);
            reachable_targets(&model, 0, 20, 91 + m, false, &mut stats);
        }
        stats.report(&format!("random {n}-joint arms, position targets"));
        assert!(stats.rate() >= 0.99, "only {:.1} % reached", 100.0 * stats.rate());
    }
}

#[test]
fn pose_targets_on_puma560_and_ur5() {
    for (model, seed) in [(puma560(), 5), (ur5(), 6)] {
        let mut stats = Stats::new();
        reachable_targets(&model, 0, 200, seed, true, &mut stats);
        stats.report(&format!("{}, pose targets", model.name()));
        assert!(stats.rate() >= 0.99, "{}: only {:.1} % reached", model.name(), 100.0 * stats.rate());
    }
}

/// The library's own models, as the lead runs them: `builtin:puma560` (its default tool
/// frame) and the example UR5 URDF (frame `ee_link`), each with the name to report.
fn library_models() -> Vec<(&'static str, Model, usize)> {
    let puma = servolab::model::builtin::load("puma560").unwrap();
    let urdf = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf/ur5_robot.urdf"));
    let ur5 = servolab::model::urdf::load_urdf(&urdf, &Default::default()).unwrap();
    let ee = ur5.frame_index("ee_link").unwrap();
    let tool = puma.default_tool_frame();
    vec![("builtin:puma560", puma, tool), ("ur5_robot.urdf", ur5, ee)]
}

/// The acceptance runs on the library models: 1,000 seeded random reachable targets each
/// (forward kinematics of a random q within the limits, from a random seed within the
/// limits), ≥ 99 % reached to 1e-9 m and 1e-9 rad by the independent check, every answer
/// within the limits.
fn library_model_targets(pose: bool, seeds: [u64; 2]) {
    for ((name, model, frame), seed) in library_models().into_iter().zip(seeds) {
        let mut stats = Stats::new();
        reachable_targets(&model, frame, 1000, seed, pose, &mut stats);
        stats.report(&format!("{name}, {} targets", if pose { "pose" } else { "position" }));
        assert!(stats.rate() >= 0.99, "{name}: only {:.1} % reached", 100.0 * stats.rate());
    }
}

#[test]
fn pose_targets_on_the_library_models() {
    library_model_targets(true, [15, 16]);
}

#[test]
fn position_targets_on_the_library_models() {
    library_model_targets(false, [17, 18]);
}

/// Targets at singular configurations (Puma wrist: q5 = 0; UR5 wrist: q5 = 0; UR5
/// stretched elbow: q3 = 0) and orientation targets half a turn away from the seed's.
#[test]
fn singular_targets_and_wrist_flips() {
    let mut rng = Rng::new(31);
    for (model, joint) in [(puma560(), 4), (ur5(), 4), (ur5(), 2)] {
        let mut data = Data::new(&model);
        let mut stats = Stats::new();
        for k in 0..50 {
            let mut q_true = random_q(&model, &mut rng);
            q_true[joint] = 0.0;
            forward_kinematics(&model, &mut data, &q_true);
            let target = IkTarget::pose(&data.frame_pose[0]);
            // seed: the target configuration with its last joint turned by ≈ π (a flip)
            let mut seed_q = if k % 2 == 0 { q_true.clone() } else { random_q(&model, &mut rng) };
            let last = model.nv() - 1;
            let lim = model.joint(last).limits;
            seed_q[last] = if seed_q[last] + PI <= lim.upper { seed_q[last] + PI } else { seed_q[last] - PI };
            let opts = IkOptions { seed: k, ..IkOptions::default() };
            let t0 = Instant::now();
            let sol = solve_ik(&model, &mut data, 0, &target, &seed_q, &opts).unwrap();
            stats.add(&sol, t0.elapsed());
            check_solution(&model, 0, &target, &sol, &opts);
        }
        stats.report(&format!("{}, singular targets (q{} = 0)", model.name(), joint + 1));
        assert!(stats.rate() >= 0.98, "{}: only {:.1} % reached", model.name(), 100.0 * stats.rate());
    }
}

/// The Puma 560's joint 3 alone sets the distance r from the shoulder (joint 2's origin, on
/// joint 1's axis) to the wrist centre (joint 5's origin, where the last three axes meet):
/// with standard DH, r² = a2² + a3² + d3² + d4² + 2 a2 (a3 cos q3 − d4 sin q3), whatever the
/// other joints. Over joint 3's range [−225°, 45°] r has a minimum, so folded wrist centres
/// closer than that — joint 3 beyond +45° by 5° to 90° — cannot be reached within the limits,
/// at any position of joints 1, 2, 4–6: a proof of unreachability that needs no search.
struct PumaElbow {
    /// r²(q3) = a + b cos q3 + c sin q3 [m²], fitted from three forward passes.
    a: f64,
    b: f64,
    c: f64,
    /// The smallest r² over joint 3's range [m²].
    r2_min: f64,
}

impl PumaElbow {
    /// Shoulder and wrist centre: the world origins of bodies 1 and 4 (joints 2 and 5).
    fn r2(model: &Model, data: &mut Data, q: &[f64]) -> f64 {
        forward_kinematics(model, data, q);
        (data.body_pose[4].trans - data.body_pose[1].trans).norm_squared()
    }

    fn new(model: &Model, rng: &mut Rng) -> Self {
        let mut data = Data::new(model);
        let mut q = vec![0.0; 6];
        let r2_at = |q3: f64, q: &mut Vec<f64>, data: &mut Data| {
            q[2] = q3;
            Self::r2(model, data, q)
        };
        let (f0, f1, f2) =
            (r2_at(0.0, &mut q, &mut data), r2_at(FRAC_PI_2, &mut q, &mut data), r2_at(PI, &mut q, &mut data));
        let (a, b) = (0.5 * (f0 + f2), 0.5 * (f0 - f2));
        let c = f1 - a;
        let e = Self { a, b, c, r2_min: 0.0 };
        // the model behaves as the formula says: r² depends on q3 alone, the wrist centre is
        // the tool frame's origin
        for _ in 0..200 {
            let q = random_q(model, rng);
            let r2 = Self::r2(model, &mut data, &q);
            assert!((r2 - e.at(q[2])).abs() < 1e-12, "r² {r2} vs {}", e.at(q[2]));
            assert!((data.frame_pose[model.default_tool_frame()].trans - data.body_pose[4].trans).norm() < 1e-15);
        }
        // the minimum over the range: at an end or where d(r²)/dq3 = −b sin + c cos = 0
        let lim = model.joint(2).limits;
        let mut r2_min = e.at(lim.lower).min(e.at(lim.upper));
        let crit = c.atan2(b);
        for k in -3..=3 {
            let x = crit + k as f64 * PI;
            if x > lim.lower && x < lim.upper {
                r2_min = r2_min.min(e.at(x));
            }
        }
        Self { r2_min, ..e }
    }

    fn at(&self, q3: f64) -> f64 {
        self.a + self.b * q3.cos() + self.c * q3.sin()
    }
}

/// Out-of-reach targets: random directions at 1.05–3 × the sum of the link lengths from
/// the world origin (a bound no configuration exceeds), as positions and as poses.
fn out_of_reach_targets(model: &Model, frame: usize, count: usize, rng: &mut Rng) -> Vec<IkTarget> {
    let reach = sum_of_link_lengths(model, frame);
    let mut targets = Vec::new();
    for _ in 0..count {
        let p = rng.unit() * rng.range(1.05, 3.0) * reach;
        targets.push(IkTarget::position(p));
        targets.push(IkTarget { position: p, orientation: Some(rng.rotation()) });
    }
    targets
}

/// Solves an unreachable `target` and explains the miss; checks the answer and returns the
/// diagnosis.
fn refuse(model: &Model, frame: usize, target: &IkTarget, seed: u64, rng: &mut Rng) -> IkMiss {
    let mut data = Data::new(model);
    let opts = IkOptions { seed, ..IkOptions::default() };
    let sol = solve_ik(model, &mut data, frame, target, &random_q(model, rng), &opts).unwrap();
    check_solution(model, frame, target, &sol, &opts);
    assert!(!sol.reached, "{}: an unreachable target was reached: {sol:?}", model.name());
    let miss = explain_miss(model, &mut data, frame, target, &sol, &opts).unwrap();
    assert_eq!((miss.position_error, miss.orientation_error), (sol.position_error, sol.orientation_error));
    miss
}

#[test]
fn unreachable_targets_are_never_reached() {
    let mut rng = Rng::new(404);
    for (k, model) in
        [random_arm(11, 6), random_arm(12, 7), random_arm(13, 6), puma560(), ur5()].into_iter().enumerate()
    {
        let reach = sum_of_link_lengths(&model, 0);
        let mut data = Data::new(&model);
        // the closest of many random configurations: an upper bound on the distance
        let samples: Vec<Vec3> = (0..4000)
            .map(|_| {
                forward_kinematics(&model, &mut data, &random_q(&model, &mut rng));
                data.frame_pose[0].trans
            })
            .collect();
        for t in 0..5 {
            let p = rng.unit() * 10.0 * reach;
            let target = IkTarget::position(p);
            let seed_q = random_q(&model, &mut rng);
            let opts = IkOptions { seed: t, ..IkOptions::default() };
            let sol = solve_ik(&model, &mut data, 0, &target, &seed_q, &opts).unwrap();
            check_solution(&model, 0, &target, &sol, &opts);
            assert!(!sol.reached);
            let lower = p.norm() - reach;
            let sampled = samples.iter().map(|s| (p - s).norm()).fold(f64::INFINITY, f64::min);
            assert!(
                sol.position_error >= lower - 1e-9 && sol.position_error <= sampled + 1e-9,
                "model {k}: position error {} outside [{lower}, {sampled}] (distance from the workspace)",
                sol.position_error
            );

            // the same point with an orientation: still never reached, same residual order
            let pose = IkTarget { position: p, orientation: Some(rot_rpy(0.3, -0.2, 1.0)) };
            let sol = solve_ik(&model, &mut data, 0, &pose, &seed_q, &opts).unwrap();
            check_solution(&model, 0, &pose, &sol, &opts);
            assert!(!sol.reached && sol.position_error >= lower - 1e-9);
        }
    }

    // the library models: out of reach (a), and blocked by the limits alone (b)
    for (name, model, frame) in library_models() {
        let t0 = Instant::now();
        let mut tried = 0;
        for (t, target) in out_of_reach_targets(&model, frame, 100, &mut rng).iter().enumerate() {
            let miss = refuse(&model, frame, target, t as u64, &mut rng);
            let IkMissKind::OutOfReach { distance, .. } = miss.kind else {
                panic!("{name}: {target:?} is out of reach, not {miss}");
            };
            // a lower bound on the distance to the workspace, the residual an upper one
            assert!(distance > 0.0 && distance <= miss.position_error + 1e-9, "{name}: {miss}");
            tried += 1;
        }
        let out_of_reach = tried;
        if name == "builtin:puma560" {
            // (b) joint 3 at 50°–135°: the wrist centre closer to the shoulder than the limits allow
            let elbow = PumaElbow::new(&model, &mut rng);
            let lim = model.joint(2).limits;
            let mut data = Data::new(&model);
            let mut candidates = 0;
            while tried < out_of_reach + 200 {
                candidates += 1;
                let mut q = random_q(&model, &mut rng);
                q[2] = rng.range(lim.upper, lim.upper + FRAC_PI_2);
                let r = elbow.at(q[2]).sqrt();
                if r > elbow.r2_min.sqrt() - 1e-3 {
                    continue; // not proven unreachable: skipped
                }
                forward_kinematics(&model, &mut data, &q);
                let pose = data.frame_pose[frame];
                for target in [IkTarget::pose(&pose), IkTarget::position(pose.trans)] {
                    let miss = refuse(&model, frame, &target, tried as u64, &mut rng);
                    let IkMissKind::BlockedByLimits { joints } = &miss.kind else {
                        panic!("{name}: q3 = {} is blocked by its limit, not {miss}", q[2]);
                    };
                    let j3 = joints.iter().find(|b| b.joint == 2).unwrap_or_else(|| panic!("{name}: {miss}"));
                    // the q3 it needs gives the target's shoulder–wrist distance
                    assert!((elbow.at(j3.needed).sqrt() - r).abs() < 1e-8, "{name}: {miss}");
                    assert!(miss.to_string().contains("joint 'joint3' would need"), "{miss}");
                    tried += 1;
                }
            }
            eprintln!(
                "{name}: {} of {candidates} limit-blocked candidates proven unreachable",
                (tried - out_of_reach) / 2
            );
        } else {
            // (b) the UR5's limits span full turns (±2π, the elbow ±π): a joint beyond one is
            // the same pose one turn back, so no target is blocked by the limits alone
            let mut data = Data::new(&model);
            for t in 0..20 {
                let mut q = random_q(&model, &mut rng);
                let i = rng.below(6);
                let lim = model.joint(i).limits;
                q[i] =
                    if rng.uniform() < 0.5 { lim.upper + rng.range(0.0, 1.0) } else { lim.lower - rng.range(0.0, 1.0) };
                forward_kinematics(&model, &mut data, &q);
                let target = IkTarget::pose(&data.frame_pose[frame]);
                let opts = IkOptions { seed: t, ..IkOptions::default() };
                let sol = solve_ik(&model, &mut data, frame, &target, &random_q(&model, &mut rng), &opts).unwrap();
                check_solution(&model, frame, &target, &sol, &opts);
                assert!(sol.reached, "{name}: joint {i} at {} is reachable one turn back", q[i]);
            }
        }
        eprintln!(
            "{name}: {tried} unreachable targets, all refused and explained, in {:.2} s",
            t0.elapsed().as_secs_f64()
        );
        assert!(tried >= 200);
    }
}

/// A planar arm of two 1 m links, axes z, with limits that block both ends of the elbow's
/// travel: joint 1 in [−2, 2], joint 2 in [0.5, 2.5] rad, so the tool reaches radii
/// √(2 + 2 cos q2) from 0.632 m to 1.937 m.
fn limited_planar2() -> Model {
    let mut b = ModelBuilder::new("planar2-limited");
    let mut spec = JointSpec::revolute("j1", None, Transform::identity(), Vec3::z());
    spec.limits = Limits { lower: -2.0, upper: 2.0, ..Limits::unlimited() };
    let l1 = b.add_joint(spec).unwrap();
    let mut spec = JointSpec::revolute("j2", Some(l1), Transform::new(Mat3::identity(), Vec3::x()), Vec3::z());
    spec.limits = Limits { lower: 0.5, upper: 2.5, ..Limits::unlimited() };
    let l2 = b.add_joint(spec).unwrap();
    b.add_frame("tool", Some(l2), Transform::new(Mat3::identity(), Vec3::x()), FrameKind::Tool, 0.0);
    b.build().unwrap()
}

/// Solves `target` from `q_seed` and explains the miss.
fn diagnose(model: &Model, frame: usize, target: &IkTarget, q_seed: &[f64], opts: &IkOptions) -> IkMiss {
    let mut data = Data::new(model);
    let sol = solve_ik(model, &mut data, frame, target, q_seed, opts).unwrap();
    assert!(!sol.reached, "{target:?} reached");
    explain_miss(model, &mut data, frame, target, &sol, opts).unwrap()
}

#[test]
fn misses_are_explained_on_a_planar_arm() {
    let model = limited_planar2();
    let opts = IkOptions::default();
    let seed = [0.0, 1.0];
    let flat = |r: f64| IkTarget::position(Vec3::new(r, 0.0, 0.0));

    // out of reach: 0.5 m beyond the 2 m the links stretch to, around the base joint
    let miss = diagnose(&model, 0, &flat(2.5), &seed, &opts);
    let IkMissKind::OutOfReach { distance, reach, center, ref joint } = miss.kind else { panic!("{miss}") };
    assert!((distance - 0.5).abs() < 1e-9 && (reach - 2.0).abs() < 1e-9 && center.norm() < 1e-9, "{miss}");
    assert_eq!(joint.as_deref(), Some("j1"));
    let text = miss.to_string();
    assert!(text.starts_with("the target is 0.500 m beyond the reach of frame 'tool'"), "{text}");
    assert!(text.contains("stays within 2.000 m") && text.contains("'j1'"), "{text}");

    // blocked by the elbow's lower limit: r = 1.99 m needs |q2| = acos((r² − 2) / 2) < 0.5
    let miss = diagnose(&model, 0, &flat(1.99), &seed, &opts);
    let need = ((1.99f64 * 1.99 - 2.0) / 2.0).acos();
    let IkMissKind::BlockedByLimits { ref joints } = miss.kind else { panic!("{miss}") };
    assert_eq!(joints.len(), 1, "{miss}");
    assert!(joints[0].joint == 1 && joints[0].limit == 0.5 && (joints[0].needed - need).abs() < 1e-8, "{miss}");
    let text = miss.to_string();
    assert_eq!(text, format!("reachable only outside the joint limits: joint 'j2' would need {need:.3} rad, beyond its lower limit 0.500 rad"));

    // blocked by the elbow's upper limit: r = 0.3 m needs |q2| = 2.84 > 2.5
    let miss = diagnose(&model, 0, &flat(0.3), &seed, &opts);
    let need = ((0.09f64 - 2.0) / 2.0).acos();
    let IkMissKind::BlockedByLimits { ref joints } = miss.kind else { panic!("{miss}") };
    assert!(joints.iter().any(|b| b.joint == 1 && b.limit == 2.5 && (b.needed - need).abs() < 1e-8), "{miss}");
    assert!(miss.to_string().contains("joint 'j2' would need 2.840 rad, beyond its upper limit 2.500 rad"), "{miss}");

    // a reachable position with an orientation out of the plane: the orientation blocks it
    let tilted = IkTarget { position: Vec3::new(1.5, 0.0, 0.0), orientation: Some(rot_x(0.3)) };
    let miss = diagnose(&model, 0, &tilted, &seed, &opts);
    assert_eq!(miss.kind, IkMissKind::Orientation, "{miss}");
    assert!(miss.to_string().contains("reaches the position within the joint limits, but not with this orientation"));

    // a blocked position with that orientation: neither explanation holds alone
    let both = IkTarget { position: Vec3::new(0.3, 0.0, 0.0), orientation: Some(rot_x(0.3)) };
    let miss = diagnose(&model, 0, &both, &seed, &opts);
    assert_eq!(miss.kind, IkMissKind::NotFound, "{miss}");
    let text = miss.to_string();
    assert!(text.starts_with("no configuration within the joint limits was found that reaches it: the best misses by"));
    assert!(text.ends_with(" rad"), "{text}");

    // a solve that gave up at once on a reachable target: the wider search finds it
    let none = IkOptions { max_iterations: 0, restarts: 0, ..IkOptions::default() };
    let miss = diagnose(&model, 0, &flat(1.2), &seed, &none);
    let IkMissKind::Found { ref q } = miss.kind else { panic!("{miss}") };
    let (dp, _) = true_errors(&model, 0, &flat(1.2), q);
    let inside = q.iter().zip(model.joints()).all(|(&x, j)| x >= j.limits.lower && x <= j.limits.upper);
    assert!(dp <= ACCEPT && inside, "{miss}");
    assert!(miss.to_string().starts_with("the solve missed a reachable target: a wider search reached it"));

    // nothing to explain when the solution is within tolerance
    let mut data = Data::new(&model);
    let sol = solve_ik(&model, &mut data, 0, &flat(1.2), &seed, &opts).unwrap();
    let e = explain_miss(&model, &mut data, 0, &flat(1.2), &sol, &opts).unwrap_err().to_string();
    assert!(e.contains("nothing to explain"), "{e}");
}

#[test]
fn misses_are_explained_on_the_puma560() {
    let model = servolab::model::builtin::load("puma560").unwrap();
    let frame = model.default_tool_frame();
    let mut rng = Rng::new(57);
    let opts = IkOptions::default();
    let mut data = Data::new(&model);

    // the reach ball is valid (no sampled configuration leaves it) and tight (the arm
    // stretched comes within 1 % of its surface)
    let target = IkTarget::position(Vec3::new(2.0, 0.0, 1.0));
    let miss = diagnose(&model, frame, &target, &[0.0; 6], &opts);
    let IkMissKind::OutOfReach { distance, reach, center, .. } = miss.kind else { panic!("{miss}") };
    let mut farthest = 0.0f64;
    for _ in 0..20_000 {
        forward_kinematics(&model, &mut data, &random_q(&model, &mut rng));
        farthest = farthest.max((data.frame_pose[frame].trans - center).norm());
    }
    assert!(farthest <= reach && farthest >= 0.99 * reach, "sampled {farthest} vs reach {reach}");
    assert!((distance - ((target.position - center).norm() - reach)).abs() < 1e-12);
    let text = miss.to_string();
    assert!(text.contains("beyond the reach of frame 'link6'") && text.contains("'joint1'"), "{text}");

    // joint 3 at 1.6 rad (92°), beyond its upper limit 45°: proven unreachable (PumaElbow)
    let elbow = PumaElbow::new(&model, &mut rng);
    let mut q = random_q(&model, &mut rng);
    q[2] = 1.6;
    assert!(elbow.at(1.6).sqrt() < elbow.r2_min.sqrt() - 1e-3);
    forward_kinematics(&model, &mut data, &q);
    let target = IkTarget::pose(&data.frame_pose[frame]);
    let miss = diagnose(&model, frame, &target, &random_q(&model, &mut rng), &opts);
    let IkMissKind::BlockedByLimits { ref joints } = miss.kind else { panic!("{miss}") };
    let j3 = joints.iter().find(|b| b.joint == 2).unwrap_or_else(|| panic!("{miss}"));
    let lim = model.joint(2).limits;
    assert!(j3.limit == lim.upper || j3.limit == lim.lower, "{miss}");
    let text = miss.to_string();
    assert!(
        text.starts_with("reachable only outside the joint limits: ") && text.contains("joint 'joint3' would need")
    );
}

/// A 3-joint arm cannot reach a general pose: no answer may claim it, and the best
/// residual is reported.
#[test]
fn underactuated_pose_targets_report_the_residual() {
    let model = random_arm(5, 3);
    let mut rng = Rng::new(8);
    let mut data = Data::new(&model);
    for t in 0..20 {
        let q = random_q(&model, &mut rng);
        forward_kinematics(&model, &mut data, &q);
        let p = data.frame_pose[0];
        let target = IkTarget { position: p.trans, orientation: Some(rng.rotation()) };
        let opts = IkOptions { seed: t, ..IkOptions::default() };
        let sol = solve_ik(&model, &mut data, 0, &target, &random_q(&model, &mut rng), &opts).unwrap();
        check_solution(&model, 0, &target, &sol, &opts);
        assert!(!sol.reached && sol.position_error + sol.orientation_error > 1e-6);
    }
}

#[test]
fn same_seed_same_answer() {
    let model = random_arm(21, 7);
    let mut rng = Rng::new(3);
    let mut data = Data::new(&model);
    forward_kinematics(&model, &mut data, &random_q(&model, &mut rng));
    let target = IkTarget::pose(&data.frame_pose[0]);
    let seed_q = random_q(&model, &mut rng);
    let opts = IkOptions { seed: 9, ..IkOptions::default() };
    let a = solve_ik(&model, &mut data, 0, &target, &seed_q, &opts).unwrap();
    let b = solve_ik(&model, &mut Data::new(&model), 0, &target, &seed_q, &opts).unwrap();
    assert_eq!(a, b);
    // with no iterations the seed comes back with its own residual
    let opts = IkOptions { max_iterations: 0, restarts: 0, ..opts };
    let c = solve_ik(&model, &mut data, 0, &target, &seed_q, &opts).unwrap();
    assert_eq!(c.q, seed_q);
    check_solution(&model, 0, &target, &c, &opts);
}

/// Buffers are allocated once per call: a solve of many iterations and restarts allocates
/// exactly as often as one of none.
#[test]
fn allocations_do_not_grow_with_iterations() {
    let model = random_arm(4, 7);
    let mut data = Data::new(&model);
    let seed_q = vec![0.0; model.nv()];
    // unreachable, so that every restart runs
    let target = IkTarget { position: Vec3::new(50.0, 0.0, 0.0), orientation: Some(Mat3::identity()) };
    let none = IkOptions { max_iterations: 0, restarts: 0, ..IkOptions::default() };
    let (few, a) = allocations(|| solve_ik(&model, &mut data, 0, &target, &seed_q, &none).unwrap());
    let (many, b) = allocations(|| solve_ik(&model, &mut data, 0, &target, &seed_q, &IkOptions::default()).unwrap());
    assert!(a.iterations == 0 && b.iterations > 100, "{} {}", a.iterations, b.iterations);
    assert!(few > 0, "the counter must see the call's buffers");
    assert_eq!(few, many, "{} iterations allocated {many} times, none {few} times", b.iterations);
}

#[test]
fn bad_inputs_are_errors_that_name_the_problem() {
    let model = random_arm(1, 6);
    let mut data = Data::new(&model);
    let q = vec![0.0; 6];
    let ok = IkTarget::position(Vec3::new(0.1, 0.2, 0.3));
    let opts = IkOptions::default();
    let err = |frame: usize, target: &IkTarget, q: &[f64], opts: &IkOptions, data: &mut Data| {
        solve_ik(&model, data, frame, target, q, opts).unwrap_err().to_string()
    };

    let e = err(0, &ok, &q[..5], &opts, &mut data);
    assert!(e.contains("q_seed") && e.contains("expected 6, got 5"), "{e}");
    let e = err(3, &ok, &q, &opts, &mut data);
    assert!(e.contains("frame") && e.contains("index 3") && e.contains("1 frame(s)"), "{e}");
    let e = err(0, &IkTarget::position(Vec3::new(0.0, f64::NAN, 0.0)), &q, &opts, &mut data);
    assert!(e.contains("target.position") && e.contains("finite"), "{e}");
    let mut bad_rot = Mat3::identity();
    bad_rot[(1, 2)] = f64::INFINITY;
    let e = err(0, &IkTarget { orientation: Some(bad_rot), ..ok }, &q, &opts, &mut data);
    assert!(e.contains("target.orientation") && e.contains("finite"), "{e}");
    let e = err(0, &IkTarget { orientation: Some(Mat3::identity() * 2.0), ..ok }, &q, &opts, &mut data);
    assert!(e.contains("target.orientation") && e.contains("rotation"), "{e}");
    let e = err(0, &IkTarget { orientation: Some(-Mat3::identity()), ..ok }, &q, &opts, &mut data);
    assert!(e.contains("target.orientation") && e.contains("det"), "{e}");

    let mut q_nan = q.clone();
    q_nan[2] = f64::NAN;
    let e = err(0, &ok, &q_nan, &opts, &mut data);
    assert!(e.contains("q_seed[2]") && e.contains("'j2'") && e.contains("finite"), "{e}");
    let mut q_out = q.clone();
    let j = model.joints().iter().position(|j| j.limits.is_bounded()).unwrap();
    q_out[j] = model.joint(j).limits.upper + 0.1;
    let e = err(0, &ok, &q_out, &opts, &mut data);
    assert!(e.contains(&format!("q_seed[{j}]")) && e.contains(&format!("'j{j}'")) && e.contains("outside"), "{e}");

    let e = err(0, &ok, &q, &IkOptions { position_tolerance: -1.0, ..IkOptions::default() }, &mut data);
    assert!(e.contains("position_tolerance"), "{e}");
    let e = err(0, &ok, &q, &IkOptions { orientation_tolerance: f64::NAN, ..IkOptions::default() }, &mut data);
    assert!(e.contains("orientation_tolerance"), "{e}");
    let other = random_arm(2, 4);
    let e = err(0, &ok, &q, &opts, &mut Data::new(&other));
    assert!(e.contains("data") && e.contains("another model"), "{e}");
}
