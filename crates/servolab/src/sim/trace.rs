//! [`Trace`]: the recorded time series of a run, columnar (one vector per signal and joint).

use std::io::Write;

/// What a run recorded, sampled at the record rate. Signals are `[joint][sample]`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Trace {
    /// Joint names, model order.
    pub joint_names: Vec<String>,
    /// Sample times [s].
    pub time: Vec<f64>,
    /// Joint positions q [rad or m].
    pub q: Vec<Vec<f64>>,
    /// Joint velocities q̇ [rad/s or m/s].
    pub qd: Vec<Vec<f64>>,
    /// Reference q_d [rad or m].
    pub reference: Vec<Vec<f64>>,
    /// Error q_d − q [rad or m] (joint side).
    pub error: Vec<Vec<f64>>,
    /// Actuator command after saturation [V for DC motors, N·m for torque sources].
    pub command: Vec<Vec<f64>>,
    /// Armature current [A] (NaN for torque sources).
    pub current: Vec<Vec<f64>>,
    /// Actuator torque on the joint [N·m].
    pub torque: Vec<Vec<f64>>,
    /// The disturbance d_k the independent-joint model lumps, joint side [N·m]: coupling
    /// Σ_{j≠k} d_kj q̈_j + velocity and gravity (C q̇ + g)_k at the plant's q̈, plus the
    /// `[disturbance]` load (docs/theory.md §3); its largest |·| is
    /// [`RunOutput::max_disturbance`](crate::sim::RunOutput::max_disturbance). Not in the CSV.
    pub disturbance: Vec<Vec<f64>>,
    /// Unit of each joint's command ("V" or "N·m").
    pub command_unit: Vec<String>,
    /// Each joint's command limit, if any.
    pub command_limit: Vec<Option<f64>>,
}

impl Trace {
    /// An empty trace for `joint_names`, with room for `capacity` samples.
    pub fn new(joint_names: Vec<String>, capacity: usize) -> Self {
        let n = joint_names.len();
        let v = || vec![Vec::with_capacity(capacity); n];
        Self {
            joint_names,
            time: Vec::with_capacity(capacity),
            q: v(),
            qd: v(),
            reference: v(),
            error: v(),
            command: v(),
            current: v(),
            torque: v(),
            disturbance: v(),
            command_unit: vec![String::new(); n],
            command_limit: vec![None; n],
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// Whether nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }

    /// Number of joints.
    pub fn joints(&self) -> usize {
        self.joint_names.len()
    }

    /// The CSV header: `time`, then per joint `q_NAME, qd_NAME, ref_NAME, error_NAME,
    /// voltage_NAME, current_NAME, torque_NAME` (units in the README: s, rad, rad/s, V or N·m,
    /// A, N·m).
    pub fn csv_header(&self) -> String {
        let mut h = String::from("time");
        for name in &self.joint_names {
            for sig in ["q", "qd", "ref", "error", "voltage", "current", "torque"] {
                h.push(',');
                h.push_str(sig);
                h.push('_');
                h.push_str(&csv_name(name));
            }
        }
        h
    }

    /// The trace's columns in the CSV's order, each named as in [`Trace::csv_header`]:
    /// `("time", t)`, then per joint `("q_NAME", q)`, `("qd_NAME", q̇)`, … .
    pub fn columns(&self) -> Vec<(String, &[f64])> {
        let mut cols = vec![("time".to_string(), self.time.as_slice())];
        for (j, name) in self.joint_names.iter().enumerate() {
            let signals = [&self.q, &self.qd, &self.reference, &self.error, &self.command, &self.current, &self.torque];
            for (sig, values) in ["q", "qd", "ref", "error", "voltage", "current", "torque"].iter().zip(signals) {
                cols.push((format!("{sig}_{}", csv_name(name)), values[j].as_slice()));
            }
        }
        cols
    }

    /// The trace as CSV bytes ([`Trace::write_csv`] into memory).
    pub fn to_csv(&self) -> Vec<u8> {
        let mut out = Vec::new();
        // io::Write on a Vec never fails
        let _ = self.write_csv(&mut out);
        out
    }

    /// Writes the trace as CSV (header line, then one row per sample; `NaN` where a signal
    /// does not exist, e.g. the current of a torque source).
    pub fn write_csv(&self, w: &mut impl Write) -> std::io::Result<()> {
        writeln!(w, "{}", self.csv_header())?;
        for i in 0..self.len() {
            write!(w, "{}", self.time[i])?;
            for j in 0..self.joints() {
                for sig in [&self.q, &self.qd, &self.reference, &self.error, &self.command, &self.current, &self.torque]
                {
                    write!(w, ",{}", sig[j][i])?;
                }
            }
            writeln!(w)?;
        }
        Ok(())
    }
}

/// A joint name usable in a CSV header (commas, quotes and spaces become `_`).
fn csv_name(name: &str) -> String {
    name.chars().map(|c| if c == ',' || c == '"' || c.is_whitespace() { '_' } else { c }).collect()
}
