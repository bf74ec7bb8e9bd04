//! DH-table reader: a TOML Denavit–Hartenberg table → a validated [`Model`].
//!
//! A serial chain of revolute and prismatic joints, in the standard (Denavit–Hartenberg,
//! Paul, the Robotics Toolbox's `RevoluteDH`) or the modified (Craig, `RevoluteMDH`)
//! convention. Strict: every table rejects unknown keys, every number must be finite, and
//! every error names the key (`links[2].mass`; `links[i]` counts from 0 in file order,
//! the default names count from 1) and, where the file shows it, the 1-based line.
//!
//! # Schema
//!
//! ```toml
//! name = "puma560"                  # optional, default "dh"
//! convention = "standard"           # required: "standard" or "modified" (Craig)
//! gravity = [0.0, 0.0, -9.81]       # optional [m/s²], in the base (world) frame
//! base = { xyz = [0, 0, 0], rpy = [0, 0, 0] }   # optional pose of DH frame 0 in the world
//!                                               # [m, rad; rpy as URDF: Rz(y) Ry(p) Rx(r)]
//! tool = { xyz = [0, 0, 0.1], rpy = [0, 0, 0], name = "tool" }   # optional tool frame,
//!                                               # relative to the last link frame
//!
//! [[links]]                  # one table per joint, base to tip; at least one
//! name = "link1"             # optional, default "link{i}" (i from 1)
//! joint_name = "joint1"      # optional, default "joint{i}"
//! joint = "revolute"         # "revolute" (default) or "prismatic"
//! a = 0.0                    # link length [m]      (modified: a_{i−1})
//! alpha = 1.5707963267948966 # link twist [rad]     (modified: α_{i−1})
//! d = 0.67183                # link offset [m]; prismatic: the constant added to q
//! theta = 0.0                # joint angle [rad]; revolute: the constant added to q
//! qlim = [-2.79, 2.79]       # optional position limits [rad or m], lower ≤ upper
//! velocity_limit = 1.0       # optional [rad/s or m/s], ≥ 0
//! effort_limit = 10.0        # optional [N·m or N], ≥ 0
//! mass = 17.4                # [kg], default 0
//! com = [-0.3638, 0.006, 0.2275]   # centre of mass in link frame i [m], default 0
//! inertia = [0.13, 0.524, 0.539]   # about the centre of mass, in link frame i [kg·m²]:
//!                            # 3 values [Ixx, Iyy, Izz] (principal) or 6 values
//!                            # [Ixx, Iyy, Izz, Ixy, Iyz, Ixz] (the Robotics Toolbox's order);
//!                            # default 0
//! inertia_check = "physical" # "physical" (default): a rigid-body tensor (positive
//!                            # semi-definite, triangle inequality, mass > 0 for a tensor),
//!                            # judged by the model's InertiaCheck; "semidefinite": only
//!                            # positive semi-definite, for tables that lump a rotor or
//!                            # gearbox inertia into a link (the Puma 560's link 1)
//!
//! [links.drive]              # optional: the joint's motor and gearbox (motor side)
//! rotor_inertia = 2e-4       # J_m [kg·m²]
//! viscous_friction = 1.48e-3 # B_m [N·m·s/rad]
//! coulomb_pos = 0.395        # T_c+ [N·m], ≥ 0
//! coulomb_neg = -0.435       # T_c− [N·m], ≤ 0 (signed, as the toolbox holds it)
//! gear_ratio = -62.6111      # N = θ_m / q, signed, non-zero (required in a drive)
//! torque_constant = 0.228    # optional K_t [N·m/A]; also back_emf K_b [V·s/rad],
//!                            # resistance R_a [Ω], inductance L_a [H],
//!                            # voltage_limit V_max [V], current_limit I_max [A]
//! ```
//!
//! # Frames
//!
//! Link i's transform is, for the standard convention,
//! A_i = Rz(θ_i + q) Tz(d_i) Tx(a_i) Rx(α_i) (revolute) or Rz(θ_i) Tz(d_i + q) Tx(a_i) Rx(α_i)
//! (prismatic), and for the modified one A_i = Rx(α_{i−1}) Tx(a_{i−1}) Rz(θ_i + q) Tz(d_i)
//! (or Tz(d_i + q)); DH frame i is F_i = base · A_1 ⋯ A_i. Every joint moves about or
//! along the z axis of its joint frame; the body frame of joint i is that frame after the
//! motion. Standard: the joint frame is F_{i−1} Rz(θ_i) (revolute) or F_{i−1} Rz(θ_i) Tz(d_i)
//! (prismatic), and F_i sits at Tz(d_i) Tx(a_i) Rx(α_i) (or Tx(a_i) Rx(α_i)) in the body
//! frame. Modified: the joint frame is F_{i−1} Rx(α_{i−1}) Tx(a_{i−1}) Rz(θ_i) Tz(d_i) and F_i
//! is the body frame. The model's frames are `base` (DH frame 0, fixed in the world), each
//! link frame F_i (named after the link, with its mass), and the tool, if given.
//! Inertias, centres of mass and the tool are given in the link frames.

use super::inertia::{self, Fault, InertiaCheck, Verdict};
use super::toml_span::{self, Source};
use super::{FrameKind, JointSpec, Limits, Model, ModelBuilder, DEFAULT_GRAVITY};
use crate::actuator::Drive;
use crate::error::{Error, InputError};
use crate::spatial::{rot_x, rot_z, Inertia, Mat3, Transform, Vec3};
use serde::Deserialize;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

/// Reads a DH table from TOML text (schema in the module docs) and builds the model.
/// Errors name the key and, where known, the 1-based line.
pub fn parse_dh(text: &str) -> Result<Model, InputError> {
    parse_dh_checked(text, InertiaCheck::Default)
}

/// [`parse_dh`] with the links' inertias judged by `check` (a link's own
/// `inertia_check = "semidefinite"` still waives the triangle inequality and the mass a
/// tensor needs for that link).
pub fn parse_dh_checked(text: &str, check: InertiaCheck) -> Result<Model, InputError> {
    let file: DhFile = toml::from_str(text).map_err(|e| toml_error(text, &e))?;
    build(text, &file, check)
}

/// Reads the DH table file at `path` (see [`parse_dh`]); errors carry the file name.
pub fn load_dh(path: &Path) -> Result<Model, Error> {
    load_dh_checked(path, InertiaCheck::Default)
}

/// [`load_dh`] with the inertias judged by `check` (see [`parse_dh_checked`]).
pub fn load_dh_checked(path: &Path, check: InertiaCheck) -> Result<Model, Error> {
    let text = crate::error::read_text(path)?;
    let mut model = parse_dh_checked(&text, check).map_err(|e| Error::Input(e.in_file(path)))?;
    model.locate_warnings(path);
    Ok(model)
}

// ---------------------------------------------------------------------------------------
// The schema

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DhFile {
    #[serde(default)]
    name: Option<Spanned<String>>,
    convention: Convention,
    #[serde(default)]
    gravity: Option<Spanned<[f64; 3]>>,
    #[serde(default)]
    base: Option<Spanned<PoseSpec>>,
    #[serde(default)]
    tool: Option<Spanned<ToolSpec>>,
    #[serde(default)]
    links: Vec<Spanned<LinkSpec>>,
}

#[derive(Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum Convention {
    Standard,
    Modified,
}

#[derive(Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum DhJoint {
    #[default]
    Revolute,
    Prismatic,
}

/// A link's own `inertia_check`.
#[derive(Clone, Copy, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum LinkCheck {
    /// The model's [`InertiaCheck`] decides.
    #[default]
    Physical,
    /// The triangle inequality and the mass a tensor needs are waived (a rotor or gearbox
    /// inertia lumped into the link).
    Semidefinite,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PoseSpec {
    #[serde(default)]
    xyz: [f64; 3],
    #[serde(default)]
    rpy: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ToolSpec {
    #[serde(default)]
    xyz: [f64; 3],
    #[serde(default)]
    rpy: [f64; 3],
    #[serde(default)]
    name: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LinkSpec {
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    joint_name: Option<String>,
    #[serde(default)]
    joint: DhJoint,
    #[serde(default)]
    a: f64,
    #[serde(default)]
    alpha: f64,
    #[serde(default)]
    d: f64,
    #[serde(default)]
    theta: f64,
    #[serde(default)]
    qlim: Option<[f64; 2]>,
    #[serde(default)]
    velocity_limit: Option<f64>,
    #[serde(default)]
    effort_limit: Option<f64>,
    #[serde(default)]
    mass: f64,
    #[serde(default)]
    com: [f64; 3],
    #[serde(default)]
    inertia: Option<Vec<f64>>,
    #[serde(default)]
    inertia_check: LinkCheck,
    #[serde(default)]
    drive: Option<Spanned<Drive>>,
}

// ---------------------------------------------------------------------------------------
// Validation and building

/// One link, validated, with its transforms.
struct Checked {
    name: String,
    joint_name: String,
    prismatic: bool,
    /// Joint frame in the previous link frame (before the motion).
    pre: Transform,
    /// Link frame F_i in the body frame (after the motion).
    post: Transform,
    limits: Limits,
    continuous: bool,
    inertia: Inertia,
    mass: f64,
    drive: Option<Drive>,
    /// What the inertia check accepted with a word.
    warnings: Vec<InputError>,
}

fn build(text: &str, file: &DhFile, check: InertiaCheck) -> Result<Model, InputError> {
    let src = Source::new(text);
    let name = match &file.name {
        Some(n) if n.get_ref().trim().is_empty() => {
            return Err(src.err_at("name", "expected a non-empty name", n.span()));
        }
        Some(n) => n.get_ref().clone(),
        None => "dh".to_string(),
    };
    let gravity = match &file.gravity {
        Some(g) => {
            finite3(g.get_ref()).map_err(|m| src.err_at("gravity", m, g.span()))?;
            Vec3::from(*g.get_ref())
        }
        None => Vec3::from(DEFAULT_GRAVITY),
    };
    let base = match &file.base {
        Some(b) => pose(&src, "base", &b.get_ref().xyz, &b.get_ref().rpy, b.span())?,
        None => Transform::identity(),
    };
    let tool = match &file.tool {
        Some(t) => {
            let s = t.get_ref();
            let name = s.name.clone().unwrap_or_else(|| "tool".to_string());
            if name.trim().is_empty() {
                return Err(src.err_key("tool.name", "expected a non-empty name", t.span(), "name"));
            }
            Some((name, pose(&src, "tool", &s.xyz, &s.rpy, t.span())?, t.span()))
        }
        None => None,
    };
    if file.links.is_empty() {
        return Err(InputError::new("links", "expected at least one [[links]] table, found none"));
    }
    let links = file
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| check_link(&src, file.convention, check, i, l))
        .collect::<Result<Vec<_>, _>>()?;

    // names: frames (base, links, tool) and joints must be unique
    let mut frame_names: Vec<(&str, String, Range<usize>)> = vec![("base", "the base frame".into(), 0..0)];
    for (i, (l, spec)) in links.iter().zip(&file.links).enumerate() {
        frame_names.push((&l.name, format!("links[{i}].name"), spec.span()));
    }
    if let Some((n, _, span)) = &tool {
        frame_names.push((n, "tool.name".into(), span.clone()));
    }
    for (k, (n, key, span)) in frame_names.iter().enumerate() {
        if let Some((_, other, _)) = frame_names[..k].iter().find(|(o, _, _)| o == n) {
            let field = key.rsplit('.').next().unwrap_or("name");
            return Err(src.err_key(key, format!("duplicate frame name '{n}' (also {other})"), span.clone(), field));
        }
    }
    for (k, l) in links.iter().enumerate() {
        if let Some(j) = links[..k].iter().position(|o| o.joint_name == l.joint_name) {
            return Err(src.err_key(
                &format!("links[{k}].joint_name"),
                format!("duplicate joint name '{}' (also links[{j}])", l.joint_name),
                file.links[k].span(),
                "joint_name",
            ));
        }
    }

    let mut b = ModelBuilder::new(&name);
    b.gravity(gravity).base_link("base");
    b.add_frame("base", None, base, FrameKind::Link, 0.0);
    // the previous link frame, in the previous body frame (the base: in the world)
    let mut prev_post = base;
    let mut parent = None;
    let mut parent_link = "base".to_string();
    for l in links {
        for w in l.warnings {
            b.warn(w);
        }
        let placement = prev_post.compose(&l.pre);
        let mut spec = if l.prismatic {
            JointSpec::prismatic(&l.joint_name, parent, placement, Vec3::z())
        } else {
            JointSpec::revolute(&l.joint_name, parent, placement, Vec3::z())
        };
        spec.continuous = l.continuous;
        spec.limits = l.limits;
        spec.drive = l.drive;
        spec.child_link = l.name.clone();
        spec.parent_link = parent_link;
        let body = b.add_joint(spec)?;
        b.add_inertia(Some(body), l.post, l.inertia);
        b.add_frame(&l.name, Some(body), l.post, FrameKind::Link, l.mass);
        prev_post = l.post;
        parent = Some(body);
        parent_link = l.name;
    }
    if let Some((n, pose, _)) = tool {
        b.add_frame(&n, parent, prev_post.compose(&pose), FrameKind::Tool, 0.0);
    }
    b.build()
}

fn check_link(
    src: &Source,
    convention: Convention,
    check: InertiaCheck,
    i: usize,
    spanned: &Spanned<LinkSpec>,
) -> Result<Checked, InputError> {
    let l = spanned.get_ref();
    let span = spanned.span();
    let err = |field: &str, msg: String| src.err_key(&format!("links[{i}].{field}"), msg, span.clone(), field);

    let name = l.name.clone().unwrap_or_else(|| format!("link{}", i + 1));
    if name.trim().is_empty() {
        return Err(err("name", "expected a non-empty name".into()));
    }
    let joint_name = l.joint_name.clone().unwrap_or_else(|| format!("joint{}", i + 1));
    if joint_name.trim().is_empty() {
        return Err(err("joint_name", "expected a non-empty name".into()));
    }
    for (field, v) in [("a", l.a), ("alpha", l.alpha), ("d", l.d), ("theta", l.theta)] {
        if !v.is_finite() {
            return Err(err(field, format!("expected a finite number, found {v}")));
        }
    }

    let mut limits = Limits::unlimited();
    if let Some([lo, hi]) = l.qlim {
        if !(lo.is_finite() && hi.is_finite()) {
            return Err(err("qlim", format!("expected two finite numbers [lower, upper], found [{lo}, {hi}]")));
        }
        if lo > hi {
            return Err(err("qlim", format!("expected lower ≤ upper, found lower {lo} > upper {hi}")));
        }
        limits.lower = lo;
        limits.upper = hi;
    }
    for (field, v, slot) in [
        ("velocity_limit", l.velocity_limit, &mut limits.velocity),
        ("effort_limit", l.effort_limit, &mut limits.effort),
    ] {
        if let Some(v) = v {
            if !(v.is_finite() && v >= 0.0) {
                return Err(err(field, format!("expected a finite number ≥ 0, found {v}")));
            }
            *slot = v;
        }
    }

    if !l.mass.is_finite() {
        return Err(err("mass", format!("expected a finite number, found {}", l.mass)));
    }
    finite3(&l.com).map_err(|m| err("com", m))?;
    let inertia = match &l.inertia {
        None => Mat3::zeros(),
        Some(v) => {
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                return Err(err("inertia", format!("expected finite numbers, found {x}")));
            }
            match v[..] {
                [ixx, iyy, izz] => Mat3::from_diagonal(&Vec3::new(ixx, iyy, izz)),
                // the Robotics Toolbox's order: Ixx, Iyy, Izz, Ixy, Iyz, Ixz
                [ixx, iyy, izz, ixy, iyz, ixz] => Mat3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz),
                _ => {
                    return Err(err(
                        "inertia",
                        format!(
                            "expected 3 numbers [Ixx, Iyy, Izz] or 6 [Ixx, Iyy, Izz, Ixy, Iyz, Ixz], found {}",
                            v.len()
                        ),
                    ))
                }
            }
        }
    };
    let mut warnings = Vec::new();
    for fault in inertia::inspect(l.mass, &inertia).map_err(|m| {
        let (field, msg) = split_field(&m, "inertia");
        err(field, msg.to_string())
    })? {
        // a rotor or gearbox lumped into a link (the Puma's link 1: 0 kg, Izz 0.35 kg·m²)
        if l.inertia_check == LinkCheck::Semidefinite && fault.can_simulate() {
            continue;
        }
        // a table that lumps a rotor into a link breaks the triangle inequality on purpose
        let lumped = if matches!(fault, Fault::Triangle(_)) {
            "; if the table lumps a rotor or gearbox inertia into this link, set inertia_check = \"semidefinite\""
        } else {
            ""
        };
        match check.verdict(&fault) {
            Verdict::Refuse => return Err(err(fault.field(), format!("{}{lumped}", fault.refusal(check)))),
            Verdict::Warn => warnings.push(err(fault.field(), format!("{}{lumped}", fault.warning()))),
            Verdict::Accept => {}
        }
    }

    let drive = match &l.drive {
        None => None,
        Some(d) => {
            d.get_ref()
                .validate()
                .map_err(|(field, m)| src.err_key(&format!("links[{i}].drive.{field}"), m, d.span(), field))?;
            Some(d.get_ref().clone())
        }
    };

    let prismatic = l.joint == DhJoint::Prismatic;
    let rz = Transform::rotation(rot_z(l.theta));
    let tz = Transform::translation(0.0, 0.0, l.d);
    let txrx = Transform::new(rot_x(l.alpha), Vec3::new(l.a, 0.0, 0.0));
    let (pre, post) = match (convention, prismatic) {
        // A = Rz(θ + q) · [Tz(d) Tx(a) Rx(α)]
        (Convention::Standard, false) => (rz, tz.compose(&txrx)),
        // A = [Rz(θ) Tz(d)] · Tz(q) · Tx(a) Rx(α)
        (Convention::Standard, true) => (rz.compose(&tz), txrx),
        // A = [Rx(α) Tx(a) Rz(θ) Tz(d)] · (Rz(q) or Tz(q)); Tz(d) and Rz(q) commute
        (Convention::Modified, _) => (txrx.compose(&rz).compose(&tz), Transform::identity()),
    };

    Ok(Checked {
        name,
        joint_name,
        prismatic,
        pre,
        post,
        limits,
        continuous: !prismatic && l.qlim.is_none(),
        inertia: Inertia::from_com(l.mass, Vec3::from(l.com), inertia),
        mass: l.mass,
        drive,
        warnings,
    })
}

fn pose(src: &Source, key: &str, xyz: &[f64; 3], rpy: &[f64; 3], span: Range<usize>) -> Result<Transform, InputError> {
    finite3(xyz).map_err(|m| src.err_key(&format!("{key}.xyz"), m, span.clone(), "xyz"))?;
    finite3(rpy).map_err(|m| src.err_key(&format!("{key}.rpy"), m, span.clone(), "rpy"))?;
    Ok(Transform::from_xyz_rpy(*xyz, *rpy))
}

fn finite3(v: &[f64; 3]) -> Result<(), String> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(format!("expected three finite numbers, found [{}, {}, {}]", v[0], v[1], v[2]))
    }
}

/// Splits [`inertia::inspect`]'s "field: message" into the field (`mass` or `inertia`) and
/// the message.
fn split_field<'a>(m: &'a str, default: &'a str) -> (&'a str, &'a str) {
    match m.split_once(": ") {
        Some((f, rest)) if f == "mass" || f == "inertia" => (f, rest),
        _ => (default, m),
    }
}

// ---------------------------------------------------------------------------------------
// Locating errors in the text (shared helpers in `toml_span`)

/// The arrays of tables whose entries a DH file's key paths count (`links[2].mass`).
const ARRAYS: &[&str] = &["links"];

/// toml's error as an [`InputError`] with the DH file's key path and line.
fn toml_error(text: &str, e: &toml::de::Error) -> InputError {
    toml_span::toml_error(text, e, ARRAYS)
}

/// The DH file's key path at byte `offset`.
#[cfg(test)]
fn key_path_at(text: &str, offset: usize) -> String {
    toml_span::key_path_at(text, offset, ARRAYS)
}

#[cfg(test)]
use toml_span::find_key;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_paths() {
        let t = "name = \"x\"\n[[links]]\nmass = 1\n[[links]]\nfoo = 2\n[links.drive]\ngear_ratio = \"a\"\n";
        let at = |s: &str| key_path_at(t, t.find(s).unwrap());
        assert_eq!(at("name"), "name");
        assert_eq!(at("1\n"), "links[0].mass");
        assert_eq!(at("foo"), "links[1].foo");
        assert_eq!(at("\"a\""), "links[1].drive.gear_ratio");
        assert_eq!(at("[links.drive]"), "links[1].drive");
        let t = "base = { xyz = [0, 0], rpy = [0, 0, 0], bad = 1 }\n";
        assert_eq!(key_path_at(t, t.find("[0, 0]").unwrap()), "base.xyz");
        assert_eq!(key_path_at(t, t.find("bad").unwrap()), "base.bad");
    }

    #[test]
    fn finds_keys_not_their_suffixes_or_comments() {
        let t = "# d = 1\nbad = 2\nd = 3\n";
        assert_eq!(find_key(t, "d"), Some(t.find("d = 3").unwrap()));
        assert_eq!(find_key("{ a = 1, d=2 }", "d"), Some(9));
        assert_eq!(find_key("alpha = 1", "a"), None);
    }
}
