//! Recursive Newton–Euler algorithm: inverse dynamics τ = D q̈ + C q̇ + g.

use super::{base_acceleration, body_pose_and_axis, check_len, drive_friction};
use crate::model::{Model, NO_PARENT};
use crate::spatial::Motion;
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

/// RNEA with q̈ = `qdd`, or q̈ = 0 for `None`.
fn rnea_impl<'a>(model: &Model, data: &'a mut Data, q: &[f64], qd: &[f64], qdd: Option<&[f64]>) -> &'a [f64] {
    check_len(model, "q", q);
    check_len(model, "qd", qd);
    let a0 = base_acceleration(model);
    // forward: (q, q̇, q̈) => body velocity, acceleration and the force each body needs
    for i in 0..model.nv() {
        body_pose_and_axis(model, data, i, q[i]);
        let s = data.s[i];
        let vj = s.scaled(qd[i]);
        let p = model.parents[i];
        let (vp, ap) = if p == NO_PARENT { (Motion::zero(), a0) } else { (data.v[p], data.a[p]) };
        let v = vp + vj;
        let mut a = ap + v.cross(&vj);
        if let Some(qdd) = qdd {
            a += s.scaled(qdd[i]);
        }
        let y = model.body_inertias[i].transformed(&data.body_pose[i]);
        data.f[i] = y.apply(&a) + v.cross_force(&y.apply(&v));
        data.v[i] = v;
        data.a[i] = a;
    }
    // backward: body forces => joint torques, accumulated toward the root
    for i in (0..model.nv()).rev() {
        data.tau[i] = data.s[i].dot(&data.f[i]);
        let p = model.parents[i];
        if p != NO_PARENT {
            let fi = data.f[i];
            data.f[p] += fi;
        }
    }
    data.tau.as_slice()
}
