//! Moving the robot: joint jogs and settings, tool jogs (cartesian, through IK) and the
//! jog steps.

use super::command::{angle, number, Sign, Step, ToolAxis};
use super::display::unit;
use super::{Pendant, Reply, MAX_JOG_JUMP};
use crate::ik::{solve_ik, IkOptions, IkSolution, IkTarget};
use crate::model::JointKind;
use crate::spatial::{rot_axis_angle, Vec3};

impl Pendant {
    /// Joint index of `spec`: 1-based number or name (case-insensitive).
    pub(super) fn joint(&self, spec: &str) -> Result<usize, String> {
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

    /// The error of a `j …` line in none of the joint forms (`rest`: after the `j`, spaces
    /// removed).
    pub(super) fn bad_joint(&self, rest: &str) -> String {
        format!(
            "expected `j N +`, `j N -` or `j N = VALUE` (N = 1…{} or a joint name), found `j {rest}`",
            self.model.nv()
        )
    }

    pub(super) fn jog_joint(&mut self, i: usize, sign: Sign) -> Result<Reply, String> {
        let j = &self.model.joints()[i];
        let step = if j.kind == JointKind::Prismatic { self.prismatic_step } else { self.joint_step };
        let (lo, hi) = (j.limits.lower, j.limits.upper);
        let cur = self.q[i];
        let (limit, side) = match sign {
            Sign::Plus => (hi, "upper"),
            Sign::Minus => (lo, "lower"),
        };
        if (sign == Sign::Plus && cur >= hi) || (sign == Sign::Minus && cur <= lo) {
            return Err(format!(
                "joint {} '{}' is at its {side} limit {limit} {}: it cannot move further {}",
                i + 1,
                j.name,
                unit(j.kind),
                sign.symbol()
            ));
        }
        let want = cur + sign.factor() * step;
        self.q[i] = want.clamp(lo, hi);
        let mut text = self.joint_line(i);
        if self.q[i] != want {
            text.push_str(&format!(" — stopped at its {side} limit"));
        }
        Ok(Reply::show(format!("{text}\n{}", self.status())))
    }

    /// `j N = VALUE`: `value` in rad (or `VALUEdeg`) for a revolute joint, m for a prismatic one.
    pub(super) fn set_joint(&mut self, i: usize, value: &str) -> Result<Reply, String> {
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

    /// Moves the tool by one step along (x, y, z) or about (rx, ry, rz) the base axes.
    pub(super) fn jog_tool(&mut self, axis: ToolAxis, sign: Sign) -> Result<Reply, String> {
        let what = format!("{}{}", axis.name(), sign.symbol());
        let (axis, sign) = (axis.index(), sign.factor());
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

    /// `step WHICH VALUE` (`value` > 0, checked by the parser).
    pub(super) fn set_step(&mut self, step: Step, value: f64) -> Reply {
        match step {
            Step::Joint => self.joint_step = value,
            Step::Prismatic => self.prismatic_step = value,
            Step::Tool => self.tool_step = value,
            Step::Rotation => self.rotation_step = value,
        }
        Reply::show(self.steps())
    }
}
