//! Building the program: recording, undo, touch-up, timing edits, deleting, going to a
//! point, the motion settings — every change checked by [`Pendant::commit`].

use super::command::{number, positive, Limit, LimitSetting, Parsed};
use super::display::points;
use super::{Pendant, Reply};
use crate::program::{parse_program, MotionKind, Point, Program};
use crate::trajectory::Profile;

/// The optional timing of `r` and `edit`: `dwell=`, `speed=`, `duration=`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Timing {
    /// `dwell=S` [s], ≥ 0.
    pub dwell: Option<f64>,
    /// `speed=F`, in (0, 1].
    pub speed: Option<f64>,
    /// `duration=S` [s], > 0; `Some(None)`: `duration=none`, back to the limits.
    pub duration: Option<Option<f64>>,
}

impl Timing {
    /// Whether no option was given.
    pub fn is_empty(&self) -> bool {
        self.dwell.is_none() && self.speed.is_none() && self.duration.is_none()
    }
}

/// The name and the `key=value` options of `r` and `edit` (spaces around `=` allowed).
pub(super) fn point_args(args: &[&str]) -> Result<(Option<String>, Timing), String> {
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
pub(super) fn apply_timing(p: &mut Point, t: &Timing, first: bool) -> Result<(), String> {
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

impl Pendant {
    pub(super) fn goto(&mut self, name: &str) -> Result<Reply, String> {
        let k = self.point(name)?;
        self.q = self.program.points[k].q.clone();
        let status = self.status();
        Ok(Reply::show(format!("at point {} '{}'\n{status}", k + 1, self.program.points[k].name)))
    }

    // ---- recording ----

    pub(super) fn record(&mut self, name: Option<String>, timing: &Timing) -> Result<Reply, String> {
        let program = &self.program;
        let (names, hint) =
            self.names.get_or_insert_with(|| (program.points.iter().map(|p| p.name.clone()).collect(), 1));
        let name = name.unwrap_or_else(|| {
            // the smallest free default: names are only added between two other changes, so the
            // search resumes where the last one stopped (Program::next_name's answer)
            while names.contains(&format!("p{hint}")) {
                *hint += 1;
            }
            format!("p{hint}")
        });
        if let Some(k) =
            names.contains(&name).then(|| self.program.points.iter().position(|p| p.name == name)).flatten()
        {
            return Err(format!(
                "a point named '{name}' exists already (point {}): names must be unique (`touchup {name}` moves it here)",
                k + 1
            ));
        }
        let mut p = Point::new(name, self.q.clone());
        p.tool = Some(self.tool_array());
        apply_timing(&mut p, timing, self.program.points.is_empty())?;
        self.commit_appended(p)?;
        let k = self.program.points.len();
        let status = self.status();
        let text = format!("recorded point {k} '{}'{}\n{status}", self.program.points[k - 1].name, self.timing(k - 1));
        Ok(Reply::changed(text))
    }

    pub(super) fn undo(&mut self) -> Result<Reply, String> {
        let Some(last) = self.program.points.last() else {
            return Err("nothing to undo: no points recorded".into());
        };
        let name = last.name.clone();
        let mut new = self.program.clone();
        new.points.pop();
        self.commit(new)?;
        Ok(Reply::changed(format!("removed point '{name}' ({} left)", points(self.program.points.len()))))
    }

    pub(super) fn touchup(&mut self, name: &str) -> Result<Reply, String> {
        let k = self.point(name)?;
        let mut new = self.program.clone();
        new.points[k].q = self.q.clone();
        new.points[k].tool = Some(self.tool_array());
        self.commit(new)?;
        let status = self.status();
        Ok(Reply::changed(format!("point {} '{}' moved here\n{status}", k + 1, self.program.points[k].name)))
    }

    pub(super) fn edit(&mut self, name: &str, timing: Parsed<Timing>) -> Result<Reply, String> {
        let k = self.point(name)?;
        let timing = timing?;
        let mut new = self.program.clone();
        apply_timing(&mut new.points[k], &timing, k == 0)?;
        self.commit(new)?;
        Ok(Reply::changed(format!("point {} '{}'{}", k + 1, self.program.points[k].name, self.timing(k))))
    }

    pub(super) fn delete(&mut self, name: &str) -> Result<Reply, String> {
        let k = self.point(name)?;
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

    pub(super) fn motion(&mut self, kind: MotionKind) -> Result<Reply, String> {
        let mut new = self.program.clone();
        new.motion.kind = kind;
        self.commit(new)?;
        Ok(Reply::changed(self.motion_line()))
    }

    pub(super) fn profile(&mut self, profile: Parsed<Profile>) -> Result<Reply, String> {
        if self.program.motion.kind == MotionKind::Via {
            return Err("profile applies to motion ptp (a via path has blends): `motion ptp` first".into());
        }
        let profile = profile?;
        let mut new = self.program.clone();
        new.motion.profile = profile;
        self.commit(new)?;
        Ok(Reply::changed(self.motion_line()))
    }

    /// `vmax VALUE`, `vmax N VALUE`, `amax …`.
    pub(super) fn limit(&mut self, limit: Limit, setting: Parsed<LimitSetting>) -> Result<Reply, String> {
        if limit == Limit::Acceleration && self.program.motion.kind == MotionKind::Via {
            return Err(
                "amax applies to motion ptp (a via path's accelerations follow from its blend time): `blend VALUE`"
                    .into(),
            );
        }
        let setting = setting?;
        let joint = match &setting.joint {
            Some(j) => Some(self.joint(j)?),
            None => None,
        };
        let v = setting.value?;
        let mut new = self.program.clone();
        let list = match limit {
            Limit::Velocity => &mut new.motion.max_velocity,
            Limit::Acceleration => &mut new.motion.max_acceleration,
        };
        match joint {
            Some(i) => list[i] = v,
            None => list.iter_mut().for_each(|x| *x = v),
        }
        self.commit(new)?;
        Ok(Reply::changed(self.motion_line()))
    }

    pub(super) fn blend(&mut self, v: f64) -> Result<Reply, String> {
        if self.program.motion.kind != MotionKind::Via {
            return Err("blend applies to motion via: `motion via` first".into());
        }
        let mut new = self.program.clone();
        new.motion.acceleration_time = v;
        self.commit(new)?;
        Ok(Reply::changed(self.motion_line()))
    }

    pub(super) fn tolerance(&mut self, v: f64) -> Result<Reply, String> {
        let mut new = self.program.clone();
        new.motion.tolerance = v;
        self.commit(new)?;
        Ok(Reply::changed(format!("tolerance {v} rad (or m): a point is reached when every joint is this close")))
    }

    /// [`commit`](Self::commit) of the program with `point` appended, in time that does not grow
    /// with the program (a session of n records was O(n³): the whole program written, read back
    /// and its names compared pairwise, per record): the file text of the point after the one
    /// before it is read back as a program of those two points — every check of a point that
    /// is not the first (its name, q within the limits, tool, timing) and, for point-to-point
    /// motion, its segment's schedule, which depends on those two points alone; the names were
    /// checked unique by the caller. A via path's blends and its rule on interior dwells reach
    /// further: it is checked whole ([`commit`](Self::commit)).
    fn commit_appended(&mut self, point: Point) -> Result<(), String> {
        if self.program.motion.kind == MotionKind::Via {
            let mut new = self.program.clone();
            new.points.push(point);
            return self.commit(new);
        }
        let refused = |e: crate::error::InputError| format!("refused, the program would not play back: {e}");
        let points = std::mem::take(&mut self.program.points);
        let from = points.len().saturating_sub(1);
        let mut excerpt = self.program.clone(); // the header alone
        self.program.points = points;
        excerpt.points = self.program.points[from..].to_vec();
        if let Some(first) = excerpt.points.first_mut() {
            // the segment into the point before is not the excerpt's (checked when recorded)
            first.speed = 1.0;
            first.duration = None;
        }
        let name = point.name.clone();
        excerpt.points.push(point.clone());
        parse_program(&excerpt.to_toml(), &self.model).map_err(|mut e| {
            e.line = None;
            // the excerpt's points[i] is the program's points[from + i]
            for i in 0..2 {
                if let Some(rest) = e.item.strip_prefix(&format!("points[{i}]")) {
                    e.item = format!("points[{}]{rest}", from + i);
                    break;
                }
            }
            refused(e)
        })?;
        self.program.points.push(point);
        if let Some((names, _)) = &mut self.names {
            names.insert(name);
        }
        Ok(())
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
        self.names = None; // made again at the next record
        Ok(())
    }
}
