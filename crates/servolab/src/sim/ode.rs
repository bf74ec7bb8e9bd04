//! The interface between a simulated system and the integrators.

/// A system of ODEs ẋ = f(t, x) with optional event functions (no physics of its own: the simulator's
/// plant implements it, and so do the integrators' tests).
///
/// State layout: the first [`OdeSystem::positions`] entries are positions p, the next as many
/// their velocities v (ṗ = v), then any other states (motor currents). Semi-implicit Euler
/// uses that split; the other integrators ignore it.
pub trait OdeSystem {
    /// Length of x.
    fn dim(&self) -> usize;
    /// Number of position coordinates (0: no position/velocity split).
    fn positions(&self) -> usize {
        0
    }
    /// dx = f(t, x). Must not allocate.
    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]);
    /// Number of event functions.
    fn events(&self) -> usize {
        0
    }
    /// Event functions g(t, x) into `g` (len [`OdeSystem::events`]); an event is a sign change
    /// of one of them within a step.
    fn event_values(&mut self, _t: f64, _x: &[f64], _g: &mut [f64]) {}
    /// Called by an event-locating integrator when it has stopped at event `which` (state at
    /// the event, may be modified), before it continues; also called after every accepted step
    /// with `which = None` so the system may update discrete modes (friction direction).
    fn on_step(&mut self, _t: f64, _x: &mut [f64], _which: Option<usize>) {}
    /// Whether the last [`OdeSystem::on_step`] call may have changed f or the event functions (a discrete
    /// mode switched). An integrator that reuses f(t, x) from the end of a step for the next one
    /// (first-same-as-last: Dormand–Prince) evaluates it again when this returns `true` or when `on_step`
    /// modified x. Default `true`, right for every system; return `false` when nothing switched to save one
    /// evaluation of f per step.
    fn rhs_changed_on_step(&self) -> bool {
        true
    }
}
