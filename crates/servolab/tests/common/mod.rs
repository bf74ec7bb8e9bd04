//! Test helpers: a small seeded RNG and random kinematic trees.
#![allow(dead_code)]

pub mod dh;
pub mod pinocchio;

use servolab::model::{JointSpec, Limits, ModelBuilder};
use servolab::spatial::{Inertia, Mat3, Transform, Vec3};
use servolab::Model;

/// The library's seeded SplitMix64 with test conveniences.
pub struct Rng(servolab::rng::SplitMix64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(servolab::rng::SplitMix64::new(seed))
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }
    pub fn vec3(&mut self, lo: f64, hi: f64) -> Vec3 {
        Vec3::new(self.range(lo, hi), self.range(lo, hi), self.range(lo, hi))
    }
    pub fn unit(&mut self) -> Vec3 {
        loop {
            let v = self.vec3(-1.0, 1.0);
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
    pub fn vector(&mut self, n: usize, lo: f64, hi: f64) -> Vec<f64> {
        (0..n).map(|_| self.range(lo, hi)).collect()
    }
    pub fn rotation(&mut self) -> Mat3 {
        let r = self.vec3(-3.2, 3.2);
        servolab::spatial::rot_rpy(r.x, r.y, r.z)
    }
    /// A physically valid inertia: principal moments obeying the triangle inequality, rotated.
    pub fn inertia(&mut self) -> Inertia {
        let m = self.range(0.1, 5.0);
        let a = self.range(0.01, 0.5);
        let b = self.range(0.01, 0.5);
        let c = self.range((a - b).abs() + 1e-3, a + b);
        let r = self.rotation();
        let i = r * Mat3::from_diagonal(&Vec3::new(a, b, c)) * r.transpose();
        Inertia::from_com(m, self.vec3(-0.3, 0.3), i)
    }
}

/// A random joint axis: one of z, −y, x, or an arbitrary (not unit) direction.
pub fn random_axis(rng: &mut Rng) -> Vec3 {
    match rng.below(4) {
        0 => Vec3::z(),
        1 => -Vec3::y(),
        2 => Vec3::x(),
        _ => rng.unit() * rng.range(0.5, 2.0),
    }
}

/// The builder of [`random_model`] (so callers can add frames), its generator, and the
/// index of the last joint.
pub fn random_builder(seed: u64, n: usize, branchy: bool) -> (ModelBuilder, Rng, usize) {
    let mut rng = Rng::new(seed);
    let mut b = ModelBuilder::new(&format!("random{seed}"));
    b.gravity(Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), -9.81));
    let mut last = 0;
    for i in 0..n {
        let parent = if i == 0 {
            None
        } else if branchy {
            Some(rng.below(i))
        } else {
            Some(i - 1)
        };
        let axis = random_axis(&mut rng);
        let placement = Transform::new(rng.rotation(), rng.vec3(-0.4, 0.4));
        let name = format!("j{i}");
        let mut spec = if rng.uniform() < 0.2 {
            JointSpec::prismatic(&name, parent, placement, axis)
        } else {
            JointSpec::revolute(&name, parent, placement, axis)
        };
        spec.limits = Limits { lower: -2.0, upper: 2.0, velocity: 3.0, effort: 100.0 };
        last = b.add_joint(spec).unwrap();
        let y = rng.inertia();
        let at = Transform::new(rng.rotation(), rng.vec3(-0.2, 0.2));
        b.add_inertia(Some(last), at, y);
    }
    (b, rng, last)
}

/// A random tree of `n` joints: random axes (some coordinate axes, some arbitrary),
/// random placements, random inertias, ~20 % prismatic; `branchy` attaches joints to
/// random earlier bodies instead of making a chain.
pub fn random_model(seed: u64, n: usize, branchy: bool) -> Model {
    random_builder(seed, n, branchy).0.build().unwrap()
}

/// Max |a − b| over two slices, relative to max(1, |b|) elementwise.
pub fn max_rel_err(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter().zip(b).map(|(x, y)| (x - y).abs() / y.abs().max(1.0)).fold(0.0, f64::max)
}
