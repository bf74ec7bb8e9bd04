//! [`Data`]: the per-call scratch buffers and outputs of the algorithms.

use crate::model::Model;
use crate::spatial::{Force, Inertia, Mat3, Motion, Transform, Vec3};
use nalgebra::{DMatrix, DVector, Vector6};

/// Scratch space and results for one [`Model`]. Build once with [`Data::new`], reuse for
/// every call: the algorithms then allocate nothing.
///
/// Body quantities are in world (base) coordinates, about the world origin, except those of
/// [`crate::dynamics::rnea`] and (on shallow trees) [`crate::dynamics::crba`], in each body's own frame.
#[derive(Clone, Debug)]
pub struct Data {
    /// Joint torques/forces τ from [`crate::dynamics::rnea`] (len nv) [N·m or N].
    pub tau: DVector<f64>,
    /// Joint accelerations q̈ from [`crate::dynamics::aba`] (len nv) [rad/s² or m/s²].
    pub qdd: DVector<f64>,
    /// What each locked joint's lock takes up, from [`crate::dynamics::aba_locked_with_drives`]
    /// (len nv, 0 at the free joints) [N·m or N].
    pub lock_torque: DVector<f64>,
    /// Joint-space inertia D(q) from [`crate::dynamics::crba`] (nv × nv, symmetric).
    pub mass: DMatrix<f64>,
    /// Christoffel Coriolis matrix C(q, q̇) from [`crate::dynamics::coriolis`] (nv × nv).
    pub coriolis: DMatrix<f64>,
    /// Gravity torques g(q) from [`crate::dynamics::gravity`] (len nv).
    pub gravity: DVector<f64>,
    /// World pose of each body's (internal) frame, from the last forward pass.
    pub body_pose: Vec<Transform>,
    /// World pose of each frame of [`Model::frames`], from [`crate::kinematics`].
    pub frame_pose: Vec<Transform>,
    /// Geometric Jacobian scratch/result, 6 × nv, rows (v; ω) of the frame origin in world.
    pub jacobian: DMatrix<f64>,

    pub(crate) local_pose: Vec<Transform>,
    pub(crate) s: Vec<Motion>,
    pub(crate) v: Vec<Motion>,
    /// the ABA's a_λ(i) + c_i: body i's acceleration without its own joint's q̈_i term
    /// (`dynamics::aba`'s last sweep adds it for the children)
    pub(crate) a: Vec<Motion>,
    /// rnea's body forces, in each body's frame
    pub(crate) f: Vec<Force>,
    // rnea, in each body's frame: velocity, acceleration
    pub(crate) v_body: Vec<Motion>,
    pub(crate) a_body: Vec<Motion>,
    pub(crate) ycrb: Vec<Inertia>,
    /// crba in body coordinates: the six rows (ω, f) of the force columns Yᶜ_k S_k being
    /// carried, row r's column k at r (nv + 3) + 3 + k (`dynamics::crba`)
    pub(crate) crb_rows: Vec<f64>,
    /// crba in world coordinates on chains: S_i's six components (ω, v), row k at k nv + i
    pub(crate) s_rows: Vec<f64>,
    // articulated-body algorithm
    /// the ABA's articulated inertias, by columns (`dynamics::aba`)
    pub(crate) ia: Vec<[[f64; 6]; 6]>,
    pub(crate) pa: Vec<Vector6<f64>>,
    pub(crate) u: Vec<Vector6<f64>>,
    pub(crate) dinv: Vec<f64>,
    pub(crate) uu: Vec<f64>,
    pub(crate) c: Vec<Motion>,
    // Coriolis matrix: the blocks (p, B₂₂) of each composite B(I, v)
    pub(crate) b_p: Vec<Vec3>,
    pub(crate) b_22: Vec<Mat3>,
    pub(crate) ds: Vec<Motion>,
    /// Results and scratch of the analytical derivatives
    /// ([`crate::dynamics::rnea_derivatives`], [`crate::dynamics::aba_derivatives`]).
    pub derivatives: crate::dynamics::DerivativeData,
}

impl Data {
    /// Buffers sized for `model`.
    pub fn new(model: &Model) -> Self {
        Self::sized(model, model.nv())
    }

    /// Buffers for the algorithms of O(n) memory alone — [`crate::dynamics::crba_diagonal`],
    /// [`crate::dynamics::gravity`], the RNEA, forward kinematics — with the n × n matrices
    /// (`mass`, `coriolis`, the derivatives') left empty (0 × 0): a model of n joints then takes
    /// O(n) memory, where [`Data::new`] takes about 112 n² bytes (2.8 GB for 5000 joints). An
    /// algorithm that fills one of those matrices panics on it.
    pub fn without_matrices(model: &Model) -> Self {
        Self::sized(model, 0)
    }

    /// Buffers for `model` with its n × n matrices `m` × m (n or 0).
    fn sized(model: &Model, m: usize) -> Self {
        let n = model.nv();
        let nf = model.frames().len();
        Self {
            tau: DVector::zeros(n),
            qdd: DVector::zeros(n),
            lock_torque: DVector::zeros(n),
            mass: DMatrix::zeros(m, m),
            coriolis: DMatrix::zeros(m, m),
            gravity: DVector::zeros(n),
            body_pose: vec![Transform::identity(); n],
            frame_pose: vec![Transform::identity(); nf],
            jacobian: DMatrix::zeros(6, n),
            local_pose: vec![Transform::identity(); n],
            s: vec![Motion::zero(); n],
            v: vec![Motion::zero(); n],
            a: vec![Motion::zero(); n],
            f: vec![Force::zero(); n],
            v_body: vec![Motion::zero(); n],
            a_body: vec![Motion::zero(); n],
            ycrb: vec![Inertia::zero(); n],
            crb_rows: vec![0.0; 6 * (n + 3)],
            s_rows: vec![0.0; 6 * n],
            ia: vec![[[0.0; 6]; 6]; n],
            pa: vec![Vector6::zeros(); n],
            u: vec![Vector6::zeros(); n],
            dinv: vec![0.0; n],
            uu: vec![0.0; n],
            c: vec![Motion::zero(); n],
            b_p: vec![Vec3::zeros(); n],
            b_22: vec![Mat3::zeros(); n],
            ds: vec![Motion::zero(); n],
            derivatives: crate::dynamics::DerivativeData::sized(n, m),
        }
    }
}
