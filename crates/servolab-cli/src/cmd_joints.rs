//! `servolab joints`: the independent-joint model of every joint over the workspace.

use crate::args::{load_model, samples};
use crate::output::print;
use anyhow::Result;
use serde_json::{json, Value};
use servolab::joint;
use servolab::Data;
use std::path::PathBuf;

/// `servolab joints`
#[derive(clap::Args)]
pub struct Args {
    /// A .urdf file, a DH table .toml file, or builtin:NAME.
    pub model: String,
    #[command(flatten)]
    pub check: crate::args::InertiaArg,
    /// Workspace samples (1 … 1000000).
    #[arg(long, default_value_t = 1000, allow_hyphen_values = true)]
    pub samples: usize,
    /// Seed of the sampling.
    #[arg(long, default_value_t = 1, allow_hyphen_values = true)]
    pub seed: u64,
    /// A drives file for the model's joints.
    #[arg(long)]
    pub drives: Option<PathBuf>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> Result<()> {
    print(&report(&a)?);
    Ok(())
}

/// The `joints` table (or JSON when `a.json`).
pub fn report(a: &Args) -> Result<String> {
    samples(a.samples)?;
    let model = load_model(&a.model, None, a.drives.as_deref(), a.check)?;
    let mut data = Data::new(&model);
    let stats = joint::inertia_stats(&model, &mut data, a.samples, a.seed);
    let motors: Vec<_> = (0..model.nv()).map(|k| joint::dc_motor(&model, k).ok()).collect();
    if a.json {
        let rows: Vec<Value> = stats
            .iter()
            .zip(&motors)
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
        let v = json!({"model": model.name(), "samples": a.samples, "seed": a.seed, "joints": rows});
        return Ok(format!("{}\n", serde_json::to_string_pretty(&v)?));
    }
    let mut s = format!(
        "{}: independent-joint model over {} sampled configurations (seed {}); J_eff = J_m + d_kk/N² (motor side)\n\n",
        model.name(),
        a.samples,
        a.seed
    );
    s += &format!(
        "{:>2}  {:<12} {:>9} {:>10} {:>22} {:>22} {:>7} {:>14} {:>10} {:>10} {:>9}\n",
        "#", "joint", "N", "J_m", "d_kk min … max", "J_eff min … max", "×", "rotor share", "B_eff", "K", "|g|max"
    );
    for (st, m) in stats.iter().zip(&motors) {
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
    Ok(s)
}
