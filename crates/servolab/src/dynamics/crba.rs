//! Composite rigid-body algorithm: the joint-space inertia matrix D(q).

use super::{axis_component, check_len, joint_transform};
use crate::model::{JointKind, Model, NO_PARENT};
use crate::spatial::{Force, Vec3};
use crate::Data;
use nalgebra::DMatrix;

/// Computes D(q), the symmetric positive-definite joint-space inertia matrix (rigid body
/// only). `q`: len `model.nv()`. Result (full, both triangles) in `data.mass`.
/// Allocation-free.
///
/// Featherstone's CRBA in body coordinates (as Pinocchio's): each body's joint axis is its
/// z axis, so the force Yᶜ_i S_i is a column of the composite inertia and S_jᵀ f one
/// component of f carried to joint j's frame.
pub fn crba<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a DMatrix<f64> {
    check_len(model, "q", q);
    let n = model.nv();
    // forward: q => joint transforms; composites start as the bodies' own inertias
    for i in 0..n {
        data.local_pose[i] = joint_transform(model, i, q[i]);
        data.ycrb[i] = model.inertias[i];
    }
    // backward: composite inertias; D_ji = S_jᵀ (X_j…i Yᶜ_i S_i) up the path to the root
    let mass = data.mass.as_mut_slice(); // column-major: (r, c) at c n + r
    for i in (0..n).rev() {
        let y = data.ycrb[i];
        let mut f = match model.kinds[i] {
            // S = (ω = e_z, v = 0): Y S = (I_O e_z, −h × e_z)
            JointKind::Revolute => Force { ang: y.rot.column(2).into(), lin: Vec3::new(-y.h.y, y.h.x, 0.0) },
            // S = (ω = 0, v = e_z): Y S = (h × e_z, m e_z)
            JointKind::Prismatic => Force { ang: Vec3::new(y.h.y, -y.h.x, 0.0), lin: Vec3::new(0.0, 0.0, y.mass) },
        };
        mass[i * n + i] = axis_component(model, i, &f);
        let mut j = i;
        loop {
            let p = model.parents[j];
            if p == NO_PARENT {
                break;
            }
            f = data.local_pose[j].act_force(&f);
            j = p;
            let m = axis_component(model, j, &f);
            mass[i * n + j] = m;
            mass[j * n + i] = m;
        }
        let p = model.parents[i];
        if p != NO_PARENT {
            let yp = data.local_pose[i].act_inertia(&y);
            data.ycrb[p] += yp;
        }
    }
    // entries of joints on different branches are zero
    // (depth-first order: j ≥ subtree_end[i] is neither below nor above i)
    for i in 0..n {
        for j in model.subtree_end[i]..n {
            mass[j * n + i] = 0.0;
            mass[i * n + j] = 0.0;
        }
    }
    &data.mass
}

/// The diagonal of D(q), d_kk(q) for every joint, into `out` (len `model.nv()`): the CRBA's
/// composite inertias without its walk up to the root, so O(n) where [`crba`] is O(n × depth),
/// and bit for bit the diagonal [`crba`] computes. `data.mass` is neither read nor written
/// (a survey of a 5000-joint chain never touches its n × n pages). Allocation-free.
pub fn crba_diagonal(model: &Model, data: &mut Data, q: &[f64], out: &mut [f64]) {
    check_len(model, "q", q);
    let n = model.nv();
    assert_eq!(out.len(), n, "out: expected {n} entries (model.nv()), found {}", out.len());
    for i in 0..n {
        data.local_pose[i] = joint_transform(model, i, q[i]);
        data.ycrb[i] = model.inertias[i];
    }
    for i in (0..n).rev() {
        let y = data.ycrb[i];
        let f = match model.kinds[i] {
            JointKind::Revolute => Force { ang: y.rot.column(2).into(), lin: Vec3::new(-y.h.y, y.h.x, 0.0) },
            JointKind::Prismatic => Force { ang: Vec3::new(y.h.y, -y.h.x, 0.0), lin: Vec3::new(0.0, 0.0, y.mass) },
        };
        out[i] = axis_component(model, i, &f);
        let p = model.parents[i];
        if p != NO_PARENT {
            let yp = data.local_pose[i].act_inertia(&y);
            data.ycrb[p] += yp;
        }
    }
}

/// D(q) of [`crba`] plus the reflected rotor inertias N² J_m on the diagonal.
/// Allocation-free.
pub fn crba_with_drives<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a DMatrix<f64> {
    crba(model, data, q);
    for i in 0..model.nv() {
        data.mass[(i, i)] += model.armature[i];
    }
    &data.mass
}
