//! The classic fourth-order Runge–Kutta method (Hairer, Nørsett & Wanner, Solving ODEs I, §II.1, Table 1.2,
//! left).

use super::{
    advance_fixed, check_call, Integrator, IntegratorError, IntegratorKind, IntegratorOptions, StepStats, Substeps,
};
use crate::sim::ode::OdeSystem;

/// Classic RK4 with fixed substeps: k₁ = f(t, x), k₂ = f(t + h/2, x + h/2·k₁), k₃ = f(t + h/2, x + h/2·k₂),
/// k₄ = f(t + h, x + h·k₃), x ← x + h/6·(k₁ + 2k₂ + 2k₃ + k₄). Four f evaluations per step.
#[derive(Clone, Debug)]
pub struct Rk4 {
    opts: IntegratorOptions,
    dim: usize,
    k: [Vec<f64>; 4],
    y: Vec<f64>,
    x_new: Vec<f64>,
    stats: StepStats,
    last: Substeps,
}

impl Rk4 {
    /// The method for states of length `dim`, its scratch allocated.
    pub fn new(dim: usize, opts: &IntegratorOptions) -> Self {
        Self {
            opts: *opts,
            dim,
            k: std::array::from_fn(|_| vec![0.0; dim]),
            y: vec![0.0; dim],
            x_new: vec![0.0; dim],
            stats: StepStats::default(),
            last: Substeps::default(),
        }
    }
}

impl Integrator for Rk4 {
    fn kind(&self) -> IntegratorKind {
        IntegratorKind::Rk4
    }

    fn advance(&mut self, sys: &mut dyn OdeSystem, t: f64, x: &mut [f64], span: f64) -> Result<(), IntegratorError> {
        check_call(self.dim, sys, t, x, span, self.opts.dt)?;
        let Self { opts, k, y, x_new, stats, last, .. } = self;
        let [k1, k2, k3, k4] = k;
        advance_fixed(opts, last, stats, 4, sys, t, x, span, x_new, |sys, t, h, x, out| {
            let half = 0.5 * h;
            sys.rhs(t, x, k1);
            for ((yi, &xi), &ki) in y.iter_mut().zip(x).zip(k1.iter()) {
                *yi = xi + half * ki;
            }
            sys.rhs(t + half, y, k2);
            for ((yi, &xi), &ki) in y.iter_mut().zip(x).zip(k2.iter()) {
                *yi = xi + half * ki;
            }
            sys.rhs(t + half, y, k3);
            for ((yi, &xi), &ki) in y.iter_mut().zip(x).zip(k3.iter()) {
                *yi = xi + h * ki;
            }
            sys.rhs(t + h, y, k4);
            let sixth = h / 6.0;
            let mut zero = 0.0;
            for i in 0..x.len() {
                out[i] = x[i] + sixth * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
                zero += out[i] * 0.0;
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
