//! Articulated-body algorithm: forward dynamics q̈ = D⁻¹ (τ − C q̇ − g) in O(n).

use super::{base_acceleration, body_pose_and_axis, check_len, drive_friction};
use crate::model::{Model, NO_PARENT};
use crate::spatial::{Motion, Vec3};
use crate::Data;
use nalgebra::Vector6;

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
    // backward: articulated inertias and bias forces, handed to the parent
    for i in (0..n).rev() {
        let s = data.s[i].to_vector();
        let u = data.ia[i] * s;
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
        let p = model.parents[i];
        if is_locked(i) {
            // welded: the parent carries the whole articulated body, accelerating with it
            if p != NO_PARENT {
                let c = data.c[i].to_vector();
                let ia = data.ia[i];
                let pa: Vector6<f64> = data.pa[i] + ia * c;
                data.ia[p] += ia;
                data.pa[p] += pa;
            }
            continue;
        }
        if p != NO_PARENT {
            let c = data.c[i].to_vector();
            let mut ia = data.ia[i];
            // Ia = IA − U D⁻¹ Uᵀ (symmetric rank-1 update)
            for col in 0..6 {
                let k = u[col] * dinv;
                for row in 0..6 {
                    ia[(row, col)] -= u[row] * k;
                }
            }
            let pa: Vector6<f64> = data.pa[i] + ia * c + u * (uu * dinv);
            data.ia[p] += ia;
            data.pa[p] += pa;
        }
    }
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
            data.a[i] = Motion { lin: Vec3::new(a[0], a[1], a[2]), ang: Vec3::new(a[3], a[4], a[5]) };
            continue;
        }
        if locked.is_some() {
            data.lock_torque[i] = 0.0;
        }
        let qddi = data.dinv[i] * (data.uu[i] - data.u[i].dot(&a));
        data.qdd[i] = qddi;
        let s = &data.s[i];
        data.a[i] = Motion { lin: Vec3::new(a[0], a[1], a[2]), ang: Vec3::new(a[3], a[4], a[5]) } + s.scaled(qddi);
    }
    data.qdd.as_slice()
}
