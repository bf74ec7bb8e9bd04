//! The pendant's text: the help, the status line, `show`, `list`, the steps and the motion.

use super::Pendant;
use crate::model::JointKind;
use crate::program::MotionKind;
use std::fmt::Write;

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
pub(super) const COMMANDS: &str = "j N +|-|=, x± y± z±, rx± ry± rz±, step, show (p), home, g NAME, r [NAME], u, \
                                     touchup, edit, delete, l, motion, profile, vmax, amax, blend, tolerance, s, q, h";

impl Pendant {
    /// `q = […] | tool x y z = … m, rpy = … rad`.
    pub(super) fn status(&mut self) -> String {
        let q: Vec<String> = self.q.iter().map(|&x| fixed(x, 4)).collect();
        let t = self.tool_array();
        let xyz: Vec<String> = t[..3].iter().map(|&x| fixed(x, 5)).collect();
        let rpy: Vec<String> = t[3..].iter().map(|&x| fixed(x, 4)).collect();
        format!("q = [{}] | tool {} m, rpy {} rad", q.join(", "), xyz.join(" "), rpy.join(" "))
    }

    /// `joint 2 'joint2' = 0.8354 rad (47.87°)`.
    pub(super) fn joint_line(&self, i: usize) -> String {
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

    /// `steps: joint 0.05 rad (2.86°), …`.
    pub(super) fn steps(&self) -> String {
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

    pub(super) fn show(&mut self) -> String {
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

    pub(super) fn list(&self) -> String {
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
    pub(super) fn timing(&self, k: usize) -> String {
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

    pub(super) fn motion_line(&self) -> String {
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

/// `x` with `digits` decimals, without the sign of a value that rounds to zero.
fn fixed(x: f64, digits: usize) -> String {
    let s = format!("{x:.digits$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.bytes().all(|c| c == b'0' || c == b'.') => rest.to_string(),
        _ => s,
    }
}

pub(super) fn unit(kind: JointKind) -> &'static str {
    match kind {
        JointKind::Revolute => "rad",
        JointKind::Prismatic => "m",
    }
}

/// `1 point`, `3 points`.
pub(super) fn points(n: usize) -> String {
    if n == 1 {
        "1 point".into()
    } else {
        format!("{n} points")
    }
}

#[cfg(test)]
mod tests {
    use super::fixed;

    #[test]
    fn numbers_that_round_to_zero_lose_their_sign() {
        assert_eq!(fixed(-1e-9, 4), "0.0000");
        assert_eq!(fixed(-0.0, 2), "0.00");
        assert_eq!(fixed(-0.5, 1), "-0.5");
        assert_eq!(fixed(-0.00005, 4), "-0.0001");
    }
}
