//! 6-D spatial algebra: rigid transforms, motion and force vectors, rigid-body inertia.
//!
//! Conventions (Featherstone, *Rigid Body Dynamics Algorithms*, ch. 2, in Plücker
//! coordinates about a frame's origin):
//! - a [`Motion`] is (ω, v): angular velocity and the linear velocity of the body point that
//!   coincides with the frame origin;
//! - a [`Force`] is (n, f): moment about the frame origin and the force;
//! - a [`Transform`] is the pose of a child frame in a parent frame:
//!   `x_parent = rot · x_child + trans`.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// A 3-vector of `f64`.
pub type Vec3 = Vector3<f64>;
/// A 3×3 matrix of `f64`.
pub type Mat3 = Matrix3<f64>;

/// The skew-symmetric matrix `[v]` such that `[v] x = v × x`.
#[inline]
pub fn skew(v: &Vec3) -> Mat3 {
    Mat3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

/// Pose of a child frame in a parent frame: `x_parent = rot · x_child + trans`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Rotation matrix from child to parent coordinates.
    pub rot: Mat3,
    /// Position of the child origin in the parent frame [m].
    pub trans: Vec3,
}

impl Default for Transform {
    fn default() -> Self {
        Self::identity()
    }
}

impl Transform {
    /// The identity transform.
    #[inline]
    pub fn identity() -> Self {
        Self { rot: Mat3::identity(), trans: Vec3::zeros() }
    }

    /// A transform from a rotation and a translation.
    #[inline]
    pub fn new(rot: Mat3, trans: Vec3) -> Self {
        Self { rot, trans }
    }

    /// A pure translation.
    #[inline]
    pub fn translation(x: f64, y: f64, z: f64) -> Self {
        Self { rot: Mat3::identity(), trans: Vec3::new(x, y, z) }
    }

    /// A pure rotation.
    #[inline]
    pub fn rotation(rot: Mat3) -> Self {
        Self { rot, trans: Vec3::zeros() }
    }

    /// URDF's `<origin xyz rpy>`: `R = Rz(yaw) · Ry(pitch) · Rx(roll)`, then the translation.
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Self { rot: rot_rpy(rpy[0], rpy[1], rpy[2]), trans: Vec3::new(xyz[0], xyz[1], xyz[2]) }
    }

    /// Composition `self ∘ other`: the pose of `other`'s child in `self`'s parent frame.
    #[inline]
    pub fn compose(&self, other: &Transform) -> Transform {
        Transform { rot: self.rot * other.rot, trans: self.rot * other.trans + self.trans }
    }

    /// The inverse transform.
    #[inline]
    pub fn inverse(&self) -> Transform {
        let rt = self.rot.transpose();
        Transform { rot: rt, trans: -(rt * self.trans) }
    }

    /// Maps a point from child to parent coordinates.
    #[inline]
    pub fn act_point(&self, p: &Vec3) -> Vec3 {
        self.rot * p + self.trans
    }

    /// Expresses a motion given in child coordinates in parent coordinates.
    #[inline]
    pub fn act_motion(&self, m: &Motion) -> Motion {
        let w = self.rot * m.ang;
        Motion { ang: w, lin: self.rot * m.lin + self.trans.cross(&w) }
    }

    /// Expresses a motion given in parent coordinates in child coordinates.
    #[inline]
    pub fn inv_act_motion(&self, m: &Motion) -> Motion {
        let rt = self.rot.transpose();
        Motion { ang: rt * m.ang, lin: rt * (m.lin - self.trans.cross(&m.ang)) }
    }

    /// Expresses a force given in child coordinates in parent coordinates.
    #[inline]
    pub fn act_force(&self, f: &Force) -> Force {
        let lin = self.rot * f.lin;
        Force { ang: self.rot * f.ang + self.trans.cross(&lin), lin }
    }

    /// Expresses a rigid-body inertia given in child coordinates in parent coordinates.
    #[inline]
    pub fn act_inertia(&self, y: &Inertia) -> Inertia {
        // I_O' = R I_O Rᵀ − u pᵀ − p uᵀ − m p pᵀ + (2 u·p + m p·p) 1,  u = R h;  h' = u + m p.
        // With w = u + ½ m p: u pᵀ + p uᵀ + m p pᵀ = w pᵀ + p wᵀ and 2 u·p + m p·p = 2 w·p.
        let r = &self.rot;
        let p = &self.trans;
        let u = r * y.h;
        let a = r * y.rot; // R I_O
        let mp = y.mass * p;
        let w = u + 0.5 * mp;
        let diag = 2.0 * w.dot(p);
        // the six entries of the symmetric result: (A Rᵀ)_ij = Σ_k A_ik R_jk
        let e = |i: usize, j: usize| {
            a[(i, 0)] * r[(j, 0)] + a[(i, 1)] * r[(j, 1)] + a[(i, 2)] * r[(j, 2)] - (w[i] * p[j] + p[i] * w[j])
        };
        let (xx, yy, zz) = (e(0, 0) + diag, e(1, 1) + diag, e(2, 2) + diag);
        let (xy, xz, yz) = (e(0, 1), e(0, 2), e(1, 2));
        Inertia { mass: y.mass, h: u + mp, rot: Mat3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz) }
    }

    /// The 3-vector `[roll, pitch, yaw]` of the rotation, as URDF's rpy.
    pub fn rpy(&self) -> [f64; 3] {
        rpy_of(&self.rot)
    }
}

/// `Rz(yaw) · Ry(pitch) · Rx(roll)`, URDF's fixed-axis roll–pitch–yaw.
pub fn rot_rpy(roll: f64, pitch: f64, yaw: f64) -> Mat3 {
    let (sr, cr) = roll.sin_cos();
    let (sp, cp) = pitch.sin_cos();
    let (sy, cy) = yaw.sin_cos();
    Mat3::new(
        cy * cp,
        cy * sp * sr - sy * cr,
        cy * sp * cr + sy * sr,
        sy * cp,
        sy * sp * sr + cy * cr,
        sy * sp * cr - cy * sr,
        -sp,
        cp * sr,
        cp * cr,
    )
}

/// Roll, pitch, yaw of a rotation matrix (inverse of [`rot_rpy`]; pitch in [−π/2, π/2]).
pub fn rpy_of(r: &Mat3) -> [f64; 3] {
    let pitch = (-r[(2, 0)]).atan2((r[(0, 0)].powi(2) + r[(1, 0)].powi(2)).sqrt());
    if (r[(0, 0)].abs() + r[(1, 0)].abs()) < 1e-12 {
        // gimbal lock: put all of the rotation about z into roll
        let roll = (r[(0, 1)] * pitch.signum()).atan2(r[(1, 1)]);
        return [roll, pitch, 0.0];
    }
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    let yaw = r[(1, 0)].atan2(r[(0, 0)]);
    [roll, pitch, yaw]
}

/// Rotation about the z axis by `angle` [rad].
#[inline]
pub fn rot_z(angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Rotation about the x axis by `angle` [rad].
#[inline]
pub fn rot_x(angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    Mat3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// Rotation about the y axis by `angle` [rad].
#[inline]
pub fn rot_y(angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    Mat3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// Rotation by `angle` about the unit vector `axis` (Rodrigues).
pub fn rot_axis_angle(axis: &Vec3, angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    let k = skew(axis);
    Mat3::identity() + s * k + (1.0 - c) * (k * k)
}

/// `+`, `+=` and `-` on the two 3-vector halves of a spatial vector.
macro_rules! linear_ops {
    ($t:ident) => {
        impl std::ops::Add for $t {
            type Output = $t;
            #[inline]
            fn add(self, o: $t) -> $t {
                $t { ang: self.ang + o.ang, lin: self.lin + o.lin }
            }
        }

        impl std::ops::AddAssign for $t {
            #[inline]
            fn add_assign(&mut self, o: $t) {
                self.ang += o.ang;
                self.lin += o.lin;
            }
        }

        impl std::ops::Sub for $t {
            type Output = $t;
            #[inline]
            fn sub(self, o: $t) -> $t {
                $t { ang: self.ang - o.ang, lin: self.lin - o.lin }
            }
        }
    };
}

/// A body's inertia held as mass, centre of mass and the tensor about the centre of mass
/// (the form that is cheapest to carry into the world frame each call).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyInertia {
    /// Mass [kg].
    pub mass: f64,
    /// Centre of mass [m].
    pub com: Vec3,
    /// Inertia tensor about the centre of mass [kg·m²] (symmetric).
    pub icom: Mat3,
}

impl BodyInertia {
    /// From the origin-based form.
    pub fn from_inertia(y: &Inertia) -> Self {
        Self { mass: y.mass, com: y.com(), icom: y.inertia_com() }
    }

    /// The inertia seen in the parent frame of `x`, origin-based:
    /// c' = R c + p, I_O' = R I_C Rᵀ + m (|c'|² 1 − c' c'ᵀ), h' = m c'.
    #[inline]
    pub fn transformed(&self, x: &Transform) -> Inertia {
        let r = &x.rot;
        let c = r * self.com + x.trans;
        let h = self.mass * c;
        let a = r * self.icom;
        let cc = h.dot(&c);
        let e =
            |i: usize, j: usize| a[(i, 0)] * r[(j, 0)] + a[(i, 1)] * r[(j, 1)] + a[(i, 2)] * r[(j, 2)] - h[i] * c[j];
        let (xx, yy, zz) = (e(0, 0) + cc, e(1, 1) + cc, e(2, 2) + cc);
        let (xy, xz, yz) = (e(0, 1), e(0, 2), e(1, 2));
        Inertia { mass: self.mass, h, rot: Mat3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz) }
    }
}

/// A spatial motion vector (ω, v) [rad/s, m/s] (or its time derivative).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Motion {
    /// Angular part ω.
    pub ang: Vec3,
    /// Linear part v (of the point at the frame origin).
    pub lin: Vec3,
}

impl Motion {
    /// The zero motion.
    #[inline]
    pub fn zero() -> Self {
        Self { ang: Vec3::zeros(), lin: Vec3::zeros() }
    }

    /// Spatial cross product for motions, `self × m`.
    #[inline]
    pub fn cross(&self, m: &Motion) -> Motion {
        Motion { ang: self.ang.cross(&m.ang), lin: self.ang.cross(&m.lin) + self.lin.cross(&m.ang) }
    }

    /// Spatial cross product for forces, `self ×* f`.
    #[inline]
    pub fn cross_force(&self, f: &Force) -> Force {
        Force { ang: self.ang.cross(&f.ang) + self.lin.cross(&f.lin), lin: self.ang.cross(&f.lin) }
    }

    /// The power pairing `self · f`.
    #[inline]
    pub fn dot(&self, f: &Force) -> f64 {
        self.ang.dot(&f.ang) + self.lin.dot(&f.lin)
    }

    /// `self` times a scalar.
    #[inline]
    pub fn scaled(&self, s: f64) -> Motion {
        Motion { ang: self.ang * s, lin: self.lin * s }
    }

    /// As a 6-vector `[v; ω]` (linear first, Pinocchio's order).
    #[inline]
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(self.lin.x, self.lin.y, self.lin.z, self.ang.x, self.ang.y, self.ang.z)
    }
}

linear_ops!(Motion);

/// A spatial force vector (n, f) [N·m, N].
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Force {
    /// Moment about the frame origin.
    pub ang: Vec3,
    /// Force.
    pub lin: Vec3,
}

impl Force {
    /// The zero force.
    #[inline]
    pub fn zero() -> Self {
        Self { ang: Vec3::zeros(), lin: Vec3::zeros() }
    }

    /// As a 6-vector `[f; n]` (linear first, Pinocchio's order).
    #[inline]
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(self.lin.x, self.lin.y, self.lin.z, self.ang.x, self.ang.y, self.ang.z)
    }
}

linear_ops!(Force);

/// Rigid-body spatial inertia about a frame's origin, in that frame's coordinates.
///
/// Stored as mass `m` [kg], first moment `h = m c` [kg·m] (c: centre of mass) and the
/// rotational inertia about the frame origin `I_O = I_C − m [c]²` [kg·m²].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// Mass [kg].
    pub mass: f64,
    /// First moment of mass `m c` [kg·m].
    pub h: Vec3,
    /// Rotational inertia about the frame origin [kg·m²] (symmetric).
    pub rot: Mat3,
}

impl Default for Inertia {
    fn default() -> Self {
        Self::zero()
    }
}

impl Inertia {
    /// No mass.
    #[inline]
    pub fn zero() -> Self {
        Self { mass: 0.0, h: Vec3::zeros(), rot: Mat3::zeros() }
    }

    /// From mass [kg], centre of mass [m] and the inertia tensor about the centre of mass
    /// [kg·m²], all in the frame's coordinates.
    pub fn from_com(mass: f64, com: Vec3, inertia_com: Mat3) -> Self {
        let h = mass * com;
        Self { mass, h, rot: inertia_com - mass * skew(&com) * skew(&com) }
    }

    /// Centre of mass [m] (the origin for a massless body).
    pub fn com(&self) -> Vec3 {
        if self.mass > 0.0 {
            self.h / self.mass
        } else {
            Vec3::zeros()
        }
    }

    /// Rotational inertia about the centre of mass [kg·m²].
    pub fn inertia_com(&self) -> Mat3 {
        let c = self.com();
        self.rot + self.mass * skew(&c) * skew(&c)
    }

    /// Momentum `I v`.
    #[inline]
    pub fn apply(&self, v: &Motion) -> Force {
        Force { ang: self.rot * v.ang + self.h.cross(&v.lin), lin: self.mass * v.lin - self.h.cross(&v.ang) }
    }

    /// The 6×6 matrix in `[lin; ang]` ordering (Pinocchio's).
    pub fn to_matrix(&self) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        let hx = skew(&self.h);
        for i in 0..3 {
            m[(i, i)] = self.mass;
            for j in 0..3 {
                m[(i, 3 + j)] = -hx[(i, j)];
                m[(3 + i, j)] = hx[(i, j)];
                m[(3 + i, 3 + j)] = self.rot[(i, j)];
            }
        }
        m
    }
}

impl std::ops::Add for Inertia {
    type Output = Inertia;
    #[inline]
    fn add(self, o: Inertia) -> Inertia {
        Inertia { mass: self.mass + o.mass, h: self.h + o.h, rot: self.rot + o.rot }
    }
}

impl std::ops::AddAssign for Inertia {
    #[inline]
    fn add_assign(&mut self, o: Inertia) {
        self.mass += o.mass;
        self.h += o.h;
        self.rot += o.rot;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample_transform() -> Transform {
        Transform::from_xyz_rpy([0.3, -0.2, 0.5], [0.4, -1.1, 2.3])
    }

    #[test]
    fn rpy_round_trip() {
        let r = rot_rpy(0.4, -1.1, 2.3);
        let rpy = rpy_of(&r);
        assert!((rot_rpy(rpy[0], rpy[1], rpy[2]) - r).norm() < 1e-12);
        // Rz·Ry·Rx order, checked against the elementary rotations
        let r2 = rot_z(2.3) * rot_y(-1.1) * rot_x(0.4);
        assert!((r - r2).norm() < 1e-15);
    }

    #[test]
    fn inertia_transform_matches_6x6_congruence() {
        // X* I X⁻¹ with the 6×6 Plücker matrices (Featherstone eq. 2.66)
        let x = sample_transform();
        let y = Inertia::from_com(
            2.5,
            Vec3::new(0.1, -0.05, 0.2),
            Mat3::new(0.3, 0.01, -0.02, 0.01, 0.25, 0.03, -0.02, 0.03, 0.2),
        );
        let mut xm = Matrix6::zeros(); // motion transform child -> parent, [lin; ang]
        let px = skew(&x.trans);
        for i in 0..3 {
            for j in 0..3 {
                xm[(i, j)] = x.rot[(i, j)];
                xm[(3 + i, 3 + j)] = x.rot[(i, j)];
            }
        }
        let pr = px * x.rot;
        for i in 0..3 {
            for j in 0..3 {
                xm[(i, 3 + j)] = pr[(i, j)];
            }
        }
        let xinv = xm.try_inverse().unwrap();
        let expected = xinv.transpose() * y.to_matrix() * xinv;
        let got = x.act_inertia(&y).to_matrix();
        assert!((expected - got).norm() < 1e-12, "{expected} vs {got}");
    }

    #[test]
    fn motion_and_force_actions_are_consistent() {
        let x = sample_transform();
        let m = Motion { ang: Vec3::new(0.1, 0.2, -0.3), lin: Vec3::new(1.0, -2.0, 0.5) };
        let f = Force { ang: Vec3::new(-0.4, 0.7, 0.2), lin: Vec3::new(3.0, 1.0, -1.0) };
        let back = x.inv_act_motion(&x.act_motion(&m));
        assert!((back - m).to_vector().norm() < 1e-14);
        // power is frame invariant
        assert!((x.act_motion(&m).dot(&x.act_force(&f)) - m.dot(&f)).abs() < 1e-13);
        // composition
        let y = Transform::from_xyz_rpy([-0.1, 0.4, 0.0], [1.0, 0.2, -0.5]);
        let a = x.compose(&y).act_motion(&m);
        let b = x.act_motion(&y.act_motion(&m));
        assert!((a - b).to_vector().norm() < 1e-14);
        let inv = x.compose(&x.inverse());
        assert!((inv.rot - Mat3::identity()).norm() < 1e-15 && inv.trans.norm() < 1e-15);
    }
}
