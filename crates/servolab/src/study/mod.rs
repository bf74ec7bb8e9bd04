//! Studies: many runs of the simulator, judged against what the linear design predicts.
//!
//! [`summary`] judges one run against its design; [`sweep`] runs a grid of variants of one
//! scenario in parallel; [`monte_carlo`] draws variants from distributions and measures their
//! spread; [`tracking`] measures how well runs followed their path (and runs
//! several side by side); [`playback`] plays a taught program on the simulated drives;
//! [`bench`] times the core algorithms and one closed-loop step; [`couple`] sets the coupled
//! closed loop, linearized, beside the independent-joint design. Each takes a
//! [`Setup`](crate::sim::Setup) (or scenario text, for a sweep's overrides) and returns
//! plain results that the report builders and the front ends present.

pub mod bench;
pub mod compare;
pub mod couple;
pub mod demo;
pub mod monte_carlo;
pub mod parallel;
pub mod playback;
pub mod summary;
pub mod sweep;
pub mod tracking;
pub mod tune;

pub use crate::analysis::sampled::JointStatus;
pub use summary::{design_warnings, linear_checks, summarize, JointSummary, LqrSummary};
pub use tracking::{tracking_metrics, TrackingMetrics};
