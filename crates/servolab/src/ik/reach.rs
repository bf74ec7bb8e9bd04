//! A proven bound on the positions a frame can take: [`ReachBall`].

use crate::kinematics::forward_kinematics;
use crate::model::{JointKind, Model};
use crate::spatial::Vec3;
use crate::Data;
use nalgebra::DMatrix;

/// A ball that holds every position of a frame: |p(q) − center| ≤ radius for every q
/// within the limits.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ReachBall {
    /// Centre [m, world]: a point fixed to the base, on the axis of `joint` when revolute.
    pub center: Vec3,
    /// Radius [m]; infinite when a prismatic joint of the chain is unbounded.
    pub radius: f64,
    /// The chain's first joint (`None`: the frame is fixed to the base).
    pub joint: Option<usize>,
}

/// The [`ReachBall`] of frame `frame`. Each revolute joint's axis carries an anchor point
/// c_i, fixed both in its parent body and in its own; consecutive anchors and the frame
/// origin p_f lie on one rigid body, so the triangle inequality bounds
///
/// ```text
/// |p_f(q) − c_1| ≤ Σ_i |c_{i+1} − c_i| + |p_f − c_n| + Σ prismatic travel
/// ```
///
/// for every choice of the c_i on their axes (a prismatic joint's anchor is its body's
/// origin at `q`, plus its largest travel from there). The sum is convex in the positions
/// of the anchors along the axes; iteratively reweighted least squares (Weiszfeld's
/// method) makes it small — on the Puma 560 it takes c_1 to the shoulder and the radius
/// near the arm's stretched length, where the sum of the link offsets (c_i at the joint
/// origins, where it starts) would be 1.9 × that. Any choice is a valid bound. Leaves
/// `data` at [`forward_kinematics`] of `q`.
pub(crate) fn reach_ball(model: &Model, data: &mut Data, frame: usize, q: &[f64]) -> ReachBall {
    forward_kinematics(model, data, q);
    let f = &model.frames()[frame];
    let p_f = data.frame_pose[frame].trans;
    let mut chain = Vec::new();
    let mut j = f.body;
    while let Some(i) = j {
        chain.push(i);
        j = model.parent(i);
    }
    chain.reverse();
    let Some(&first) = chain.first() else {
        return ReachBall { center: p_f, radius: 0.0, joint: None };
    };
    // anchors a_k = o_k + t_k u_k (t_k free for revolute joints), then p_f; travel aside
    let mut origin: Vec<Vec3> = Vec::with_capacity(chain.len() + 1);
    let mut dir: Vec<Option<Vec3>> = Vec::with_capacity(chain.len() + 1);
    let mut travel = 0.0;
    for &i in &chain {
        let pose = data.body_pose[i];
        origin.push(pose.trans);
        let joint = &model.joints()[i];
        if joint.kind == JointKind::Revolute {
            dir.push(Some(pose.rot.column(2).into()));
        } else {
            dir.push(None);
            travel += (joint.limits.upper - q[i]).max(q[i] - joint.limits.lower);
        }
    }
    origin.push(p_f);
    dir.push(None);
    let var: Vec<Option<usize>> = dir
        .iter()
        .scan(0, |n, d| {
            Some(d.map(|_| {
                *n += 1;
                *n - 1
            }))
        })
        .collect();
    let nvar = var.iter().flatten().count();
    let point = |k: usize, t: &[f64]| match (dir[k], var[k]) {
        (Some(u), Some(v)) => origin[k] + u * t[v],
        _ => origin[k],
    };
    let sum = |t: &[f64]| (0..chain.len()).map(|k| (point(k + 1, t) - point(k, t)).norm()).sum::<f64>();

    let mut t = vec![0.0; nvar];
    let mut best = (sum(&t), t.clone());
    let mut last = best.0;
    let floor = 1e-12 * best.0.max(1e-6);
    for _ in 0..200 {
        if nvar == 0 || !best.0.is_finite() {
            break;
        }
        // minimise Σ_k w_k |r_k(t)|², w_k = 1 / |r_k| at the current t
        let mut h = DMatrix::<f64>::zeros(nvar, nvar);
        let mut g = nalgebra::DVector::<f64>::zeros(nvar);
        for k in 0..chain.len() {
            let r = point(k + 1, &t) - point(k, &t);
            let w = 1.0 / r.norm().max(floor);
            // r = c + Σ_v G_v t_v, c = o_{k+1} − o_k, G = u_{k+1} for k + 1, −u_k for k
            let c = origin[k + 1] - origin[k];
            let cols: [(Option<usize>, Vec3); 2] =
                [(var[k + 1], dir[k + 1].unwrap_or_else(Vec3::zeros)), (var[k], -dir[k].unwrap_or_else(Vec3::zeros))];
            for &(va, ga) in &cols {
                let Some(a) = va else { continue };
                g[a] -= w * ga.dot(&c);
                for &(vb, gb) in &cols {
                    if let Some(b) = vb {
                        h[(a, b)] += w * ga.dot(&gb);
                    }
                }
            }
        }
        let ridge = 1e-12 * h.trace() / nvar as f64 + f64::MIN_POSITIVE;
        for a in 0..nvar {
            h[(a, a)] += ridge;
        }
        let Some(ch) = h.cholesky() else { break };
        let next = ch.solve(&g);
        t.copy_from_slice(next.as_slice());
        let s = sum(&t);
        let change = (last - s).abs();
        last = s;
        if s < best.0 {
            best = (s, t.clone());
        }
        if change <= 1e-15 * s {
            break;
        }
    }
    let (radius, t) = best;
    ReachBall { center: point(0, &t), radius: radius + travel, joint: Some(first) }
}
