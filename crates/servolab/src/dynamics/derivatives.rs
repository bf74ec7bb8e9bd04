//! Analytical derivatives of inverse and forward dynamics: ∂τ/∂q, ∂τ/∂q̇, ∂τ/∂q̈ = D(q) of
//! the RNEA, and ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ = D(q)⁻¹ of the ABA (docs/theory.md §1.4).
//!
//! Carpentier & Mansard, "Analytical derivatives of rigid body dynamics algorithms", RSS 2018,
//! in its world-frame form (Pinocchio's `computeRNEADerivatives`, `computeABADerivatives`).
//! Every quantity is in world coordinates: S_i the motion subspace of joint i, v_i and a_i the
//! body velocity and acceleration (a_0 = −g stands for gravity), Y_i the body inertia,
//! h_i = Y_i v_i, f_i = Y_i a_i + v_i ×* h_i, F_i = Σ_{k ∈ sub(i)} f_k, τ_i = S_iᵀ F_i.
//!
//! Moving q_j turns the subtree of j rigidly about S_j. τ_k = S_kᵀ F_k is unchanged by a rigid
//! turn of everything, so for k in the subtree of j only what does not turn with it counts: the
//! parent's velocity and acceleration, seen from the subtree, turn by −S_j (the paper's
//! ∂v/∂q and ∂a/∂q recursions of its RNEA derivatives):
//!
//! - δv = v_λ(j) × S_j = Ṡ_j (with Ṡ_j = v_j × S_j; 0 at the root),
//! - δa = a_λ(j) × S_j + v_λ(j) × δv, minus v_l × δv at body l, which the body matrix takes:
//! - δf_l = Y_l δa + B_l δv, B_l = v_l ×* Y_l − Y_l v_l× + (· ×* h_l).
//!
//! Summed over a subtree with the composites Yᶜ_k, Bᶜ_k:
//!
//! - ∂τ_k/∂q_j = S_kᵀ (Yᶜ_k δa_j + Bᶜ_k δv_j) for k below j;
//! - ∂τ_i/∂q_j = S_iᵀ (Yᶜ_j δa_j + Bᶜ_j δv_j + S_j ×* F_j) for i = j or above j;
//! - ∂τ/∂q̇_j the same with δv = S_j, δa = 2 Ṡ_j and no turn;
//! - ∂τ_i/∂q̈_j = S_iᵀ Yᶜ_j S_j = D_ij (the CRBA).
//!
//! In `[lin; ang]` blocks B_l = [[0, −2[p_l]], [0, A_l]], p_l = m v + ω × m c the linear
//! momentum, A_l = [ω] I_O − I_O [ω] − [v][mc] − [mc][v] − [n_l] (n_l the angular momentum):
//! B acts on the angular part only, so Bᶜ is 12 numbers.
//!
//! Forward dynamics (the paper's ABA derivatives): q̈ = FD(q, q̇, τ) solves ID(q, q̇, q̈) = τ, so
//! ∂q̈/∂u = −D⁻¹ ∂τ/∂u at q̈ = FD(q, q̇, τ) for u = q, q̇, and ∂q̈/∂τ = D⁻¹; D⁻¹ comes from the
//! ABA run on unit torques (the paper's D⁻¹ recursion: upper triangle in the backward pass,
//! completed in the forward pass, O(n²)).
//!
//! All functions are allocation-free after `Data::new`.

use super::aba::{articulated_body, backward_sweep, joint_acceleration};
use super::{base_acceleration, body_pose_and_axis, check_len, drive_friction, has_avx2};
use crate::model::{Model, NO_PARENT};
use crate::spatial::{skew, Force, Inertia, Mat3, Motion, Vec3};
use crate::Data;
use nalgebra::{DMatrix, Vector6};

/// Results and scratch of [`rnea_derivatives`] and [`aba_derivatives`], part of [`Data`]
/// (`data.derivatives`). Matrices are nv × nv; entry (i, j) is ∂(output i)/∂(input j).
#[derive(Clone, Debug)]
pub struct DerivativeData {
    /// ∂τ/∂q [N·m/rad, N/m, …].
    pub dtau_dq: DMatrix<f64>,
    /// ∂τ/∂q̇ [N·m·s/rad, …].
    pub dtau_dqd: DMatrix<f64>,
    /// ∂τ/∂q̈ = D(q), full and symmetric [kg·m², …].
    pub dtau_dqdd: DMatrix<f64>,
    /// ∂q̈/∂q [1/s²].
    pub dqdd_dq: DMatrix<f64>,
    /// ∂q̈/∂q̇ [1/s].
    pub dqdd_dqd: DMatrix<f64>,
    /// ∂q̈/∂τ = D(q)⁻¹, full and symmetric.
    pub dqdd_dtau: DMatrix<f64>,

    // per body, world coordinates
    v: Vec<Motion>,
    /// Ṡ_i = v_i × S_i (also δv of ∂/∂q_i)
    sdot: Vec<Motion>,
    a: Vec<Motion>,
    /// f_i, then F_i (summed toward the root)
    f: Vec<Force>,
    /// v_i ×* h_i
    bias: Vec<Force>,
    /// Y_i, then the composite Yᶜ_i
    yc: Vec<Inertia>,
    /// the blocks of B_i, then of Bᶜ_i: −2[p] (as p) and A
    p: Vec<Vec3>,
    aa: Vec<Mat3>,
    /// δa of ∂/∂q_i
    dadq: Vec<Motion>,
    /// Yᶜ_i S_i
    fa: Vec<Force>,
    /// the angular part of Bᶜ_iᵀ S_i (its linear part is 0)
    yt: Vec<Vec3>,
    /// ∂F/∂q_i and ∂F/∂q̇_i of i's subtree
    dfdq: Vec<Force>,
    dfdv: Vec<Force>,
    // D⁻¹ (the articulated-body algorithm's own buffers are those of [`Data`])
    /// per column c of D⁻¹: the articulated bias force of the backward pass
    fcol: Vector6s,
    /// (r n + c), r = `slot[i]`: the acceleration of body i for a unit torque at joint c
    /// (c ≥ i), one row of n per open branch, not per body (a chain needs one row)
    acol: Vector6s,
    /// the row of `acol` body i writes: its parent's when it is the parent's last child (the
    /// parent's row is not read again), else the next one
    slot: Vec<usize>,
}

type Vector6s = Vec<Vector6<f64>>;

impl DerivativeData {
    /// Buffers for `model`.
    pub fn new(model: &Model) -> Self {
        Self::sized(model.nv(), model.nv())
    }

    /// Buffers for `n` joints whose n × n parts are `m` × m (`m` = 0: none, for a
    /// [`Data::without_matrices`](crate::Data::without_matrices)).
    pub(crate) fn sized(n: usize, m: usize) -> Self {
        let z = || DMatrix::zeros(m, m);
        Self {
            dtau_dq: z(),
            dtau_dqd: z(),
            dtau_dqdd: z(),
            dqdd_dq: z(),
            dqdd_dqd: z(),
            dqdd_dtau: z(),
            v: vec![Motion::zero(); n],
            sdot: vec![Motion::zero(); n],
            a: vec![Motion::zero(); n],
            f: vec![Force::zero(); n],
            bias: vec![Force::zero(); n],
            yc: vec![Inertia::zero(); n],
            p: vec![Vec3::zeros(); n],
            aa: vec![Mat3::zeros(); n],
            dadq: vec![Motion::zero(); n],
            fa: vec![Force::zero(); n],
            yt: vec![Vec3::zeros(); n],
            dfdq: vec![Force::zero(); n],
            dfdv: vec![Force::zero(); n],
            fcol: vec![Vector6::zeros(); n],
            acol: vec![Vector6::zeros(); m * m],
            slot: vec![0; n],
        }
    }
}

/// ∂τ/∂q, ∂τ/∂q̇ and ∂τ/∂q̈ of [`rnea_derivatives`], borrowed from `data.derivatives`.
#[derive(Clone, Copy, Debug)]
pub struct RneaDerivatives<'a> {
    /// ∂τ/∂q (nv × nv).
    pub dtau_dq: &'a DMatrix<f64>,
    /// ∂τ/∂q̇ (nv × nv).
    pub dtau_dqd: &'a DMatrix<f64>,
    /// ∂τ/∂q̈ = D(q) (nv × nv, symmetric).
    pub dtau_dqdd: &'a DMatrix<f64>,
}

/// ∂q̈/∂q, ∂q̈/∂q̇ and ∂q̈/∂τ of [`aba_derivatives`], borrowed from `data.derivatives`.
#[derive(Clone, Copy, Debug)]
pub struct AbaDerivatives<'a> {
    /// ∂q̈/∂q (nv × nv).
    pub dqdd_dq: &'a DMatrix<f64>,
    /// ∂q̈/∂q̇ (nv × nv).
    pub dqdd_dqd: &'a DMatrix<f64>,
    /// ∂q̈/∂τ = D(q)⁻¹ (nv × nv, symmetric).
    pub dqdd_dtau: &'a DMatrix<f64>,
}

/// The partial derivatives of τ = ID(q, q̇, q̈) = D(q) q̈ + C(q, q̇) q̇ + g(q) (rigid body only,
/// as [`super::rnea`]): ∂τ/∂q, ∂τ/∂q̇ and ∂τ/∂q̈ = D(q), by Carpentier & Mansard's RNEA
/// derivatives in world coordinates (module docs). `q`, `qd`, `qdd`: len `model.nv()`.
/// Results in `data.derivatives` (`dtau_dq`, `dtau_dqd`, `dtau_dqdd`), τ in `data.tau`.
/// O(n d) for depth d (O(n²) for a chain). Allocation-free.
pub fn rnea_derivatives<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> RneaDerivatives<'a> {
    rnea_derivatives_impl(model, data, q, qd, qdd, false)
}

/// [`rnea_derivatives`] of τ with the drives, [`super::rnea_with_drives`]: τ + N² J_m q̈ +
/// N² B_m q̇ + |N| T_c±. Adds N² J_m to the diagonal of ∂τ/∂q̈ and N² B_m to that of ∂τ/∂q̇.
/// The Coulomb term |N| T_c± is constant in q̇ away from q̇ = 0 (its derivative there is 0,
/// and at q̇ = 0 it has none: a jump). τ with the drives in `data.tau`. Allocation-free.
pub fn rnea_derivatives_with_drives<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> RneaDerivatives<'a> {
    rnea_derivatives_impl(model, data, q, qd, qdd, true)
}

/// The partial derivatives of q̈ = FD(q, q̇, τ) = D(q)⁻¹ (τ − C(q, q̇) q̇ − g(q)) (rigid body only,
/// as [`super::aba`]): ∂q̈/∂q = −D⁻¹ ∂τ/∂q, ∂q̈/∂q̇ = −D⁻¹ ∂τ/∂q̇ (the RNEA derivatives at
/// q̈ = FD(q, q̇, τ)) and ∂q̈/∂τ = D⁻¹ (Carpentier & Mansard, the ABA derivatives). `q`, `qd`, `tau`: len
/// `model.nv()`. Results in `data.derivatives` (`dqdd_dq`, `dqdd_dqd`, `dqdd_dtau`, and
/// `dtau_dq`, `dtau_dqd` at that q̈), q̈ in `data.qdd`. The recursions are O(n²); the two
/// products with D⁻¹ are n × n × n, as Pinocchio's. Allocation-free.
pub fn aba_derivatives<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
) -> AbaDerivatives<'a> {
    aba_derivatives_impl(model, data, q, qd, tau, false)
}

/// [`aba_derivatives`] of the forward dynamics with the drives, [`super::aba_with_drives`]:
/// D + diag(N² J_m) in place of D, and τ − N² B_m q̇ − |N| T_c±, so ∂q̈/∂q̇ takes −(D +
/// diag(N² J_m))⁻¹ diag(N² B_m) more; the Coulomb term adds nothing away from q̇ = 0.
/// Allocation-free.
pub fn aba_derivatives_with_drives<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
) -> AbaDerivatives<'a> {
    aba_derivatives_impl(model, data, q, qd, tau, true)
}

/// N² B_m of joint i's drive (0 without one) [N·m·s/rad or N·s/m].
#[inline]
fn viscous(model: &Model, i: usize) -> f64 {
    model.joints[i].drive.as_ref().map_or(0.0, |d| d.gear_ratio * d.gear_ratio * d.viscous_friction)
}

fn rnea_derivatives_impl<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    drives: bool,
) -> RneaDerivatives<'a> {
    if has_avx2() {
        // SAFETY: the CPU has AVX2, the one feature the function is compiled for
        #[cfg(target_arch = "x86_64")]
        unsafe {
            rnea_derivatives_avx2(model, data, q, qd, qdd, drives)
        };
    } else {
        rnea_derivatives_run(model, data, q, qd, qdd, drives);
    }
    let d = &data.derivatives;
    RneaDerivatives { dtau_dq: &d.dtau_dq, dtau_dqd: &d.dtau_dqd, dtau_dqdd: &d.dtau_dqdd }
}

/// [`rnea_derivatives_run`] built for AVX2 ([`super::has_avx2`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn rnea_derivatives_avx2(model: &Model, data: &mut Data, q: &[f64], qd: &[f64], qdd: &[f64], drives: bool) {
    rnea_derivatives_run(model, data, q, qd, qdd, drives)
}

/// [`rnea_derivatives_impl`]'s work: the derivatives into `data.derivatives`, τ into `data.tau`.
#[inline(always)]
fn rnea_derivatives_run(model: &Model, data: &mut Data, q: &[f64], qd: &[f64], qdd: &[f64], drives: bool) {
    let n = model.nv();
    // forward: (q, q̇, q̈) => poses, S, v, Ṡ, a, f, Y and B of each body, and δa of each column
    let a0 = base_acceleration(model);
    forward_pass(model, data, q, qd, ("qdd", qdd), |data, i| {
        let s = data.s[i];
        body_acceleration(model, &mut data.derivatives, &s, i, a0, qd[i], |_| qdd[i]);
    });
    backward(model, data, true);
    let d = &mut data.derivatives;
    for i in 0..n {
        data.tau[i] = data.s[i].dot(&d.f[i]);
    }
    // D is symmetric: mirror the upper triangle
    mirror_upper(&mut d.dtau_dqdd);
    if drives {
        for i in 0..n {
            data.tau[i] += model.armature[i] * qdd[i] + drive_friction(model, i, qd[i]);
            d.dtau_dqdd[(i, i)] += model.armature[i];
            d.dtau_dqd[(i, i)] += viscous(model, i);
        }
    }
}

/// The forward pass both derivatives start with: checks the lengths of q, q̇ and the third
/// input (`name`, `x`), then from the root out each body's [`kinematics`] and `each(data, i)`.
#[inline(always)]
fn forward_pass(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    qd: &[f64],
    (name, x): (&str, &[f64]),
    mut each: impl FnMut(&mut Data, usize),
) {
    check_len(model, "q", q);
    check_len(model, "qd", qd);
    check_len(model, name, x);
    for i in 0..model.nv() {
        kinematics(model, data, i, q[i], qd[i]);
        each(data, i);
    }
}

/// Body i's pose and S_i (into `data.body_pose`, `data.s`), v_i, Ṡ_i, Y_i, v_i ×* h_i and
/// the blocks of B_i.
#[inline(always)]
fn kinematics(model: &Model, data: &mut Data, i: usize, qi: f64, qdi: f64) {
    body_pose_and_axis(model, data, i, qi);
    let d = &mut data.derivatives;
    let s = data.s[i];
    let p = model.parents[i];
    let vp = if p == NO_PARENT { Motion::zero() } else { d.v[p] };
    let v = vp + s.scaled(qdi);
    let y = model.body_inertias[i].transformed(&data.body_pose[i]);
    let h = y.apply(&v);
    d.v[i] = v;
    d.sdot[i] = v.cross(&s);
    d.bias[i] = v.cross_force(&h);
    // B = [[0, −2[p]], [0, A]]: A = [ω] I − I [ω] − [v][c] − [c][v] − [n], c = m c_com
    let w = skew(&v.ang);
    let wi = w * y.rot;
    let vc = skew(&v.lin) * skew(&y.h);
    d.aa[i] = wi + wi.transpose() - vc - vc.transpose() - skew(&h.ang);
    d.p[i] = h.lin;
    d.yc[i] = y;
}

/// a_λ(i), the acceleration of body i's parent (a_0 = −g at the root).
#[inline(always)]
fn parent_acceleration(model: &Model, d: &DerivativeData, i: usize, a0: Motion) -> Motion {
    let p = model.parents[i];
    if p == NO_PARENT {
        a0
    } else {
        d.a[p]
    }
}

/// Body i's acceleration in both forward passes: a = a_λ(i) + Ṡ_i q̇_i, q̈_i = `qdd(&a)` (the
/// given q̈_i, or the ABA's), a_i = a + S_i q̈_i, then [`body_forces`]. Returns q̈_i.
#[inline(always)]
fn body_acceleration(
    model: &Model,
    d: &mut DerivativeData,
    s: &Motion,
    i: usize,
    a0: Motion,
    qdi: f64,
    qdd: impl FnOnce(&Motion) -> f64,
) -> f64 {
    let ap = parent_acceleration(model, d, i, a0);
    let a = ap + d.sdot[i].scaled(qdi);
    let qddi = qdd(&a);
    body_forces(model, d, s, i, &ap, a + s.scaled(qddi));
    qddi
}

/// Body i's acceleration a_i, its force f_i = Y_i a_i + v_i ×* h_i and δa of ∂/∂q_i,
/// a_λ(i) × S_i + v_λ(i) × Ṡ_i, from its parent's acceleration `ap` (the forward passes of
/// both derivatives).
#[inline(always)]
fn body_forces(model: &Model, d: &mut DerivativeData, s: &Motion, i: usize, ap: &Motion, a: Motion) {
    let p = model.parents[i];
    let vp = if p == NO_PARENT { Motion::zero() } else { d.v[p] };
    d.a[i] = a;
    d.f[i] = d.yc[i].apply(&a) + d.bias[i];
    d.dadq[i] = ap.cross(s) + vp.cross(&d.sdot[i]);
}

/// B δ for the blocks (p, A) of B: (lin −2 p × δω, ang A δω).
#[inline(always)]
fn b_apply(p: &Vec3, aa: &Mat3, m: &Motion) -> Force {
    Force { lin: -2.0 * p.cross(&m.ang), ang: aa * m.ang }
}

/// The backward pass of the RNEA derivatives over the bodies' a, f, Y, B, δa (set by the
/// forward pass): ∂τ/∂q, ∂τ/∂q̇ and (with `mass`) the upper triangle of D.
#[inline(always)]
fn backward(model: &Model, data: &mut Data, mass: bool) {
    let n = model.nv();
    let d = &mut data.derivatives;
    for i in (0..n).rev() {
        let s = data.s[i];
        let end = model.subtree_end[i];
        let (yc, pc, aac) = (d.yc[i], d.p[i], d.aa[i]);
        let sd = d.sdot[i];
        let fi = d.f[i];
        let fa = yc.apply(&s);
        d.fa[i] = fa;
        // Bᶜᵀ S: angular part 2 p × S_lin + Aᵀ S_ang
        let yt = 2.0 * pc.cross(&s.lin) + aac.tr_mul(&s.ang);
        d.yt[i] = yt;
        let dadq = d.dadq[i];
        d.dfdq[i] = yc.apply(&dadq) + b_apply(&pc, &aac, &sd) + s.cross_force(&fi);
        let dadv = sd.scaled(2.0);
        d.dfdv[i] = yc.apply(&dadv) + b_apply(&pc, &aac, &s);
        // row i over the subtree (j ≥ i): S_iᵀ ∂F_j
        for j in i..end {
            d.dtau_dq[(i, j)] = s.dot(&d.dfdq[j]);
            d.dtau_dqd[(i, j)] = s.dot(&d.dfdv[j]);
        }
        if mass {
            for j in i..end {
                d.dtau_dqdd[(i, j)] = s.dot(&d.fa[j]);
            }
        }
        // column i below i (k > i in the subtree): S_kᵀ (Yᶜ_k δa + Bᶜ_k δv)
        for k in i + 1..end {
            let (fak, ytk) = (d.fa[k], d.yt[k]);
            d.dtau_dq[(k, i)] = dadq.dot(&fak) + sd.ang.dot(&ytk);
            d.dtau_dqd[(k, i)] = dadv.dot(&fak) + s.ang.dot(&ytk);
        }
        let p = model.parents[i];
        if p != NO_PARENT {
            d.yc[p] += yc;
            d.p[p] += pc;
            d.aa[p] += aac;
            d.f[p] += fi;
        }
    }
    // joints on different branches do not act on each other
    let d = &mut data.derivatives;
    for i in 0..n {
        for j in model.subtree_end[i]..n {
            d.dtau_dq[(i, j)] = 0.0;
            d.dtau_dq[(j, i)] = 0.0;
            d.dtau_dqd[(i, j)] = 0.0;
            d.dtau_dqd[(j, i)] = 0.0;
            if mass {
                d.dtau_dqdd[(i, j)] = 0.0;
            }
        }
    }
}

/// Copies the upper triangle of a square matrix onto the lower.
#[inline(always)]
fn mirror_upper(m: &mut DMatrix<f64>) {
    let n = m.nrows();
    for c in 0..n {
        for r in c + 1..n {
            m[(r, c)] = m[(c, r)];
        }
    }
}

/// Copies the lower triangle of a square matrix onto the upper.
#[inline(always)]
fn mirror_lower(m: &mut DMatrix<f64>) {
    let n = m.nrows();
    for c in 0..n {
        for r in c + 1..n {
            m[(c, r)] = m[(r, c)];
        }
    }
}

/// out1 = −a b1 and out2 = −a b2 for n × n matrices, column by column: axpys on contiguous
/// columns sharing each column of a, skipping the b's zeros (the entries of joints on
/// different branches). Allocation-free, unlike nalgebra's `gemm`, whose matrixmultiply
/// kernel allocates its packing buffers. On x86-64 with AVX2 and FMA (detected at run time)
/// sixteen rows of both outputs are held in registers while the sum runs over k, four wide
/// with fused multiply-adds, in the same order as the plain loops.
fn neg_products(
    a: &DMatrix<f64>,
    b1: &DMatrix<f64>,
    b2: &DMatrix<f64>,
    out1: &mut DMatrix<f64>,
    out2: &mut DMatrix<f64>,
) {
    let n = a.nrows();
    let (a, b1, b2) = (a.as_slice(), b1.as_slice(), b2.as_slice());
    let (o1, o2) = (out1.as_mut_slice(), out2.as_mut_slice());
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma") {
        // SAFETY: the CPU has the features the function is compiled for
        unsafe { neg_products_fma(n, a, b1, b2, o1, o2) };
        return;
    }
    neg_products_body(n, a, b1, b2, o1, o2, |o, x, y| o - x * y);
}

/// [`neg_products`] with AVX2 and FMA: for each output column j and each block of 16 (then
/// 4) rows, the 2 × 4 (then 2 × 1) accumulators stay in registers over k; the last n mod 4
/// rows run as scalar fused multiply-adds.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn neg_products_fma(n: usize, a: &[f64], b1: &[f64], b2: &[f64], o1: &mut [f64], o2: &mut [f64]) {
    use std::arch::x86_64::*;
    assert!(a.len() >= n * n && b1.len() >= n * n && b2.len() >= n * n && o1.len() >= n * n && o2.len() >= n * n);
    let ap = a.as_ptr();
    for j in 0..n {
        let (x1s, x2s) = (&b1[j * n..(j + 1) * n], &b2[j * n..(j + 1) * n]);
        let mut r = 0;
        // SAFETY (all loads and stores below): r + width ≤ n and k < n, so every index is
        // below n · n, the lengths asserted above
        while r + 16 <= n {
            let mut acc1 = [_mm256_setzero_pd(); 4];
            let mut acc2 = [_mm256_setzero_pd(); 4];
            for k in 0..n {
                let (x1, x2) = (x1s[k], x2s[k]);
                if x1 == 0.0 && x2 == 0.0 {
                    continue;
                }
                let (v1, v2) = (_mm256_set1_pd(x1), _mm256_set1_pd(x2));
                for (b, (s1, s2)) in acc1.iter_mut().zip(acc2.iter_mut()).enumerate() {
                    let y = unsafe { _mm256_loadu_pd(ap.add(k * n + r + 4 * b)) };
                    *s1 = _mm256_fnmadd_pd(v1, y, *s1);
                    *s2 = _mm256_fnmadd_pd(v2, y, *s2);
                }
            }
            for b in 0..4 {
                unsafe {
                    _mm256_storeu_pd(o1.as_mut_ptr().add(j * n + r + 4 * b), acc1[b]);
                    _mm256_storeu_pd(o2.as_mut_ptr().add(j * n + r + 4 * b), acc2[b]);
                }
            }
            r += 16;
        }
        while r + 4 <= n {
            let (mut s1, mut s2) = (_mm256_setzero_pd(), _mm256_setzero_pd());
            for k in 0..n {
                let (x1, x2) = (x1s[k], x2s[k]);
                if x1 == 0.0 && x2 == 0.0 {
                    continue;
                }
                let y = unsafe { _mm256_loadu_pd(ap.add(k * n + r)) };
                s1 = _mm256_fnmadd_pd(_mm256_set1_pd(x1), y, s1);
                s2 = _mm256_fnmadd_pd(_mm256_set1_pd(x2), y, s2);
            }
            unsafe {
                _mm256_storeu_pd(o1.as_mut_ptr().add(j * n + r), s1);
                _mm256_storeu_pd(o2.as_mut_ptr().add(j * n + r), s2);
            }
            r += 4;
        }
        for row in r..n {
            let (mut s1, mut s2) = (0.0f64, 0.0f64);
            for k in 0..n {
                let y = a[k * n + row];
                s1 = (-x1s[k]).mul_add(y, s1);
                s2 = (-x2s[k]).mul_add(y, s2);
            }
            o1[j * n + row] = s1;
            o2[j * n + row] = s2;
        }
    }
}

#[inline(always)]
fn neg_products_body(
    n: usize,
    a: &[f64],
    b1: &[f64],
    b2: &[f64],
    o1: &mut [f64],
    o2: &mut [f64],
    step: impl Fn(f64, f64, f64) -> f64,
) {
    for j in 0..n {
        let c1 = &mut o1[j * n..(j + 1) * n];
        let c2 = &mut o2[j * n..(j + 1) * n];
        c1.fill(0.0);
        c2.fill(0.0);
        for k in 0..n {
            let (x1, x2) = (b1[j * n + k], b2[j * n + k]);
            if x1 == 0.0 && x2 == 0.0 {
                continue;
            }
            let ak = &a[k * n..(k + 1) * n];
            for ((p1, p2), y) in c1.iter_mut().zip(c2.iter_mut()).zip(ak) {
                *p1 = step(*p1, x1, *y);
                *p2 = step(*p2, x2, *y);
            }
        }
    }
}

#[cfg(test)]
fn motion6(v: &Vector6<f64>) -> Motion {
    Motion { lin: Vec3::new(v[0], v[1], v[2]), ang: Vec3::new(v[3], v[4], v[5]) }
}

fn aba_derivatives_impl<'a>(
    model: &Model,
    data: &'a mut Data,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    drives: bool,
) -> AbaDerivatives<'a> {
    if has_avx2() {
        // SAFETY: the CPU has AVX2, the one feature the function is compiled for
        #[cfg(target_arch = "x86_64")]
        unsafe {
            aba_derivatives_avx2(model, data, q, qd, tau, drives)
        };
    } else {
        aba_derivatives_run(model, data, q, qd, tau, drives);
    }
    let d = &mut data.derivatives;
    // ∂q̈/∂u = −D⁻¹ ∂τ/∂u
    neg_products(&d.dqdd_dtau, &d.dtau_dq, &d.dtau_dqd, &mut d.dqdd_dq, &mut d.dqdd_dqd);
    AbaDerivatives { dqdd_dq: &d.dqdd_dq, dqdd_dqd: &d.dqdd_dqd, dqdd_dtau: &d.dqdd_dtau }
}

/// [`aba_derivatives_run`] built for AVX2 ([`super::has_avx2`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn aba_derivatives_avx2(model: &Model, data: &mut Data, q: &[f64], qd: &[f64], tau: &[f64], drives: bool) {
    aba_derivatives_run(model, data, q, qd, tau, drives)
}

/// [`aba_derivatives_impl`] up to the products with D⁻¹.
#[inline(always)]
fn aba_derivatives_run(model: &Model, data: &mut Data, q: &[f64], qd: &[f64], tau: &[f64], drives: bool) {
    let n = model.nv();
    // forward: (q, q̇) => poses, S, v, Ṡ, Y, B; articulated inertias start as Y
    forward_pass(model, data, q, qd, ("tau", tau), |data, i| {
        let d = &data.derivatives;
        let (y, bias, c) = (d.yc[i], d.bias[i], d.sdot[i].scaled(qd[i]));
        articulated_body(data, i, &y, &bias.to_vector(), c);
    });
    // backward: the ABA's sweep; with it the upper triangle of D⁻¹ up to the terms from the
    // ancestors' accelerations (D⁻¹_ij, j in i's subtree: the unit torque at j seen at i)
    backward_sweep(model, data, qd, tau, drives, None, |d, i, s, u, dinv| {
        let end = model.subtree_end[i];
        // the lower triangle (column i contiguous), mirrored at the end
        let minv = &mut d.dqdd_dtau.as_mut_slice()[i * n..(i + 1) * n];
        minv[i] = dinv;
        d.fcol[i] = u * dinv;
        for j in i + 1..end {
            let m = -dinv * s.dot(&d.fcol[j]);
            minv[j] = m;
            d.fcol[j] += u * m;
        }
        minv[end..].fill(0.0);
    });
    // forward: q̈, a, f and δa; the rest of D⁻¹ (the ancestors' accelerations per column)
    let a0 = base_acceleration(model);
    {
        let d = &mut data.derivatives;
        for i in 0..n {
            let s = data.s[i];
            let p = model.parents[i];
            let (u, dinv, uu) = (data.u[i], data.dinv[i], data.uu[i]);
            let qddi =
                body_acceleration(model, d, &s, i, a0, qd[i], |a| joint_acceleration(dinv, uu, &u, &a.to_vector()));
            data.qdd[i] = qddi;
            // D⁻¹_ci −= D_i⁻¹ U_iᵀ a_λ(i)(c), then a_i(c) = a_λ(i)(c) + S_i D⁻¹_ci, for c ≥ i
            let s6 = s.to_vector();
            let has_children = model.subtree_end[i] > i + 1;
            let minv = &mut d.dqdd_dtau.as_mut_slice()[i * n..(i + 1) * n];
            let row = match p {
                NO_PARENT => 0,
                p if model.subtree_end[i] == model.subtree_end[p] => d.slot[p],
                p => d.slot[p] + 1,
            };
            d.slot[i] = row;
            if p != NO_PARENT {
                let from = d.slot[p] * n;
                for c in i..n {
                    let ap_c = d.acol[from + c];
                    let m = minv[c] - dinv * u.dot(&ap_c);
                    minv[c] = m;
                    if has_children {
                        d.acol[row * n + c] = ap_c + s6 * m;
                    }
                }
            } else if has_children {
                for c in i..n {
                    d.acol[row * n + c] = s6 * minv[c];
                }
            }
        }
        mirror_lower(&mut d.dqdd_dtau);
    }
    // backward: ∂τ/∂q and ∂τ/∂q̇ at q̈
    backward(model, data, false);
    let d = &mut data.derivatives;
    if drives {
        for i in 0..n {
            d.dtau_dqd[(i, i)] += viscous(model, i);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::spatial::Transform;

    /// The register-blocked AVX2 products give the plain loops' numbers bit for bit (the same
    /// fused multiply-adds in the same order), for sizes with every kind of remainder rows,
    /// zeros in the b's skipped alike.
    #[test]
    fn blocked_products_match_the_plain_loops() {
        let mut rng = crate::rng::SplitMix64::new(7);
        for n in [1, 3, 4, 5, 15, 16, 17, 20, 21, 33] {
            let mut m = || DMatrix::from_fn(n, n, |_, _| rng.range(-1.0, 1.0));
            let (a, mut b1, mut b2) = (m(), m(), m());
            for k in 0..n {
                b1[(k, n - 1 - k)] = 0.0;
                b2[(k, n - 1 - k)] = 0.0;
            }
            b2[(0, 0)] = 0.0;
            let (mut o1, mut o2) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
            neg_products(&a, &b1, &b2, &mut o1, &mut o2);
            let (mut p1, mut p2) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
            #[cfg(target_arch = "x86_64")]
            let fused = std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
            #[cfg(not(target_arch = "x86_64"))]
            let fused = false;
            let (s1, s2) = (b1.as_slice(), b2.as_slice());
            let (q1, q2) = (p1.as_mut_slice(), p2.as_mut_slice());
            if fused {
                neg_products_body(n, a.as_slice(), s1, s2, q1, q2, |o, x, y| (-x).mul_add(y, o));
            } else {
                neg_products_body(n, a.as_slice(), s1, s2, q1, q2, |o, x, y| o - x * y);
            }
            assert_eq!(o1, p1, "n = {n}");
            assert_eq!(o2, p2, "n = {n}");
            assert!((&o1 + &a * &b1).norm() < 1e-12 * n as f64, "n = {n}");
        }
    }

    /// The D⁻¹ pass keeps the ancestors' accelerations in one row of n per open branch, not
    /// one per body: one row for the 30-joint chain (main kept 30, 43 KB), two for the Panda
    /// (its two fingers branch); D⁻¹ D = 1 to 1e-10 either way (D from the CRBA).
    #[test]
    fn inverse_pass_rows_per_open_branch() {
        let dir = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
        let opts = crate::model::urdf::UrdfOptions::default();
        for (file, rows) in [("crates/servolab/tests/data/random/chain30.urdf", 1), ("examples/urdf/panda.urdf", 2)] {
            let model = crate::model::urdf::load_urdf(&dir.join(file), &opts).unwrap();
            let n = model.nv();
            let q: Vec<f64> = (0..n).map(|i| 0.3 + 0.17 * i as f64).collect();
            let qd: Vec<f64> = (0..n).map(|i| 0.5 - 0.11 * i as f64).collect();
            let tau: Vec<f64> = (0..n).map(|i| 0.2 - 0.07 * i as f64).collect();
            let mut data = Data::new(&model);
            let minv = aba_derivatives(&model, &mut data, &q, &qd, &tau).dqdd_dtau.clone();
            let used = data.derivatives.slot.iter().max().unwrap() + 1;
            assert_eq!(used, rows, "{file}");
            let d = crate::dynamics::crba(&model, &mut data, &q).clone();
            let err = (&minv * &d - DMatrix::<f64>::identity(n, n)).norm();
            assert!(err < 1e-10, "{file}: |D⁻¹ D − 1| = {err}");
        }
    }

    /// The AVX2 builds of both derivatives give the plain builds' matrices bit for bit.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_builds_are_bit_for_bit_the_plain_ones() {
        if !super::super::has_avx2() {
            return;
        }
        let root = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."));
        let opts = crate::model::urdf::UrdfOptions::default();
        for file in ["examples/urdf/panda.urdf", "crates/servolab/tests/data/random/chain12.urdf"] {
            let model = crate::model::urdf::load_urdf(&root.join(file), &opts).unwrap();
            let n = model.nv();
            let q: Vec<f64> = (0..n).map(|i| 0.3 + 0.17 * i as f64).collect();
            let qd: Vec<f64> = (0..n).map(|i| 0.5 - 0.11 * i as f64).collect();
            let x: Vec<f64> = (0..n).map(|i| 0.2 - 0.07 * i as f64).collect();
            let mut data = Data::new(&model);
            let all = |d: &DerivativeData| {
                [&d.dtau_dq, &d.dtau_dqd, &d.dtau_dqdd, &d.dqdd_dtau]
                    .iter()
                    .flat_map(|m| m.iter().map(|v| v.to_bits()).collect::<Vec<_>>())
                    .collect::<Vec<_>>()
            };
            for drives in [false, true] {
                rnea_derivatives_run(&model, &mut data, &q, &qd, &x, drives);
                aba_derivatives_run(&model, &mut data, &q, &qd, &x, drives);
                let plain = all(&data.derivatives);
                // SAFETY: the CPU has AVX2 (checked above)
                unsafe {
                    rnea_derivatives_avx2(&model, &mut data, &q, &qd, &x, drives);
                    aba_derivatives_avx2(&model, &mut data, &q, &qd, &x, drives);
                }
                assert!(plain == all(&data.derivatives), "{file}, drives {drives}");
            }
        }
    }

    /// The blocks (p, A) of B reproduce v×* Y − Y v× + (· ×* h) built from 6 × 6 matrices.
    #[test]
    fn body_matrix_blocks_match_the_6x6_form() {
        let y = Inertia::from_com(
            2.5,
            Vec3::new(0.1, -0.05, 0.2),
            Mat3::new(0.3, 0.01, -0.02, 0.01, 0.25, 0.03, -0.02, 0.03, 0.2),
        );
        let y = Transform::from_xyz_rpy([0.3, -0.2, 0.5], [0.4, -1.1, 2.3]).act_inertia(&y);
        let v = Motion { ang: Vec3::new(0.7, -0.3, 1.1), lin: Vec3::new(-0.4, 0.9, 0.2) };
        let h = y.apply(&v);
        let w = skew(&v.ang);
        let wi = w * y.rot;
        let vc = skew(&v.lin) * skew(&y.h);
        let aa = wi + wi.transpose() - vc - vc.transpose() - skew(&h.ang);
        for k in 0..6 {
            let mut e = Vector6::zeros();
            e[k] = 1.0;
            let dm = motion6(&e);
            let want = v.cross_force(&y.apply(&dm)) - y.apply(&v.cross(&dm)) + dm.cross_force(&h);
            let got = b_apply(&h.lin, &aa, &dm);
            assert!((want - got).to_vector().norm() < 1e-14, "column {k}: {want:?} vs {got:?}");
        }
    }
}
