//! The derivation book's figures, written by `skewwind book-figures` into
//! `derivations/figures/` and checked for staleness by `tests/book_figures.rs` (as the
//! generated pages are by `tests/book_pages.rs`). Three sets, each from the library
//! function its own command uses:
//!
//! * `fits/`: the four wind-tunnel fits over their data, against β and against θ
//!   ([`crate::windtunnel::plot::plot_all`], the figures of `skewwind plot-fits`), on the
//!   shipped Tables 13–19;
//! * `flutter/`: the nine non-zero quasi-static flutter derivatives (eqs 109–117) against
//!   β at θ = 0 on the Bjørnafjord constrained fit, for the formulations that model the
//!   self-excited forces over every β ([`flutter_figure`], from [`crate::flutter::table::rows`],
//!   the rows of `skewwind flutter`);
//! * `modes/`: the first mode shapes of the Bjørnafjord model in plan and elevation
//!   ([`crate::bridge::plot::plot_modes`], the figures of `skewwind bridge plot-modes`), on the
//!   default model (calibrated added mass, end DOFs eliminated, no axial force).
//!
//! SVG from plotters is plain text without time stamps, so regenerating gives the same
//! bytes.

use crate::coefficients::{self, DynModel};
use crate::error::{Error, Result};
use crate::flutter::table::{rows, Rows};
use crate::formulation::scanlan::{scaled_name, Convention};
use crate::formulation::{self, DynFormulation};
use crate::setting::Section;
use plotters::prelude::*;
use std::path::Path;

/// The model of the flutter figure.
pub const FLUTTER_MODEL: &str = "bjornafjord-constrained";
/// The formulations of the flutter figure, in drawing order (the first is the reference,
/// whose data domain is shaded).
pub const FLUTTER_FORMULATIONS: [&str; 4] = ["costa3d", "costa2d", "cosine", "zhu"];
/// The inclination θ (deg) of the flutter figure.
pub const FLUTTER_THETA_DEG: f64 = 0.0;
/// The β step (deg) of the flutter figure.
pub const FLUTTER_BETA_STEP_DEG: f64 = 2.5;
/// The indices into [`crate::formulation::scanlan::NAMES`] of the derivatives eqs 109–117 print (i = 1, 3, 5; the
/// others are zero, eqs 104–108).
pub const FLUTTER_PANELS: [usize; 9] = [0, 2, 4, 6, 8, 10, 12, 14, 16];
/// The modes of the mode-shape figures (1-based).
pub const MODES: [usize; 6] = [1, 2, 3, 4, 5, 6];
/// Their scale (m per unit-normalised shape).
pub const MODE_SCALE: f64 = 200.0;

const COLORS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
];

fn perr(e: impl std::fmt::Display) -> Error {
    Error::Invalid(format!("plotting the flutter figure: {e}"))
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> Error + '_ {
    move |source| Error::Io {
        path: path.display().to_string(),
        source,
    }
}

/// The file name of the flutter figure.
pub fn flutter_file_name() -> String {
    format!(
        "flutter_derivatives_{FLUTTER_MODEL}_theta_{}.svg",
        FLUTTER_THETA_DEG
    )
}

/// The flutter figure (SVG text): the derivatives of [`FLUTTER_PANELS`] (thesis convention,
/// k-scaled as `skewwind flutter` prints them) against β ∈ [0°, 180°] at θ, one curve per
/// formulation; grey where `model` is read outside its data domain (by the first
/// formulation). Points a formulation leaves out (outside its domain) break its curve.
pub fn flutter_figure(
    formulations: &[&dyn DynFormulation],
    model: &dyn DynModel,
    theta_deg: f64,
    beta_step_deg: f64,
) -> Result<String> {
    let tables: Vec<(&str, Rows)> = formulations
        .iter()
        .map(|f| {
            Ok((
                f.info().id,
                rows(
                    *f,
                    model,
                    Section::default(),
                    theta_deg,
                    beta_step_deg,
                    Convention::Thesis,
                )?,
            ))
        })
        .collect::<Result<_>>()?;
    // β intervals outside the data domain, from the reference's rows (half a step each side).
    let mut outside: Vec<(f64, f64)> = Vec::new();
    if let Some((_, t)) = tables.first() {
        for r in &t.rows {
            if r.in_data_domain == Some(false) {
                let lo = (r.beta_deg - 0.5 * beta_step_deg).max(0.0);
                let hi = (r.beta_deg + 0.5 * beta_step_deg).min(180.0);
                match outside.last_mut() {
                    Some(last) if (last.1 - lo).abs() < 1e-9 => last.1 = hi,
                    _ => outside.push((lo, hi)),
                }
            }
        }
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (1200, 1000)).into_drawing_area();
        root.fill(&WHITE).map_err(perr)?;
        let title = format!(
            "quasi-static flutter derivatives (thesis convention, k-scaled), {}, theta = {} deg; grey: outside the model's data domain",
            model.model_name(),
            theta_deg
        );
        let root = root.titled(&title, ("sans-serif", 18)).map_err(perr)?;
        let panels = root.split_evenly((3, 3));
        for (p, (panel, &index)) in panels.iter().zip(FLUTTER_PANELS.iter()).enumerate() {
            let series: Vec<Vec<Vec<(f64, f64)>>> = tables
                .iter()
                .map(|(_, t)| pieces(t, index, beta_step_deg))
                .collect();
            let (mut lo, mut hi) = series
                .iter()
                .flatten()
                .flatten()
                .fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
            if lo > hi {
                (lo, hi) = (-1.0, 1.0);
            }
            let pad = ((hi - lo) * 0.08).max(1e-3);
            let (lo, hi) = (lo - pad, hi + pad);
            let mut chart = ChartBuilder::on(panel)
                .caption(scaled_name(index), ("sans-serif", 16))
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(50)
                .build_cartesian_2d(0.0..180.0, lo..hi)
                .map_err(perr)?;
            chart
                .configure_mesh()
                .x_desc("β [deg]")
                .x_labels(7)
                .y_labels(6)
                .max_light_lines(1)
                .y_label_formatter(&|v| format!("{v:.2}"))
                .draw()
                .map_err(perr)?;
            chart
                .draw_series(outside.iter().map(|&(a, b)| {
                    Rectangle::new(
                        [(a, lo), (b, hi)],
                        RGBColor(120, 120, 120).mix(0.15).filled(),
                    )
                }))
                .map_err(perr)?;
            for (k, ((id, _), pcs)) in tables.iter().zip(series).enumerate() {
                let color = COLORS[k % COLORS.len()];
                let width = if k == 0 { 3 } else { 2 };
                let mut first = true;
                for piece in pcs {
                    let drawn = chart
                        .draw_series(LineSeries::new(piece, color.stroke_width(width)))
                        .map_err(perr)?;
                    if first && p == 0 {
                        drawn.label(*id).legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
                        });
                    }
                    first = false;
                }
            }
            if p == 0 {
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperRight)
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .label_font(("sans-serif", 12))
                    .draw()
                    .map_err(perr)?;
            }
        }
        root.present().map_err(perr)?;
    }
    Ok(svg)
}

/// The curve of derivative `index` over a table's rows, broken where rows are missing.
fn pieces(t: &Rows, index: usize, step: f64) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut last: Option<f64> = None;
    for r in &t.rows {
        let pt = (r.beta_deg, r.jacobian.0[index]);
        match (out.last_mut(), last) {
            (Some(piece), Some(b)) if r.beta_deg - b < 1.5 * step => piece.push(pt),
            _ => out.push(vec![pt]),
        }
        last = Some(r.beta_deg);
    }
    out
}

/// Write every book figure under `dir` (`fits/`, `flutter/`, `modes/`); returns the paths
/// written, in order. Other files under `dir` are left alone.
pub fn book_figures(dir: &Path) -> Result<Vec<String>> {
    let mut files = Vec::new();
    let fits = dir.join("fits");
    let data = crate::windtunnel::Dataset::embedded()?;
    files.extend(crate::windtunnel::plot::plot_all(&data, &fits)?);

    let flutter_dir = dir.join("flutter");
    std::fs::create_dir_all(&flutter_dir).map_err(io_err(&flutter_dir))?;
    let model = coefficients::load(FLUTTER_MODEL)?;
    let fs: Vec<&dyn DynFormulation> = FLUTTER_FORMULATIONS
        .iter()
        .map(|id| formulation::by_id(id))
        .collect::<Result<_>>()?;
    let svg = flutter_figure(
        &fs,
        model.as_ref(),
        FLUTTER_THETA_DEG,
        FLUTTER_BETA_STEP_DEG,
    )?;
    let path = flutter_dir.join(flutter_file_name());
    std::fs::write(&path, svg).map_err(io_err(&path))?;
    files.push(path.display().to_string());

    let modes_dir = dir.join("modes");
    let bridge = crate::bridge::cli::build_model(&default_bridge_args()?)?;
    files.extend(crate::bridge::plot::plot_modes(
        &bridge,
        &MODES,
        MODE_SCALE,
        &modes_dir.display().to_string(),
    )?);
    Ok(files)
}

/// The default bridge model options: what `skewwind bridge plot-modes` uses without
/// options (parsed, so every option keeps its command-line default).
fn default_bridge_args() -> Result<crate::bridge::cli::ModelArgs> {
    use clap::Parser;
    #[derive(Parser)]
    struct Defaults {
        #[command(flatten)]
        model: crate::bridge::cli::ModelArgs,
    }
    Defaults::try_parse_from(["skewwind-bridge"])
        .map(|d| d.model)
        .map_err(|e| Error::Invalid(format!("default bridge model options: {e}")))
}
