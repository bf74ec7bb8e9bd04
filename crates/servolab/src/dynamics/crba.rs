//! Composite rigid-body algorithm: the joint-space inertia matrix D(q).

use super::{axis_component, body_pose_and_axis, check_len, joint_transform};
use crate::model::{JointKind, Model, NO_PARENT};
use crate::spatial::{Force, Transform, Vec3};
use crate::Data;
use nalgebra::DMatrix;

/// Computes D(q), the symmetric positive-definite joint-space inertia matrix (rigid body
/// only). `q`: len `model.nv()`. Result (full, both triangles) in `data.mass`.
/// Allocation-free.
///
/// Featherstone's CRBA (Table 6.2), in one of two conventions by the shape of the tree:
/// - for few ancestors per joint (at most 4 on average: the UR5, the Panda), in body coordinates
///   ([`crba_body`], Pinocchio's local convention): each body's joint axis is its z axis, so
///   the force Yᶜ_i S_i is a column of the composite inertia and S_jᵀ f one component of f
///   carried to joint j's frame; the last carry, to a root, computes that component only;
/// - for more (long chains), in world coordinates ([`crba_world`]): one inertia
///   transform per body, then one 6-vector product per (ancestor, descendant) pair where the
///   body form needs a force transform.
///
/// Either computes the upper triangle once; it is mirrored once.
pub fn crba<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a DMatrix<f64> {
    let convention =
        if ancestor_pairs(model) > WORLD_PAIRS_PER_JOINT * model.nv() { Convention::World } else { Convention::Local };
    crba_in(model, data, q, convention)
}

/// Where [`crba_in`] carries the inertias (Pinocchio's `Convention`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// Each body's own frame (Pinocchio's `LOCAL`).
    Local,
    /// The world frame (Pinocchio's `WORLD`).
    World,
}

/// [`crba`] in the given convention, whichever it would pick; the same D to rounding.
/// Allocation-free.
pub fn crba_in<'a>(model: &Model, data: &'a mut Data, q: &[f64], convention: Convention) -> &'a DMatrix<f64> {
    check_len(model, "q", q);
    match convention {
        Convention::Local => crba_body(model, data, q),
        Convention::World => crba_world(model, data, q),
    }
    mirror_upper(model, data.mass.as_mut_slice());
    &data.mass
}

/// Past this many (ancestor, descendant) pairs per joint, [`crba_world`] is the faster: a
/// pair costs about 90 instructions in body coordinates and 35 in world, a body about 210
/// more in world (callgrind on the UR5, the Panda and the 30-joint chain, README Speed).
const WORLD_PAIRS_PER_JOINT: usize = 4;

/// The number of (ancestor, descendant) joint pairs: Σ_i (size of i's subtree − 1), the
/// off-diagonal entries of D's upper triangle that can be nonzero (n (n − 1) / 2 for a chain).
fn ancestor_pairs(model: &Model) -> usize {
    (0..model.nv()).map(|i| model.subtree_end[i] - i - 1).sum()
}

/// The upper triangle of D (column i: rows i and its ancestors) in body coordinates, as
/// Pinocchio's local convention: column i's force Yᶜ_i S_i carried up the path to the root,
/// one transform per ancestor (the last, to a root, only the one component it needs).
/// Carrying a subtree's columns together as a block, Pinocchio's way, measured 10 % more
/// instructions here (the block goes through memory; one column stays in registers).
fn crba_body(model: &Model, data: &mut Data, q: &[f64]) {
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
        let col = &mut mass[i * n..(i + 1) * n];
        let mut f = match model.kinds[i] {
            // S = (ω = e_z, v = 0): Y S = (I_O e_z, −h × e_z)
            JointKind::Revolute => Force { ang: y.rot.column(2).into(), lin: Vec3::new(-y.h.y, y.h.x, 0.0) },
            // S = (ω = 0, v = e_z): Y S = (h × e_z, m e_z)
            JointKind::Prismatic => Force { ang: Vec3::new(y.h.y, -y.h.x, 0.0), lin: Vec3::new(0.0, 0.0, y.mass) },
        };
        col[i] = axis_component(model, i, &f);
        let mut j = i;
        let mut p = model.parents[j];
        while p != NO_PARENT {
            let x = &data.local_pose[j];
            if model.parents[p] == NO_PARENT {
                col[p] = carried_axis_component(model, p, x, &f);
                break;
            }
            f = x.act_force(&f);
            col[p] = axis_component(model, p, &f);
            j = p;
            p = model.parents[j];
        }
        let p = model.parents[i];
        if p != NO_PARENT {
            let yp = data.local_pose[i].act_inertia(&y);
            data.ycrb[p] += yp;
        }
    }
}

/// The upper triangle of D in world coordinates (Pinocchio 3's convention, as
/// [`super::coriolis`]): each body inertia carried to the world once, composites summed
/// there without transforms, and D_ji = S_j · (Yᶜ_i S_i) one 6-vector product per pair,
/// where [`crba_body`] carries a force through one transform per pair.
fn crba_world(model: &Model, data: &mut Data, q: &[f64]) {
    let n = model.nv();
    // forward: q => world poses, S_i, the body inertias in world
    for i in 0..n {
        body_pose_and_axis(model, data, i, q[i]);
        data.ycrb[i] = model.body_inertias[i].transformed(&data.body_pose[i]);
    }
    // backward: composites; column i of the upper triangle against i and its ancestors
    let mass = data.mass.as_mut_slice();
    for i in (0..n).rev() {
        let yc = data.ycrb[i];
        let f = yc.apply(&data.s[i]);
        let col = &mut mass[i * n..(i + 1) * n];
        col[i] = data.s[i].dot(&f);
        let mut j = model.parents[i];
        while j != NO_PARENT {
            col[j] = data.s[j].dot(&f);
            j = model.parents[j];
        }
        let p = model.parents[i];
        if p != NO_PARENT {
            data.ycrb[p] += yc;
        }
    }
}

/// The lower triangle from the upper; entries of joints on different branches are zero
/// (depth-first order: r is in c's subtree exactly for c < r < subtree_end[c]).
fn mirror_upper(model: &Model, mass: &mut [f64]) {
    let n = model.nv();
    for c in 0..n {
        let end = model.subtree_end[c];
        for r in c + 1..end {
            mass[c * n + r] = mass[r * n + c];
        }
        for r in end..n {
            mass[c * n + r] = 0.0;
            mass[r * n + c] = 0.0;
        }
    }
}

/// S_pᵀ (X f) without the rest of X f: the one component of the force f carried by `x` to
/// joint p's frame (ang.z = R₂·n + t_x (R₁·f) − t_y (R₀·f), or lin.z = R₂·f).
#[inline(always)]
fn carried_axis_component(model: &Model, p: usize, x: &Transform, f: &Force) -> f64 {
    let r = &x.rot;
    let row = |k: usize, v: &Vec3| r[(k, 0)] * v.x + r[(k, 1)] * v.y + r[(k, 2)] * v.z;
    match model.kinds[p] {
        JointKind::Revolute => row(2, &f.ang) + x.trans.x * row(1, &f.lin) - x.trans.y * row(0, &f.lin),
        JointKind::Prismatic => row(2, &f.lin),
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::urdf::{load_urdf, UrdfOptions};

    /// The two conventions give the same D, on a chain and on a tree (the Panda's fingers
    /// branch), whichever [`crba`] picks for the model.
    #[test]
    fn body_and_world_coordinates_agree() {
        let dir = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf"));
        for file in ["ur5_robot.urdf", "panda.urdf"] {
            let model = load_urdf(&dir.join(file), &UrdfOptions::default()).unwrap();
            let n = model.nv();
            let q: Vec<f64> = (0..n).map(|i| 0.4 - 0.23 * i as f64).collect();
            let mut data = Data::new(&model);
            let body = crba_in(&model, &mut data, &q, Convention::Local).clone();
            data.mass.fill(f64::NAN);
            crba_in(&model, &mut data, &q, Convention::World);
            let scale = body.norm();
            assert!((&body - &data.mass).norm() <= 1e-13 * scale, "{file}: {body} vs {}", data.mass);
            assert_eq!(body, body.transpose(), "{file}: symmetric");
        }
    }
}
