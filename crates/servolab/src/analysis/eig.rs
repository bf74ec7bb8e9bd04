//! Small dense eigenvalue kernels: LAPACK's balancing (`dgebal`), its standardised 2×2 Schur
//! step (`dlanv2`), and EISPACK's Francis double-shift QR (`hqr`) for the eigenvalues of an
//! upper Hessenberg matrix — for companion matrices, and [`eigenvalues`] of any real square
//! matrix (the linearized loops, the LQR's closed loop).
//!
//! `gebal` and `dlanv2` are line-by-line ports of LAPACK 3.12 (the routines numpy/scipy call
//! through OpenBLAS), so that the time grid of [`super::default_time_grid`] sees the same
//! balanced matrix and, for 2×2 blocks, bit-for-bit the same eigenvalues as python-control.

use super::Complex;
use nalgebra::DMatrix;

/// The eigenvalues of a square real matrix, sorted by (real part, imaginary part): LAPACK's
/// balancing, a Hessenberg reduction and EISPACK's Francis QR (`hqr`). NaN entries (and a QR
/// that does not converge) give NaN eigenvalues.
pub fn eigenvalues(a: &DMatrix<f64>) -> Vec<Complex> {
    let n = a.nrows();
    assert_eq!(n, a.ncols(), "eigenvalues: a square matrix");
    if n == 0 {
        return Vec::new();
    }
    if !a.iter().all(|x| x.is_finite()) {
        return vec![Complex::new(f64::NAN, f64::NAN); n];
    }
    let bal = gebal(a, true);
    let h = nalgebra::linalg::Hessenberg::new(bal.b).h();
    // hqr reads the matrix row-major
    let mut buf: Vec<f64> = (0..n * n).map(|k| h[(k / n, k % n)]).collect();
    let mut ev = hqr(&mut buf, n)
        .or_else(|| {
            // rare: 60 iterations were not enough; nalgebra's Schur form with a larger budget
            nalgebra::linalg::Schur::try_new(a.clone(), f64::EPSILON, 100_000)
                .map(|s| s.complex_eigenvalues().as_slice().to_vec())
        })
        .unwrap_or_else(|| vec![Complex::new(f64::NAN, f64::NAN); n]);
    super::poly::sort_roots(&mut ev);
    ev
}

/// A balanced matrix b = D⁻¹ Pᵀ A P D (LAPACK `dgebal`, job 'B' or 'S').
#[derive(Clone, Debug)]
pub(crate) struct Balanced {
    /// The balanced matrix b.
    pub b: DMatrix<f64>,
    /// D's diagonal (1 outside `lo..=hi`, a power of 2 inside).
    pub d: Vec<f64>,
    /// First row/column of the non-isolated block (0-based ILO − 1).
    pub lo: usize,
    /// Last row/column of the non-isolated block (0-based IHI − 1).
    pub hi: usize,
    /// b's row/column i is A's row/column `perm[i]` (scipy's `matrix_balance` `perm`).
    pub perm: Vec<usize>,
}

const SCLFAC: f64 = 2.0;
const FACTOR: f64 = 0.95;

/// LAPACK 3.12 `dgebal`: permutes rows/columns that isolate eigenvalues to the ends
/// (when `permute`), then scales the rest by powers of 2 so that row and column 2-norms
/// are close. `a` must be square and finite.
pub(crate) fn gebal(a: &DMatrix<f64>, permute: bool) -> Balanced {
    let n = a.nrows();
    let mut b = a.clone();
    let mut d = vec![1.0; n];
    let mut perm: Vec<usize> = (0..n).collect();
    if n == 0 {
        return Balanced { b, d, lo: 0, hi: 0, perm };
    }
    let mut k = 0usize;
    let mut l = n - 1;
    if permute {
        // rows isolating an eigenvalue go to the bottom
        let mut noconv = true;
        while noconv {
            noconv = false;
            let l_start = l;
            for i in (0..=l_start).rev() {
                if i > l {
                    continue;
                }
                let canswap = (0..=l).all(|j| j == i || b[(i, j)] == 0.0);
                if canswap {
                    if i != l {
                        b.swap_columns(i, l); // rows 0..=l of the columns (below is zero)
                        for c in k..n {
                            b.swap((i, c), (l, c));
                        }
                        perm.swap(i, l);
                    }
                    noconv = true;
                    if l == 0 {
                        return Balanced { b, d, lo: 0, hi: 0, perm };
                    }
                    l -= 1;
                }
            }
        }
        // columns isolating an eigenvalue go to the left
        let mut noconv = true;
        while noconv {
            noconv = false;
            let k_start = k;
            for j in k_start..=l {
                let canswap = (k..=l).all(|i| i == j || b[(i, j)] == 0.0);
                if canswap {
                    if j != k {
                        for r in 0..=l {
                            b.swap((r, j), (r, k));
                        }
                        for c in k..n {
                            b.swap((j, c), (k, c));
                        }
                        perm.swap(j, k);
                    }
                    noconv = true;
                    k += 1;
                }
            }
        }
    }
    // scaling of rows/columns k..=l
    let sfmin1 = f64::MIN_POSITIVE / f64::EPSILON;
    let sfmax1 = 1.0 / sfmin1;
    let sfmin2 = sfmin1 * SCLFAC;
    let sfmax2 = 1.0 / sfmin2;
    let mut noconv = true;
    while noconv {
        noconv = false;
        for i in k..=l {
            let mut c = (k..=l).map(|r| b[(r, i)] * b[(r, i)]).sum::<f64>().sqrt();
            let mut r = (k..=l).map(|cc| b[(i, cc)] * b[(i, cc)]).sum::<f64>().sqrt();
            let mut ca = (0..=l).map(|rr| b[(rr, i)].abs()).fold(0.0, f64::max);
            let mut ra = (k..n).map(|cc| b[(i, cc)].abs()).fold(0.0, f64::max);
            if c == 0.0 || r == 0.0 {
                continue;
            }
            if !(c + ca + r + ra).is_finite() {
                return Balanced { b, d, lo: k, hi: l, perm };
            }
            let mut g = r / SCLFAC;
            let mut f: f64 = 1.0;
            let s = c + r;
            while c < g && f.max(c).max(ca) < sfmax2 && r.min(g).min(ra) > sfmin2 {
                f *= SCLFAC;
                c *= SCLFAC;
                ca *= SCLFAC;
                r /= SCLFAC;
                g /= SCLFAC;
                ra /= SCLFAC;
            }
            g = c / SCLFAC;
            while g >= r && r.max(ra) < sfmax2 && f.min(c).min(g).min(ca) > sfmin2 {
                f /= SCLFAC;
                c /= SCLFAC;
                g /= SCLFAC;
                ca /= SCLFAC;
                r *= SCLFAC;
                ra *= SCLFAC;
            }
            if c + r >= FACTOR * s {
                continue;
            }
            if f < 1.0 && d[i] < 1.0 && f * d[i] <= sfmin1 {
                continue;
            }
            if f > 1.0 && d[i] > 1.0 && d[i] >= sfmax1 / f {
                continue;
            }
            let g = 1.0 / f;
            d[i] *= f;
            noconv = true;
            for cc in k..n {
                b[(i, cc)] *= g;
            }
            for rr in 0..=l {
                b[(rr, i)] *= f;
            }
        }
    }
    Balanced { b, d, lo: k, hi: l, perm }
}

/// Fortran SIGN(a, b): |a| with the sign of b (−0.0 counts as negative, as in gfortran).
fn sign(a: f64, b: f64) -> f64 {
    if b.is_sign_negative() {
        -a.abs()
    } else {
        a.abs()
    }
}

/// LAPACK `dlapy2`: √(x² + y²) without needless overflow.
fn lapy2(x: f64, y: f64) -> f64 {
    let (xa, ya) = (x.abs(), y.abs());
    let w = xa.max(ya);
    let z = xa.min(ya);
    if z == 0.0 || w > f64::MAX {
        w
    } else {
        w * (1.0 + (z / w) * (z / w)).sqrt()
    }
}

/// LAPACK 3.12 `dlanv2`: the eigenvalues of the real 2×2 matrix [[a, b], [c, d]] through
/// its standardised Schur form, exactly as `dgeev` computes them for a 2×2 block.
pub(crate) fn dlanv2(mut a: f64, mut b: f64, mut c: f64, mut d: f64) -> [Complex; 2] {
    let eps = f64::EPSILON;
    let safmn2 = 2f64.powi(((f64::MIN_POSITIVE / eps).ln() / 2f64.ln() / 2.0) as i32);
    let safmx2 = 1.0 / safmn2;
    if c == 0.0 {
    } else if b == 0.0 {
        std::mem::swap(&mut a, &mut d);
        b = -c;
        c = 0.0;
    } else if (a - d) == 0.0 && sign(1.0, b) != sign(1.0, c) {
    } else {
        let mut temp = a - d;
        let mut p = 0.5 * temp;
        let bcmax = b.abs().max(c.abs());
        let bcmis = b.abs().min(c.abs()) * sign(1.0, b) * sign(1.0, c);
        let mut scale = p.abs().max(bcmax);
        let mut z = (p / scale) * p + (bcmax / scale) * bcmis;
        if z >= 4.0 * eps {
            // real eigenvalues
            z = p + sign(scale.sqrt() * z.sqrt(), p);
            a = d + z;
            d -= (bcmax / z) * bcmis;
            b -= c;
            c = 0.0;
        } else {
            // complex or (almost) equal real eigenvalues: make the diagonal equal
            let mut count = 0;
            let mut sigma = b + c;
            loop {
                count += 1;
                scale = temp.abs().max(sigma.abs());
                if scale >= safmx2 {
                    sigma *= safmn2;
                    temp *= safmn2;
                    if count <= 20 {
                        continue;
                    }
                }
                if scale <= safmn2 {
                    sigma *= safmx2;
                    temp *= safmx2;
                    if count <= 20 {
                        continue;
                    }
                }
                break;
            }
            p = 0.5 * temp;
            let tau = lapy2(sigma, temp);
            let cs = (0.5 * (1.0 + sigma.abs() / tau)).sqrt();
            let sn = -(p / (tau * cs)) * sign(1.0, sigma);
            let aa = a * cs + b * sn;
            let bb = -a * sn + b * cs;
            let cc = c * cs + d * sn;
            let dd = -c * sn + d * cs;
            a = aa * cs + cc * sn;
            b = bb * cs + dd * sn;
            c = -aa * sn + cc * cs;
            d = -bb * sn + dd * cs;
            let temp = 0.5 * (a + d);
            a = temp;
            d = temp;
            if c != 0.0 {
                if b != 0.0 {
                    if sign(1.0, b) == sign(1.0, c) {
                        // real eigenvalues
                        let sab = b.abs().sqrt();
                        let sac = c.abs().sqrt();
                        p = sign(sab * sac, c);
                        a = temp + p;
                        d = temp - p;
                        b -= c;
                        c = 0.0;
                    }
                } else {
                    b = -c;
                    c = 0.0;
                }
            }
        }
    }
    if c == 0.0 {
        [Complex::new(a, 0.0), Complex::new(d, 0.0)]
    } else {
        let im = b.abs().sqrt() * c.abs().sqrt();
        [Complex::new(a, im), Complex::new(d, -im)]
    }
}

/// Eigenvalues of the upper Hessenberg matrix `h` (row-major, n×n) by the Francis
/// double-shift QR iteration with exceptional shifts (EISPACK `hqr`, as in Numerical
/// Recipes §11.6). Conjugate pairs come out exactly conjugate. `None` if an eigenvalue
/// needs more than 60 iterations.
pub(crate) fn hqr(h: &mut [f64], n: usize) -> Option<Vec<Complex>> {
    // 1-based indexing keeps the classic formulation readable
    let ix = |i: usize, j: usize| (i - 1) * n + (j - 1);
    let mut wr = vec![0.0; n + 1];
    let mut wi = vec![0.0; n + 1];
    let mut anorm = 0.0;
    for i in 1..=n {
        for j in i.saturating_sub(1).max(1)..=n {
            anorm += h[ix(i, j)].abs();
        }
    }
    let mut nn = n;
    let mut t = 0.0;
    while nn >= 1 {
        let mut its = 0;
        loop {
            let mut l = nn;
            while l >= 2 {
                let mut s = h[ix(l - 1, l - 1)].abs() + h[ix(l, l)].abs();
                if s == 0.0 {
                    s = anorm;
                }
                if h[ix(l, l - 1)].abs() + s == s {
                    h[ix(l, l - 1)] = 0.0;
                    break;
                }
                l -= 1;
            }
            let mut x = h[ix(nn, nn)];
            if l == nn {
                // one root found
                wr[nn] = x + t;
                wi[nn] = 0.0;
                nn -= 1;
            } else {
                let mut y = h[ix(nn - 1, nn - 1)];
                let mut w = h[ix(nn, nn - 1)] * h[ix(nn - 1, nn)];
                if l == nn - 1 {
                    // two roots found
                    let p = 0.5 * (y - x);
                    let q = p * p + w;
                    let mut z = q.abs().sqrt();
                    x += t;
                    if q >= 0.0 {
                        z = p + if p >= 0.0 { z } else { -z };
                        wr[nn - 1] = x + z;
                        wr[nn] = x + z;
                        if z != 0.0 {
                            wr[nn] = x - w / z;
                        }
                        wi[nn - 1] = 0.0;
                        wi[nn] = 0.0;
                    } else {
                        wr[nn - 1] = x + p;
                        wr[nn] = x + p;
                        wi[nn - 1] = -z;
                        wi[nn] = z;
                    }
                    nn = nn.saturating_sub(2);
                } else {
                    if its == 60 {
                        return None;
                    }
                    if its % 10 == 0 && its > 0 {
                        // exceptional shift
                        t += x;
                        for i in 1..=nn {
                            h[ix(i, i)] -= x;
                        }
                        let s = h[ix(nn, nn - 1)].abs() + h[ix(nn - 1, nn - 2)].abs();
                        x = 0.75 * s;
                        y = x;
                        w = -0.4375 * s * s;
                    }
                    its += 1;
                    // look for two consecutive small subdiagonal elements
                    let mut m = nn - 2;
                    let mut z;
                    let (mut p, mut q, mut r);
                    loop {
                        z = h[ix(m, m)];
                        r = x - z;
                        let s0 = y - z;
                        p = (r * s0 - w) / h[ix(m + 1, m)] + h[ix(m, m + 1)];
                        q = h[ix(m + 1, m + 1)] - z - r - s0;
                        r = h[ix(m + 2, m + 1)];
                        let s = p.abs() + q.abs() + r.abs();
                        p /= s;
                        q /= s;
                        r /= s;
                        if m == l {
                            break;
                        }
                        let u = h[ix(m, m - 1)].abs() * (q.abs() + r.abs());
                        let v = p.abs() * (h[ix(m - 1, m - 1)].abs() + z.abs() + h[ix(m + 1, m + 1)].abs());
                        if u + v == v {
                            break;
                        }
                        m -= 1;
                    }
                    for i in (m + 2)..=nn {
                        h[ix(i, i - 2)] = 0.0;
                        if i != m + 2 {
                            h[ix(i, i - 3)] = 0.0;
                        }
                    }
                    // double QR step on rows l..nn and columns m..nn
                    let mut k = m;
                    while k < nn {
                        if k != m {
                            p = h[ix(k, k - 1)];
                            q = h[ix(k + 1, k - 1)];
                            r = 0.0;
                            if k != nn - 1 {
                                r = h[ix(k + 2, k - 1)];
                            }
                            x = p.abs() + q.abs() + r.abs();
                            if x != 0.0 {
                                p /= x;
                                q /= x;
                                r /= x;
                            }
                        }
                        let s = {
                            let v = (p * p + q * q + r * r).sqrt();
                            if p >= 0.0 {
                                v
                            } else {
                                -v
                            }
                        };
                        if s != 0.0 {
                            if k == m {
                                if l != m {
                                    h[ix(k, k - 1)] = -h[ix(k, k - 1)];
                                }
                            } else {
                                h[ix(k, k - 1)] = -s * x;
                            }
                            p += s;
                            x = p / s;
                            y = q / s;
                            z = r / s;
                            q /= p;
                            r /= p;
                            for j in k..=nn {
                                p = h[ix(k, j)] + q * h[ix(k + 1, j)];
                                if k != nn - 1 {
                                    p += r * h[ix(k + 2, j)];
                                    h[ix(k + 2, j)] -= p * z;
                                }
                                h[ix(k + 1, j)] -= p * y;
                                h[ix(k, j)] -= p * x;
                            }
                            let mmin = if nn < k + 3 { nn } else { k + 3 };
                            for i in l..=mmin {
                                p = x * h[ix(i, k)] + y * h[ix(i, k + 1)];
                                if k != nn - 1 {
                                    p += z * h[ix(i, k + 2)];
                                    h[ix(i, k + 2)] -= p * r;
                                }
                                h[ix(i, k + 1)] -= p * q;
                                h[ix(i, k)] -= p;
                            }
                        }
                        k += 1;
                    }
                }
            }
            if nn < 2 || l >= nn - 1 {
                break;
            }
        }
    }
    Some((1..=n).map(|i| Complex::new(wr[i], wi[i])).collect())
}
