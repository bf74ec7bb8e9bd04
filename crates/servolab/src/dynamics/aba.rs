//! Articulated-body algorithm: forward dynamics q̈ = D⁻¹ (τ − C q̇ − g) in O(n).

use super::{base_acceleration, body_pose_and_axis, check_len, drive_friction, DerivativeData};
use crate::model::{Model, NO_PARENT};
use crate::spatial::{Motion, Vec3};
use crate::Data;
use nalgebra::{Matrix6, Vector6};

/// Solves D(q) q̈ + C(q, q̇) q̇ + g(q) = τ for q̈ (rigid body only), Featherstone's
/// articulated-body algorithm in world coordinates. `q`, `qd`, `tau`: len `model.nv()`.
/// Result in `data.qdd`. Allocation-free.
pub fn aba<'a>(model: &Model, data: &'a mut Data, q: &[f64], qd: &[f64], tau: &[f64]) -> &'a [f64] {
    aba_impl(model, data, q, qd, tau, false, None)
}

/// Forward dynamics with the drives: D + diag(N² J_m) and τ − (N² B_m q̇ + |N| T_c±).
/// Allocation-free.
pub fn aba_with_drives<'a>(model: &Model, data: &'a mut Data, q: &[f64], qd: &[f64], tau: &[f64]) -> &'a [f64] {
    aba_impl(model, data, q, qd, tau, true, None)
}

/// Forward dynamics with the drives and the joints marked in `locked` held still: q̈_k = 0
/// for each locked joint k, the others' q̈ as the robot moves with those joints welded
/// (Featherstone's ABA with a locked joint's articulated inertia handed to its parent
/// unprojected). Result in `data.qdd` (0 at the locked joints).
///
/// Also, in `data.lock_torque`, the torque each locked joint's lock takes up: λ_k = τ_k
/// minus the torque that gives q̈_k = 0 with the other locked joints held, so that
/// τ_k − λ_k holds the joint (0 at the free joints). For one locked joint k with the
/// others free, λ_k = a_k / (D⁻¹)_kk, with a the accelerations [`aba_with_drives`] gives
/// for τ; for a set S, λ_S = [(D⁻¹)_SS]⁻¹ a_S (D with the rotors' N² J_m). That is the
/// static friction a stuck joint needs.
///
/// `q`, `qd`, `tau`, `locked`: len `model.nv()`. Allocation-free.
pub fn aba_locked_with_drives<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    locked: &[bool],
) -> &'a [f64] {
    assert!(locked.len() == model.nv(), "locked: wrong length: expected {}, got {}", model.nv(), locked.len());
    aba_impl(model, data, q, qd, tau, true, Some(locked))
}

fn aba_impl<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    drives: bool,
    locked: Option<&[bool]>,
) -> &'a [f64] {
    check_len(model, "q", q);
    check_len(model, "qd", qd);
    check_len(model, "tau", tau);
    let is_locked = |i: usize| locked.is_some_and(|l| l[i]);
    let n = model.nv();
    // forward: (q, q̇) => velocities, velocity-product accelerations c_i, body inertias
    // and bias forces, all in world coordinates
    for i in 0..n {
        body_pose_and_axis(model, data, i, q[i]);
        let vj = data.s[i].scaled(qd[i]);
        let p = model.parents[i];
        let vp = if p == NO_PARENT { Motion::zero() } else { data.v[p] };
        let v = vp + vj;
        data.c[i] = v.cross(&vj);
        let y = model.body_inertias[i].transformed(&data.body_pose[i]);
        data.ia[i] = y.to_matrix();
        data.pa[i] = v.cross_force(&y.apply(&v)).to_vector();
        data.v[i] = v;
    }
    backward_sweep(model, data, qd, tau, drives, locked, |_, _, _, _, _| {});
    // forward: accelerations from the root out
    let a0 = base_acceleration(model).to_vector();
    for i in 0..n {
        let p = model.parents[i];
        let ap = if p == NO_PARENT { a0 } else { data.a[p].to_vector() };
        let a = ap + data.c[i].to_vector();
        if is_locked(i) {
            // U·a is the torque that keeps q̈_i = 0; the lock takes up the rest of τ
            data.lock_torque[i] = data.uu[i] - data.u[i].dot(&a);
            data.qdd[i] = 0.0;
            data.a[i] = motion(&a);
            continue;
        }
        if locked.is_some() {
            data.lock_torque[i] = 0.0;
        }
        let qddi = data.dinv[i] * (data.uu[i] - data.u[i].dot(&a));
        data.qdd[i] = qddi;
        data.a[i] = motion(&a) + data.s[i].scaled(qddi);
    }
    data.qdd.as_slice()
}

/// A `[lin; ang]` 6-vector as a motion.
#[inline(always)]
pub(super) fn motion(a: &Vector6<f64>) -> Motion {
    Motion { lin: Vec3::new(a[0], a[1], a[2]), ang: Vec3::new(a[3], a[4], a[5]) }
}

/// The articulated-body backward sweep (Featherstone, Table 7.1) in world coordinates, shared
/// by [`aba`] and [`super::aba_derivatives`]. In: the body inertias in `data.ia`, the bias
/// forces in `data.pa`, S_i in `data.s`, the velocity-product accelerations in `data.c`.
/// Out: U_i = IA_i S_i in `data.u`, D_i⁻¹ (D_i = S_iᵀ U_i, + N² J_m with `drives`) in
/// `data.dinv`, u_i = τ_i − S_iᵀ pA_i (− the drive friction) in `data.uu`; each body's
/// articulated inertia and bias force handed to its parent, projected (IA − U D⁻¹ Uᵀ) or,
/// for a locked joint, whole. `each(derivatives, i, S_i, U_i, D_i⁻¹)` runs at each joint
/// before its parent takes its share.
///
/// The articulated inertias are symmetric: only their lower triangles are updated, summed
/// and read (the upper triangles hold the bodies' own, unused).
#[inline(always)]
pub(super) fn backward_sweep(
    model: &Model,
    data: &mut Data,
    qd: &[f64],
    tau: &[f64],
    drives: bool,
    locked: Option<&[bool]>,
    mut each: impl FnMut(&mut DerivativeData, usize, &Vector6<f64>, &Vector6<f64>, f64),
) {
    let n = model.nv();
    for i in (0..n).rev() {
        let s = data.s[i].to_vector();
        let u = sym_mul(&data.ia[i], &s);
        let mut d = s.dot(&u);
        let mut taui = tau[i];
        if drives {
            d += model.armature[i];
            taui -= drive_friction(model, i, qd[i]);
        }
        let dinv = 1.0 / d;
        let uu = taui - s.dot(&data.pa[i]);
        data.u[i] = u;
        data.dinv[i] = dinv;
        data.uu[i] = uu;
        each(&mut data.derivatives, i, &s, &u, dinv);
        let p = model.parents[i];
        if p == NO_PARENT {
            continue;
        }
        let c = data.c[i].to_vector();
        let mut ia = data.ia[i];
        let pa = if locked.is_some_and(|l| l[i]) {
            // welded: the parent carries the whole articulated body, accelerating with it
            data.pa[i] + sym_mul(&ia, &c)
        } else {
            // Ia = IA − U D⁻¹ Uᵀ (symmetric rank-1 update, lower triangle)
            for col in 0..6 {
                let k = u[col] * dinv;
                for row in col..6 {
                    ia[(row, col)] -= u[row] * k;
                }
            }
            data.pa[i] + sym_mul(&ia, &c) + u * (uu * dinv)
        };
        let iap = &mut data.ia[p];
        for col in 0..6 {
            for row in col..6 {
                iap[(row, col)] += ia[(row, col)];
            }
        }
        data.pa[p] += pa;
    }
}

/// M x for a symmetric 6 × 6 M of which only the lower triangle is read.
#[inline(always)]
fn sym_mul(m: &Matrix6<f64>, x: &Vector6<f64>) -> Vector6<f64> {
    let mut y = Vector6::zeros();
    for col in 0..6 {
        y[col] += m[(col, col)] * x[col];
        for row in col + 1..6 {
            let a = m[(row, col)];
            y[row] += a * x[col];
            y[col] += a * x[row];
        }
    }
    y
}
