//! Events: zero crossings of user functions $g_i(t, \mathbf y)$ (for example
//! signed distances to walls), located on an integrator's dense output.
//!
//! A crossing in a step is a sign change of $g_i$ between the step's ends
//! (or $g_i$ reaching zero). It is located by the Illinois variant of regula
//! falsi (Dowell & Jarratt, BIT 11 (1971) 168–174) on $\theta \in [0, 1]$ to
//! the time tolerance; the earliest accepted crossing of all events wins, and
//! crossings within twice that tolerance of each other are simultaneous: the
//! lowest event index wins (so a caller orders its events by priority).
//! [`EventFunction::direction`] filters crossings by sign change and
//! [`EventFunction::accept`] rejects located crossings, which are then passed
//! over (no stop, no restart).

/// What the integration does at an event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EventAction {
    /// Stop at the event (the state is the dense output there).
    Stop,
    /// Record the event and continue.
    Continue,
}

/// A vector of event functions.
pub trait EventFunction {
    /// Number of event functions.
    fn len(&self) -> usize;
    /// Whether there are none.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Evaluates every $g_i(t, \mathbf y)$ into `g`.
    fn eval(&self, t: f64, y: &[f64], g: &mut [f64]);
    /// What to do when event `i` fires.
    fn action(&self, _i: usize) -> EventAction {
        EventAction::Stop
    }
    /// Which zero crossings of $g_i$ count: `-1` only decreasing (e.g. a signed
    /// distance to a wall reaching it from the fluid side), `+1` only
    /// increasing, `0` both (default).
    fn direction(&self, _i: usize) -> i8 {
        0
    }
    /// Whether a located crossing of $g_i$ at `(t, y)` is an event; rejected
    /// crossings are passed over without stopping or restarting (e.g. a
    /// trajectory crossing a wall's line beyond the end of the wall segment).
    fn accept(&self, _i: usize, _t: f64, _y: &[f64]) -> bool {
        true
    }
}

/// Whether a crossing from `a` to `b` has the wanted direction.
#[inline]
pub(crate) fn direction_ok(direction: i8, a: f64, b: f64) -> bool {
    match direction {
        d if d < 0 => b < a,
        d if d > 0 => b > a,
        _ => true,
    }
}

/// A located event.
#[derive(Clone, Debug, PartialEq)]
pub struct EventHit {
    /// Which event function.
    pub index: usize,
    /// Time of the crossing (s).
    pub t: f64,
    /// State at the crossing.
    pub y: Vec<f64>,
}

/// Whether $g$ crosses zero from `a` to `b` within a step.
#[inline]
pub(crate) fn crosses(a: f64, b: f64) -> bool {
    (a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0)
}

/// Root of `phi` on $[0, 1]$ given $\phi(0) = g_0$, $\phi(1) = g_1$ of opposite
/// signs (or $g_1 = 0$), to `tol` in $\theta$ (Illinois method).
pub(crate) fn illinois(mut phi: impl FnMut(f64) -> f64, g0: f64, g1: f64, tol: f64) -> f64 {
    if g1 == 0.0 {
        return 1.0;
    }
    // Bracket [a, b] (unordered) with phi(a) phi(b) < 0; b is the newest iterate.
    let (mut a, mut fa, mut b, mut fb) = (0.0, g0, 1.0, g1);
    for _ in 0..200 {
        let c = (a * fb - b * fa) / (fb - fa);
        let fc = phi(c);
        if fc == 0.0 {
            return c;
        }
        if fc * fb < 0.0 {
            (a, fa) = (b, fb);
        } else {
            fa *= 0.5; // the Illinois modification: the retained end is halved
        }
        (b, fb) = (c, fc);
        if (b - a).abs() <= tol {
            break;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn illinois_finds_a_root_to_tolerance() {
        let f = |x: f64| (x - 0.3141).powi(3) + 0.1 * (x - 0.3141);
        let r = illinois(f, f(0.0), f(1.0), 1e-13);
        assert!((r - 0.3141).abs() < 1e-12, "{r}");
        assert!(crosses(-1.0, 0.0) && crosses(1.0, -1.0) && !crosses(0.0, 1.0) && !crosses(1.0, 2.0));
    }
}
