//! The teach pendant: jog the robot, record points, build a [`Program`].
//!
//! A [`Pendant`] is a state machine with no terminal: it takes one command line at a time
//! ([`Pendant::execute`]) and answers with a [`Reply`] — the text to show and whether the
//! program changed (so the caller saves it) or the session ends. `servolab teach` feeds it
//! lines from a terminal or a script; the commands are in [`HELP`]. Each line is read once
//! into a [`Command`] ([`Command::parse`]), which [`Pendant::run`] carries out.
//!
//! It owns a copy of the model, a [`Data`], the current joint positions `q` (always within
//! the joint limits) and the program being built. Every change of the program is checked as
//! its file would be — the program is written with [`Program::to_toml`] and read back with
//! [`parse_program`](crate::program::parse_program), which also builds its
//! [`Program::schedule`] — and refused, the program unchanged, when it would not load: what
//! is saved always plays back.
//!
//! Cartesian jogs solve [`solve_ik`](crate::ik::solve_ik) for the tool pose one step away,
//! seeded at the current `q` (default [`IkOptions`](crate::ik::IkOptions): the seed first,
//! random restarts only if it fails), and refuse a step the solver does not reach or that
//! would move a joint by more than [`MAX_JOG_JUMP`] — a jog never flips the arm into another
//! configuration.
//!
//! The parts: [`Command`] and its parser (`command.rs`), jogging (`jog.rs`), building the
//! program (`edit.rs`), the text (`display.rs`).

mod command;
mod display;
mod edit;
mod jog;
#[cfg(test)]
mod tests;

pub use command::{Command, Limit, LimitSetting, Parsed, Sign, Step, ToolAxis};
pub use display::HELP;
pub use edit::Timing;

use super::Program;
use crate::kinematics::frame_pose;
use crate::model::Model;
use crate::spatial::{rpy_of, Transform};
use crate::Data;

/// Default jog step of a revolute joint [rad].
pub const DEFAULT_JOINT_STEP: f64 = 0.05;
/// Default jog step of a prismatic joint [m].
pub const DEFAULT_PRISMATIC_STEP: f64 = 0.01;
/// Default cartesian jog step of the tool [m].
pub const DEFAULT_TOOL_STEP: f64 = 0.01;
/// Default rotation jog step of the tool [rad].
pub const DEFAULT_ROTATION_STEP: f64 = 0.05;
/// Largest joint motion a cartesian jog may cause [rad or m]; more means the solver went to
/// another arm configuration (or the arm is at a singularity), and the jog is refused.
pub const MAX_JOG_JUMP: f64 = 0.5;

/// What [`Pendant::execute`] answers.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Reply {
    /// The text to show (may be empty).
    pub text: String,
    /// Whether the program changed (the caller saves it).
    pub changed: bool,
    /// Whether the operator asked to save.
    pub save: bool,
    /// Whether the operator asked to end the session.
    pub quit: bool,
}

impl Reply {
    fn show(text: impl Into<String>) -> Self {
        Self { text: text.into(), ..Self::default() }
    }

    fn changed(text: impl Into<String>) -> Self {
        Self { text: text.into(), changed: true, ..Self::default() }
    }
}

/// The teach pendant's state: the robot, where it is, the steps and the program.
pub struct Pendant {
    model: Model,
    data: Data,
    /// The tool frame (index into the model's frames): the program's `frame`.
    frame: usize,
    /// Current joint positions, model order, within the limits [rad or m].
    q: Vec<f64>,
    /// The start configuration (`home`).
    home: Vec<f64>,
    /// Jog step of revolute joints [rad].
    joint_step: f64,
    /// Jog step of prismatic joints [m].
    prismatic_step: f64,
    /// Cartesian jog step [m].
    tool_step: f64,
    /// Rotation jog step [rad].
    rotation_step: f64,
    program: Program,
    /// The program's point names and the smallest `pK` default that may be free, kept across
    /// records (made again after any other change): a record costs O(1), not O(points).
    names: Option<(std::collections::HashSet<String>, usize)>,
}

impl Pendant {
    /// A pendant for `model` continuing `program` (empty, or loaded against `model`), its tool
    /// frame the program's `frame`. It starts at `start` (len `model.nv()`, within the
    /// limits), else at the program's last point, else at 0 moved into the limits.
    pub fn new(model: &Model, program: Program, start: Option<&[f64]>) -> Result<Self, String> {
        let names: Vec<&str> = model.joints().iter().map(|j| j.name.as_str()).collect();
        if program.joints != names {
            return Err(format!(
                "the program's joints [{}] are not those of model '{}' [{}]",
                program.joints.join(", "),
                model.name(),
                names.join(", ")
            ));
        }
        let Some(frame) = model.frame_index(&program.frame) else {
            return Err(format!("no frame '{}' in model '{}'", program.frame, model.name()));
        };
        let q = match (start, program.points.last()) {
            (Some(q), _) => q.to_vec(),
            (None, Some(p)) => p.q.clone(),
            (None, None) => model.joints().iter().map(|j| 0.0f64.clamp(j.limits.lower, j.limits.upper)).collect(),
        };
        if q.len() != model.nv() {
            return Err(format!("start: expected {} joint positions (one per joint), found {}", model.nv(), q.len()));
        }
        super::check_limits(model, &q).map_err(|(_, e)| format!("start: {e}"))?;
        Ok(Self {
            model: model.clone(),
            data: Data::new(model),
            frame,
            home: q.clone(),
            q,
            joint_step: DEFAULT_JOINT_STEP,
            prismatic_step: DEFAULT_PRISMATIC_STEP,
            tool_step: DEFAULT_TOOL_STEP,
            rotation_step: DEFAULT_ROTATION_STEP,
            program,
            names: None,
        })
    }

    /// The program built so far.
    pub fn program(&self) -> &Program {
        &self.program
    }

    /// The current joint positions, model order [rad or m].
    pub fn q(&self) -> &[f64] {
        &self.q
    }

    /// The tool frame (index into the model's frames).
    pub fn frame(&self) -> usize {
        self.frame
    }

    /// The tool frame's pose in the base frame at the current `q`.
    pub fn tool_pose(&mut self) -> Transform {
        frame_pose(&self.model, &mut self.data, &self.q, self.frame)
    }

    /// The tool pose as recorded: x, y, z [m], roll, pitch, yaw [rad].
    fn tool_array(&mut self) -> [f64; 6] {
        let pose = self.tool_pose();
        let [r, p, y] = rpy_of(&pose.rot);
        [pose.trans.x, pose.trans.y, pose.trans.z, r, p, y]
    }

    /// Runs one command line (see [`HELP`]): [`Command::parse`], then [`Pendant::run`]. An
    /// error leaves the pendant as it was and says what was expected.
    pub fn execute(&mut self, line: &str) -> Result<Reply, String> {
        let command = Command::parse(line)?;
        self.run(command)
    }

    /// Carries out one command. An error leaves the pendant as it was and says what was
    /// expected.
    pub fn run(&mut self, command: Command) -> Result<Reply, String> {
        match command {
            Command::Nothing => Ok(Reply::default()),
            Command::JogJoint { joint, sign } => {
                let i = self.joint(&joint)?;
                self.jog_joint(i, sign)
            }
            Command::SetJoint { joint, value } => {
                let i = self.joint(&joint)?;
                self.set_joint(i, &value)
            }
            Command::BadJoint(rest) => Err(self.bad_joint(&rest)),
            Command::JogTool { axis, sign } => self.jog_tool(axis, sign),
            Command::ShowSteps => Ok(Reply::show(self.steps())),
            Command::SetStep { step, value } => Ok(self.set_step(step, value)),
            Command::Show => Ok(Reply::show(self.show())),
            Command::Home => {
                self.q = self.home.clone();
                Ok(Reply::show(format!("home\n{}", self.status())))
            }
            Command::Goto(name) => self.goto(&name),
            Command::Record { name, timing } => self.record(name, &timing),
            Command::Undo => self.undo(),
            Command::Touchup(name) => self.touchup(&name),
            Command::Edit { name, timing } => self.edit(&name, timing),
            Command::Delete(name) => self.delete(&name),
            Command::List => Ok(Reply::show(self.list())),
            Command::Motion(kind) => self.motion(kind),
            Command::Profile(profile) => self.profile(profile),
            Command::Limit { limit, setting } => self.limit(limit, setting),
            Command::Blend(v) => self.blend(v),
            Command::Tolerance(v) => self.tolerance(v),
            Command::Save => {
                if self.program.points.is_empty() {
                    return Err("nothing to save: no points recorded (r records one)".into());
                }
                Ok(Reply { save: true, ..Reply::default() })
            }
            Command::Quit => Ok(Reply { quit: true, ..Reply::default() }),
            Command::Help => Ok(Reply::show(HELP)),
        }
    }
}
