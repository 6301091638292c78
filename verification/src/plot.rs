//! SVG convergence plots (plotters): error against h on log–log axes, one
//! series per degree, with the design-order slope for reference.

use kinspray::verify::ConvergenceResult;
use plotters::coord::CoordTranslate;
use plotters::prelude::*;
use std::path::Path;

const COLORS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// Plots `series` (one norm of one case) into `path`.
pub fn convergence_plot(path: &Path, title: &str, x_label: &str, series: &[&ConvergenceResult]) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    let xs = series.iter().flat_map(|r| r.h.iter().copied());
    let ys = series.iter().flat_map(|r| r.error.iter().copied()).filter(|e| *e > 0.0);
    let (xmin, xmax) = xs.fold((f64::INFINITY, 0.0f64), |(a, b), x| (a.min(x), b.max(x)));
    let (ymin, ymax) = ys.fold((f64::INFINITY, 0.0f64), |(a, b), y| (a.min(y), b.max(y)));
    if !(xmin.is_finite() && ymin.is_finite()) {
        return Ok(());
    }
    let root = SVGBackend::new(path, (640, 480)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d((xmin / 1.5..xmax * 1.5).log_scale(), (ymin / 3.0..ymax * 3.0).log_scale())
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_labels(6)
        .y_labels(8)
        .light_line_style(WHITE)
        .x_desc(x_label)
        .y_desc(format!("{} error", series.first().map(|r| r.norm.as_str()).unwrap_or("")))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .x_label_formatter(&|v| format!("{v:.2e}"))
        .draw()
        .map_err(|e| err(&e))?;
    for (i, r) in series.iter().enumerate() {
        let c = COLORS[i % COLORS.len()];
        let pts: Vec<(f64, f64)> = r.h.iter().copied().zip(r.error.iter().copied()).filter(|p| p.1 > 0.0).collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(if r.dim == 0 {
                format!("{} ({:.2})", r.case.split(" / ").next().unwrap_or(&r.case), r.observed_order)
            } else {
                format!("N={} (order {:.2})", r.degree, r.observed_order)
            })
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled()))).map_err(|e| err(&e))?;
        // Design-order reference slope through the finest point.
        if let Some(&(h1, e1)) = pts.last() {
            let h0 = pts[0].0;
            let ref_line = vec![(h0, e1 * (h0 / h1).powf(r.expected_order)), (h1, e1)];
            chart.draw_series(LineSeries::new(ref_line, c.mix(0.35).stroke_width(1))).map_err(|e| err(&e))?;
        }
    }
    legend(&mut chart, SeriesLabelPosition::LowerRight).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// Error against right-hand-side evaluations, one series per method.
pub fn work_precision_plot(path: &Path, points: &[kinspray_verification::drivers::WorkPoint]) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    let mut methods: Vec<&str> = points.iter().map(|p| p.method.as_str()).collect();
    methods.sort();
    methods.dedup();
    let good = points.iter().filter(|p| p.error > 0.0);
    let (xmin, xmax) = good
        .clone()
        .fold((f64::INFINITY, 0.0f64), |(a, b), p| (a.min(p.rhs_evaluations as f64), b.max(p.rhs_evaluations as f64)));
    let (ymin, ymax) = good.fold((f64::INFINITY, 0.0f64), |(a, b), p| (a.min(p.error), b.max(p.error)));
    if !xmin.is_finite() {
        return Ok(());
    }
    let root = SVGBackend::new(path, (720, 520)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption("Work-precision: particle-drag relaxation", ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d((xmin / 1.5..xmax * 1.5).log_scale(), (ymin.max(1e-16) / 3.0..ymax * 3.0).log_scale())
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_labels(6)
        .y_labels(8)
        .light_line_style(WHITE)
        .x_desc("right-hand-side evaluations")
        .y_desc("relative error of the final velocity")
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()
        .map_err(|e| err(&e))?;
    for (i, m) in methods.iter().enumerate() {
        let c = COLORS[i % COLORS.len()];
        let mut pts: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.method == *m && p.error > 0.0)
            .map(|p| (p.rhs_evaluations as f64, p.error))
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart
            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(m.to_string())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, c.filled()))).map_err(|e| err(&e))?;
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}

type C = (f64, f64);
fn cmul(a: C, b: C) -> C {
    (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0)
}
fn cadd(a: C, b: C) -> C {
    (a.0 + b.0, a.1 + b.1)
}
fn cscale(a: C, s: f64) -> C {
    (a.0 * s, a.1 * s)
}
fn cdiv(a: C, b: C) -> C {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

/// Spectral radius of one constant step of an Adams scheme at complex z
/// (same map as `kinspray::ode::stability::adams_step_matrix`, complex).
fn adams_radius(k: usize, scheme: kinspray::ode::stability::AdamsScheme, z: C) -> f64 {
    use kinspray::ode::stability::AdamsScheme;
    use kinspray::ode::{AbmMode, adams_bashforth, adams_moulton};
    let f = |r: kinspray::ode::Rational| *r.numer() as f64 / *r.denom() as f64;
    let beta: Vec<f64> = adams_bashforth(k).into_iter().map(f).collect();
    let gamma: Vec<f64> = adams_moulton(k).into_iter().map(f).collect();
    let dim = k + 1;
    let mut m = vec![(0.0, 0.0); dim * dim];
    for col in 0..dim {
        let mut s = vec![(0.0, 0.0); dim];
        s[col] = (1.0, 0.0);
        let (y, hist) = (s[0], &s[1..]);
        let am_hist = (1..k).fold((0.0, 0.0), |acc, j| cadd(acc, cscale(hist[j - 1], gamma[j])));
        let ab = (0..k).fold(y, |acc, j| cadd(acc, cscale(hist[j], beta[j])));
        let (y1, hf1) = match scheme {
            AdamsScheme::Bashforth => (ab, cmul(z, ab)),
            AdamsScheme::Moulton => {
                let y1 = cdiv(cadd(y, am_hist), (1.0 - gamma[0] * z.0, -gamma[0] * z.1));
                (y1, cmul(z, y1))
            }
            AdamsScheme::PredictorCorrector(mode) => {
                let m_corr = mode.corrections();
                let mut yc = ab;
                let mut hf = cmul(z, yc);
                for _ in 0..m_corr {
                    hf = cmul(z, yc);
                    yc = cadd(cadd(y, cscale(hf, gamma[0])), am_hist);
                }
                if mode == AbmMode::Pec { (yc, hf) } else { (yc, cmul(z, yc)) }
            }
        };
        let mut out = vec![(0.0, 0.0); dim];
        out[0] = y1;
        out[1] = hf1;
        out[2..dim].copy_from_slice(&hist[..dim - 2]);
        for row in 0..dim {
            m[row * dim + col] = out[row];
        }
    }
    // Gelfand's formula with renormalisation (20 squarings).
    let mut log = 0.0;
    for _ in 0..20 {
        let mut b = vec![(0.0, 0.0); dim * dim];
        for i in 0..dim {
            for kk in 0..dim {
                for j in 0..dim {
                    b[i * dim + j] = cadd(b[i * dim + j], cmul(m[i * dim + kk], m[kk * dim + j]));
                }
            }
        }
        let norm = b.iter().map(|v| v.0 * v.0 + v.1 * v.1).sum::<f64>().sqrt();
        if norm == 0.0 || !norm.is_finite() {
            return if norm == 0.0 { 0.0 } else { f64::INFINITY };
        }
        log = 2.0 * log + norm.ln();
        m = b.iter().map(|v| cscale(*v, 1.0 / norm)).collect();
    }
    (log / 2f64.powi(20)).exp()
}

/// Stability-region boundaries (first instability along 360 rays from the origin).
pub fn adams_stability_plot(path: &Path) -> Result<(), String> {
    use kinspray::ode::AbmMode;
    use kinspray::ode::stability::AdamsScheme;
    let err = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    let curves: Vec<(String, usize, AdamsScheme)> = vec![
        ("AB4".into(), 4, AdamsScheme::Bashforth),
        ("AM4".into(), 4, AdamsScheme::Moulton),
        ("ABM4 PEC".into(), 4, AdamsScheme::PredictorCorrector(AbmMode::Pec)),
        ("ABM4 PECE".into(), 4, AdamsScheme::PredictorCorrector(AbmMode::Pece)),
        ("ABM2 PECE".into(), 2, AdamsScheme::PredictorCorrector(AbmMode::Pece)),
        ("ABM5 PECE".into(), 5, AdamsScheme::PredictorCorrector(AbmMode::Pece)),
    ];
    let root = SVGBackend::new(path, (640, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption("Adams stability regions (boundary along rays from 0)", ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(35)
        .y_label_area_size(45)
        .build_cartesian_2d(-3.5f64..1.0, -2.5f64..2.5)
        .map_err(|e| err(&e))?;
    chart.configure_mesh().x_desc("Re(hλ)").y_desc("Im(hλ)").draw().map_err(|e| err(&e))?;
    for (i, (name, k, scheme)) in curves.iter().enumerate() {
        let c = COLORS[i % COLORS.len()];
        let mut pts = Vec::new();
        for a in 0..=360 {
            let th = (a as f64).to_radians();
            let dir = (th.cos(), th.sin());
            let stable = |r: f64| adams_radius(*k, *scheme, cscale(dir, r)) <= 1.0 + 1e-6;
            let (mut lo, mut hi) = (0.0, 0.02);
            while hi < 4.0 && stable(hi) {
                lo = hi;
                hi += 0.02;
            }
            if hi < 4.0 {
                for _ in 0..30 {
                    let mid = 0.5 * (lo + hi);
                    if stable(mid) { lo = mid } else { hi = mid }
                }
            }
            pts.push((lo * dir.0, lo * dir.1));
        }
        chart
            .draw_series(LineSeries::new(pts, c.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(name.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}

/// Line series on linear axes.
pub fn line_plot(
    path: &Path,
    title: &str,
    x: &str,
    y: &str,
    series: &[(String, Vec<(f64, f64)>)],
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    let pts = series.iter().flat_map(|s| s.1.iter());
    let (xmin, xmax, ymin, ymax) = pts.fold((f64::INFINITY, f64::NEG_INFINITY, 0.0f64, 0.0f64), |(a, b, c, d), p| {
        (a.min(p.0), b.max(p.0), c.min(p.1), d.max(p.1))
    });
    let (xmin, xmax) = if xmin.is_finite() { (xmin.min(0.0), xmax.max(xmin + 1e-12)) } else { (0.0, 1.0) };
    let root = SVGBackend::new(path, (640, 440)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let pad = 0.05 * (ymax - ymin).max(1e-12);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(xmin..xmax, ymin - pad..ymax + pad)
        .map_err(|e| err(&e))?;
    chart.configure_mesh().x_desc(x).y_desc(y).draw().map_err(|e| err(&e))?;
    for (i, (label, p)) in series.iter().enumerate() {
        let c = COLORS[i % COLORS.len()];
        chart
            .draw_series(LineSeries::new(p.clone(), c.stroke_width(2)))
            .map_err(|e| err(&e))?
            .label(label.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
    }
    legend(&mut chart, SeriesLabelPosition::LowerRight).map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))
}

/// The legend box used by every plot.
fn legend<'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, SVGBackend<'a>, CT>,
    position: SeriesLabelPosition,
) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    chart.configure_series_labels().position(position).background_style(WHITE.mix(0.8)).border_style(BLACK).draw()
}
