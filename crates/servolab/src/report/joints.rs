//! The independent-joint model of every joint ([`crate::joint::Survey`]) as a table and as one
//! JSON value (`servolab joints`).

use crate::joint::Survey;
use serde_json::{json, Value};

/// The survey as one JSON object: `model`, `samples`, `seed` and per joint its
/// [`InertiaStats`](crate::joint::InertiaStats) with `number`, the rotor shares, `variation`,
/// `b_eff`, `k` and `voltage_limit` (null without a DC motor).
pub fn json(survey: &Survey) -> Value {
    let rows: Vec<Value> = survey
        .stats
        .iter()
        .zip(&survey.motors)
        .map(|(s, m)| {
            let mut v = serde_json::to_value(s).expect("serializable");
            let o = v.as_object_mut().expect("object");
            o.insert("number".into(), json!(s.joint + 1));
            o.insert("rotor_share".into(), json!(s.rotor_share()));
            o.insert("rotor_share_min".into(), json!(s.rotor_share_min()));
            o.insert("rotor_share_max".into(), json!(s.rotor_share_max()));
            o.insert("variation".into(), json!(s.variation()));
            o.insert("b_eff".into(), json!(m.as_ref().map(|m| m.effective_damping())));
            o.insert("k".into(), json!(m.as_ref().map(|m| m.voltage_gain())));
            o.insert("voltage_limit".into(), json!(m.as_ref().and_then(|m| m.voltage_limit)));
            v
        })
        .collect();
    json!({"model": survey.model, "samples": survey.samples, "seed": survey.seed, "joints": rows})
}

/// The survey as a table, one row per joint: N, J_m, d_kk and J_eff min … max, their ratio,
/// the rotor share, B_eff, K and the largest gravity torque.
pub fn text(survey: &Survey) -> String {
    let mut s = format!(
        "{}: independent-joint model over {} sampled configurations (seed {}); J_eff = J_m + d_kk/N² (motor side)\n\n",
        survey.model, survey.samples, survey.seed
    );
    s += &format!(
        "{:>2}  {:<12} {:>9} {:>10} {:>22} {:>22} {:>7} {:>14} {:>10} {:>10} {:>9}\n",
        "#", "joint", "N", "J_m", "d_kk min … max", "J_eff min … max", "×", "rotor share", "B_eff", "K", "|g|max"
    );
    for (st, m) in survey.stats.iter().zip(&survey.motors) {
        s += &format!(
            "{:>2}  {:<12} {:>9.3} {:>10.3e} {:>10.3e} … {:<9.3e} {:>10.3e} … {:<9.3e} {:>7.3} {:>5.1} … {:<5.1}% {:>10} {:>10} {:>9.3}\n",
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
        );
    }
    s += "\n× = J_eff max / min. The link's part d_kk/N² shrinks as 1/N²: with a high reduction the rotor \
          dominates J_eff and the joint's inertia barely changes with the pose.\n";
    s
}
