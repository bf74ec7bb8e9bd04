//! `joints --json` grows linearly in the number of joints (issue 19, bug 5): each joint's
//! `q_min` and `q_max` were whole configurations, so 5000 joints printed 5·10⁷ numbers and
//! took 6.54 GB. Above 64 joints they are now left out (`configurations_omitted: true`;
//! `--configurations` asks for them), and the survey takes d_kk from the O(n) diagonal of
//! the CRBA, never touching the n × n mass matrix.
//!
//! One test in its own binary: the peak resident size of the children is the kernel's
//! `ru_maxrss` of `getrusage(RUSAGE_CHILDREN)`, the largest of any child waited for — so the
//! smaller run goes first, and no other test's child can raise the figure.

#[path = "../../servolab/tests/common/chain.rs"]
mod chain;
mod common;
use common::{children_peak_kb, servolab_bounded, tmpdir, write};
use std::time::Duration;

/// Output bytes and peak RSS [kB] of `joints CHAIN --json --samples 2` on `n` joints.
fn joints(dir: &std::path::Path, n: usize, extra: &[&str]) -> (usize, i64, serde_json::Value) {
    let f = write(dir, &format!("chain{n}.urdf"), &chain::bent_chain_urdf(n));
    let mut args = vec!["joints", &f, "--json", "--samples", "2"];
    args.extend_from_slice(extra);
    let o = servolab_bounded(&args, None, Duration::from_secs(120));
    let j = common::json_of(&o);
    (o.stdout.len(), children_peak_kb(), j)
}

#[cfg(target_os = "linux")]
#[test]
fn joints_json_is_linear_in_the_number_of_joints() {
    let d = tmpdir("joints-memory");
    // small models keep the configurations of the extremes, as before
    let (_, _, j) = joints(&d, 64, &[]);
    assert_eq!(j["configurations_omitted"], false, "{}", j["configurations_omitted"]);
    assert_eq!(j["joints"][0]["q_min"].as_array().map(Vec::len), Some(64));
    let (_, _, j) = joints(&d, 65, &[]);
    assert_eq!(j["configurations_omitted"], true);
    assert!(j["joints"][0].get("q_min").is_none() && j["joints"][64].get("q_max").is_none());
    assert!(j["joints"][64]["max"].as_f64().is_some_and(|x| x > 0.0), "{}", j["joints"][64]);
    let (_, _, j) = joints(&d, 65, &["--configurations"]);
    assert_eq!(j["configurations_omitted"], false);
    assert_eq!(j["joints"][64]["q_max"].as_array().map(Vec::len), Some(65));

    let (small_bytes, small_kb, _) = joints(&d, 2500, &[]);
    let (large_bytes, large_kb, j) = joints(&d, 5000, &[]);
    assert_eq!(j["joints"].as_array().map(Vec::len), Some(5000));
    eprintln!("joints --json: 2500 joints {small_bytes} B, peak {small_kb} kB; 5000 joints {large_bytes} B, peak {large_kb} kB");
    // twice the joints: about twice the output (the names and numbers grow by a digit)
    let bytes = large_bytes as f64 / small_bytes as f64;
    assert!((1.9..2.2).contains(&bytes), "output grew {bytes}× for 2× the joints");
    // and at most 2.5× the peak (n²: 4×); main took 6.54 GB on 5000 joints
    assert!((large_kb as f64) < 2.5 * small_kb as f64, "peak RSS grew from {small_kb} kB to {large_kb} kB");
    assert!(large_kb < 200_000, "peak RSS {large_kb} kB on 5000 joints");
}
