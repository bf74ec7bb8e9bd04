//! Composite rigid-body algorithm: the joint-space inertia matrix D(q).

use super::{axis_component, body_pose_and_axis, check_len, has_avx2, joint_transform};
use crate::model::{JointKind, Model, NO_PARENT};
use crate::spatial::{Force, Inertia, Mat3, Transform, Vec3};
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
    if has_avx2() {
        // SAFETY: the CPU has AVX2, the one feature the function is compiled for
        #[cfg(target_arch = "x86_64")]
        unsafe {
            crba_upper_avx2(model, data, q, convention)
        };
    } else {
        crba_upper(model, data, q, convention);
    }
    mirror_upper(model, data.mass.as_mut_slice());
    &data.mass
}

/// The upper triangle of D in `convention`.
#[inline(always)]
fn crba_upper(model: &Model, data: &mut Data, q: &[f64], convention: Convention) {
    match convention {
        Convention::Local => crba_body(model, data, q),
        Convention::World => crba_world(model, data, q),
    }
}

/// [`crba_upper`] built for AVX2 ([`super::has_avx2`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn crba_upper_avx2(model: &Model, data: &mut Data, q: &[f64], convention: Convention) {
    crba_upper(model, data, q, convention)
}

/// Past this many (ancestor, descendant) pairs per joint, [`crba_world`] is the faster: a
/// pair costs about 90 instructions in body coordinates and 35 in world, a body about 210
/// more in world (callgrind on the UR5, the Panda and the 30-joint chain, README Speed).
const WORLD_PAIRS_PER_JOINT: usize = 4;

/// The number of (ancestor, descendant) joint pairs: Σ_i (size of i's subtree − 1), the
/// off-diagonal entries of D's upper triangle that can be nonzero (n (n − 1) / 2 for a chain);
/// counted once when the model is built (`Model::ancestor_pairs`), where summing it on every
/// call cost about 60 instructions of the UR5's 3.2 k.
fn ancestor_pairs(model: &Model) -> usize {
    model.ancestor_pairs
}

/// The upper triangle of D (column i: rows i and its ancestors) in body coordinates, as
/// Pinocchio's local convention: column i's force Yᶜ_i S_i carried up the path to the root,
/// one transform per ancestor (the last, to a root, only the one component it needs).
/// Carrying a subtree's columns together as a block, Pinocchio's way, measured 10 % more
/// instructions here (the block goes through memory; one column stays in registers).
#[inline(always)]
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
            let yp = carry_inertia(&data.local_pose[i], &y);
            data.ycrb[p] += yp;
        }
    }
}

/// The upper triangle of D in world coordinates (Pinocchio 3's convention, as
/// [`super::coriolis`]): each body inertia carried to the world once, composites summed
/// there without transforms, and D_ji = S_j · (Yᶜ_i S_i) one 6-vector product per pair,
/// where [`crba_body`] carries a force through one transform per pair.
///
/// Where the ancestors fill at least half the upper triangle (a chain: all of it), column i
/// is S_jᵀ (Yᶜ_i S_i) for every j ≤ i, over S's six rows held row by row (`data.s_rows`), one
/// vectorizable loop with no walk up the parents; the entries of joints on other branches
/// are zeroed by the mirror.
#[inline(always)]
fn crba_world(model: &Model, data: &mut Data, q: &[f64]) {
    let n = model.nv();
    let dense = 4 * ancestor_pairs(model) >= n * n.saturating_sub(1);
    // forward: q => world poses, S_i, the body inertias in world
    for i in 0..n {
        body_pose_and_axis(model, data, i, q[i]);
        data.ycrb[i] = model.body_inertias[i].transformed(&data.body_pose[i]);
        if dense {
            let s = &data.s[i];
            for (k, x) in [s.ang.x, s.ang.y, s.ang.z, s.lin.x, s.lin.y, s.lin.z].into_iter().enumerate() {
                data.s_rows[k * n + i] = x;
            }
        }
    }
    // backward: composites; column i of the upper triangle against i and its ancestors
    let mass = data.mass.as_mut_slice();
    for i in (0..n).rev() {
        let yc = data.ycrb[i];
        let f = yc.apply(&data.s[i]);
        let col = &mut mass[i * n..(i + 1) * n];
        if dense {
            let m = i + 1;
            let r = &data.s_rows;
            let (r0, r1, r2) = (&r[..m], &r[n..n + m], &r[2 * n..2 * n + m]);
            let (r3, r4, r5) = (&r[3 * n..3 * n + m], &r[4 * n..4 * n + m], &r[5 * n..5 * n + m]);
            let col = &mut col[..m];
            for j in 0..m {
                col[j] = (r0[j] * f.ang.x + r1[j] * f.ang.y + r2[j] * f.ang.z)
                    + (r3[j] * f.lin.x + r4[j] * f.lin.y + r5[j] * f.lin.z);
            }
        } else {
            col[i] = data.s[i].dot(&f);
            let mut j = model.parents[i];
            while j != NO_PARENT {
                col[j] = data.s[j].dot(&f);
                j = model.parents[j];
            }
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

/// `x.act_inertia(y)`, the inertia y carried to x's parent frame, with the rotation R I Rᵀ
/// of the symmetric 3×3 in 28 products where the plain product takes 45 (the method of
/// Pinocchio's `Symmetric3::rotate`): I = I_zz 1 + M, M the symmetric part of N = K E₀₁ᵀ
/// with K = [[I_xx − I_zz, I_xy], [I_xy, I_yy − I_zz], [2 I_xz, 2 I_yz]] (E₀₁: the first two
/// columns of 1), so R M Rᵀ = (R K)(R E₀₁)ᵀ − [R w]× with N's skew part [w]×, w = (I_yz, −I_xz,
/// 0); only rows 1 and 2 of R K are needed, the (0, 0) entry follows from the trace. Then
/// the translation p as [`Transform::act_inertia`]: − (w' pᵀ + p w'ᵀ) + 2 (w'·p) 1,
/// w' = R h + ½ m p.
#[inline(always)]
fn carry_inertia(x: &Transform, y: &Inertia) -> Inertia {
    let r = &x.rot;
    let p = &x.trans;
    let i = &y.rot;
    let zz = i[(2, 2)];
    let (a, b, d) = (i[(0, 0)] - zz, i[(1, 0)], i[(1, 1)] - zz);
    let (c2, e2) = (2.0 * i[(2, 0)], 2.0 * i[(2, 1)]);
    // rows 1 and 2 of R K
    let k10 = r[(1, 0)] * a + r[(1, 1)] * b + r[(1, 2)] * c2;
    let k11 = r[(1, 0)] * b + r[(1, 1)] * d + r[(1, 2)] * e2;
    let k20 = r[(2, 0)] * a + r[(2, 1)] * b + r[(2, 2)] * c2;
    let k21 = r[(2, 0)] * b + r[(2, 1)] * d + r[(2, 2)] * e2;
    // R w, w = (I_yz, −I_xz, 0)
    let (wy, wx) = (i[(2, 1)], i[(2, 0)]);
    let rw0 = r[(0, 0)] * wy - r[(0, 1)] * wx;
    let rw1 = r[(1, 0)] * wy - r[(1, 1)] * wx;
    let rw2 = r[(2, 0)] * wy - r[(2, 1)] * wx;
    let yx = k10 * r[(0, 0)] + k11 * r[(0, 1)] - rw2;
    let yy = k10 * r[(1, 0)] + k11 * r[(1, 1)];
    let zx = k20 * r[(0, 0)] + k21 * r[(0, 1)] + rw1;
    let zy = k20 * r[(1, 0)] + k21 * r[(1, 1)] - rw0;
    let zz2 = k20 * r[(2, 0)] + k21 * r[(2, 1)];
    let xx = a + d - yy - zz2;
    // the translation
    let u = r * y.h;
    let mp = y.mass * p;
    let w = u + 0.5 * mp;
    let diag = 2.0 * w.dot(p) + zz;
    let t = |k: usize, l: usize| w[k] * p[l] + p[k] * w[l];
    let (xx, yy, zz) = (xx + diag - t(0, 0), yy + diag - t(1, 1), zz2 + diag - t(2, 2));
    let (xy, xz, yz) = (yx - t(0, 1), zx - t(0, 2), zy - t(1, 2));
    Inertia { mass: y.mass, h: u + mp, rot: Mat3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz) }
}

/// The diagonal of D(q), d_kk(q) for every joint, into `out` (len `model.nv()`): the CRBA's
/// composite inertias without its walk up to the root, so O(n) where [`crba`] is O(n × depth),
/// and bit for bit the diagonal [`crba`] computes. `data.mass` is neither read nor written
/// (a survey of a 5000-joint chain never touches its n × n pages). Allocation-free.
pub fn crba_diagonal(model: &Model, data: &mut Data, q: &[f64], out: &mut [f64]) {
    check_len(model, "q", q);
    let n = model.nv();
    assert_eq!(out.len(), n, "out: expected {n} entries (model.nv()), found {}", out.len());
    if has_avx2() {
        // SAFETY: the CPU has AVX2, the one feature the function is compiled for
        #[cfg(target_arch = "x86_64")]
        unsafe {
            diagonal_avx2(model, data, q, out)
        };
    } else {
        diagonal(model, data, q, out);
    }
}

/// [`diagonal`] built for AVX2 ([`super::has_avx2`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn diagonal_avx2(model: &Model, data: &mut Data, q: &[f64], out: &mut [f64]) {
    diagonal(model, data, q, out)
}

#[inline(always)]
fn diagonal(model: &Model, data: &mut Data, q: &[f64], out: &mut [f64]) {
    let n = model.nv();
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
            let yp = carry_inertia(&data.local_pose[i], &y);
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

    /// [`carry_inertia`] is [`Transform::act_inertia`] to rounding, for a general rotation
    /// and translation and a full (non-diagonal) inertia.
    #[test]
    fn carried_inertia_matches_act_inertia() {
        let y = Inertia::from_com(
            2.5,
            Vec3::new(0.1, -0.05, 0.2),
            Mat3::new(0.3, 0.01, -0.02, 0.01, 0.25, 0.03, -0.02, 0.03, 0.2),
        );
        for (xyz, rpy) in
            [([0.3, -0.2, 0.5], [0.4, -1.1, 2.3]), ([0.0, 0.1, 0.0], [std::f64::consts::FRAC_PI_2, 0.0, 0.0])]
        {
            let x = Transform::from_xyz_rpy(xyz, rpy);
            let (want, got) = (x.act_inertia(&y), carry_inertia(&x, &y));
            assert!((want.to_matrix() - got.to_matrix()).norm() < 1e-14, "{want:?} vs {got:?}");
            assert_eq!(got.rot, got.rot.transpose());
        }
    }

    /// Both conventions give the same D on every random chain and tree of the Pinocchio
    /// reference data (`tests/data/random`), the world form both by its rows of S (where the
    /// ancestors fill half the upper triangle: the chains and the deep trees, whose entries
    /// across branches the mirror zeroes) and by its walk up the parents (the others).
    #[test]
    fn conventions_agree_on_the_random_chains_and_trees() {
        let dir = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/random"));
        let mut dense = (0, 0); // (models, of them with branches)
        let mut files: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
        files.retain(|f| f.extension().is_some_and(|e| e == "urdf"));
        files.sort();
        assert!(files.len() >= 10, "{files:?}");
        for file in &files {
            let model = load_urdf(file, &UrdfOptions::default()).unwrap();
            let n = model.nv();
            let pairs = ancestor_pairs(&model);
            if 4 * pairs >= n * n.saturating_sub(1) {
                dense.0 += 1;
                if 2 * pairs < n * n.saturating_sub(1) {
                    dense.1 += 1;
                }
            }
            let q: Vec<f64> = (0..n).map(|i| 0.9 - 0.37 * i as f64).collect();
            let mut data = Data::new(&model);
            let body = crba_in(&model, &mut data, &q, Convention::Local).clone();
            data.mass.fill(f64::NAN);
            crba_in(&model, &mut data, &q, Convention::World);
            let scale = body.norm();
            assert!((&body - &data.mass).norm() <= 1e-13 * scale, "{file:?}: {body} vs {}", data.mass);
            for c in 0..n {
                for r in model.subtree_end[c]..n {
                    assert_eq!((data.mass[(r, c)], data.mass[(c, r)]), (0.0, 0.0), "{file:?}: ({r}, {c})");
                }
            }
        }
        assert!(dense.0 >= 3 && dense.1 >= 1, "dense (models, with branches): {dense:?}");
    }

    /// The AVX2 build gives the plain build's upper triangle bit for bit, in both conventions,
    /// on a tree (the Panda) and on the 30-joint chain (the world form's rows of S).
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_build_is_bit_for_bit_the_plain_one() {
        if !has_avx2() {
            return;
        }
        let root = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
        for file in ["examples/urdf/panda.urdf", "crates/servolab/tests/data/random/chain30.urdf"] {
            let model = load_urdf(&root.join(file), &UrdfOptions::default()).unwrap();
            let n = model.nv();
            let q: Vec<f64> = (0..n).map(|i| 0.4 - 0.23 * i as f64).collect();
            let mut data = Data::new(&model);
            for convention in [Convention::Local, Convention::World] {
                crba_upper(&model, &mut data, &q, convention);
                mirror_upper(&model, data.mass.as_mut_slice());
                let plain = data.mass.clone();
                data.mass.fill(f64::NAN);
                // SAFETY: the CPU has AVX2 (checked above)
                unsafe { crba_upper_avx2(&model, &mut data, &q, convention) };
                mirror_upper(&model, data.mass.as_mut_slice());
                for c in 0..n {
                    for r in 0..n {
                        assert_eq!(plain[(r, c)].to_bits(), data.mass[(r, c)].to_bits(), "{file} {convention:?}");
                    }
                }
            }
        }
    }

    /// The pair count the model keeps is Σ_i (size of i's subtree − 1), on every random chain
    /// and tree of the reference data and on the UR5 (a chain of 6: 6 · 5 / 2 = 15 pairs).
    #[test]
    fn the_models_pair_count_is_the_subtrees() {
        let root = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
        let ur5 = load_urdf(&root.join("examples/urdf/ur5_robot.urdf"), &UrdfOptions::default()).unwrap();
        assert_eq!(ancestor_pairs(&ur5), 15);
        let dir = root.join("crates/servolab/tests/data/random");
        for e in std::fs::read_dir(&dir).unwrap() {
            let file = e.unwrap().path();
            if file.extension().is_some_and(|x| x == "urdf") {
                let model = load_urdf(&file, &UrdfOptions::default()).unwrap();
                let counted: usize = (0..model.nv()).map(|i| model.subtree_end[i] - i - 1).sum();
                assert_eq!(ancestor_pairs(&model), counted, "{file:?}");
            }
        }
    }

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
