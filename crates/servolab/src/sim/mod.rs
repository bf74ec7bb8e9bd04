//! Closed-loop simulation: the robot (rigid-body dynamics with its drives) as an ODE system,
//! integrators, and the sampled-data loop with the controllers.
//!
//! [`Simulator::new`]`(&scenario)` builds the plant ([`plant::RobotPlant`]: ABA with the
//! drives' rotor inertia and friction, DC motors with voltage and current limits, the
//! disturbance), the controller and the integrator; [`Simulator::run`] samples the
//! controller at its rate, holds its commands (zero-order hold), integrates between
//! samples, records a [`Trace`] and stops at the first fault with its time, joint and cause.

pub mod integrator;
pub mod metrics;
pub mod ode;
pub mod plant;
pub mod simulator;
pub mod sweep;
pub mod trace;
pub mod tracking;

pub use integrator::{Integrator, IntegratorKind, StepStats};
pub use ode::OdeSystem;
pub use simulator::{summarize, Failure, JointSummary, RunOutput, Simulator};
pub use trace::Trace;
pub use tracking::{tracking_metrics, TrackingMetrics};
