//! SVG mode-shape plots in global axes, plan ($`XY`$) and elevation ($`XZ`$),
//! like thesis Fig. 20: each mode scaled so its largest translational
//! component (girder and pontoons) is 1, then multiplied by `scale` metres; a third
//! panel draws the girder torsion $`r_x`$ (girder local axes) along the arc, in the same
//! normalisation (rad per metre of the largest translation). Every panel has a legend.

use plotters::prelude::*;

use super::assembly::BridgeModel;
use super::error::BridgeError;

/// The undeformed girder's colour.
const GREY: RGBColor = RGBColor(170, 170, 170);

fn perr(e: impl std::fmt::Display) -> BridgeError {
    BridgeError::Plot(e.to_string())
}

/// Plot the given modes (1-based) into directory `out`; returns the written
/// file paths (`mode_NNN.svg`).
pub fn plot_modes(
    model: &BridgeModel,
    modes: &[usize],
    scale: f64,
    out: &str,
) -> Result<Vec<String>, BridgeError> {
    if modes.is_empty() {
        return Err(BridgeError::Argument("no modes to plot".into()));
    }
    if !(scale.is_finite() && scale > 0.0) {
        return Err(BridgeError::Argument(format!(
            "scale must be > 0, got {scale}"
        )));
    }
    let n = modes.iter().copied().max().unwrap_or(1);
    if modes.contains(&0) {
        return Err(BridgeError::Argument("modes are numbered from 1".into()));
    }
    std::fs::create_dir_all(out).map_err(|e| BridgeError::io(out, e))?;
    let solved = model.modes(n)?;
    let g = &model.geometry;
    let ng = g.n_girder_nodes();
    let nodes: Vec<nalgebra::Vector3<f64>> = g
        .girder_nodes
        .iter()
        .chain(g.pontoon_nodes.iter())
        .copied()
        .collect();
    let mut files = Vec::new();
    for &mode in modes {
        let k = mode - 1;
        let u = |node: usize, c: usize| solved.shapes[(6 * node + c, k)];
        let mut amax: f64 = 0.0;
        for node in 0..nodes.len() {
            for c in 0..3 {
                amax = amax.max(u(node, c).abs());
            }
        }
        let s = if amax > 0.0 { scale / amax } else { 0.0 };
        let def: Vec<(f64, f64, f64)> = (0..nodes.len())
            .map(|i| {
                (
                    nodes[i].x + s * u(i, 0),
                    nodes[i].y + s * u(i, 1),
                    nodes[i].z + s * u(i, 2),
                )
            })
            .collect();
        let path = format!("{out}/mode_{mode:03}.svg");
        {
            let root = SVGBackend::new(&path, (1000, 1040)).into_drawing_area();
            root.fill(&WHITE).map_err(perr)?;
            let (top, rest) = root.split_vertically(480);
            let (bottom, third) = rest.split_vertically(280);
            let xs = nodes.iter().map(|p| p.x);
            let (xmin, xmax) = xs.fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
            let pad = 1.2 * scale + 50.0;
            let ymin = nodes.iter().map(|p| p.y).fold(f64::MAX, f64::min) - pad;
            let ymax = nodes.iter().map(|p| p.y).fold(f64::MIN, f64::max) + pad;
            let title = format!(
                "Mode {mode}: T = {:.2} s (f = {:.4} Hz), shapes x {scale} m",
                solved.period(k),
                solved.frequency_hz(k)
            );
            let mut plan = ChartBuilder::on(&top)
                .caption(format!("{title} - plan (XY)"), ("sans-serif", 18))
                .margin(10)
                .x_label_area_size(30)
                .y_label_area_size(60)
                .build_cartesian_2d(xmin - pad..xmax + pad, ymin..ymax)
                .map_err(perr)?;
            plan.configure_mesh()
                .max_light_lines(1)
                .x_desc("X [m]")
                .y_desc("Y [m]")
                .draw()
                .map_err(perr)?;
            plan.draw_series(LineSeries::new(
                nodes[..ng].iter().map(|p| (p.x, p.y)),
                &GREY,
            ))
            .map_err(perr)?
            .label("undeformed girder")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREY));
            plan.draw_series(LineSeries::new(
                def[..ng].iter().map(|p| (p.0, p.1)),
                BLUE.stroke_width(2),
            ))
            .map_err(perr)?
            .label(format!("girder, mode shape x {scale} m"))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
            plan.draw_series(
                def[ng..]
                    .iter()
                    .map(|p| Circle::new((p.0, p.1), 2, RED.filled())),
            )
            .map_err(perr)?
            .label("pontoons, displaced")
            .legend(|(x, y)| Circle::new((x + 10, y), 3, RED.filled()));
            plan.configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()
                .map_err(perr)?;
            let zpad = 1.2 * scale;
            let mut elev = ChartBuilder::on(&bottom)
                .caption("elevation (XZ)", ("sans-serif", 16))
                .margin(10)
                .x_label_area_size(30)
                .y_label_area_size(60)
                .build_cartesian_2d(xmin - pad..xmax + pad, -zpad..g.params.bridge_height + zpad)
                .map_err(perr)?;
            elev.configure_mesh()
                .max_light_lines(1)
                .x_desc("X [m]")
                .y_desc("Z [m]")
                .draw()
                .map_err(perr)?;
            elev.draw_series(LineSeries::new(
                nodes[..ng].iter().map(|p| (p.x, p.z)),
                &GREY,
            ))
            .map_err(perr)?
            .label("undeformed girder")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREY));
            elev.draw_series(LineSeries::new(
                def[..ng].iter().map(|p| (p.0, p.2)),
                BLUE.stroke_width(2),
            ))
            .map_err(perr)?
            .label(format!("girder, mode shape x {scale} m"))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE.stroke_width(2)));
            elev.draw_series(
                def[ng..]
                    .iter()
                    .map(|p| Circle::new((p.0, p.2), 2, RED.filled())),
            )
            .map_err(perr)?
            .label("pontoons, displaced")
            .legend(|(x, y)| Circle::new((x + 10, y), 3, RED.filled()));
            elev.configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()
                .map_err(perr)?;
            // girder torsion r_x in the girder's local axes, same normalisation as above
            let arc = g.girder_arc_coordinates();
            let local = model.girder_local_shape(&solved, k);
            let rx: Vec<f64> = local
                .iter()
                .map(|d| d[3] / amax.max(f64::MIN_POSITIVE))
                .collect();
            let rmax = rx.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let rlim = if rmax > 0.0 { 1.15 * rmax } else { 1.0 };
            let smax = arc.last().copied().unwrap_or(1.0).max(1.0);
            let mut tors = ChartBuilder::on(&third)
                .caption(
                    format!(
                        "girder torsion rx (local axes), max |rx| = {rmax:.3e} rad per m of the largest translation"
                    ),
                    ("sans-serif", 16),
                )
                .margin(10)
                .x_label_area_size(30)
                .y_label_area_size(70)
                .build_cartesian_2d(0.0..smax, -rlim..rlim)
                .map_err(perr)?;
            tors.configure_mesh()
                .max_light_lines(1)
                .x_desc("arc length s from the South end [m]")
                .y_desc("rx [rad/m]")
                .draw()
                .map_err(perr)?;
            tors.draw_series(LineSeries::new([(0.0, 0.0), (smax, 0.0)], &GREY))
                .map_err(perr)?
                .label("zero")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREY));
            tors.draw_series(LineSeries::new(
                arc.iter().copied().zip(rx.iter().copied()),
                MAGENTA.stroke_width(2),
            ))
            .map_err(perr)?
            .label("torsion rx of the girder")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], MAGENTA.stroke_width(2)));
            tors.configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()
                .map_err(perr)?;
            root.present().map_err(perr)?;
        }
        files.push(path);
    }
    Ok(files)
}
