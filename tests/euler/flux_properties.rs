//! Property tests of the scalar numerical fluxes: consistency, conservation,
//! upwinding, monotonicity (for the first-order update) and finiteness.

use kinspray::equations::{Burgers, ConservationLaw, LinearAdvection};
use kinspray::riemann::{BurgersEntropyConservative, Central, NumericalFlux, Rusanov, Upwind, VolumeFlux};
use proptest::prelude::*;

fn unit(theta: f64) -> [f64; 2] {
    [theta.cos(), theta.sin()]
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * (1.0 + a.abs().max(b.abs()))
}

proptest! {
    #[test]
    fn consistency_and_conservation(u in -1e3f64..1e3, v in -1e3f64..1e3, th in 0.0f64..6.3, ax in -5.0f64..5.0, ay in -5.0f64..5.0) {
        let n = unit(th);
        let m = [-n[0], -n[1]];
        let adv = LinearAdvection::new([ax, ay]);
        let bur = Burgers::<2>::new();
        macro_rules! check {
            ($flux:expr, $law:expr) => {{
                let f = $flux;
                prop_assert!(close(f.flux(&$law, &[u], &[u], &n)[0], $law.flux(&[u], &n)[0]));
                prop_assert!(close(f.flux(&$law, &[u], &[v], &n)[0], -f.flux(&$law, &[v], &[u], &m)[0]));
            }};
        }
        check!(Central, adv); check!(Rusanov, adv); check!(Upwind, adv);
        check!(Central, bur); check!(Rusanov, bur); check!(Upwind, bur);
        // Two-point volume flux: consistent and symmetric.
        let ec = BurgersEntropyConservative;
        prop_assert!(close(ec.two_point(&bur, &[u], &[u], &n)[0], bur.flux(&[u], &n)[0]));
        prop_assert!(close(ec.two_point(&bur, &[u], &[v], &n)[0], ec.two_point(&bur, &[v], &[u], &n)[0]));
    }

    #[test]
    fn upwind_takes_the_upwind_state(u in -10.0f64..10.0, v in -10.0f64..10.0, th in 0.0f64..6.3, ax in -5.0f64..5.0, ay in -5.0f64..5.0) {
        let n = unit(th);
        let adv = LinearAdvection::new([ax, ay]);
        let an = ax * n[0] + ay * n[1];
        let expect = if an >= 0.0 { an * u } else { an * v };
        prop_assert!(close(Upwind.flux(&adv, &[u], &[v], &n)[0], expect));
        // Burgers: when both characteristic speeds u s have the same sign the
        // flux is the upwind state's physical flux (left if moving along n).
        let bur = Burgers::<2>::new();
        let s = n[0] + n[1];
        if u * s > 0.0 && v * s > 0.0 {
            prop_assert!(close(Upwind.flux(&bur, &[u], &[v], &n)[0], bur.flux(&[u], &n)[0]));
        }
        if u * s < 0.0 && v * s < 0.0 {
            prop_assert!(close(Upwind.flux(&bur, &[u], &[v], &n)[0], bur.flux(&[v], &n)[0]));
        }
    }

    /// The Rusanov flux is monotone: F(u, v) is non-decreasing in u and
    /// non-increasing in v, so the first-order update at CFL ≤ 1/2 keeps
    /// new values inside [min, max] of the old ones (here for Burgers).
    #[test]
    fn rusanov_first_order_update_is_bounded(a in -1e4f64..1e4, b in -1e4f64..1e4, c in -1e4f64..1e4) {
        let bur = Burgers::<1>::new();
        let n = [1.0];
        let lam = a.abs().max(b.abs()).max(c.abs()).max(1e-300);
        let dt_dx = 0.5 / lam;
        let upd = b - dt_dx * (Rusanov.flux(&bur, &[b], &[c], &n)[0] - Rusanov.flux(&bur, &[a], &[b], &n)[0]);
        let (lo, hi) = (a.min(b).min(c), a.max(b).max(c));
        prop_assert!(upd.is_finite());
        prop_assert!(upd >= lo - 1e-12 * lam && upd <= hi + 1e-12 * lam, "{upd} outside [{lo}, {hi}]");
    }

    #[test]
    fn fluxes_are_finite_at_extreme_values(u in -1e150f64..1e150, v in -1e150f64..1e150, th in 0.0f64..6.3) {
        let n = unit(th);
        let bur = Burgers::<2>::new();
        for f in [Rusanov.flux(&bur, &[u], &[v], &n)[0], Upwind.flux(&bur, &[u], &[v], &n)[0], Central.flux(&bur, &[u], &[v], &n)[0]] {
            prop_assert!(f.is_finite());
        }
    }
}
