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
