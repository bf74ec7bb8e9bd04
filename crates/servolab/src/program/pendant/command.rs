//! The pendant's command language: one line becomes one [`Command`], read once.
//!
//! [`Command::parse`] decides everything the line alone decides: which command it is, its
//! arguments, their numbers and their error messages. What depends on the robot or the
//! program — joint numbers and names, point names, the motion type, a joint's unit — the
//! [`Pendant`](super::Pendant) checks when it runs the command. Where the pendant has always
//! reported such a check before a malformed argument (`edit NAME …` names a missing point
//! before a bad option, `profile` and `amax` name the wrong motion type first), the command
//! carries that argument as a [`Parsed`] and the pendant reports its error in turn.

use super::display::COMMANDS;
use super::edit::{point_args, Timing};
use crate::program::MotionKind;
use crate::trajectory::Profile;

/// An argument read with the line whose error the pendant reports only after its own checks
/// of its state (see the module docs): the value, or the complete error message.
pub type Parsed<T> = Result<T, String>;

/// `+` or `-`: the direction of a jog.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sign {
    /// `+`: up, along or about the positive axis.
    Plus,
    /// `-`: down, along or about the negative axis.
    Minus,
}

impl Sign {
    /// +1 or −1.
    pub fn factor(self) -> f64 {
        match self {
            Self::Plus => 1.0,
            Self::Minus => -1.0,
        }
    }

    /// `'+'` or `'-'`.
    pub fn symbol(self) -> char {
        match self {
            Self::Plus => '+',
            Self::Minus => '-',
        }
    }
}

/// The base axis of a tool jog: along x, y, z or about them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ToolAxis {
    /// Along the base x axis.
    X,
    /// Along the base y axis.
    Y,
    /// Along the base z axis.
    Z,
    /// About the base x axis.
    Rx,
    /// About the base y axis.
    Ry,
    /// About the base z axis.
    Rz,
}

impl ToolAxis {
    /// Every axis, in [`ToolAxis::index`] order.
    pub const ALL: [Self; 6] = [Self::X, Self::Y, Self::Z, Self::Rx, Self::Ry, Self::Rz];

    /// 0–2: along x, y, z; 3–5: about x, y, z.
    pub fn index(self) -> usize {
        self as usize
    }

    /// `"x"` … `"rz"`, as typed.
    pub fn name(self) -> &'static str {
        ["x", "y", "z", "rx", "ry", "rz"][self.index()]
    }
}

/// Which jog step `step … VALUE` sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// `joint`: revolute joints [rad].
    Joint,
    /// `prismatic`: prismatic joints [m].
    Prismatic,
    /// `tool`: cartesian jogs [m].
    Tool,
    /// `rotation` (`rot`): rotation jogs [rad].
    Rotation,
}

/// Which speed limit `vmax`/`amax` sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    /// `vmax`: the velocity limit [rad/s or m/s].
    Velocity,
    /// `amax`: the acceleration limit [rad/s² or m/s²] (ptp).
    Acceleration,
}

impl Limit {
    /// `"vmax"` or `"amax"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Velocity => "vmax",
            Self::Acceleration => "amax",
        }
    }
}

/// The arguments of `vmax`/`amax`: `VALUE` or `N VALUE`.
#[derive(Clone, Debug, PartialEq)]
pub struct LimitSetting {
    /// The joint, as typed (a 1-based number or a name); `None`: every joint.
    pub joint: Option<String>,
    /// The limit (> 0), reported after the joint.
    pub value: Parsed<f64>,
}

/// One command line (the commands of [`HELP`](super::HELP)).
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// An empty line or a comment.
    Nothing,
    /// `j N +`, `j N -` (also `jN+`, `jN-`, `+N`, `-N`): jog a joint by its step.
    JogJoint {
        /// The joint as typed: a 1-based number or a name.
        joint: String,
        /// The direction.
        sign: Sign,
    },
    /// `j N = VALUE`: set a joint.
    SetJoint {
        /// The joint as typed: a 1-based number or a name.
        joint: String,
        /// The value as typed: the joint's kind reads it (rad or `VALUEdeg`, or m).
        value: String,
    },
    /// `j …` in none of the joint forms: the text after `j`, spaces removed (its error names
    /// the model's joint count).
    BadJoint(String),
    /// `x+` … `rz-`: jog the tool along or about a base axis.
    JogTool {
        /// The axis.
        axis: ToolAxis,
        /// The direction.
        sign: Sign,
    },
    /// `step`: show the steps.
    ShowSteps,
    /// `step joint|prismatic|tool|rotation VALUE`.
    SetStep {
        /// Which step.
        step: Step,
        /// The step, > 0 [rad or m].
        value: f64,
    },
    /// `show` (`p`).
    Show,
    /// `home`.
    Home,
    /// `g NAME` (`goto`).
    Goto(String),
    /// `r [NAME] [dwell=S] [speed=F] [duration=S]` (`record`).
    Record {
        /// The name; `None`: the next default name.
        name: Option<String>,
        /// The timing given.
        timing: Timing,
    },
    /// `u` (`undo`).
    Undo,
    /// `touchup NAME`.
    Touchup(String),
    /// `edit NAME [dwell=S] [speed=F] [duration=S|none]`.
    Edit {
        /// The point, as typed.
        name: String,
        /// The timing (at least one option), reported after the point.
        timing: Parsed<Timing>,
    },
    /// `delete NAME` (`del`).
    Delete(String),
    /// `l` (`list`).
    List,
    /// `motion ptp|via`.
    Motion(MotionKind),
    /// `profile cubic|quintic|lspb`, reported after the motion type.
    Profile(Parsed<Profile>),
    /// `vmax VALUE`, `vmax N VALUE`, `amax …`.
    Limit {
        /// Which limit.
        limit: Limit,
        /// Its arguments, reported after the motion type (amax).
        setting: Parsed<LimitSetting>,
    },
    /// `blend VALUE` [s], > 0.
    Blend(f64),
    /// `tolerance VALUE` (`tol`) [rad or m], > 0.
    Tolerance(f64),
    /// `s` (`save`).
    Save,
    /// `q` (`quit`, `exit`).
    Quit,
    /// `h` (`help`, `?`).
    Help,
}

impl Command {
    /// Reads one command line: case-insensitive, a `#` starts a comment. The error says
    /// what was expected.
    pub fn parse(line: &str) -> Result<Self, String> {
        let line = line.split('#').next().unwrap_or("").trim();
        let tokens: Vec<&str> = line.split_whitespace().collect();
        let Some(first) = tokens.first() else {
            return Ok(Self::Nothing);
        };
        let cmd = first.to_lowercase();
        let args = &tokens[1..];
        if let Some((axis, sign)) = cartesian_form(&tokens.concat().to_lowercase()) {
            return Ok(Self::JogTool { axis, sign });
        }
        if let Some(rest) = joint_form(&cmd, line, args) {
            return Ok(joint_command(rest));
        }
        let none = |command: Self| match args.first() {
            Some(a) => Err(format!("`{cmd}` takes no arguments, found '{a}'")),
            None => Ok(command),
        };
        match cmd.as_str() {
            "step" => step(args),
            "show" | "p" => none(Self::Show),
            "home" => none(Self::Home),
            "g" | "goto" => Ok(Self::Goto(one("g", args, "NAME")?.to_string())),
            "r" | "record" => {
                let (name, timing) = point_args(args)?;
                Ok(Self::Record { name, timing })
            }
            "u" | "undo" => none(Self::Undo),
            "touchup" => Ok(Self::Touchup(one("touchup", args, "NAME")?.to_string())),
            "edit" => edit(args),
            "delete" | "del" => Ok(Self::Delete(one("delete", args, "NAME")?.to_string())),
            "l" | "list" => none(Self::List),
            "motion" => {
                let kind = match one("motion", args, "ptp|via")?.to_lowercase().as_str() {
                    "ptp" => MotionKind::PointToPoint,
                    "via" => MotionKind::Via,
                    s => return Err(format!("motion: expected ptp or via, found '{s}'")),
                };
                Ok(Self::Motion(kind))
            }
            "profile" => {
                let s = one("profile", args, "cubic|quintic|lspb")?.to_lowercase();
                Ok(Self::Profile(match Profile::parse(&s) {
                    Some(Profile::Step) | None => Err(format!("profile: expected cubic, quintic or lspb, found '{s}'")),
                    Some(p) => Ok(p),
                }))
            }
            "vmax" => Ok(limit(Limit::Velocity, args)),
            "amax" => Ok(limit(Limit::Acceleration, args)),
            "blend" => Ok(Self::Blend(positive("blend", one("blend", args, "VALUE")?)?)),
            "tolerance" | "tol" => Ok(Self::Tolerance(positive("tolerance", one(&cmd, args, "VALUE")?)?)),
            "s" | "save" => none(Self::Save),
            "q" | "quit" | "exit" => none(Self::Quit),
            "h" | "help" | "?" => none(Self::Help),
            _ => Err(format!("unknown command '{first}'; the commands are: {COMMANDS} (h for details)")),
        }
    }
}

/// `x+` … `rz-` (spaces removed, lowercase).
fn cartesian_form(joined: &str) -> Option<(ToolAxis, Sign)> {
    let (axis, sign) = match (joined.strip_suffix('+'), joined.strip_suffix('-')) {
        (Some(a), _) => (a, Sign::Plus),
        (_, Some(a)) => (a, Sign::Minus),
        _ => return None,
    };
    let axis = ToolAxis::ALL.into_iter().find(|a| a.name() == axis)?;
    Some((axis, sign))
}

/// The joint part of `j N +`, `jN+`, `+N`, … with the spaces removed (`N+`, `N=VALUE`), or
/// `None` when the line is not a joint command.
fn joint_form(cmd: &str, line: &str, args: &[&str]) -> Option<String> {
    if matches!(cmd, "j" | "jog") {
        return Some(args.concat());
    }
    let b = cmd.as_bytes();
    if b.len() > 1 && b[0] == b'j' && b[1].is_ascii_digit() && line.as_bytes()[0].eq_ignore_ascii_case(&b'j') {
        // `j` is one byte in either case, so line[1..] is the rest of the line
        return Some(line[1..].split_whitespace().collect());
    }
    if args.is_empty() && b.len() > 1 && (b[0] == b'+' || b[0] == b'-') && b[1..].iter().all(u8::is_ascii_digit) {
        return Some(format!("{}{}", &cmd[1..], &cmd[..1]));
    }
    None
}

/// `N+`, `N-`, `N=VALUE`.
fn joint_command(rest: String) -> Command {
    if let Some((joint, value)) = rest.split_once('=') {
        return Command::SetJoint { joint: joint.to_string(), value: value.to_string() };
    }
    if let Some(joint) = rest.strip_suffix('+') {
        return Command::JogJoint { joint: joint.to_string(), sign: Sign::Plus };
    }
    if let Some(joint) = rest.strip_suffix('-') {
        return Command::JogJoint { joint: joint.to_string(), sign: Sign::Minus };
    }
    Command::BadJoint(rest)
}

/// `step`, `step WHICH VALUE`.
fn step(args: &[&str]) -> Result<Command, String> {
    let Some(which) = args.first() else {
        return Ok(Command::ShowSteps);
    };
    let value = match args {
        [_, v] => *v,
        _ => return Err("expected `step joint|prismatic|tool|rotation VALUE`".into()),
    };
    let which = which.to_lowercase();
    let what = format!("step {which}");
    let (step, x) = match which.as_str() {
        "joint" => (Step::Joint, angle(&what, value)?),
        "rotation" | "rot" => (Step::Rotation, angle(&what, value)?),
        "prismatic" => (Step::Prismatic, number(&what, value)?),
        "tool" => (Step::Tool, number(&what, value)?),
        _ => return Err(format!("step: expected joint, prismatic, tool or rotation, found '{which}'")),
    };
    if x <= 0.0 {
        return Err(format!("{what}: expected a finite number > 0, found {x}"));
    }
    Ok(Command::SetStep { step, value: x })
}

/// `edit NAME OPTIONS…`.
fn edit(args: &[&str]) -> Result<Command, String> {
    let Some((name, rest)) = args.split_first() else {
        return Err("expected `edit NAME [dwell=S] [speed=F] [duration=S|none]`, found no name".into());
    };
    let timing = point_args(rest).and_then(|(extra, timing)| {
        if let Some(x) = extra {
            return Err(format!("edit {name}: expected dwell=, speed= or duration=, found '{x}'"));
        }
        if timing.is_empty() {
            return Err(format!("edit {name}: expected dwell=S, speed=F or duration=S|none, found none"));
        }
        Ok(timing)
    });
    Ok(Command::Edit { name: name.to_string(), timing })
}

/// `vmax VALUE`, `vmax N VALUE`, `amax …`.
fn limit(limit: Limit, args: &[&str]) -> Command {
    let cmd = limit.name();
    let setting = match args {
        [v] => Ok(LimitSetting { joint: None, value: positive(cmd, v) }),
        [j, v] => Ok(LimitSetting { joint: Some(j.to_string()), value: positive(cmd, v) }),
        _ => Err(format!("expected `{cmd} VALUE` or `{cmd} N VALUE`")),
    };
    Command::Limit { limit, setting }
}

/// The single argument of `cmd`.
fn one<'a>(cmd: &str, args: &[&'a str], what: &str) -> Result<&'a str, String> {
    match args {
        [a] => Ok(a),
        [] => Err(format!("expected `{cmd} {what}`, found no {}", what.to_lowercase())),
        _ => Err(format!("expected `{cmd} {what}`, found {} arguments", args.len())),
    }
}

/// A finite number.
pub(super) fn number(what: &str, s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(format!("{what}: expected a number, found '{s}'")),
    }
}

/// A finite number > 0.
pub(super) fn positive(what: &str, s: &str) -> Result<f64, String> {
    let x = number(what, s)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("{what}: expected a finite number > 0, found {x}"))
    }
}

/// An angle [rad], or in degrees with a `deg` or `°` suffix.
pub(super) fn angle(what: &str, s: &str) -> Result<f64, String> {
    let lower = s.to_lowercase();
    match lower.strip_suffix("deg").or_else(|| lower.strip_suffix('°')) {
        Some(d) => number(what, d).map(f64::to_radians),
        None => number(what, s),
    }
}
