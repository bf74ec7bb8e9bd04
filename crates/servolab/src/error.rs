//! Typed errors of the library. The CLI adds context and turns them into text.

use std::fmt;
use std::path::PathBuf;

/// Input that cannot be used: names where it is (file, line, element or key) and what
/// was expected instead of what was found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct InputError {
    /// The file, when the input came from one.
    pub file: Option<PathBuf>,
    /// 1-based line in the file, when known.
    pub line: Option<usize>,
    /// The element, key path or field (`joint 'elbow' <axis>`, `links[2].mass`, …).
    pub item: String,
    /// What was expected and what was found.
    pub message: String,
    /// The quantity of a joint design the error is about, typed (`None` for every other
    /// error): a front end names it its own way (a flag, a keyword argument) by a `match`
    /// on it, never by reading `item`.
    pub field: Option<DesignField>,
}

/// The inputs of a joint design ([`crate::control::tuning::design`] and
/// [`crate::study::tune::design_joint`]) an [`InputError`] can be about. Its
/// [`DesignField::name`] is the error's `item`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DesignField {
    /// The plant's inertia J.
    Inertia,
    /// The plant's damping B.
    Damping,
    /// The plant's gain K.
    Gain,
    /// The plant's gear ratio N.
    GearRatio,
    /// The plant's voltage (command) limit.
    VoltageLimit,
    /// The damping ratio ζ.
    Zeta,
    /// The natural frequency ω.
    Omega,
    /// A given proportional gain K_p.
    Kp,
    /// A given derivative gain K_d.
    Kd,
    /// The PID's integral gain K_i.
    Ki,
    /// The margin of the default K_i below the Routh–Hurwitz bound.
    KiMargin,
    /// The step of the voltage check.
    Step,
    /// The joint of a model to design for.
    Joint,
    /// The number of workspace samples for J_eff's range.
    Samples,
    /// The configuration J_eff is taken at.
    InertiaAt,
    /// The start of the move d_k is evaluated along.
    MoveFrom,
    /// The end of that move.
    MoveTo,
    /// The duration of that move.
    MoveTime,
    /// The seed of the workspace sampling.
    Seed,
    /// The PID's derivative placement (error or measurement).
    Derivative,
    /// The step-metric rules (exact or python-control).
    Rule,
    /// The settling band.
    SettlingThreshold,
    /// The rise-time limits.
    RiseLimits,
    /// The per-joint LQR's weights q_pos, q_vel, r.
    Lqr,
}

impl DesignField {
    /// The quantity's name in messages: `inertia`, `damping`, `gain`, `gear_ratio`,
    /// `voltage_limit`, `zeta`, `omega`, `kp`, `kd`, `ki`, `ki_margin`, `step`, `joint`, `samples`,
    /// `inertia_at`, `move_from`, `move_to`, `move_time`, `seed`, `derivative`, `rule`,
    /// `settling_threshold`, `rise_limits` or `lqr`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Inertia => "inertia",
            Self::Damping => "damping",
            Self::Gain => "gain",
            Self::GearRatio => "gear_ratio",
            Self::VoltageLimit => "voltage_limit",
            Self::Zeta => "zeta",
            Self::Omega => "omega",
            Self::Kp => "kp",
            Self::Kd => "kd",
            Self::Ki => "ki",
            Self::KiMargin => "ki_margin",
            Self::Step => "step",
            Self::Joint => "joint",
            Self::Samples => "samples",
            Self::InertiaAt => "inertia_at",
            Self::MoveFrom => "move_from",
            Self::MoveTo => "move_to",
            Self::MoveTime => "move_time",
            Self::Seed => "seed",
            Self::Derivative => "derivative",
            Self::Rule => "rule",
            Self::SettlingThreshold => "settling_threshold",
            Self::RiseLimits => "rise_limits",
            Self::Lqr => "lqr",
        }
    }
}

impl InputError {
    /// An error about `item`.
    pub fn new(item: impl Into<String>, message: impl Into<String>) -> Self {
        Self { file: None, line: None, item: item.into(), message: message.into(), field: None }
    }

    /// An error about the design input `field` (its `item` is [`DesignField::name`]).
    pub fn of(field: DesignField, message: impl Into<String>) -> Self {
        Self { field: Some(field), ..Self::new(field.name(), message) }
    }

    /// The same error, located at `line`.
    pub fn at_line(mut self, line: usize) -> Self {
        self.line = Some(line);
        self
    }

    /// The same error, located in `file` (kept when already set).
    pub fn in_file(mut self, file: impl Into<PathBuf>) -> Self {
        if self.file.is_none() {
            self.file = Some(file.into());
        }
        self
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(file) = &self.file {
            write!(f, "{}", file.display())?;
            if let Some(line) = self.line {
                write!(f, ":{line}")?;
            }
            write!(f, ": ")?;
        } else if let Some(line) = self.line {
            write!(f, "line {line}: ")?;
        }
        // an extreme number in the message as 1e300, not as 301 digits
        let message = crate::format::compact_numbers(&self.message);
        if self.item.is_empty() {
            write!(f, "{message}")
        } else {
            write!(f, "{}: {message}", self.item)
        }
    }
}

impl std::error::Error for InputError {}

/// Reads the text file at `path` through [`crate::input::read_text`] (regular files only,
/// size-capped, UTF-8).
pub(crate) fn read_text(path: &std::path::Path) -> Result<String, Error> {
    crate::input::read_text(path)
}

/// Errors of servolab's library calls.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Bad input (file content, values, sizes).
    #[error("{0}")]
    Input(#[from] InputError),
    /// A file could not be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The OS error.
        source: std::io::Error,
    },
}

impl Error {
    /// Whether the error is the caller's input (exit code 2) rather than a failed run.
    pub fn is_input(&self) -> bool {
        matches!(self, Error::Input(_) | Error::Io { .. })
    }
}

/// Result with servolab's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;
