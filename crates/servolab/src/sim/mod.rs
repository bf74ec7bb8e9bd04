//! Closed-loop simulation: the robot (rigid-body dynamics with its drives) as an ODE system,
//! integrators, and the sampled-data loop with the controllers.
//!
//! [`Setup`] is a simulation as plain data (a scenario file resolves to one; code fills one
//! in). [`Simulator::new`]`(&setup)` builds the plant ([`plant::RobotPlant`]: ABA with the
//! drives' rotor inertia and friction, DC motors with voltage and current limits, the
//! disturbance), the controller and the integrator; [`Simulator::run`] samples the
//! controller at its rate, holds its commands (zero-order hold), integrates between
//! samples, records a [`Trace`] and stops at the first fault with its time, joint and cause.

pub mod integrator;
pub mod ode;
pub mod plant;
pub mod setup;
pub mod simulator;
pub mod trace;

pub use integrator::{Integrator, IntegratorKind, StepStats};
pub use ode::OdeSystem;
pub use setup::{DisturbanceSettings, ReferenceKind, ReferenceSettings, Setup, SimulationSettings};
pub use simulator::{Failure, FailureKind, RunOutput, Simulator};
pub use trace::Trace;

/// The index of the first entry of `v` that is not finite (NaN or ±∞), if any. The common
/// case, every entry finite, takes one pass without a branch per entry: x · 0 is 0 for a
/// finite x and NaN for NaN and ±∞, so the sum of the x · 0 is 0 exactly when every x is
/// finite (four partial sums, for the vector units); only then is the entry searched for.
#[inline]
pub(crate) fn first_non_finite(v: &[f64]) -> Option<usize> {
    let mut acc = [0.0f64; 4];
    let mut chunks = v.chunks_exact(4);
    for c in &mut chunks {
        for j in 0..4 {
            acc[j] += c[j] * 0.0;
        }
    }
    let mut sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for &a in chunks.remainder() {
        sum += a * 0.0;
    }
    if sum == 0.0 {
        None
    } else {
        v.iter().position(|a| !a.is_finite())
    }
}

#[cfg(test)]
mod tests {
    /// [`super::first_non_finite`] finds what the plain search finds: every length to 13,
    /// each of NaN, +∞, −∞ at each place (one or two of them), and the largest finite
    /// numbers (whose products with 0 are 0, not an overflow).
    #[test]
    fn first_non_finite_is_the_plain_search() {
        let plain = |v: &[f64]| v.iter().position(|a| !a.is_finite());
        for n in 0..14 {
            let base: Vec<f64> = (0..n).map(|k| if k % 3 == 0 { f64::MAX } else { -1.5 * k as f64 }).collect();
            assert_eq!(super::first_non_finite(&base), None, "n = {n}");
            for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                for i in 0..n {
                    for j in i..n {
                        let mut v = base.clone();
                        v[j] = bad;
                        v[i] = bad;
                        assert_eq!(super::first_non_finite(&v), plain(&v), "n = {n}, {bad} at {i} and {j}");
                    }
                }
            }
        }
    }
}
