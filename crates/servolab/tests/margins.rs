//! `servolab::analysis::margins`: gain and phase margins of open loops, against python-control
//! 0.10.2's `stability_margins`, against closed forms, and against identities that need no
//! reference: |L(jω_c)| = 1 at every gain crossover, ∠L = −180° at every phase crossover, and
//! a closed-loop pole at ±jω_pc once the loop gain is scaled by GM.
//!
//! Sources: `tests/data/analysis/margins.jsonl` holds python-control 0.10.2's own outputs, made
//! by `tools/reference/gen_margins.py` (see tools/reference/README.md); the textbook case
//! K/(s(s+1)(s+2)) (GM = 6/K at ω = √2, the Routh bound K < 6 of s³ + 3s² + 2s + K; e.g. Ogata,
//! Modern Control Engineering, 5th ed., Routh's stability criterion and the gain-margin
//! discussion of Bode diagrams); MATLAB's `margin` reference page (tf(1,[1 2 1 0]): 6.02 dB,
//! 21.4°); the PID Routh bound of docs/theory.md §5.

#[path = "common/reference.rs"]
mod reference;
use proptest::prelude::*;
use reference::{raw, raw_f64, tf};
use servolab::analysis::*;
use servolab::rng::SplitMix64;

const DATA: &str = include_str!("data/analysis/margins.jsonl");

fn at(l: &TransferFunction, w: f64) -> Complex {
    l.eval(Complex::new(0.0, w))
}

/// A flat array of numbers or nulls.
fn raw_vec(line: &str, key: &str) -> Vec<Option<f64>> {
    raw(line, key)
        .trim_start_matches('[')
        .trim_end_matches(']')
        .split(',')
        .map(|x| x.trim())
        .filter(|x| !x.is_empty())
        .map(|x| (x != "null").then(|| x.parse().unwrap()))
        .collect()
}

fn raw_str<'a>(line: &'a str, key: &str) -> &'a str {
    raw(line, key).trim_matches('"')
}

struct Reference {
    family: String,
    name: String,
    line: String,
    l: TransferFunction,
    gm: Option<f64>,
    pm: Option<f64>,
    wpc: Option<f64>,
    wgc: Option<f64>,
    all_gm: Vec<Option<f64>>,
    all_wpc: Vec<f64>,
    all_wgc: Vec<f64>,
}

fn references() -> Vec<Reference> {
    DATA.lines()
        .skip(1)
        .map(|line| {
            let num: Vec<f64> = raw_vec(line, "num").into_iter().map(Option::unwrap).collect();
            let den: Vec<f64> = raw_vec(line, "den").into_iter().map(Option::unwrap).collect();
            Reference {
                family: raw_str(line, "family").to_string(),
                name: raw_str(line, "name").to_string(),
                line: line.to_string(),
                l: tf(&num, &den),
                gm: raw_f64(line, "gm"),
                pm: raw_f64(line, "pm"),
                wpc: raw_f64(line, "wpc"),
                wgc: raw_f64(line, "wgc"),
                all_gm: raw_vec(line, "all_gm"),
                all_wpc: raw_vec(line, "all_wpc").into_iter().map(Option::unwrap).collect(),
                all_wgc: raw_vec(line, "all_wgc").into_iter().map(Option::unwrap).collect(),
            }
        })
        .collect()
}

fn param(r: &Reference, key: &str) -> f64 {
    let params = raw(&r.line, "params");
    raw_f64(params, key).unwrap()
}

/// |a − b| / max(|b|, floor).
fn rel(a: f64, b: f64, floor: f64) -> f64 {
    (a - b).abs() / b.abs().max(floor)
}

/// Worst relative difference of two optional values; `None` if exactly one is `None`.
fn rel_opt(got: Option<f64>, want: Option<f64>, floor: f64) -> Option<f64> {
    match (got, want) {
        (Some(g), Some(w)) => Some(rel(g, w, floor)),
        (None, None) => Some(0.0),
        _ => None,
    }
}

/// Each of `want` matched by the nearest of `got` (and the counts equal); the worst relative gap.
fn match_sets(got: &[f64], want: &[f64]) -> Option<f64> {
    if got.len() != want.len() {
        return None;
    }
    let mut worst: f64 = 0.0;
    for &w in want {
        let d = got.iter().map(|&g| rel(g, w, 1e-300)).fold(f64::INFINITY, f64::min);
        worst = worst.max(d);
    }
    Some(worst)
}

#[test]
fn reference_data_covers_the_families() {
    let refs = references();
    let count = |f: &str| refs.iter().filter(|r| r.family == f).count();
    assert!(refs.len() >= 300, "{} systems", refs.len());
    assert!(count("pd") >= 40 && count("pid") >= 60 && count("plain") >= 20 && count("generic") >= 100);
    assert!(refs.iter().filter(|r| r.gm.is_some()).count() >= 100);
    assert!(refs.iter().filter(|r| r.all_wpc.len() > 1 || r.all_wgc.len() > 1).count() >= 20);
}

/// gm, pm, wpc, wgc and "infinite" agree with python-control on every reference loop to 1e-6
/// relative (phase margins within 1e-6·max(|PM|, 1°)); so do the sets of all crossings.
#[test]
fn matches_python_control() {
    let refs = references();
    let (mut worst_gm, mut worst_pm, mut worst_wpc, mut worst_wgc, mut worst_all) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut failures = Vec::new();
    for r in &refs {
        let m = margins(&r.l);
        let checks = [
            ("gm", rel_opt(m.gain_margin, r.gm, 1e-300), &mut worst_gm),
            ("pm", rel_opt(m.phase_margin, r.pm, 1.0), &mut worst_pm),
            ("wpc", rel_opt(m.phase_crossover, r.wpc, 1e-300), &mut worst_wpc),
            ("wgc", rel_opt(m.gain_crossover, r.wgc, 1e-300), &mut worst_wgc),
        ];
        for (what, d, worst) in checks {
            match d {
                Some(d) if d <= 1e-6 => *worst = worst.max(d),
                _ => failures.push(format!("{} {what}: got {m:?}\n  want {}", r.name, r.line)),
            }
        }
        // python-control also lists phase crossings with L(jω) = 0 (GM = inf); servolab does not
        let want_wpc: Vec<f64> =
            r.all_wpc.iter().zip(&r.all_gm).filter(|(_, g)| g.is_some()).map(|(&w, _)| w).collect();
        for (what, got, want) in
            [("all_wpc", &m.all_phase_crossovers, &want_wpc), ("all_wgc", &m.all_gain_crossovers, &r.all_wgc)]
        {
            match match_sets(got, want) {
                Some(d) if d <= 1e-6 => worst_all = worst_all.max(d),
                _ => failures.push(format!("{} {what}: got {got:?}, want {want:?}", r.name)),
            }
        }
        if let (Some(g), Some(db)) = (m.gain_margin, m.gain_margin_db) {
            assert!((db - 20.0 * g.log10()).abs() <= 1e-12 * db.abs().max(1.0));
        }
    }
    eprintln!(
        "{} loops: worst relative gm {worst_gm:.1e}, pm {worst_pm:.1e}, wpc {worst_wpc:.1e}, wgc {worst_wgc:.1e}, \
         all crossings {worst_all:.1e}",
        refs.len()
    );
    assert!(failures.is_empty(), "{} mismatches:\n{}", failures.len(), failures.join("\n"));
}

/// The identities behind the numbers, on every reference loop: |L(jω)| = 1 at every gain
/// crossover (1e-10), L(jω) on the negative real axis at every phase crossover (∠L = −180°
/// to 1e-10 rad), GM = 1/|L(jω_pc)|, PM = 180° + ∠L(jω_c), and the reported margins are the
/// ones closest to 0 dB / 0°.
#[test]
fn crossover_identities() {
    for r in references() {
        check_identities(&r.l, &r.name);
    }
}

fn check_identities(l: &TransferFunction, name: &str) {
    let m = margins(l);
    for &w in &m.all_gain_crossovers {
        assert!(w > 0.0, "{name}: gain crossover {w}");
        let g = at(l, w);
        assert!((g.norm() - 1.0).abs() <= 1e-10, "{name}: |L(j{w})| = {}", g.norm());
    }
    for &w in &m.all_phase_crossovers {
        let g = at(l, w);
        assert!(g.re < 0.0, "{name}: L(j{w}) = {g}");
        assert!((g.im / g.re).atan().abs() <= 1e-10, "{name}: angle L(j{w}) = {}°", g.arg().to_degrees());
    }
    for pair in m.all_gain_crossovers.windows(2).chain(m.all_phase_crossovers.windows(2)) {
        assert!(pair[0] < pair[1], "{name}: not ascending {pair:?}");
    }
    match (m.gain_margin, m.phase_crossover) {
        (Some(gm), Some(w)) => {
            // 1e-9: at a lightly damped zero pair L(jω_pc) is small and its evaluation ill-conditioned
            assert!((gm * at(l, w).norm() - 1.0).abs() <= 1e-9, "{name}: {m:?}");
            let best =
                m.all_phase_crossovers.iter().map(|&w| (1.0 / at(l, w).norm()).ln().abs()).fold(f64::MAX, f64::min);
            assert!(gm.ln().abs() <= best * (1.0 + 1e-9) + 1e-12, "{name}: GM {gm} is not the closest to 1");
        }
        (None, None) => assert!(m.all_phase_crossovers.is_empty() && m.gain_margin_db.is_none(), "{name}"),
        _ => panic!("{name}: {m:?}"),
    }
    match (m.phase_margin, m.gain_crossover) {
        (Some(pm), Some(w)) => {
            assert!((-180.0..=180.0).contains(&pm), "{name}: PM {pm}");
            let g = at(l, w);
            let d = (pm - 180.0 - g.arg().to_degrees()).rem_euclid(360.0);
            assert!(d.min(360.0 - d) <= 1e-9, "{name}: PM {pm} vs angle {}", g.arg().to_degrees());
            for &v in &m.all_gain_crossovers {
                let p = at(l, v).arg().to_degrees().rem_euclid(360.0) - 180.0;
                assert!(pm.abs() <= p.abs() + 1e-9, "{name}: PM {pm} but {p} at {v}");
            }
        }
        (None, None) => assert!(m.all_gain_crossovers.is_empty(), "{name}"),
        _ => panic!("{name}: {m:?}"),
    }
}

/// Scaling the loop by GM puts a closed-loop pole on the imaginary axis at ±jω_pc: den + GM·num
/// has a root pair there (a root at 0 for ω_pc = 0), on every reference loop with a finite GM.
#[test]
fn gain_margin_puts_a_closed_loop_pole_at_the_phase_crossover() {
    let mut n = 0;
    let mut worst: f64 = 0.0;
    for r in references() {
        let m = margins(&r.l);
        let (Some(gm), Some(w)) = (m.gain_margin, m.phase_crossover) else { continue };
        let char_poly = r.l.den.add(&r.l.num.scale(gm));
        if w == 0.0 {
            // a real closed-loop pole at the origin: den(0) + GM num(0) = 0
            let size = r.l.den.eval_real(0.0).abs() + gm * r.l.num.eval_real(0.0).abs();
            assert!(char_poly.eval_real(0.0).abs() <= 1e-14 * size, "{}", r.name);
            n += 1;
            continue;
        }
        let roots = char_poly.roots();
        let target = Complex::new(0.0, w);
        for t in [target, target.conj()] {
            let d = roots.iter().map(|z| (z - t).norm()).fold(f64::INFINITY, f64::min);
            worst = worst.max(d / w);
            assert!(d <= 1e-6 * w, "{}: nearest root of den + GM num to {t} is {d} away ({roots:?})", r.name);
        }
        n += 1;
    }
    eprintln!("{n} loops with finite GM: closed-loop pole at ±jω_pc to {worst:.1e} relative");
    assert!(n >= 100);
}

/// docs/theory.md §5, derivative on the error: den + g·num = J s³ + (B + gKKd) s² + gKKp s + gKKi is on
/// the Routh boundary when (B + gKKd) Kp = J Ki, so GM = (J Ki/Kp − B)/(K Kd) with the pole pair at
/// ω² = GM·K Kp/J when J Ki/Kp > B, else no phase crossover; GM > 1 ⇔ Ki < (B + K Kd) Kp / J.
/// PD and plain P loops never reach −180° (GM infinite).
#[test]
fn theory_loops_in_closed_form() {
    let (mut finite, mut infinite) = (0, 0);
    for r in references() {
        let m = margins(&r.l);
        match r.family.as_str() {
            "pid" => {
                let (j, b, k, kp, kd, ki) =
                    (param(&r, "J"), param(&r, "B"), param(&r, "K"), param(&r, "Kp"), param(&r, "Kd"), param(&r, "Ki"));
                let g = (j * ki / kp - b) / (k * kd);
                if g > 0.0 {
                    let gm = m.gain_margin.unwrap_or_else(|| panic!("{}: no GM, want {g}", r.name));
                    let w = (g * k * kp / j).sqrt();
                    assert!(rel(gm, g, 1e-300) <= 1e-9, "{}: GM {gm}, Routh {g}", r.name);
                    assert!(rel(m.phase_crossover.unwrap(), w, 1e-300) <= 1e-9, "{}", r.name);
                    assert_eq!(gm < 1.0, ki < param(&r, "Ki_max"), "{}", r.name);
                    finite += 1;
                } else {
                    assert_eq!(m.gain_margin, None, "{}", r.name);
                    infinite += 1;
                }
            }
            "pd" | "plain" => {
                assert_eq!(m.gain_margin, None, "{}", r.name);
                assert!(m.phase_margin.unwrap() > 0.0, "{}", r.name);
            }
            _ => {}
        }
    }
    eprintln!("PID loops: {finite} with the Routh-bound GM, {infinite} with J Ki/Kp <= B (GM infinite)");
    assert!(finite >= 20 && infinite >= 10);
}

/// L = K/(s(s+1)(s+2)): L(jω) = K/(−3ω² + j(2ω − ω³)) is real at ω = √2, where it is −K/6, so
/// GM = 6/K; the Routh array of s³ + 3s² + 2s + K gives the same bound K < 6.
#[test]
fn textbook_third_order_loop() {
    for k in [0.1, 0.5, 1.0, 2.0, 5.0, 6.0, 10.0, 100.0] {
        let l = tf(&[k], &[1.0, 3.0, 2.0, 0.0]);
        let m = margins(&l);
        assert!((m.phase_crossover.unwrap() - 2f64.sqrt()).abs() <= 1e-14, "K = {k}: {m:?}");
        assert!(rel(m.gain_margin.unwrap(), 6.0 / k, 1e-300) <= 1e-13, "K = {k}: {m:?}");
        assert_eq!(m.all_phase_crossovers.len(), 1);
        assert_eq!(m.all_gain_crossovers.len(), 1);
        // stable closed loop ⇔ K < 6 ⇔ PM > 0 (one crossover, minimum phase)
        let pm = m.phase_margin.unwrap();
        assert!(
            if k < 6.0 {
                pm > 0.0
            } else if k > 6.0 {
                pm < 0.0
            } else {
                pm.abs() < 1e-9
            },
            "K = {k}: PM {pm}"
        );
        check_identities(&l, &format!("K = {k}"));
    }
}

/// MATLAB's `margin` reference page (MathWorks, "margin: Gain margin, phase margin, and crossover
/// frequencies", example "Plot Gain and Phase Margins of Transfer Function"): tf(1,[1 2 1 0]) has a
/// gain margin of 6.02 dB and a phase margin of 21.4°.
#[test]
fn matlab_margin_page() {
    let m = margins(&tf(&[1.0], &[1.0, 2.0, 1.0, 0.0]));
    assert_eq!(format!("{:.2}", m.gain_margin_db.unwrap()), "6.02");
    assert_eq!(format!("{:.1}", m.phase_margin.unwrap()), "21.4");
    // closed forms: phase −180° at ω = 1, where |L| = 1/2
    assert!((m.phase_crossover.unwrap() - 1.0).abs() < 1e-14 && (m.gain_margin.unwrap() - 2.0).abs() < 1e-14);
}

#[test]
fn edge_cases() {
    // ω = 0 is a phase crossover when L(0) < 0 (python-control's rule)
    let m = margins(&tf(&[-2.0], &[1.0, 1.0]));
    assert_eq!((m.gain_margin, m.phase_crossover), (Some(0.5), Some(0.0)));
    assert!((m.gain_crossover.unwrap() - 3f64.sqrt()).abs() < 1e-14 && (m.phase_margin.unwrap() + 60.0).abs() < 1e-12);
    // ... but not with an integrator (L(0) infinite), nor when L(jω) is real for every ω
    assert_eq!(margins(&tf(&[-1.0], &[1.0, 1.0, 0.0])).gain_margin, None);
    assert_eq!(margins(&tf(&[-2.0], &[1.0])).gain_margin, None);
    assert_eq!(margins(&tf(&[-2.0], &[1.0, 0.0, 1.0])).gain_margin, None);
    // constant gains, L ≡ 0, no crossing, all-pass
    for (num, den) in [
        (vec![3.0], vec![1.0]),
        (vec![0.0], vec![1.0, 1.0]),
        (vec![0.5], vec![1.0, 1.0]),
        (vec![-1.0, 1.0], vec![1.0, 1.0]),
    ] {
        let m = margins(&tf(&num, &den));
        assert_eq!((m.gain_margin, m.phase_margin), (None, None), "{num:?}/{den:?}: {m:?}");
        assert!(m.all_gain_crossovers.is_empty() && m.all_phase_crossovers.is_empty());
    }
    // two gain crossovers around a resonance: PM is the smaller one in |PM|
    let l = tf(&[0.5], &[1.0, 0.1, 1.0]);
    let m = margins(&l);
    assert_eq!(m.all_gain_crossovers.len(), 2);
    check_identities(&l, "resonance");
    // poles on the imaginary axis: |L(j√2)| = 1, L = −1 there, PM = 0; no phase crossing
    let m = margins(&tf(&[1.0], &[1.0, 0.0, 1.0]));
    assert!((m.gain_crossover.unwrap() - 2f64.sqrt()).abs() < 1e-14 && m.phase_margin.unwrap().abs() < 1e-9);
    assert_eq!(m.gain_margin, None);
    // a double integrator with no damping: L(jω) < 0 everywhere, but no isolated crossing
    let m = margins(&tf(&[2.0], &[1.0, 0.0, 0.0]));
    assert_eq!(m.gain_margin, None);
    assert!((m.gain_crossover.unwrap() - 2f64.sqrt()).abs() < 1e-14 && m.phase_margin.unwrap().abs() < 1e-9);
    // improper loops are fine: L = s²/(s+1) has |L| = 1 at ω² = (1 + √5)/2
    let m = margins(&tf(&[1.0, 0.0, 0.0], &[1.0, 1.0]));
    assert!((m.gain_crossover.unwrap() - ((1.0 + 5f64.sqrt()) / 2.0).sqrt()).abs() < 1e-14);
    // a hand-built transfer function with bad coefficients gives nothing, without a panic
    for (num, den) in [(vec![f64::NAN], vec![1.0, 1.0]), (vec![1.0], vec![0.0]), (vec![1.0], vec![f64::INFINITY, 1.0])]
    {
        let l = TransferFunction { num: Poly::new(num), den: Poly::new(den) };
        let m = margins(&l);
        assert_eq!((m.gain_margin, m.phase_margin), (None, None));
    }
    // serialization: None is null
    let json = serde_json::to_string(&margins(&tf(&[0.5], &[1.0, 1.0]))).unwrap();
    assert!(json.contains("\"gain_margin\":null") && json.contains("\"all_gain_crossovers\":[]"), "{json}");
}

/// Seeded random loops of the project's forms with wide parameter ranges (beyond the reference
/// data): the identities hold, and the PID Routh-bound GM, for many gain scalings.
#[test]
fn random_loops_satisfy_the_identities() {
    let mut rng = SplitMix64::new(4242);
    let log = |rng: &mut SplitMix64, lo: f64, hi: f64| 10f64.powf(rng.range(lo.log10(), hi.log10()));
    for i in 0..400 {
        let (j, b, k) = (log(&mut rng, 1e-5, 100.0), log(&mut rng, 1e-4, 10.0), log(&mut rng, 1e-3, 100.0));
        let (kp, kd, ki) = (log(&mut rng, 1e-3, 1e4), log(&mut rng, 1e-4, 1e2), log(&mut rng, 1e-3, 1e5));
        let pid = tf(&[k * kd, k * kp, k * ki], &[j, b, 0.0, 0.0]);
        check_identities(&pid, &format!("pid {i}"));
        let g = (j * ki / kp - b) / (k * kd);
        let m = margins(&pid);
        if g > 0.0 {
            let gm = m.gain_margin.unwrap_or_else(|| panic!("pid {i}: no GM, want {g}"));
            assert!(rel(gm, g, 1e-300) <= 1e-8, "pid {i}: GM {gm}, Routh {g}");
        } else {
            assert_eq!(m.gain_margin, None, "pid {i}: {m:?}");
        }
        check_identities(&tf(&[k * kd, k * kp], &[j, b, 0.0]), &format!("pd {i}"));
        check_identities(&tf(&[k * kp], &[j, b, 0.0]), &format!("plain {i}"));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Arbitrary real polynomials (any sign, roots anywhere, improper loops included): never a
    /// panic, and whatever is reported satisfies the identities.
    #[test]
    fn arbitrary_loops(num in prop::collection::vec(-10.0f64..10.0, 1..6),
                       den in prop::collection::vec(-10.0f64..10.0, 1..7)) {
        prop_assume!(den.iter().any(|&d| d != 0.0));
        check_identities(&tf(&num, &den), &format!("{num:?}/{den:?}"));
    }
}
