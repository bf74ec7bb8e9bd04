//! Joint controllers and their design.
//!
//! [`Controller`] is what the simulator calls once per sample; [`IndependentPid`] is the
//! lecture's independent-joint P/PD/PID with derivative filter and anti-windup;
//! [`ModelBased`] the model-based laws past it (PD + gravity, feedforward, computed torque).
//!
//! [`tuning`] designs PD and PID gains for one joint of the independent-joint model
//! (docs/theory.md §4–5) and predicts the loop's behaviour — poles, stability bound, steady-state
//! error, step metrics, voltage — before anything is simulated.

pub mod model_based;
pub mod pid;
pub mod tuning;

pub use model_based::{DriveInverse, Law, ModelBased};
pub use pid::{AntiWindup, ControlInput, Controller, IndependentPid, JointPid};
pub use tuning::{design, Derivative, Design, DesignOptions, Gains, LoopReport, Plant, Warning};
