//! Joint controllers and their design.
//!
//! [`ControllerSpec`] says what a controller is (its [`ControllerKind`], gains given or
//! [`tune`]d, the model a model-based law computes with); [`build`] makes it run.
//! [`Controller`] is what the simulator calls once per sample; [`IndependentPid`] is the
//! lecture's independent-joint P/PD/PID with derivative filter and anti-windup;
//! [`ModelBased`] the model-based laws past it (PD + gravity, feedforward, computed torque);
//! [`StateFeedback`] the per-joint LQR's u = K (x_d − x) ([`lqr`]: the Riccati solver).
//!
//! [`tuning`] designs PD and PID gains for one joint of the independent-joint model
//! (docs/theory.md §4–5) and predicts the loop's behaviour — poles, stability bound, steady-state
//! error, step metrics, voltage — before anything is simulated.

pub mod build;
pub mod coupled_lqr;
pub mod lqr;
pub mod model_based;
pub mod pid;
pub mod spec;
pub mod state_feedback;
pub mod tuning;

pub use build::{build, independent_pid};
pub use coupled_lqr::{coupled_lqr, CoupledLqr, CoupledStateFeedback};
pub use lqr::{care, joint_lqr, Care, JointLqr, JointWeights, LqrError};
pub use model_based::{DriveInverse, ModelBased};
pub use pid::{AntiWindup, ControlInput, Controller, IndependentPid, JointPid};
pub use spec::{tune, ControllerKind, ControllerSpec, InertiaAt, ModelError, TuneError, Tuning};
pub use state_feedback::{JointStateFeedback, StateFeedback};
pub use tuning::{
    analyze, design, Derivative, Design, DesignOptions, Gains, LoopReport, Plant, Warning, WarningKind, WarningScope,
};
