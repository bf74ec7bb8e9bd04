//! Articulated-body algorithm: forward dynamics q̈ = D⁻¹ (τ − C q̇ − g) in O(n).

use super::{base_acceleration, body_pose_and_axis, check_len, drive_friction, has_avx2, DerivativeData};
use crate::model::{Model, NO_PARENT};
use crate::spatial::{BodyInertia, Inertia, Mat3, Motion, Transform, Vec3};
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
    if has_avx2() {
        // SAFETY: the CPU has AVX2, the one feature the function is compiled for
        #[cfg(target_arch = "x86_64")]
        unsafe {
            aba_avx2(model, data, q, qd, tau, drives, locked)
        };
    } else {
        aba_run(model, data, q, qd, tau, drives, locked);
    }
    data.qdd.as_slice()
}

/// [`aba_run`] built for AVX2 ([`super::has_avx2`]): the same operations in the same order,
/// so the same q̈ bit for bit.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn aba_avx2(
    model: &Model,
    data: &mut Data,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
    drives: bool,
    locked: Option<&[bool]>,
) {
    aba_run(model, data, q, qd, tau, drives, locked)
}

/// The three sweeps of [`aba_impl`], lengths checked.
#[inline(always)]
fn aba_run(model: &Model, data: &mut Data, q: &[f64], qd: &[f64], tau: &[f64], drives: bool, locked: Option<&[bool]>) {
    let is_locked = |i: usize| locked.is_some_and(|l| l[i]);
    let n = model.nv();
    // forward: (q, q̇) => velocities, velocity-product accelerations c_i, body inertias
    // (packed lower triangles) and bias forces, all in world coordinates
    for i in 0..n {
        body_pose_and_axis(model, data, i, q[i]);
        let vj = data.s[i].scaled(qd[i]);
        let p = model.parents[i];
        let vp = if p == NO_PARENT { Motion::zero() } else { data.v[p] };
        let v = vp + vj;
        // at a root, v = v_J and v × v_J = 0 (each product cancels its twin exactly)
        let c = if p == NO_PARENT { Motion::zero() } else { v.cross(&vj) };
        let y = world_inertia(&model.body_inertias[i], &data.body_pose[i]);
        articulated_body(data, i, &y, &v.cross_force(&y.apply(&v)).to_vector(), c);
        data.v[i] = v;
    }
    // backward: the articulated inertias, each body's handed to its parent (Featherstone,
    // Table 7.1), on the packed lower triangles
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
        let qddi = joint_acceleration(data.dinv[i], data.uu[i], &data.u[i], &a);
        data.qdd[i] = qddi;
        data.a[i] = motion(&a) + data.s[i].scaled(qddi);
    }
}

/// The articulated-body algorithm's start at body i (its per-joint forward step, shared by
/// [`aba`] and [`super::aba_derivatives`]): the articulated inertia (packed, [`at`]) and
/// bias force begin as the body's own, Y_i and v_i ×* h_i (`bias`), and c_i = v_i × S_i q̇_i
/// is the velocity-product acceleration.
#[inline(always)]
pub(super) fn articulated_body(data: &mut Data, i: usize, y: &Inertia, bias: &Vector6<f64>, c: Motion) {
    data.ia_sym[i] = packed(y);
    data.pa[i] = *bias;
    data.c[i] = c;
}

/// The articulated-body algorithm's q̈_i = D_i⁻¹ (u_i − U_iᵀ a) from the acceleration
/// a = a_λ(i) + c_i (`[lin; ang]`), shared by [`aba`] and [`super::aba_derivatives`].
#[inline(always)]
pub(super) fn joint_acceleration(dinv: f64, uu: f64, u: &Vector6<f64>, a: &Vector6<f64>) -> f64 {
    dinv * (uu - u.dot(a))
}

/// Index of entry (row, col), col ≤ row, of a symmetric 6 × 6 matrix stored as its lower
/// triangle row by row ([`Data`]'s `ia_sym`: 21 numbers where a `Matrix6` holds 36).
#[inline(always)]
const fn at(row: usize, col: usize) -> usize {
    row * (row + 1) / 2 + col
}

/// M x for a symmetric 6 × 6 M stored as its lower triangle ([`at`]): y_r = Σ_c M_rc x_c,
/// summed in the order c = 0‥5 (the order of a column-major product, so the same numbers).
#[inline(always)]
fn packed_mul(m: &[f64; 21], x: &Vector6<f64>) -> Vector6<f64> {
    let mut y = Vector6::zeros();
    for col in 0..6 {
        y[col] += m[at(col, col)] * x[col];
        for row in col + 1..6 {
            let a = m[at(row, col)];
            y[row] += a * x[col];
            y[col] += a * x[row];
        }
    }
    y
}

/// The lower triangle of a rigid-body inertia's 6 × 6 matrix in `[lin; ang]` order
/// ([`Inertia::to_matrix`]): m 1 | [h]× | I_O.
#[inline(always)]
fn packed(y: &Inertia) -> [f64; 21] {
    let (m, h, i) = (y.mass, &y.h, &y.rot);
    // rows 3‥5, columns 0‥2: [h]× = [[0, −h_z, h_y], [h_z, 0, −h_x], [−h_y, h_x, 0]]
    #[rustfmt::skip]
    let packed = [
        m,
        0.0, m,
        0.0, 0.0, m,
        0.0, -h.z, h.y, i[(0, 0)],
        h.z, 0.0, -h.x, i[(1, 0)], i[(1, 1)],
        -h.y, h.x, 0.0, i[(2, 0)], i[(2, 1)], i[(2, 2)],
    ];
    packed
}

/// [`BodyInertia::transformed`] inline, the same arithmetic: c' = R c + p,
/// I_O' = R I_C Rᵀ + m (|c'|² 1 − c' c'ᵀ), h' = m c'.
#[inline(always)]
fn world_inertia(b: &BodyInertia, x: &Transform) -> Inertia {
    let r = &x.rot;
    let c = r * b.com + x.trans;
    let h = b.mass * c;
    let a = r * b.icom;
    let cc = h.dot(&c);
    let e = |i: usize, j: usize| a[(i, 0)] * r[(j, 0)] + a[(i, 1)] * r[(j, 1)] + a[(i, 2)] * r[(j, 2)] - h[i] * c[j];
    let (xx, yy, zz) = (e(0, 0) + cc, e(1, 1) + cc, e(2, 2) + cc);
    let (xy, xz, yz) = (e(0, 1), e(0, 2), e(1, 2));
    Inertia { mass: b.mass, h, rot: Mat3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz) }
}

/// A `[lin; ang]` 6-vector as a motion.
#[inline(always)]
pub(super) fn motion(a: &Vector6<f64>) -> Motion {
    Motion { lin: Vec3::new(a[0], a[1], a[2]), ang: Vec3::new(a[3], a[4], a[5]) }
}

/// The articulated-body backward sweep (Featherstone, Table 7.1) in world coordinates, shared
/// by [`aba`] and [`super::aba_derivatives`]. In: the body inertias in `data.ia_sym` (packed
/// lower triangles, [`articulated_body`]), the bias forces in `data.pa`, S_i in `data.s`, the
/// velocity-product accelerations in `data.c`. Out: U_i = IA_i S_i in `data.u`, D_i⁻¹
/// (D_i = S_iᵀ U_i, + N² J_m with `drives`) in `data.dinv`, u_i = τ_i − S_iᵀ pA_i (− the
/// drive friction) in `data.uu`; each body's articulated inertia and bias force handed to its
/// parent, projected (IA − U D⁻¹ Uᵀ) or, for a locked joint, whole.
/// `each(derivatives, i, S_i, U_i, D_i⁻¹)` runs at each joint before its parent takes its
/// share.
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
        let u = packed_mul(&data.ia_sym[i], &s);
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
        let mut ia = data.ia_sym[i];
        let pa = if locked.is_some_and(|l| l[i]) {
            // welded: the parent carries the whole articulated body, accelerating with it
            data.pa[i] + packed_mul(&ia, &c)
        } else {
            // Ia = IA − U D⁻¹ Uᵀ (symmetric rank-1 update)
            for col in 0..6 {
                let k = u[col] * dinv;
                for row in col..6 {
                    ia[at(row, col)] -= u[row] * k;
                }
            }
            data.pa[i] + packed_mul(&ia, &c) + u * (uu * dinv)
        };
        let iap = &mut data.ia_sym[p];
        for (a, b) in iap.iter_mut().zip(&ia) {
            *a += b;
        }
        data.pa[p] += pa;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{load, LoadOptions};
    use nalgebra::Matrix6;

    /// M x for a symmetric 6 × 6 M of which only the lower triangle is read.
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

    /// The backward sweep as it was on `Matrix6` inertias (lower triangles updated, summed
    /// and read), inertias in `ia`.
    fn backward_sweep_matrix6(
        model: &Model,
        data: &mut Data,
        ia: &mut [Matrix6<f64>],
        qd: &[f64],
        tau: &[f64],
        locked: Option<&[bool]>,
    ) {
        for i in (0..model.nv()).rev() {
            let s = data.s[i].to_vector();
            let u = sym_mul(&ia[i], &s);
            let d = s.dot(&u) + model.armature[i];
            let dinv = 1.0 / d;
            let uu = tau[i] - drive_friction(model, i, qd[i]) - s.dot(&data.pa[i]);
            (data.u[i], data.dinv[i], data.uu[i]) = (u, dinv, uu);
            let p = model.parents[i];
            if p == NO_PARENT {
                continue;
            }
            let c = data.c[i].to_vector();
            let mut a = ia[i];
            let pa = if locked.is_some_and(|l| l[i]) {
                data.pa[i] + sym_mul(&a, &c)
            } else {
                for col in 0..6 {
                    let k = u[col] * dinv;
                    for row in col..6 {
                        a[(row, col)] -= u[row] * k;
                    }
                }
                data.pa[i] + sym_mul(&a, &c) + u * (uu * dinv)
            };
            for col in 0..6 {
                for row in col..6 {
                    ia[p][(row, col)] += a[(row, col)];
                }
            }
            data.pa[p] += pa;
        }
    }

    /// The ABA as it was before the packed storage (world coordinates, `Matrix6` inertias):
    /// the reference the packed one must give bit for bit.
    fn aba_matrix6(model: &Model, data: &mut Data, q: &[f64], qd: &[f64], tau: &[f64], locked: Option<&[bool]>) {
        let n = model.nv();
        let mut ia = vec![Matrix6::zeros(); n];
        for i in 0..n {
            body_pose_and_axis(model, data, i, q[i]);
            let vj = data.s[i].scaled(qd[i]);
            let p = model.parents[i];
            let vp = if p == NO_PARENT { Motion::zero() } else { data.v[p] };
            let v = vp + vj;
            data.c[i] = v.cross(&vj);
            let y = model.body_inertias[i].transformed(&data.body_pose[i]);
            ia[i] = y.to_matrix();
            data.pa[i] = v.cross_force(&y.apply(&v)).to_vector();
            data.v[i] = v;
        }
        backward_sweep_matrix6(model, data, &mut ia, qd, tau, locked);
        let a0 = base_acceleration(model).to_vector();
        for i in 0..n {
            let p = model.parents[i];
            let ap = if p == NO_PARENT { a0 } else { data.a[p].to_vector() };
            let a = ap + data.c[i].to_vector();
            if locked.is_some_and(|l| l[i]) {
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
    }

    /// Packed lower triangles, the inline inertia transform and the fused hand-over to the
    /// parent change where the numbers are kept, not how they are computed: q̈ and the lock
    /// torques are the `Matrix6` sweep's bit for bit, on a chain, a tree (the Panda's
    /// fingers), with drives, with locked joints.
    #[test]
    fn packed_aba_is_the_matrix6_aba_bit_for_bit() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf/");
        for name in ["ur5_robot.urdf", "panda.urdf"] {
            let model = load(&format!("{dir}{name}"), &LoadOptions::default()).unwrap();
            let n = model.nv();
            let (mut d1, mut d2) = (Data::new(&model), Data::new(&model));
            let mut rng = crate::rng::SplitMix64::new(3);
            for trial in 0..50 {
                let mut v = || (0..n).map(|_| rng.range(-2.0, 2.0)).collect::<Vec<f64>>();
                let (q, qd, tau) = (v(), v(), v());
                let locked: Vec<bool> = (0..n).map(|k| (trial + k) % 3 == 0).collect();
                for lock in [None, Some(&locked[..])] {
                    match lock {
                        None => drop(aba_with_drives(&model, &mut d1, &q, &qd, &tau)),
                        Some(l) => drop(aba_locked_with_drives(&model, &mut d1, &q, &qd, &tau, l)),
                    }
                    aba_matrix6(&model, &mut d2, &q, &qd, &tau, lock);
                    for k in 0..n {
                        assert_eq!(d1.qdd[k].to_bits(), d2.qdd[k].to_bits(), "{name} q̈_{k}");
                        if lock.is_some() {
                            assert_eq!(d1.lock_torque[k].to_bits(), d2.lock_torque[k].to_bits(), "{name} λ_{k}");
                        }
                        assert_eq!(d1.dinv[k].to_bits(), d2.dinv[k].to_bits(), "{name} D⁻¹_{k}");
                    }
                }
            }
        }
    }

    /// The AVX2 build of the ABA ([`aba_avx2`], what [`aba`] runs on a CPU that has it) gives
    /// the plain build's q̈, D⁻¹ and lock torques bit for bit: the same operations in the same
    /// order, no fused multiply-adds. Rigid body and with drives, free and with locked joints,
    /// on a chain and a tree.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn avx2_aba_is_the_plain_aba_bit_for_bit() {
        if !has_avx2() {
            eprintln!("no AVX2 on this CPU: nothing to compare");
            return;
        }
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf/");
        for name in ["ur5_robot.urdf", "panda.urdf"] {
            let model = load(&format!("{dir}{name}"), &LoadOptions::default()).unwrap();
            let n = model.nv();
            let (mut d1, mut d2) = (Data::new(&model), Data::new(&model));
            let mut rng = crate::rng::SplitMix64::new(11);
            for trial in 0..50 {
                let mut v = || (0..n).map(|_| rng.range(-2.0, 2.0)).collect::<Vec<f64>>();
                let (q, qd, tau) = (v(), v(), v());
                let locked: Vec<bool> = (0..n).map(|k| (trial + k) % 3 == 0).collect();
                for (drives, lock) in [(false, None), (true, None), (true, Some(&locked[..]))] {
                    aba_run(&model, &mut d1, &q, &qd, &tau, drives, lock);
                    // SAFETY: the CPU has AVX2 (checked above)
                    unsafe { aba_avx2(&model, &mut d2, &q, &qd, &tau, drives, lock) };
                    for k in 0..n {
                        assert_eq!(d1.qdd[k].to_bits(), d2.qdd[k].to_bits(), "{name} q̈_{k}");
                        assert_eq!(d1.dinv[k].to_bits(), d2.dinv[k].to_bits(), "{name} D⁻¹_{k}");
                        if lock.is_some() {
                            assert_eq!(d1.lock_torque[k].to_bits(), d2.lock_torque[k].to_bits(), "{name} λ_{k}");
                        }
                    }
                }
            }
        }
    }
}
