//! Batches: one algorithm over the rows of (N × nv) state arrays, four rows at a time.
//!
//! The kernel is the single call's own source ([`super::rnea`] is generic over
//! [`Real`](super::lanes::Real)), instantiated for four lanes of `f64`: each row's result is
//! bit for bit the single call's on that row (README, Speed). The ABA's single call keeps its
//! tuned `nalgebra` form (its locked joints and derivatives share that backward sweep); the
//! batch runs `aba::aba_kernel`, the same operations in the same order over
//! [`Real`](super::lanes::Real), held to the single call's bits by `tests/batch.rs`; the
//! CRBA's likewise (`crba::crba_kernel`, a twin of its body-coordinate form; on trees deep
//! enough for the world form, one single call per row). On x86-64 the lanes compile to
//! AVX2 when the CPU has it (detected at run time), to SSE2 otherwise; the rows past the
//! last multiple of four take the single call (the CRBA's, its kernel's `f64` instance: the
//! same numbers without an n × n matrix in [`BatchData`]). Single-threaded: a front end splits a large
//! batch into blocks of rows, one [`BatchData`] per worker.

use super::aba::{aba_kernel, AbaScratch};
use super::crba::{crba_kernel, takes_body_coordinates, zero_across_branches, CrbaScratch};
use super::gravity::{gravity_kernel, GravityScratch};
use super::lanes::{F64x4, Sv, Xf, V3};
use super::rnea::{rnea_kernel, RneaScratch};
use super::{aba, aba_with_drives, crba, drive_friction, gravity, rnea};
use crate::model::Model;
use crate::Data;

/// Rows per kernel call.
const LANES: usize = 4;

/// Scratch for the batch functions on one [`Model`]: the lanes' body quantities and a
/// [`Data`] for the rows past the last multiple of four. Build once, reuse for every call.
#[derive(Clone, Debug)]
pub struct BatchData {
    data: Data,
    lanes: Lanes,
    aba: AbaScratch<F64x4>,
    crba: CrbaScratch<F64x4>,
    crba_one: CrbaScratch<f64>,
}

impl BatchData {
    /// Buffers sized for `model` (O(nv) memory: no n × n matrices, except D for [`crba_batch`]
    /// on a tree deep enough for the CRBA to take world coordinates).
    pub fn new(model: &Model) -> Self {
        let n = model.nv();
        // the CRBA of deep trees (world coordinates) runs the single call, on D(q) in `data`
        let data = if takes_body_coordinates(model) { Data::without_matrices(model) } else { Data::new(model) };
        let (z, x) = (Sv::zero(), Xf { cols: [[F64x4([0.0; 4]); 3]; 3], trans: [F64x4([0.0; 4]); 3] });
        Self {
            data,
            aba: AbaScratch::new(n),
            crba: CrbaScratch::new(n),
            crba_one: CrbaScratch::new(n),
            lanes: Lanes {
                v: vec![z; n],
                a: vec![z; n],
                f: vec![z; n],
                x: vec![x; n],
                tau: vec![F64x4([0.0; 4]); n],
                m: vec![F64x4([0.0; 4]); n],
                h: vec![[F64x4([0.0; 4]); 3]; n],
            },
        }
    }
}

/// Four states' body velocities, accelerations, forces and poses, and their τ (the RNEA);
/// world poses in `x`, joint axes in `v`, composite (m, h) and g in `tau` (gravity).
#[derive(Clone, Debug)]
struct Lanes {
    v: Vec<Sv<F64x4>>,
    a: Vec<Sv<F64x4>>,
    f: Vec<Sv<F64x4>>,
    x: Vec<Xf<F64x4>>,
    tau: Vec<F64x4>,
    m: Vec<F64x4>,
    h: Vec<V3<F64x4>>,
}

impl RneaScratch<F64x4> for Lanes {
    #[inline(always)]
    fn motion(&self, i: usize) -> (Sv<F64x4>, Sv<F64x4>) {
        (self.v[i], self.a[i])
    }
    #[inline(always)]
    fn set_body(&mut self, i: usize, v: Sv<F64x4>, a: Sv<F64x4>, f: Sv<F64x4>, x: Xf<F64x4>) {
        (self.v[i], self.a[i], self.f[i], self.x[i]) = (v, a, f, x);
    }
    #[inline(always)]
    fn force_and_pose(&self, i: usize) -> (Sv<F64x4>, Xf<F64x4>) {
        (self.f[i], self.x[i])
    }
    #[inline(always)]
    fn add_force(&mut self, i: usize, f: Sv<F64x4>) {
        self.f[i] = self.f[i].plus(&f);
    }
    #[inline(always)]
    fn set_tau(&mut self, i: usize, tau: F64x4) {
        self.tau[i] = tau;
    }
}

impl GravityScratch<F64x4> for Lanes {
    #[inline(always)]
    fn pose(&self, i: usize) -> Xf<F64x4> {
        self.x[i]
    }
    #[inline(always)]
    fn set_pose(&mut self, i: usize, pose: Xf<F64x4>, s: Sv<F64x4>) {
        (self.x[i], self.v[i]) = (pose, s);
    }
    #[inline(always)]
    fn axis(&self, i: usize) -> Sv<F64x4> {
        self.v[i]
    }
    #[inline(always)]
    fn composite(&self, i: usize) -> (F64x4, V3<F64x4>) {
        (self.m[i], self.h[i])
    }
    #[inline(always)]
    fn set_composite(&mut self, i: usize, m: F64x4, h: V3<F64x4>) {
        (self.m[i], self.h[i]) = (m, h);
    }
    #[inline(always)]
    fn set_gravity(&mut self, i: usize, g: F64x4) {
        self.tau[i] = g;
    }
}

/// The number of rows of a batch, checking the arrays' lengths.
fn rows(model: &Model, arrays: &[(&str, usize)]) -> usize {
    let n = model.nv();
    let len = arrays[0].1;
    for &(name, l) in arrays {
        assert!(l == len && (n == 0 || l % n == 0), "{name}: wrong length: expected {len}, a multiple of {n}, got {l}");
    }
    len.checked_div(n).unwrap_or(0)
}

/// [`rnea`] over the rows of `q`, `qd`, `qdd` (each N × nv, row-major: len N · nv): row r of
/// `tau` (N × nv) is τ of row r, bit for bit the single call's. Allocation-free.
pub fn rnea_batch(model: &Model, data: &mut BatchData, q: &[f64], qd: &[f64], qdd: &[f64], tau: &mut [f64]) {
    let rows = rows(model, &[("q", q.len()), ("qd", qd.len()), ("qdd", qdd.len()), ("tau", tau.len())]);
    let n = model.nv();
    let full = rows / LANES * LANES;
    rnea_lanes(model, &mut data.lanes, &q[..full * n], &qd[..full * n], &qdd[..full * n], &mut tau[..full * n]);
    for r in full..rows {
        let row = r * n..(r + 1) * n;
        let t = rnea(model, &mut data.data, &q[row.clone()], &qd[row.clone()], &qdd[row.clone()]);
        tau[row].copy_from_slice(t);
    }
}

/// [`super::rnea_with_drives`] over the rows, as [`rnea_batch`]: each row bit for bit the
/// single call's. Allocation-free.
pub fn rnea_batch_with_drives(
    model: &Model,
    data: &mut BatchData,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    tau: &mut [f64],
) {
    rnea_batch(model, data, q, qd, qdd, tau);
    let n = model.nv();
    for (r, t) in tau.chunks_exact_mut(n.max(1)).enumerate() {
        // the single call's sum, in its order
        for i in 0..n {
            let k = r * n + i;
            t[i] += model.armature[i] * qdd[k] + drive_friction(model, i, qd[k]);
        }
    }
}

/// [`aba`] over the rows of `q`, `qd`, `tau` (each N × nv, row-major: len N · nv): row r of
/// `qdd` (N × nv) is q̈ of row r, bit for bit the single call's (the kernel is the single
/// call's operations in its order, four rows at a time). Allocation-free.
pub fn aba_batch(model: &Model, data: &mut BatchData, q: &[f64], qd: &[f64], tau: &[f64], qdd: &mut [f64]) {
    aba_rows(model, data, q, qd, tau, qdd, false);
}

/// [`super::aba_with_drives`] over the rows, as [`aba_batch`]: each row bit for bit the
/// single call's. Allocation-free.
pub fn aba_batch_with_drives(model: &Model, data: &mut BatchData, q: &[f64], qd: &[f64], tau: &[f64], qdd: &mut [f64]) {
    aba_rows(model, data, q, qd, tau, qdd, true);
}

fn aba_rows(model: &Model, data: &mut BatchData, q: &[f64], qd: &[f64], tau: &[f64], qdd: &mut [f64], drives: bool) {
    let rows = rows(model, &[("q", q.len()), ("qd", qd.len()), ("tau", tau.len()), ("qdd", qdd.len())]);
    let n = model.nv();
    let full = rows / LANES * LANES;
    let f = full * n;
    aba_lanes(model, &mut data.aba, [&q[..f], &qd[..f], &tau[..f]], &mut qdd[..f], drives);
    for r in full..rows {
        let row = r * n..(r + 1) * n;
        let (q, qd, tau) = (&q[row.clone()], &qd[row.clone()], &tau[row.clone()]);
        let out = if drives {
            aba_with_drives(model, &mut data.data, q, qd, tau)
        } else {
            aba(model, &mut data.data, q, qd, tau)
        };
        qdd[row].copy_from_slice(out);
    }
}

/// [`crba`] over the rows of `q` (N × nv, row-major): block r of `mass` (N × nv × nv, each
/// D row-major, `mass[r nv² + i nv + j]` = D_ij) is D of row r, bit for bit the single
/// call's. Where [`crba`] takes body coordinates (the UR5, the Panda, chains of up to 49
/// joints) four rows go at a time through a twin of its sweeps; on deeper trees each row is
/// one single call. Allocation-free.
pub fn crba_batch(model: &Model, data: &mut BatchData, q: &[f64], mass: &mut [f64]) {
    let n = model.nv();
    let rows = rows(model, &[("q", q.len())]);
    assert!(mass.len() == rows * n * n, "mass: wrong length: expected {} (N nv²), got {}", rows * n * n, mass.len());
    let nn = n * n;
    if !takes_body_coordinates(model) {
        for (q, out) in q.chunks_exact(n).zip(mass.chunks_exact_mut(nn)) {
            out.copy_from_slice(crba(model, &mut data.data, q).as_slice());
        }
        return;
    }
    let full = rows / LANES * LANES;
    crba_lanes(model, &mut data.crba, &q[..full * n], &mut mass[..full * nn]);
    // the rows past the last four: the kernel's f64 instance (the single call's numbers
    // without its n × n matrix)
    for r in full..rows {
        let out = &mut mass[r * nn..(r + 1) * nn];
        crba_kernel(model, &mut data.crba_one, |i| q[r * n + i], |k, d| out[k] = d);
        zero_across_branches(model, out);
    }
}

/// [`super::crba_with_drives`] over the rows, as [`crba_batch`]: N² J_m added to each
/// diagonal, each block bit for bit the single call's. Allocation-free.
pub fn crba_batch_with_drives(model: &Model, data: &mut BatchData, q: &[f64], mass: &mut [f64]) {
    crba_batch(model, data, q, mass);
    let n = model.nv();
    for d in mass.chunks_exact_mut((n * n).max(1)) {
        for i in 0..n {
            d[i * n + i] += model.armature[i];
        }
    }
}

/// [`crba_kernel`] over rows in groups of four, AVX2 when the CPU has it.
fn crba_lanes(model: &Model, s: &mut CrbaScratch<F64x4>, q: &[f64], mass: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, the one feature the function is compiled for
        return unsafe { crba_lanes_avx2(model, s, q, mass) };
    }
    crba_groups(model, s, q, mass)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn crba_lanes_avx2(model: &Model, s: &mut CrbaScratch<F64x4>, q: &[f64], mass: &mut [f64]) {
    crba_groups(model, s, q, mass)
}

#[inline(always)]
fn crba_groups(model: &Model, s: &mut CrbaScratch<F64x4>, q: &[f64], mass: &mut [f64]) {
    let n = model.nv();
    if n == 0 {
        return;
    }
    let nn = n * n;
    for (g, out) in mass.chunks_exact_mut(LANES * nn).enumerate() {
        let q = &q[g * LANES * n..(g + 1) * LANES * n];
        // D is symmetric with both triangles stored: the column-major index is the row-major one's twin
        crba_kernel(
            model,
            s,
            |i| gather(q, n, i),
            |k, d| {
                for (l, x) in d.0.iter().enumerate() {
                    out[l * nn + k] = *x;
                }
            },
        );
        for d in out.chunks_exact_mut(nn) {
            zero_across_branches(model, d);
        }
    }
}

/// [`aba_kernel`] over rows in groups of four (each of `x` = q, q̇, τ of len a multiple of
/// 4 nv), AVX2 when the CPU has it.
fn aba_lanes(model: &Model, s: &mut AbaScratch<F64x4>, x: [&[f64]; 3], qdd: &mut [f64], drives: bool) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, the one feature the function is compiled for
        return unsafe { aba_lanes_avx2(model, s, x, qdd, drives) };
    }
    aba_groups(model, s, x, qdd, drives)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn aba_lanes_avx2(model: &Model, s: &mut AbaScratch<F64x4>, x: [&[f64]; 3], qdd: &mut [f64], drives: bool) {
    aba_groups(model, s, x, qdd, drives)
}

#[inline(always)]
fn aba_groups(model: &Model, s: &mut AbaScratch<F64x4>, [q, qd, tau]: [&[f64]; 3], qdd: &mut [f64], drives: bool) {
    let n = model.nv();
    if n == 0 {
        return;
    }
    for (g, out) in qdd.chunks_exact_mut(LANES * n).enumerate() {
        let at = g * LANES * n..(g + 1) * LANES * n;
        let (q, qd, tau) = (&q[at.clone()], &qd[at.clone()], &tau[at]);
        aba_kernel(model, s, |i| gather(q, n, i), |i| gather(qd, n, i), |i| gather(tau, n, i), drives);
        scatter(&s.qdd, n, out);
    }
}

/// The kernel over rows in groups of four (`q.len()` a multiple of 4 nv), AVX2 when the CPU
/// has it.
fn rnea_lanes(model: &Model, lanes: &mut Lanes, q: &[f64], qd: &[f64], qdd: &[f64], tau: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above
        return unsafe { rnea_lanes_avx2(model, lanes, q, qd, qdd, tau) };
    }
    rnea_groups(model, lanes, q, qd, qdd, tau)
}

/// [`rnea_groups`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn rnea_lanes_avx2(model: &Model, lanes: &mut Lanes, q: &[f64], qd: &[f64], qdd: &[f64], tau: &mut [f64]) {
    rnea_groups(model, lanes, q, qd, qdd, tau)
}

#[inline(always)]
fn rnea_groups(model: &Model, lanes: &mut Lanes, q: &[f64], qd: &[f64], qdd: &[f64], tau: &mut [f64]) {
    let n = model.nv();
    if n == 0 {
        return;
    }
    for (g, out) in tau.chunks_exact_mut(LANES * n).enumerate() {
        let at = g * LANES * n;
        let (q, qd, qdd) = (&q[at..at + LANES * n], &qd[at..at + LANES * n], &qdd[at..at + LANES * n]);
        rnea_kernel(model, lanes, |i| gather(q, n, i), |i| gather(qd, n, i), |i| gather(qdd, n, i));
        scatter(&lanes.tau, n, out);
    }
}

/// [`gravity`] over the rows of `q` (N × nv, row-major): row r of `g` (N × nv) is g(q) of
/// row r, bit for bit the single call's. Allocation-free.
pub fn gravity_batch(model: &Model, data: &mut BatchData, q: &[f64], g: &mut [f64]) {
    let rows = rows(model, &[("q", q.len()), ("g", g.len())]);
    let n = model.nv();
    let full = rows / LANES * LANES;
    gravity_lanes(model, &mut data.lanes, &q[..full * n], &mut g[..full * n]);
    for r in full..rows {
        let row = r * n..(r + 1) * n;
        g[row.clone()].copy_from_slice(gravity(model, &mut data.data, &q[row]));
    }
}

/// The gravity kernel over rows in groups of four, AVX2 when the CPU has it.
fn gravity_lanes(model: &Model, lanes: &mut Lanes, q: &[f64], g: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2, checked just above
        return unsafe { gravity_lanes_avx2(model, lanes, q, g) };
    }
    gravity_groups(model, lanes, q, g)
}

/// [`gravity_groups`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn gravity_lanes_avx2(model: &Model, lanes: &mut Lanes, q: &[f64], g: &mut [f64]) {
    gravity_groups(model, lanes, q, g)
}

#[inline(always)]
fn gravity_groups(model: &Model, lanes: &mut Lanes, q: &[f64], g: &mut [f64]) {
    let n = model.nv();
    if n == 0 {
        return;
    }
    for (k, out) in g.chunks_exact_mut(LANES * n).enumerate() {
        let q = &q[k * LANES * n..(k + 1) * LANES * n];
        gravity_kernel(model, lanes, |i| gather(q, n, i));
        scatter(&lanes.tau, n, out);
    }
}

/// Joint i of the four rows of `x` (4 × n).
#[inline(always)]
fn gather(x: &[f64], n: usize, i: usize) -> F64x4 {
    F64x4([x[i], x[n + i], x[2 * n + i], x[3 * n + i]])
}

/// The lanes' per-joint results into the four rows of `out` (4 × n).
#[inline(always)]
fn scatter(lanes: &[F64x4], n: usize, out: &mut [f64]) {
    for (i, t) in lanes.iter().enumerate() {
        for (l, x) in t.0.iter().enumerate() {
            out[l * n + i] = *x;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::rnea::tests::random_tree;
    use crate::rng::SplitMix64;

    /// The portable build of the lanes (what a CPU without AVX2 runs) is the single call to
    /// the bit as well; tests/batch.rs covers the path the CPU detects.
    #[test]
    fn the_portable_lanes_are_the_single_calls_to_the_bit() {
        let mut rng = SplitMix64::new(4);
        for n in [1, 3, 6, 7] {
            let model = random_tree(&mut rng, n);
            let rows = 8;
            let mut x = || (0..rows * n).map(|k| rng.range(-10.0, 10.0) * [1.0, 1e6][k % 2]).collect::<Vec<f64>>();
            let (q, qd, qdd) = (x(), x(), x());
            let mut lanes = BatchData::new(&model).lanes;
            let (mut tau, mut g) = (vec![0.0; rows * n], vec![0.0; rows * n]);
            rnea_groups(&model, &mut lanes, &q, &qd, &qdd, &mut tau);
            gravity_groups(&model, &mut lanes, &q, &mut g);
            let mut data = Data::new(&model);
            for r in 0..rows {
                let row = r * n..(r + 1) * n;
                let one = rnea(&model, &mut data, &q[row.clone()], &qd[row.clone()], &qdd[row.clone()]).to_vec();
                assert_eq!(
                    tau[row.clone()].iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                    one.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
                );
                let one = gravity(&model, &mut data, &q[row.clone()]).to_vec();
                assert_eq!(
                    g[row].iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                    one.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
                );
            }
        }
    }
}
