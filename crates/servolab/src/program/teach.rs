//! The teach pendant: jog the robot, record points, build a [`Program`].
//!
//! A [`Pendant`] is a state machine with no terminal: it takes one command line at a time
//! ([`Pendant::execute`]) and answers with a [`Reply`] — the text to show and whether the
//! program changed (so the caller saves it) or the session ends. `servolab teach` feeds it
//! lines from a terminal or a script; the commands are in [`HELP`].
//!
//! It owns a copy of the model, a [`Data`], the current joint positions `q` (always within
//! the joint limits) and the program being built. Every change of the program is checked as
//! its file would be — the program is written with [`Program::to_toml`] and read back with
//! [`parse_program`], which also builds its [`Program::schedule`] — and refused, the program
//! unchanged, when it would not load: what is saved always plays back.
//!
//! Cartesian jogs solve [`solve_ik`] for the tool pose one step away, seeded at the current
//! `q` (default [`IkOptions`]: the seed first, random restarts only if it fails), and refuse
//! a step the solver does not reach or that would move a joint by more than
//! [`MAX_JOG_JUMP`] — a jog never flips the arm into another configuration.

use super::{parse_program, MotionKind, Point, Program};
use crate::ik::{solve_ik, IkOptions, IkSolution, IkTarget};
use crate::kinematics::frame_pose;
use crate::model::{JointKind, Model};
use crate::spatial::{rot_axis_angle, rpy_of, Transform, Vec3};
use crate::trajectory::Profile;
use crate::Data;
use std::fmt::Write;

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

/// The command reference, as `help` prints it.
pub const HELP: &str = "\
Jog (N = 1…n in model order, or the joint's name)
  j N +   j N -        jog joint N by the joint step (also jN+, jN-, +N, -N); stops at its limits
  j N = VALUE          set joint N [rad, or VALUEdeg; m for a prismatic joint]
  x+ x- y+ y- z+ z-    move the tool along the base axes by the tool step, orientation kept (IK)
  rx+ rx- ry+ ry- rz+ rz-   turn the tool about the base axes through its origin by the rotation step
  step                 show the steps
  step joint|prismatic|tool|rotation VALUE   set a step (rad, m, m, rad; VALUEdeg for angles)
  show  (p)            joint positions and the tool pose (x y z [m], roll pitch yaw [rad])
  home                 back to the start configuration
  g NAME  (goto)       move to a recorded point
Record
  r [NAME] [dwell=S] [speed=F] [duration=S]   record the current position (also `record`);
                       default name p1, p2, …; dwell [s] ≥ 0, speed in (0, 1] of the limits,
                       duration [s] of the move into it (ptp)
  u  (undo)            remove the last recorded point
  touchup NAME         move point NAME to the current position
  edit NAME [dwell=S] [speed=F] [duration=S|none]   change a point's timing
  delete NAME          remove point NAME
  l  (list)            the recorded points and the motion
Motion (the whole program)
  motion ptp|via       stop at every point | one blended path through them
  profile cubic|quintic|lspb   the ptp profile
  vmax VALUE, vmax N VALUE     speed limit [rad/s or m/s], every joint or joint N
  amax VALUE, amax N VALUE     acceleration limit [rad/s² or m/s²] (ptp)
  blend VALUE          the blend time at each via point [s] (via)
  tolerance VALUE      a point is reached when every joint is this close [rad or m]
Session
  s  (save)            write the program (it is also saved after every change)
  q  (quit, exit)      save and leave
  h  (help, ?)         this text
Commands are case-insensitive; a # starts a comment.";

/// The short list in the error for an unknown command.
const COMMANDS: &str = "j N +|-|=, x± y± z±, rx± ry± rz±, step, show (p), home, g NAME, r [NAME], u, \
                        touchup, edit, delete, l, motion, profile, vmax, amax, blend, tolerance, s, q, h";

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

/// The optional timing of `r` and `edit`: `dwell=`, `speed=`, `duration=`.
#[derive(Default)]
struct Timing {
    dwell: Option<f64>,
    speed: Option<f64>,
    /// `Some(None)`: `duration=none`, back to the limits.
    duration: Option<Option<f64>>,
}

impl Timing {
    fn is_empty(&self) -> bool {
        self.dwell.is_none() && self.speed.is_none() && self.duration.is_none()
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

    /// Runs one command line (see [`HELP`]). An error leaves the pendant as it was and says
    /// what was expected.
    pub fn execute(&mut self, line: &str) -> Result<Reply, String> {
        let line = line.split('#').next().unwrap_or("").trim();
        let tokens: Vec<&str> = line.split_whitespace().collect();
        let Some(first) = tokens.first() else {
            return Ok(Reply::default());
        };
        let cmd = first.to_lowercase();
        let args = &tokens[1..];
        if let Some((axis, sign)) = cartesian_form(&tokens.concat().to_lowercase()) {
            return self.jog_tool(axis, sign);
        }
        if let Some(rest) = joint_form(&cmd, line, args) {
            return self.joint_command(&rest);
        }
        let none = |reply: Reply| match args.first() {
            Some(a) => Err(format!("`{cmd}` takes no arguments, found '{a}'")),
            None => Ok(reply),
        };
        match cmd.as_str() {
            "step" => self.step(args),
            "show" | "p" => {
                let text = self.show();
                none(Reply::show(text))
            }
            "home" => {
                none(Reply::default())?;
                self.q = self.home.clone();
                Ok(Reply::show(format!("home\n{}", self.status())))
            }
            "g" | "goto" => self.goto(args),
            "r" | "record" => self.record(args),
            "u" | "undo" => {
                none(Reply::default())?;
                self.undo()
            }
            "touchup" => self.touchup(args),
            "edit" => self.edit(args),
            "delete" | "del" => self.delete(args),
            "l" | "list" => {
                let text = self.list();
                none(Reply::show(text))
            }
            "motion" => self.motion(args),
            "profile" => self.profile(args),
            "vmax" | "amax" => self.limit(&cmd, args),
            "blend" => self.blend(args),
            "tolerance" | "tol" => {
                let v = positive("tolerance", one(&cmd, args, "VALUE")?)?;
                let mut new = self.program.clone();
                new.motion.tolerance = v;
                self.commit(new)?;
                Ok(Reply::changed(format!(
                    "tolerance {v} rad (or m): a point is reached when every joint is this close"
                )))
            }
            "s" | "save" => {
                none(Reply::default())?;
                if self.program.points.is_empty() {
                    return Err("nothing to save: no points recorded (r records one)".into());
                }
                Ok(Reply { save: true, ..Reply::default() })
            }
            "q" | "quit" | "exit" => none(Reply { quit: true, ..Reply::default() }),
            "h" | "help" | "?" => none(Reply::show(HELP)),
            _ => Err(format!("unknown command '{first}'; the commands are: {COMMANDS} (h for details)")),
        }
    }

    // ---- jogging ----

    /// `j N +`, `j N -`, `j N = VALUE`, given as `N+`, `N-`, `N=VALUE` (spaces removed).
    fn joint_command(&mut self, rest: &str) -> Result<Reply, String> {
        if let Some((spec, value)) = rest.split_once('=') {
            let i = self.joint(spec)?;
            return self.set_joint(i, value);
        }
        if let Some(spec) = rest.strip_suffix('+') {
            let i = self.joint(spec)?;
            return self.jog_joint(i, 1.0);
        }
        if let Some(spec) = rest.strip_suffix('-') {
            let i = self.joint(spec)?;
            return self.jog_joint(i, -1.0);
        }
        Err(format!(
            "expected `j N +`, `j N -` or `j N = VALUE` (N = 1…{} or a joint name), found `j {rest}`",
            self.model.nv()
        ))
    }

    /// Joint index of `spec`: 1-based number or name (case-insensitive).
    fn joint(&self, spec: &str) -> Result<usize, String> {
        let n = self.model.nv();
        let names: Vec<&str> = self.model.joints().iter().map(|j| j.name.as_str()).collect();
        if let Ok(k) = spec.parse::<usize>() {
            if (1..=n).contains(&k) {
                return Ok(k - 1);
            }
            return Err(format!("joint {k}: expected a joint number 1 to {n}, or a joint name"));
        }
        if let Some(i) = names.iter().position(|m| m.eq_ignore_ascii_case(spec)) {
            return Ok(i);
        }
        if spec.is_empty() {
            return Err(format!("expected a joint (1 to {n} or a name: {}), found none", names.join(", ")));
        }
        Err(format!(
            "no joint '{spec}' in model '{}': expected 1 to {n} or one of {}",
            self.model.name(),
            names.join(", ")
        ))
    }

    fn jog_joint(&mut self, i: usize, sign: f64) -> Result<Reply, String> {
        let j = &self.model.joints()[i];
        let step = if j.kind == JointKind::Prismatic { self.prismatic_step } else { self.joint_step };
        let (lo, hi) = (j.limits.lower, j.limits.upper);
        let cur = self.q[i];
        let (limit, side, dir) = if sign > 0.0 { (hi, "upper", '+') } else { (lo, "lower", '-') };
        if (sign > 0.0 && cur >= hi) || (sign < 0.0 && cur <= lo) {
            return Err(format!(
                "joint {} '{}' is at its {side} limit {limit} {}: it cannot move further {dir}",
                i + 1,
                j.name,
                unit(j.kind)
            ));
        }
        let want = cur + sign * step;
        self.q[i] = want.clamp(lo, hi);
        let mut text = self.joint_line(i);
        if self.q[i] != want {
            text.push_str(&format!(" — stopped at its {side} limit"));
        }
        Ok(Reply::show(format!("{text}\n{}", self.status())))
    }

    fn set_joint(&mut self, i: usize, value: &str) -> Result<Reply, String> {
        let j = &self.model.joints()[i];
        let what = format!("joint {} '{}'", i + 1, j.name);
        let x = match j.kind {
            JointKind::Revolute => angle(&what, value)?,
            JointKind::Prismatic => number(&what, value)?,
        };
        let (lo, hi) = (j.limits.lower, j.limits.upper);
        if !(lo..=hi).contains(&x) {
            let u = unit(j.kind);
            return Err(format!("{what}: expected a value within its limits [{lo}, {hi}] {u}, found {x} {u}"));
        }
        self.q[i] = x;
        Ok(Reply::show(format!("{}\n{}", self.joint_line(i), self.status())))
    }

    /// Moves the tool by one step along (axis 0–2) or about (axis 3–5) the base axes.
    fn jog_tool(&mut self, axis: usize, sign: f64) -> Result<Reply, String> {
        let what = format!("{}{}", ["x", "y", "z", "rx", "ry", "rz"][axis], if sign > 0.0 { '+' } else { '-' });
        let pose = self.tool_pose();
        let mut target = pose;
        if axis < 3 {
            target.trans[axis] += sign * self.tool_step;
        } else {
            let mut e = Vec3::zeros();
            e[axis - 3] = 1.0;
            target.rot = rot_axis_angle(&e, sign * self.rotation_step) * pose.rot;
        }
        let mut sol = self.ik(&IkTarget::pose(&target))?;
        let mut note = String::new();
        if !sol.reached && axis < 3 && self.model.nv() < 6 {
            // an arm with fewer than six joints may not hold the orientation: position only
            let pos = self.ik(&IkTarget::position(target.trans))?;
            if pos.reached {
                sol = pos;
                note = format!(" (orientation not kept: the arm has {} joints)", self.model.nv());
            }
        }
        if !sol.reached {
            return Err(format!(
                "cannot jog {what}: the tool cannot get there with its orientation kept (best residual {:.2e} m, \
                 {:.2e} rad): out of reach, at a singularity or blocked by a joint limit; q unchanged",
                sol.position_error, sol.orientation_error
            ));
        }
        let (k, jump) =
            sol.q.iter().zip(&self.q).map(|(a, b)| (a - b).abs()).enumerate().fold((0, 0.0), |m, (k, d)| {
                if d > m.1 {
                    (k, d)
                } else {
                    m
                }
            });
        if jump > MAX_JOG_JUMP {
            let j = &self.model.joints()[k];
            return Err(format!(
                "cannot jog {what}: joint {} '{}' would jump {jump:.3} {} (more than {MAX_JOG_JUMP}): the nearest \
                 solution is another arm configuration (a singularity is near); jog the joints instead; q unchanged",
                k + 1,
                j.name,
                unit(j.kind)
            ));
        }
        self.q = sol.q;
        Ok(Reply::show(format!("{what}{note}\n{}", self.status())))
    }

    fn ik(&mut self, target: &IkTarget) -> Result<IkSolution, String> {
        solve_ik(&self.model, &mut self.data, self.frame, target, &self.q, &IkOptions::default())
            .map_err(|e| e.to_string())
    }

    fn step(&mut self, args: &[&str]) -> Result<Reply, String> {
        let Some(which) = args.first() else {
            return Ok(Reply::show(self.steps()));
        };
        let value = match args {
            [_, v] => *v,
            _ => return Err("expected `step joint|prismatic|tool|rotation VALUE`".into()),
        };
        let which = which.to_lowercase();
        let x = match which.as_str() {
            "joint" | "rotation" | "rot" => angle(&format!("step {which}"), value)?,
            "prismatic" | "tool" => number(&format!("step {which}"), value)?,
            _ => return Err(format!("step: expected joint, prismatic, tool or rotation, found '{which}'")),
        };
        if x <= 0.0 {
            return Err(format!("step {which}: expected a finite number > 0, found {x}"));
        }
        match which.as_str() {
            "joint" => self.joint_step = x,
            "prismatic" => self.prismatic_step = x,
            "tool" => self.tool_step = x,
            _ => self.rotation_step = x,
        }
        Ok(Reply::show(self.steps()))
    }

    fn goto(&mut self, args: &[&str]) -> Result<Reply, String> {
        let name = one("g", args, "NAME")?;
        let k = self.point(name)?;
        self.q = self.program.points[k].q.clone();
        let status = self.status();
        Ok(Reply::show(format!("at point {} '{}'\n{status}", k + 1, self.program.points[k].name)))
    }

    // ---- recording ----

    fn record(&mut self, args: &[&str]) -> Result<Reply, String> {
        let (name, timing) = point_args(args)?;
        let name = name.unwrap_or_else(|| self.program.next_name());
        if let Some(k) = self.program.points.iter().position(|p| p.name == name) {
            return Err(format!(
                "a point named '{name}' exists already (point {}): names must be unique (`touchup {name}` moves it here)",
                k + 1
            ));
        }
        let mut p = Point::new(name, self.q.clone());
        p.tool = Some(self.tool_array());
        apply_timing(&mut p, &timing, self.program.points.is_empty())?;
        let mut new = self.program.clone();
        new.points.push(p);
        self.commit(new)?;
        let k = self.program.points.len();
        let status = self.status();
        let text = format!("recorded point {k} '{}'{}\n{status}", self.program.points[k - 1].name, self.timing(k - 1));
        Ok(Reply::changed(text))
    }

    fn undo(&mut self) -> Result<Reply, String> {
        let Some(last) = self.program.points.last() else {
            return Err("nothing to undo: no points recorded".into());
        };
        let name = last.name.clone();
        let mut new = self.program.clone();
        new.points.pop();
        self.commit(new)?;
        Ok(Reply::changed(format!("removed point '{name}' ({} left)", points(self.program.points.len()))))
    }

    fn touchup(&mut self, args: &[&str]) -> Result<Reply, String> {
        let k = self.point(one("touchup", args, "NAME")?)?;
        let mut new = self.program.clone();
        new.points[k].q = self.q.clone();
        new.points[k].tool = Some(self.tool_array());
        self.commit(new)?;
        let status = self.status();
        Ok(Reply::changed(format!("point {} '{}' moved here\n{status}", k + 1, self.program.points[k].name)))
    }

    fn edit(&mut self, args: &[&str]) -> Result<Reply, String> {
        let Some((name, rest)) = args.split_first() else {
            return Err("expected `edit NAME [dwell=S] [speed=F] [duration=S|none]`, found no name".into());
        };
        let k = self.point(name)?;
        let (extra, timing) = point_args(rest)?;
        if let Some(x) = extra {
            return Err(format!("edit {name}: expected dwell=, speed= or duration=, found '{x}'"));
        }
        if timing.is_empty() {
            return Err(format!("edit {name}: expected dwell=S, speed=F or duration=S|none, found none"));
        }
        let mut new = self.program.clone();
        apply_timing(&mut new.points[k], &timing, k == 0)?;
        self.commit(new)?;
        Ok(Reply::changed(format!("point {} '{}'{}", k + 1, self.program.points[k].name, self.timing(k))))
    }

    fn delete(&mut self, args: &[&str]) -> Result<Reply, String> {
        let k = self.point(one("delete", args, "NAME")?)?;
        let mut new = self.program.clone();
        let p = new.points.remove(k);
        if let Some(first) = new.points.first_mut() {
            // the new first point is where the program starts: nothing moves into it
            first.speed = 1.0;
            first.duration = None;
        }
        self.commit(new)?;
        Ok(Reply::changed(format!("deleted point '{}' ({} left)", p.name, points(self.program.points.len()))))
    }

    /// The index of the point named `name` (exactly, else the one matching ignoring case).
    fn point(&self, name: &str) -> Result<usize, String> {
        let pts = &self.program.points;
        if let Some(k) = pts.iter().position(|p| p.name == name) {
            return Ok(k);
        }
        let fold: Vec<usize> = (0..pts.len()).filter(|&k| pts[k].name.eq_ignore_ascii_case(name)).collect();
        if let [k] = fold[..] {
            return Ok(k);
        }
        if pts.is_empty() {
            return Err(format!("no point '{name}': no points recorded"));
        }
        let names: Vec<&str> = pts.iter().map(|p| p.name.as_str()).collect();
        Err(format!("no point '{name}'; the points are: {}", names.join(", ")))
    }

    // ---- motion ----

    fn motion(&mut self, args: &[&str]) -> Result<Reply, String> {
        let kind = match one("motion", args, "ptp|via")?.to_lowercase().as_str() {
            "ptp" => MotionKind::PointToPoint,
            "via" => MotionKind::Via,
            s => return Err(format!("motion: expected ptp or via, found '{s}'")),
        };
        let mut new = self.program.clone();
        new.motion.kind = kind;
        self.commit(new)?;
        Ok(Reply::changed(self.motion_line()))
    }

    fn profile(&mut self, args: &[&str]) -> Result<Reply, String> {
        let s = one("profile", args, "cubic|quintic|lspb")?.to_lowercase();
        if self.program.motion.kind == MotionKind::Via {
            return Err("profile applies to motion ptp (a via path has blends): `motion ptp` first".into());
        }
        let profile = match Profile::parse(&s) {
            Some(Profile::Step) | None => return Err(format!("profile: expected cubic, quintic or lspb, found '{s}'")),
            Some(p) => p,
        };
        let mut new = self.program.clone();
        new.motion.profile = profile;
        self.commit(new)?;
        Ok(Reply::changed(self.motion_line()))
    }

    /// `vmax VALUE`, `vmax N VALUE`, `amax …`.
    fn limit(&mut self, cmd: &str, args: &[&str]) -> Result<Reply, String> {
        if cmd == "amax" && self.program.motion.kind == MotionKind::Via {
            return Err(
                "amax applies to motion ptp (a via path's accelerations follow from its blend time): `blend VALUE`"
                    .into(),
            );
        }
        let (joint, value) = match args {
            [v] => (None, *v),
            [j, v] => (Some(self.joint(j)?), *v),
            _ => return Err(format!("expected `{cmd} VALUE` or `{cmd} N VALUE`")),
        };
        let v = positive(cmd, value)?;
        let mut new = self.program.clone();
        let list = if cmd == "vmax" { &mut new.motion.max_velocity } else { &mut new.motion.max_acceleration };
        match joint {
            Some(i) => list[i] = v,
            None => list.iter_mut().for_each(|x| *x = v),
        }
        self.commit(new)?;
        Ok(Reply::changed(self.motion_line()))
    }

    fn blend(&mut self, args: &[&str]) -> Result<Reply, String> {
        let v = positive("blend", one("blend", args, "VALUE")?)?;
        if self.program.motion.kind != MotionKind::Via {
            return Err("blend applies to motion via: `motion via` first".into());
        }
        let mut new = self.program.clone();
        new.motion.acceleration_time = v;
        self.commit(new)?;
        Ok(Reply::changed(self.motion_line()))
    }

    /// Replaces the program by `new` if its file would load (and schedule); else refuses.
    fn commit(&mut self, new: Program) -> Result<(), String> {
        if !new.points.is_empty() {
            parse_program(&new.to_toml(), &self.model).map_err(|mut e| {
                e.line = None; // a line of the text written for the check, not of any file
                format!("refused, the program would not play back: {e}")
            })?;
        }
        self.program = new;
        Ok(())
    }

    // ---- text ----

    fn tool_array(&mut self) -> [f64; 6] {
        let pose = self.tool_pose();
        let [r, p, y] = rpy_of(&pose.rot);
        [pose.trans.x, pose.trans.y, pose.trans.z, r, p, y]
    }

    /// `q = […] | tool x y z = … m, rpy = … rad`.
    fn status(&mut self) -> String {
        let q: Vec<String> = self.q.iter().map(|&x| fixed(x, 4)).collect();
        let t = self.tool_array();
        let xyz: Vec<String> = t[..3].iter().map(|&x| fixed(x, 5)).collect();
        let rpy: Vec<String> = t[3..].iter().map(|&x| fixed(x, 4)).collect();
        format!("q = [{}] | tool {} m, rpy {} rad", q.join(", "), xyz.join(" "), rpy.join(" "))
    }

    /// `joint 2 'joint2' = 0.8354 rad (47.87°)`.
    fn joint_line(&self, i: usize) -> String {
        let j = &self.model.joints()[i];
        match j.kind {
            JointKind::Revolute => {
                format!(
                    "joint {} '{}' = {} rad ({}°)",
                    i + 1,
                    j.name,
                    fixed(self.q[i], 4),
                    fixed(self.q[i].to_degrees(), 2)
                )
            }
            JointKind::Prismatic => format!("joint {} '{}' = {} m", i + 1, j.name, fixed(self.q[i], 4)),
        }
    }

    fn steps(&self) -> String {
        format!(
            "steps: joint {} rad ({:.2}°), prismatic {} m, tool {} m, rotation {} rad ({:.2}°)",
            self.joint_step,
            self.joint_step.to_degrees(),
            self.prismatic_step,
            self.tool_step,
            self.rotation_step,
            self.rotation_step.to_degrees()
        )
    }

    fn show(&mut self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "  # {:<16} {:>10} {:>10}   limits", "joint", "q", "q [deg]");
        for (i, j) in self.model.joints().iter().enumerate() {
            let x = self.q[i];
            let (lo, hi) = (j.limits.lower, j.limits.upper);
            let deg = if j.kind == JointKind::Revolute { fixed(x.to_degrees(), 3) } else { "-".into() };
            let at = if x <= lo {
                "  at lower limit"
            } else if x >= hi {
                "  at upper limit"
            } else {
                ""
            };
            let _ = writeln!(
                s,
                "{:>3} {:<16} {:>10} {:>10}   [{lo:.4}, {hi:.4}] {}{at}",
                i + 1,
                j.name,
                fixed(x, 5),
                deg,
                unit(j.kind)
            );
        }
        let t = self.tool_array().map(|x| fixed(x, 5));
        let _ = writeln!(
            s,
            "tool {}: x {} y {} z {} m | roll {} pitch {} yaw {} rad",
            self.program.frame, t[0], t[1], t[2], t[3], t[4], t[5]
        );
        let _ = write!(s, "{}; {} recorded", self.steps(), points(self.program.points.len()));
        s
    }

    fn list(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "{}, {}", points(self.program.points.len()), self.motion_line());
        for (k, p) in self.program.points.iter().enumerate() {
            let q: Vec<String> = p.q.iter().map(|&x| fixed(x, 4)).collect();
            let tool = p.tool.map(|t| format!(" tool {} {} {} m", fixed(t[0], 4), fixed(t[1], 4), fixed(t[2], 4)));
            let tool = tool.unwrap_or_default();
            let _ = writeln!(s, "{:>3} {:<12} q [{}]{tool}{}", k + 1, p.name, q.join(", "), self.timing(k));
        }
        s.trim_end().to_string()
    }

    /// `, dwell 0.5 s, speed 0.5` (what differs from the defaults).
    fn timing(&self, k: usize) -> String {
        let p = &self.program.points[k];
        let mut s = String::new();
        if p.dwell != 0.0 {
            let _ = write!(s, ", dwell {} s", p.dwell);
        }
        if p.speed != 1.0 {
            let _ = write!(s, ", speed {}", p.speed);
        }
        if let Some(d) = p.duration {
            let _ = write!(s, ", duration {d} s");
        }
        s
    }

    fn motion_line(&self) -> String {
        let m = &self.program.motion;
        let per = |xs: &[f64]| match xs.first() {
            Some(&x) if xs.iter().all(|&y| y == x) => format!("{x}"),
            _ => format!("{xs:?}"),
        };
        match m.kind {
            MotionKind::PointToPoint => format!(
                "motion ptp, profile {}, vmax {} rad/s, amax {} rad/s², tolerance {} rad",
                m.profile.name(),
                per(&m.max_velocity),
                per(&m.max_acceleration),
                m.tolerance
            ),
            MotionKind::Via => format!(
                "motion via, vmax {} rad/s, blend {} s, tolerance {} rad",
                per(&m.max_velocity),
                m.acceleration_time,
                m.tolerance
            ),
        }
    }
}

/// `x+` … `rz-` (spaces removed, lowercase): (axis 0–5, ±1).
fn cartesian_form(joined: &str) -> Option<(usize, f64)> {
    let (axis, sign) = match (joined.strip_suffix('+'), joined.strip_suffix('-')) {
        (Some(a), _) => (a, 1.0),
        (_, Some(a)) => (a, -1.0),
        _ => return None,
    };
    let axis = ["x", "y", "z", "rx", "ry", "rz"].iter().position(|a| *a == axis)?;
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

/// The name and the `key=value` options of `r` and `edit` (spaces around `=` allowed).
fn point_args(args: &[&str]) -> Result<(Option<String>, Timing), String> {
    let mut joined = args.join(" ");
    while joined.contains(" =") || joined.contains("= ") {
        joined = joined.replace(" =", "=").replace("= ", "=");
    }
    let mut name: Option<String> = None;
    let mut t = Timing::default();
    for a in joined.split_whitespace() {
        match a.split_once('=') {
            Some((k, v)) => match k.to_lowercase().as_str() {
                "dwell" => {
                    let x = number("dwell", v)?;
                    if x < 0.0 {
                        return Err(format!("dwell: expected a time ≥ 0 [s], found {x}"));
                    }
                    t.dwell = Some(x);
                }
                "speed" => {
                    let x = number("speed", v)?;
                    if !(x > 0.0 && x <= 1.0) {
                        return Err(format!("speed: expected a fraction of the speed limits in (0, 1], found {x}"));
                    }
                    t.speed = Some(x);
                }
                "duration" if v.eq_ignore_ascii_case("none") => t.duration = Some(None),
                "duration" => t.duration = Some(Some(positive("duration", v)?)),
                _ => {
                    return Err(format!(
                        "unknown option '{k}=': expected dwell=SECONDS, speed=FRACTION or duration=SECONDS"
                    ))
                }
            },
            None => match &name {
                None => name = Some(a.to_string()),
                Some(n) => return Err(format!("expected one name, found '{n}' and '{a}' (a name has no spaces)")),
            },
        }
    }
    Ok((name, t))
}

/// Applies `t` to `p`; the first point of a program takes no speed or duration.
fn apply_timing(p: &mut Point, t: &Timing, first: bool) -> Result<(), String> {
    if first && (t.speed.is_some() || matches!(t.duration, Some(Some(_)))) {
        return Err(format!(
            "point '{}' is the first point, where the program starts: nothing moves into it, so it takes no speed \
             or duration",
            p.name
        ));
    }
    if let Some(d) = t.dwell {
        p.dwell = d;
    }
    if let Some(s) = t.speed {
        p.speed = s;
    }
    if let Some(d) = t.duration {
        p.duration = d;
    }
    Ok(())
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
fn number(what: &str, s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() => Ok(x),
        _ => Err(format!("{what}: expected a number, found '{s}'")),
    }
}

/// A finite number > 0.
fn positive(what: &str, s: &str) -> Result<f64, String> {
    let x = number(what, s)?;
    if x > 0.0 {
        Ok(x)
    } else {
        Err(format!("{what}: expected a finite number > 0, found {x}"))
    }
}

/// An angle [rad], or in degrees with a `deg` or `°` suffix.
fn angle(what: &str, s: &str) -> Result<f64, String> {
    let lower = s.to_lowercase();
    match lower.strip_suffix("deg").or_else(|| lower.strip_suffix('°')) {
        Some(d) => number(what, d).map(f64::to_radians),
        None => number(what, s),
    }
}

/// `x` with `digits` decimals, without the sign of a value that rounds to zero.
fn fixed(x: f64, digits: usize) -> String {
    let s = format!("{x:.digits$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|c| c == b'0' || c == b'.') => rest.to_string(),
        _ => s,
    }
}

fn unit(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "rad",
        JointKind::Prismatic => "m",
    }
}

/// `1 point`, `3 points`.
fn points(n: usize) -> String {
    if n == 1 {
        "1 point".into()
    } else {
        format!("{n} points")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::builtin;
    use crate::spatial::rot_rpy;
    use std::f64::consts::{FRAC_PI_4, PI};

    /// The Puma's nominal configuration: Corke's `qn` = (0, π/4, π, 0, π/4, 0), joint 3 as −π,
    /// the same angle within the model's range.
    const QN: [f64; 6] = [0.0, FRAC_PI_4, -PI, 0.0, FRAC_PI_4, 0.0];

    fn puma() -> Model {
        builtin::load("puma560").unwrap()
    }

    fn pendant(model: &Model, start: Option<&[f64]>) -> Pendant {
        let program = Program::new("builtin:test", model, model.default_tool_frame());
        Pendant::new(model, program, start).unwrap()
    }

    fn run(p: &mut Pendant, line: &str) -> Reply {
        p.execute(line).unwrap_or_else(|e| panic!("`{line}`: {e}"))
    }

    /// The error of `line`; the pendant's q and program must be unchanged by it.
    fn refused(p: &mut Pendant, line: &str) -> String {
        let (q, program) = (p.q.clone(), p.program.clone());
        let e = p.execute(line).expect_err(line);
        assert_eq!(p.q, q, "`{line}` moved the robot");
        assert_eq!(p.program, program, "`{line}` changed the program");
        e
    }

    fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
    }

    #[test]
    fn joint_jog_moves_by_the_step_in_every_spelling() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        for (line, dq) in [
            ("j 2 +", 0.05),
            ("j2-", -0.05),
            ("+2", 0.05),
            ("-2", -0.05),
            ("J 2 +", 0.05),
            ("j joint2 -", -0.05),
            ("jog JOINT2 +", 0.05),
            ("j2 -", -0.05),
            ("j 2+", 0.05),
        ] {
            let before = p.q[1];
            let r = run(&mut p, line);
            assert!(!r.changed && !r.quit, "{line}");
            assert!((p.q[1] - before - dq).abs() < 1e-12, "{line}: {} → {}", before, p.q[1]);
            assert!(r.text.contains("joint 2 'joint2'"), "{line}: {}", r.text);
            assert_eq!(&p.q[2..], &QN[2..]);
        }
        run(&mut p, "step joint 0.1");
        let before = p.q[5];
        run(&mut p, "j 6 -");
        assert!((p.q[5] - before + 0.1).abs() < 1e-12);
    }

    #[test]
    fn joint_jog_stops_at_the_limit_and_refuses_to_go_further() {
        let m = puma();
        let hi = m.joints()[0].limits.upper;
        let lo = m.joints()[0].limits.lower;
        let mut p = pendant(&m, Some(&QN));
        run(&mut p, &format!("j 1 = {}", hi - 0.02));
        let r = run(&mut p, "j 1 +");
        assert_eq!(p.q[0], hi);
        assert!(r.text.contains("stopped at its upper limit"), "{}", r.text);
        let e = refused(&mut p, "j 1 +");
        assert!(e.contains("at its upper limit") && e.contains("cannot move further +"), "{e}");
        // the other way is free
        run(&mut p, "j 1 -");
        assert!((p.q[0] - (hi - 0.05)).abs() < 1e-12);
        run(&mut p, &format!("j 1 = {lo}"));
        let e = refused(&mut p, "-1");
        assert!(e.contains("at its lower limit"), "{e}");
        assert!(run(&mut p, "show").text.contains("at lower limit"));
    }

    #[test]
    fn set_joint_takes_radians_or_degrees_within_the_limits() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        run(&mut p, "j 2 = 0.5");
        assert_eq!(p.q[1], 0.5);
        run(&mut p, "j2=30deg");
        assert!((p.q[1] - 30f64.to_radians()).abs() < 1e-15);
        run(&mut p, "j joint3 = -90°");
        assert!((p.q[2] + 90f64.to_radians()).abs() < 1e-15);
        let e = refused(&mut p, "j 2 = 10");
        assert!(e.contains("within its limits") && e.contains("found 10 rad"), "{e}");
        assert!(refused(&mut p, "j 2 = abc").contains("expected a number, found 'abc'"));
        assert!(refused(&mut p, "j 2 = nan").contains("expected a number"));
        assert!(refused(&mut p, "j 7 +").contains("1 to 6"));
        assert!(refused(&mut p, "j elbow +").contains("no joint 'elbow'"));
        assert!(refused(&mut p, "j 2").contains("expected `j N +`"));
        assert!(refused(&mut p, "j +").contains("expected a joint"));
    }

    #[test]
    fn prismatic_joints_jog_by_the_prismatic_step() {
        let m = builtin::load("stanford").unwrap();
        let i = m.joints().iter().position(|j| j.kind == JointKind::Prismatic).unwrap();
        let lower = m.joints()[i].limits.lower;
        let mut p = pendant(&m, None);
        // the default start is 0 moved into the limits
        assert_eq!(p.q[i], lower);
        let r = run(&mut p, &format!("j {} +", i + 1));
        assert!((p.q[i] - lower - DEFAULT_PRISMATIC_STEP).abs() < 1e-15);
        assert!(r.text.contains(" m"), "{}", r.text);
        run(&mut p, "step prismatic 0.05");
        run(&mut p, &format!("j {} +", i + 1));
        assert!((p.q[i] - lower - 0.06).abs() < 1e-12);
        // a revolute joint still takes the joint step
        let before = p.q[0];
        run(&mut p, "j 1 +");
        assert!((p.q[0] - before - DEFAULT_JOINT_STEP).abs() < 1e-12);
        // degrees are for angles only
        assert!(refused(&mut p, &format!("j {} = 3deg", i + 1)).contains("expected a number"));
    }

    /// ‖R_a − R_b‖_F (≈ √2 × the angle between them for small angles).
    fn rot_distance(a: &Transform, b: &Transform) -> f64 {
        (a.rot - b.rot).norm()
    }

    #[test]
    fn cartesian_jog_moves_the_tool_by_the_step_keeping_its_orientation() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        for step in [DEFAULT_TOOL_STEP, 0.05] {
            run(&mut p, &format!("step tool {step}"));
            for (line, axis, sign) in [
                ("x+", 0, 1.0),
                ("x-", 0, -1.0),
                ("y+", 1, 1.0),
                ("Y -", 1, -1.0),
                ("z +", 2, 1.0),
                ("z-", 2, -1.0),
                ("x -", 0, -1.0),
            ] {
                let (q0, t0) = (p.q.clone(), p.tool_pose());
                let r = run(&mut p, line);
                let t1 = p.tool_pose();
                let mut want = t0.trans;
                want[axis] += sign * step;
                assert!((t1.trans - want).norm() < 1e-9, "{line}: off by {:e} m", (t1.trans - want).norm());
                assert!(rot_distance(&t1, &t0) < 1e-9, "{line}: orientation off by {:e}", rot_distance(&t1, &t0));
                assert!(close(&p.q, &q0, MAX_JOG_JUMP), "{line}: {:?} → {:?}", q0, p.q);
                assert_ne!(p.q, q0);
                assert!(!r.changed);
                super::super::check_limits(&m, &p.q).unwrap();
            }
        }
    }

    #[test]
    fn rotation_jog_turns_the_tool_about_a_base_axis_keeping_its_position() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        for (line, axis, sign) in [("rz+", 2, 1.0), ("rx -", 0, -1.0), ("RY+", 1, 1.0)] {
            let t0 = p.tool_pose();
            run(&mut p, line);
            let t1 = p.tool_pose();
            let mut e = Vec3::zeros();
            e[axis] = 1.0;
            let want = rot_axis_angle(&e, sign * DEFAULT_ROTATION_STEP) * t0.rot;
            assert!((t1.trans - t0.trans).norm() < 1e-9, "{line}");
            assert!((t1.rot - want).norm() < 1e-9, "{line}");
        }
    }

    #[test]
    fn cartesian_jog_out_of_reach_is_refused_with_the_residual() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        run(&mut p, "step tool 3");
        let e = refused(&mut p, "x+");
        assert!(e.contains("cannot jog x+") && e.contains("best residual"), "{e}");
        // going up step by step, the arm stretches out and then refuses, where it is
        let mut p = pendant(&m, Some(&QN));
        run(&mut p, "step tool 0.05");
        let e = (0..100).find_map(|_| {
            let q = p.q.clone();
            let r = p.execute("z+").err();
            if r.is_some() {
                assert_eq!(p.q, q);
            }
            r
        });
        let e = e.expect("the Puma's reach is finite");
        assert!(e.contains("cannot jog z+"), "{e}");
    }

    #[test]
    fn a_planar_arm_jogs_its_position_when_it_cannot_hold_the_orientation() {
        let m = builtin::load("planar2").unwrap();
        let mut p = pendant(&m, Some(&[0.3, 1.0]));
        let t0 = p.tool_pose();
        let r = run(&mut p, "x+");
        assert!(r.text.contains("orientation not kept"), "{}", r.text);
        let t1 = p.tool_pose();
        assert!((t1.trans - t0.trans - Vec3::new(DEFAULT_TOOL_STEP, 0.0, 0.0)).norm() < 1e-9);
        // one of the base axes is the plane's normal: out of the plane is refused
        let refusals: Vec<String> = ["y+", "z+"].iter().filter_map(|l| p.execute(l).err()).collect();
        assert_eq!(refusals.len(), 1, "{refusals:?}");
        assert!(refusals[0].contains("cannot jog"), "{}", refusals[0]);
    }

    #[test]
    fn steps_are_set_and_checked() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        run(&mut p, "step joint 0.1");
        assert_eq!(p.joint_step, 0.1);
        run(&mut p, "STEP JOINT 2deg");
        assert!((p.joint_step - 2f64.to_radians()).abs() < 1e-15);
        run(&mut p, "step tool 0.002");
        assert_eq!(p.tool_step, 0.002);
        run(&mut p, "step rotation 0.01");
        assert_eq!(p.rotation_step, 0.01);
        assert!(run(&mut p, "step").text.contains("tool 0.002 m"));
        for bad in ["step tool 0", "step tool -1", "step tool nan", "step tool inf", "step tool x"] {
            let e = p.execute(bad).expect_err(bad);
            assert!(e.contains("step tool"), "{bad}: {e}");
        }
        assert!(p.execute("step speed 1").unwrap_err().contains("expected joint, prismatic, tool or rotation"));
        assert!(p.execute("step tool").unwrap_err().contains("expected `step"));
        assert_eq!(p.tool_step, 0.002);
    }

    #[test]
    fn show_gives_every_joint_and_the_tool_pose() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        let t = p.tool_pose();
        let text = run(&mut p, "show").text;
        for j in m.joints() {
            assert!(text.contains(&j.name), "{text}");
        }
        assert!(text.contains(&fixed(QN[1].to_degrees(), 3)), "{text}");
        let xyz = format!("x {} y {} z {} m", fixed(t.trans.x, 5), fixed(t.trans.y, 5), fixed(t.trans.z, 5));
        assert!(text.contains(&xyz), "{text}");
        let [r, pi, y] = rpy_of(&t.rot).map(|a| fixed(a, 5));
        assert!(text.contains(&format!("roll {r} pitch {pi} yaw {y} rad")), "{text}");
        assert!(!text.contains("-0.00000 "), "{text}");
        assert_eq!(run(&mut p, "p").text, text);
        assert!(p.execute("show all").unwrap_err().contains("takes no arguments"));
    }

    #[test]
    fn record_stores_q_the_tool_pose_and_the_timing() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        let r = run(&mut p, "r");
        assert!(r.changed && r.text.contains("recorded point 1 'p1'"), "{}", r.text);
        run(&mut p, "j 1 +");
        run(&mut p, "R Pick dwell=0.5");
        run(&mut p, "j 1 +");
        run(&mut p, "record place dwell = 1.25 speed=0.5 duration = 2");
        run(&mut p, "j 1 +");
        run(&mut p, "r");
        let pts = &p.program.points;
        let names: Vec<&str> = pts.iter().map(|x| x.name.as_str()).collect();
        assert_eq!(names, ["p1", "Pick", "place", "p2"]);
        assert_eq!(pts[0].q, QN);
        assert_eq!((pts[1].dwell, pts[1].speed, pts[1].duration), (0.5, 1.0, None));
        assert_eq!((pts[2].dwell, pts[2].speed, pts[2].duration), (1.25, 0.5, Some(2.0)));
        assert_eq!(pts[3].q, p.q);
        // the tool pose is FK of q: x y z, then URDF rpy
        let mut data = Data::new(&m);
        for pt in pts {
            let pose = frame_pose(&m, &mut data, &pt.q, m.default_tool_frame());
            let t = pt.tool.unwrap();
            assert!((Vec3::new(t[0], t[1], t[2]) - pose.trans).norm() < 1e-15);
            assert!((rot_rpy(t[3], t[4], t[5]) - pose.rot).norm() < 1e-12);
        }
    }

    #[test]
    fn record_refuses_duplicate_names_and_bad_timing() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        run(&mut p, "r a");
        run(&mut p, "j 1 +");
        let e = refused(&mut p, "r a");
        assert!(e.contains("'a' exists already") && e.contains("unique"), "{e}");
        assert!(refused(&mut p, "r b dwell=-1").contains("dwell: expected a time ≥ 0"));
        assert!(refused(&mut p, "r b dwell=x").contains("expected a number"));
        assert!(refused(&mut p, "r b speed=0").contains("(0, 1]"));
        assert!(refused(&mut p, "r b speed=1.5").contains("(0, 1]"));
        assert!(refused(&mut p, "r b duration=0").contains("> 0"));
        assert!(refused(&mut p, "r b wait=1").contains("unknown option 'wait='"));
        assert!(refused(&mut p, "r b c").contains("expected one name"));
        // the next default name skips the taken ones
        run(&mut p, "r p1");
        run(&mut p, "j 1 +");
        run(&mut p, "r");
        assert_eq!(p.program.points[2].name, "p2");
    }

    #[test]
    fn the_first_point_takes_no_speed_or_duration() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        assert!(refused(&mut p, "r a speed=0.5").contains("first point"));
        assert!(refused(&mut p, "r a duration=1").contains("first point"));
        run(&mut p, "r a dwell=1");
        run(&mut p, "j 2 +");
        run(&mut p, "r b duration=2 speed=0.5");
        assert!(refused(&mut p, "edit a speed=0.5").contains("first point"));
        // deleting the first point makes b the first: its speed and duration go
        run(&mut p, "delete a");
        assert_eq!((p.program.points[0].speed, p.program.points[0].duration), (1.0, None));
    }

    #[test]
    fn undo_removes_the_last_point() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        run(&mut p, "r a");
        run(&mut p, "j 3 -");
        run(&mut p, "r b");
        let q = p.q.clone();
        let r = run(&mut p, "u");
        assert!(r.changed && r.text.contains("removed point 'b' (1 point left)"), "{}", r.text);
        assert_eq!(p.program.points.len(), 1);
        assert_eq!(p.q, q, "undo does not move the robot");
        run(&mut p, "undo");
        assert!(p.program.points.is_empty());
        assert!(refused(&mut p, "u").contains("nothing to undo"));
        assert!(refused(&mut p, "u 2").contains("takes no arguments"));
    }

    #[test]
    fn goto_and_home_move_to_recorded_and_start_configurations() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        run(&mut p, "r a");
        run(&mut p, "j 1 +");
        run(&mut p, "x+");
        run(&mut p, "r b");
        let b = p.q.clone();
        let r = run(&mut p, "home");
        assert!(!r.changed);
        assert_eq!(p.q, QN);
        run(&mut p, "g b");
        assert_eq!(p.q, b);
        run(&mut p, "goto A");
        assert_eq!(p.q, QN);
        let e = refused(&mut p, "g c");
        assert!(e.contains("no point 'c'; the points are: a, b"), "{e}");
        assert!(refused(&mut p, "g").contains("expected `g NAME`"));
    }

    #[test]
    fn touchup_edit_and_delete_change_recorded_points() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        run(&mut p, "r a");
        run(&mut p, "j 1 +");
        run(&mut p, "r b");
        run(&mut p, "j 1 +");
        run(&mut p, "r c");
        run(&mut p, "j 2 +");
        assert!(run(&mut p, "touchup b").changed);
        assert_eq!(p.program.points[1].q, p.q);
        let pose = p.tool_pose();
        assert_eq!(p.program.points[1].tool.unwrap()[0], pose.trans.x);
        run(&mut p, "edit b dwell=2 speed=0.25");
        assert_eq!((p.program.points[1].dwell, p.program.points[1].speed), (2.0, 0.25));
        run(&mut p, "edit c duration=3");
        assert_eq!(p.program.points[2].duration, Some(3.0));
        run(&mut p, "edit c duration=none");
        assert_eq!(p.program.points[2].duration, None);
        assert!(refused(&mut p, "edit c").contains("found none"));
        assert!(refused(&mut p, "edit c x").contains("found 'x'"));
        assert!(refused(&mut p, "edit zz dwell=1").contains("no point 'zz'"));
        run(&mut p, "delete b");
        let names: Vec<&str> = p.program.points.iter().map(|x| x.name.as_str()).collect();
        assert_eq!(names, ["a", "c"]);
    }

    #[test]
    fn motion_settings_are_checked_and_apply_to_their_motion_type() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        let r = run(&mut p, "profile cubic");
        assert!(r.changed && r.text.contains("profile cubic"));
        assert_eq!(p.program.motion.profile, Profile::Cubic);
        run(&mut p, "profile LSPB");
        assert_eq!(p.program.motion.profile, Profile::Lspb);
        assert!(refused(&mut p, "profile step").contains("expected cubic, quintic or lspb"));
        run(&mut p, "vmax 0.5");
        assert_eq!(p.program.motion.max_velocity, vec![0.5; 6]);
        run(&mut p, "vmax 2 0.25");
        assert_eq!(p.program.motion.max_velocity[1], 0.25);
        run(&mut p, "vmax joint6 0.75");
        assert_eq!(p.program.motion.max_velocity[5], 0.75);
        run(&mut p, "amax 2");
        assert_eq!(p.program.motion.max_acceleration, vec![2.0; 6]);
        run(&mut p, "tolerance 0.01");
        assert_eq!(p.program.motion.tolerance, 0.01);
        for bad in ["vmax -1", "vmax 0", "vmax nan", "amax x", "tolerance 0", "vmax 9 1", "vmax"] {
            refused(&mut p, bad);
        }
        assert!(refused(&mut p, "blend 0.3").contains("applies to motion via"));
        assert!(refused(&mut p, "motion spline").contains("expected ptp or via"));
        run(&mut p, "motion via");
        assert_eq!(p.program.motion.kind, MotionKind::Via);
        run(&mut p, "blend 0.3");
        assert_eq!(p.program.motion.acceleration_time, 0.3);
        assert!(refused(&mut p, "profile cubic").contains("applies to motion ptp"));
        assert!(refused(&mut p, "amax 1").contains("applies to motion ptp"));
        run(&mut p, "MOTION PTP");
        assert_eq!(p.program.motion.kind, MotionKind::PointToPoint);
    }

    #[test]
    fn a_via_path_refuses_dwells_at_interior_points() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        run(&mut p, "motion via");
        run(&mut p, "r a dwell=1");
        run(&mut p, "j 1 +");
        run(&mut p, "r b dwell=1");
        run(&mut p, "j 1 +");
        // c would make b interior, and a via path does not stop there
        let e = refused(&mut p, "r c");
        assert!(e.contains("refused") && e.contains("'b'") && e.contains("dwell"), "{e}");
        run(&mut p, "edit b dwell=0");
        run(&mut p, "r c");
        // durations are ptp only
        assert!(refused(&mut p, "edit c duration=2").contains("duration"));
        run(&mut p, "motion ptp");
        run(&mut p, "edit b dwell=1 duration=2");
        assert!(refused(&mut p, "motion via").contains("refused"));
    }

    #[test]
    fn the_program_loads_and_schedules_after_every_change() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        let script = [
            "r home",
            "j 2 +",
            "x+",
            "r approach speed=0.5",
            "z-",
            "r pick dwell=0.5",
            "r pick2", // the same position again: a zero-length move
            "z+",
            "y+",
            "r place dwell=1 duration=1.5",
            "u",
            "vmax 0.8",
            "profile lspb",
            "touchup pick2",
            "delete home",
            "edit pick dwell=0", // a via path stops at its ends only
            "motion via",
            "blend 0.1",
            "motion ptp",
        ];
        for line in script {
            let r = run(&mut p, line);
            if r.changed && !p.program.points.is_empty() {
                p.program.schedule().unwrap_or_else(|e| panic!("after `{line}`: {e}"));
                let back = parse_program(&p.program.to_toml(), &m).unwrap_or_else(|e| panic!("after `{line}`: {e}"));
                assert_eq!(back.points.len(), p.program.points.len());
                for (a, b) in back.points.iter().zip(&p.program.points) {
                    assert_eq!(
                        (&a.name, &a.q, &a.tool, a.dwell, a.speed, a.duration),
                        (&b.name, &b.q, &b.tool, b.dwell, b.speed, b.duration)
                    );
                }
                let (a, b) = (&back.motion, &p.program.motion);
                assert_eq!((a.kind, &a.max_velocity, a.tolerance), (b.kind, &b.max_velocity, b.tolerance));
                match b.kind {
                    // a file has the settings of its motion type only
                    MotionKind::PointToPoint => {
                        assert_eq!((a.profile, &a.max_acceleration), (b.profile, &b.max_acceleration))
                    }
                    MotionKind::Via => assert_eq!(a.acceleration_time, b.acceleration_time),
                }
            }
        }
        let names: Vec<&str> = p.program.points.iter().map(|x| x.name.as_str()).collect();
        assert_eq!(names, ["approach", "pick", "pick2"]);
    }

    #[test]
    fn comments_empty_lines_and_case() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        assert_eq!(run(&mut p, ""), Reply::default());
        assert_eq!(run(&mut p, "   # a comment"), Reply::default());
        run(&mut p, "J 2 +   # up a little");
        assert!((p.q[1] - QN[1] - 0.05).abs() < 1e-12);
        run(&mut p, "RECORD Pick#not part of the name");
        assert_eq!(p.program.points[0].name, "Pick");
    }

    #[test]
    fn numbers_that_round_to_zero_lose_their_sign() {
        assert_eq!(fixed(-1e-9, 4), "0.0000");
        assert_eq!(fixed(-0.0, 2), "0.00");
        assert_eq!(fixed(-0.5, 1), "-0.5");
        assert_eq!(fixed(-0.00005, 4), "-0.0001");
    }

    #[test]
    fn unknown_commands_list_the_commands() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        let e = refused(&mut p, "fly 3");
        assert!(e.starts_with("unknown command 'fly'") && e.contains("r [NAME]") && e.contains("tolerance"), "{e}");
        assert!(refused(&mut p, "x").contains("unknown command"));
        assert!(refused(&mut p, "x++").contains("unknown command"));
    }

    #[test]
    fn save_quit_and_help() {
        let m = puma();
        let mut p = pendant(&m, Some(&QN));
        assert!(refused(&mut p, "s").contains("nothing to save"));
        run(&mut p, "r");
        assert_eq!(run(&mut p, "s"), Reply { save: true, ..Reply::default() });
        assert!(run(&mut p, "save").save);
        for q in ["q", "quit", "EXIT"] {
            let r = run(&mut p, q);
            assert!(r.quit && !r.changed, "{q}");
        }
        for h in ["h", "help", "?"] {
            assert_eq!(run(&mut p, h).text, HELP);
        }
        let l = run(&mut p, "l").text;
        assert!(l.starts_with("1 point, motion ptp, profile quintic") && l.contains("p1"), "{l}");
    }

    #[test]
    fn new_checks_the_start_and_the_program() {
        let m = puma();
        let program = Program::new("builtin:puma560", &m, m.default_tool_frame());
        let e = Pendant::new(&m, program.clone(), Some(&[0.0; 5])).err().unwrap();
        assert!(e.contains("expected 6 joint positions"), "{e}");
        let e = Pendant::new(&m, program.clone(), Some(&[9.0, 0.0, 0.0, 0.0, 0.0, 0.0])).err().unwrap();
        assert!(e.contains("joint1") && e.contains("limits"), "{e}");
        let planar = builtin::load("planar2").unwrap();
        let other = Program::new("builtin:planar2", &planar, planar.default_tool_frame());
        assert!(Pendant::new(&m, other, None).err().unwrap().contains("not those of model"));
        // a continued program starts at its last point
        let mut p = Pendant::new(&m, program.clone(), Some(&QN)).unwrap();
        run(&mut p, "r a");
        run(&mut p, "j 1 +");
        run(&mut p, "r b");
        let last = p.q.clone();
        let p2 = Pendant::new(&m, p.program().clone(), None).unwrap();
        assert_eq!(p2.q(), &last[..]);
        assert_eq!(p2.frame(), m.default_tool_frame());
    }
}
