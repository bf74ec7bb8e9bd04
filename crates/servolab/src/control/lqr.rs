//! Linear–quadratic regulation: the continuous algebraic Riccati equation (CARE) and the
//! per-joint LQR of the independent-joint plant (docs/theory.md §11).
//!
//! For ẋ = A x + B u and the cost ∫ (xᵀ Q x + uᵀ R u) dt, the optimal law is u = −K x with
//!
//! ```text
//! K = R⁻¹ Bᵀ X,    Aᵀ X + X A − X B R⁻¹ Bᵀ X + Q = 0    (X = Xᵀ ⪰ 0, A − B K stable)
//! ```
//!
//! [`care`] solves it densely (n up to a few hundred states) by the matrix sign function of
//! the Hamiltonian H = [A, −G; −Q, −Aᵀ], G = B R⁻¹ Bᵀ, with determinant scaling
//! (Roberts 1971 / 1980; Byers, "Solving the algebraic Riccati equation with the matrix sign
//! function", Linear Algebra Appl. 85, 1987; Gardiner & Laub, Int. J. Control 44, 1986):
//! Z₀ = H, Z_{k+1} = (Z_k / c_k + c_k Z_k⁻¹) / 2 with c_k = |det Z_k|^{1/2n}, converging
//! to W = sign(H). The stable invariant subspace of H is span [I; X], on which W is −I:
//! W₁₁ + W₁₂ X = −I and W₂₁ + W₂₂ X = −X, so X is the least-squares solution of
//! [W₁₂; W₂₂ + I] X = −[W₁₁ + I; W₂₁]. One Newton–Kleinman step (Kleinman, IEEE TAC 13,
//! 1968) refines it: with K = R⁻¹ Bᵀ X and A_c = A − B K, X' solves the Lyapunov equation
//! A_cᵀ X' + X' A_c + Q + Kᵀ R K = 0 (by the sign function too, Roberts' iteration); the
//! refined X is kept when its residual is smaller.
//!
//! The input is checked first: shapes, finite entries, Q symmetric ⪰ 0, R symmetric ≻ 0
//! (Cholesky), (A, B) stabilizable and (A, Q) detectable by the PBH test on every eigenvalue
//! of A with Re λ ≥ 0 (rank [A − λI, B] = n, rank [A − λI; Q] = n). These are exactly the
//! conditions for a unique stabilizing X ⪰ 0.
//!
//! [`joint_lqr`] is the per-joint regulator of J θ̈ + B θ̇ = K u (motor side, states (θ, θ̇)),
//! with Q = diag(q_θ, q_θ̇), R = r, whose solution is known in closed form ([`closed_form`]):
//!
//! ```text
//! k_θ = √(q_θ / r),    k_θ̇ = (√(B² + 2 J K k_θ + K² q_θ̇ / r) − B) / K
//! ```
//!
//! Its closed loop J s² + (B + K k_θ̇) s + K k_θ is the PD loop with K_p = k_θ, K_d = k_θ̇.

use crate::analysis::Complex;
use crate::control::tuning::Plant;
use nalgebra::DMatrix;

/// Why a Riccati equation has no stabilizing solution, or could not be solved.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LqrError {
    /// A matrix of the wrong shape.
    #[error("{what}: expected a {expected} matrix, found {found}")]
    Shape {
        /// `A`, `B`, `Q` or `R`.
        what: &'static str,
        /// The expected shape, `n×n`.
        expected: String,
        /// The shape given.
        found: String,
    },
    /// An entry that is NaN or infinite.
    #[error("{what}: expected finite entries, found {value} at ({row}, {col})")]
    NotFinite {
        /// `A`, `B`, `Q` or `R`.
        what: &'static str,
        /// Row (0-based).
        row: usize,
        /// Column (0-based).
        col: usize,
        /// The entry.
        value: f64,
    },
    /// Q or R not symmetric.
    #[error("{what}: expected a symmetric matrix, found {what}[{row}][{col}] = {a} ≠ {b}")]
    NotSymmetric {
        /// `Q` or `R`.
        what: &'static str,
        /// Row (0-based).
        row: usize,
        /// Column (0-based).
        col: usize,
        /// The entry (row, col).
        a: f64,
        /// The entry (col, row).
        b: f64,
    },
    /// R not positive definite.
    #[error("R: expected a positive definite weight (R ≻ 0: every input must cost), found smallest eigenvalue {min_eigenvalue}")]
    RNotPositive {
        /// R's smallest eigenvalue.
        min_eigenvalue: f64,
    },
    /// Q not positive semidefinite.
    #[error("Q: expected a positive semidefinite weight (Q ⪰ 0), found smallest eigenvalue {min_eigenvalue}")]
    QNotSemidefinite {
        /// Q's smallest eigenvalue.
        min_eigenvalue: f64,
    },
    /// A mode with Re λ ≥ 0 that no input reaches.
    #[error("(A, B) is not stabilizable: the mode λ = {} is not reachable from the inputs (PBH: rank [A − λI, B] < n)", fmt_c(.eigenvalue))]
    Unstabilizable {
        /// The unreachable eigenvalue of A.
        eigenvalue: Complex,
    },
    /// A mode with Re λ ≥ 0 that Q does not see.
    #[error("(A, Q) is not detectable: the mode λ = {} costs nothing in Q (PBH: rank [A − λI; Q] < n), so no gain is optimal for it; weight the state that mode moves", fmt_c(.eigenvalue))]
    Undetectable {
        /// The unobserved eigenvalue of A.
        eigenvalue: Complex,
    },
    /// A per-joint weight out of range ([`JointWeights::validate`]).
    #[error("{0}")]
    Weight(String),
    /// The sign iteration did not converge or gave no stabilizing solution.
    #[error("the Riccati solution did not converge ({0}): the problem is too ill-conditioned")]
    NoConvergence(String),
}

fn fmt_c(z: &Complex) -> String {
    if z.im == 0.0 {
        format!("{}", z.re)
    } else {
        format!("{} {} {}i", z.re, if z.im < 0.0 { '−' } else { '+' }, z.im.abs())
    }
}

/// The stabilizing solution of a CARE and its regulator.
#[derive(Clone, Debug)]
pub struct Care {
    /// X = Xᵀ ⪰ 0 (n×n).
    pub x: DMatrix<f64>,
    /// K = R⁻¹ Bᵀ X (m×n): u = −K x.
    pub k: DMatrix<f64>,
    /// The eigenvalues of A − B K, sorted by real part then imaginary part (all Re < 0).
    pub poles: Vec<Complex>,
    /// ‖Aᵀ X + X A − X G X + Q‖_F / (‖Q‖_F + 2 ‖A‖_F ‖X‖_F + ‖G‖_F ‖X‖_F²): the relative
    /// residual.
    pub residual: f64,
    /// Sign-function iterations taken.
    pub iterations: usize,
}

/// Most sign-function iterations: with determinant scaling 10–20 suffice for
/// well-conditioned problems.
pub const MAX_ITERATIONS: usize = 100;

/// The stabilizing solution X of Aᵀ X + X A − X B R⁻¹ Bᵀ X + Q = 0 and K = R⁻¹ Bᵀ X (see the
/// module docs for the method). `a`: n×n, `b`: n×m, `q`: n×n symmetric ⪰ 0, `r`: m×m
/// symmetric ≻ 0.
///
/// Errors: a shape, a non-finite entry, an asymmetric or indefinite weight, an
/// unstabilizable or undetectable mode, no convergence.
pub fn care(a: &DMatrix<f64>, b: &DMatrix<f64>, q: &DMatrix<f64>, r: &DMatrix<f64>) -> Result<Care, LqrError> {
    let n = a.nrows();
    let m = b.ncols();
    check_shape("A", a, n, n)?;
    check_shape("B", b, n, m)?;
    check_shape("Q", q, n, n)?;
    check_shape("R", r, m, m)?;
    for (what, mat) in [("A", a), ("B", b), ("Q", q), ("R", r)] {
        check_finite(what, mat)?;
    }
    check_symmetric("Q", q)?;
    check_symmetric("R", r)?;
    let r_min = min_sym_eigenvalue(r);
    let r_chol = nalgebra::Cholesky::new(r.clone());
    if m == 0 || r_chol.is_none() || r_min.is_nan() || r_min <= 0.0 {
        return Err(LqrError::RNotPositive { min_eigenvalue: r_min });
    }
    let q_min = min_sym_eigenvalue(q);
    if q_min < -1e-12 * q.norm().max(f64::MIN_POSITIVE) {
        return Err(LqrError::QNotSemidefinite { min_eigenvalue: q_min });
    }
    pbh(a, b, q)?;

    // G = B R⁻¹ Bᵀ
    let r_chol = r_chol.expect("checked");
    let r_inv_bt = r_chol.solve(&b.transpose());
    let g = b * &r_inv_bt;
    let g = (&g + g.transpose()) * 0.5;

    let (w, iterations) = hamiltonian_sign(a, &g, q)?;
    let x = riccati_from_sign(&w, n)?;
    let mut best = (residual(a, &g, q, &x), x);
    // one Newton–Kleinman step, kept when it helps
    let k0 = &r_inv_bt * &best.1;
    let ac = a - b * &k0;
    let rhs = q + k0.transpose() * r * &k0;
    if let Some(x1) = lyapunov(&ac, &rhs) {
        let res1 = residual(a, &g, q, &x1);
        if res1.is_finite() && res1 < best.0 {
            best = (res1, x1);
        }
    }
    let (res, x) = best;
    let k = &r_inv_bt * &x;
    let poles = sorted(eigenvalues(&(a - b * &k)));
    let worst = poles.iter().map(|p| p.re).fold(f64::NEG_INFINITY, f64::max);
    if !res.is_finite() || worst.is_nan() || worst >= 0.0 {
        return Err(LqrError::NoConvergence(format!(
            "the solution found (relative residual {res:e}) leaves a closed-loop pole at Re λ = {worst:e}, not \
             stabilizing: modes nearly unreachable from B or unseen by Q"
        )));
    }
    Ok(Care { x, k, poles, residual: res, iterations })
}

fn check_shape(what: &'static str, m: &DMatrix<f64>, rows: usize, cols: usize) -> Result<(), LqrError> {
    if m.nrows() != rows || m.ncols() != cols || (what == "A" && rows == 0) {
        return Err(LqrError::Shape {
            what,
            expected: format!("{rows}×{cols}"),
            found: format!("{}×{}", m.nrows(), m.ncols()),
        });
    }
    Ok(())
}

fn check_finite(what: &'static str, m: &DMatrix<f64>) -> Result<(), LqrError> {
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            if !m[(i, j)].is_finite() {
                return Err(LqrError::NotFinite { what, row: i, col: j, value: m[(i, j)] });
            }
        }
    }
    Ok(())
}

fn check_symmetric(what: &'static str, m: &DMatrix<f64>) -> Result<(), LqrError> {
    let scale = m.amax().max(f64::MIN_POSITIVE);
    for i in 0..m.nrows() {
        for j in 0..i {
            let (a, b) = (m[(i, j)], m[(j, i)]);
            if (a - b).abs() > 1e-12 * scale {
                return Err(LqrError::NotSymmetric { what, row: i, col: j, a, b });
            }
        }
    }
    Ok(())
}

fn min_sym_eigenvalue(m: &DMatrix<f64>) -> f64 {
    if m.is_empty() {
        return f64::NAN;
    }
    m.clone().symmetric_eigenvalues().iter().copied().fold(f64::INFINITY, f64::min)
}

pub use crate::analysis::eigenvalues;

/// `v` sorted by real part, then imaginary part.
pub fn sorted(mut v: Vec<Complex>) -> Vec<Complex> {
    crate::analysis::poly::sort_roots(&mut v);
    v
}

/// The PBH tests on every eigenvalue of A with Re λ ≥ −tol.
fn pbh(a: &DMatrix<f64>, b: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<(), LqrError> {
    let n = a.nrows();
    let scale = a.norm().max(1.0);
    let c = |x: f64| Complex::new(x, 0.0);
    for lam in eigenvalues(a) {
        if lam.re < -1e-9 * scale {
            continue;
        }
        let shifted = DMatrix::from_fn(n, n, |i, j| c(a[(i, j)]) - if i == j { lam } else { c(0.0) });
        // [A − λI, B]
        let ctrl = DMatrix::from_fn(n, n + b.ncols(), |i, j| if j < n { shifted[(i, j)] } else { c(b[(i, j - n)]) });
        let s_scale = scale.max(b.norm());
        if smallest_singular(ctrl) <= 1e-9 * s_scale {
            return Err(LqrError::Unstabilizable { eigenvalue: lam });
        }
        // [A − λI; Q]
        let obs = DMatrix::from_fn(2 * n, n, |i, j| if i < n { shifted[(i, j)] } else { c(q[(i - n, j)]) });
        let o_scale = scale.max(q.norm());
        if smallest_singular(obs) <= 1e-9 * o_scale {
            return Err(LqrError::Undetectable { eigenvalue: lam });
        }
    }
    Ok(())
}

fn smallest_singular(m: DMatrix<Complex>) -> f64 {
    m.singular_values().iter().copied().fold(f64::INFINITY, f64::min)
}

/// ln |det| of a square matrix via LU, or `None` when singular.
fn log_abs_det(lu: &nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>) -> Option<f64> {
    let u = lu.u();
    let mut s = 0.0;
    for i in 0..u.nrows() {
        let d = u[(i, i)].abs();
        if !(d > 0.0 && d.is_finite()) {
            return None;
        }
        s += d.ln();
    }
    Some(s)
}

/// sign(H) of the Hamiltonian [A, −G; −Q, −Aᵀ] by the scaled Newton iteration.
fn hamiltonian_sign(a: &DMatrix<f64>, g: &DMatrix<f64>, q: &DMatrix<f64>) -> Result<(DMatrix<f64>, usize), LqrError> {
    let n = a.nrows();
    let mut z = DMatrix::zeros(2 * n, 2 * n);
    z.view_mut((0, 0), (n, n)).copy_from(a);
    z.view_mut((0, n), (n, n)).copy_from(&(-g));
    z.view_mut((n, 0), (n, n)).copy_from(&(-q));
    z.view_mut((n, n), (n, n)).copy_from(&(-a.transpose()));
    let mut scaling = true;
    for it in 1..=MAX_ITERATIONS {
        let lu = z.clone().lu();
        let Some(ld) = log_abs_det(&lu) else {
            return Err(LqrError::NoConvergence(format!(
                "the Hamiltonian iterate is singular at step {it} (eigenvalues on the imaginary axis)"
            )));
        };
        let inv = lu.try_inverse().ok_or_else(|| LqrError::NoConvergence("singular Hamiltonian iterate".into()))?;
        let c = if scaling { (ld / (2 * n) as f64).exp() } else { 1.0 };
        let next = (&z / c + inv * c) * 0.5;
        let change = (&next - &z).norm() / next.norm();
        z = next;
        if !change.is_finite() {
            break;
        }
        if change < 1e-2 {
            // near the limit the scaling only slows the quadratic convergence
            scaling = false;
        }
        if change < 1e-13 {
            return Ok((z, it));
        }
    }
    // the last iterates may stall at round-off: accept a W with W² ≈ I
    let err = (&z * &z - DMatrix::identity(2 * n, 2 * n)).norm() / (2 * n) as f64;
    if err < 1e-8 {
        Ok((z, MAX_ITERATIONS))
    } else {
        Err(LqrError::NoConvergence(format!("the sign iteration did not settle in {MAX_ITERATIONS} steps")))
    }
}

/// X from W = sign(H): the least-squares solution of [W₁₂; W₂₂ + I] X = −[W₁₁ + I; W₂₁],
/// symmetrized.
fn riccati_from_sign(w: &DMatrix<f64>, n: usize) -> Result<DMatrix<f64>, LqrError> {
    let eye = DMatrix::<f64>::identity(n, n);
    let mut lhs = DMatrix::zeros(2 * n, n);
    lhs.view_mut((0, 0), (n, n)).copy_from(&w.view((0, n), (n, n)));
    lhs.view_mut((n, 0), (n, n)).copy_from(&(w.view((n, n), (n, n)) + &eye));
    let mut rhs = DMatrix::zeros(2 * n, n);
    rhs.view_mut((0, 0), (n, n)).copy_from(&(-(w.view((0, 0), (n, n)) + &eye)));
    rhs.view_mut((n, 0), (n, n)).copy_from(&(-w.view((n, 0), (n, n))));
    let svd = lhs.svd(true, true);
    let x = svd.solve(&rhs, 1e-14 * svd.singular_values.max()).map_err(|e| LqrError::NoConvergence(e.to_string()))?;
    Ok((&x + x.transpose()) * 0.5)
}

/// The relative residual of the CARE at `x` ([`Care::residual`]).
fn residual(a: &DMatrix<f64>, g: &DMatrix<f64>, q: &DMatrix<f64>, x: &DMatrix<f64>) -> f64 {
    let r = a.transpose() * x + x * a - x * g * x + q;
    let xn = x.norm();
    r.norm() / (q.norm() + 2.0 * a.norm() * xn + g.norm() * xn * xn).max(f64::MIN_POSITIVE)
}

/// The solution X of Fᵀ X + X F + C = 0 for a stable F, by the sign
/// of [Fᵀ, C; 0, −F] = [−I, 2X; 0, I] (Roberts' iteration: P ← (P/c + c P⁻¹)/2,
/// C ← (C/c + c P⁻¹ C P⁻ᵀ)/2, P₀ = Fᵀ). `None` when an iterate is singular or it does not
/// converge.
pub fn lyapunov(f: &DMatrix<f64>, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = f.nrows();
    let mut p = f.transpose();
    let mut cc = c.clone();
    let mut scaling = true;
    for _ in 0..MAX_ITERATIONS {
        let lu = p.clone().lu();
        let ld = log_abs_det(&lu)?;
        let inv = lu.try_inverse()?;
        let s = if scaling { (ld / n as f64).exp() } else { 1.0 };
        let next_p = (&p / s + &inv * s) * 0.5;
        let next_c = (&cc / s + &inv * &cc * inv.transpose() * s) * 0.5;
        let change = (&next_p - &p).norm() / next_p.norm();
        p = next_p;
        cc = next_c;
        if !change.is_finite() {
            return None;
        }
        if change < 1e-2 {
            scaling = false;
        }
        if change < 1e-14 {
            break;
        }
    }
    if (&p + DMatrix::identity(n, n)).norm() > 1e-8 * n as f64 {
        return None;
    }
    let x = &cc * 0.5;
    Some((&x + x.transpose()) * 0.5)
}

/// The weights of one joint's LQR on its motor-side states (θ, θ̇): Q = diag(q_θ, q_θ̇),
/// R = r.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct JointWeights {
    /// q_θ [1/rad², motor side] (> 0).
    pub q_pos: f64,
    /// q_θ̇ [s²/rad², motor side] (≥ 0).
    pub q_vel: f64,
    /// r [1/V², or 1/(N·m)² for a torque source] (> 0).
    pub r: f64,
}

impl JointWeights {
    /// Bryson's rule (Bryson & Ho, Applied Optimal Control, 1975, §5.2; Franklin, Powell &
    /// Emami-Naeini, Feedback Control of Dynamic Systems, §7.6): each weight the inverse
    /// square of the largest acceptable value. `max_error` is the joint-side position error
    /// [rad], the motor's N times it: q_θ = 1 / (N e)²; `max_velocity_error` [rad/s, joint
    /// side] likewise (`None`: q_θ̇ = 0); r = 1 / V_max².
    pub fn bryson(gear_ratio: f64, max_error: f64, max_velocity_error: Option<f64>, max_voltage: f64) -> Self {
        let inv_sq = |x: f64| 1.0 / (x * x);
        Self {
            q_pos: inv_sq(gear_ratio * max_error),
            q_vel: max_velocity_error.map_or(0.0, |v| inv_sq(gear_ratio * v)),
            r: inv_sq(max_voltage),
        }
    }

    /// Checks the values: q_θ > 0, q_θ̇ ≥ 0, r > 0, all finite; the error says which.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.q_pos.is_finite() && self.q_pos > 0.0) {
            return Err(format!(
                "expected q_pos > 0 (a position weight: without it the position mode s = 0 costs nothing), found {}",
                self.q_pos
            ));
        }
        if !(self.q_vel.is_finite() && self.q_vel >= 0.0) {
            return Err(format!("expected q_vel ≥ 0 (a finite velocity weight), found {}", self.q_vel));
        }
        if !(self.r.is_finite() && self.r > 0.0) {
            return Err(format!("expected r > 0 (the command's weight: every volt must cost), found {}", self.r));
        }
        Ok(())
    }
}

/// One joint's LQR: the weights, the gains and the closed loop.
#[derive(Clone, Debug, PartialEq)]
pub struct JointLqr {
    /// Q = diag(q_θ, q_θ̇), R = r.
    pub weights: JointWeights,
    /// K = [k_θ, k_θ̇] (motor side: V/rad, V·s/rad): u = k_θ (θ_d − θ) + k_θ̇ (θ̇_d − θ̇).
    pub k: [f64; 2],
    /// The closed-loop poles, eig(A − B K), sorted ([`sorted`]).
    pub poles: Vec<Complex>,
    /// The Riccati solution X (2×2, row-major).
    pub x: [[f64; 2]; 2],
    /// The CARE's relative residual ([`Care::residual`]).
    pub residual: f64,
}

impl JointLqr {
    /// `{"q_pos", "q_vel", "r", "k": [k_θ, k_θ̇], "poles": [[re, im], …]}`.
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "q_pos": self.weights.q_pos,
            "q_vel": self.weights.q_vel,
            "r": self.weights.r,
            "k": self.k,
            "poles": self.poles.iter().map(|p| [p.re, p.im]).collect::<Vec<_>>(),
        })
    }
}

/// The state-space model of the motor-side plant J θ̈ + B θ̇ = K u, x = (θ, θ̇):
/// A = [0, 1; 0, −B/J], B = [0; K/J].
pub fn joint_state_space(plant: &Plant) -> (DMatrix<f64>, DMatrix<f64>) {
    let (j, b, k) = (plant.inertia, plant.damping, plant.gain);
    (DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, -b / j]), DMatrix::from_row_slice(2, 1, &[0.0, k / j]))
}

/// The LQR of `plant` with weights `w`, by [`care`] on [`joint_state_space`].
///
/// Errors: a weight out of range (the message says which), or a plant [`care`] refuses.
pub fn joint_lqr(plant: &Plant, w: &JointWeights) -> Result<JointLqr, LqrError> {
    w.validate().map_err(LqrError::Weight)?;
    let (a, b) = joint_state_space(plant);
    let q = DMatrix::from_row_slice(2, 2, &[w.q_pos, 0.0, 0.0, w.q_vel]);
    let r = DMatrix::from_element(1, 1, w.r);
    let s = care(&a, &b, &q, &r)?;
    Ok(JointLqr {
        weights: *w,
        k: [s.k[(0, 0)], s.k[(0, 1)]],
        poles: s.poles,
        x: [[s.x[(0, 0)], s.x[(0, 1)]], [s.x[(1, 0)], s.x[(1, 1)]]],
        residual: s.residual,
    })
}

/// The closed-form LQR gains of J θ̈ + B θ̇ = K u with Q = diag(q_θ, q_θ̇), R = r.
///
/// With A = [0, 1; 0, −b], B = [0; k] (b = B/J, k = K/J) and X = [x₁, x₂; x₂, x₃], the
/// CARE's entries are
///
/// ```text
/// (1,1):  q_θ − (k²/r) x₂² = 0                       ⇒ x₂ = √(q_θ r) / k
/// (1,2):  x₁ − b x₂ − (k²/r) x₂ x₃ = 0              (gives x₁)
/// (2,2):  2 x₂ − 2 b x₃ − (k²/r) x₃² + q_θ̇ = 0       ⇒ x₃ = (√(b² + (k²/r)(2 x₂ + q_θ̇)) − b) r / k²
/// ```
///
/// taking the roots that make X ≻ 0 (stabilizing), and K = (k/r) [x₂, x₃]:
/// k_θ = √(q_θ / r), k_θ̇ = (√(B² + 2 J K k_θ + K² q_θ̇ / r) − B) / K. Returns [k_θ, k_θ̇].
/// With B = 0 and q_θ̇ = 0 the loop's damping ratio is 1/√2 whatever q_θ and r.
pub fn closed_form(plant: &Plant, w: &JointWeights) -> [f64; 2] {
    let (j, b, k) = (plant.inertia, plant.damping, plant.gain);
    let k_pos = (w.q_pos / w.r).sqrt();
    let k_vel = ((b * b + 2.0 * j * k * k_pos + k * k * w.q_vel / w.r).sqrt() - b) / k;
    [k_pos, k_vel]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lyapunov_solver_meets_its_equation() {
        let f = DMatrix::from_row_slice(3, 3, &[-1.0, 2.0, 0.0, 0.0, -3.0, 1.0, 0.5, 0.0, -2.0]);
        let c = DMatrix::from_row_slice(3, 3, &[2.0, 0.1, 0.0, 0.1, 1.0, 0.3, 0.0, 0.3, 4.0]);
        let x = lyapunov(&f, &c).unwrap();
        let r = f.transpose() * &x + &x * &f + &c;
        assert!(r.norm() < 1e-12 * c.norm(), "{r}");
    }
}
