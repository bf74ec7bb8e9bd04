//! Recursive Newton–Euler algorithm: inverse dynamics τ = D q̈ + C q̇ + g.

use super::lanes::{add, apply_inertia, col3, scale, sub, v3, Real, Sv, Xf};
use super::{check_len, drive_friction};
use crate::model::{JointKind, Model, NO_PARENT};
use crate::spatial::{Force, Mat3, Motion, Transform, Vec3};
use crate::Data;

/// Solves D(q) q̈ + C(q, q̇) q̇ + g(q) = τ for τ (rigid body only: no drives, no joint
/// friction). `q`, `qd`, `qdd`: len `model.nv()`. Result in `data.tau`. Allocation-free.
pub fn rnea<'a>(model: &Model, data: &'a mut Data, q: &[f64], qd: &[f64], qdd: &[f64]) -> &'a [f64] {
    check_len(model, "qdd", qdd);
    rnea_impl(model, data, q, qd, Some(qdd))
}

/// τ of [`rnea`] plus the drives' share: N² J_m q̈ + N² B_m q̇ + |N| T_c± per joint
/// (docs/theory.md §2). Joints without a drive get the rigid-body τ. Allocation-free.
pub fn rnea_with_drives<'a>(model: &Model, data: &'a mut Data, q: &[f64], qd: &[f64], qdd: &[f64]) -> &'a [f64] {
    rnea(model, data, q, qd, qdd);
    for i in 0..model.nv() {
        data.tau[i] += model.armature[i] * qdd[i] + drive_friction(model, i, qd[i]);
    }
    data.tau.as_slice()
}

/// The bias torques C(q, q̇) q̇ + g(q) = rnea(q, q̇, 0). Result in `data.tau`. Allocation-free.
pub fn nonlinear_effects<'a>(model: &Model, data: &'a mut Data, q: &[f64], qd: &[f64]) -> &'a [f64] {
    rnea_impl(model, data, q, qd, None)
}

/// RNEA with q̈ = `qdd`, or q̈ = 0 for `None`, on one state.
fn rnea_impl<'a>(model: &Model, data: &'a mut Data, q: &[f64], qd: &[f64], qdd: Option<&[f64]>) -> &'a [f64] {
    check_len(model, "q", q);
    check_len(model, "qd", qd);
    match qdd {
        Some(qdd) => rnea_kernel(model, data, |i| q[i], |i| qd[i], |i| qdd[i]),
        None => rnea_kernel(model, data, |i| q[i], |i| qd[i], |_| 0.0),
    }
    data.tau.as_slice()
}

/// Where [`rnea_kernel`] keeps each body's velocity, acceleration, force and pose, and
/// puts τ: a [`Data`] for one state, [`super::batch`]'s lanes for four.
pub(crate) trait RneaScratch<T> {
    /// Body i's velocity and acceleration, as [`RneaScratch::set_body`] left them.
    fn motion(&self, i: usize) -> (Sv<T>, Sv<T>);
    /// Body i's velocity `v`, acceleration `a`, force `f` and pose `x` in its parent.
    fn set_body(&mut self, i: usize, v: Sv<T>, a: Sv<T>, f: Sv<T>, x: Xf<T>);
    /// Body i's force and pose.
    fn force_and_pose(&self, i: usize) -> (Sv<T>, Xf<T>);
    /// Adds `f` to body i's force.
    fn add_force(&mut self, i: usize, f: Sv<T>);
    /// τ_i.
    fn set_tau(&mut self, i: usize, tau: T);
}

/// The RNEA in body coordinates (Featherstone, Table 5.1; Pinocchio's `rnea`), once for
/// `f64` and [`F64x4`](super::lanes::F64x4) (README, Speed): each body's joint axis is its z
/// axis, so S q̇ and S q̈ are one number each, v × S q̇ two products, and τ_i one component of
/// f_i. `q(i)`, `qd(i)`, `qdd(i)`: joint i's state. In the operations and order of the
/// `nalgebra` form it was first written in (the batch test holds both to the bit).
#[inline(always)]
pub(crate) fn rnea_kernel<T: Real>(
    model: &Model,
    out: &mut impl RneaScratch<T>,
    q: impl Fn(usize) -> T,
    qd: impl Fn(usize) -> T,
    qdd: impl Fn(usize) -> T,
) {
    let n = model.nv();
    let zero = T::splat(0.0);
    let a0 = Sv { ang: [zero; 3], lin: v3::<T>(&-model.gravity) };
    // forward: (q, q̇, q̈) => body velocity, acceleration and the force each body needs,
    // each in its own frame
    for i in 0..n {
        let x = joint_transform_of(model, i, q(i));
        let p = model.parents[i];
        let (mut v, mut a) = if p == NO_PARENT {
            (Sv::zero(), x.inv_act_motion(&a0))
        } else {
            let (vp, ap) = out.motion(p);
            (x.inv_act_motion(&vp), x.inv_act_motion(&ap))
        };
        let (qdi, qddi) = (qd(i), qdd(i));
        match model.kinds[i] {
            JointKind::Revolute => {
                // S = (e_z, 0): v × S q̇ = q̇ (ω × e_z, v × e_z)
                v.ang[2] = v.ang[2] + qdi;
                a.ang = add(a.ang, [qdi * v.ang[1], -qdi * v.ang[0], qddi]);
                a.lin = add(a.lin, [qdi * v.lin[1], -qdi * v.lin[0], zero]);
            }
            JointKind::Prismatic => {
                // S = (0, e_z): v × S q̇ = q̇ (0, ω × e_z)
                v.lin[2] = v.lin[2] + qdi;
                a.lin = add(a.lin, [qdi * v.ang[1], -qdi * v.ang[0], qddi]);
            }
        }
        let y = &model.inertias[i];
        let f = apply_inertia(y, &a).plus(&v.cross_force(&apply_inertia(y, &v)));
        out.set_body(i, v, a, f, x);
    }
    // backward: body forces => joint torques, carried to the parent's frame
    for i in (0..n).rev() {
        let (fi, x) = out.force_and_pose(i);
        out.set_tau(
            i,
            match model.kinds[i] {
                JointKind::Revolute => fi.ang[2],
                JointKind::Prismatic => fi.lin[2],
            },
        );
        let p = model.parents[i];
        if p != NO_PARENT {
            out.add_force(p, x.act_force(&fi));
        }
    }
}

/// [`super::joint_transform`] in the kernel's numbers: X = P · Rz(q) mixes the first two
/// columns of P's rotation; a prismatic joint moves along P's third column.
#[inline(always)]
pub(crate) fn joint_transform_of<T: Real>(model: &Model, i: usize, qi: T) -> Xf<T> {
    let x = &model.placements[i];
    let (c0, c1, c2) = (col3::<T>(&x.rot, 0), col3::<T>(&x.rot, 1), col3::<T>(&x.rot, 2));
    let trans = v3::<T>(&x.trans);
    match model.kinds[i] {
        JointKind::Revolute => {
            let (s, c) = qi.sin_cos();
            Xf { cols: [add(scale(c0, c), scale(c1, s)), sub(scale(c1, c), scale(c0, s)), c2], trans }
        }
        JointKind::Prismatic => Xf { cols: [c0, c1, c2], trans: add(trans, scale(c2, qi)) },
    }
}

/// A body's spatial vector as the kernel's.
#[inline(always)]
fn sv(ang: &Vec3, lin: &Vec3) -> Sv<f64> {
    Sv { ang: [ang.x, ang.y, ang.z], lin: [lin.x, lin.y, lin.z] }
}

impl RneaScratch<f64> for Data {
    #[inline(always)]
    fn motion(&self, i: usize) -> (Sv<f64>, Sv<f64>) {
        let (v, a) = (&self.v_body[i], &self.a_body[i]);
        (sv(&v.ang, &v.lin), sv(&a.ang, &a.lin))
    }
    #[inline(always)]
    fn set_body(&mut self, i: usize, v: Sv<f64>, a: Sv<f64>, f: Sv<f64>, x: Xf<f64>) {
        let m = |s: Sv<f64>| Motion { ang: s.ang.into(), lin: s.lin.into() };
        self.v_body[i] = m(v);
        self.a_body[i] = m(a);
        self.f[i] = Force { ang: f.ang.into(), lin: f.lin.into() };
        self.local_pose[i] = Transform {
            rot: Mat3::from_columns(&[x.cols[0].into(), x.cols[1].into(), x.cols[2].into()]),
            trans: x.trans.into(),
        };
    }
    #[inline(always)]
    fn force_and_pose(&self, i: usize) -> (Sv<f64>, Xf<f64>) {
        let (f, x) = (&self.f[i], &self.local_pose[i]);
        let cols = [col3(&x.rot, 0), col3(&x.rot, 1), col3(&x.rot, 2)];
        (sv(&f.ang, &f.lin), Xf { cols, trans: [x.trans.x, x.trans.y, x.trans.z] })
    }
    #[inline(always)]
    fn add_force(&mut self, i: usize, f: Sv<f64>) {
        self.f[i] += Force { ang: f.ang.into(), lin: f.lin.into() };
    }
    #[inline(always)]
    fn set_tau(&mut self, i: usize, tau: f64) {
        self.tau[i] = tau;
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::super::{base_acceleration, joint_transform};
    use super::*;
    use crate::model::{JointSpec, ModelBuilder};
    use crate::rng::SplitMix64;
    use crate::spatial::{rot_rpy, Inertia};

    /// S_jᵀ f for a force f in joint j's body frame (S = e_z, angular or linear).
    fn axis_component(model: &Model, j: usize, f: &Force) -> f64 {
        match model.kinds[j] {
            JointKind::Revolute => f.ang.z,
            JointKind::Prismatic => f.lin.z,
        }
    }

    /// The RNEA as it was written on `nalgebra`'s types before [`rnea_kernel`] (the same
    /// steps; `nalgebra`'s own order of operations in every product).
    fn rnea_nalgebra(model: &Model, data: &mut Data, q: &[f64], qd: &[f64], qdd: &[f64]) -> Vec<f64> {
        let a0 = base_acceleration(model);
        for i in 0..model.nv() {
            let x = joint_transform(model, i, q[i]);
            let p = model.parents[i];
            let (mut v, mut a) = if p == NO_PARENT {
                (Motion::zero(), x.inv_act_motion(&a0))
            } else {
                (x.inv_act_motion(&data.v_body[p]), x.inv_act_motion(&data.a_body[p]))
            };
            let (qdi, qddi) = (qd[i], qdd[i]);
            match model.kinds[i] {
                JointKind::Revolute => {
                    v.ang.z += qdi;
                    a.ang += Vec3::new(qdi * v.ang.y, -qdi * v.ang.x, qddi);
                    a.lin += Vec3::new(qdi * v.lin.y, -qdi * v.lin.x, 0.0);
                }
                JointKind::Prismatic => {
                    v.lin.z += qdi;
                    a.lin += Vec3::new(qdi * v.ang.y, -qdi * v.ang.x, qddi);
                }
            }
            let y = &model.inertias[i];
            data.f[i] = y.apply(&a) + v.cross_force(&y.apply(&v));
            data.v_body[i] = v;
            data.a_body[i] = a;
            data.local_pose[i] = x;
        }
        for i in (0..model.nv()).rev() {
            let fi = data.f[i];
            data.tau[i] = axis_component(model, i, &fi);
            let p = model.parents[i];
            if p != NO_PARENT {
                let fp = data.local_pose[i].act_force(&fi);
                data.f[p] += fp;
            }
        }
        data.tau.as_slice().to_vec()
    }

    /// A random tree of `n` joints, a fifth of them prismatic, arbitrary axes and placements.
    pub(crate) fn random_tree(rng: &mut SplitMix64, n: usize) -> Model {
        let mut b = ModelBuilder::new("tree");
        b.gravity(Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), -9.81));
        let mut r3 = |lo: f64, hi: f64| Vec3::new(rng.range(lo, hi), rng.range(lo, hi), rng.range(lo, hi));
        let mut specs = Vec::new();
        for i in 0..n {
            let placement = Transform::new(rot_rpy(r3(-3.0, 3.0).x, r3(-3.0, 3.0).y, r3(-3.0, 3.0).z), r3(-0.4, 0.4));
            let axis = r3(-1.0, 1.0) + Vec3::new(0.0, 0.0, 2.0);
            let (com, prismatic) = (r3(-0.2, 0.2), r3(0.0, 1.0).x < 0.2);
            specs.push((placement, axis, com, prismatic, r3(0.0, 1.0)));
            let _ = i;
        }
        for (i, (placement, axis, com, prismatic, u)) in specs.into_iter().enumerate() {
            let parent = if i == 0 { None } else { Some((u.y * i as f64) as usize) };
            let name = format!("j{i}");
            let spec = if prismatic {
                JointSpec::prismatic(&name, parent, placement, axis)
            } else {
                JointSpec::revolute(&name, parent, placement, axis)
            };
            let j = b.add_joint(spec).unwrap();
            let tensor = Mat3::from_diagonal(&Vec3::new(0.3, 0.25, 0.2 + 0.1 * u.z));
            b.add_inertia(Some(j), Transform::identity(), Inertia::from_com(1.0 + u.x, com, tensor));
        }
        b.build().unwrap()
    }

    /// The generic kernel's `f64` instance gives today's single call bit for bit what the
    /// `nalgebra` form gave, on random trees and states (angles past ±2²⁰ and quadrant
    /// boundaries included), so making it generic changed no result.
    #[test]
    fn the_kernel_is_the_nalgebra_rnea_to_the_bit() {
        let mut rng = SplitMix64::new(15);
        for n in [1, 2, 3, 6, 7, 12] {
            let model = random_tree(&mut rng, n);
            let mut data = Data::new(&model);
            for k in 0..200 {
                let scale = [1.0, 4.0, 100.0, 3e6][k % 4];
                let mut q: Vec<f64> = (0..n).map(|_| rng.range(-scale, scale)).collect();
                if k % 7 == 0 {
                    q[0] = std::f64::consts::FRAC_PI_4 * (k % 5) as f64;
                }
                let qd: Vec<f64> = (0..n).map(|_| rng.range(-5.0, 5.0)).collect();
                let qdd: Vec<f64> = (0..n).map(|_| rng.range(-20.0, 20.0)).collect();
                let want = rnea_nalgebra(&model, &mut data, &q, &qd, &qdd);
                let got = rnea(&model, &mut data, &q, &qd, &qdd);
                let bits = |x: &[f64]| x.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(got), bits(&want), "n = {n}, q = {q:?}");
            }
        }
    }
}
