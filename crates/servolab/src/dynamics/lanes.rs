//! The numbers the dynamics kernels are generic over: `f64` (one state) and [`F64x4`] (four
//! states side by side, one per lane), so a batch runs the single call's source four rows at
//! a time ([`super::batch`]).
//!
//! Bit for bit: every [`F64x4`] operation is the `f64` one lane by lane (IEEE 754 rounds each
//! `+ − × ÷` the same in any lane; Rust never fuses a multiply and an add on its own, and no
//! `mul_add` is used), and [`Real::sin_cos`] turns the scalar algorithm's branches into
//! per-lane selects. A kernel written once over [`Real`] thus gives in each lane exactly what
//! its `f64` instance gives for that lane's state.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// `f64` or four of them: what the generic kernels compute with.
pub(crate) trait Real:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// The same number in every lane.
    fn splat(x: f64) -> Self;
    /// (sin x, cos x) as [`super::sincos::sin_cos`], in every lane.
    fn sin_cos(self) -> (Self, Self);
    /// `f` of each lane.
    fn map(self, f: impl Fn(f64) -> f64) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        super::sincos::sin_cos(self)
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        f(self)
    }
}

/// Four `f64`, one per lane; the arithmetic is lane by lane (on x86-64 compiled to AVX2
/// where the CPU has it, [`super::batch`]).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct F64x4(pub [f64; 4]);

/// The lane-by-lane `impl` of a binary operator.
macro_rules! lane_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl $tr for F64x4 {
            type Output = F64x4;
            #[inline(always)]
            fn $f(self, o: F64x4) -> F64x4 {
                let (a, b) = (self.0, o.0);
                F64x4([a[0] $op b[0], a[1] $op b[1], a[2] $op b[2], a[3] $op b[3]])
            }
        }
    };
}

lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl Neg for F64x4 {
    type Output = F64x4;
    #[inline(always)]
    fn neg(self) -> F64x4 {
        let a = self.0;
        F64x4([-a[0], -a[1], -a[2], -a[3]])
    }
}

impl Real for F64x4 {
    #[inline(always)]
    fn splat(x: f64) -> Self {
        F64x4([x; 4])
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        super::sincos::sin_cos_x4(self)
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        F64x4(self.0.map(f))
    }
}

/// A 3-vector of [`Real`]s.
pub(crate) type V3<T> = [T; 3];

/// A spatial vector (angular, linear) of [`Real`]s: a motion (ω, v) or a force (n, f).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Sv<T> {
    pub ang: V3<T>,
    pub lin: V3<T>,
}

/// A rigid transform of [`Real`]s (as [`crate::spatial::Transform`]): `rot` by columns.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Xf<T> {
    pub cols: [V3<T>; 3],
    pub trans: V3<T>,
}

/// The 3-vector of `nalgebra`'s.
#[inline(always)]
pub(crate) fn v3<T: Real>(v: &crate::spatial::Vec3) -> V3<T> {
    [T::splat(v.x), T::splat(v.y), T::splat(v.z)]
}

/// Column j of a `nalgebra` 3×3 matrix.
#[inline(always)]
pub(crate) fn col3<T: Real>(m: &crate::spatial::Mat3, j: usize) -> V3<T> {
    [T::splat(m[(0, j)]), T::splat(m[(1, j)]), T::splat(m[(2, j)])]
}

/// a + b, component-wise.
#[inline(always)]
pub(crate) fn add<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// a − b, component-wise.
#[inline(always)]
pub(crate) fn sub<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// a s, component-wise.
#[inline(always)]
pub(crate) fn scale<T: Real>(a: V3<T>, s: T) -> V3<T> {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// a × b, in `nalgebra`'s order of operations.
#[inline(always)]
pub(crate) fn cross<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// a · b, in `nalgebra`'s order for 3-vectors: (a₀b₀ + a₁b₁) + a₂b₂.
#[inline(always)]
pub(crate) fn dot<T: Real>(a: V3<T>, b: V3<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// M x for M by columns, in `nalgebra`'s order (its `gemv`: column 0 times x₀, then each
/// further column added).
#[inline(always)]
pub(crate) fn mat_vec<T: Real>(m: &[V3<T>; 3], x: V3<T>) -> V3<T> {
    let row = |i: usize| m[0][i] * x[0] + m[1][i] * x[1] + m[2][i] * x[2];
    [row(0), row(1), row(2)]
}

/// Mᵀ x for M by columns, in `nalgebra`'s order for `m.transpose() * x`.
#[inline(always)]
pub(crate) fn mat_t_vec<T: Real>(m: &[V3<T>; 3], x: V3<T>) -> V3<T> {
    let row = |i: usize| m[i][0] * x[0] + m[i][1] * x[1] + m[i][2] * x[2];
    [row(0), row(1), row(2)]
}

impl<T: Real> Xf<T> {
    /// `Transform::compose`: self ∘ other, the rotation's columns R₁ r₂ⱼ as `nalgebra`'s
    /// `gemm` (one `gemv` per column).
    #[inline(always)]
    pub fn compose(&self, o: &Xf<T>) -> Xf<T> {
        let cols = [mat_vec(&self.cols, o.cols[0]), mat_vec(&self.cols, o.cols[1]), mat_vec(&self.cols, o.cols[2])];
        Xf { cols, trans: add(mat_vec(&self.cols, o.trans), self.trans) }
    }

    /// `Transform::inv_act_motion`: a motion in the parent's coordinates in the child's.
    #[inline(always)]
    pub fn inv_act_motion(&self, m: &Sv<T>) -> Sv<T> {
        Sv { ang: mat_t_vec(&self.cols, m.ang), lin: mat_t_vec(&self.cols, sub(m.lin, cross(self.trans, m.ang))) }
    }

    /// `Transform::act_force`: a force in the child's coordinates in the parent's.
    #[inline(always)]
    pub fn act_force(&self, f: &Sv<T>) -> Sv<T> {
        let lin = mat_vec(&self.cols, f.lin);
        Sv { ang: add(mat_vec(&self.cols, f.ang), cross(self.trans, lin)), lin }
    }
}

impl<T: Real> Sv<T> {
    /// Zero in every component.
    #[inline(always)]
    pub fn zero() -> Self {
        let z = T::splat(0.0);
        Sv { ang: [z; 3], lin: [z; 3] }
    }

    /// `Motion::cross_force`: self ×* f.
    #[inline(always)]
    pub fn cross_force(&self, f: &Sv<T>) -> Sv<T> {
        Sv { ang: add(cross(self.ang, f.ang), cross(self.lin, f.lin)), lin: cross(self.ang, f.lin) }
    }

    /// self + o.
    #[inline(always)]
    pub fn plus(&self, o: &Sv<T>) -> Sv<T> {
        Sv { ang: add(self.ang, o.ang), lin: add(self.lin, o.lin) }
    }
}

/// `Inertia::apply`, the momentum I v of a model's body inertia.
#[inline(always)]
pub(crate) fn apply_inertia<T: Real>(y: &crate::spatial::Inertia, v: &Sv<T>) -> Sv<T> {
    let r = &y.rot;
    let cols = [col3::<T>(r, 0), col3::<T>(r, 1), col3::<T>(r, 2)];
    let h = v3::<T>(&y.h);
    Sv { ang: add(mat_vec(&cols, v.ang), cross(h, v.lin)), lin: sub(scale(v.lin, T::splat(y.mass)), cross(h, v.ang)) }
}

/// A 6-vector `[lin; ang]` of [`Real`]s, as the articulated-body algorithm's `Vector6`.
pub(crate) type V6<T> = [T; 6];

/// The dot product of two 6-vectors as a tree, ((a₀b₀ + a₁b₁) + (a₂b₂ + a₃b₃)) + (a₄b₄ + a₅b₅):
/// the ABA's order (`aba::dot6v`), three additions deep.
#[inline(always)]
pub(crate) fn dot6<T: Real>(a: &V6<T>, b: &V6<T>) -> T {
    let e = |k: usize| a[k] * b[k];
    ((e(0) + e(1)) + (e(2) + e(3))) + (e(4) + e(5))
}

impl<T: Real> Sv<T> {
    /// `Motion::cross`: self × m.
    #[inline(always)]
    pub fn cross_motion(&self, m: &Sv<T>) -> Sv<T> {
        Sv { ang: cross(self.ang, m.ang), lin: add(cross(self.ang, m.lin), cross(self.lin, m.ang)) }
    }

    /// `Motion::scaled`: self s.
    #[inline(always)]
    pub fn scaled(&self, s: T) -> Sv<T> {
        Sv { ang: scale(self.ang, s), lin: scale(self.lin, s) }
    }

    /// As `[lin; ang]` (`Motion::to_vector`).
    #[inline(always)]
    pub fn to_v6(self) -> V6<T> {
        [self.lin[0], self.lin[1], self.lin[2], self.ang[0], self.ang[1], self.ang[2]]
    }
}
