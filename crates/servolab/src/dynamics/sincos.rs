//! sin and cos of a joint angle together, inline: a joint transform needs both, and the C
//! library's `sincos` (about 110 instructions a call under callgrind) was 15 % of the CRBA
//! on the UR5 and 6 % of the ABA.
//!
//! The method is fdlibm's (Sun Microsystems, 1993; FreeBSD's `k_sin.c`, `k_cos.c` and the
//! medium case of `e_rem_pio2.c`): x = k π/2 + r with |r| ≤ π/4 by Cody–Waite reduction
//! against π/2 split in three parts of 33 bits, then fdlibm's minimax polynomials on r
//! (their error below 2⁻⁵⁸ on |r| ≤ π/4) and the quadrant k mod 4. For |x| < 2²⁰ the result is
//! within about one unit in the last place of the correctly rounded value (the test sweeps
//! it against the C library); beyond that, and for non-finite x, the C library's own.

// fdlibm's constants as it prints them (each rounds to the double fdlibm uses)
#![allow(clippy::excessive_precision)]

use super::lanes::{F64x4, Real};

/// Past this |x| the three-part reduction loses accuracy: the C library's `sin_cos` instead.
const MEDIUM: f64 = 1_048_576.0; // 2²⁰

// 2/π and fdlibm's π/2 = PIO2_1 + PIO2_2 + PIO2_3 (33 + 33 + 53 bits)
const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
const PIO2_1: f64 = 1.57079632673412561417e+00;
const PIO2_2: f64 = 6.07710050630396597660e-11;
const PIO2_3: f64 = 2.02226624871116645580e-21;
// k = x 2/π rounded to nearest: adding and taking away 1.5 · 2⁵² rounds in the FPU
// (|x 2/π| < 2²⁰), where `f64::round` is a call into libm
const ROUNDER: f64 = 6_755_399_441_055_744.0;

/// (sin x, cos x). The quadrant is applied without a branch, by selects and sign-bit flips,
/// as [`sin_cos_x4`] does lane by lane (the same numbers bit for bit): a branch per quadrant
/// (a `match`, a jump table) missed about one call in two on the random states of
/// `servolab bench`, about 15 cycles each. For |x| ≤ π/4 (fdlibm's first case) r = x
/// without the reduction; the compiler makes that one select a branch, which the
/// latency-bound ABA and closed-loop step gain by (4–5 % and 6–10 % against no branch).
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() >= MEDIUM {
        return x.sin_cos();
    }
    let (r, quadrant) = reduce(x);
    let (s, c) = (kernel_sin(r), kernel_cos(r));
    quadrant_of(quadrant, s, c)
}

/// x = k π/2 + r with |r| ≤ π/4, for |x| < 2²⁰: (r, k mod 4); for |x| ≤ π/4 (fdlibm's first
/// case) r = x and quadrant 0, without the reduction.
#[inline(always)]
fn reduce(x: f64) -> (f64, u64) {
    // t = k + 1.5 · 2⁵² has ulp 1: its low mantissa bits are those of k + 2⁵¹, so
    // t's bits & 3 = k mod 4, without a conversion
    let t = x * INV_PIO2 + ROUNDER;
    let k = t - ROUNDER;
    // k < 2²⁰ and 33-bit constants: k PIO2_1 and k PIO2_2 are exact, and so is x − k PIO2_1
    // (Sterbenz: the two are within a factor 2)
    let reduced = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_3;
    let small = x.abs() <= std::f64::consts::FRAC_PI_4;
    (if small { x } else { reduced }, if small { 0 } else { t.to_bits() & 3 })
}

/// (sin, cos) of k π/2 + r from (sin r, cos r) and k mod 4: quadrant 0: (s, c), 1: (c, −s),
/// 2: (−s, −c), 3: (−c, s); odd quadrants swap, sin is negated in 2 and 3, cos in 1 and 2
/// (the sign bit flipped, which is what `-x` does).
#[inline(always)]
fn quadrant_of(quadrant: u64, s: f64, c: f64) -> (f64, f64) {
    let (a, b) = if quadrant & 1 == 1 { (c, s) } else { (s, c) };
    (f64::from_bits(a.to_bits() ^ ((quadrant & 2) << 62)), f64::from_bits(b.to_bits() ^ (((quadrant + 1) & 2) << 62)))
}

/// sin r for |r| ≤ π/4 (fdlibm's `__kernel_sin` with no tail), in every lane.
#[inline(always)]
fn kernel_sin<T: Real>(x: T) -> T {
    const S1: f64 = -1.66666666666666324348e-01;
    const S2: f64 = 8.33333333332248946124e-03;
    const S3: f64 = -1.98412698298579493134e-04;
    const S4: f64 = 2.75573137070700676789e-06;
    const S5: f64 = -2.50507602534068634195e-08;
    const S6: f64 = 1.58969099521155010221e-10;
    let k = T::splat;
    let z = x * x;
    let w = z * z;
    let r = k(S2) + z * (k(S3) + z * k(S4)) + z * w * (k(S5) + z * k(S6));
    let v = z * x;
    x + v * (k(S1) + z * r)
}

/// cos r for |r| ≤ π/4 (fdlibm's `__kernel_cos` with no tail), in every lane.
#[inline(always)]
fn kernel_cos<T: Real>(x: T) -> T {
    const C1: f64 = 4.16666666666666019037e-02;
    const C2: f64 = -1.38888888888741095749e-03;
    const C3: f64 = 2.48015872894767294178e-05;
    const C4: f64 = -2.75573143513906633035e-07;
    const C5: f64 = 2.08757232129817482790e-09;
    const C6: f64 = -1.13596475577881948265e-11;
    let k = T::splat;
    let z = x * x;
    let w = z * z;
    let r = z * (k(C1) + z * (k(C2) + z * k(C3))) + w * w * (k(C4) + z * (k(C5) + z * k(C6)));
    let hz = k(0.5) * z;
    let w = k(1.0) - hz;
    w + (((k(1.0) - w) - hz) + z * r)
}

/// [`sin_cos`] in each of four lanes, bit for bit: its steps and selects lane by lane, and
/// when a lane needs the C library (NaN, |x| ≥ 2²⁰) all four take the scalar path.
#[inline(always)]
pub(crate) fn sin_cos_x4(x: F64x4) -> (F64x4, F64x4) {
    let xs = x.0;
    if xs.iter().any(|x| x.is_nan() || x.abs() >= MEDIUM) {
        let mut s = [0.0; 4];
        let mut c = [0.0; 4];
        for l in 0..4 {
            (s[l], c[l]) = sin_cos(xs[l]);
        }
        return (F64x4(s), F64x4(c));
    }
    let mut r = [0.0; 4];
    let mut quadrant = [0u64; 4];
    for l in 0..4 {
        (r[l], quadrant[l]) = reduce(xs[l]);
    }
    let r = F64x4(r);
    let (s, c) = (kernel_sin(r).0, kernel_cos(r).0);
    let mut so = [0.0; 4];
    let mut co = [0.0; 4];
    for l in 0..4 {
        (so[l], co[l]) = quadrant_of(quadrant[l], s[l], c[l]);
    }
    (F64x4(so), F64x4(co))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Within 2 units in the last place of the C library's (itself correctly rounded to
    /// within 1 ulp) on a dense sweep of joint angles, at the quadrant boundaries, at large
    /// and tiny arguments; the C library's own past 2²⁰ and for non-finite x.
    #[test]
    fn agrees_with_the_c_library() {
        let ulps = |a: f64, b: f64| {
            if a == b {
                return 0.0;
            }
            (a - b).abs() / (f64::EPSILON * a.abs().max(b.abs()).max(f64::MIN_POSITIVE))
        };
        let mut xs: Vec<f64> = (-400_000..=400_000).map(|k| k as f64 * 2.5e-4).collect(); // ±100 rad
        for k in -64..=64 {
            let b = k as f64 * std::f64::consts::FRAC_PI_4;
            xs.extend([b, b.next_up(), b.next_down(), b + 1e-9, b - 1e-9]);
        }
        xs.extend([0.0, -0.0, 1e-300, -1e-20, 1e-8, 12345.678, -98765.4321, 1_048_575.0, 2e6, -3.3e10]);
        let mut worst = (0.0f64, 0.0f64);
        for &x in &xs {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            // near a zero of sin or cos the relative error is no measure: compare to 1 ulp of 1
            let es = ulps(s, s0).min((s - s0).abs() / f64::EPSILON);
            let ec = ulps(c, c0).min((c - c0).abs() / f64::EPSILON);
            worst = (worst.0.max(es), worst.1.max(ec));
            assert!(es <= 2.0 && ec <= 2.0, "x = {x:e}: ({s:e}, {c:e}) vs ({s0:e}, {c0:e})");
        }
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan(), "{x}");
        }
        // and the identity, to rounding
        for &x in xs.iter().step_by(97) {
            let (s, c) = sin_cos(x);
            assert!((s * s + c * c - 1.0).abs() <= 4.0 * f64::EPSILON, "x = {x}");
        }
        assert!(worst.0 <= 2.0 && worst.1 <= 2.0, "{worst:?}");
    }

    /// The lanes give the scalar's numbers bit for bit: across |x| ≤ π/4 (the scalar's own case,
    /// the lanes' k = 0) and its edges, the quadrant boundaries, signed zeros, the C library's
    /// range, with the lanes mixed.
    #[test]
    fn lanes_are_the_scalar_bit_for_bit() {
        let mut xs: Vec<f64> = (-20_000..=20_000).map(|k| k as f64 * 1.1e-3).collect();
        for k in -16..=16 {
            let b = k as f64 * std::f64::consts::FRAC_PI_4;
            xs.extend([b, b.next_up(), b.next_down()]);
        }
        xs.extend([0.0, -0.0, 1e-300, -5e-324, 1_048_575.9, 1_048_576.0, f64::NAN, f64::INFINITY]);
        for (i, chunk) in xs.chunks(4).enumerate() {
            let mut lanes = [0.3; 4];
            lanes[..chunk.len()].copy_from_slice(chunk);
            lanes.rotate_left(i % 4);
            let (s, c) = sin_cos_x4(F64x4(lanes));
            for l in 0..4 {
                let (s0, c0) = sin_cos(lanes[l]);
                assert_eq!((s.0[l].to_bits(), c.0[l].to_bits()), (s0.to_bits(), c0.to_bits()), "x = {:e}", lanes[l]);
            }
        }
    }
}
