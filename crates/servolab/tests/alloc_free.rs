//! Hot paths allocate nothing: a counting global allocator watches every algorithm after
//! `Data::new` (STYLE.md §2).

mod common;

use servolab::dynamics::*;
use servolab::kinematics::{forward_kinematics, frame_jacobian, joint_jacobians};
use servolab::model::urdf::{load_urdf, UrdfOptions};
use servolab::{Data, Model};

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::allocations;

fn exercise(model: &Model) {
    let n = model.nv();
    let mut data = Data::new(model);
    let q: Vec<f64> = (0..n).map(|i| 0.1 * i as f64 - 0.3).collect();
    let qd: Vec<f64> = (0..n).map(|i| 0.2 - 0.05 * i as f64).collect();
    let qdd: Vec<f64> = (0..n).map(|i| 0.3 * (i as f64).sin()).collect();
    let tool = model.frames().len().checked_sub(1);
    let locked: Vec<bool> = (0..n).map(|i| i % 3 == 1).collect();
    // a batch of 7 rows: one group of four lanes and three single calls
    let mut batch = BatchData::new(model);
    let rows = |x: &[f64]| x.iter().cycle().take(7 * n).copied().collect::<Vec<f64>>();
    let (bq, bqd, bqdd) = (rows(&q), rows(&qd), rows(&qdd));
    let mut btau = vec![0.0; 7 * n];
    let mut bmass = vec![0.0; 7 * n * n];
    let count = allocations(|| {
        for _ in 0..3 {
            rnea(model, &mut data, &q, &qd, &qdd);
            rnea_with_drives(model, &mut data, &q, &qd, &qdd);
            nonlinear_effects(model, &mut data, &q, &qd);
            crba(model, &mut data, &q);
            crba_with_drives(model, &mut data, &q);
            aba(model, &mut data, &q, &qd, &qdd);
            aba_with_drives(model, &mut data, &q, &qd, &qdd);
            aba_locked_with_drives(model, &mut data, &q, &qd, &qdd, &locked);
            coriolis(model, &mut data, &q, &qd);
            rnea_derivatives(model, &mut data, &q, &qd, &qdd);
            rnea_derivatives_with_drives(model, &mut data, &q, &qd, &qdd);
            aba_derivatives(model, &mut data, &q, &qd, &qdd);
            aba_derivatives_with_drives(model, &mut data, &q, &qd, &qdd);
            gravity(model, &mut data, &q);
            kinetic_energy(model, &mut data, &q, &qd, true);
            potential_energy(model, &mut data, &q);
            forward_kinematics(model, &mut data, &q);
            if let Some(tool) = tool {
                frame_jacobian(model, &mut data, &q, tool);
            }
            joint_jacobians(model, &mut data, &q);
            rnea_batch(model, &mut batch, &bq, &bqd, &bqdd, &mut btau);
            rnea_batch_with_drives(model, &mut batch, &bq, &bqd, &bqdd, &mut btau);
            gravity_batch(model, &mut batch, &bq, &mut btau);
            aba_batch(model, &mut batch, &bq, &bqd, &bqdd, &mut btau);
            aba_batch_with_drives(model, &mut batch, &bq, &bqd, &bqdd, &mut btau);
            crba_batch(model, &mut batch, &bq, &mut bmass);
            crba_batch_with_drives(model, &mut batch, &bq, &mut bmass);
            // the independent-joint model's per-state pieces
            std::hint::black_box(servolab::joint::disturbance(model, &mut data, n - 1, &q, &qd, &qdd));
            std::hint::black_box(servolab::joint::effective_inertia(model, &mut data, 0, &q));
        }
    });
    assert_eq!(count, 0, "{}: the hot paths allocated {count} times", model.name());
}

#[test]
fn dynamics_and_kinematics_allocate_nothing() {
    // the counter itself must see allocations, or the test proves nothing
    assert!(allocations(|| drop(std::hint::black_box(vec![1u8; 64]))) > 0);
    let urdf_dir = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf"));
    for file in ["ur5_robot.urdf", "panda.urdf"] {
        exercise(&load_urdf(&urdf_dir.join(file), &UrdfOptions::default()).unwrap());
    }
    exercise(&common::random_model(3, 12, true));
}

/// Allocations of `steps` calls of [`Simulator::step`] (1 ms each) right after
/// `Simulator::new`; every step must succeed.
fn step_allocations(sim: &mut servolab::sim::Simulator, steps: usize) -> usize {
    let mut failure = None;
    let count = allocations(|| {
        for _ in 0..steps {
            if let Err(f) = sim.step(1e-3) {
                failure.get_or_insert(f);
            }
        }
    });
    assert_eq!(failure, None);
    count
}

#[test]
fn simulator_step_allocates_nothing() {
    use servolab::scenario::{parse_scenario, IntegratorKind};
    use servolab::sim::Simulator;
    use servolab::study::bench::SimBench;

    // the Puma 560 with its DC motors and Coulomb friction, tuned PD, every integrator: 1 s of
    // the step response (joints reverse, come to rest and stick)
    let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios");
    let text = std::fs::read_to_string(dir.join("puma-pd-step.toml")).unwrap();
    for kind in IntegratorKind::ALL {
        let t = text.replace("integrator = \"rk4\"", &format!("integrator = \"{}\"", kind.name()));
        let s = parse_scenario(&t, &dir).unwrap();
        assert_eq!(s.simulation.integrator, kind);
        assert!(s.actuators.iter().all(|a| matches!(a, servolab::scenario::ActuatorSpec::Motor(_))));
        let mut sim = Simulator::new(&s);
        let count = step_allocations(&mut sim, 1000);
        assert_eq!(count, 0, "puma-pd-step with {}: Simulator::step allocated {count} times", kind.name());
    }
    // a via path and a trapezoidal move (the reference sampled from a Trajectory every step)
    let via = parse_scenario(&std::fs::read_to_string(dir.join("puma-via.toml")).unwrap(), &dir).unwrap();
    let lspb = text.replace("type = \"step\"\nat = 0.0", "type = \"lspb\"\nmax_velocity = 0.5\nmax_acceleration = 2.0");
    let lspb = parse_scenario(&lspb, &dir).unwrap();
    assert_eq!(lspb.reference.kind.name(), "lspb");
    for (name, s, steps) in [("puma-via", &via, 2500), ("puma-pd-step as lspb", &lspb, 1000)] {
        let mut sim = Simulator::new(s);
        let count = step_allocations(&mut sim, steps);
        assert_eq!(count, 0, "{name}: Simulator::step allocated {count} times");
    }
    // stick-slip with breakaways at new commands (the friction solve), and a current-limited
    // amplifier (L_a > 0, I_max: the held current and its events)
    let stiction = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/stiction");
    let sticks = servolab::scenario::load_scenario(&stiction.join("puma-pid-j2-sticks.toml")).unwrap();
    let limited = text
        .replace("model = \"builtin:puma560\"", "model = \"builtin:puma560\"\ndrives = \"limited.drives.toml\"")
        .replace("integrator = \"rk4\"", "integrator = \"dormand-prince45\"");
    let tmp = std::env::temp_dir().join(format!("servolab-alloc-{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    std::fs::write(
        tmp.join("limited.drives.toml"),
        "[drives.joint2]\ngear_ratio = 107.815\nrotor_inertia = 2e-4\ntorque_constant = 0.228\nresistance = 2.1\n\
         inductance = 1e-3\ncurrent_limit = 2.0\nvoltage_limit = 40.0\ncoulomb_pos = 0.126\ncoulomb_neg = -0.071\n",
    )
    .unwrap();
    let limited = parse_scenario(&limited, &tmp).unwrap();
    for (name, s, steps) in [("puma-pid-j2-sticks", &sticks, 2000), ("puma-pd-step, current limited", &limited, 1000)] {
        let mut sim = Simulator::new(s);
        let count = step_allocations(&mut sim, steps);
        assert_eq!(count, 0, "{name}: Simulator::step allocated {count} times");
    }
    // the bench's experiments, 1.5 s of the square wave (q_b, q_a, q_b): the Puma (PID,
    // motors, friction) and URDF models without drives (PD torques on ideal torque sources),
    // semi-implicit Euler and RK4
    let urdf_dir = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf"));
    let specs = [
        "builtin:puma560".to_string(),
        urdf_dir.join("ur5_robot.urdf").to_string_lossy().into_owned(),
        urdf_dir.join("panda.urdf").to_string_lossy().into_owned(),
    ];
    for spec in &specs {
        for kind in [IntegratorKind::SemiImplicitEuler, IntegratorKind::Rk4] {
            let bench = SimBench::new(spec, kind, Default::default()).unwrap();
            let mut sim = bench.simulator();
            let count = step_allocations(&mut sim, 1500);
            assert_eq!(count, 0, "{spec} with {}: Simulator::step allocated {count} times", kind.name());
        }
    }
}

#[test]
fn simulator_step_allocates_nothing_with_the_model_based_laws() {
    use servolab::scenario::{parse_scenario, parse_scenario_as, ControllerKind};
    use servolab::sim::Simulator;

    // the Puma step example (motors, Coulomb friction) under each law, as given and as a
    // trapezoidal move (q̇_d, q̈_d non-zero: the feedforward's RNEA), exact and with a 20 % mass
    // error and a believed payload (the controller's own model)
    let dir = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/scenarios");
    let text = std::fs::read_to_string(dir.join("puma-pd-step.toml")).unwrap();
    let lspb = text.replace("type = \"step\"\nat = 0.0", "type = \"lspb\"\nmax_velocity = 0.5\nmax_acceleration = 2.0");
    let wrong = format!("{lspb}\n[controller.model]\nmass_scale = 1.2\npayload_mass = 1.5\n");
    for kind in [ControllerKind::PdGravity, ControllerKind::Feedforward, ControllerKind::ComputedTorque] {
        for (what, t) in [("step", &text), ("lspb", &lspb), ("lspb, wrong model", &wrong)] {
            let s = parse_scenario_as(t, &dir, kind).unwrap();
            assert_eq!(s.controller.kind, kind);
            let mut sim = Simulator::new(&s);
            let count = step_allocations(&mut sim, 1000);
            assert_eq!(count, 0, "puma-pd-step ({what}) as {}: Simulator::step allocated {count} times", kind.name());
        }
    }
    // the UR5 without drives (torque sources) on a quintic
    let ur5 = std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/urdf/ur5_robot.urdf"));
    for kind in [ControllerKind::PdGravity, ControllerKind::Feedforward, ControllerKind::ComputedTorque] {
        let t = format!(
            "model = {:?}\n[simulation]\nduration = 1.0\n[initial]\nq = [0.0, -1.2, 1.0, -1.0, -1.57, 0.0]\n\
             [controller]\ntype = \"{}\"\n[controller.tune]\nomega = 40.0\n[reference]\ntype = \"quintic\"\n\
             target = [0.5, -0.8, 1.5, -0.5, -1.0, 0.5]\nduration = 1.0\n",
            ur5.to_string_lossy(),
            kind.name()
        );
        let s = parse_scenario(&t, std::path::Path::new(".")).unwrap();
        let mut sim = Simulator::new(&s);
        let count = step_allocations(&mut sim, 1000);
        assert_eq!(count, 0, "ur5 quintic with {}: Simulator::step allocated {count} times", kind.name());
    }
}
