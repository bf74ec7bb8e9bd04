//! Gravity torques g(q) = ∂PE/∂q.

use super::check_len;
use super::lanes::{add, col3, cross, dot, mat_vec, scale, v3, Real, Sv, Xf, V3};
use super::rnea::joint_transform_of;
use crate::model::{JointKind, Model, NO_PARENT};
use crate::spatial::{Mat3, Motion, Transform};
use crate::Data;

/// Computes g(q), the joint torques that hold the robot still against gravity.
/// `q`: len `model.nv()`. Result in `data.gravity`. Allocation-free.
pub fn gravity<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a [f64] {
    check_len(model, "q", q);
    gravity_kernel(model, data, |i| q[i]);
    data.gravity.as_slice()
}

/// Where [`gravity_kernel`] keeps each body's world pose, joint axis and composite (m, m c),
/// and puts g: a [`Data`] for one state, [`super::batch`]'s lanes for four.
pub(crate) trait GravityScratch<T> {
    /// Body i's world pose.
    fn pose(&self, i: usize) -> Xf<T>;
    /// Body i's world pose and its joint's motion subspace S_i in world coordinates.
    fn set_pose(&mut self, i: usize, pose: Xf<T>, s: Sv<T>);
    /// S_i.
    fn axis(&self, i: usize) -> Sv<T>;
    /// The composite mass and first moment (m, h) of body i('s subtree, once the backward
    /// pass reached it).
    fn composite(&self, i: usize) -> (T, V3<T>);
    fn set_composite(&mut self, i: usize, m: T, h: V3<T>);
    /// g_i.
    fn set_gravity(&mut self, i: usize, g: T);
}

/// g(q) in world coordinates, once for `f64` and [`F64x4`](super::lanes::F64x4): only mass
/// and first moment matter, so the composite (m, m c) of each subtree is carried to the
/// root. In the operations and order of the `nalgebra` form it was first written in.
#[inline(always)]
pub(crate) fn gravity_kernel<T: Real>(model: &Model, out: &mut impl GravityScratch<T>, q: impl Fn(usize) -> T) {
    let n = model.nv();
    for i in 0..n {
        let local = joint_transform_of(model, i, q(i));
        let p = model.parents[i];
        let pose = if p == NO_PARENT { local } else { out.pose(p).compose(&local) };
        let axis = pose.cols[2];
        let s = match model.kinds[i] {
            JointKind::Revolute => Sv { ang: axis, lin: cross(pose.trans, axis) },
            JointKind::Prismatic => Sv { ang: [T::splat(0.0); 3], lin: axis },
        };
        out.set_pose(i, pose, s);
        let y = &model.inertias[i];
        let h = add(mat_vec(&pose.cols, v3(&y.h)), scale(pose.trans, T::splat(y.mass)));
        out.set_composite(i, T::splat(y.mass), h);
    }
    let g = v3::<T>(&model.gravity);
    for i in (0..n).rev() {
        let (m, h) = out.composite(i);
        // the force of the base acceleration −g on the subtree: (h × (−g), −m g)
        let (f_ang, f_lin) = (cross(g, h), scale(g, -m));
        let s = out.axis(i);
        out.set_gravity(i, dot(s.ang, f_ang) + dot(s.lin, f_lin));
        let p = model.parents[i];
        if p != NO_PARENT {
            let (mp, hp) = out.composite(p);
            out.set_composite(p, mp + m, add(hp, h));
        }
    }
}

impl GravityScratch<f64> for Data {
    #[inline(always)]
    fn pose(&self, i: usize) -> Xf<f64> {
        let x = &self.body_pose[i];
        Xf { cols: [col3(&x.rot, 0), col3(&x.rot, 1), col3(&x.rot, 2)], trans: [x.trans.x, x.trans.y, x.trans.z] }
    }
    #[inline(always)]
    fn set_pose(&mut self, i: usize, x: Xf<f64>, s: Sv<f64>) {
        let rot = Mat3::from_columns(&[x.cols[0].into(), x.cols[1].into(), x.cols[2].into()]);
        self.body_pose[i] = Transform { rot, trans: x.trans.into() };
        self.s[i] = Motion { ang: s.ang.into(), lin: s.lin.into() };
    }
    #[inline(always)]
    fn axis(&self, i: usize) -> Sv<f64> {
        let s = &self.s[i];
        Sv { ang: [s.ang.x, s.ang.y, s.ang.z], lin: [s.lin.x, s.lin.y, s.lin.z] }
    }
    #[inline(always)]
    fn composite(&self, i: usize) -> (f64, V3<f64>) {
        let y = &self.ycrb[i];
        (y.mass, [y.h.x, y.h.y, y.h.z])
    }
    #[inline(always)]
    fn set_composite(&mut self, i: usize, m: f64, h: V3<f64>) {
        self.ycrb[i].mass = m;
        self.ycrb[i].h = h.into();
    }
    #[inline(always)]
    fn set_gravity(&mut self, i: usize, g: f64) {
        self.gravity[i] = g;
    }
}

#[cfg(test)]
mod tests {
    use super::super::body_pose_and_axis;
    use super::super::rnea::tests::random_tree;
    use super::*;
    use crate::rng::SplitMix64;
    use crate::spatial::Force;

    /// g(q) as it was written on `nalgebra`'s types before [`gravity_kernel`].
    fn gravity_nalgebra(model: &Model, data: &mut Data, q: &[f64]) -> Vec<f64> {
        for i in 0..model.nv() {
            body_pose_and_axis(model, data, i, q[i]);
            let y = &model.inertias[i];
            let x = &data.body_pose[i];
            data.ycrb[i].mass = y.mass;
            data.ycrb[i].h = x.rot * y.h + y.mass * x.trans;
        }
        let g = model.gravity;
        for i in (0..model.nv()).rev() {
            let y = &data.ycrb[i];
            let f = Force { ang: g.cross(&y.h), lin: -y.mass * g };
            data.gravity[i] = data.s[i].dot(&f);
            let p = model.parents[i];
            if p != NO_PARENT {
                let (m, h) = (y.mass, y.h);
                data.ycrb[p].mass += m;
                data.ycrb[p].h += h;
            }
        }
        data.gravity.as_slice().to_vec()
    }

    /// The generic kernel's `f64` instance is the `nalgebra` form to the bit, and leaves the
    /// same body poses and axes in `data`.
    #[test]
    fn the_kernel_is_the_nalgebra_gravity_to_the_bit() {
        let mut rng = SplitMix64::new(9);
        for n in [1, 2, 5, 7, 12] {
            let model = random_tree(&mut rng, n);
            let (mut data, mut old) = (Data::new(&model), Data::new(&model));
            for k in 0..200 {
                let scale = [1.0, 4.0, 100.0, 3e6][k % 4];
                let q: Vec<f64> = (0..n).map(|_| rng.range(-scale, scale)).collect();
                let want = gravity_nalgebra(&model, &mut old, &q);
                let got = gravity(&model, &mut data, &q);
                let bits = |x: &[f64]| x.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(got), bits(&want), "n = {n}, q = {q:?}");
                assert_eq!(data.body_pose, old.body_pose);
                assert_eq!(data.s, old.s);
            }
        }
    }
}
