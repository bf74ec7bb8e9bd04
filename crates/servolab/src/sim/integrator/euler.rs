//! Semi-implicit (symplectic) Euler: first order, one f evaluation per step, and for a separable mechanical
//! system a symplectic map, so its energy error stays bounded instead of drifting (Hairer, Lubich & Wanner,
//! Geometric Numerical Integration, 2nd ed., §I.1.2 and Theorem VI.3.3).

use super::{
    advance_fixed, check_call, Integrator, IntegratorError, IntegratorKind, IntegratorOptions, StepStats, Substeps,
};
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
    last: Substeps,
}

impl SemiImplicitEuler {
    /// The method for states of length `dim`, its scratch allocated.
    pub fn new(dim: usize, opts: &IntegratorOptions) -> Self {
        Self {
            opts: *opts,
            dim,
            dx: vec![0.0; dim],
            x_new: vec![0.0; dim],
            stats: StepStats::default(),
            last: Substeps::default(),
        }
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
        let Self { opts, dx, x_new, stats, last, .. } = self;
        let (dx, out) = (&mut dx[..x.len()], &mut x_new[..x.len()]);
        advance_fixed(opts, last, stats, 1, sys, t, x, span, out, |sys, t, h, x, out| {
            sys.rhs(t, x, dx);
            // (p, v, z) → (v_new, z_new) from the one evaluation, then p from v_new (with
            // np = 0, plain explicit Euler on the whole state)
            let mut zero = 0.0;
            for k in np..x.len() {
                out[k] = x[k] + h * dx[k];
                zero += out[k] * 0.0;
            }
            for k in 0..np {
                out[k] = x[k] + h * out[np + k];
                zero += out[k] * 0.0;
            }
            zero
        })
    }

    fn stats(&self) -> StepStats {
        self.stats
    }

    fn reset_stats(&mut self) {
        self.stats = StepStats::default();
    }
}
