//! Articulated-body algorithm: forward dynamics q̈ = D⁻¹ (τ − C q̇ − g) in O(n).

use super::lanes::{add, col3, cross, dot, dot6, mat_vec, scale, sub, v3, Real, Sv, Xf, V3, V6};
use super::rnea::joint_transform_of;
use super::{base_acceleration, check_len, drive_friction, has_avx2, DerivativeData};
use crate::model::{JointKind, Model, NO_PARENT};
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
    let n = model.nv();
    fits(data, n);
    let (q, qd, tau) = (&q[..n], &qd[..n], &tau[..n]);
    let locked = locked.map(|l| &l[..n]);
    let is_locked = |i: usize| locked.is_some_and(|l| l[i]);
    // forward: (q, q̇) => velocities, velocity-product accelerations c_i, body inertias
    // (by columns, [`Sym6`]) and bias forces, all in world coordinates
    let joints = Joints::of(model);
    for i in 0..n {
        forward_body(&joints, data, i, q[i], qd[i]);
    }
    // backward: the articulated inertias, each body's handed to its parent (Featherstone,
    // Table 7.1), a column at a time
    backward_sweep(model, data, qd, tau, drives, locked, |_, _, _, _, _| {});
    // forward: accelerations from the root out, one joint ahead (`residual`)
    let a0 = base_acceleration(model).to_vector();
    for i in 0..n {
        let p = joints.parents[i];
        let c = data.c[i].to_vector();
        let (a, r) = if p == NO_PARENT {
            let a = a0 + c;
            (a, data.uu[i] - dot6v(&data.u[i], &a))
        } else {
            let (at, sp) = (data.a[p].to_vector() + c, data.s[p].to_vector());
            let (a, r) = residual(data.uu[i], &data.u[i].data.0[0], &at.data.0[0], &sp.data.0[0], data.qdd[p]);
            (Vector6::from(a), r)
        };
        data.a[i] = motion(&a);
        if is_locked(i) {
            // U·a is the torque that keeps q̈_i = 0; the lock takes up the rest of τ
            data.lock_torque[i] = r;
            data.qdd[i] = 0.0;
            continue;
        }
        if locked.is_some() {
            data.lock_torque[i] = 0.0;
        }
        data.qdd[i] = data.dinv[i] * r;
    }
}

/// The model's per-joint arrays the ABA's sweeps read, each cut to exactly n entries, so
/// that an index i < n of a sweep is in bounds without a check.
struct Joints<'a> {
    placements: &'a [Transform],
    kinds: &'a [JointKind],
    parents: &'a [usize],
    inertias: &'a [BodyInertia],
}

impl<'a> Joints<'a> {
    #[inline(always)]
    fn of(model: &'a Model) -> Self {
        let n = model.nv();
        Joints {
            placements: &model.placements[..n],
            kinds: &model.kinds[..n],
            parents: &model.parents[..n],
            inertias: &model.body_inertias[..n],
        }
    }
}

/// Every per-joint array of `data` the ABA reads or writes holds at least n entries, and
/// `data.qdd` (and `lock_torque`) n: checked once, so that the compiler knows each index
/// i < n of the sweeps is in bounds and checks none of them ([`Joints`] does the same for
/// the model's arrays). A `Data` made for another model panics here.
#[inline(always)]
fn fits(data: &Data, n: usize) {
    let data_fits = data.body_pose.len() >= n
        && data.s.len() >= n
        && data.v.len() >= n
        && data.c.len() >= n
        && data.a.len() >= n
        && data.ia.len() >= n
        && data.pa.len() >= n
        && data.u.len() >= n
        && data.dinv.len() >= n
        && data.uu.len() >= n
        && data.qdd.len() == n
        && data.lock_torque.len() == n;
    assert!(data_fits, "Data: not made for this model (Data::new(&model)): arrays shorter than its {n} joints");
}

/// The ABA's last sweep at joint i (parent λ) one joint ahead: a = a_λ + c_i, body i's
/// acceleration with q̈_i = 0, and r = u_i − U_i·a, so that q̈_i = D_i⁻¹ r (Featherstone,
/// Table 7.1). The sweep keeps ã_λ = a_λ(λ) + c_λ, the parent's a, so a_λ = ã_λ + S_λ q̈_λ and
///
/// ```text
/// a = (ã_λ + c_i) + S_λ q̈_λ,   r = (u_i − U_i·(ã_λ + c_i)) − (U_i·S_λ) q̈_λ
/// ```
///
/// `at` = ã_λ + c_i and `sp` = S_λ. Everything but the last product is ready before q̈_λ is:
/// from q̈_λ to q̈_i are a product, a difference and the product with D_i⁻¹ (where the
/// textbook order, a_λ first and then U_i·a, puts a 6-vector update and a dot product between
/// them): the UR5's ABA 631 → 578 ns at a fixed state. Over [`Real`], for the single call
/// and its lanes twin alike.
#[inline(always)]
fn residual<T: Real>(uu: T, u: &V6<T>, at: &V6<T>, sp: &V6<T>, qdd_p: T) -> (V6<T>, T) {
    let beta = dot6(u, sp);
    (six(|k| at[k] + sp[k] * qdd_p), (uu - dot6(u, at)) - beta * qdd_p)
}

/// The ABA's forward step at body i: its world pose and S_i (into `data.body_pose`,
/// `data.s`, as [`super::body_pose_and_axis`]), v_i, c_i = v_i × S_i q̇_i, and Y_i and
/// v_i ×* Y_i v_i as [`articulated_body`] takes them (Y_i as [`BodyInertia::transformed`]).
/// Each number is the one `nalgebra`'s products give, in their order, computed on 3-vectors
/// padded to four lanes ([`P3`]): the compiler keeps them in pairs and single lanes, about
/// 3 % faster on the UR5 than the same steps on `nalgebra`'s types. (Written with AVX2
/// intrinsics, one register a vector, the step ran 15 % fewer instructions and took 5 %
/// longer: a lane permute for each broadcast and cross product.)
#[inline(always)]
fn forward_body(joints: &Joints, data: &mut Data, i: usize, qi: f64, qdi: f64) {
    let x = &joints.placements[i];
    let pc = [p3(&x.rot.column(0)), p3(&x.rot.column(1)), p3(&x.rot.column(2))];
    let (lrot, ltrans) = match joints.kinds[i] {
        JointKind::Revolute => {
            // X = P · Rz(q): mix the first two columns of P's rotation
            let (sn, cs) = super::sincos::sin_cos(qi);
            ([add4(mul4(pc[0], cs), mul4(pc[1], sn)), sub4(mul4(pc[1], cs), mul4(pc[0], sn)), pc[2]], p3(&x.trans))
        }
        JointKind::Prismatic => (pc, add4(p3(&x.trans), mul4(pc[2], qi))),
    };
    let p = joints.parents[i];
    let (rot, trans) = if p == NO_PARENT {
        (lrot, ltrans)
    } else {
        let xp = &data.body_pose[p];
        let rp = [p3(&xp.rot.column(0)), p3(&xp.rot.column(1)), p3(&xp.rot.column(2))];
        let rot = [mat_vec4(&rp, lrot[0]), mat_vec4(&rp, lrot[1]), mat_vec4(&rp, lrot[2])];
        (rot, add4(mat_vec4(&rp, ltrans), p3(&xp.trans)))
    };
    let axis = rot[2];
    let (s_ang, s_lin) = match joints.kinds[i] {
        JointKind::Revolute => (axis, cross4(trans, axis)),
        JointKind::Prismatic => ([0.0; 4], axis),
    };
    // v = v_λ + S q̇ and, past a root, c = v × v_J (at a root v = v_J and each product of
    // v × v_J cancels its twin exactly)
    let (wj, vj) = (mul4(s_ang, qdi), mul4(s_lin, qdi));
    let (w, vl, c) = if p == NO_PARENT {
        (add4([0.0; 4], wj), add4([0.0; 4], vj), Motion::zero())
    } else {
        let vp = &data.v[p];
        let (w, vl) = (add4(p3(&vp.ang), wj), add4(p3(&vp.lin), vj));
        (w, vl, Motion { ang: vec3(cross4(w, wj)), lin: vec3(add4(cross4(w, vj), cross4(vl, wj))) })
    };
    // Y_i in the world: c' = R c + p, h = m c', I_O = R I_C Rᵀ + m (|c'|² 1 − c' c'ᵀ), its
    // rows e_r − h_r c' (e_r: row r of R I_C Rᵀ) and the diagonal plus h·c'
    let b = &joints.inertias[i];
    let com = add4(mat_vec4(&rot, p3(&b.com)), trans);
    let h = mul4(com, b.mass);
    let a = [
        mat_vec4(&rot, p3(&b.icom.column(0))),
        mat_vec4(&rot, p3(&b.icom.column(1))),
        mat_vec4(&rot, p3(&b.icom.column(2))),
    ];
    let cc = (h[0] * com[0] + h[1] * com[1]) + h[2] * com[2];
    let row = |r: usize| sub4(mat_vec4(&rot, [a[0][r], a[1][r], a[2][r], 0.0]), mul4(com, h[r]));
    let (e0, e1, e2) = (row(0), row(1), row(2));
    let ic = [[e0[0] + cc, e0[1], e0[2], 0.0], [e0[1], e1[1] + cc, e1[2], 0.0], [e0[2], e1[2], e2[2] + cc, 0.0]];
    // momentum Y v (Inertia::apply) and the bias force v ×* (Y v)
    let f_ang = add4(mat_vec4(&ic, w), cross4(h, vl));
    let f_lin = sub4(mul4(vl, b.mass), cross4(h, w));
    let bias_ang = add4(cross4(w, f_ang), cross4(vl, f_lin));
    let bias_lin = cross4(w, f_lin);
    let col = |v: P3| [v[0], v[1], v[2]];
    data.ia[i] = sym6_of(b.mass, col(h), [col(ic[0]), col(ic[1]), col(ic[2])]);
    data.pa[i] = Vector6::new(bias_lin[0], bias_lin[1], bias_lin[2], bias_ang[0], bias_ang[1], bias_ang[2]);
    data.c[i] = c;
    data.s[i] = Motion { ang: vec3(s_ang), lin: vec3(s_lin) };
    data.v[i] = Motion { ang: vec3(w), lin: vec3(vl) };
    data.body_pose[i] =
        Transform { rot: Mat3::from_columns(&[vec3(rot[0]), vec3(rot[1]), vec3(rot[2])]), trans: vec3(trans) };
}

/// A 3-vector padded to four lanes (the last 0), for [`forward_body`]'s column operations.
type P3 = [f64; 4];

#[inline(always)]
fn p3<S: nalgebra::storage::Storage<f64, nalgebra::U3, nalgebra::U1>>(
    v: &nalgebra::Matrix<f64, nalgebra::U3, nalgebra::U1, S>,
) -> P3 {
    [v[0], v[1], v[2], 0.0]
}

#[inline(always)]
fn vec3(v: P3) -> Vec3 {
    Vec3::new(v[0], v[1], v[2])
}

#[inline(always)]
fn add4(a: P3, b: P3) -> P3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
}

#[inline(always)]
fn sub4(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
}

#[inline(always)]
fn mul4(a: P3, s: f64) -> P3 {
    [a[0] * s, a[1] * s, a[2] * s, a[3] * s]
}

/// a × b as `nalgebra`'s: (a₁b₂ − a₂b₁, a₂b₀ − a₀b₂, a₀b₁ − a₁b₀), lane by lane of the
/// rotated vectors.
#[inline(always)]
fn cross4(a: P3, b: P3) -> P3 {
    let (a1, b2) = ([a[1], a[2], a[0], a[3]], [b[2], b[0], b[1], b[3]]);
    let (a2, b1) = ([a[2], a[0], a[1], a[3]], [b[1], b[2], b[0], b[3]]);
    [a1[0] * b2[0] - a2[0] * b1[0], a1[1] * b2[1] - a2[1] * b1[1], a1[2] * b2[2] - a2[2] * b1[2], 0.0]
}

/// M x for M by columns in `nalgebra`'s order: (m₀ x₀ + m₁ x₁) + m₂ x₂.
#[inline(always)]
fn mat_vec4(m: &[P3; 3], x: P3) -> P3 {
    add4(add4(mul4(m[0], x[0]), mul4(m[1], x[1])), mul4(m[2], x[2]))
}

/// The articulated-body algorithm's start at body i (its per-joint forward step, shared by
/// [`aba`] and [`super::aba_derivatives`]): the articulated inertia ([`Sym6`]) and
/// bias force begin as the body's own, Y_i and v_i ×* h_i (`bias`), and c_i = v_i × S_i q̇_i
/// is the velocity-product acceleration.
#[inline(always)]
pub(super) fn articulated_body(data: &mut Data, i: usize, y: &Inertia, bias: &Vector6<f64>, c: Motion) {
    data.ia[i] = sym6(y);
    data.pa[i] = *bias;
    data.c[i] = c;
}

/// The articulated-body algorithm's q̈_i = D_i⁻¹ (u_i − U_iᵀ a) from the acceleration
/// a = a_λ(i) + c_i (`[lin; ang]`), in the textbook order, for [`super::aba_derivatives`]'
/// own last sweep ([`aba`]'s runs one joint ahead, [`residual`]: the same q̈ to rounding).
#[inline(always)]
pub(super) fn joint_acceleration(dinv: f64, uu: f64, u: &Vector6<f64>, a: &Vector6<f64>) -> f64 {
    dinv * (uu - dot6v(u, a))
}

/// a · b summed as a tree, ((a₀b₀ + a₁b₁) + (a₂b₂ + a₃b₃)) + (a₄b₄ + a₅b₅) ([`dot6`]'s order):
/// three additions deep where the running sum is five. Every dot product of the ABA's
/// sweeps lies on the chain from one body to the next, so its depth is the sweep's.
#[inline(always)]
pub(super) fn dot6v(a: &Vector6<f64>, b: &Vector6<f64>) -> f64 {
    dot6(&a.data.0[0], &b.data.0[0])
}

/// Index of entry (row, col), col ≤ row, of a symmetric 6 × 6 matrix stored as its lower
/// triangle row by row ([`aba_kernel`]'s articulated inertias: 21 numbers where a
/// [`Sym6`] holds 36).
#[inline(always)]
const fn at(row: usize, col: usize) -> usize {
    row * (row + 1) / 2 + col
}

/// A symmetric 6 × 6 by columns, both triangles held and each entry (r, c) the same number
/// as (c, r): what the ABA's articulated inertias are kept in ([`Data`]'s `ia`), so that a
/// column is a vector of contiguous numbers.
pub(crate) type Sym6 = [[f64; 6]; 6];

/// M x for a [`Sym6`] M: y_r = Σ_c M_rc x_c summed as a tree over the columns,
/// ((c₀ + c₁) + (c₂ + c₃)) + (c₄ + c₅) ([`dot6`]'s order), column pairs at a time. U = I^A S
/// is on the backward sweep's chain from a body to its parent: the tree is three additions
/// deep where the running sum was five (with the tree dot products, the closed-loop step
/// 2–4 % faster).
#[inline(always)]
fn sym_mul(m: &Sym6, x: &Vector6<f64>) -> Vector6<f64> {
    let term = |c: usize| -> [f64; 6] { std::array::from_fn(|r| m[c][r] * x[c]) };
    let pair = |a: [f64; 6], b: [f64; 6]| -> [f64; 6] { std::array::from_fn(|r| a[r] + b[r]) };
    let y = pair(pair(pair(term(0), term(1)), pair(term(2), term(3))), pair(term(4), term(5)));
    Vector6::from(y)
}

/// A rigid-body inertia's 6 × 6 matrix in `[lin; ang]` order ([`Inertia::to_matrix`]),
/// m 1 | [h]×ᵀ over [h]× | I_O, by columns.
#[inline(always)]
fn sym6(y: &Inertia) -> Sym6 {
    let i = &y.rot;
    // I_O from its lower triangle
    let (ixy, ixz, iyz) = (i[(1, 0)], i[(2, 0)], i[(2, 1)]);
    let io = [[i[(0, 0)], ixy, ixz], [ixy, i[(1, 1)], iyz], [ixz, iyz, i[(2, 2)]]];
    sym6_of(y.mass, [y.h.x, y.h.y, y.h.z], io)
}

/// [`sym6`] from m, h and I_O by columns.
#[inline(always)]
fn sym6_of(m: f64, h: [f64; 3], io: [[f64; 3]; 3]) -> Sym6 {
    // rows 3‥5, columns 0‥2: [h]× = [[0, −h_z, h_y], [h_z, 0, −h_x], [−h_y, h_x, 0]]
    let [x, y, z] = h;
    let [i0, i1, i2] = io;
    [
        [m, 0.0, 0.0, 0.0, z, -y],
        [0.0, m, 0.0, -z, 0.0, x],
        [0.0, 0.0, m, y, -x, 0.0],
        [0.0, -z, y, i0[0], i0[1], i0[2]],
        [z, 0.0, -x, i1[0], i1[1], i1[2]],
        [-y, x, 0.0, i2[0], i2[1], i2[2]],
    ]
}

/// A `[lin; ang]` 6-vector as a motion.
#[inline(always)]
pub(super) fn motion(a: &Vector6<f64>) -> Motion {
    Motion { lin: Vec3::new(a[0], a[1], a[2]), ang: Vec3::new(a[3], a[4], a[5]) }
}

/// The articulated-body backward sweep (Featherstone, Table 7.1) in world coordinates, shared
/// by [`aba`] and [`super::aba_derivatives`]. In: the body inertias in `data.ia` ([`Sym6`],
/// [`articulated_body`]), the bias forces in `data.pa`, S_i in `data.s`, the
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
    let (parents, armature, tau, qd) = (&model.parents[..n], &model.armature[..n], &tau[..n], &qd[..n]);
    for i in (0..n).rev() {
        let s = data.s[i].to_vector();
        let u = sym_mul(&data.ia[i], &s);
        let mut d = dot6v(&s, &u);
        let mut taui = tau[i];
        if drives {
            d += armature[i];
            taui -= drive_friction(model, i, qd[i]);
        }
        let dinv = 1.0 / d;
        let uu = taui - dot6v(&s, &data.pa[i]);
        data.u[i] = u;
        data.dinv[i] = dinv;
        data.uu[i] = uu;
        each(&mut data.derivatives, i, &s, &u, dinv);
        let p = parents[i];
        if p == NO_PARENT {
            continue;
        }
        let c = data.c[i].to_vector();
        let welded = locked.is_some_and(|l| l[i]);
        // the parent takes Ia = IA − U D⁻¹ Uᵀ (entry (r, c) less (u_r u_c) D⁻¹, the same
        // number in both triangles) or, welded, IA whole, column by column; Ia c with it
        let (ia, iap) = pair(&mut data.ia, i, p);
        let mut m = [0.0; 6];
        for col in 0..6 {
            let mut a = ia[col];
            if !welded {
                let uc = u[col];
                for r in 0..6 {
                    a[r] -= (u[r] * uc) * dinv;
                }
            }
            for r in 0..6 {
                m[r] += a[r] * c[col];
                iap[col][r] += a[r];
            }
        }
        let m = Vector6::from(m);
        // welded: the parent carries the whole articulated body, accelerating with it
        let pa = if welded { data.pa[i] + m } else { data.pa[i] + m + u * (uu * dinv) };
        data.pa[p] += pa;
    }
}

/// Body i's and its parent p's entries of `v` (p < i, as parents come first).
#[inline(always)]
fn pair<T>(v: &mut [T], i: usize, p: usize) -> (&T, &mut T) {
    let (head, tail) = v.split_at_mut(i);
    (&tail[0], &mut head[p])
}

/// The articulated-body algorithm's per-body quantities for [`aba_kernel`], in its numbers
/// (four lanes for [`super::aba_batch`]): world poses, joint axes, velocities,
/// velocity-product accelerations, packed articulated inertias ([`at`]) and bias forces,
/// U_i, D_i⁻¹, u_i, accelerations a_λ + c_i (without the joint's own q̈ term, as
/// [`residual`] takes them) and q̈.
#[derive(Clone, Debug)]
pub(crate) struct AbaScratch<T> {
    x: Vec<Xf<T>>,
    s: Vec<Sv<T>>,
    v: Vec<Sv<T>>,
    c: Vec<Sv<T>>,
    ia: Vec<[T; 21]>,
    pa: Vec<V6<T>>,
    u: Vec<V6<T>>,
    dinv: Vec<T>,
    uu: Vec<T>,
    a: Vec<V6<T>>,
    /// q̈, the result.
    pub qdd: Vec<T>,
}

impl<T: Real> AbaScratch<T> {
    /// Buffers for `n` joints.
    pub fn new(n: usize) -> Self {
        let z = T::splat(0.0);
        let sv = Sv::zero();
        let x = Xf { cols: [[z; 3]; 3], trans: [z; 3] };
        Self {
            x: vec![x; n],
            s: vec![sv; n],
            v: vec![sv; n],
            c: vec![sv; n],
            ia: vec![[z; 21]; n],
            pa: vec![[z; 6]; n],
            u: vec![[z; 6]; n],
            dinv: vec![z; n],
            uu: vec![z; n],
            a: vec![[z; 6]; n],
            qdd: vec![z; n],
        }
    }
}

/// [`aba`] (and with `drives` [`aba_with_drives`]) over [`Real`]: the same operations in the
/// same order as [`aba_run`] without locked joints — `nalgebra`'s for the forward step's
/// products, the tree sums of [`sym_mul`] and [`dot6v`], the rank-1 update and the last sweep
/// one joint ahead ([`residual`]), on packed lower triangles — so each lane of the
/// [`F64x4`](super::lanes::F64x4) instance is the single call's q̈ for that lane's state, bit
/// for bit (`tests` below and `tests/batch.rs`). q̈ in `out.qdd`.
#[inline(always)]
pub(crate) fn aba_kernel<T: Real>(
    model: &Model,
    out: &mut AbaScratch<T>,
    q: impl Fn(usize) -> T,
    qd: impl Fn(usize) -> T,
    tau: impl Fn(usize) -> T,
    drives: bool,
) {
    let n = model.nv();
    let zero = T::splat(0.0);
    // forward: poses, axes, velocities, c_i, the bodies' inertias and bias forces (world)
    for i in 0..n {
        let local = joint_transform_of(model, i, q(i));
        let p = model.parents[i];
        let pose = if p == NO_PARENT { local } else { out.x[p].compose(&local) };
        let axis = pose.cols[2];
        let s = match model.kinds[i] {
            JointKind::Revolute => Sv { ang: axis, lin: cross(pose.trans, axis) },
            JointKind::Prismatic => Sv { ang: [zero; 3], lin: axis },
        };
        let vj = s.scaled(qd(i));
        let vp = if p == NO_PARENT { Sv::zero() } else { out.v[p] };
        let v = vp.plus(&vj);
        let c = if p == NO_PARENT { Sv::zero() } else { v.cross_motion(&vj) };
        let (mass, h, rot) = world_inertia_of(&model.body_inertias[i], &pose);
        // Inertia::apply, then v ×* (Y v)
        let momentum =
            Sv { ang: add(mat_vec(&rot, v.ang), cross(h, v.lin)), lin: sub(scale(v.lin, mass), cross(h, v.ang)) };
        out.pa[i] = v.cross_force(&momentum).to_v6();
        let [r0, r1, r2] = rot;
        #[rustfmt::skip]
        let packed = [
            mass,
            zero, mass,
            zero, zero, mass,
            zero, -h[2], h[1], r0[0],
            h[2], zero, -h[0], r0[1], r1[1],
            -h[1], h[0], zero, r0[2], r1[2], r2[2],
        ];
        out.ia[i] = packed;
        out.x[i] = pose;
        out.s[i] = s;
        out.v[i] = v;
        out.c[i] = c;
    }
    // backward: as backward_sweep, no joint locked
    for i in (0..n).rev() {
        let s = out.s[i].to_v6();
        let u = packed_mul_of(&out.ia[i], &s);
        let mut d = dot6(&s, &u);
        let mut taui = tau(i);
        if drives {
            d = d + T::splat(model.armature[i]);
            taui = taui - qd(i).map(|w| drive_friction(model, i, w));
        }
        let dinv = T::splat(1.0) / d;
        let uu = taui - dot6(&s, &out.pa[i]);
        (out.u[i], out.dinv[i], out.uu[i]) = (u, dinv, uu);
        let p = model.parents[i];
        if p == NO_PARENT {
            continue;
        }
        let c = out.c[i].to_v6();
        // Ia = IA − U D⁻¹ Uᵀ, entry (row, col) less (u_row u_col) D⁻¹
        let mut ia = out.ia[i];
        each21(|e| {
            let (row, col) = ROW_COL[e];
            ia[e] = ia[e] - (u[row] * u[col]) * dinv;
        });
        let (m, w) = (packed_mul_running(&ia, &c), uu * dinv);
        let pa = out.pa[i];
        let pa: V6<T> = six(|k| pa[k] + m[k] + u[k] * w);
        let iap = &mut out.ia[p];
        each21(|e| iap[e] = iap[e] + ia[e]);
        let pap = &mut out.pa[p];
        *pap = six(|k| pap[k] + pa[k]);
    }
    // forward: accelerations from the root out, one joint ahead (as `residual`)
    let g = v3::<T>(&-model.gravity);
    let a0 = [g[0], g[1], g[2], zero, zero, zero];
    for i in 0..n {
        let p = model.parents[i];
        let c = out.c[i].to_v6();
        let u = &out.u[i];
        let (a, r) = if p == NO_PARENT {
            let a: V6<T> = six(|k| a0[k] + c[k]);
            (a, out.uu[i] - dot6(u, &a))
        } else {
            let ap = out.a[p];
            let at: V6<T> = six(|k| ap[k] + c[k]);
            residual(out.uu[i], u, &at, &out.s[p].to_v6(), out.qdd[p])
        };
        out.qdd[i] = out.dinv[i] * r;
        out.a[i] = a;
    }
}

/// [`BodyInertia::transformed`] over [`Real`] as [`forward_body`] computes it, the same
/// arithmetic: (m, h, I_O by columns).
#[inline(always)]
fn world_inertia_of<T: Real>(b: &BodyInertia, x: &Xf<T>) -> (T, V3<T>, [V3<T>; 3]) {
    let r = &x.cols;
    let c = add(mat_vec(r, v3(&b.com)), x.trans);
    let mass = T::splat(b.mass);
    let h = scale(c, mass);
    let icom = [col3::<T>(&b.icom, 0), col3::<T>(&b.icom, 1), col3::<T>(&b.icom, 2)];
    // a = R I_C, by columns
    let a = [mat_vec(r, icom[0]), mat_vec(r, icom[1]), mat_vec(r, icom[2])];
    let cc = dot(h, c);
    let e = |i: usize, j: usize| a[0][i] * r[0][j] + a[1][i] * r[1][j] + a[2][i] * r[2][j] - h[i] * c[j];
    let (xx, yy, zz) = (e(0, 0) + cc, e(1, 1) + cc, e(2, 2) + cc);
    let (xy, xz, yz) = (e(0, 1), e(0, 2), e(1, 2));
    (mass, h, [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
}

/// [`sym_mul`] over [`Real`] on a packed lower triangle ([`at`]), the same sums: y_r = Σ_c M_rc x_c
/// as the tree ((c₀ + c₁) + (c₂ + c₃)) + (c₄ + c₅), each row written out so that the lanes'
/// loops unroll (`SYM`: constant indices).
#[inline(always)]
fn packed_mul_of<T: Real>(m: &[T; 21], x: &V6<T>) -> V6<T> {
    let row = |r: usize| {
        let e = |c: usize| m[SYM[r][c]] * x[c];
        ((e(0) + e(1)) + (e(2) + e(3))) + (e(4) + e(5))
    };
    [row(0), row(1), row(2), row(3), row(4), row(5)]
}

/// M x as [`backward_sweep`] sums I^a c for the parent's bias force (off the chain from body
/// to body, so in the running order of its column pass): y_r = Σ_c M_rc x_c from 0, c = 0‥5.
#[inline(always)]
fn packed_mul_running<T: Real>(m: &[T; 21], x: &V6<T>) -> V6<T> {
    let row = |r: usize| {
        let e = |c: usize| m[SYM[r][c]] * x[c];
        (((((T::splat(0.0) + e(0)) + e(1)) + e(2)) + e(3)) + e(4)) + e(5)
    };
    [row(0), row(1), row(2), row(3), row(4), row(5)]
}

/// [`at`] for every (row, col) of the symmetric 6 × 6: the packed index of (row, col) or
/// (col, row).
const SYM: [[usize; 6]; 6] = {
    let mut t = [[0; 6]; 6];
    let mut r = 0;
    while r < 6 {
        let mut c = 0;
        while c < 6 {
            t[r][c] = if c <= r { at(r, c) } else { at(c, r) };
            c += 1;
        }
        r += 1;
    }
    t
};

/// (row, col) of each packed index ([`at`]'s inverse).
const ROW_COL: [(usize, usize); 21] = {
    let mut t = [(0, 0); 21];
    let mut r = 0;
    while r < 6 {
        let mut c = 0;
        while c <= r {
            t[at(r, c)] = (r, c);
            c += 1;
        }
        r += 1;
    }
    t
};

/// [f(0), …, f(5)] written out (`array::map` is a loop that does not always inline).
#[inline(always)]
fn six<T>(f: impl Fn(usize) -> T) -> [T; 6] {
    [f(0), f(1), f(2), f(3), f(4), f(5)]
}

/// `f(k)` for k = 0‥20 written out, so that a body over four lanes unrolls with constant
/// indices (a loop over the 21 packed entries of [`F64x4`](super::lanes::F64x4)s stays a
/// loop, its indices bounds-checked).
#[inline(always)]
fn each21(mut f: impl FnMut(usize)) {
    f(0);
    f(1);
    f(2);
    f(3);
    f(4);
    f(5);
    f(6);
    f(7);
    f(8);
    f(9);
    f(10);
    f(11);
    f(12);
    f(13);
    f(14);
    f(15);
    f(16);
    f(17);
    f(18);
    f(19);
    f(20);
}

#[cfg(test)]
mod tests {
    use super::super::body_pose_and_axis;
    use super::*;
    use crate::model::{load, LoadOptions};
    use nalgebra::Matrix6;

    /// M x for a symmetric 6 × 6 M of which only the lower triangle is read, each row's
    /// sum as a tree ((c₀ + c₁) + (c₂ + c₃)) + (c₄ + c₅).
    fn sym_mul(m: &Matrix6<f64>, x: &Vector6<f64>) -> Vector6<f64> {
        let e = |r: usize, c: usize| m[(r.max(c), r.min(c))] * x[c];
        Vector6::from_fn(|r, _| ((e(r, 0) + e(r, 1)) + (e(r, 2) + e(r, 3))) + (e(r, 4) + e(r, 5)))
    }

    /// M x as the sweep sums I^a c: the running sum over c = 0‥5 from 0.
    fn sym_mul_running(m: &Matrix6<f64>, x: &Vector6<f64>) -> Vector6<f64> {
        let mut y = Vector6::zeros();
        for c in 0..6 {
            for r in 0..6 {
                y[r] += m[(r.max(c), r.min(c))] * x[c];
            }
        }
        y
    }

    /// a · b as a tree, written out ((a₀b₀ + a₁b₁) + (a₂b₂ + a₃b₃)) + (a₄b₄ + a₅b₅).
    fn dot(a: &Vector6<f64>, b: &Vector6<f64>) -> f64 {
        ((a[0] * b[0] + a[1] * b[1]) + (a[2] * b[2] + a[3] * b[3])) + (a[4] * b[4] + a[5] * b[5])
    }

    /// [`aba_with_drives`], or with `lock` [`aba_locked_with_drives`].
    fn aba_maybe_locked(model: &Model, data: &mut Data, q: &[f64], qd: &[f64], tau: &[f64], lock: Option<&[bool]>) {
        match lock {
            None => drop(aba_with_drives(model, data, q, qd, tau)),
            Some(l) => drop(aba_locked_with_drives(model, data, q, qd, tau, l)),
        }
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
            let d = dot(&s, &u) + model.armature[i];
            let dinv = 1.0 / d;
            let uu = tau[i] - drive_friction(model, i, qd[i]) - dot(&s, &data.pa[i]);
            (data.u[i], data.dinv[i], data.uu[i]) = (u, dinv, uu);
            let p = model.parents[i];
            if p == NO_PARENT {
                continue;
            }
            let c = data.c[i].to_vector();
            let mut a = ia[i];
            let pa = if locked.is_some_and(|l| l[i]) {
                data.pa[i] + sym_mul_running(&a, &c)
            } else {
                for col in 0..6 {
                    for row in col..6 {
                        a[(row, col)] -= (u[row] * u[col]) * dinv;
                    }
                }
                data.pa[i] + sym_mul_running(&a, &c) + u * (uu * dinv)
            };
            for col in 0..6 {
                for row in col..6 {
                    ia[p][(row, col)] += a[(row, col)];
                }
            }
            data.pa[p] += pa;
        }
    }

    /// The ABA on `Matrix6` inertias (world coordinates, lower triangles updated, summed and
    /// read): the reference the column-stored one must give bit for bit.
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
        // a_i = a_λ + c_i + S_i q̈_i, with a_λ from the parent's a (its q̈ term added here)
        let a0 = base_acceleration(model).to_vector();
        let mut a_bar = vec![Vector6::zeros(); n];
        for i in 0..n {
            let p = model.parents[i];
            let c = data.c[i].to_vector();
            let u = data.u[i];
            let (a, r) = if p == NO_PARENT {
                let a = a0 + c;
                (a, data.uu[i] - dot(&u, &a))
            } else {
                let (sp, qp) = (data.s[p].to_vector(), data.qdd[p]);
                let at = a_bar[p] + c;
                (at + sp * qp, (data.uu[i] - dot(&u, &at)) - dot(&u, &sp) * qp)
            };
            a_bar[i] = a;
            if locked.is_some_and(|l| l[i]) {
                data.lock_torque[i] = r;
                data.qdd[i] = 0.0;
                continue;
            }
            if locked.is_some() {
                data.lock_torque[i] = 0.0;
            }
            data.qdd[i] = data.dinv[i] * r;
        }
    }

    /// Inertias kept by columns ([`Sym6`]), the inline inertia transform and the fused
    /// hand-over to the parent change where the numbers are kept, not how they are computed: q̈ and the lock
    /// torques are the `Matrix6` sweep's bit for bit, on a chain, a tree (the Panda's
    /// fingers), with drives, with locked joints.
    #[test]
    fn column_aba_is_the_matrix6_aba_bit_for_bit() {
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
                    aba_maybe_locked(&model, &mut d1, &q, &qd, &tau, lock);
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

    /// Every articulated inertia the sweep leaves ([`Sym6`], the root's with all its
    /// descendants' shares) holds the same number in (r, c) and (c, r): what lets
    /// [`sym_mul`] read whole columns and still give the lower triangle's products. On the
    /// arms and the 30-joint random chain (revolute and prismatic), free and with locked joints.
    #[test]
    fn articulated_inertias_are_symmetric_to_the_bit() {
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/");
        let files =
            ["../../examples/urdf/ur5_robot.urdf", "../../examples/urdf/panda.urdf", "tests/data/random/chain30.urdf"];
        let models: Vec<Model> =
            files.iter().map(|f| load(&format!("{root}{f}"), &LoadOptions::default()).unwrap()).collect();
        let mut rng = crate::rng::SplitMix64::new(17);
        for model in &models {
            let n = model.nv();
            let mut data = Data::new(model);
            for trial in 0..20 {
                let mut v = || (0..n).map(|_| rng.range(-2.0, 2.0)).collect::<Vec<f64>>();
                let (q, qd, tau) = (v(), v(), v());
                let locked: Vec<bool> = (0..n).map(|k| (trial + k) % 4 == 0).collect();
                for lock in [None, Some(&locked[..])] {
                    aba_maybe_locked(model, &mut data, &q, &qd, &tau, lock);
                    for (i, ia) in data.ia.iter().enumerate() {
                        for r in 0..6 {
                            for c in 0..r {
                                assert_eq!(ia[c][r].to_bits(), ia[r][c].to_bits(), "body {i} ({r}, {c})");
                            }
                        }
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

    /// A `Data` made for another model (fewer joints) stops the ABA with the reason, before
    /// any sweep.
    #[test]
    #[should_panic(expected = "not made for this model")]
    fn data_of_a_smaller_model_is_refused() {
        let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples");
        let model = crate::model::load(&format!("{root}/urdf/ur5_robot.urdf"), &Default::default()).unwrap();
        let small = crate::model::load(&format!("{root}/planar2.toml"), &Default::default()).unwrap();
        let mut data = Data::new(&small);
        let x = vec![0.1; model.nv()];
        aba(&model, &mut data, &x, &x, &x);
    }
}
