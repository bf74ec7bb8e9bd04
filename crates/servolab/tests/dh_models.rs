//! The DH-table reader and the built-in models: textbook closed forms (planar arms), the
//! Robotics Toolbox's figures (Puma 560, Stanford arm), the standard and modified
//! conventions against each other and against the DH product, and every rejected input.

use nalgebra::{DMatrix, Matrix3, Vector3};
use servolab::dynamics::{coriolis, crba, crba_with_drives, gravity, rnea, rnea_with_drives};
use servolab::kinematics::frame_pose;
use servolab::model::{builtin, dh, InertiaCheck, JointKind};
use servolab::spatial::{rot_x, rot_z, Transform};
use servolab::{Data, Error, InputError, Model};
use std::path::{Path, PathBuf};

const G: f64 = 9.81;

fn builtin_model(name: &str) -> Model {
    builtin::load(name).unwrap_or_else(|e| panic!("builtin:{name}: {e}"))
}

fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol * want.abs().max(1.0), "{what}: got {got:e}, want {want:e} (tol {tol:e})");
}

fn assert_matrix(what: &str, got: &DMatrix<f64>, want: &[&[f64]], tol: f64) {
    for (i, row) in want.iter().enumerate() {
        for (j, &w) in row.iter().enumerate() {
            assert_close(&format!("{what}[{i}][{j}]"), got[(i, j)], w, tol);
        }
    }
}

fn assert_vector(what: &str, got: &[f64], want: &[f64], tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (i, (&g, &w)) in got.iter().zip(want).enumerate() {
        assert_close(&format!("{what}[{i}]"), g, w, tol);
    }
}

fn assert_pose(what: &str, got: &Transform, want: &Transform, tol: f64) {
    assert!((got.rot - want.rot).abs().max() < tol, "{what}: rotation {} vs {}", got.rot, want.rot);
    assert!((got.trans - want.trans).abs().max() < tol, "{what}: translation {} vs {}", got.trans, want.trans);
}

// ---------------------------------------------------------------------------------------
// planar2: J. J. Craig, "Introduction to Robotics: Mechanics and Control", 3rd ed., 2005,
// Example 6.7 (two-link planar arm, point masses at the distal ends, gravity along −Y0);
// the Christoffel C of M. W. Spong, S. Hutchinson, M. Vidyasagar, "Robot Modeling and
// Control", 2006, ch. 7, planar elbow manipulator with l_ci = l_i, I_i = 0.

const PLANAR2_STATES: [([f64; 2], [f64; 2], [f64; 2]); 5] = [
    ([0.0, 0.0], [0.0, 0.0], [0.0, 0.0]),
    ([0.3, -0.7], [1.2, -0.4], [0.5, 2.0]),
    ([-1.9, 2.4], [-0.8, 1.7], [-1.1, 0.3]),
    ([std::f64::consts::FRAC_PI_2, std::f64::consts::PI], [2.5, 2.5], [0.0, -3.0]),
    ([3.0, -3.1], [-2.0, 0.1], [1.0, 1.0]),
];

#[test]
fn planar2_matches_craig_example_6_7() {
    let model = builtin_model("planar2");
    assert_eq!(model.nv(), 2);
    assert_eq!(model.name(), "planar2");
    let mut data = Data::new(&model);
    let (m1, m2, l1, l2) = (1.0, 1.0, 1.0, 1.0);
    for (q, qd, qdd) in PLANAR2_STATES {
        let (c1, c2, s2, c12) = (q[0].cos(), q[1].cos(), q[1].sin(), (q[0] + q[1]).cos());
        let d11 = (m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2.0 * m2 * l1 * l2 * c2;
        let d12 = m2 * l2 * l2 + m2 * l1 * l2 * c2;
        let d22 = m2 * l2 * l2;
        let h = m2 * l1 * l2 * s2;
        let g1 = (m1 + m2) * G * l1 * c1 + m2 * G * l2 * c12;
        let g2 = m2 * G * l2 * c12;

        let d = crba(&model, &mut data, &q).clone();
        assert_matrix("D", &d, &[&[d11, d12], &[d12, d22]], 1e-12);
        let c = coriolis(&model, &mut data, &q, &qd).clone();
        assert_matrix("C", &c, &[&[-h * qd[1], -h * (qd[0] + qd[1])], &[h * qd[0], 0.0]], 1e-12);
        assert_vector("g", gravity(&model, &mut data, &q), &[g1, g2], 1e-12);

        // Craig's τ1, τ2 of Example 6.7, term by term
        let tau1 = m2 * l2 * l2 * (qdd[0] + qdd[1])
            + m2 * l1 * l2 * c2 * (2.0 * qdd[0] + qdd[1])
            + (m1 + m2) * l1 * l1 * qdd[0]
            - m2 * l1 * l2 * s2 * qd[1] * qd[1]
            - 2.0 * m2 * l1 * l2 * s2 * qd[0] * qd[1]
            + m2 * l2 * G * c12
            + (m1 + m2) * l1 * G * c1;
        let tau2 = m2 * l1 * l2 * c2 * qdd[0]
            + m2 * l1 * l2 * s2 * qd[0] * qd[0]
            + m2 * l2 * G * c12
            + m2 * l2 * l2 * (qdd[0] + qdd[1]);
        assert_vector("τ", rnea(&model, &mut data, &q, &qd, &qdd), &[tau1, tau2], 1e-12);
    }
}

#[test]
fn planar2_moves_in_the_world_xz_plane() {
    let model = builtin_model("planar2");
    let mut data = Data::new(&model);
    let tip = model.frame_index("link2").unwrap();
    let q = [0.4, 0.9];
    let p = frame_pose(&model, &mut data, &q, tip).trans;
    let want = Vector3::new(q[0].cos() + (q[0] + q[1]).cos(), 0.0, q[0].sin() + (q[0] + q[1]).sin());
    assert!((p - want).norm() < 1e-14, "{p} vs {want}");
    assert_eq!(model.frames()[model.frame_index("base").unwrap()].body, None);
}

// ---------------------------------------------------------------------------------------
// planar3: uniform thin rods (m l²/12 about the centre, perpendicular), l = 1, m = 1. The
// reference D is Σ_k m_k J_vkᵀ J_vk + I_k J_ωkᵀ J_ωk (Spong, Hutchinson & Vidyasagar 2006,
// ch. 7) with the centre-of-mass Jacobians written out for the plane; g = ∂PE/∂q.

#[test]
fn planar3_matches_the_rod_model() {
    let model = builtin_model("planar3");
    assert_eq!(model.nv(), 3);
    let mut data = Data::new(&model);
    let (m, l, i_rod) = (1.0, 1.0, 1.0 / 12.0);
    for q in [[0.0f64, 0.0, 0.0], [0.3, -1.2, 2.2], [-2.0, 0.5, -0.4], [1.5, 3.0, -3.0]] {
        let ang = [q[0], q[0] + q[1], q[0] + q[1] + q[2]];
        // centre of rod k: Σ_{j<k} l (cos, sin)(ang_j) + l/2 (cos, sin)(ang_k); ∂/∂q_i
        let mut dd = Matrix3::zeros();
        for k in 0..3 {
            let mut jv = nalgebra::Matrix2x3::zeros();
            for i in 0..=k {
                // joint i moves every segment j ≥ i
                for (j, a) in ang.iter().enumerate().take(k + 1).skip(i) {
                    let len = if j == k { l / 2.0 } else { l };
                    jv[(0, i)] -= len * a.sin();
                    jv[(1, i)] += len * a.cos();
                }
            }
            // ω_k = q̇_1 + … + q̇_k
            let jw = nalgebra::RowVector3::from_fn(|_, i| if i <= k { 1.0 } else { 0.0 });
            dd += m * jv.transpose() * jv + i_rod * jw.transpose() * jw;
        }
        let d = crba(&model, &mut data, &q).clone();
        for i in 0..3 {
            for j in 0..3 {
                assert_close(&format!("D[{i}][{j}] at {q:?}"), d[(i, j)], dd[(i, j)], 1e-12);
            }
        }
        let c = ang.map(f64::cos);
        let g3 = G * l * (m / 2.0) * c[2];
        let g2 = G * l * ((m / 2.0 + m) * c[1]) + g3;
        let g1 = G * l * ((m / 2.0 + m + m) * c[0]) + g2;
        assert_vector(&format!("g at {q:?}"), gravity(&model, &mut data, &q), &[g1, g2, g3], 1e-12);
    }
}

// ---------------------------------------------------------------------------------------
// puma560: docs/puma560.md (Robotics Toolbox for Python 1.5.0, Puma560.py)

#[test]
fn puma560_gravity_at_qn_matches_the_toolbox_figure() {
    let model = builtin_model("puma560");
    assert_eq!(model.nv(), 6);
    let pi = std::f64::consts::PI;
    let qn = [0.0, pi / 4.0, pi, 0.0, pi / 4.0, 0.0];
    let mut data = Data::new(&model);
    let g = gravity(&model, &mut data, &qn).to_vec();
    // puma560.md: "g(qn) = [-0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0] N·m" (4 decimals)
    for (i, want) in [0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0].into_iter().enumerate() {
        assert!((g[i] - want).abs() <= 0.5e-4, "g[{i}] = {} vs {want}", g[i]);
    }
}

#[test]
fn puma560_limits_and_drives_are_the_table() {
    let model = builtin_model("puma560");
    let limits_deg: [(f64, f64); 6] =
        [(-160.0, 160.0), (-45.0, 225.0), (-225.0, 45.0), (-110.0, 170.0), (-100.0, 100.0), (-266.0, 266.0)];
    // J_m, B_m, T_c+, T_c−, G (puma560.md)
    let drives = [
        (0.0002, 0.00148, 0.395, -0.435, -62.6111),
        (0.0002, 0.000817, 0.126, -0.071, 107.815),
        (0.0002, 0.00138, 0.132, -0.105, -53.7063),
        (3.3e-05, 7.12e-05, 0.0112, -0.0169, 76.0364),
        (3.3e-05, 8.26e-05, 0.00926, -0.0145, 71.923),
        (3.3e-05, 3.67e-05, 0.00396, -0.0105, 76.686),
    ];
    assert!(model.has_drives());
    for (i, j) in model.joints().iter().enumerate() {
        assert_eq!(j.kind, JointKind::Revolute);
        assert_eq!(j.name, format!("joint{}", i + 1));
        assert_eq!(j.child_link, format!("link{}", i + 1));
        assert_eq!(j.limits.lower, limits_deg[i].0.to_radians(), "joint {i} lower");
        assert_eq!(j.limits.upper, limits_deg[i].1.to_radians(), "joint {i} upper");
        let d = j.drive.as_ref().unwrap();
        let (jm, bm, tcp, tcn, n) = drives[i];
        assert_eq!(
            (d.rotor_inertia, d.viscous_friction, d.coulomb_pos, d.coulomb_neg, d.gear_ratio),
            (jm, bm, tcp, tcn, n),
            "drive {i}"
        );
        assert_close(&format!("armature {i}"), model.armature()[i], n * n * jm, 1e-15);
        // K_t = K_b = 0.228 for joint 2 (Corke, RVC 2023, vloop.py), the same motor on joints
        // 1 and 3; the rest as the file's header states (assumed values, marked so)
        let (kt, ra) = if i < 3 { (0.228, 2.1) } else { (0.07, 6.7) };
        assert_eq!((d.torque_constant, d.back_emf), (Some(kt), Some(kt)), "drive {i} electrical");
        assert_eq!((d.resistance, d.inductance, d.voltage_limit, d.current_limit), (Some(ra), None, Some(40.0), None));
    }
    let masses = [0.0, 17.4, 4.8, 0.82, 0.34, 0.09];
    assert_close("moving mass", model.moving_mass(), masses.iter().sum(), 1e-15);
    for (i, m) in masses.iter().enumerate() {
        assert_eq!(model.frames()[model.frame_index(&format!("link{}", i + 1)).unwrap()].mass, *m);
    }
}

#[test]
fn puma560_dynamics_match_the_toolbox() {
    // Computed with the Robotics Toolbox for Python 1.5.0: p = rtb.models.DH.Puma560();
    // p.inertia(q) (includes G² J_m) and p.rne(q, qd, qdd) (includes G² J_m q̈ and the
    // friction G² B q̇ + |G| T_c±).
    let model = builtin_model("puma560");
    let mut data = Data::new(&model);
    let q = [0.3, -0.7, 0.5, 1.1, -0.4, 0.9];
    let qd = [0.2, -0.5, 0.1, 0.7, -0.3, 0.4];
    let qdd = [0.5, 0.1, -0.2, 0.3, 0.6, -0.8];
    let d = crba_with_drives(&model, &mut data, &q).clone();
    let want: [[f64; 6]; 6] = [
        [
            3.4326187650563593,
            0.29145055825468974,
            -0.13486795233307988,
            0.0017186730948061553,
            -0.001287801554679301,
            3.470433656201437e-05,
        ],
        [
            0.29145055825468985,
            4.083908218452956,
            0.18623965754138372,
            0.00028929593419987535,
            0.0010095069117806031,
            -1.388209971233571e-05,
        ],
        [
            -0.13486795233307983,
            0.18623965754138366,
            0.9383732755678118,
            0.00049621068808632,
            0.0008336048187147426,
            -1.388209971233571e-05,
        ],
        [
            0.001718673094806155,
            0.00028929593419987806,
            0.0004962106880863223,
            0.1924612830094992,
            0.0,
            3.6842439760115405e-05,
        ],
        [-0.0012878015546793013, 0.0010095069117806034, 0.0008336048187147425, 0.0, 0.17134845165700002, 0.0],
        [
            3.470433656201436e-05,
            -1.388209971233571e-05,
            -1.388209971233571e-05,
            3.6842439760115405e-05,
            0.0,
            0.19410450566800005,
        ],
    ];
    for i in 0..6 {
        for j in 0..6 {
            assert!((d[(i, j)] - want[i][j]).abs() < 1e-12, "D[{i}][{j}] = {} vs {}", d[(i, j)], want[i][j]);
        }
    }
    let tau = rnea_with_drives(&model, &mut data, &q, &qd, &qdd).to_vec();
    let want = [
        27.411739579005882,
        19.256228837850827,
        9.344192972583068,
        1.2004045163692991,
        -1.055653328425792,
        0.234752828634494,
    ];
    assert_vector("τ with drives", &tau, &want, 1e-12);
}

// ---------------------------------------------------------------------------------------
// stanford: Robotics Toolbox for Python 1.5.0, models/DH/Stanford.py

#[test]
fn stanford_matches_the_toolbox() {
    let model = builtin_model("stanford");
    assert_eq!(model.nv(), 6);
    let kinds: Vec<JointKind> = model.joints().iter().map(|j| j.kind).collect();
    use JointKind::{Prismatic as P, Revolute as R};
    assert_eq!(kinds, [R, R, P, R, R, R]);
    let j3 = model.joint(2);
    assert_close("q3 lower [m]", j3.limits.lower, 12.0 * 0.0254, 1e-15);
    assert_close("q3 upper [m]", j3.limits.upper, 50.0 * 0.0254, 1e-15);
    assert_eq!(model.joint(4).limits.upper, 90f64.to_radians());
    for (i, jm) in [0.953, 2.193, 0.782, 0.106, 0.097, 0.020].into_iter().enumerate() {
        let d = model.joint(i).drive.as_ref().unwrap();
        assert_eq!((d.rotor_inertia, d.gear_ratio), (jm, 1.0));
    }

    // Computed with the toolbox: s = rtb.models.DH.Stanford(); s.gravload(q), s.inertia(q)
    // (includes G² J_m) and s.rne(q, qd, qdd) (includes G² J_m q̈; no friction).
    let mut data = Data::new(&model);
    let q = [0.3, -0.7, 0.5, 1.1, -0.4, 0.9];
    let qd = [0.2, -0.5, 0.1, 0.7, -0.3, 0.4];
    let qdd = [0.5, 0.1, -0.2, 0.3, 0.6, -0.8];
    let g = gravity(&model, &mut data, &q).to_vec();
    let want =
        [-1.9364982353225867e-15, -147.66585107181808, 48.54506901647758, -2.56670446066466, 6.442408845284196, 0.0];
    for i in 0..6 {
        assert!((g[i] - want[i]).abs() < 1e-11, "g[{i}] = {} vs {}", g[i], want[i]);
    }
    let d = crba_with_drives(&model, &mut data, &q).clone();
    let want: [[f64; 6]; 6] = [
        [
            70.84379162396928,
            2.0987472074215523,
            0.8189150611231533,
            0.6442003633502572,
            0.4301675590097407,
            0.00014426668530254804,
        ],
        [
            2.098747207421552,
            157.47611010567763,
            0.14041933268537887,
            -0.41166062109311674,
            1.4354320899078292,
            5.299159490495451e-05,
        ],
        [0.8189150611231532, 0.1404193326853788, 7.252000000000001, 0.0, 0.3093656136802612, 0.0],
        [
            0.6442003633502573,
            -0.4116606210931168,
            0.0,
            0.5014243663420999,
            -0.000985295787724607,
            0.0002763182982008655,
        ],
        [0.4301675590097407, 1.4354320899078292, 0.3093656136802612, -0.0009852957877246288, 1.34201283, 0.0],
        [0.00014426668530254804, 5.29915949049545e-05, 0.0, 0.0002763182982008655, 0.0, 0.020300000000000002],
    ];
    for i in 0..6 {
        for j in 0..6 {
            assert!((d[(i, j)] - want[i][j]).abs() < 1e-11, "D[{i}][{j}] = {} vs {}", d[(i, j)], want[i][j]);
        }
    }
    let tau = rnea_with_drives(&model, &mut data, &q, &qd, &qdd).to_vec();
    let want = [
        51.896775662697124,
        -124.68109352024403,
        53.429315138018815,
        -1.8606540113520649,
        7.751371194026703,
        -0.016131988618238904,
    ];
    assert_vector("τ with drives", &tau, &want, 1e-12);
}

// ---------------------------------------------------------------------------------------
// Conventions: a random standard table, its DH product, and the same chain in modified DH

/// SplitMix64 (Steele, Lea & Flood 2014), for seeded random tables.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    fn vec3(&mut self, lo: f64, hi: f64) -> Vector3<f64> {
        Vector3::new(self.range(lo, hi), self.range(lo, hi), self.range(lo, hi))
    }
}

struct RandomLink {
    prismatic: bool,
    a: f64,
    alpha: f64,
    d: f64,
    theta: f64,
    mass: f64,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

fn random_links(rng: &mut Rng, n: usize) -> Vec<RandomLink> {
    (0..n)
        .map(|_| {
            // principal moments obeying the triangle inequality, in a random orientation
            let (p1, p2) = (rng.range(0.01, 1.0), rng.range(0.01, 1.0));
            let p3 = rng.range((p1 - p2).abs(), p1 + p2);
            let rpy = rng.vec3(-3.0, 3.0);
            let r = servolab::spatial::rot_rpy(rpy.x, rpy.y, rpy.z);
            RandomLink {
                prismatic: rng.next() < 0.25,
                a: rng.range(-1.0, 1.0),
                alpha: rng.range(-3.1, 3.1),
                d: rng.range(-1.0, 1.0),
                theta: rng.range(-3.1, 3.1),
                mass: rng.range(0.1, 3.0),
                com: rng.vec3(-0.5, 0.5),
                inertia: r * Matrix3::from_diagonal(&Vector3::new(p1, p2, p3)) * r.transpose(),
            }
        })
        .collect()
}

fn inertia6(i: &Matrix3<f64>) -> String {
    format!("[{:?}, {:?}, {:?}, {:?}, {:?}, {:?}]", i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)], i[(1, 2)], i[(0, 2)])
}

fn v3(v: &Vector3<f64>) -> String {
    format!("[{:?}, {:?}, {:?}]", v.x, v.y, v.z)
}

#[allow(clippy::too_many_arguments)]
fn link_toml(
    prismatic: bool,
    a: f64,
    alpha: f64,
    d: f64,
    theta: f64,
    mass: f64,
    com: &Vector3<f64>,
    i: &Matrix3<f64>,
) -> String {
    format!(
        "[[links]]\njoint = \"{}\"\na = {a:?}\nalpha = {alpha:?}\nd = {d:?}\ntheta = {theta:?}\nmass = {mass:?}\ncom = {}\ninertia = {}\n\n",
        if prismatic { "prismatic" } else { "revolute" },
        v3(com),
        inertia6(i)
    )
}

/// Tx(a) Rx(α) as a transform.
fn txrx(a: f64, alpha: f64) -> Transform {
    Transform::new(rot_x(alpha), Vector3::new(a, 0.0, 0.0))
}

#[test]
fn standard_and_modified_tables_of_one_chain_agree() {
    let mut rng = Rng(0x5EED);
    for n in [1usize, 2, 3, 6, 7] {
        let links = random_links(&mut rng, n);
        let base = (rng.vec3(-1.0, 1.0), rng.vec3(-1.0, 1.0));
        let tool = (rng.vec3(-0.3, 0.3), rng.vec3(-1.0, 1.0));
        let header = |conv: &str, tool_xyz: &Vector3<f64>, tool_rpy: [f64; 3]| {
            format!(
                "name = \"random\"\nconvention = \"{conv}\"\nbase = {{ xyz = {}, rpy = {} }}\ntool = {{ xyz = {}, rpy = {} }}\n\n",
                v3(&base.0),
                v3(&base.1),
                v3(tool_xyz),
                v3(&Vector3::from(tool_rpy))
            )
        };
        // standard table as drawn
        let mut std_text = header("standard", &tool.0, [tool.1.x, tool.1.y, tool.1.z]);
        for l in &links {
            std_text += &link_toml(l.prismatic, l.a, l.alpha, l.d, l.theta, l.mass, &l.com, &l.inertia);
        }
        // the same chain in Craig's convention: MDH frame i = F_{i−1} Rz(θ_i + q) Tz(d_i), so
        // (a, α) shift down one link and F_i = MDH_i Tx(a_i) Rx(α_i) carries inertias and the tool
        let last = links.last().unwrap();
        let tool_pose = txrx(last.a, last.alpha).compose(&Transform::from_xyz_rpy(tool.0.into(), tool.1.into()));
        let mut mdh_text = header("modified", &tool_pose.trans, tool_pose.rpy());
        for (i, l) in links.iter().enumerate() {
            let (a, alpha) = if i == 0 { (0.0, 0.0) } else { (links[i - 1].a, links[i - 1].alpha) };
            let t = txrx(l.a, l.alpha);
            let com = t.act_point(&l.com);
            let inertia = t.rot * l.inertia * t.rot.transpose();
            mdh_text += &link_toml(l.prismatic, a, alpha, l.d, l.theta, l.mass, &com, &inertia);
        }
        let std_model = dh::parse_dh(&std_text).unwrap_or_else(|e| panic!("{e}\n{std_text}"));
        let mdh_model = dh::parse_dh(&mdh_text).unwrap_or_else(|e| panic!("{e}\n{mdh_text}"));
        let mut ds = Data::new(&std_model);
        let mut dm = Data::new(&mdh_model);
        for _ in 0..3 {
            let q: Vec<f64> = (0..n).map(|_| rng.range(-2.0, 2.0)).collect();
            let qd: Vec<f64> = (0..n).map(|_| rng.range(-2.0, 2.0)).collect();
            let qdd: Vec<f64> = (0..n).map(|_| rng.range(-2.0, 2.0)).collect();

            // the DH product F_n = base · Π Rz(θ_i + q_i) Tz(d_i + q_i) Tx(a_i) Rx(α_i)
            let mut f = Transform::from_xyz_rpy(base.0.into(), base.1.into());
            for (i, l) in links.iter().enumerate() {
                let (th, d) = if l.prismatic { (l.theta, l.d + q[i]) } else { (l.theta + q[i], l.d) };
                f = f.compose(&Transform::new(rot_z(th), Vector3::new(0.0, 0.0, d))).compose(&txrx(l.a, l.alpha));
                let frame = std_model.frame_index(&format!("link{}", i + 1)).unwrap();
                assert_pose(&format!("n={n} F_{}", i + 1), &frame_pose(&std_model, &mut ds, &q, frame), &f, 1e-12);
                let mframe = mdh_model.frame_index(&format!("link{}", i + 1)).unwrap();
                let m = frame_pose(&mdh_model, &mut dm, &q, mframe).compose(&txrx(l.a, l.alpha));
                assert_pose(&format!("n={n} MDH F_{}", i + 1), &m, &f, 1e-12);
            }
            let tool_want = f.compose(&Transform::from_xyz_rpy(tool.0.into(), tool.1.into()));
            for (model, data) in [(&std_model, &mut ds), (&mdh_model, &mut dm)] {
                let t = model.frame_index("tool").unwrap();
                assert_pose(&format!("n={n} tool"), &frame_pose(model, data, &q, t), &tool_want, 1e-12);
            }

            let dstd = crba(&std_model, &mut ds, &q).clone();
            let dmdh = crba(&mdh_model, &mut dm, &q).clone();
            assert!((&dstd - &dmdh).abs().max() < 1e-11 * dstd.abs().max(), "n={n} D\n{dstd}\n{dmdh}");
            let cstd = coriolis(&std_model, &mut ds, &q, &qd).clone();
            let cmdh = coriolis(&mdh_model, &mut dm, &q, &qd).clone();
            assert!((&cstd - &cmdh).abs().max() < 1e-10 * cstd.abs().max().max(1.0), "n={n} C");
            let tstd = rnea(&std_model, &mut ds, &q, &qd, &qdd).to_vec();
            let tmdh = rnea(&mdh_model, &mut dm, &q, &qd, &qdd).to_vec();
            assert_vector(&format!("n={n} τ"), &tmdh, &tstd, 1e-10);
        }
    }
}

#[test]
fn six_inertia_values_are_in_the_toolbox_order() {
    // [Ixx, Iyy, Izz, Ixy, Iyz, Ixz]; modified DH: link frame = the body frame
    let m = dh::parse_dh(
        "convention = \"modified\"\n[[links]]\nmass = 2.0\ncom = [0.1, 0.2, 0.3]\ninertia = [2.0, 2.5, 3.0, 0.1, 0.2, 0.3]\n",
    )
    .unwrap();
    let y = m.body_inertia(0);
    assert_eq!(y.mass, 2.0);
    assert!((y.com() - Vector3::new(0.1, 0.2, 0.3)).norm() < 1e-15);
    let want = Matrix3::new(2.0, 0.1, 0.3, 0.1, 2.5, 0.2, 0.3, 0.2, 3.0);
    assert!((y.inertia_com() - want).abs().max() < 1e-14, "{}", y.inertia_com());
}

#[test]
fn defaults_and_names() {
    let m = dh::parse_dh("convention = \"standard\"\n[[links]]\na = 1.0\n[[links]]\nname = \"forearm\"\njoint_name = \"elbow\"\njoint = \"prismatic\"\nqlim = [0.0, 0.5]\nvelocity_limit = 2.0\neffort_limit = 30.0\n").unwrap();
    assert_eq!(m.name(), "dh");
    assert_eq!(m.gravity(), Vector3::new(0.0, 0.0, -9.81));
    assert_eq!(m.joint(0).name, "joint1");
    assert_eq!(m.joint(0).child_link, "link1");
    assert_eq!(m.joint(0).parent_link, "base");
    assert!(m.joint(0).continuous && !m.joint(0).limits.is_bounded());
    let j = m.joint(1);
    assert_eq!((j.name.as_str(), j.child_link.as_str(), j.parent_link.as_str()), ("elbow", "forearm", "link1"));
    assert_eq!(j.kind, JointKind::Prismatic);
    assert!(!j.continuous);
    assert_eq!((j.limits.lower, j.limits.upper, j.limits.velocity, j.limits.effort), (0.0, 0.5, 2.0, 30.0));
    assert!(j.drive.is_none());
    let names: Vec<&str> = m.frames().iter().map(|f| f.name.as_str()).collect();
    assert_eq!(names, ["base", "link1", "forearm"]);
    let g = dh::parse_dh("convention = \"standard\"\ngravity = [0.0, -9.80665, 0.0]\n[[links]]\n").unwrap();
    assert_eq!(g.gravity(), Vector3::new(0.0, -9.80665, 0.0));
}

// ---------------------------------------------------------------------------------------
// Rejected input: the message names the key, and the line where the file shows it

const HEAD: &str = "name = \"t\"\nconvention = \"standard\"\n"; // lines 1–2

fn reject(body: &str) -> InputError {
    let text = format!("{HEAD}{body}");
    match dh::parse_dh(&text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e,
    }
}

#[track_caller]
fn expect(body: &str, item: &str, line: Option<usize>, says: &str) {
    let e = reject(body);
    assert_eq!(e.item, item, "item of {e}");
    assert_eq!(e.line, line, "line of {e}");
    assert!(e.message.contains(says), "message of {e}: expected it to say {says:?}");
    let shown = e.to_string();
    assert!(shown.contains(item), "{shown}");
    if let Some(l) = line {
        assert!(shown.starts_with(&format!("line {l}: ")), "{shown}");
    }
}

#[test]
fn unknown_keys_are_rejected_with_key_and_line() {
    expect("colour = \"red\"\n[[links]]\n", "colour", Some(3), "unknown field `colour`");
    expect("[[links]]\na = 1.0\nmas = 2.0\n", "links[0].mas", Some(5), "unknown field `mas`");
    expect("[[links]]\n[[links]]\nlenght = 2.0\n", "links[1].lenght", Some(5), "unknown field `lenght`");
    expect(
        "[[links]]\n[links.drive]\ngear_ratio = 2.0\nratio = 3.0\n",
        "links[0].drive.ratio",
        Some(6),
        "unknown field `ratio`",
    );
    expect("base = { xyz = [0.0, 0.0, 0.0], roll = 1.0 }\n[[links]]\n", "base.roll", Some(3), "unknown field `roll`");
    expect("tool = { name = \"t\", offset = 1.0 }\n[[links]]\n", "tool.offset", Some(3), "unknown field `offset`");
}

#[test]
fn wrong_types_and_shapes_are_rejected() {
    expect("[[links]]\nmass = \"heavy\"\n", "links[0].mass", Some(4), "invalid type");
    expect("[[links]]\ncom = [0.0, 0.0]\n", "links[0].com", Some(4), "length 3");
    expect("[[links]]\nqlim = [0.0, \"x\"]\n", "links[0].qlim", Some(4), "invalid type");
    expect("gravity = 9.81\n[[links]]\n", "gravity", Some(3), "invalid type");
    expect("[[links]]\njoint = \"spherical\"\n", "links[0].joint", Some(4), "unknown variant `spherical`");
    expect("[[links]]\ninertia = [1.0, 2.0]\n", "links[0].inertia", Some(4), "expected 3 numbers");
    expect("[[links]]\n[links.drive]\nrotor_inertia = 1e-4\n", "links[0].drive", Some(4), "missing field `gear_ratio`");
}

#[test]
fn bad_values_are_rejected() {
    expect("[[links]]\na = 0.3\nmass = -1.0\n", "links[0].mass", Some(5), "expected a mass ≥ 0");
    // a broken triangle inequality loads with a warning by default, and is refused when strict
    let triangle = "convention = \"standard\"\n[[links]]\nmass = 1.0\ninertia = [1.0, 1.0, 3.0]\n";
    let m = dh::parse_dh(triangle).unwrap();
    assert_eq!(m.warnings().len(), 1);
    let w = &m.warnings()[0];
    assert_eq!((w.item.as_str(), w.line), ("links[0].inertia", Some(4)));
    assert!(w.message.contains("triangle inequality") && w.message.contains("inertia_check"), "{w}");
    let e = dh::parse_dh_checked(triangle, InertiaCheck::Strict).unwrap_err();
    assert_eq!((e.item.as_str(), e.line), ("links[0].inertia", Some(4)));
    assert!(e.message.contains("triangle inequality") && e.message.contains("inertia_check"), "{e}");
    // which a table that lumps a rotor into the link waives
    let lumped = format!("{triangle}inertia_check = \"semidefinite\"\n");
    assert!(dh::parse_dh_checked(&lumped, InertiaCheck::Strict).unwrap().warnings().is_empty());
    expect(
        "[[links]]\nmass = 1.0\ninertia = [1.0, -1.0, 1.0]\n",
        "links[0].inertia",
        Some(5),
        "positive semi-definite",
    );
    expect(
        "[[links]]\nmass = 1.0\ninertia = [1.0, -1.0, 1.0]\ninertia_check = \"semidefinite\"\n",
        "links[0].inertia",
        Some(5),
        "positive semi-definite",
    );
    expect("[[links]]\n\n[[links]]\nqlim = [1.0, -1.0]\n", "links[1].qlim", Some(6), "lower ≤ upper");
    expect("[[links]]\nvelocity_limit = -2.0\n", "links[0].velocity_limit", Some(4), "≥ 0");
    expect(
        "[[links]]\n[links.drive]\nrotor_inertia = 1e-4\ngear_ratio = 0.0\n",
        "links[0].drive.gear_ratio",
        Some(6),
        "non-zero",
    );
    expect(
        "[[links]]\n[links.drive]\ngear_ratio = 10.0\ncoulomb_neg = 0.2\n",
        "links[0].drive.coulomb_neg",
        Some(6),
        "≤ 0",
    );
    expect(
        "[[links]]\nname = \"arm\"\n[[links]]\nname = \"arm\"\n",
        "links[1].name",
        Some(6),
        "duplicate frame name 'arm'",
    );
    expect("[[links]]\nname = \"base\"\n", "links[0].name", Some(4), "duplicate frame name 'base'");
    expect(
        "[[links]]\njoint_name = \"j\"\n[[links]]\njoint_name = \"j\"\n",
        "links[1].joint_name",
        Some(6),
        "duplicate joint name",
    );
}

#[test]
fn nan_and_infinity_are_rejected() {
    expect("[[links]]\na = nan\n", "links[0].a", Some(4), "finite");
    expect("[[links]]\nmass = nan\n", "links[0].mass", Some(4), "finite");
    expect("[[links]]\ntheta = inf\n", "links[0].theta", Some(4), "finite");
    expect("[[links]]\ncom = [0.0, nan, 0.0]\n", "links[0].com", Some(4), "finite");
    expect("[[links]]\ninertia = [1.0, nan, 1.0]\n", "links[0].inertia", Some(4), "finite");
    expect("[[links]]\nqlim = [-inf, 1.0]\n", "links[0].qlim", Some(4), "finite");
    expect("gravity = [0.0, 0.0, nan]\n[[links]]\n", "gravity", Some(3), "finite");
    expect("base = { rpy = [nan, 0.0, 0.0] }\n[[links]]\n", "base.rpy", Some(3), "finite");
    expect("[[links]]\n[links.drive]\ngear_ratio = nan\n", "links[0].drive.gear_ratio", Some(5), "finite");
}

#[test]
fn missing_links_and_bad_conventions_are_rejected() {
    expect("", "links", None, "at least one [[links]]");
    let e = dh::parse_dh("name = \"t\"\nconvention = \"craig\"\n[[links]]\n").unwrap_err();
    assert_eq!((e.item.as_str(), e.line), ("convention", Some(2)), "{e}");
    assert!(e.message.contains("unknown variant `craig`") && e.message.contains("standard"), "{e}");
    let e = dh::parse_dh("name = \"t\"\n[[links]]\n").unwrap_err();
    assert!(e.message.contains("missing field `convention`"), "{e}");
    assert_eq!((e.item.as_str(), e.line), ("", None), "{e}");
    let e = dh::parse_dh("convention = \"standard\"\nbase = { xyz = [0.0, 0.0, 0.0] }\n[[links]]\nmas = 1.0\n")
        .unwrap_err();
    assert_eq!((e.item.as_str(), e.line), ("links[0].mas", Some(4)), "{e}");
}

#[test]
fn load_dh_names_the_file() {
    let dir = std::env::temp_dir().join(format!("servolab-dh-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    std::fs::write(&path, "convention = \"standard\"\n[[links]]\nmass = -3.0\n").unwrap();
    match dh::load_dh(&path) {
        Err(Error::Input(e)) => {
            assert_eq!(e.file.as_deref(), Some(path.as_path()));
            assert!(
                e.to_string()
                    .starts_with(&format!("{}:3: links[0].mass: expected a mass ≥ 0 kg, found -3", path.display())),
                "{e}"
            );
        }
        other => panic!("expected an input error, got {other:?}"),
    }
    match dh::load_dh(&dir.join("missing.toml")) {
        Err(e @ Error::Io { .. }) => assert!(e.is_input() && e.to_string().contains("missing.toml"), "{e}"),
        other => panic!("expected an I/O error, got {other:?}"),
    }
    std::fs::remove_dir_all(&dir).ok();
}

// ---------------------------------------------------------------------------------------
// Built-ins and their copies in examples/

fn examples_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

#[test]
fn examples_are_the_builtin_files() {
    for name in builtin::NAMES {
        let path = examples_dir().join(format!("{name}.toml"));
        let copy = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            copy == builtin::source(name).unwrap().as_bytes(),
            "{} differs from the built-in {name}",
            path.display()
        );
        let from_file = dh::load_dh(&path).unwrap();
        assert_eq!(from_file.name(), *name);
        assert_eq!(from_file.nv(), builtin_model(name).nv());
    }
}

#[test]
fn unknown_builtin_lists_the_known_ones() {
    let e = builtin::load("puma600").unwrap_err();
    assert!(e.message.contains("puma600"), "{e}");
    for name in builtin::NAMES {
        assert!(e.message.contains(name), "{e}");
        assert!(builtin::load(name).is_ok());
    }
    assert!(builtin::source("puma600").is_none());
}
