//! DH model texts the tests share (plain strings; also included by the CLI's tests).
#![allow(dead_code)]

/// The tests' link turning about the vertical: a = 0.5 m, 2 kg with its centre of mass at
/// mid-link, I_c = diag(0.01, 0.05, 0.05) kg·m². About its joint d_11 = 0.05 + 2 · 0.25² =
/// 0.175 kg·m² (parallel axes); gravity along the joint axis does nothing.
pub const VERTICAL_LINK: &str = "[[links]]
a = 0.5
alpha = 0.0
d = 0.0
theta = 0.0
mass = 2.0
com = [-0.25, 0.0, 0.0]
inertia = [0.01, 0.05, 0.05]
";

/// A standard-DH model named `name` with `header` lines (e.g. gravity) and one
/// [`VERTICAL_LINK`] followed by `rest` (a `[links.drive]` table, more links, or nothing).
pub fn vertical_arm(name: &str, header: &str, rest: &str) -> String {
    format!("name = \"{name}\"\nconvention = \"standard\"\n{header}{VERTICAL_LINK}{rest}")
}
