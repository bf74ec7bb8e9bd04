//! What `model` shows of a model: the JSON object (stable keys) and the table.

use crate::format::json_num as num;
use crate::model::{FrameKind, JointKind, Model};
use serde_json::{json, Value};

/// The model summary as JSON (stable keys).
pub fn json(model: &Model) -> Value {
    let joints: Vec<Value> = model
        .joints()
        .iter()
        .enumerate()
        .map(|(i, j)| {
            json!({
                "index": i,
                "number": i + 1,
                "name": j.name,
                "type": if j.continuous { "continuous" } else { match j.kind {
                    JointKind::Revolute => "revolute",
                    JointKind::Prismatic => "prismatic",
                }},
                "parent": model.parent(i).map(|p| model.joint(p).name.clone()),
                "parent_link": j.parent_link,
                "child_link": j.child_link,
                "axis": [j.axis.x, j.axis.y, j.axis.z],
                "limits": {
                    "lower": num(j.limits.lower),
                    "upper": num(j.limits.upper),
                    "velocity": num(j.limits.velocity),
                    "effort": num(j.limits.effort),
                },
                "damping": j.damping,
                "friction": j.friction,
                "drive": j.drive,
                "note": j.note,
            })
        })
        .collect();
    let links: Vec<Value> = model
        .frames()
        .iter()
        .filter(|f| f.kind == FrameKind::Link)
        .map(|f| json!({"name": f.name, "mass": f.mass, "joint": f.body.map(|b| model.joint(b).name.clone())}))
        .collect();
    let tools: Vec<Value> = model
        .frames()
        .iter()
        .filter(|f| f.kind == FrameKind::Tool)
        .map(|f| json!({"name": f.name, "joint": f.body.map(|b| model.joint(b).name.clone())}))
        .collect();
    let g = model.gravity();
    json!({
        "name": model.name(),
        "dof": model.nv(),
        "nv": model.nv(),
        "base_link": model.base_link(),
        "gravity": [g.x, g.y, g.z],
        "joints": joints,
        "links": links,
        "tools": tools,
        "total_mass": model.total_mass(),
        "moving_mass": model.moving_mass(),
        "has_drives": model.has_drives(),
    })
}

fn fmt_limit(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.4}")
    } else {
        "-".to_string()
    }
}

/// The model summary as a table.
pub fn text(model: &Model) -> String {
    let mut s = String::new();
    let g = model.gravity();
    s += &format!(
        "model {}: {} DoF, total mass {:.4} kg (moving {:.4} kg), gravity ({}, {}, {}) m/s²\n\n",
        model.name(),
        model.nv(),
        model.total_mass(),
        model.moving_mass(),
        g.x,
        g.y,
        g.z
    );
    s += &format!(
        "{:>3}  {:<24} {:<10} {:>10} {:>10} {:>9} {:>9}  {:<20} {:>9}\n",
        "#", "joint", "type", "lower", "upper", "vel", "effort", "child link", "gear N"
    );
    for (i, j) in model.joints().iter().enumerate() {
        let kind = if j.continuous {
            "continuous"
        } else {
            match j.kind {
                JointKind::Revolute => "revolute",
                JointKind::Prismatic => "prismatic",
            }
        };
        s += &format!(
            "{:>3}  {:<24} {:<10} {:>10} {:>10} {:>9} {:>9}  {:<20} {:>9}\n",
            i + 1,
            j.name,
            kind,
            fmt_limit(j.limits.lower),
            fmt_limit(j.limits.upper),
            fmt_limit(j.limits.velocity),
            fmt_limit(j.limits.effort),
            j.child_link,
            j.drive.as_ref().map_or("-".to_string(), |d| format!("{:.3}", d.gear_ratio)),
        );
    }
    if model.nv() == 0 {
        s += "     (no moving joint: every joint is fixed)\n";
    }
    s += &drives_text(model);
    s += "\nlinks:";
    for f in model.frames().iter().filter(|f| f.kind == FrameKind::Link) {
        s += &format!(" {} ({:.4} kg)", f.name, f.mass);
    }
    s += "\n";
    s
}

/// The drives as a table, one row per joint that has one (numbered 1 … n): gear ratio N,
/// rotor inertia J_m, viscous friction B_m, torque constant K_t, back-EMF constant K_b,
/// armature resistance R_a and inductance L_a, voltage limit V_max (`-` where not given);
/// empty when no joint has a drive.
pub fn drives_text(model: &Model) -> String {
    let f = |x: Option<f64>| x.filter(|v| v.is_finite()).map_or("-".to_string(), |v| format!("{v:.4e}"));
    let rows: Vec<String> = model
        .joints()
        .iter()
        .enumerate()
        .filter_map(|(i, j)| {
            let d = j.drive.as_ref()?;
            Some(format!(
                "{:>3}  {:<24} {:>9} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9}\n",
                i + 1,
                j.name,
                format!("{:.3}", d.gear_ratio),
                f(Some(d.rotor_inertia)),
                f(Some(d.viscous_friction)),
                f(d.torque_constant),
                f(d.back_emf),
                f(d.resistance),
                f(d.inductance),
                d.voltage_limit.filter(|v| v.is_finite()).map_or("-".to_string(), |v| format!("{v}")),
            ))
        })
        .collect();
    if rows.is_empty() {
        return String::new();
    }
    let mut s = String::from("\ndrives (motor side):\n");
    s += &format!(
        "{:>3}  {:<24} {:>9} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>9}\n",
        "#", "joint", "gear N", "J_m kg·m²", "B_m N·m·s", "K_t N·m/A", "K_b V·s", "R_a Ω", "L_a H", "V_max V"
    );
    s + &rows.concat()
}
