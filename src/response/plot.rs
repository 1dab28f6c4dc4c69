//! SVG plots of the response: σ along the girder, and max σ against the mean wind
//! direction (Cartesian and polar, like the thesis' Figs 36 and 39–42).

use crate::error::{Error, Result};
use plotters::prelude::*;

/// A plotting error as the library's error (shared with [`crate::stability::plot`]).
pub(crate) fn perr(e: impl std::fmt::Display) -> Error {
    Error::Invalid(format!("plotting failed: {e}"))
}

/// The series colours of the response and stability figures, in order.
pub(crate) const COLOURS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// One panel: a title, axis labels and named series of (x, y) points.
pub struct Panel {
    /// Panel title.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// (name, points).
    pub series: Vec<(String, Vec<(f64, f64)>)>,
}

/// Panels side by side in a grid of `cols` columns, into `path`.
pub fn panels(path: &str, title: &str, panels: &[Panel], cols: usize) -> Result<()> {
    let rows = panels.len().div_ceil(cols.max(1));
    let root =
        SVGBackend::new(path, (560 * cols as u32, 40 + 380 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(perr)?;
    let root = root.titled(title, ("sans-serif", 20)).map_err(perr)?;
    let areas = root.split_evenly((rows, cols));
    for (p, area) in panels.iter().zip(areas.iter()) {
        let pts = p.series.iter().flat_map(|s| s.1.iter());
        let (mut x0, mut x1, mut y1) = (f64::MAX, f64::MIN, 0.0f64);
        for &(x, y) in pts {
            x0 = x0.min(x);
            x1 = x1.max(x);
            if y.is_finite() {
                y1 = y1.max(y);
            }
        }
        if x0 >= x1 {
            x1 = x0 + 1.0;
        }
        let y1 = if y1 > 0.0 { 1.08 * y1 } else { 1.0 };
        let mut ch = ChartBuilder::on(area)
            .caption(&p.title, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, 0.0..y1)
            .map_err(perr)?;
        ch.configure_mesh()
            .max_light_lines(1)
            .x_desc(p.x_label.as_str())
            .y_desc(p.y_label.as_str())
            .y_label_formatter(&|v| format!("{v:.3}"))
            .draw()
            .map_err(perr)?;
        for (i, (name, s)) in p.series.iter().enumerate() {
            let col = COLOURS[i % COLOURS.len()];
            ch.draw_series(LineSeries::new(s.iter().copied(), col.stroke_width(2)))
                .map_err(perr)?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], col.stroke_width(2))
                });
        }
        if p.series.len() > 1 {
            ch.configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 12))
                .draw()
                .map_err(perr)?;
        }
    }
    root.present().map_err(perr)?;
    Ok(())
}

/// Polar panels of max σ against the cardinal direction (North up, clockwise; a point at
/// direction d and radius r is where the wind comes from).
pub fn polar(path: &str, title: &str, panels: &[Panel], cols: usize) -> Result<()> {
    let rows = panels.len().div_ceil(cols.max(1));
    let root =
        SVGBackend::new(path, (460 * cols as u32, 40 + 460 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(perr)?;
    let root = root.titled(title, ("sans-serif", 20)).map_err(perr)?;
    let areas = root.split_evenly((rows, cols));
    for (p, area) in panels.iter().zip(areas.iter()) {
        let rmax = p
            .series
            .iter()
            .flat_map(|s| s.1.iter().map(|q| q.1))
            .filter(|v| v.is_finite())
            .fold(0.0f64, f64::max)
            .max(1e-30)
            * 1.1;
        let mut ch = ChartBuilder::on(area)
            .caption(&p.title, ("sans-serif", 16))
            .margin(12)
            .build_cartesian_2d(-rmax..rmax, -rmax..rmax)
            .map_err(perr)?;
        let grey = RGBColor(200, 200, 200);
        for k in 1..=4 {
            let r = rmax / 1.1 * k as f64 / 4.0;
            ch.draw_series(LineSeries::new(
                (0..=72).map(|i| {
                    let a = (i as f64 * 5.0).to_radians();
                    (r * a.sin(), r * a.cos())
                }),
                grey,
            ))
            .map_err(perr)?;
            ch.draw_series(std::iter::once(Text::new(
                format!("{:.3}", r),
                (r * 0.707, r * 0.707),
                ("sans-serif", 10),
            )))
            .map_err(perr)?;
        }
        for (d, name) in [(0.0f64, "N"), (90.0, "E"), (180.0, "S"), (270.0, "W")] {
            let a = d.to_radians();
            ch.draw_series(LineSeries::new(
                vec![(0.0, 0.0), (rmax / 1.1 * a.sin(), rmax / 1.1 * a.cos())],
                grey,
            ))
            .map_err(perr)?;
            ch.draw_series(std::iter::once(Text::new(
                name.to_string(),
                (rmax * 1.02 * a.sin(), rmax * 1.02 * a.cos()),
                ("sans-serif", 12),
            )))
            .map_err(perr)?;
        }
        for (i, (name, s)) in p.series.iter().enumerate() {
            let col = COLOURS[i % COLOURS.len()];
            let mut pts: Vec<(f64, f64)> = s
                .iter()
                .map(|&(d, r)| (r * d.to_radians().sin(), r * d.to_radians().cos()))
                .collect();
            if let Some(&f) = pts.first() {
                pts.push(f);
            }
            ch.draw_series(LineSeries::new(pts, col.stroke_width(2)))
                .map_err(perr)?
                .label(name.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], col.stroke_width(2))
                });
        }
        if p.series.len() > 1 {
            ch.configure_series_labels()
                .position(SeriesLabelPosition::LowerRight)
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 11))
                .draw()
                .map_err(perr)?;
        }
    }
    root.present().map_err(perr)?;
    Ok(())
}
