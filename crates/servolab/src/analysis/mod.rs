//! Linear-systems analysis in s: real polynomials, transfer functions, Routh–Hurwitz,
//! the exact linearization of the robot and its closed loop ([`linearize`]),
//! frequency and step responses, root loci and the step-response metrics of docs/theory.md §6.
//!
//! Coefficients are in DESCENDING powers of s (MATLAB / python-control order):
//! `Poly::new(vec![1.0, 2.0, 5.0])` is s² + 2 s + 5. Time is in seconds, frequency in rad/s.
//!
//! ```
//! use servolab::analysis::{step_info, Poly, StepInfoOptions, TransferFunction};
//!
//! // PD loop of docs/theory.md §4: K Kp / (J s² + (B + K Kd) s + K Kp), tuned for ζ = 0.5, ω = 10 rad/s
//! let (j, b, k) = (0.01, 0.02, 0.5);
//! let (zeta, omega) = (0.5, 10.0);
//! let kp = omega * omega * j / k;
//! let kd = (2.0 * zeta * omega * j - b) / k;
//! let g = TransferFunction::new(Poly::new(vec![k * kp]), Poly::new(vec![j, b + k * kd, k * kp])).unwrap();
//! assert!(g.is_stable());
//! let info = step_info(&g, &StepInfoOptions::default()).unwrap();
//! // overshoot of s² + 2ζω s + ω²: 100 exp(−πζ/√(1−ζ²)) = 16.3 %
//! assert!((info.overshoot - 16.303).abs() < 0.05);
//! ```
//!
//! Where a rule comes from another tool it says so: [`step::StepRule::PythonControl`] and
//! [`default_time_grid`] reproduce python-control 0.10.2's `step_info` (sampled response on
//! its default grid), [`step::StepRule::Exact`] refines the same quantities on the
//! continuous response.

pub(crate) mod eig;
mod grid;
pub mod linearize;
pub mod margins;
pub mod poly;
mod response;
pub mod routh;
pub mod sampled;
pub mod step;
pub mod tf;

pub use eig::eigenvalues;
pub use margins::{margins, Margins};
pub use poly::Poly;
pub use routh::{routh_table, RouthTable};
pub use step::{default_time_grid, step_info, StepInfo, StepInfoOptions, StepRule};
pub use tf::{root_locus, BodePoint, Mode, TransferFunction};

/// A complex number (num-complex's `Complex<f64>`, as re-exported by nalgebra).
pub type Complex = nalgebra::Complex<f64>;
