//! Composite rigid-body algorithm: the joint-space inertia matrix D(q).

use super::lanes::{add, dot, mat_vec, scale, v3, F64x4, Real, Xf, V3};
use super::rnea::joint_transform_of;
use super::{body_pose_and_axis, check_len, has_avx2, joint_transform};
use crate::model::{JointKind, Model, NO_PARENT};
use crate::spatial::{Inertia, Mat3, Transform};
use crate::Data;
use nalgebra::DMatrix;

/// Computes D(q), the symmetric positive-definite joint-space inertia matrix (rigid body
/// only). `q`: len `model.nv()`. Result (full, both triangles) in `data.mass`.
/// Allocation-free.
///
/// Featherstone's CRBA (Table 6.2), in one of two conventions by the shape of the tree:
/// - for few ancestors per joint (at most 24 on average: the UR5, the Panda, chains of up to
///   49 joints), in body coordinates ([`crba_body`], Pinocchio's local convention): each
///   body's joint axis is its z axis, so the force Yᶜ_i S_i is a column of the composite
///   inertia and S_jᵀ f one component of f carried to joint j's frame, the columns of a
///   subtree carried together, four to a vector; the last carry, to a root, computes that
///   component only; both triangles are written as they are found;
/// - for more (long chains), in world coordinates ([`crba_world`]): one inertia
///   transform per body, then one 6-vector product per (ancestor, descendant) pair where the
///   body form needs a force transform; the upper triangle, mirrored once.
pub fn crba<'a>(model: &Model, data: &'a mut Data, q: &[f64]) -> &'a DMatrix<f64> {
    let convention = if takes_body_coordinates(model) { Convention::Local } else { Convention::World };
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
            crba_triangles_avx2(model, data, q, convention)
        };
    } else {
        crba_triangles(model, data, q, convention);
    }
    complete(model, convention, data.mass.as_mut_slice());
    &data.mass
}

/// D in `convention` but for what [`complete`] does: both triangles in body coordinates, the
/// upper one in world coordinates.
#[inline(always)]
fn crba_triangles(model: &Model, data: &mut Data, q: &[f64], convention: Convention) {
    match convention {
        Convention::Local => crba_body(model, data, q),
        Convention::World => crba_world(model, data, q),
    }
}

/// [`crba_triangles`] built for AVX2 ([`super::has_avx2`]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn crba_triangles_avx2(model: &Model, data: &mut Data, q: &[f64], convention: Convention) {
    crba_triangles(model, data, q, convention)
}

/// Past this many (ancestor, descendant) pairs per joint, [`crba_world`] is the faster: the
/// body form carries four pairs to a vector but a pair there still costs a force transform,
/// where the world form's is one 6-vector product after an inertia transform per body. Timed
/// on random chains (n (n − 1) / 2 pairs): body coordinates were faster at 30 joints (2.1
/// against 2.5 µs), about even at 45, slower at 80 (11.5 against 9.7 µs) and 120 (20 against
/// 15 µs); on the random trees of the reference data 30–40 % faster.
const WORLD_PAIRS_PER_JOINT: usize = 24;

/// The number of (ancestor, descendant) joint pairs: Σ_i (size of i's subtree − 1), the
/// off-diagonal entries of D's upper triangle that can be nonzero (n (n − 1) / 2 for a chain);
/// counted once when the model is built (`Model::ancestor_pairs`), where summing it on every
/// call cost about 60 instructions of the UR5's 3.2 k.
fn ancestor_pairs(model: &Model) -> usize {
    model.ancestor_pairs
}

/// Lanes of the block carry in [`crba_body`]: the force columns go through a transform four
/// at a time.
const LANES: usize = 4;
/// Columns in front of column 0 in the rows of the block (`Data::crb_rows`, stride nv + PAD),
/// so a block of any size widens in front to whole lanes.
const PAD: usize = LANES - 1;

/// D in body coordinates, both triangles, as Pinocchio's local convention
/// (`CrbaLocalConventionBackwardStep`): when the backward pass reaches joint i, the force
/// columns F_k = X_i…k Yᶜ_k S_k of i's whole subtree are in frame i, so row i of D over the
/// subtree is one component of each, S_iᵀ F_k; then the block goes through the one transform
/// to the parent's frame (to a root, only the one component the root's row needs).
///
/// The block is held row by row (`Data::crb_rows`: the six components of each column) and
/// carried four columns to a vector, widened in front to whole lanes: the columns it takes in
/// there are those of joints before i, which the backward pass has not reached and sets
/// afresh when it does. One column at a time up its ancestors (the previous form) cost about
/// 55 instructions per (ancestor, descendant) pair, each transform waiting for the one
/// before; four lanes of a block cost about as much for four pairs, side by side.
#[inline(always)]
fn crba_body(model: &Model, data: &mut Data, q: &[f64]) {
    let n = model.nv();
    let w = n + PAD;
    // forward: q => joint transforms; composites start as the bodies' own inertias
    for i in 0..n {
        data.local_pose[i] = joint_transform(model, i, q[i]);
        data.ycrb[i] = model.inertias[i];
    }
    // backward: composite inertias; row and column i of D from the block of i's subtree
    let mass = data.mass.as_mut_slice(); // column-major: (r, c) at c n + r
    let rows = &mut data.crb_rows[..6 * w];
    let mut carried = None;
    for i in (0..n).rev() {
        let y = composite(&data.ycrb, i, carried.take());
        let f = axis_force(model, i, &y);
        let axis = axis_row(model, i);
        let p = model.parents[i];
        if p == NO_PARENT {
            // a root: the rest of its row and column came straight from its children's carries
            mass[i * n + i] = f[axis];
            continue;
        }
        // the six rows have the one length w: one bounds check for all six stores
        for (row, x) in rows.chunks_exact_mut(w).zip(f) {
            row[PAD + i] = x;
        }
        let end = model.subtree_end[i];
        let row = &rows[axis * w + PAD..][i..end];
        for (k, d) in (i..end).zip(row) {
            mass[i * n + k] = *d;
            mass[k * n + i] = *d;
        }
        let x = &data.local_pose[i];
        if model.parents[p] == NO_PARENT {
            carry_block_to_root(model, p, x, rows, w, i, end, mass);
        } else {
            let len = (end - i).div_ceil(LANES) * LANES;
            carry_block(x, rows, w, PAD + end - len, len);
        }
        hand_over(&mut data.ycrb, i, p, carry_inertia(x, &y), &mut carried);
    }
}

/// Body i's composite inertia: its own and its later children's (`ycrb[i]`) plus, if the
/// previous step of the backward pass was its first child i + 1, that child's carry
/// (`carried`), added last as `ycrb[i] += carried` would.
#[inline(always)]
fn composite(ycrb: &[Inertia], i: usize, carried: Option<Inertia>) -> Inertia {
    let mut y = ycrb[i];
    if let Some(c) = carried {
        y += c;
    }
    y
}

/// Hands body i's composite, carried to its parent p's frame (`yp`), to p: kept in a register
/// for the next step when p = i − 1 (a chain's every step), else summed into `ycrb[p]`.
/// The composites go from body to body with no store and reload between (a store of the
/// sum and a wider reload of it stalled the chain): alternated at a fixed state, the UR5's
/// composite pass 210 → 196 ns, its CRBA 290 → 274 ns, the Panda's 470 → 443 ns.
#[inline(always)]
fn hand_over(ycrb: &mut [Inertia], i: usize, p: usize, yp: Inertia, carried: &mut Option<Inertia>) {
    if p + 1 == i {
        *carried = Some(yp);
    } else {
        ycrb[p] += yp;
    }
}

/// Y S_i for joint i's axis in its own frame, as the six rows (ω, f) of the block.
#[inline(always)]
fn axis_force(model: &Model, i: usize, y: &Inertia) -> [f64; 6] {
    match model.kinds[i] {
        // S = (ω = e_z, v = 0): Y S = (I_O e_z, −h × e_z)
        JointKind::Revolute => [y.rot[(0, 2)], y.rot[(1, 2)], y.rot[(2, 2)], -y.h.y, y.h.x, 0.0],
        // S = (ω = 0, v = e_z): Y S = (h × e_z, m e_z)
        JointKind::Prismatic => [y.h.y, -y.h.x, 0.0, 0.0, 0.0, y.mass],
    }
}

/// The row of the block that holds S_iᵀ F: ω_z for a revolute joint, f_z for a prismatic one.
#[inline(always)]
fn axis_row(model: &Model, i: usize) -> usize {
    match model.kinds[i] {
        JointKind::Revolute => 2,
        JointKind::Prismatic => 5,
    }
}

/// The six rows of the block, each `len` entries from `start` (stride `w`).
#[inline(always)]
fn block_rows(rows: &mut [f64], w: usize, start: usize, len: usize) -> [&mut [f64]; 6] {
    let mut it = rows.chunks_exact_mut(w).map(|r| &mut r[start..start + len]);
    std::array::from_fn(|_| it.next().expect("six rows"))
}

/// The block's columns `start..start + len` (a whole number of [`LANES`]) carried by the force
/// transform `x` (f ↦ (R f_ω + t × R f_v, R f_v), as [`Transform::act_force`]), in place.
/// A block of one group of lanes (every block of the UR5, most of the Panda's) takes the
/// transform's entries straight from memory; a loop over several holds them in registers.
#[inline(always)]
fn carry_block(x: &Transform, rows: &mut [f64], w: usize, start: usize, len: usize) {
    let [ax, ay, az, lx, ly, lz] = block_rows(rows, w, start, len);
    fn lanes(s: &mut [f64]) -> impl Iterator<Item = &mut [f64; LANES]> {
        s.chunks_exact_mut(LANES).map(|c| <&mut [f64; LANES]>::try_from(c).expect("a lane"))
    }
    fn lane(s: &mut [f64]) -> &mut [f64; LANES] {
        s.try_into().expect("one group of lanes")
    }
    if len == LANES {
        carry_lanes(x, [lane(ax), lane(ay), lane(az), lane(lx), lane(ly), lane(lz)]);
        return;
    }
    let angular = lanes(ax).zip(lanes(ay)).zip(lanes(az));
    let linear = lanes(lx).zip(lanes(ly)).zip(lanes(lz));
    for (((ax, ay), az), ((lx, ly), lz)) in angular.zip(linear) {
        carry_lanes(x, [ax, ay, az, lx, ly, lz]);
    }
}

/// Four columns (ω, f) of the block, one per lane, carried by the force transform `x`.
#[inline(always)]
fn carry_lanes(x: &Transform, [ax, ay, az, lx, ly, lz]: [&mut [f64; LANES]; 6]) {
    let k = |v: f64| F64x4([v; LANES]);
    let r = |i: usize, j: usize| k(x.rot[(i, j)]);
    let rot = |i: usize, v0: F64x4, v1: F64x4, v2: F64x4| r(i, 0) * v0 + r(i, 1) * v1 + r(i, 2) * v2;
    let (tx, ty, tz) = (k(x.trans.x), k(x.trans.y), k(x.trans.z));
    let (a0, a1, a2) = (F64x4(*ax), F64x4(*ay), F64x4(*az));
    let (l0, l1, l2) = (F64x4(*lx), F64x4(*ly), F64x4(*lz));
    let (m0, m1, m2) = (rot(0, l0, l1, l2), rot(1, l0, l1, l2), rot(2, l0, l1, l2));
    *ax = (rot(0, a0, a1, a2) + (ty * m2 - tz * m1)).0;
    *ay = (rot(1, a0, a1, a2) + (tz * m0 - tx * m2)).0;
    *az = (rot(2, a0, a1, a2) + (tx * m1 - ty * m0)).0;
    (*lx, *ly, *lz) = (m0.0, m1.0, m2.0);
}

/// Row and column p (a root) of D over the block's columns `i..end`: S_pᵀ (X F_k) without the
/// rest of X F_k (ω_z = R₂·f_ω + t_x (R₁·f_v) − t_y (R₀·f_v), or f_z = R₂·f_v), into D_pk, D_kp.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn carry_block_to_root(
    model: &Model,
    p: usize,
    x: &Transform,
    rows: &mut [f64],
    w: usize,
    i: usize,
    end: usize,
    mass: &mut [f64],
) {
    let n = model.nv();
    let r = &x.rot;
    let t = &x.trans;
    let [ax, ay, az, lx, ly, lz] = block_rows(rows, w, PAD + i, end - i);
    let row = |k: usize, v0: f64, v1: f64, v2: f64| r[(k, 0)] * v0 + r[(k, 1)] * v1 + r[(k, 2)] * v2;
    let angular = ax.iter().zip(ay.iter()).zip(az.iter());
    let linear = lx.iter().zip(ly.iter()).zip(lz.iter());
    let revolute = model.kinds[p] == JointKind::Revolute;
    for (k, (((a0, a1), a2), ((l0, l1), l2))) in (i..end).zip(angular.zip(linear)) {
        let d = if revolute {
            row(2, *a0, *a1, *a2) + (t.x * row(1, *l0, *l1, *l2) - t.y * row(0, *l0, *l1, *l2))
        } else {
            row(2, *l0, *l1, *l2)
        };
        mass[p * n + k] = d;
        mass[k * n + p] = d;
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

/// The rest of D after [`crba_triangles`] in `convention`: in body coordinates it wrote both
/// triangles, in world coordinates the upper one.
fn complete(model: &Model, convention: Convention, mass: &mut [f64]) {
    match convention {
        Convention::Local => zero_across_branches(model, mass),
        Convention::World => mirror_upper(model, mass),
    }
}

/// The entries of D between joints on different branches, zero (none on a chain: every pair
/// of joints is then an ancestor and a descendant).
pub(crate) fn zero_across_branches(model: &Model, mass: &mut [f64]) {
    let n = model.nv();
    if 2 * ancestor_pairs(model) == n * n.saturating_sub(1) {
        return;
    }
    for c in 0..n {
        for r in model.subtree_end[c]..n {
            mass[c * n + r] = 0.0;
            mass[r * n + c] = 0.0;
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

/// A composite inertia in [`crba_kernel`]'s numbers: m, h and I_O as [`Inertia`] holds them
/// (all nine entries of I_O, read where [`crba_body`] reads them).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Composite<T> {
    mass: T,
    h: V3<T>,
    /// I_O, `rot[r][c]` the entry (r, c).
    rot: [V3<T>; 3],
}

/// [`crba_kernel`]'s per-body quantities: joint transforms, composites and the block's six
/// rows (stride nv). O(nv): D goes straight to the caller's rows.
#[derive(Clone, Debug)]
pub(crate) struct CrbaScratch<T> {
    x: Vec<Xf<T>>,
    y: Vec<Composite<T>>,
    rows: Vec<T>,
}

impl<T: Real> CrbaScratch<T> {
    /// Buffers for `n` joints.
    pub fn new(n: usize) -> Self {
        let z = T::splat(0.0);
        let x = Xf { cols: [[z; 3]; 3], trans: [z; 3] };
        Self { x: vec![x; n], y: vec![Composite { mass: z, h: [z; 3], rot: [[z; 3]; 3] }; n], rows: vec![z; 6 * n] }
    }
}

/// Whether [`crba`] takes body coordinates on `model` ([`crba_body`]), the form
/// [`crba_kernel`] twins.
pub(crate) fn takes_body_coordinates(model: &Model) -> bool {
    ancestor_pairs(model) <= WORLD_PAIRS_PER_JOINT * model.nv()
}

/// [`crba_body`] over [`Real`]: the same operations in the same order for every entry of D
/// (the joint transforms, [`axis_force`], [`carry_inertia`], each column's carry as
/// [`carry_lanes`] and the root's as [`carry_block_to_root`]), so each lane's D is the single
/// call's bit for bit where [`takes_body_coordinates`]. `store(k, d)` puts entry k of D
/// (column-major, k = c nv + r) for every lane; the entries across branches are left to the
/// caller ([`zero_across_branches`]).
#[inline(always)]
pub(crate) fn crba_kernel<T: Real>(
    model: &Model,
    out: &mut CrbaScratch<T>,
    q: impl Fn(usize) -> T,
    mut store: impl FnMut(usize, T),
) {
    let n = model.nv();
    let zero = T::splat(0.0);
    for i in 0..n {
        out.x[i] = joint_transform_of(model, i, q(i));
        let y = &model.inertias[i];
        let r = |a: usize, b: usize| T::splat(y.rot[(a, b)]);
        out.y[i] = Composite {
            mass: T::splat(y.mass),
            h: v3(&y.h),
            rot: [[r(0, 0), r(0, 1), r(0, 2)], [r(1, 0), r(1, 1), r(1, 2)], [r(2, 0), r(2, 1), r(2, 2)]],
        };
    }
    let rows = &mut out.rows;
    for i in (0..n).rev() {
        let y = out.y[i];
        let f = match model.kinds[i] {
            JointKind::Revolute => [y.rot[0][2], y.rot[1][2], y.rot[2][2], -y.h[1], y.h[0], zero],
            JointKind::Prismatic => [y.h[1], -y.h[0], zero, zero, zero, y.mass],
        };
        let axis = axis_row(model, i);
        let p = model.parents[i];
        if p == NO_PARENT {
            store(i * n + i, f[axis]);
            continue;
        }
        for (r, x) in f.into_iter().enumerate() {
            rows[r * n + i] = x;
        }
        let end = model.subtree_end[i];
        for k in i..end {
            let d = rows[axis * n + k];
            store(i * n + k, d);
            store(k * n + i, d);
        }
        let x = out.x[i];
        let rot = |k: usize, v0: T, v1: T, v2: T| x.cols[0][k] * v0 + x.cols[1][k] * v1 + x.cols[2][k] * v2;
        let [tx, ty, tz] = x.trans;
        if model.parents[p] == NO_PARENT {
            let revolute = model.kinds[p] == JointKind::Revolute;
            for k in i..end {
                let [a0, a1, a2, l0, l1, l2] = [0, 1, 2, 3, 4, 5].map(|r| rows[r * n + k]);
                let d = if revolute {
                    rot(2, a0, a1, a2) + (tx * rot(1, l0, l1, l2) - ty * rot(0, l0, l1, l2))
                } else {
                    rot(2, l0, l1, l2)
                };
                store(p * n + k, d);
                store(k * n + p, d);
            }
        } else {
            for k in i..end {
                let [a0, a1, a2, l0, l1, l2] = [0, 1, 2, 3, 4, 5].map(|r| rows[r * n + k]);
                let (m0, m1, m2) = (rot(0, l0, l1, l2), rot(1, l0, l1, l2), rot(2, l0, l1, l2));
                rows[k] = rot(0, a0, a1, a2) + (ty * m2 - tz * m1);
                rows[n + k] = rot(1, a0, a1, a2) + (tz * m0 - tx * m2);
                rows[2 * n + k] = rot(2, a0, a1, a2) + (tx * m1 - ty * m0);
                (rows[3 * n + k], rows[4 * n + k], rows[5 * n + k]) = (m0, m1, m2);
            }
        }
        let yp = carry_composite(&x, &y);
        let c = &mut out.y[p];
        c.mass = c.mass + yp.mass;
        c.h = add(c.h, yp.h);
        for (a, b) in c.rot.iter_mut().zip(&yp.rot) {
            *a = add(*a, *b);
        }
    }
}

/// [`carry_inertia`] over [`Real`], line for line.
#[inline(always)]
fn carry_composite<T: Real>(x: &Xf<T>, y: &Composite<T>) -> Composite<T> {
    let r = |a: usize, b: usize| x.cols[b][a];
    let p = x.trans;
    let i = &y.rot;
    let two = T::splat(2.0);
    let zz = i[2][2];
    let (a, b, d) = (i[0][0] - zz, i[1][0], i[1][1] - zz);
    let (c2, e2) = (two * i[2][0], two * i[2][1]);
    let k10 = r(1, 0) * a + r(1, 1) * b + r(1, 2) * c2;
    let k11 = r(1, 0) * b + r(1, 1) * d + r(1, 2) * e2;
    let k20 = r(2, 0) * a + r(2, 1) * b + r(2, 2) * c2;
    let k21 = r(2, 0) * b + r(2, 1) * d + r(2, 2) * e2;
    let (wy, wx) = (i[2][1], i[2][0]);
    let rw0 = r(0, 0) * wy - r(0, 1) * wx;
    let rw1 = r(1, 0) * wy - r(1, 1) * wx;
    let rw2 = r(2, 0) * wy - r(2, 1) * wx;
    let yx = k10 * r(0, 0) + k11 * r(0, 1) - rw2;
    let yy = k10 * r(1, 0) + k11 * r(1, 1);
    let zx = k20 * r(0, 0) + k21 * r(0, 1) + rw1;
    let zy = k20 * r(1, 0) + k21 * r(1, 1) - rw0;
    let zz2 = k20 * r(2, 0) + k21 * r(2, 1);
    let xx = a + d - yy - zz2;
    let u = mat_vec(&x.cols, y.h);
    let mp = scale(p, y.mass);
    let w = add(u, scale(mp, T::splat(0.5)));
    let diag = two * dot(w, p) + zz;
    let t = |k: usize, l: usize| w[k] * p[l] + p[k] * w[l];
    let (xx, yy, zz) = (xx + diag - t(0, 0), yy + diag - t(1, 1), zz2 + diag - t(2, 2));
    let (xy, xz, yz) = (yx - t(0, 1), zx - t(0, 2), zy - t(1, 2));
    Composite { mass: y.mass, h: add(u, mp), rot: [[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]] }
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
    let mut carried = None;
    for i in (0..n).rev() {
        let y = composite(&data.ycrb, i, carried.take());
        out[i] = axis_force(model, i, &y)[axis_row(model, i)];
        let p = model.parents[i];
        if p != NO_PARENT {
            hand_over(&mut data.ycrb, i, p, carry_inertia(&data.local_pose[i], &y), &mut carried);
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
    use crate::spatial::Vec3;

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
                crba_triangles(&model, &mut data, &q, convention);
                complete(&model, convention, data.mass.as_mut_slice());
                let plain = data.mass.clone();
                data.mass.fill(f64::NAN);
                // SAFETY: the CPU has AVX2 (checked above)
                unsafe { crba_triangles_avx2(&model, &mut data, &q, convention) };
                complete(&model, convention, data.mass.as_mut_slice());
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

    /// On forests (several roots, prismatic roots and leaves, arbitrary axes), in both
    /// conventions, column k of D is τ(q, 0, e_k) − τ(q, 0, 0) of the RNEA (an independent
    /// computation: D q̈ is the part of τ linear in q̈), to rounding; entries across trees zero.
    #[test]
    fn forests_match_the_rnea_columns() {
        use crate::model::{JointSpec, ModelBuilder};
        use crate::rng::SplitMix64;
        use crate::spatial::rot_rpy;
        let mut rng = SplitMix64::new(17);
        for n in [1, 2, 3, 5, 6, 9, 13] {
            let mut b = ModelBuilder::new("forest");
            for i in 0..n {
                let mut r = |lo: f64, hi: f64| rng.range(lo, hi);
                let placement = Transform::new(
                    rot_rpy(r(-3.0, 3.0), r(-3.0, 3.0), r(-3.0, 3.0)),
                    Vec3::new(r(-0.4, 0.4), r(-0.4, 0.4), r(-0.4, 0.4)),
                );
                let axis = Vec3::new(r(-1.0, 1.0), r(-1.0, 1.0), r(-1.0, 1.0) + 2.0);
                let parent = if i == 0 || r(0.0, 1.0) < 0.3 { None } else { Some((r(0.0, 1.0) * i as f64) as usize) };
                let name = format!("j{i}");
                let spec = if r(0.0, 1.0) < 0.3 {
                    JointSpec::prismatic(&name, parent, placement, axis)
                } else {
                    JointSpec::revolute(&name, parent, placement, axis)
                };
                let j = b.add_joint(spec).unwrap();
                let com = Vec3::new(r(-0.2, 0.2), r(-0.2, 0.2), r(-0.2, 0.2));
                let tensor = Mat3::new(0.3, 0.01, -0.02, 0.01, 0.25, 0.03, -0.02, 0.03, 0.2 + r(0.0, 0.1));
                b.add_inertia(Some(j), Transform::identity(), Inertia::from_com(1.0 + r(0.0, 1.0), com, tensor));
            }
            let model = b.build().unwrap();
            let mut data = Data::new(&model);
            let q: Vec<f64> = (0..n).map(|_| rng.range(-4.0, 4.0)).collect();
            let zero = vec![0.0; n];
            let bias = crate::dynamics::rnea(&model, &mut data, &q, &zero, &zero).to_vec();
            let mut columns = DMatrix::zeros(n, n);
            for k in 0..n {
                let mut e = zero.clone();
                e[k] = 1.0;
                let tau = crate::dynamics::rnea(&model, &mut data, &q, &zero, &e);
                for r in 0..n {
                    columns[(r, k)] = tau[r] - bias[r];
                }
            }
            for convention in [Convention::Local, Convention::World] {
                data.mass.fill(f64::NAN);
                let d = crba_in(&model, &mut data, &q, convention);
                assert!(
                    (d - &columns).norm() <= 1e-12 * (1.0 + columns.norm()),
                    "n = {n} {convention:?}: {d} vs {columns}"
                );
                for c in 0..n {
                    for r in 0..n {
                        assert_eq!(d[(r, c)], d[(c, r)], "n = {n} {convention:?}: symmetric");
                        if r >= model.subtree_end[c] && c >= model.subtree_end[r] {
                            assert_eq!(d[(r, c)], 0.0, "n = {n} {convention:?}: ({r}, {c}) across trees");
                        }
                    }
                }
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
