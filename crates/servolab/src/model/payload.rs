//! Payloads: a rigid body (a gripped part, a tool, a test mass) welded to a frame of a
//! [`Model`] after the model is built.
//!
//! [`add_payload`] adds the payload's spatial inertia to the body that carries the frame,
//! exactly as a URDF's fixed joint lumps a child link into its parent (so the dynamics of a
//! model with a payload equal those of the same robot with the payload written as an extra
//! link on a fixed joint). Both internal forms of the body inertia (origin-based and
//! centre-of-mass based) are updated together.
//!
//! Summaries: the payload's mass is also added to the mass reported for the link that
//! carries it ([`Frame::mass`](super::Frame::mass)) — the frame itself when it is a link
//! frame, else (a tool frame) the link frame of the joint that moves the body — so that the
//! link masses a summary lists still add up to [`Model::total_mass`]. Frame names, joints
//! and drives do not change.
//!
//! ```
//! use servolab::model::{self, payload::add_payload};
//! use servolab::spatial::{Mat3, Vec3};
//!
//! # fn main() -> Result<(), servolab::Error> {
//! let mut m = model::load("builtin:puma560", &Default::default())?;
//! let before = m.total_mass();
//! let tool = m.default_tool_frame();
//! add_payload(&mut m, tool, 2.0, Vec3::new(0.0, 0.0, 0.05), Mat3::zeros())?; // 2 kg point mass
//! assert!((m.total_mass() - before - 2.0).abs() < 1e-12);
//! # Ok(())
//! # }
//! ```

use super::{validate_inertia, FrameKind, Model};
use crate::error::InputError;
use crate::spatial::{BodyInertia, Inertia, Mat3, Vec3};

/// Welds a rigid body of `mass` [kg], centre of mass `com` [m] and inertia tensor about
/// that centre `inertia_com` [kg·m²] to frame `frame` (an index into [`Model::frames`]);
/// `com` and `inertia_com` are in that frame's coordinates.
///
/// The mass must be finite and ≥ 0, the tensor physically valid ([`validate_inertia`]:
/// symmetric, positive semi-definite, triangle inequality; a zero tensor is a point mass).
/// A frame fixed to the base (on no body) is rejected: nothing would move the payload.
/// Errors name `payload.frame`, `payload.mass`, `payload.com` or `payload.inertia` (the
/// scenario file's keys) and the frame; on `Err` the model is untouched.
pub fn add_payload(model: &mut Model, frame: usize, mass: f64, com: Vec3, inertia_com: Mat3) -> Result<(), InputError> {
    let nf = model.frames.len();
    let Some(f) = model.frames.get(frame) else {
        return Err(InputError::new(
            "payload.frame",
            format!("expected a frame index below {nf} (the model's frames), found {frame}"),
        ));
    };
    let Some(body) = f.body else {
        return Err(InputError::new(
            "payload.frame",
            format!(
                "frame '{}' is fixed to the base: no joint moves a payload there and it changes no torque; \
                 expected a frame on a moving link",
                f.name
            ),
        ));
    };
    let on = |key: &str, msg: String| InputError::new(format!("payload.{key}"), format!("{msg} (frame '{}')", f.name));
    if !com.iter().all(|v| v.is_finite()) {
        return Err(on("com", format!("expected three finite numbers, found [{}, {}, {}]", com.x, com.y, com.z)));
    }
    validate_inertia(mass, &inertia_com).map_err(|m| match m.split_once(": ") {
        Some((key @ ("mass" | "inertia"), rest)) => on(key, rest.to_string()),
        _ => on("inertia", m),
    })?;

    // the payload in the body's internal frame, lumped like a fixed child link
    let y = f.placement.act_inertia(&Inertia::from_com(mass, com, inertia_com));
    let link = if f.kind == FrameKind::Link {
        Some(frame)
    } else {
        let child = &model.joints[body].child_link;
        model.frames.iter().position(|g| g.kind == FrameKind::Link && g.body == Some(body) && &g.name == child)
    };
    model.inertias[body] += y;
    model.body_inertias[body] = BodyInertia::from_inertia(&model.inertias[body]);
    if let Some(l) = link {
        model.frames[l].mass += mass;
    }
    Ok(())
}

/// Multiplies every body's mass and inertia by `factor` (finite, > 0), centres of mass
/// unchanged — a model whose masses are all `factor` times the true ones, for a controller
/// that has them wrong. The link masses of the summaries scale too; drives (rotor inertia,
/// friction) do not. On `Err` the model is untouched.
pub fn scale_masses(model: &mut Model, factor: f64) -> Result<(), InputError> {
    if !(factor.is_finite() && factor > 0.0) {
        return Err(InputError::new("mass_scale", format!("expected a finite number > 0, found {factor}")));
    }
    for (y, b) in model.inertias.iter_mut().zip(model.body_inertias.iter_mut()) {
        *y = Inertia { mass: y.mass * factor, h: y.h * factor, rot: y.rot * factor };
        *b = BodyInertia::from_inertia(y);
    }
    for f in &mut model.frames {
        f.mass *= factor;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{dynamics, Data};

    /// Every rigid-body term is linear in the inertias: with the drives removed, τ scales by
    /// exactly the factor.
    #[test]
    fn scaled_masses_scale_the_rigid_body_torques() {
        let mut m = crate::model::builtin::load("puma560").unwrap();
        for i in 0..m.nv() {
            m.set_drive(i, None);
        }
        let (q, qd, qdd) =
            ([0.3, -0.7, 0.4, 1.0, -0.5, 0.2], [0.5, -0.2, 0.8, -1.0, 0.3, 0.6], [1.0, 2.0, -1.0, 0.5, 0.0, -2.0]);
        let mut d = Data::new(&m);
        let tau = dynamics::rnea(&m, &mut d, &q, &qd, &qdd).to_vec();
        let total = m.total_mass();
        let mut s = m.clone();
        scale_masses(&mut s, 1.2).unwrap();
        let mut d = Data::new(&s);
        let scaled = dynamics::rnea(&s, &mut d, &q, &qd, &qdd).to_vec();
        for k in 0..6 {
            assert!(
                (scaled[k] - 1.2 * tau[k]).abs() <= 1e-12 * tau[k].abs().max(1.0),
                "{k}: {} vs {}",
                scaled[k],
                tau[k]
            );
        }
        assert!((s.total_mass() - 1.2 * total).abs() < 1e-12);
        let aba = dynamics::aba(&s, &mut d, &q, &qd, &scaled).to_vec();
        for k in 0..6 {
            assert!((aba[k] - qdd[k]).abs() < 1e-9, "ABA uses the scaled inertias too");
        }
        assert!(scale_masses(&mut s, 0.0).is_err() && scale_masses(&mut s, f64::NAN).is_err());
    }
}
