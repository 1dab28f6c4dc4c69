//! The damping-ratio-against-U figure (the polar figure of critical U against direction
//! is [`crate::response::plot::polar`]).

use crate::error::Result;
use crate::response::plot::{perr, COLOURS};
use plotters::prelude::*;

/// Damping ratio (%) against U for named curves, with a vertical line at `u_crit`.
pub fn damping_vs_u(
    path: &str,
    title: &str,
    curves: &[(String, Vec<(f64, f64)>)],
    u_crit: Option<f64>,
) -> Result<()> {
    let root = SVGBackend::new(path, (820, 520)).into_drawing_area();
    root.fill(&WHITE).map_err(perr)?;
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, 0.0f64, 0.0f64);
    for (_, c) in curves {
        for &(x, y) in c {
            if x.is_finite() && y.is_finite() {
                x0 = x0.min(x);
                x1 = x1.max(x);
                y0 = y0.min(y);
                y1 = y1.max(y);
            }
        }
    }
    if x0 >= x1 {
        x1 = x0.max(0.0) + 1.0;
        x0 = x0.min(0.0);
    }
    let pad = 0.05 * (y1 - y0).max(1e-6);
    let (y0, y1) = (y0 - pad, y1 + pad);
    let mut ch = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 16))
        .margin(10)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(perr)?;
    ch.configure_mesh()
        .max_light_lines(1)
        .x_desc("mean wind speed U at the girder [m/s]")
        .y_desc("damping ratio ζ [%]")
        .draw()
        .map_err(perr)?;
    ch.draw_series(LineSeries::new(vec![(x0, 0.0), (x1, 0.0)], BLACK))
        .map_err(perr)?;
    if let Some(u) = u_crit {
        ch.draw_series(LineSeries::new(
            vec![(u, y0), (u, y1)],
            RGBColor(120, 120, 120).stroke_width(1),
        ))
        .map_err(perr)?;
    }
    for (i, (name, s)) in curves.iter().enumerate() {
        let col = COLOURS[i % COLOURS.len()];
        ch.draw_series(LineSeries::new(s.iter().copied(), col.stroke_width(2)))
            .map_err(perr)?
            .label(name.as_str())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], col.stroke_width(2)));
    }
    ch.configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 11))
        .draw()
        .map_err(perr)?;
    root.present().map_err(perr)?;
    Ok(())
}
