//! A serial chain of `n` revolute joints as URDF text, and a scenario of it: the large model
//! of the memory tests (the library's `sweep_memory.rs`, the CLI's `weak_spots.rs`,
//! `joints_memory.rs` and `sweep_memory.rs`, the lab's `api.rs`). One copy, included by path
//! from the other crates' tests (`#[path = "../../servolab/tests/common/chain.rs"] mod chain;`).
#![allow(dead_code)]

/// A chain of `n` revolute joints `j1 … jn` about y, links `l0 … ln` 0.1 m apart along z, each
/// link 0.5 kg with I = 10⁻³ kg·m² about its origin; limits ±3 rad, 100 N·m, 2 rad/s.
pub fn chain_urdf(n: usize) -> String {
    chain_with(n, "", "")
}

/// [`chain_urdf`] bent by 0.1 rad about y at each joint, each link's mass 0.05 m out along its
/// z (so that every joint's inertia varies with the configuration).
pub fn bent_chain_urdf(n: usize) -> String {
    chain_with(n, " rpy=\"0 0.1 0\"", "<origin xyz=\"0 0 0.05\"/>")
}

fn chain_with(n: usize, joint_rpy: &str, inertial_origin: &str) -> String {
    let mut t = String::with_capacity(n * 400);
    t.push_str("<?xml version=\"1.0\"?>\n<robot name=\"chain\">\n<link name=\"l0\"/>\n");
    for k in 1..=n {
        t.push_str(&format!(
            "<joint name=\"j{k}\" type=\"revolute\"><parent link=\"l{}\"/><child link=\"l{k}\"/><origin xyz=\"0 0 0.1\"\
             {joint_rpy}/><axis xyz=\"0 1 0\"/><limit lower=\"-3\" upper=\"3\" effort=\"100\" velocity=\"2\"/></joint>\n\
             <link name=\"l{k}\"><inertial>{inertial_origin}<mass value=\"0.5\"/><inertia ixx=\"1e-3\" ixy=\"0\" \
             ixz=\"0\" iyy=\"1e-3\" iyz=\"0\" izz=\"1e-3\"/></inertial></link>\n",
            k - 1
        ));
    }
    t.push_str("</robot>\n");
    t
}

/// A scenario of the chain in `model` (a path as the scenario file gives it): 2 ms at
/// dt = 1 ms, PD with K_p = 10, K_d = 1 on every joint, a target of 0 (no joint moves).
pub fn chain_scenario(model: &str) -> String {
    format!(
        "model = \"{model}\"\n[simulation]\nduration = 0.002\ndt = 1e-3\n[controller]\ntype = \"pd\"\nkp = 10.0\n\
         kd = 1.0\n[reference]\ntarget = 0.0\n"
    )
}
