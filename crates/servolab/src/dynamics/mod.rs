//! Rigid-body dynamics D(q) q̈ + C(q, q̇) q̇ + g(q) = τ (docs/theory.md §1) and the drive terms
//! of §2, on a [`Model`] with a scratch [`Data`].
//!
//! Two conventions, each where it measured faster (README, Speed): [`rnea`] works in each
//! body's own frame, whose z axis is the joint axis (S = e_z: S q̇ is one number, Sᵀ f one
//! component of f, and the body inertias are constants of the model); [`aba`], [`coriolis`]
//! and [`gravity`] carry the body inertias to the world once per call (Pinocchio 3's
//! convention), so their backward passes add 6×6 blocks without transforms; [`crba`] takes
//! the body frames on trees with few ancestors per joint and the world on deeper ones.
//! All of them are allocation-free.
//!
//! [`rnea_batch`] and [`gravity_batch`] run the kernels of [`rnea`] and [`gravity`] (written
//! once, generic over the number type) on four states at a time, each row bit for bit the
//! single call's; [`aba_batch`] and [`crba_batch`] run generic twins of [`aba`]'s sweeps and
//! of [`crba`]'s body-coordinate form, the single calls' operations in their order, so their
//! rows too are the single calls' bit for bit.
//!
//! The rigid-body functions ([`rnea`], [`crba`], [`aba`], [`coriolis`], [`gravity`]) leave
//! out the drives and the URDF joint friction, as Pinocchio does; the `*_with_drives`
//! variants add the reflected rotor inertia N² J_m and the drive friction
//! N² B_m q̇ + |N| T_c± (counted once).

mod aba;
mod batch;
mod coriolis;
mod crba;
mod derivatives;
mod energy;
mod gravity;
mod lanes;
mod rnea;
mod sincos;
pub mod states;

pub use aba::{aba, aba_locked_with_drives, aba_with_drives};
pub use batch::{
    aba_batch, aba_batch_with_drives, crba_batch, crba_batch_with_drives, gravity_batch, rnea_batch,
    rnea_batch_with_drives, BatchData,
};
pub use coriolis::coriolis;
pub use crba::{crba, crba_diagonal, crba_in, crba_with_drives, Convention};
pub use derivatives::{
    aba_derivatives, aba_derivatives_with_drives, rnea_derivatives, rnea_derivatives_with_drives, AbaDerivatives,
    DerivativeData, RneaDerivatives,
};
pub use energy::{kinetic_energy, potential_energy};
pub use gravity::gravity;
pub use rnea::{nonlinear_effects, rnea, rnea_with_drives};

use crate::model::{JointKind, Model, NO_PARENT};
use crate::spatial::{Motion, Transform, Vec3};
use crate::Data;

/// Pose of joint i's body in its parent's body frame at joint position `qi`.
#[inline(always)]
pub(crate) fn joint_transform(model: &Model, i: usize, qi: f64) -> Transform {
    let x = &model.placements[i];
    match model.kinds[i] {
        JointKind::Revolute => {
            // X = P · Rz(q): mix the first two columns of P's rotation
            let (s, c) = sincos::sin_cos(qi);
            let r = &x.rot;
            let c0 = r.column(0);
            let c1 = r.column(1);
            let mut rot = *r;
            rot.set_column(0, &(c0 * c + c1 * s));
            rot.set_column(1, &(c1 * c - c0 * s));
            Transform { rot, trans: x.trans }
        }
        JointKind::Prismatic => Transform { rot: x.rot, trans: x.trans + x.rot.column(2) * qi },
    }
}

/// World pose of body i and its joint's motion subspace S_i in world coordinates; the
/// parent's pose must already be in `data.body_pose`.
#[inline(always)]
pub(crate) fn body_pose_and_axis(model: &Model, data: &mut Data, i: usize, qi: f64) {
    let local = joint_transform(model, i, qi);
    let parent = model.parents[i];
    let pose = if parent == NO_PARENT { local } else { data.body_pose[parent].compose(&local) };
    let axis: Vec3 = pose.rot.column(2).into();
    data.s[i] = match model.kinds[i] {
        JointKind::Revolute => Motion { ang: axis, lin: pose.trans.cross(&axis) },
        JointKind::Prismatic => Motion { ang: Vec3::zeros(), lin: axis },
    };
    data.body_pose[i] = pose;
}

/// Whether to run the AVX2 builds of the hot loops (`#[target_feature(enable = "avx2")]`
/// twins of the plain functions, chosen at run time as the build targets plain x86-64): the
/// same operations in the same order, so the same results bit for bit (no fused
/// multiply-adds), in fewer instructions (four-wide vectors, three-operand forms).
#[inline(always)]
pub(crate) fn has_avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    return std::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// The spatial acceleration that stands for gravity at the base: (0, −g).
#[inline]
pub(crate) fn base_acceleration(model: &Model) -> Motion {
    Motion { ang: Vec3::zeros(), lin: -model.gravity }
}

#[inline]
pub(crate) fn check_len(model: &Model, name: &str, v: &[f64]) {
    assert!(v.len() == model.nv(), "{name}: wrong length: expected {}, got {}", model.nv(), v.len());
}

/// Joint-side drive friction torque per joint, N² B_m q̇ + |N| T_c± (0 without a drive).
#[inline]
pub(crate) fn drive_friction(model: &Model, i: usize, qdi: f64) -> f64 {
    model.joints[i].drive.as_ref().map_or(0.0, |d| d.friction_torque(qdi))
}
