//! `[controller]`: the type, given or tuned gains (`[controller.tune]`), derivative and
//! anti-windup, and a model-based law's own model (`[controller.model]`).

use super::check::{choice, integer, misplaced_key, non_negative, or_list, per_joint, positive, table_line, Ctx};
use super::defaults::DEFAULTS;
use super::payload::Welded;
use super::raw::PerJoint;
use super::{raw, ActuatorSpec, AntiWindup, ControllerKind, ControllerSpec, InertiaAt, ModelError, ReferenceSettings};
use crate::control::lqr::{JointLqr, JointWeights};
use crate::control::model_based::{DriveInverse, ModelBased};
use crate::control::spec::{tune, tune_lqr, Tuning};
use crate::control::tuning::{Derivative, Design, Gains};
use crate::error::InputError;
use crate::joint;
use crate::model::payload::{add_payload, scale_masses};
use crate::model::Model;
use crate::spatial::{Mat3, Vec3};
use toml::Spanned;

/// What the controller is made for: the robot as simulated, the same robot before its
/// payload (the start of a model-based controller's own model), the payload as welded, the
/// actuators and the initial state.
pub(super) struct Robot<'a> {
    pub(super) model: &'a Model,
    pub(super) bare: &'a Model,
    pub(super) payload: Option<&'a Welded>,
    pub(super) actuators: &'a [ActuatorSpec],
    pub(super) initial_q: &'a [f64],
}

/// The `controller.type` names and their kinds.
pub(super) const CONTROLLER_TYPES: [(&str, ControllerKind); 7] = [
    ("p", ControllerKind::P),
    ("pd", ControllerKind::Pd),
    ("pid", ControllerKind::Pid),
    ("pd-gravity", ControllerKind::PdGravity),
    ("feedforward", ControllerKind::Feedforward),
    ("computed-torque", ControllerKind::ComputedTorque),
    ("lqr", ControllerKind::Lqr),
];

/// The `[controller]` keys of the independent-joint types only: the key, the types it
/// applies to and what it is for.
pub(super) const PID_KEYS: &[(&str, &[ControllerKind], &str)] = &[
    (
        "derivative",
        &[ControllerKind::P, ControllerKind::Pd, ControllerKind::Pid],
        "where the PID's derivative acts; the model-based laws fix theirs: −K_d q̇ for pd-gravity, K_d ė for \
         feedforward and computed-torque",
    ),
    (
        "derivative_filter",
        &[ControllerKind::P, ControllerKind::Pd, ControllerKind::Pid],
        "a filter on the PID's derivative; the model-based laws use q̇ and the reference's q̇_d as they are",
    ),
    ("anti_windup", &[ControllerKind::Pid], "no integral to wind up"),
    ("tracking_time", &[ControllerKind::Pid], "back-calculation's anti-windup time; no integral to wind up"),
];

/// The model-based types, for errors.
pub(super) const MODEL_BASED: &[ControllerKind] =
    &[ControllerKind::PdGravity, ControllerKind::Feedforward, ControllerKind::ComputedTorque];

/// `"a"`, `"a" or "b"`, `"a", "b" or "c"` of controller types.
pub(super) fn controller_list(kinds: &[ControllerKind]) -> String {
    or_list(kinds.iter().map(|k| k.name()))
}

pub(super) fn controller_kind(cx: &Ctx, v: &Spanned<String>) -> Result<ControllerKind, InputError> {
    choice(cx, "controller.type", v, &CONTROLLER_TYPES)
}

/// `controller.type` replaced by `kind` ([`parse_scenario_as`]): the keys that do not apply
/// to `kind` are dropped from `c`. Gains given for a motor-side type cannot be taken by
/// computed torque (joint-side accelerations), nor the other way round.
pub(super) fn replace_type(
    cx: &Ctx,
    c: &mut raw::RawController,
    kind: ControllerKind,
) -> Result<ControllerKind, InputError> {
    let written = match &c.kind {
        Some(v) => controller_kind(cx, v)?,
        None => DEFAULTS.controller,
    };
    let ct = ControllerKind::ComputedTorque;
    if kind != ControllerKind::Lqr {
        c.lqr = None;
    }
    if let (Some(kp), None, ControllerKind::Lqr, true) = (&c.kp, &c.tune, kind, c.lqr.is_none()) {
        return Err(cx.at(
            "controller.kp",
            format!(
                "the gains are given for type = \"{}\"; type = \"lqr\" takes its gains from the Riccati equation: \
                 give its weights ([controller.lqr] with q = [q_pos, q_vel], r = … or max_error = …) or tune \
                 the gains ([controller.tune] with omega = …) to run this scenario under both",
                written.name()
            ),
            kp,
        ));
    }
    if let (Some(kp), None) = (&c.kp, &c.tune) {
        if kind != ControllerKind::Lqr && (written == ct) != (kind == ct) {
            let (from, to) = if written == ct {
                (
                    "joint-side accelerations K_p [1/s²], K_d [1/s]",
                    "motor-side gains (V/rad, V·s/rad; N·m/rad for torque sources)",
                )
            } else {
                (
                    "motor-side (V/rad, V·s/rad; N·m/rad for torque sources)",
                    "joint-side accelerations K_p = ω² [1/s²], K_d = 2ζω [1/s]",
                )
            };
            return Err(cx.at(
                "controller.kp",
                format!(
                    "the gains are given for type = \"{}\", {from}; type = \"{}\" takes {to}: tune the gains \
                     ([controller.tune] with omega = …) to run this scenario under both",
                    written.name(),
                    kind.name()
                ),
                kp,
            ));
        }
    }
    match kind {
        ControllerKind::P | ControllerKind::Pd | ControllerKind::Pid => {
            c.model = None;
            if kind == ControllerKind::P {
                c.kd = None;
            }
            if kind != ControllerKind::Pid {
                (c.ki, c.anti_windup, c.tracking_time) = (None, None, None);
            }
        }
        ControllerKind::Lqr => {
            c.model = None;
            (c.kp, c.kd, c.ki) = (None, None, None);
            (c.derivative, c.derivative_filter, c.anti_windup, c.tracking_time) = (None, None, None, None);
        }
        _ => (c.derivative, c.derivative_filter, c.anti_windup, c.tracking_time, c.ki) = (None, None, None, None, None),
    }
    Ok(kind)
}

pub(super) fn controller(
    cx: &Ctx,
    robot: &Robot,
    raw: Option<&raw::RawController>,
    forced: Option<ControllerKind>,
    reference: &ReferenceSettings,
) -> Result<ControllerSpec, InputError> {
    let model = robot.model;
    let n = model.nv();
    let neither = || {
        cx.at_table(
            "controller",
            "expected gains (kp = …, kd = …, ki = …) or a [controller.tune] table (omega = …), found neither",
            "controller",
        )
    };
    let Some(c) = raw else { return Err(neither()) };
    let kind = match (forced, &c.kind) {
        (Some(k), _) => k,
        (None, Some(v)) => controller_kind(cx, v)?,
        (None, None) => DEFAULTS.controller,
    };

    // keys of the other family: the first one written is the error
    if kind.is_model_based() || kind == ControllerKind::Lqr {
        let spans = [
            c.derivative.as_ref().map(Spanned::span),
            c.derivative_filter.as_ref().map(Spanned::span),
            c.anti_windup.as_ref().map(Spanned::span),
            c.tracking_time.as_ref().map(Spanned::span),
        ];
        misplaced_key(cx, "controller", PID_KEYS, &spans, |kinds| kinds.contains(&kind), controller_list, kind.name())?;
    }
    if kind != ControllerKind::Lqr && c.lqr.is_some() {
        let table = "controller.lqr";
        return Err(cx.at_table(
            table,
            format!(
                "[controller.lqr] applies to type = \"lqr\" only (the LQR's weights), found type \"{}\"",
                kind.name()
            ),
            table,
        ));
    }
    if !kind.is_model_based() && c.model.is_some() {
        let table = "controller.model";
        return Err(cx.at_table(
            table,
            format!(
                "[controller.model] applies to type = {} only (the model a model-based law computes with; P, PD \
                 and PID use none), found type \"{}\"",
                controller_list(MODEL_BASED),
                kind.name()
            ),
            table,
        ));
    }

    let derivative = match &c.derivative {
        Some(v) => choice(
            cx,
            "controller.derivative",
            v,
            &[("measurement", Derivative::Measurement), ("error", Derivative::Error)],
        )?,
        None => DEFAULTS.derivative,
    };
    let derivative_filter = match &c.derivative_filter {
        Some(v) => non_negative(cx, "controller.derivative_filter", " [s]", v)?,
        None => DEFAULTS.derivative_filter,
    };

    // gains: given or tuned, exactly one
    let given = [("kp", &c.kp), ("kd", &c.kd), ("ki", &c.ki)];
    let first_given = given.iter().find_map(|(k, v)| v.as_ref().map(|v| (*k, v)));
    let (mut lqr, mut lqr_coupled) = (Vec::new(), None);
    let (gains, designs, tuning) = match (first_given, &c.tune) {
        (Some((k, v)), _) if kind == ControllerKind::Lqr => {
            return Err(cx.at(
                &format!("controller.{k}"),
                "type = \"lqr\" takes its gains from the Riccati equation, not given: remove kp, kd and ki and \
                 give the weights ([controller.lqr] with q = [q_pos, q_vel], r = … or max_error = …)",
                v,
            ))
        }
        (None, _) if kind == ControllerKind::Lqr => {
            let (g, d, t, l, cl) = lqr_gains(cx, robot, c, reference)?;
            (lqr, lqr_coupled) = (l, cl);
            (g, d, t)
        }
        (Some((k, v)), Some(_)) => {
            return Err(cx.at(
                &format!("controller.{k}"),
                format!(
                "expected either gains (kp, kd, ki) or a [controller.tune] table, found both (the table at line {})",
                table_line(cx.text, "controller.tune")
            ),
                v,
            ))
        }
        (None, None) => return Err(neither()),
        (Some(_), None) => (given_gains(cx, c, kind, n)?, vec![None; n], None),
        (None, Some(t)) => tuned_gains(cx, model, t, kind, derivative, robot.actuators, reference)?,
    };

    // anti-windup
    let tracking = c.tracking_time.as_ref();
    let anti_windup = match &c.anti_windup {
        None => DEFAULTS.anti_windup,
        Some(v) => {
            let which = choice(cx, "controller.anti_windup", v, &[("none", 0), ("clamp", 1), ("back-calculation", 2)])?;
            if kind != ControllerKind::Pid {
                return Err(cx.at(
                    "controller.anti_windup",
                    format!(
                        "anti_windup applies to type = \"pid\" only (no integral to wind up), found type \"{}\"",
                        kind.name()
                    ),
                    v,
                ));
            }
            match which {
                0 => AntiWindup::None,
                1 => AntiWindup::Clamp,
                _ => {
                    let tracking_time = match tracking {
                        Some(t) => positive(cx, "controller.tracking_time", " [s]", t)?,
                        None => default_tracking_time(&gains).ok_or_else(|| {
                            cx.at(
                                "controller.tracking_time",
                                "expected tracking_time = … [s] > 0: no joint has K_i > 0 and K_p > 0 to take \
                                 the default √(T_i T_d) from",
                                v,
                            )
                        })?,
                    };
                    AntiWindup::BackCalculation { tracking_time }
                }
            }
        }
    };
    if let (Some(t), false) = (tracking, matches!(anti_windup, AntiWindup::BackCalculation { .. })) {
        return Err(cx.at(
            "controller.tracking_time",
            "tracking_time applies to anti_windup = \"back-calculation\" only",
            t,
        ));
    }

    // a model-based law: its own model, and the controller built once to check it
    let (controller_model, model_error) = match kind.is_model_based() {
        false => (None, ModelError { mass_scale: 1.0, payload_mass: robot.payload.map_or(0.0, |p| p.mass) }),
        true => {
            let (m, error) = controller_model(cx, robot, c.model.as_ref())?;
            let drives = robot.actuators.iter().map(DriveInverse::of).collect();
            ModelBased::new(kind, m.clone(), drives, gains.clone(), robot.initial_q).map_err(|e| {
                let msg = format!("{}: {}", e.item, e.message);
                match &c.kind {
                    Some(v) => cx.at("controller.type", msg, v),
                    None => cx.at_table("controller.type", msg, "controller"),
                }
            })?;
            (Some(m), error)
        }
    };
    Ok(ControllerSpec {
        kind,
        derivative,
        derivative_filter,
        anti_windup,
        gains,
        designs,
        tuning,
        model: controller_model,
        model_error,
        lqr,
        lqr_coupled,
    })
}

/// A model-based controller's model (`[controller.model]`): the robot before its payload,
/// every body's mass and inertia × `mass_scale` ([`scale_masses`]), plus the payload it
/// believes it carries — `payload_mass` on the scenario's payload frame and centre of mass,
/// its inertia × payload_mass / mass (a point mass when the scenario's payload has no mass),
/// or, without a `[payload]`, a point mass at the origin of the default tool frame.
pub(super) fn controller_model(
    cx: &Ctx,
    robot: &Robot,
    raw: Option<&raw::RawControllerModel>,
) -> Result<(Model, ModelError), InputError> {
    let table = "controller.model";
    let scale_v = raw.and_then(|m| m.mass_scale.as_ref());
    let mass_scale = match scale_v {
        Some(v) => positive(cx, "controller.model.mass_scale", "", v)?,
        None => DEFAULTS.mass_scale,
    };
    let payload_v = raw.and_then(|m| m.payload_mass.as_ref());
    let payload_mass = match payload_v {
        Some(v) => non_negative(cx, "controller.model.payload_mass", " [kg]", v)?,
        None => robot.payload.map_or(0.0, |p| p.mass),
    };
    let mut m = robot.bare.clone();
    scale_masses(&mut m, mass_scale).map_err(|e| match scale_v {
        Some(v) => cx.at("controller.model.mass_scale", e.message, v),
        None => cx.at_table("controller.model.mass_scale", e.message, table),
    })?;
    let believed = match robot.payload {
        Some(p) => {
            let ratio = if p.mass > 0.0 { payload_mass / p.mass } else { 0.0 };
            Some((p.frame, p.com, p.inertia * ratio))
        }
        None if payload_mass > 0.0 => Some((m.default_tool_frame(), Vec3::zeros(), Mat3::zeros())),
        None => None,
    };
    if let Some((frame, com, inertia)) = believed {
        add_payload(&mut m, frame, payload_mass, com, inertia).map_err(|e| {
            let msg = format!("the believed payload: {}: {}", e.item, e.message);
            match payload_v {
                Some(v) => cx.at("controller.model.payload_mass", msg, v),
                None => cx.at_table("controller.model.payload_mass", msg, table),
            }
        })?;
    }
    Ok((m, ModelError { mass_scale, payload_mass }))
}

/// Åström & Hägglund's T_t = √(T_i T_d) (T_i when there is no derivative), smallest over
/// the joints with integral action.
pub(super) fn default_tracking_time(gains: &[Gains]) -> Option<f64> {
    gains
        .iter()
        .filter(|g| g.ki > 0.0 && g.kp > 0.0)
        .map(|g| {
            let ti = g.kp / g.ki;
            let td = g.kd / g.kp;
            if td > 0.0 {
                (ti * td).sqrt()
            } else {
                ti
            }
        })
        .filter(|t| t.is_finite() && *t > 0.0)
        .reduce(f64::min)
}

pub(super) fn given_gains(
    cx: &Ctx,
    c: &raw::RawController,
    kind: ControllerKind,
    n: usize,
) -> Result<Vec<Gains>, InputError> {
    let Some(kp_v) = &c.kp else {
        return Err(cx.at_table("controller.kp", "expected kp = … (gains given without K_p)", "controller"));
    };
    let kp = per_joint(cx, "controller.kp", kp_v, n)?;
    if let Some((k, x)) = kp.iter().enumerate().find(|(_, x)| **x <= 0.0) {
        return Err(cx.at(
            "controller.kp",
            format!("expected K_p > 0 for every joint, found {x} for joint {}", k + 1),
            kp_v,
        ));
    }
    let opt = |key: &str, v: &Option<Spanned<PerJoint>>, used: bool| -> Result<Vec<f64>, InputError> {
        let full = format!("controller.{key}");
        match (v, used) {
            (Some(v), false) => Err(cx.at(
                &full,
                match kind.is_model_based() {
                    true => format!(
                        "type = \"{}\" has no {key} (no integral action: a model-based law holds the error with \
                         kp and kd); use type = \"pid\", or remove {key}",
                        kind.name()
                    ),
                    false => {
                        format!("type = \"{}\" has no {key}; use a type that has it, or remove {key}", kind.name())
                    }
                },
                v,
            )),
            (Some(v), true) => per_joint(cx, &full, v, n),
            (None, false) => Ok(vec![0.0; n]),
            (None, true) => Err(cx.at_table(
                &full,
                format!("expected {key} = … for type = \"{}\", found none", kind.name()),
                "controller",
            )),
        }
    };
    let kd = opt("kd", &c.kd, kind != ControllerKind::P)?;
    let ki = opt("ki", &c.ki, kind == ControllerKind::Pid)?;
    let ct = kind == ControllerKind::ComputedTorque;
    if let (true, Some(v), Some((k, x))) = (ct, &c.kd, kd.iter().enumerate().find(|(_, x)| **x < 0.0)) {
        return Err(cx.at(
            "controller.kd",
            format!("expected K_d ≥ 0 for every joint (type = \"{}\"), found {x} for joint {}", kind.name(), k + 1),
            v,
        ));
    }
    if let (Some(v), Some((k, x))) = (&c.ki, ki.iter().enumerate().find(|(_, x)| **x < 0.0)) {
        return Err(cx.at(
            "controller.ki",
            format!("expected K_i ≥ 0 for every joint, found {x} for joint {}", k + 1),
            v,
        ));
    }
    Ok((0..n).map(|k| Gains { kp: kp[k], kd: kd[k], ki: ki[k] }).collect())
}

pub(super) type Tuned = (Vec<Gains>, Vec<Option<Design>>, Option<Tuning>);

/// The `[controller.tune]` table read: ω, ζ, which J_eff, the K_i margin, the sample.
pub(super) fn tuning_of(cx: &Ctx, model: &Model, t: &raw::RawTune) -> Result<Tuning, InputError> {
    let n = model.nv();
    let table = "controller.tune";
    let Some(omega_v) = &t.omega else {
        return Err(cx.at_table(
            "controller.tune.omega",
            "expected omega = … [rad/s] > 0 (a number or one per joint) in [controller.tune], found none",
            table,
        ));
    };
    let all_positive = |key: &str, v: &Spanned<PerJoint>| -> Result<Vec<f64>, InputError> {
        let xs = per_joint(cx, key, v, n)?;
        match xs.iter().enumerate().find(|(_, x)| **x <= 0.0) {
            Some((k, x)) => Err(cx.at(key, format!("expected values > 0, found {x} for joint {}", k + 1), v)),
            None => Ok(xs),
        }
    };
    let omega = all_positive("controller.tune.omega", omega_v)?;
    let zeta = match &t.zeta {
        Some(v) => all_positive("controller.tune.zeta", v)?,
        None => vec![DEFAULTS.zeta; n],
    };
    let inertia_at = match &t.inertia_at {
        Some(v) => choice(
            cx,
            "controller.tune.inertia_at",
            v,
            &[("min", InertiaAt::Min), ("mean", InertiaAt::Mean), ("max", InertiaAt::Max)],
        )?,
        None => DEFAULTS.inertia_at,
    };
    let ki_margin = match &t.ki_margin {
        Some(v) => all_positive("controller.tune.ki_margin", v)?,
        None => vec![DEFAULTS.ki_margin; n],
    };
    let samples = match &t.samples {
        Some(v) => {
            let n = integer(cx, "controller.tune.samples", 1, v)?;
            if n > joint::MAX_SAMPLES as i64 {
                let msg = format!("expected an integer from 1 to at most {}, found {n}", joint::MAX_SAMPLES);
                return Err(cx.at("controller.tune.samples", msg, v));
            }
            n as usize
        }
        None => DEFAULTS.samples,
    };
    let seed = match &t.seed {
        Some(v) => integer(cx, "controller.tune.seed", 0, v)? as u64,
        None => DEFAULTS.seed,
    };

    Ok(Tuning { omega, zeta, inertia_at, ki_margin, samples, seed })
}

pub(super) fn tuned_gains(
    cx: &Ctx,
    model: &Model,
    t: &raw::RawTune,
    kind: ControllerKind,
    derivative: Derivative,
    actuators: &[ActuatorSpec],
    reference: &ReferenceSettings,
) -> Result<Tuned, InputError> {
    let table = "controller.tune";
    let tuning = tuning_of(cx, model, t)?;
    let steps: Vec<f64> = (0..model.nv()).map(|k| reference.step(k)).collect();
    let (gains, designs) = tune(kind, model, actuators, &tuning, derivative, &steps)
        .map_err(|e| cx.at_table(table, e.to_string(), table))?;
    Ok((gains, designs, Some(tuning)))
}

/// What [`lqr_gains`] gives: gains, designs, tuning, the per-joint LQRs, the coupled one.
type LqrGains = (Vec<Gains>, Vec<Option<Design>>, Option<Tuning>, Vec<JointLqr>, Option<crate::control::CoupledLqr>);

/// The per-joint LQR of `[controller.lqr]`: Q = diag(q_pos, q_vel), R = r (`q = [q_pos,
/// q_vel]` for every joint, or `q_pos`, `q_vel` per joint; r default 1), or Bryson's rule
/// (`max_error` [rad, joint side], optional `max_velocity_error` [rad/s], `max_voltage` [V],
/// default the drive's V_max); without either, the weights from `[controller.tune]`'s ω
/// ([`crate::control::spec::default_lqr_weights`]). J_eff as `[controller.tune]` says (its inertia_at, samples,
/// seed), else the mean over the default sample.
fn lqr_gains(
    cx: &Ctx,
    robot: &Robot,
    c: &raw::RawController,
    reference: &ReferenceSettings,
) -> Result<LqrGains, InputError> {
    let model = robot.model;
    let n = model.nv();
    let table = "controller.lqr";
    let tuning = c.tune.as_ref().map(|t| tuning_of(cx, model, t)).transpose()?;
    let l = c.lqr.as_ref();
    let key = |k: &str| format!("{table}.{k}");
    let get = |f: fn(&raw::RawLqr) -> &Option<Spanned<PerJoint>>| l.and_then(|l| f(l).as_ref());
    let (q, q_pos, q_vel, r) = (l.and_then(|l| l.q.as_ref()), get(|l| &l.q_pos), get(|l| &l.q_vel), get(|l| &l.r));
    let (max_error, max_vel, max_voltage) =
        (get(|l| &l.max_error), get(|l| &l.max_velocity_error), get(|l| &l.max_voltage));
    if let (Some(_), Some(v)) = (q, q_pos.or(q_vel)) {
        let which = if q_pos.is_some() { "q_pos" } else { "q_vel" };
        return Err(cx.at(
            &key(which),
            format!(
                "expected either q = [q_pos, q_vel] (every joint) or q_pos, q_vel (per joint), found both ({which})"
            ),
            v,
        ));
    }
    let diagonal = q.is_some() || q_pos.is_some() || q_vel.is_some();
    if let (true, Some(v)) = (diagonal, max_error) {
        return Err(cx.at(
            &key("max_error"),
            "expected either the weights (q, r) or Bryson's rule (max_error, max_voltage), found both",
            v,
        ));
    }
    if max_error.is_none() {
        for (name, v) in [("max_velocity_error", max_vel), ("max_voltage", max_voltage)] {
            if let Some(v) = v {
                return Err(cx.at(
                    &key(name),
                    format!("{name} is a Bryson's-rule key: expected max_error = … [rad] with it, found none"),
                    v,
                ));
            }
        }
    }
    if let (Some(_), Some(v)) = (max_error, r) {
        return Err(cx.at(&key("r"), "Bryson's rule sets r = 1 / max_voltage²: give max_voltage, not r", v));
    }
    let positive_list = |name: &str, v: &Spanned<PerJoint>, zero_ok: bool| -> Result<Vec<f64>, InputError> {
        let xs = per_joint(cx, &key(name), v, n)?;
        match xs.iter().enumerate().find(|(_, x)| if zero_ok { **x < 0.0 } else { **x <= 0.0 }) {
            Some((k, x)) => Err(cx.at(
                &key(name),
                format!("expected values {} 0, found {x} for joint {}", if zero_ok { "≥" } else { ">" }, k + 1),
                v,
            )),
            None => Ok(xs),
        }
    };
    let weights: Option<Vec<JointWeights>> = if diagonal {
        let (qp, qv) = match q {
            Some(v) => match v.get_ref()[..] {
                [a, b] if a.is_finite() && b.is_finite() && a > 0.0 && b >= 0.0 => (vec![a; n], vec![b; n]),
                [a, b] => {
                    return Err(cx.at(
                        &key("q"),
                        format!("expected q_pos > 0 and q_vel ≥ 0 (finite), found [{a}, {b}]"),
                        v,
                    ))
                }
                _ => {
                    return Err(cx.at(
                        &key("q"),
                        format!(
                            "expected [q_pos, q_vel] (the two diagonal weights of Q, every joint; per joint: q_pos = \
                             …, q_vel = …), found a list of {}",
                            v.get_ref().len()
                        ),
                        v,
                    ))
                }
            },
            None => {
                let qp =
                    match q_pos {
                        Some(v) => positive_list("q_pos", v, false)?,
                        None => return Err(cx.at_table(
                            &key("q_pos"),
                            "expected q_pos = … > 0 with q_vel (without a position weight the position costs nothing)",
                            table,
                        )),
                    };
                let qv = match q_vel {
                    Some(v) => positive_list("q_vel", v, true)?,
                    None => vec![0.0; n],
                };
                (qp, qv)
            }
        };
        let r = match r {
            Some(v) => positive_list("r", v, false)?,
            None => vec![1.0; n],
        };
        Some((0..n).map(|k| JointWeights { q_pos: qp[k], q_vel: qv[k], r: r[k] }).collect())
    } else if let Some(e_v) = max_error {
        let e = positive_list("max_error", e_v, false)?;
        let ev = max_vel.map(|v| positive_list("max_velocity_error", v, false)).transpose()?;
        let vmax = match max_voltage {
            Some(v) => positive_list("max_voltage", v, false)?,
            None => {
                let mut out = Vec::with_capacity(n);
                for (k, a) in robot.actuators.iter().enumerate() {
                    match a.actuator().linear().command_limit {
                        Some(l) => out.push(l),
                        None => {
                            return Err(cx.at_table(
                                &key("max_voltage"),
                                format!(
                                "expected max_voltage = … [V] > 0: joint {} '{}' has no voltage limit to take it from",
                                k + 1,
                                model.joint(k).name
                            ),
                                table,
                            ))
                        }
                    }
                }
                out
            }
        };
        Some(
            (0..n)
                .map(|k| {
                    let gear = robot.actuators[k].actuator().linear().gear_ratio;
                    JointWeights::bryson(gear, e[k], ev.as_ref().map(|v| v[k]), vmax[k])
                })
                .collect(),
        )
    } else if tuning.is_some() {
        None
    } else {
        return Err(cx.at_table(
            table,
            "type = \"lqr\" expected its weights ([controller.lqr] with q = [q_pos, q_vel], r = … or max_error = …, \
             max_voltage = …) or a [controller.tune] table (omega = …) to take them from, found neither",
            if l.is_some() { table } else { "controller" },
        ));
    };
    // J_eff's sample: the tune table's, else the defaults (its ω is not used with weights)
    let design_tuning = tuning.clone().unwrap_or_else(|| Tuning::new(n, f64::NAN, DEFAULTS.zeta));
    let steps: Vec<f64> = (0..n).map(|k| reference.step(k)).collect();
    let (mut gains, mut designs, lqr) = tune_lqr(model, robot.actuators, &design_tuning, weights.as_deref(), &steps)
        .map_err(|e| cx.at_table(table, e.to_string(), if l.is_some() { table } else { "controller" }))?;
    // the multivariable LQR on the coupled model at a pose
    let coupled = l.and_then(|l| l.coupled.as_ref());
    let at_v = l.and_then(|l| l.at.as_ref());
    if let (Some(v), false) = (at_v, coupled.is_some_and(|c| *c.get_ref())) {
        return Err(cx.at(&key("at"), "at is the coupled LQR's design pose: expected coupled = true with it", v));
    }
    let mut lqr_coupled = None;
    if let Some(cv) = coupled.filter(|c| *c.get_ref()) {
        let at = match at_v {
            Some(v) => per_joint(cx, &key("at"), v, n)?,
            None => robot.initial_q.to_vec(),
        };
        let w: Vec<JointWeights> = lqr.iter().map(|l| l.weights).collect();
        let design = crate::control::coupled_lqr(model, robot.actuators, &at, &w)
            .map_err(|e| cx.at(&key("coupled"), format!("{}: {}", e.item, e.message), cv))?;
        // the diagonal of K, motor side, for the summary and the linear checks
        for k in 0..n {
            let gear = robot.actuators[k].actuator().linear().gear_ratio;
            let g = Gains { kp: design.k[(k, k)] / gear, kd: design.k[(k, n + k)] / gear, ki: 0.0 };
            if let Some(Some(d)) = designs.get(k) {
                let mut opts = crate::control::tuning::DesignOptions::new(1.0);
                opts.ki = Some(0.0);
                opts.step = if steps[k] != 0.0 { steps[k] } else { 1.0 };
                designs[k] = crate::control::tuning::analyze(&d.plant, &g, &opts).ok();
            }
            gains[k] = g;
        }
        lqr_coupled = Some(design);
    }
    Ok((gains, designs, tuning, lqr, lqr_coupled))
}
