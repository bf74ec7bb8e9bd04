//! The LQR controllers allocate nothing per sample (STYLE.md §2): a counting global allocator
//! watches `Simulator::step` under the per-joint and the coupled LQR (as tests/alloc_free.rs
//! does for the other controllers).

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations;
use servolab::control::ControllerKind;
use servolab::scenario::parse_scenario_as;
use servolab::sim::Simulator;

#[test]
fn simulator_steps_under_lqr_allocate_nothing() {
    let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios");
    let text = std::fs::read_to_string(dir.join("puma-pd-step.toml")).unwrap();
    for (name, t) in [("per joint", text.clone()), ("coupled", format!("{text}\n[controller.lqr]\ncoupled = true\n"))] {
        // the PD scenario as type = "lqr" (its derivative keys dropped), weights from its ω
        let s = parse_scenario_as(&t, &dir, ControllerKind::Lqr).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(s.controller.lqr_coupled.is_some(), name == "coupled");
        let mut sim = Simulator::new(&s);
        let mut failure = None;
        let count = allocations(|| {
            for _ in 0..1000 {
                if let Err(f) = sim.step(1e-3) {
                    failure.get_or_insert(f);
                }
            }
        });
        assert_eq!(failure, None, "{name}");
        assert_eq!(count, 0, "{name}: Simulator::step allocated {count} times");
    }
}
