//! `servolab ik MODEL --target X,Y,Z[,ROLL,PITCH,YAW] [--frame NAME] [--seed Q1,Q2,…] [--json]`

use crate::args::load_model;
use crate::args::parse_list;
use crate::output::print;
use crate::RunFailed;
use anyhow::{bail, Result};
use servolab::ik::{explain_miss, solve_ik, IkOptions, IkTarget};
use servolab::spatial::{rot_rpy, Vec3};
use servolab::Data;

/// `servolab ik`
#[derive(clap::Args)]
pub struct Args {
    /// A .urdf file, a DH table .toml file, or builtin:NAME.
    pub model: String,
    #[command(flatten)]
    pub check: crate::args::InertiaArg,
    /// Target in the base frame: X,Y,Z [m] for a position, or X,Y,Z,ROLL,PITCH,YAW [rad]
    /// for a pose (URDF's R = Rz(yaw)·Ry(pitch)·Rx(roll)).
    #[arg(long, allow_hyphen_values = true)]
    pub target: String,
    /// The frame to place (default: the last link or tool of the chain).
    #[arg(long)]
    pub frame: Option<String>,
    /// Start configuration, one value per joint (default: 0, moved into the limits).
    #[arg(long, allow_hyphen_values = true)]
    pub seed: Option<String>,
    /// Print {"q", "reached", "position_error", "orientation_error", "iterations", "frame"},
    /// and "diagnosis" (why, in one line) when the target is not reached.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: Args) -> Result<()> {
    let model = load_model(&a.model, None, None, a.check)?;
    let t = parse_list(&a.target).map_err(|m| anyhow::anyhow!("--target: {m}"))?;
    let target = match t.len() {
        3 => IkTarget::position(Vec3::new(t[0], t[1], t[2])),
        6 => IkTarget { position: Vec3::new(t[0], t[1], t[2]), orientation: Some(rot_rpy(t[3], t[4], t[5])) },
        n => bail!("--target: expected X,Y,Z or X,Y,Z,ROLL,PITCH,YAW, found {n} numbers"),
    };
    let frame = match &a.frame {
        Some(name) => match model.frame_index(name) {
            Some(f) => f,
            None => {
                let names: Vec<&str> = model.frames().iter().map(|f| f.name.as_str()).collect();
                bail!("--frame: no frame '{name}' in {}; the frames are: {}", a.model, names.join(", "))
            }
        },
        None => model.default_tool_frame(),
    };
    let seed = match &a.seed {
        Some(s) => parse_list(s).map_err(|m| anyhow::anyhow!("--seed: {m}"))?,
        None => model.joints().iter().map(|j| 0.0f64.clamp(j.limits.lower, j.limits.upper)).collect(),
    };
    let mut data = Data::new(&model);
    let opts = IkOptions::default();
    let sol = solve_ik(&model, &mut data, frame, &target, &seed, &opts)?;
    let diagnosis = if sol.reached {
        None
    } else {
        Some(explain_miss(&model, &mut data, frame, &target, &sol, &opts)?.to_string())
    };
    if a.json {
        let mut v = serde_json::json!({
            "q": sol.q,
            "reached": sol.reached,
            "position_error": sol.position_error,
            "orientation_error": sol.orientation_error,
            "iterations": sol.iterations,
            "frame": model.frames()[frame].name,
        });
        if let Some(d) = &diagnosis {
            v["diagnosis"] = serde_json::Value::from(d.as_str());
        }
        print(&format!("{v}\n"));
    } else {
        let q: Vec<String> = sol.q.iter().map(|x| format!("{x:.6}")).collect();
        print(&format!(
            "frame {}: {} — position error {:.3e} m, orientation error {:.3e} rad, {} iterations\nq = [{}]\n",
            model.frames()[frame].name,
            if sol.reached { "reached" } else { "NOT reached" },
            sol.position_error,
            sol.orientation_error,
            sol.iterations,
            q.join(", ")
        ));
    }
    match diagnosis {
        Some(d) => Err(RunFailed(format!("target not reached: {d}")).into()),
        None => Ok(()),
    }
}
