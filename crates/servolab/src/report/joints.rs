//! The independent-joint model of every joint ([`crate::joint::Survey`]) as a table and as one
//! JSON value (`servolab joints`).

use crate::joint::Survey;
use serde_json::{json, Value};

/// The survey as one JSON object: `model`, `samples`, `seed` and per joint its
/// [`InertiaStats`](crate::joint::InertiaStats) with `number`, the rotor shares, `variation`,
/// `b_eff`, `k`, `voltage_limit` and `holding_voltage`, r·|g|max/K, the command that holds
/// the largest sampled gravity torque at rest (null without a DC motor).
/// `configurations_omitted`: true when the survey holds no configurations of the extremes
/// ([`crate::joint::survey_with`]); the rows then have no `q_min` and `q_max` (each is a whole
/// configuration, so with them the JSON grows as n²).
pub fn json(survey: &Survey) -> Value {
    let omitted = survey.stats.iter().any(|s| s.q_min.is_empty());
    let rows: Vec<Value> = survey
        .stats
        .iter()
        .zip(&survey.motors)
        .map(|(s, m)| {
            let mut v = serde_json::to_value(s).expect("serializable");
            let o = v.as_object_mut().expect("object");
            if omitted {
                o.remove("q_min");
                o.remove("q_max");
            }
            o.insert("number".into(), json!(s.joint + 1));
            o.insert("rotor_share".into(), json!(s.rotor_share()));
            o.insert("rotor_share_min".into(), json!(s.rotor_share_min()));
            o.insert("rotor_share_max".into(), json!(s.rotor_share_max()));
            o.insert("variation".into(), json!(s.variation()));
            o.insert("b_eff".into(), json!(m.as_ref().map(|m| m.effective_damping())));
            o.insert("k".into(), json!(m.as_ref().map(|m| m.voltage_gain())));
            o.insert("voltage_limit".into(), json!(m.as_ref().and_then(|m| m.voltage_limit)));
            o.insert("holding_voltage".into(), json!(m.as_ref().map(|m| holding(s, m))));
            v
        })
        .collect();
    json!({
        "model": survey.model,
        "samples": survey.samples,
        "seed": survey.seed,
        "configurations_omitted": omitted,
        "joints": rows
    })
}

/// r·|g|max / K [V]: the voltage that holds the joint's largest sampled gravity torque.
fn holding(s: &crate::joint::InertiaStats, m: &crate::actuator::DcMotor) -> f64 {
    (s.gravity_max / s.gear_ratio).abs() / m.voltage_gain()
}

/// The survey as a table, one row per joint: N, J_m, d_kk and J_eff min … max, their ratio,
/// the rotor share, B_eff, K, the largest gravity torque and the voltage that holds it,
/// r·|g|max/K (marked `!` past the drive's V_max, with a warning line below).
pub fn text(survey: &Survey) -> String {
    let mut s = format!(
        "{}: independent-joint model over {} sampled configurations (seed {}); J_eff = J_m + d_kk/N² (motor side)\n\n",
        survey.model, survey.samples, survey.seed
    );
    s += &format!(
        "{:>2}  {:<12} {:>9} {:>10} {:>22} {:>22} {:>7} {:>14} {:>10} {:>10} {:>9} {:>10}\n",
        "#",
        "joint",
        "N",
        "J_m",
        "d_kk min … max",
        "J_eff min … max",
        "×",
        "rotor share",
        "B_eff",
        "K",
        "|g|max",
        "hold [V]"
    );
    let mut warnings = String::new();
    for (st, m) in survey.stats.iter().zip(&survey.motors) {
        s += &format!(
            "{:>2}  {:<12} {:>9.3} {:>10.3e} {:>10.3e} … {:<9.3e} {:>10.3e} … {:<9.3e} {:>7.3} {:>5.1} … {:<5.1}% {:>10} {:>10} {:>9.3} {:>10}\n",
            st.joint + 1,
            st.name,
            st.gear_ratio,
            st.rotor_inertia,
            st.link_min,
            st.link_max,
            st.min,
            st.max,
            st.variation(),
            100.0 * st.rotor_share_min(),
            100.0 * st.rotor_share_max(),
            m.as_ref().map_or("-".into(), |m| format!("{:.3e}", m.effective_damping())),
            m.as_ref().map_or("-".into(), |m| format!("{:.3e}", m.voltage_gain())),
            st.gravity_max,
            m.as_ref().map_or("-".into(), |m| {
                let v = holding(st, m);
                let past = m.voltage_limit.is_some_and(|l| v > l * (1.0 + crate::control::tuning::LIMIT_TOLERANCE));
                format!("{v:.3}{}", if past { "!" } else { "" })
            }),
        );
        if let Some(m) = m {
            let v = holding(st, m);
            if let Some(l) = m.voltage_limit.filter(|&l| v > l * (1.0 + crate::control::tuning::LIMIT_TOLERANCE)) {
                warnings += &format!(
                    "warning: joint {} '{}': holding: r·|g|max/K = {v:.4} V exceeds V_max = {l} V: the drive cannot \
                     hold the arm at rest\n",
                    st.joint + 1,
                    st.name
                );
            }
        }
    }
    s += "\n× = J_eff max / min. The link's part d_kk/N² shrinks as 1/N²: with a high reduction the rotor \
          dominates J_eff and the joint's inertia barely changes with the pose. hold = r·|g|max/K, the voltage \
          that holds the largest gravity torque at rest.\n";
    s += &warnings;
    s
}
