//! Issue 14's plots and tables at the command line: `tune --plot DIR`, `model`'s numbering
//! and drive constants.

mod common;
use common::{json_of, servolab, tmpdir};

/// `tune --plot DIR` writes the Bode diagram, the root locus and the predicted steps, each as
/// SVG and PNG (a PNG starts with its 8-byte signature, the SVG with its root element).
#[test]
fn tune_plot_writes_bode_root_locus_and_step() {
    let dir = tmpdir("tune-plot");
    let d = dir.join("plots");
    let out = servolab(&[
        "tune",
        "--inertia",
        "1",
        "--damping",
        "1",
        "--gain",
        "1",
        "--omega",
        "10",
        "--zeta",
        "0.7",
        "--plot",
        d.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    for stem in ["bode_gain", "bode_phase", "root_locus", "step"] {
        let png = std::fs::read(d.join(format!("{stem}.png"))).unwrap();
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{stem}.png");
        let svg = std::fs::read_to_string(d.join(format!("{stem}.svg"))).unwrap();
        assert!(svg.contains("<svg"), "{stem}.svg");
    }
    // the root locus marks the Routh bound: K_i,max = (B + K K_d) K_p / J with K_p = ω² J/K = 100,
    // K_d = (2ζω J − B)/K = 13 → 14 · 100 = 1400 (docs/theory.md §5)
    let svg = std::fs::read_to_string(d.join("root_locus.svg")).unwrap();
    assert!(svg.contains("Routh bound K<tspan baseline-shift=\"sub\" font-size=\"70%\">i</tspan> = 1400"), "{svg}");
}

/// `model` numbers joints 1 … n like every other command, prints each drive's constants, and
/// its JSON keeps `index` (0-based) beside `number`.
#[test]
fn model_numbers_joints_from_one_and_prints_the_drives() {
    let out = servolab(&["model", "builtin:puma560"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let rows: Vec<&str> = text.lines().filter(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit())).collect();
    assert!(rows[0].trim_start().starts_with("1  joint1"), "{text}");
    assert!(!text.lines().any(|l| l.trim_start().starts_with("0  joint1")), "{text}");
    // Corke's Puma 560 drives (rtb's puma560 model): joint 2 K_t = 0.228 N·m/A, R_a = 2.1 Ω, J_m = 2e-4 kg·m²
    assert!(text.contains("drives (motor side):"), "{text}");
    let j2 = text.lines().filter(|l| l.trim_start().starts_with("2  joint2")).nth(1).expect("drive row of joint 2");
    for v in ["2.0000e-4", "2.2800e-1", "2.1000e0", "40"] {
        assert!(j2.contains(v), "{j2}");
    }
    let j = json_of(&servolab(&["model", "builtin:puma560", "--json"]));
    assert_eq!(j["joints"][0]["index"], 0);
    assert_eq!(j["joints"][0]["number"], 1);
}

/// `tune --json` gives the design's poles and ζ across J_eff's range: with K_p, K_d fixed,
/// Ω = J s² + (B + K K_d) s + K K_p has ζ = (B + K K_d) / (2 √(J K K_p)) ∝ 1/√J, so
/// ζ(J) = ζ_design √(J_design / J); at the mean (the J designed for) the poles are the design's.
#[test]
fn tune_json_gives_poles_and_zeta_across_the_j_eff_range() {
    let j =
        json_of(&servolab(&["tune", "builtin:puma560", "--joint", "2", "--omega", "30", "--zeta", "0.7", "--json"]));
    let r = j["inertia_range"].as_array().expect("inertia_range");
    assert_eq!(r.iter().map(|x| x["at"].as_str().unwrap()).collect::<Vec<_>>(), ["min", "mean", "max"]);
    let jm = r[1]["j_eff"].as_f64().unwrap();
    for x in r {
        let z = x["pd"]["zeta_min"].as_f64().unwrap();
        let want = 0.7 * (jm / x["j_eff"].as_f64().unwrap()).sqrt();
        assert!((z - want).abs() < 1e-9, "{}: ζ {z}, want {want}", x["at"]);
    }
    // the range's mean J (the mean of J_m + d_kk/N²) is the design's (J_m + the mean d_kk/N²)
    // to rounding, and so are the poles
    let (pr, pd) = (r[1]["pd"]["poles"].as_array().unwrap(), j["poles"].as_array().unwrap());
    assert_eq!(pr.len(), pd.len());
    for (a, b) in pr.iter().zip(pd) {
        for i in 0..2 {
            let (a, b) = (a[i].as_f64().unwrap(), b[i].as_f64().unwrap());
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "pole {a} vs the design's {b}");
        }
    }
}
