//! Semi-implicit (symplectic) Euler: first order, one f evaluation per step, and for a separable mechanical
//! system a symplectic map, so its energy error stays bounded instead of drifting (Hairer, Lubich & Wanner,
//! Geometric Numerical Integration, 2nd ed., §I.1.2 and Theorem VI.3.3).

use super::{advance_fixed, check_call, Integrator, IntegratorError, IntegratorKind, IntegratorOptions, StepStats};
use crate::sim::ode::OdeSystem;

/// Semi-implicit Euler with fixed substeps. With n = [`OdeSystem::positions`] and x = (p, v, z):
/// one evaluation (ṗ, a, ż) = f(t, x), then v ← v + h·a, z ← z + h·ż (explicit Euler), p ← p + h·v_new.
/// Plain explicit Euler when n = 0.
#[derive(Clone, Debug)]
pub struct SemiImplicitEuler {
    opts: IntegratorOptions,
    dim: usize,
    dx: Vec<f64>,
    x_new: Vec<f64>,
    stats: StepStats,
}

impl SemiImplicitEuler {
    /// The method for states of length `dim`, its scratch allocated.
    pub fn new(dim: usize, opts: &IntegratorOptions) -> Self {
        Self { opts: *opts, dim, dx: vec![0.0; dim], x_new: vec![0.0; dim], stats: StepStats::default() }
    }
}

impl Integrator for SemiImplicitEuler {
    fn kind(&self) -> IntegratorKind {
        IntegratorKind::SemiImplicitEuler
    }

    fn advance(&mut self, sys: &mut dyn OdeSystem, t: f64, x: &mut [f64], span: f64) -> Result<(), IntegratorError> {
        check_call(self.dim, sys, t, x, span, self.opts.dt)?;
        let np = sys.positions();
        if 2 * np > self.dim {
            return Err(IntegratorError::InvalidArgument { name: "positions", value: np as f64 });
        }
        let Self { opts, dx, x_new, stats, .. } = self;
        advance_fixed(opts, stats, 1, sys, t, x, span, x_new, |sys, t, h, x, out| {
            sys.rhs(t, x, dx);
            if np == 0 {
                for ((o, &xi), &di) in out.iter_mut().zip(x).zip(dx.iter()) {
                    *o = xi + h * di;
                }
                return;
            }
            // (p, v, z) → (v_new, z_new) from the one evaluation, then p from v_new
            let (xp, xv) = x.split_at(np);
            let (op, ov) = out.split_at_mut(np);
            for ((o, &xi), &di) in ov.iter_mut().zip(xv).zip(&dx[np..]) {
                *o = xi + h * di;
            }
            for ((o, &xi), &vi) in op.iter_mut().zip(xp).zip(ov.iter()) {
                *o = xi + h * vi;
            }
        })
    }

    fn stats(&self) -> StepStats {
        self.stats
    }

    fn reset_stats(&mut self) {
        self.stats = StepStats::default();
    }
}
