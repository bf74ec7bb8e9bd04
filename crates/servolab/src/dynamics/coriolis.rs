//! The Christoffel Coriolis matrix C(q, q̇).
//!
//! Echeandia & Wensing, "Numerical methods to compute the Coriolis matrix and Christoffel
//! symbols for rigid-body systems", J. Comput. Nonlinear Dynam. 16(9), 2021: with world
//! Jacobian columns S_j, their rates Ṡ_j = v_j × S_j and the body matrix
//! B(I, v) = ½ (v×* I − I v× + (I v)×̄), where (f ×̄) u = u ×* f,
//! C = Σ_k J_kᵀ (I_k J̇_k + B_k J_k); grouped by subtrees,
//! C_ij = S_iᵀ (Iᶜ Ṡ_j + Bᶜ S_j) with the composites Iᶜ, Bᶜ of the deeper of i, j.

use super::{body_pose_and_axis, check_len};
use crate::model::{Model, NO_PARENT};
use crate::spatial::{skew, Motion};
use crate::Data;
use nalgebra::{DMatrix, Matrix3, Matrix6};

/// Computes the Christoffel-symbol Coriolis matrix C(q, q̇) (docs/theory.md §1), so that
/// Ḋ − 2C is skew-symmetric and C q̇ = rnea(q, q̇, 0) − g(q). `q`, `qd`: len `model.nv()`.
/// Result in `data.coriolis`. Allocation-free.
pub fn coriolis<'a>(model: &Model, data: &'a mut Data, q: &[f64], qd: &[f64]) -> &'a DMatrix<f64> {
    check_len(model, "q", q);
    check_len(model, "qd", qd);
    let n = model.nv();
    // forward: velocities, Ṡ, world inertias and body matrices B(I, v)
    for i in 0..n {
        body_pose_and_axis(model, data, i, q[i]);
        let p = model.parents[i];
        let vp = if p == NO_PARENT { Motion::zero() } else { data.v[p] };
        let v = vp + data.s[i].scaled(qd[i]);
        data.ds[i] = v.cross(&data.s[i]);
        let y = model.body_inertias[i].transformed(&data.body_pose[i]);
        let im = y.to_matrix();
        data.b[i] = body_coriolis(&im, &v);
        data.ia[i] = im;
        data.v[i] = v;
    }
    // backward: composites; column i of the subtree block, then row i against ancestors
    for i in (0..n).rev() {
        let s = data.s[i].to_vector();
        let ds = data.ds[i].to_vector();
        // col_i = Iᶜ_i Ṡ_i + Bᶜ_i S_i : C_ki = S_k · col_i for k = i and its ancestors
        data.pa[i] = data.ia[i] * ds + data.b[i] * s;
        // C_ij for j in i's subtree (j ≥ i): S_i · col_j
        for j in i..model.subtree_end[i] {
            data.coriolis[(i, j)] = s.dot(&data.pa[j]);
        }
        // C_ij for j an ancestor of i: (Iᶜ_i S_i)·Ṡ_j + (Bᶜ_iᵀ S_i)·S_j
        let r1 = data.ia[i] * s;
        let r2 = data.b[i].tr_mul(&s);
        let mut j = model.parents[i];
        while j != NO_PARENT {
            data.coriolis[(i, j)] = r1.dot(&data.ds[j].to_vector()) + r2.dot(&data.s[j].to_vector());
            j = model.parents[j];
        }
        let p = model.parents[i];
        if p != NO_PARENT {
            let (ia, b) = (data.ia[i], data.b[i]);
            data.ia[p] += ia;
            data.b[p] += b;
        }
    }
    // entries of joints on different branches are zero
    for i in 0..n {
        for j in model.subtree_end[i]..n {
            data.coriolis[(i, j)] = 0.0;
            data.coriolis[(j, i)] = 0.0;
        }
    }
    &data.coriolis
}

/// B(I, v) = ½ (v×* I − I v× + (I v)×̄) in `[lin; ang]` coordinates.
fn body_coriolis(im: &Matrix6<f64>, v: &Motion) -> Matrix6<f64> {
    let mut vx = Matrix6::zeros(); // v× : [[ [ω], [v] ], [0, [ω]]]
    let w = skew(&v.ang);
    let l = skew(&v.lin);
    vx.fixed_view_mut::<3, 3>(0, 0).copy_from(&w);
    vx.fixed_view_mut::<3, 3>(0, 3).copy_from(&l);
    vx.fixed_view_mut::<3, 3>(3, 3).copy_from(&w);
    let vxf = -vx.transpose(); // v×*
    let h = im * v.to_vector(); // momentum (f; n)
    let fl: Matrix3<f64> = skew(&nalgebra::Vector3::new(h[0], h[1], h[2]));
    let nn: Matrix3<f64> = skew(&nalgebra::Vector3::new(h[3], h[4], h[5]));
    let mut fbar = Matrix6::zeros(); // (f ×̄) : [[0, −[f]], [−[f], −[n]]]
    fbar.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-fl));
    fbar.fixed_view_mut::<3, 3>(3, 0).copy_from(&(-fl));
    fbar.fixed_view_mut::<3, 3>(3, 3).copy_from(&(-nn));
    0.5 * (vxf * im - im * vx + fbar)
}
