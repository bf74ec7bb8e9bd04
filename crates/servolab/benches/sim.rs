//! Criterion benchmarks of the closed-loop simulator. Run: `cargo bench -p servolab --bench sim`.
//!
//! - `sim_step/MODEL/INTEGRATOR`: one [`Simulator::step`] of 1 ms (PID or PD on every joint,
//!   the drives, ABA, one integrator step) in the experiment of [`SimBench`] — what
//!   `servolab bench` reports as `sim_step_ns` and `sim_step_rk4_ns`, on the UR5, the Panda
//!   and the Puma 560 (DC motors, Coulomb friction);
//! - `puma-pd-step-5s/INTEGRATOR-DT`: [`Simulator::run`] of `examples/scenarios/puma-pd-step.toml`
//!   with `duration = 5` (1 kHz control and trace) for RK4 at 1e-4 and 1e-3 s and semi-implicit
//!   Euler at 1e-3 s;
//! - `tracking-1.5s/CONTROLLER`: [`Simulator::run`] of `examples/tracking.toml` (the Puma's
//!   fast quintic, RK4 at 1e-4 s, 1 kHz control) under each controller — what a model-based
//!   law costs over the PID (one gravity pass or one RNEA per control step).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use servolab::scenario::{parse_scenario, parse_scenario_as, with_override, ControllerKind, IntegratorKind};
use servolab::sim::Simulator;
use servolab::study::bench::{SimBench, SIM_DT, SIM_WARMUP};
use std::path::PathBuf;
use std::time::Duration;

fn sim_step(c: &mut Criterion) {
    let urdf_dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf"));
    let models = [
        urdf_dir.join("ur5_robot.urdf").to_string_lossy().into_owned(),
        urdf_dir.join("panda.urdf").to_string_lossy().into_owned(),
        "builtin:puma560".to_string(),
    ];
    let mut g = c.benchmark_group("sim_step");
    for spec in &models {
        for kind in [IntegratorKind::SemiImplicitEuler, IntegratorKind::Rk4] {
            let bench = SimBench::new(spec, kind, Default::default()).unwrap();
            let mut sim = bench.simulator();
            for _ in 0..SIM_WARMUP {
                sim.step(SIM_DT).unwrap();
            }
            g.bench_function(format!("{}/{}", bench.scenario.model.name(), kind.name()), |b| {
                b.iter(|| black_box(sim.step(SIM_DT).is_ok()))
            });
        }
    }
    g.finish();
}

fn puma_run(c: &mut Criterion) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios");
    let text = std::fs::read_to_string(dir.join("puma-pd-step.toml")).unwrap();
    let text = with_override(&text, "simulation.duration", 5.0).unwrap();
    let mut g = c.benchmark_group("puma-pd-step-5s");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for (integrator, dt) in [("rk4", 1e-4), ("rk4", 1e-3), ("semi-implicit-euler", 1e-3), ("dormand-prince45", 1e-3)] {
        let t = with_override(&text, "simulation.dt", dt).unwrap();
        let t = t.replace("integrator = \"rk4\"", &format!("integrator = \"{integrator}\""));
        let s = parse_scenario(&t, &dir).unwrap();
        assert_eq!(s.simulation.integrator.name(), integrator);
        g.bench_function(format!("{integrator}-{dt:e}"), |b| {
            b.iter(|| {
                let out = Simulator::new(&s).run();
                assert!(out.failure.is_none());
                black_box(out.trace.time.len())
            })
        });
    }
    g.finish();
}

fn tracking(c: &mut Criterion) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let text = std::fs::read_to_string(dir.join("tracking.toml")).unwrap();
    let mut g = c.benchmark_group("tracking-1.5s");
    g.sample_size(10).measurement_time(Duration::from_secs(4));
    for kind in
        [ControllerKind::Pid, ControllerKind::PdGravity, ControllerKind::Feedforward, ControllerKind::ComputedTorque]
    {
        let s = parse_scenario_as(&text, &dir, kind).unwrap();
        g.bench_function(kind.name(), |b| {
            b.iter(|| {
                let out = Simulator::new(&s).run();
                assert!(out.failure.is_none());
                black_box(out.trace.time.len())
            })
        });
    }
    g.finish();
}

criterion_group!(benches, sim_step, puma_run, tracking);
criterion_main!(benches);
