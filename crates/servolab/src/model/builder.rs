//! [`ModelBuilder`]: collects joints, inertias and frames in the user's frames, validates
//! them, orders the tree depth-first and builds the internal z-aligned [`Model`].

use super::{Frame, FrameKind, Joint, JointKind, Limits, Model, DEFAULT_GRAVITY, NO_PARENT};
use crate::actuator::Drive;
use crate::error::InputError;
use crate::spatial::{Inertia, Mat3, Transform, Vec3};
use std::collections::{HashMap, HashSet};

/// One joint to add: where it sits on its parent and how it moves.
///
/// Frames: the joint frame is at `placement` in the parent body's frame (the parent
/// joint's child frame, or the base); the joint rotates about / slides along `axis`
/// (in the joint frame); the body's own frame is the joint frame after that motion.
#[derive(Clone, Debug)]
pub struct JointSpec {
    /// Unique joint name.
    pub name: String,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Revolute with no position limits.
    pub continuous: bool,
    /// Index returned by [`ModelBuilder::add_joint`] for the parent joint, `None` for the base.
    pub parent: Option<usize>,
    /// Pose of the joint frame in the parent body frame.
    pub placement: Transform,
    /// Joint axis in the joint frame (need not be unit; must be non-zero).
    pub axis: Vec3,
    /// Limits.
    pub limits: Limits,
    /// Viscous joint damping [N·m·s/rad] (simulation only).
    pub damping: f64,
    /// Coulomb joint friction [N·m] (simulation only).
    pub friction: f64,
    /// Optional drive.
    pub drive: Option<Drive>,
    /// Name of the link the joint moves.
    pub child_link: String,
    /// Name of the link it hangs from.
    pub parent_link: String,
    /// How it was read, when that is worth telling.
    pub note: Option<String>,
}

impl JointSpec {
    /// A revolute joint about `axis` with no limits, no friction and no drive.
    pub fn revolute(name: &str, parent: Option<usize>, placement: Transform, axis: Vec3) -> Self {
        Self {
            name: name.to_string(),
            kind: JointKind::Revolute,
            continuous: false,
            parent,
            placement,
            axis,
            limits: Limits::unlimited(),
            damping: 0.0,
            friction: 0.0,
            drive: None,
            child_link: String::new(),
            parent_link: String::new(),
            note: None,
        }
    }

    /// A prismatic joint along `axis` with no limits, no friction and no drive.
    pub fn prismatic(name: &str, parent: Option<usize>, placement: Transform, axis: Vec3) -> Self {
        Self { kind: JointKind::Prismatic, ..Self::revolute(name, parent, placement, axis) }
    }
}

struct PendingInertia {
    body: Option<usize>,
    placement: Transform,
    inertia: Inertia,
}

/// Builds a [`Model`] from joints, inertias and frames given in the user's frames.
pub struct ModelBuilder {
    name: String,
    gravity: Vec3,
    base_link: String,
    joints: Vec<JointSpec>,
    inertias: Vec<PendingInertia>,
    frames: Vec<Frame>,
    warnings: Vec<InputError>,
}

impl ModelBuilder {
    /// An empty model called `name`, with default gravity.
    pub fn new(name: &str) -> Self {
        Self {
            name: name.to_string(),
            gravity: Vec3::from(DEFAULT_GRAVITY),
            base_link: "base".to_string(),
            joints: Vec::new(),
            inertias: Vec::new(),
            frames: Vec::new(),
            warnings: Vec::new(),
        }
    }

    /// Records a problem the source accepted (the model's [`Model::warnings`]).
    pub fn warn(&mut self, warning: InputError) -> &mut Self {
        self.warnings.push(warning);
        self
    }

    /// Sets gravity in the base frame [m/s²].
    pub fn gravity(&mut self, g: Vec3) -> &mut Self {
        self.gravity = g;
        self
    }

    /// Names the base link.
    pub fn base_link(&mut self, name: &str) -> &mut Self {
        self.base_link = name.to_string();
        self
    }

    /// Number of joints added so far.
    pub fn joint_count(&self) -> usize {
        self.joints.len()
    }

    /// Adds a joint and its (so far massless) body; returns its index for `parent` fields,
    /// inertias and frames. The final joint order is depth-first (see [`Model`]).
    pub fn add_joint(&mut self, spec: JointSpec) -> Result<usize, InputError> {
        if let Some(p) = spec.parent {
            if p >= self.joints.len() {
                return Err(InputError::new(
                    format!("joint '{}'", spec.name),
                    format!("parent joint index {p} does not exist (only {} joints so far)", self.joints.len()),
                ));
            }
        }
        self.joints.push(spec);
        Ok(self.joints.len() - 1)
    }

    /// Attaches a rigid inertia to a body (`None`: the base) at `placement` in the body's
    /// frame. Several inertias on one body add up (fixed joints lump their links).
    pub fn add_inertia(&mut self, body: Option<usize>, placement: Transform, inertia: Inertia) {
        self.inertias.push(PendingInertia { body, placement, inertia });
    }

    /// Adds a named frame at `placement` in a body's frame (`None`: the base).
    /// `mass` is the link's own mass for link frames (reported, not added to the dynamics).
    pub fn add_frame(&mut self, name: &str, body: Option<usize>, placement: Transform, kind: FrameKind, mass: f64) {
        self.frames.push(Frame { name: name.to_string(), body, placement, kind, mass });
    }

    /// Validates everything and builds the model.
    pub fn build(self) -> Result<Model, InputError> {
        let n = self.joints.len();
        let mut seen: HashMap<&str, usize> = HashMap::with_capacity(n);
        for (i, j) in self.joints.iter().enumerate() {
            validate_joint(j)?;
            if let Some(k) = seen.insert(&j.name, i) {
                return Err(InputError::new(
                    format!("joint '{}'", j.name),
                    format!("duplicate joint name (joints {k} and {i})"),
                ));
            }
        }
        let mut seen: HashSet<&str> = HashSet::with_capacity(self.frames.len());
        for f in &self.frames {
            if !seen.insert(&f.name) {
                return Err(InputError::new(format!("frame '{}'", f.name), "duplicate frame name"));
            }
            check_transform(&f.placement).map_err(|m| InputError::new(format!("frame '{}'", f.name), m))?;
        }
        for p in &self.inertias {
            check_transform(&p.placement).map_err(|m| InputError::new("inertial origin", m))?;
        }

        // depth-first order, children in insertion order
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
        let mut roots = Vec::new();
        for (i, j) in self.joints.iter().enumerate() {
            match j.parent {
                Some(p) => children[p].push(i),
                None => roots.push(i),
            }
        }
        let mut order = Vec::with_capacity(n);
        let mut stack: Vec<usize> = roots.iter().rev().copied().collect();
        while let Some(i) = stack.pop() {
            order.push(i);
            stack.extend(children[i].iter().rev());
        }
        debug_assert_eq!(order.len(), n);
        let mut new_index = vec![0usize; n];
        for (k, &old) in order.iter().enumerate() {
            new_index[old] = k;
        }

        // internal frames: B_i = U_i R_a(i), U_i the user's body frame
        let align: Vec<Mat3> = order.iter().map(|&old| align_z(&self.joints[old].axis.normalize())).collect();
        let mut joints = Vec::with_capacity(n);
        let mut parents = Vec::with_capacity(n);
        let mut kinds = Vec::with_capacity(n);
        let mut placements = Vec::with_capacity(n);
        let mut armature = Vec::with_capacity(n);
        for (k, &old) in order.iter().enumerate() {
            let s = &self.joints[old];
            let parent = s.parent.map(|p| new_index[p]);
            // placement = R_a(parent)ᵀ ∘ P ∘ R_a
            let pre = parent.map_or(Mat3::identity(), |p| align[p].transpose());
            let placement = Transform::new(pre * s.placement.rot * align[k], pre * s.placement.trans);
            parents.push(parent.unwrap_or(NO_PARENT));
            kinds.push(s.kind);
            placements.push(placement);
            armature.push(s.drive.as_ref().map_or(0.0, Drive::reflected_inertia));
            joints.push(Joint {
                name: s.name.clone(),
                kind: s.kind,
                continuous: s.continuous,
                axis: s.axis.normalize(),
                limits: s.limits,
                damping: s.damping,
                friction: s.friction,
                drive: s.drive.clone(),
                child_link: s.child_link.clone(),
                parent_link: s.parent_link.clone(),
                note: s.note.clone(),
            });
        }
        let to_internal = |body: Option<usize>, placement: &Transform| -> (Option<usize>, Transform) {
            match body {
                None => (None, *placement),
                Some(old) => {
                    let k = new_index[old];
                    (Some(k), Transform::rotation(align[k].transpose()).compose(placement))
                }
            }
        };
        let mut inertias = vec![Inertia::zero(); n];
        let mut base_mass = 0.0;
        for p in &self.inertias {
            match to_internal(p.body, &p.placement) {
                (Some(k), x) => inertias[k] += x.act_inertia(&p.inertia),
                (None, _) => base_mass += p.inertia.mass,
            }
        }
        let frames = self
            .frames
            .iter()
            .map(|f| {
                let (body, placement) = to_internal(f.body, &f.placement);
                Frame { name: f.name.clone(), body, placement, kind: f.kind, mass: f.mass }
            })
            .collect();
        let mut subtree_end: Vec<usize> = (1..=n).collect();
        for i in (0..n).rev() {
            if parents[i] != NO_PARENT {
                let p = parents[i];
                subtree_end[p] = subtree_end[p].max(subtree_end[i]);
            }
        }
        let ancestor_pairs = (0..n).map(|i| subtree_end[i] - i - 1).sum();
        if !self.gravity.iter().all(|g| g.is_finite()) {
            return Err(InputError::new("gravity", "expected three finite numbers"));
        }
        Ok(Model {
            name: self.name,
            gravity: self.gravity,
            joints,
            parents,
            kinds,
            placements,
            body_inertias: inertias.iter().map(crate::spatial::BodyInertia::from_inertia).collect(),
            inertias,
            subtree_end,
            ancestor_pairs,
            armature,
            frames,
            base_mass,
            base_link: self.base_link,
            warnings: self.warnings,
        })
    }
}

fn check_transform(x: &Transform) -> Result<(), String> {
    if x.rot.iter().chain(x.trans.iter()).all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err("expected finite numbers in the pose".to_string())
    }
}

fn validate_joint(j: &JointSpec) -> Result<(), InputError> {
    let item = || format!("joint '{}'", j.name);
    if j.name.is_empty() {
        return Err(InputError::new("joint", "expected a non-empty name"));
    }
    let a = j.axis;
    if !a.iter().all(|v| v.is_finite()) {
        return Err(InputError::new(item(), format!("axis: expected finite numbers, found {} {} {}", a.x, a.y, a.z)));
    }
    if a.norm() < 1e-12 {
        return Err(InputError::new(item(), "axis: expected a non-zero vector, found 0 0 0"));
    }
    check_transform(&j.placement).map_err(|m| InputError::new(item(), m))?;
    let l = &j.limits;
    if l.lower.is_nan() || l.upper.is_nan() || l.velocity.is_nan() || l.effort.is_nan() {
        return Err(InputError::new(item(), "limit: expected numbers, found NaN"));
    }
    if l.lower > l.upper {
        return Err(InputError::new(
            item(),
            format!("limit: expected lower ≤ upper, found lower {} > upper {}", l.lower, l.upper),
        ));
    }
    if l.velocity < 0.0 || l.effort < 0.0 {
        return Err(InputError::new(
            item(),
            format!("limit: expected velocity and effort ≥ 0, found velocity {} effort {}", l.velocity, l.effort),
        ));
    }
    if !(j.damping.is_finite() && j.damping >= 0.0 && j.friction.is_finite() && j.friction >= 0.0) {
        return Err(InputError::new(
            item(),
            format!("dynamics: expected damping and friction ≥ 0, found {} and {}", j.damping, j.friction),
        ));
    }
    if let Some(d) = &j.drive {
        d.validate().map_err(|(field, m)| InputError::new(format!("{} drive.{field}", item()), m))?;
    }
    Ok(())
}

/// A rotation R with R·e_z = `axis` (unit). Exact for the six coordinate axes.
pub(crate) fn align_z(axis: &Vec3) -> Mat3 {
    let a = axis;
    let eq = |x: f64, y: f64, z: f64| a.x == x && a.y == y && a.z == z;
    if eq(0.0, 0.0, 1.0) {
        Mat3::identity()
    } else if eq(0.0, 0.0, -1.0) {
        Mat3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0)
    } else if eq(1.0, 0.0, 0.0) {
        Mat3::new(0.0, 0.0, 1.0, 0.0, 1.0, 0.0, -1.0, 0.0, 0.0)
    } else if eq(-1.0, 0.0, 0.0) {
        Mat3::new(0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0)
    } else if eq(0.0, 1.0, 0.0) {
        Mat3::new(1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -1.0, 0.0)
    } else if eq(0.0, -1.0, 0.0) {
        Mat3::new(1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 1.0, 0.0)
    } else {
        // a proper rotation with third column a: complete a to a right-handed basis
        let helper = if a.x.abs() < 0.9 { Vec3::x() } else { Vec3::y() };
        let x = helper.cross(a).normalize();
        let y = a.cross(&x);
        Mat3::from_columns(&[x, y, *a])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn align_z_maps_z_onto_the_axis() {
        for a in [
            Vec3::z(),
            -Vec3::z(),
            Vec3::x(),
            -Vec3::x(),
            Vec3::y(),
            -Vec3::y(),
            Vec3::new(0.3, -0.5, 0.8).normalize(),
            Vec3::new(-0.99, 0.1, 0.0).normalize(),
        ] {
            let r = align_z(&a);
            assert!((r * Vec3::z() - a).norm() < 1e-15, "{a}");
            assert!((r.transpose() * r - Mat3::identity()).norm() < 1e-14);
            assert!((r.determinant() - 1.0).abs() < 1e-14);
        }
    }
}
