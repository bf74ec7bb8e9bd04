//! The program as TOML text: what `servolab teach` saves. Numbers are written in Rust's
//! shortest round-trip form, so [`super::parse_program`] reads back exactly the same values.

use super::{MotionKind, Program};
use crate::trajectory::Profile;
use std::fmt::Write;

/// A TOML string literal (basic string, escaped).
pub(crate) fn quoted(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() => {
                let _ = write!(out, "\\u{:04X}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// `[a, b, c]` with every number in round-trip form.
fn list(xs: &[f64]) -> String {
    let items: Vec<String> = xs.iter().map(|x| number(*x)).collect();
    format!("[{}]", items.join(", "))
}

/// A float TOML reads back as a float (`1.0`, not `1`).
fn number(x: f64) -> String {
    let s = format!("{x:?}");
    s
}

/// One number when all are equal, else the list.
fn per_joint(xs: &[f64]) -> String {
    match xs.first() {
        Some(&x) if xs.iter().all(|&y| y == x) => number(x),
        _ => list(xs),
    }
}

impl Program {
    /// The program file (schema in the module docs), with a header comment.
    pub fn to_toml(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "# servolab program: recorded with `servolab teach`, run with `servolab playback`.");
        let _ =
            writeln!(s, "# Angles in rad (m for prismatic joints), times in s; tool = x y z [m] roll pitch yaw [rad].");
        let _ = writeln!(s, "model = {}", quoted(&self.model));
        if let Some(d) = &self.drives {
            let _ = writeln!(s, "drives = {}", quoted(d));
        }
        let _ = writeln!(s, "frame = {}", quoted(&self.frame));
        let names: Vec<String> = self.joints.iter().map(|j| quoted(j)).collect();
        let _ = writeln!(s, "joints = [{}]", names.join(", "));
        let m = &self.motion;
        let _ = writeln!(s, "\n[motion]");
        let _ = writeln!(s, "type = {}", quoted(m.kind.name()));
        match m.kind {
            MotionKind::PointToPoint => {
                let profile = if m.profile == Profile::Step { Profile::Quintic } else { m.profile };
                let _ = writeln!(s, "profile = {}", quoted(profile.name()));
                let _ = writeln!(s, "max_velocity = {}", per_joint(&m.max_velocity));
                let _ = writeln!(s, "max_acceleration = {}", per_joint(&m.max_acceleration));
            }
            MotionKind::Via => {
                let _ = writeln!(s, "max_velocity = {}", per_joint(&m.max_velocity));
                let _ = writeln!(s, "acceleration_time = {}", number(m.acceleration_time));
            }
        }
        let _ = writeln!(s, "tolerance = {}", number(m.tolerance));
        for (k, p) in self.points.iter().enumerate() {
            let _ = writeln!(s, "\n[[points]]");
            let _ = writeln!(s, "name = {}", quoted(&p.name));
            let _ = writeln!(s, "q = {}", list(&p.q));
            if let Some(t) = &p.tool {
                let _ = writeln!(s, "tool = {}", list(t));
            }
            if p.dwell != 0.0 {
                let _ = writeln!(s, "dwell = {}", number(p.dwell));
            }
            if k > 0 && p.speed != 1.0 {
                let _ = writeln!(s, "speed = {}", number(p.speed));
            }
            if let (true, Some(d)) = (k > 0, p.duration) {
                let _ = writeln!(s, "duration = {}", number(d));
            }
        }
        s
    }
}
