//! Large inputs stay bounded (issue 7): a 1,000-joint URDF parses in well under a second, a
//! 10,000-joint one loads, the memory a parse takes grows linearly with the model, and
//! hostile nesting is refused cleanly instead of overflowing the stack.
//!
//! Times are printed (`cargo test --test large_models -- --nocapture`); the assertions have
//! wide margins for a loaded machine.

use servolab::model::urdf::{parse_urdf, UrdfOptions, MAX_NESTING};
use std::time::{Duration, Instant};

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::usage;

/// A serial chain of `n` revolute joints about y, each link 0.5 kg with its own inertia,
/// limits and dynamics, as an exporter writes it (one element per line).
fn chain_urdf(n: usize) -> String {
    let mut t = String::with_capacity(n * 520);
    t.push_str("<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n  <link name=\"l0\"/>\n");
    for k in 1..=n {
        t.push_str(&format!(
            "  <joint name=\"j{k}\" type=\"revolute\">\n    <parent link=\"l{}\"/>\n    <child link=\"l{k}\"/>\n    \
             <origin xyz=\"0 0 0.1\" rpy=\"0 0.1 0\"/>\n    <axis xyz=\"0 1 0\"/>\n    \
             <limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"2\"/>\n    <dynamics damping=\"0.1\"/>\n  </joint>\n",
            k - 1
        ));
        t.push_str(&format!(
            "  <link name=\"l{k}\">\n    <inertial>\n      <origin xyz=\"0 0 0.05\"/>\n      <mass value=\"0.5\"/>\n      \
             <inertia ixx=\"1e-3\" ixy=\"0\" ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/>\n    </inertial>\n    \
             <visual><geometry><cylinder radius=\"0.02\" length=\"0.1\"/></geometry></visual>\n  </link>\n"
        ));
    }
    t.push_str("</robot>\n");
    t
}

/// Median wall time of `runs` parses of `text` (each checked to give `n` joints).
fn median_parse(text: &str, n: usize, runs: usize) -> (Duration, Vec<Duration>) {
    let mut times: Vec<Duration> = (0..runs)
        .map(|_| {
            let t0 = Instant::now();
            let model = parse_urdf(text, &UrdfOptions::default()).expect("valid chain");
            let t = t0.elapsed();
            assert_eq!(model.nv(), n);
            t
        })
        .collect();
    let all = times.clone();
    times.sort();
    (times[runs / 2], all)
}

#[test]
fn a_1000_joint_chain_parses_in_under_a_second() {
    let text = chain_urdf(1000);
    let (median, all) = median_parse(&text, 1000, 5);
    println!("1,000-joint chain ({} bytes): median parse {median:?} of {all:?}", text.len());
    assert!(median < Duration::from_secs(1), "median parse of a 1,000-joint URDF took {median:?}");
}

#[test]
fn a_10000_joint_chain_loads() {
    let text = chain_urdf(10_000);
    let (median, all) = median_parse(&text, 10_000, 3);
    println!("10,000-joint chain ({} bytes): median parse {median:?} of {all:?}", text.len());
    assert!(median < Duration::from_secs(10), "median parse of a 10,000-joint URDF took {median:?}");
}

/// Linear, not quadratic: twice the joints take about twice the memory, both in all that
/// the parse asks for and in what the model keeps.
#[test]
fn parse_memory_grows_linearly() {
    let measure = |n: usize| {
        let text = chain_urdf(n);
        let (model, u) = usage(|| parse_urdf(&text, &UrdfOptions::default()).expect("valid chain"));
        assert_eq!(model.nv(), n);
        drop(model);
        u
    };
    measure(10); // warm-up: one-time allocations (thread locals, hasher keys) out of the way
    let (a, b) = (measure(1000), measure(2000));
    println!(
        "parse of 1,000 / 2,000 joints: {} / {} bytes requested ({:.2}×), peak {} / {} ({:.2}×), \
         model {} / {} bytes ({:.2}×, {} bytes per joint), {} / {} allocations",
        a.bytes,
        b.bytes,
        b.bytes as f64 / a.bytes as f64,
        a.peak,
        b.peak,
        b.peak as f64 / a.peak as f64,
        a.retained,
        b.retained,
        b.retained as f64 / a.retained as f64,
        b.retained / 2000,
        a.allocations,
        b.allocations,
    );
    for (what, x, y) in
        [("bytes requested", a.bytes, b.bytes), ("peak", a.peak, b.peak), ("model", a.retained, b.retained)]
    {
        let ratio = y as f64 / x as f64;
        assert!(ratio < 2.5, "{what}: 2,000 joints take {ratio:.2}× the memory of 1,000 (linear is 2×)");
    }
}

#[test]
fn deep_nesting_is_refused_not_a_stack_overflow() {
    let nested = |depth: usize| {
        format!("<robot name=\"deep\">\n<link name=\"a\"/>\n{}{}</robot>\n", "<a>".repeat(depth), "</a>".repeat(depth))
    };
    // on this test thread's small stack: roxmltree recurses per level, the scan refuses first
    for depth in [MAX_NESTING, 100_000, 1_000_000] {
        let e = parse_urdf(&nested(depth), &UrdfOptions::default()).unwrap_err();
        assert_eq!((e.item.as_str(), e.line), ("XML", Some(3)), "{e}");
        assert!(e.message.contains(&format!("nested at most {MAX_NESTING} deep")), "{e}");
    }
    // just within the limit: an ordinary document (unknown elements are ignored)
    let model = parse_urdf(&nested(MAX_NESTING - 2), &UrdfOptions::default()).unwrap();
    assert_eq!(model.nv(), 0);
}

/// Entities may hold elements: a chain of 10 references, each nesting just under the limit,
/// reaches about 11 × MAX_NESTING levels inside roxmltree — within a 2 MB thread's stack.
#[test]
fn entity_chains_stay_within_a_small_stack() {
    let levels = MAX_NESTING - 2;
    let mut dtd = String::from("<!DOCTYPE robot [\n<!ENTITY e0 \"x\">\n");
    for k in 1..10 {
        dtd.push_str(&format!("<!ENTITY e{k} \"{}&e{};{}\">\n", "<a>".repeat(levels), k - 1, "</a>".repeat(levels)));
    }
    dtd.push_str("]>\n");
    let doc = format!(
        "{dtd}<robot name=\"r\"><link name=\"l\"/>{}&e9;{}</robot>\n",
        "<a>".repeat(levels),
        "</a>".repeat(levels)
    );
    let parsed = std::thread::Builder::new()
        .stack_size(2 << 20)
        .spawn(move || parse_urdf(&doc, &UrdfOptions::default()).map(|m| m.nv()))
        .unwrap()
        .join()
        .expect("returns on a 2 MB stack");
    assert_eq!(parsed, Ok(0), "the expanded entities are elements the reader ignores");
}
