//! The quasi-1-D nozzle feeding a model free jet, exact and tabulated.
//!
//! Geometry (planar, symmetric about $y = 0$, flow along $+x$, throat at
//! $x = 0$): a straight channel of half-height $h_\mathrm{in}$ for
//! $-L - L_c \le x < -L$, the linear constriction to the throat half-height
//! $h_t$ for $-L \le x \le 0$, and the model jet, whose edge spreads as
//! $h(x) = h_t + x\tan\theta$. The gas state is that of quasi-one-dimensional
//! isentropic flow at the local area ratio $h(x)/h_t$ (speed $U$, so the
//! total temperature is conserved), and the velocity points along the
//! streamlines of a channel that keep their fraction of the local
//! half-height, $y/h(x) = \text{const}$:
//! $$(u, v) = U(\cos\varphi, \sin\varphi),\qquad \tan\varphi = \frac{y}{h(x)}\,h'(x),$$
//! so that the flow is tangent to the walls at $|y| = h$ (parallel in the
//! channel, converging in the nozzle, diverging in the jet). The area ratio
//! is that of the cross-section normal to the axis, not to the streamlines:
//! a quasi-one-dimensional approximation whose error grows with the wall
//! angle (25° for the AD constriction). The walls of the
//! channel and of the nozzle are [`Wall`]s for the tracker
//! ([`NozzleJet::walls`]); outside the jet edge there is no field (a particle
//! that leaves it ends with `Outcome::LeftField`).
//!
//! Isentropic relations: $T_0/T = 1 + \tfrac{\gamma-1}{2}M^2$,
//! $p_0/p = (T_0/T)^{\gamma/(\gamma-1)}$,
//! $A/A^* = \frac1M\big[\tfrac{2}{\gamma+1}(1 + \tfrac{\gamma-1}{2}M^2)\big]^{\frac{\gamma+1}{2(\gamma-1)}}$
//! (NACA Report 1135, 1953).

use super::{FlowField, GasState};
use crate::gas::ViscosityLaw;
use crate::particles::tracker::{TrackerError, Wall};

/// Tag of the channel walls in [`NozzleJet::walls`].
pub const CHANNEL_WALL_TAG: &str = "channel-wall";
/// Tag of the nozzle (constriction) walls in [`NozzleJet::walls`].
pub const NOZZLE_WALL_TAG: &str = "nozzle-wall";

/// The slit geometry shared by the exact and the tabulated field.
#[derive(Clone, Copy, Debug, PartialEq)]
struct SlitGeometry {
    channel_length: f64,
    nozzle_length: f64,
    inlet_half_height: f64,
    throat_half_height: f64,
    tan_spread: f64,
}

impl SlitGeometry {
    fn half_height(&self, x: f64) -> f64 {
        if x < -self.nozzle_length {
            self.inlet_half_height
        } else if x <= 0.0 {
            let s = (x + self.nozzle_length) / self.nozzle_length;
            self.inlet_half_height + (self.throat_half_height - self.inlet_half_height) * s
        } else {
            self.throat_half_height + x * self.tan_spread
        }
    }
    fn slope(&self, x: f64) -> f64 {
        if x < -self.nozzle_length {
            0.0
        } else if x <= 0.0 {
            (self.throat_half_height - self.inlet_half_height) / self.nozzle_length
        } else {
            self.tan_spread
        }
    }
    fn contains(&self, x: &[f64; 2]) -> bool {
        x[0] >= -self.nozzle_length - self.channel_length && x[1].abs() <= self.half_height(x[0])
    }
    /// The velocity of speed `speed` along the streamline through `x`.
    fn velocity(&self, x: &[f64; 2], speed: f64) -> [f64; 2] {
        let tan = x[1] / self.half_height(x[0]) * self.slope(x[0]);
        let cos = 1.0 / (1.0 + tan * tan).sqrt();
        [speed * cos, speed * tan * cos]
    }
    fn walls(&self) -> Vec<Wall> {
        let (l, lc, hi, ht) =
            (self.nozzle_length, self.channel_length, self.inlet_half_height, self.throat_half_height);
        let x0 = -l - lc;
        // Fluid on the left of a -> b: the upper walls run upstream, the lower ones downstream.
        let mut w = Vec::with_capacity(4);
        if lc > 0.0 {
            w.push(Wall { a: [-l, hi], b: [x0, hi], tag: CHANNEL_WALL_TAG.into() });
            w.push(Wall { a: [x0, -hi], b: [-l, -hi], tag: CHANNEL_WALL_TAG.into() });
        }
        w.push(Wall { a: [0.0, ht], b: [-l, hi], tag: NOZZLE_WALL_TAG.into() });
        w.push(Wall { a: [-l, -hi], b: [0.0, -ht], tag: NOZZLE_WALL_TAG.into() });
        w
    }
}

/// $A/A^*$ at Mach `m`.
///
/// An error for a Mach number that is not positive and finite or $\gamma \le 1$.
pub fn area_ratio(m: f64, gamma: f64) -> Result<f64, TrackerError> {
    check_gamma(gamma)?;
    if !(m > 0.0 && m.is_finite()) {
        return Err(TrackerError::InvalidParameter { field: "m", reason: format!("Mach number {m} must be positive") });
    }
    Ok(area_ratio_of(m, gamma))
}

fn check_gamma(gamma: f64) -> Result<(), TrackerError> {
    if gamma > 1.0 && gamma.is_finite() {
        Ok(())
    } else {
        Err(TrackerError::InvalidParameter { field: "gamma", reason: format!("{gamma} must exceed 1") })
    }
}

fn area_ratio_of(m: f64, gamma: f64) -> f64 {
    let e = (gamma + 1.0) / (2.0 * (gamma - 1.0));
    (2.0 / (gamma + 1.0) * (1.0 + 0.5 * (gamma - 1.0) * m * m)).powf(e) / m
}

/// The Mach number with $A/A^* =$ `ratio` ≥ 1 on the subsonic or supersonic
/// branch: Newton on $\ln(A/A^*)$, whose derivative is
/// $(M^2 - 1)/(M(1 + \tfrac{\gamma-1}{2}M^2))$, safeguarded by the branch's
/// bracket (bisection where a Newton step would leave it).
///
/// An error for a ratio below 1 or not finite, or $\gamma \le 1$; the ratio 1
/// is the sonic throat.
pub fn mach_from_area_ratio(ratio: f64, gamma: f64, supersonic: bool) -> Result<f64, TrackerError> {
    check_gamma(gamma)?;
    if !(ratio >= 1.0 && ratio.is_finite()) {
        return Err(TrackerError::InvalidParameter {
            field: "ratio",
            reason: format!("A/A* = {ratio} must be at least 1 and finite"),
        });
    }
    Ok(mach_of_area_ratio(ratio, gamma, supersonic))
}

fn mach_of_area_ratio(ratio: f64, gamma: f64, supersonic: bool) -> f64 {
    if ratio <= 1.0 {
        return 1.0;
    }
    let f = |m: f64| area_ratio_of(m, gamma).ln() - ratio.ln();
    let df = |m: f64| (m * m - 1.0) / (m * (1.0 + 0.5 * (gamma - 1.0) * m * m));
    let (mut lo, mut hi) = if supersonic { (1.0, 2.0) } else { (1e-300, 1.0) };
    if supersonic {
        while f(hi) < 0.0 {
            lo = hi;
            hi *= 2.0;
        }
    }
    // Start: subsonic M ~ 1/ratio^(...) is near 0.58/ratio for gamma = 1.4; the bracket fixes the rest.
    let mut m = if supersonic { 0.5 * (lo + hi) } else { (0.6 / ratio).min(0.5) };
    for _ in 0..100 {
        let fm = f(m);
        // On the subsonic branch f decreases with M, on the supersonic branch it increases.
        let below = if supersonic { fm < 0.0 } else { fm > 0.0 };
        if below {
            lo = m
        } else {
            hi = m
        }
        let step = fm / df(m);
        let mut next = m - step;
        if !(next > lo && next < hi && next.is_finite()) {
            next = 0.5 * (lo + hi);
        }
        if (next - m).abs() <= 1e-15 * m {
            return next;
        }
        m = next;
    }
    m
}

/// A channel and converging slit nozzle (planar, half-heights, symmetric
/// about $y = 0$) feeding a model free jet; the flow runs along $+x$, the
/// throat at $x = 0$ (module docs: geometry and the transverse velocity).
#[derive(Clone, Debug)]
pub struct NozzleJet<V> {
    /// Total pressure (Pa).
    pub p0: f64,
    /// Total temperature (K).
    pub t0: f64,
    /// Back (chamber) pressure (Pa).
    pub back_pressure: f64,
    /// $\gamma$.
    pub gamma: f64,
    /// $R$ (J/(kg K)).
    pub r_gas: f64,
    /// Length $L_c$ of the straight channel upstream of the constriction (m; 0 for none).
    pub channel_length: f64,
    /// Channel and nozzle-inlet half-height (m), at $x \le -L$.
    pub inlet_half_height: f64,
    /// Throat half-height (m).
    pub throat_half_height: f64,
    /// Nozzle length $L$ (m).
    pub nozzle_length: f64,
    /// Jet spreading half-angle (degrees).
    pub spread_angle_deg: f64,
    /// Viscosity law.
    pub viscosity: V,
}

impl<V: ViscosityLaw> NozzleJet<V> {
    /// The aerosol-deposition setup (the study's stage 1, restated in
    /// `docs/theory/particles.md`): 660 mbar total pressure, 293 K, 1.33 mbar
    /// chamber, air; channel 220.87 mm long with half-height 2.475 mm, throat
    /// half-height 0.205 mm (0.41 mm slit), 4.83 mm linear constriction; model
    /// jet half-angle 15° (a modelling choice, not from the study).
    pub fn aerosol_deposition(viscosity: V) -> Self {
        NozzleJet {
            p0: 66_000.0,
            t0: 293.0,
            back_pressure: 133.0,
            gamma: 1.4,
            r_gas: crate::gas::R_AIR,
            channel_length: 220.87e-3,
            inlet_half_height: 2.475e-3,
            throat_half_height: 0.205e-3,
            nozzle_length: 4.83e-3,
            spread_angle_deg: 15.0,
            viscosity,
        }
    }

    fn geometry(&self) -> SlitGeometry {
        SlitGeometry {
            channel_length: self.channel_length,
            nozzle_length: self.nozzle_length,
            inlet_half_height: self.inlet_half_height,
            throat_half_height: self.throat_half_height,
            tan_spread: self.spread_angle_deg.to_radians().tan(),
        }
    }

    /// Checks every parameter: pressures, temperature, gas constant and
    /// lengths positive and finite, $\gamma > 1$, a converging nozzle
    /// ($h_t \le h_\mathrm{in}$), a non-negative channel length, a spread
    /// angle in $[0°, 90°)$ and a back pressure below the total pressure.
    pub fn validate(&self) -> Result<(), TrackerError> {
        use TrackerError::InvalidParameter as Bad;
        let pos = |v: f64| v > 0.0 && v.is_finite();
        let checks: [(bool, &'static str, String); 10] = [
            (pos(self.p0), "p0", format!("{} Pa must be positive and finite", self.p0)),
            (pos(self.t0), "t0", format!("{} K must be positive and finite", self.t0)),
            (
                pos(self.back_pressure) && self.back_pressure < self.p0,
                "back_pressure",
                format!("{} Pa must be positive and below p0 = {} Pa", self.back_pressure, self.p0),
            ),
            (self.gamma > 1.0 && self.gamma.is_finite(), "gamma", format!("{} must exceed 1", self.gamma)),
            (pos(self.r_gas), "r_gas", format!("{} J/(kg K) must be positive and finite", self.r_gas)),
            (
                self.channel_length >= 0.0 && self.channel_length.is_finite(),
                "channel_length",
                format!("{} m must be non-negative and finite", self.channel_length),
            ),
            (pos(self.nozzle_length), "nozzle_length", format!("{} m must be positive", self.nozzle_length)),
            (
                pos(self.throat_half_height),
                "throat_half_height",
                format!("{} m must be positive", self.throat_half_height),
            ),
            (
                pos(self.inlet_half_height) && self.inlet_half_height >= self.throat_half_height,
                "inlet_half_height",
                format!(
                    "{} m must be at least the throat half-height {} m",
                    self.inlet_half_height, self.throat_half_height
                ),
            ),
            (
                (0.0..90.0).contains(&self.spread_angle_deg),
                "spread_angle_deg",
                format!("{} must lie in [0, 90) degrees", self.spread_angle_deg),
            ),
        ];
        for (ok, field, reason) in checks {
            if !ok {
                return Err(Bad { field, reason });
            }
        }
        self.viscosity.validate().map_err(|e| Bad { field: "viscosity", reason: e.to_string() })
    }

    /// Half-height of the channel, nozzle or jet at `x` (m).
    pub fn half_height(&self, x: f64) -> f64 {
        self.geometry().half_height(x)
    }

    /// The channel and nozzle walls (tags [`CHANNEL_WALL_TAG`] and
    /// [`NOZZLE_WALL_TAG`]), fluid side inwards, to pass to the tracker with
    /// the other surfaces of a scene.
    pub fn walls(&self) -> Vec<Wall> {
        self.geometry().walls()
    }

    /// Centre-line Mach number at `x`.
    pub fn mach(&self, x: f64) -> f64 {
        let ratio = self.half_height(x) / self.throat_half_height;
        if x <= 0.0 {
            // The channel (x < -L) has the inlet's area ratio.
            return mach_of_area_ratio(ratio, self.gamma, false);
        }
        let m = mach_of_area_ratio(ratio, self.gamma, true);
        m.min(self.fully_expanded_mach())
    }

    /// Mach number of isentropic expansion to the back pressure.
    pub fn fully_expanded_mach(&self) -> f64 {
        let g = self.gamma;
        ((2.0 / (g - 1.0)) * ((self.p0 / self.back_pressure).powf((g - 1.0) / g) - 1.0)).max(0.0).sqrt()
    }

    fn at_mach(&self, m: f64) -> Result<GasState<2>, TrackerError> {
        let g = self.gamma;
        let t = self.t0 / (1.0 + 0.5 * (g - 1.0) * m * m);
        let p = self.p0 * (t / self.t0).powf(g / (g - 1.0));
        let rho = p / (self.r_gas * t);
        let u = m * (g * self.r_gas * t).sqrt();
        let viscosity = self
            .viscosity
            .viscosity(t)
            .map_err(|e| TrackerError::InvalidParameter { field: "viscosity", reason: e.to_string() })?;
        Ok(GasState { density: rho, velocity: [u, 0.0], pressure: p, temperature: t, viscosity })
    }
}

impl<V: ViscosityLaw> FlowField<2> for NozzleJet<V> {
    fn state(&self, x: &[f64; 2], _t: f64) -> Option<GasState<2>> {
        let geo = self.geometry();
        if !geo.contains(x) {
            return None;
        }
        // A valid field ([`NozzleJet::validate`], called by the tracker) has a positive
        // temperature everywhere, so the viscosity law cannot fail here.
        let mut g = self.at_mach(self.mach(x[0])).ok()?;
        g.velocity = geo.velocity(x, g.velocity[0]);
        Some(g)
    }
    fn contains(&self, x: &[f64; 2], _t: f64) -> bool {
        self.geometry().contains(x)
    }
    fn validate(&self) -> Result<(), TrackerError> {
        NozzleJet::validate(self)
    }
    fn gamma(&self) -> f64 {
        self.gamma
    }
    fn gas_constant(&self) -> f64 {
        self.r_gas
    }
}

impl<V: ViscosityLaw> NozzleJet<V> {
    /// Distance from the throat at which the jet reaches the back pressure (m).
    pub fn expansion_length(&self) -> f64 {
        let ar = area_ratio_of(self.fully_expanded_mach(), self.gamma);
        self.throat_half_height * (ar - 1.0) / self.spread_angle_deg.to_radians().tan()
    }

    /// The same field tabulated on `nodes` ≥ 4 points per side of the throat,
    /// interpolated by cubic Lagrange polynomials in $\xi = \sqrt{|x|/\ell}$
    /// ($\ell$ the nozzle length or the expansion length). The state is
    /// analytic in $\xi$ (near the sonic throat $M - 1 \propto \sqrt{|x|}$), so
    /// the table converges at fourth order and costs one square root and a
    /// few multiplications per evaluation instead of a Newton inversion of the
    /// area–Mach relation. An error for an invalid field ([`NozzleJet::validate`])
    /// or fewer than 4 nodes.
    pub fn tabulate(&self, nodes: usize) -> Result<TabulatedNozzleJet, TrackerError> {
        self.validate()?;
        if nodes < 4 {
            return Err(TrackerError::InvalidParameter {
                field: "nodes",
                reason: format!("{nodes} must be at least 4"),
            });
        }
        let n = nodes;
        let x_e = self.expansion_length();
        let row = |x: f64| -> Result<[f64; 5], TrackerError> {
            let g = self.at_mach(self.mach(x))?;
            Ok([g.density, g.velocity[0], g.pressure, g.temperature, g.viscosity])
        };
        let node = |j: usize| (j as f64 / (n - 1) as f64).powi(2);
        Ok(TabulatedNozzleJet {
            geometry: self.geometry(),
            expansion_length: x_e,
            gamma: self.gamma,
            r_gas: self.r_gas,
            nozzle: (0..n).map(|j| row(-self.nozzle_length * node(j))).collect::<Result<_, _>>()?,
            jet: (0..n).map(|j| row(x_e * node(j))).collect::<Result<_, _>>()?,
            expanded: row(x_e * 2.0 + 1.0)?,
        })
    }
}

/// A [`NozzleJet`] tabulated by [`NozzleJet::tabulate`].
#[derive(Clone, Debug)]
pub struct TabulatedNozzleJet {
    geometry: SlitGeometry,
    expansion_length: f64,
    gamma: f64,
    r_gas: f64,
    nozzle: Vec<[f64; 5]>,
    jet: Vec<[f64; 5]>,
    expanded: [f64; 5],
}

fn cubic(table: &[[f64; 5]], xi: f64) -> [f64; 5] {
    let n = table.len();
    let s = xi.clamp(0.0, 1.0) * (n - 1) as f64;
    let j0 = (s.floor() as usize).saturating_sub(1).min(n - 4);
    let r = s - j0 as f64;
    // Lagrange weights on the nodes j0..j0+3 at local coordinate r.
    let w = [
        -(r - 1.0) * (r - 2.0) * (r - 3.0) / 6.0,
        r * (r - 2.0) * (r - 3.0) / 2.0,
        -r * (r - 1.0) * (r - 3.0) / 2.0,
        r * (r - 1.0) * (r - 2.0) / 6.0,
    ];
    std::array::from_fn(|k| {
        w[0] * table[j0][k] + w[1] * table[j0 + 1][k] + w[2] * table[j0 + 2][k] + w[3] * table[j0 + 3][k]
    })
}

impl TabulatedNozzleJet {
    /// Half-height of the channel, nozzle or jet at `x` (m).
    pub fn half_height(&self, x: f64) -> f64 {
        self.geometry.half_height(x)
    }
    /// The channel and nozzle walls, as [`NozzleJet::walls`].
    pub fn walls(&self) -> Vec<Wall> {
        self.geometry.walls()
    }
}

impl FlowField<2> for TabulatedNozzleJet {
    fn state(&self, x: &[f64; 2], _t: f64) -> Option<GasState<2>> {
        let geo = &self.geometry;
        if !geo.contains(x) {
            return None;
        }
        let v = if x[0] <= 0.0 {
            // The channel (x < -L) takes the inlet row (the argument is clamped to 1).
            cubic(&self.nozzle, (-x[0] / geo.nozzle_length).sqrt())
        } else if x[0] < self.expansion_length {
            cubic(&self.jet, (x[0] / self.expansion_length).sqrt())
        } else {
            self.expanded
        };
        let velocity = geo.velocity(x, v[1]);
        Some(GasState { density: v[0], velocity, pressure: v[2], temperature: v[3], viscosity: v[4] })
    }
    fn contains(&self, x: &[f64; 2], _t: f64) -> bool {
        self.geometry.contains(x)
    }
    fn gamma(&self) -> f64 {
        self.gamma
    }
    fn gas_constant(&self) -> f64 {
        self.r_gas
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gas::{Keyes, R_AIR};
    use crate::particles::flow_field::FlowField;

    #[test]
    fn area_mach_relation_matches_naca_1135() {
        // NACA Report 1135, Table I (gamma = 1.4): A/A* = 2.0 at M = 0.3059 and 2.1972.
        assert!((mach_from_area_ratio(2.0, 1.4, false).unwrap() - 0.3059).abs() < 1e-4);
        assert!((mach_from_area_ratio(2.0, 1.4, true).unwrap() - 2.1972).abs() < 1e-4);
        assert!((area_ratio(1.0, 1.4).unwrap() - 1.0).abs() < 1e-15);
        assert!(area_ratio(0.0, 1.4).is_err() && area_ratio(1.0, 1.0).is_err());
        assert!(mach_from_area_ratio(0.5, 1.4, true).is_err() && mach_from_area_ratio(f64::NAN, 1.4, false).is_err());
        // A/A* = 1.6875 at M = 2 (gamma = 1.4).
        assert!((area_ratio(2.0, 1.4).unwrap() - 1.6875).abs() < 1e-12);
    }

    #[test]
    fn aerosol_deposition_nozzle() {
        // The AD set-up (docs/theory/particles.md): 660 mbar total, 293 K, 1.33 mbar chamber, 2.475 mm channel,
        // 0.205 mm throat (half-heights), 4.83 mm constriction.
        let nj = NozzleJet::aerosol_deposition(Keyes::AIR);
        let throat = nj.state(&[0.0, 0.0], 0.0).unwrap();
        assert!((throat.velocity[0] / (1.4 * R_AIR * throat.temperature).sqrt() - 1.0).abs() < 1e-9);
        assert!((throat.temperature - 293.0 / 1.2).abs() < 1e-9, "T* = T0 / 1.2");
        // Fully expanded to 133 Pa: (1 + 0.2 M^2)^3.5 = 66000/133.
        let m = nj.fully_expanded_mach();
        assert!(((1.0 + 0.2 * m * m).powf(3.5) - 66000.0 / 133.0).abs() < 1e-6);
        let far = nj.state(&[20e-3, 0.0], 0.0).unwrap();
        assert!((far.pressure - 133.0).abs() < 1e-6 && far.temperature < 60.0);
        assert!(nj.state(&[-1e-3, 2.0e-3], 0.0).is_none(), "outside the nozzle wall");
    }

    /// The table converges at fourth order to the exact field (ratio of the
    /// maximum relative velocity error between 64 and 128, 128 and 256 nodes ≈ 16).
    #[test]
    fn tabulated_nozzle_converges_at_fourth_order() {
        let nj = NozzleJet::aerosol_deposition(Keyes::AIR);
        let err = |nodes: usize| {
            let tab = nj.tabulate(nodes).unwrap();
            let mut e: f64 = 0.0;
            for i in 0..4000 {
                let x =
                    -nj.nozzle_length + (i as f64 + 0.37) / 4000.0 * (nj.nozzle_length + 1.2 * nj.expansion_length());
                let (a, b) = (nj.state(&[x, 0.0], 0.0).unwrap(), tab.state(&[x, 0.0], 0.0).unwrap());
                e = e.max((a.velocity[0] - b.velocity[0]).abs() / a.velocity[0]);
                e = e
                    .max((a.density - b.density).abs() / a.density)
                    .max((a.viscosity - b.viscosity).abs() / a.viscosity);
            }
            e
        };
        let (e1, e2, e3) = (err(64), err(128), err(256));
        let (p1, p2) = ((e1 / e2).log2(), (e2 / e3).log2());
        assert!(p1 > 3.7 && p2 > 3.7, "orders {p1} {p2} (errors {e1:e} {e2:e} {e3:e})");
        assert!(err(2048) < 1e-10, "{}", err(2048));
        assert!(nj.tabulate(64).unwrap().state(&[-1e-3, 2.0e-3], 0.0).is_none());
        assert!(nj.tabulate(3).is_err());
    }
}
