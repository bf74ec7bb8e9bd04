//! The robot model: a constant kinematic tree of 1-DoF joints with rigid bodies.
//!
//! A [`Model`] is built once by a [`ModelBuilder`] (from a URDF, a DH table or a built-in)
//! and validated then; the algorithms take it by shared reference together with a scratch
//! [`crate::Data`].
//!
//! Internally every joint moves about (revolute) or along (prismatic) the z axis of its
//! body frame: the builder rotates each body frame so that the joint axis becomes z
//! (Featherstone's convention), which makes the joint transform a cheap planar rotation.
//! The frames a user sees (URDF links, DH link frames, tools) are kept as [`Frame`]s with
//! a constant placement in those internal body frames, so the choice never shows outside.

mod builder;
pub mod builtin;
pub mod dh;
pub mod drives;
pub mod inertia;
mod load;
pub mod payload;
pub mod plant;
pub(crate) mod toml_span;
pub mod urdf;

pub use builder::{JointSpec, ModelBuilder};
pub use inertia::{validate_inertia, InertiaCheck};
pub use load::{load, LoadOptions};

use crate::actuator::Drive;
use crate::error::InputError;
use crate::spatial::{Inertia, Transform, Vec3};
use serde::Serialize;

/// Standard gravity used by default, (0, 0, −9.81) m/s² in the base frame.
pub const DEFAULT_GRAVITY: [f64; 3] = [0.0, 0.0, -9.81];

/// Marks "no parent" (the base / world) in [`Model::parents`].
pub const NO_PARENT: usize = usize::MAX;

/// The kind of a 1-DoF joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum JointKind {
    /// Rotation about the joint axis; q in rad.
    Revolute,
    /// Translation along the joint axis; q in m.
    Prismatic,
}

/// Position, velocity and effort limits of a joint (±∞ where there is none).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Limits {
    /// Lower position limit [rad or m].
    pub lower: f64,
    /// Upper position limit [rad or m].
    pub upper: f64,
    /// Velocity limit [rad/s or m/s] (≥ 0).
    pub velocity: f64,
    /// Effort limit [N·m or N] (≥ 0).
    pub effort: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Self::unlimited()
    }
}

impl Limits {
    /// No limits at all.
    pub fn unlimited() -> Self {
        Self { lower: f64::NEG_INFINITY, upper: f64::INFINITY, velocity: f64::INFINITY, effort: f64::INFINITY }
    }

    /// Whether both position limits are finite.
    pub fn is_bounded(&self) -> bool {
        self.lower.is_finite() && self.upper.is_finite()
    }
}

/// One joint of the model, as the user knows it.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Joint name (unique in the model).
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Whether the joint was declared continuous (revolute without position limits).
    pub continuous: bool,
    /// Joint axis, unit vector in the joint frame (as the source file gives it).
    pub axis: Vec3,
    /// Limits.
    pub limits: Limits,
    /// Viscous joint damping [N·m·s/rad] (URDF `<dynamics damping>`); for simulation only,
    /// never part of the rigid-body terms.
    pub damping: f64,
    /// Coulomb joint friction [N·m] (URDF `<dynamics friction>`); for simulation only.
    pub friction: f64,
    /// The drive (motor and gearbox), if the model has one for this joint.
    pub drive: Option<Drive>,
    /// Name of the link the joint moves.
    pub child_link: String,
    /// Name of the link the joint hangs from (the base link for a root joint).
    pub parent_link: String,
    /// A note on how the joint was read (for example a `<mimic>` read as independent).
    pub note: Option<String>,
}

/// What a [`Frame`] marks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FrameKind {
    /// A link frame (URDF `<link>`, DH link frame i).
    Link,
    /// A tool or other operational frame.
    Tool,
}

/// A named frame rigidly attached to a body (or to the base).
#[derive(Clone, Debug, PartialEq)]
pub struct Frame {
    /// Frame name.
    pub name: String,
    /// Index of the joint whose body carries the frame; `None`: the base (fixed in world).
    pub body: Option<usize>,
    /// Pose of the frame in the (internal) body frame, or in the world for the base.
    pub placement: Transform,
    /// Link or tool.
    pub kind: FrameKind,
    /// The link's own mass [kg] (0 for frames that are not links).
    pub mass: f64,
}

/// A validated kinematic tree of `nv` 1-DoF joints, in depth-first order (parents before
/// children; siblings in the order the source lists them).
#[derive(Clone, Debug)]
pub struct Model {
    pub(crate) name: String,
    pub(crate) gravity: Vec3,
    pub(crate) joints: Vec<Joint>,
    pub(crate) parents: Vec<usize>,
    pub(crate) kinds: Vec<JointKind>,
    /// Parent body frame → this body's frame at q = 0 (internal, z-aligned frames).
    pub(crate) placements: Vec<Transform>,
    /// Body inertia in its internal frame.
    pub(crate) inertias: Vec<Inertia>,
    /// The same inertias as mass, centre of mass and tensor about it (kept in step with
    /// `inertias`).
    pub(crate) body_inertias: Vec<crate::spatial::BodyInertia>,
    /// `subtree_end[i]`: one past the last joint of i's subtree (subtree = i..subtree_end[i]).
    pub(crate) subtree_end: Vec<usize>,
    /// Σ_i (size of i's subtree − 1): the (ancestor, descendant) joint pairs, which pick the
    /// CRBA's convention (`dynamics::crba`); set with `subtree_end`.
    pub(crate) ancestor_pairs: usize,
    /// Rotor inertia N² J_m at each joint (0 without a drive) [kg·m²].
    pub(crate) armature: Vec<f64>,
    pub(crate) frames: Vec<Frame>,
    /// Mass fixed to the base, not moved by any joint [kg].
    pub(crate) base_mass: f64,
    /// Name of the root link (the base).
    pub(crate) base_link: String,
    /// What the loader accepted with a warning (see [`inertia`]), located like input errors.
    pub(crate) warnings: Vec<InputError>,
}

impl Model {
    /// Problems the loader accepted under its [`InertiaCheck`] (a triangle inequality broken,
    /// a tensor without mass, …), one per link, each naming the file, line and link. A
    /// front end shows them once.
    pub fn warnings(&self) -> &[InputError] {
        &self.warnings
    }

    /// Names `file` in the warnings that do not name a file yet.
    pub(crate) fn locate_warnings(&mut self, file: &std::path::Path) {
        for w in &mut self.warnings {
            if w.file.is_none() {
                w.file = Some(file.to_path_buf());
            }
        }
    }

    /// Model name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Number of joints (degrees of freedom); also the length of q, q̇, q̈, τ.
    #[inline]
    pub fn nv(&self) -> usize {
        self.joints.len()
    }

    /// Gravity in the base frame [m/s²].
    pub fn gravity(&self) -> Vec3 {
        self.gravity
    }

    /// Sets gravity in the base frame [m/s²].
    pub fn set_gravity(&mut self, g: Vec3) {
        self.gravity = g;
    }

    /// The joints, in order.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// Joint `i`.
    pub fn joint(&self, i: usize) -> &Joint {
        &self.joints[i]
    }

    /// Index of the joint called `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Parent joint of each joint ([`NO_PARENT`] for joints on the base).
    pub fn parents(&self) -> &[usize] {
        &self.parents
    }

    /// The parent joint of joint `i`, `None` when it hangs from the base.
    pub fn parent(&self, i: usize) -> Option<usize> {
        let p = self.parents[i];
        (p != NO_PARENT).then_some(p)
    }

    /// Joint i's subtree: i and every joint below it, as an index range.
    pub fn subtree(&self, i: usize) -> std::ops::Range<usize> {
        i..self.subtree_end[i]
    }

    /// Named frames: every link, and tools.
    pub fn frames(&self) -> &[Frame] {
        &self.frames
    }

    /// Index of the frame called `name`.
    pub fn frame_index(&self, name: &str) -> Option<usize> {
        self.frames.iter().position(|f| f.name == name)
    }

    /// [`Model::frame_index`], or an error (item `frame`) naming the model and its frames.
    pub fn frame_named(&self, name: &str) -> Result<usize, crate::InputError> {
        self.frame_index(name).ok_or_else(|| {
            let names: Vec<&str> = self.frames.iter().map(|f| f.name.as_str()).collect();
            crate::InputError::new(
                "frame",
                format!("no frame '{name}' in {}; the frames are: {}", self.name, names.join(", ")),
            )
        })
    }

    /// The frame a tool sits on by default: the last frame on the deepest body of the
    /// first branch (for a serial arm, its last link or tool frame).
    pub fn default_tool_frame(&self) -> usize {
        if self.nv() == 0 {
            return 0;
        }
        // the last joint of joint 0's first branch: follow first children to a leaf
        let mut leaf = 0;
        while leaf + 1 < self.nv() && self.parents[leaf + 1] == leaf {
            leaf += 1;
        }
        self.frames.iter().rposition(|f| f.body == Some(leaf)).unwrap_or(0)
    }

    /// Name of the base link.
    pub fn base_link(&self) -> &str {
        &self.base_link
    }

    /// Mass of the moving bodies [kg].
    pub fn moving_mass(&self) -> f64 {
        // a fold from +0: an empty f64 sum is −0 (a 0-DoF model would move "-0 kg")
        self.inertias.iter().fold(0.0, |m, y| m + y.mass)
    }

    /// Mass of everything, base included [kg].
    pub fn total_mass(&self) -> f64 {
        self.moving_mass() + self.base_mass
    }

    /// Inertia of joint i's body, expressed in the user's joint frame after the motion
    /// (for a URDF: the child link frame) — as the source file would state it, lumped.
    pub fn body_inertia(&self, i: usize) -> Inertia {
        let to_user = self.user_frame_of_body(i);
        to_user.inverse().act_inertia(&self.inertias[i])
    }

    /// Pose of the user's body frame (the joint's child frame) in the internal body frame.
    pub(crate) fn user_frame_of_body(&self, i: usize) -> Transform {
        let j = &self.joints[i];
        Transform::rotation(builder::align_z(&j.axis).transpose())
    }

    /// Rotor inertia N² J_m per joint (zeros without drives) [kg·m²].
    pub fn armature(&self) -> &[f64] {
        &self.armature
    }

    /// Whether every joint has a drive.
    pub fn has_drives(&self) -> bool {
        self.joints.iter().all(|j| j.drive.is_some())
    }

    /// Sets (or removes) joint i's drive, updating the armature the algorithms use.
    pub fn set_drive(&mut self, i: usize, drive: Option<Drive>) {
        self.armature[i] = drive.as_ref().map_or(0.0, Drive::reflected_inertia);
        self.joints[i].drive = drive;
    }
}
