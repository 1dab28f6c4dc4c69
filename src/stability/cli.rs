//! `skewwind stability`: the critical mean wind speed of the Bjørnafjord bridge per
//! direction, formulation and self-excited variant (issue 15 items 2 and 4), with CSV and
//! SVG outputs.

use super::derivatives;
use super::direction::{analyse_direction, analyse_direction_fd, DirectionStability, FdBridge};
use super::pk::{pk_damping_curves, PkStability};
use super::plot;
use super::track::{track, SearchOptions, Stability};
use crate::coefficients;
use crate::error::{Error, Result};
use crate::formulation::{self, DynFormulation, Section};
use crate::response::cli::{create_dir, dir_tag, progress, write};
use crate::response::{self, Aero, BridgeBase, Variant};
use crate::wind;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// The formulations of the grid (ids resolved through [`formulation::by_id`]).
pub const GRID_FORMULATIONS: [&str; 4] = ["costa3d", "zhu", "costa2d", "cosine"];

/// The default number of modes of `skewwind stability` (see `derivations/stability.md`).
pub const DEFAULT_MODES: usize = 40;

/// Arguments of `skewwind stability`.
#[derive(Debug, Clone, clap::Args)]
pub struct StabilityArgs {
    /// Buffeting formulation ids, comma-separated (default: the grid).
    #[arg(long, default_value = "costa3d,zhu,costa2d,cosine")]
    pub formulation: String,
    /// Self-excited variants, comma-separated: 6dof, `3dof-<formulation>`, or `supported`
    /// (every variant with self-excited forces that each formulation supports). `none` has
    /// nothing to analyse and is an error.
    #[arg(long, default_value = "6dof")]
    pub self_excited: String,
    /// Coefficient file or built-in model.
    #[arg(long, default_value = "bjornafjord-constrained")]
    pub coefficients: String,
    /// Frequency-dependent flutter derivatives: `theodorsen` (the flat plate) or a CSV file
    /// (`derivations/stability.md` § 6: `u_red` or `K`, optional `beta_deg`, P1…A6, Scanlan
    /// convention with h and L up). Adds the series `derivatives/<name>`, solved by p-k.
    #[arg(long)]
    pub derivatives: Option<String>,
    /// Cardinal directions the wind comes from (deg): `280`, `280,340` or the half-open
    /// range `A:B:S`. With a range, the two half-steps beside each series' minimum are added.
    #[arg(long, default_value = "0:360:10")]
    pub directions: String,
    /// Do not add the half-steps beside the minimum.
    #[arg(long)]
    pub no_refine: bool,
    /// The highest mean wind speed searched (m/s at the girder).
    #[arg(long, default_value_t = 150.0)]
    pub u_max: f64,
    /// The largest step of the U scan (m/s).
    #[arg(long, default_value_t = 1.0)]
    pub du: f64,
    /// Number of modes.
    #[arg(long, default_value_t = DEFAULT_MODES)]
    pub modes: usize,
    /// Pontoon potential damping ζ_h (%), weighted by each mode's pontoon mass share: the
    /// constant model's, or with a database added on top of its radiation damping (a
    /// sensitivity).
    #[arg(long, default_value_t = 0.0)]
    pub hydro_damping: f64,
    /// Pontoon hydrodynamics, as `response --hydro`: `constant` (with --hydro-damping),
    /// `fixed-periods` (the shipped BEM database at the author's fixed periods: the mode
    /// tracker), `frequency-dependent` or a database FILE (A(ω), B(ω) at each root's
    /// frequency: a p-k scan at --du steps, `derivations/stability.md` § 7).
    #[arg(long, default_value = "constant")]
    pub hydro: String,
    /// Worker threads (default: all cores); results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
}

/// One (formulation, variant) series of the grid.
#[derive(Clone, Copy)]
pub struct Pair {
    /// The buffeting formulation.
    pub formulation: &'static dyn DynFormulation,
    /// The self-excited variant.
    pub variant: Variant,
    /// Whether it came from `supported` (and is dropped, not an error, where the girder's
    /// skew is outside its self-excited formulation's domain).
    pub expanded: bool,
}

impl std::fmt::Debug for Pair {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.label())
    }
}

impl Pair {
    /// `<formulation>/<variant>`.
    pub fn label(&self) -> String {
        format!("{}/{}", self.formulation.info().id, self.variant.label())
    }
}

/// The (formulation, variant) pairs of the arguments; an unsupported pair is an error
/// naming the variants the formulation supports.
pub fn pairs(formulations: &str, variants: &str) -> Result<Vec<Pair>> {
    let mut out = Vec::new();
    let fs: Vec<&str> = formulations
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    if fs.is_empty() {
        return Err(Error::Invalid("--formulation: no formulation given".into()));
    }
    let vs: Vec<&str> = variants
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    if vs.is_empty() {
        return Err(Error::Invalid("--self-excited: no variant given".into()));
    }
    for id in fs {
        let f = formulation::by_id(id)?;
        let supported: Vec<Variant> = response::supported_variants(f)
            .into_iter()
            .filter(|v| !matches!(v, Variant::None))
            .collect();
        for &name in &vs {
            if name == "supported" {
                if supported.is_empty() {
                    return Err(Error::Invalid(format!(
                        "formulation {id} supports no self-excited variant: nothing to analyse"
                    )));
                }
                out.extend(supported.iter().map(|&variant| Pair {
                    formulation: f,
                    variant,
                    expanded: true,
                }));
                continue;
            }
            let variant = Variant::parse(name)?;
            if matches!(variant, Variant::None) {
                return Err(Error::Invalid(
                    "--self-excited none: without self-excited forces there is nothing to analyse \
                     (choose 6dof, 3dof-<formulation> or supported)"
                        .into(),
                ));
            }
            variant.check_pair(f).map_err(|e| {
                Error::Invalid(format!(
                    "the grid does not support {id} with {name}: {e} (supported for {id}: {})",
                    supported
                        .iter()
                        .map(|v| v.label())
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
            })?;
            out.push(Pair {
                formulation: f,
                variant,
                expanded: false,
            });
        }
    }
    Ok(out)
}

/// The yaw at which [`skew_pairs`] probes a variant's self-excited formulation (deg): the
/// curved Bjørnafjord girder has about ±29° of yaw along it even at β_G = 0.
pub const SKEW_PROBE_DEG: f64 = 30.0;

/// The pairs whose self-excited forces are defined under a skew mean wind: a 3-DOF variant's
/// formulation must accept β = [`SKEW_PROBE_DEG`] with `model` (`3dof-normal` does not: the
/// normal-wind theory is defined at β = 0 and 180° only). A pair that fails is dropped when it
/// came from `supported`, and is an error naming the formulation's domain when it was named.
pub fn skew_pairs(pairs: Vec<Pair>, model: &dyn coefficients::DynModel) -> Result<Vec<Pair>> {
    let wind = crate::frames::MeanWind::new(SKEW_PROBE_DEG.to_radians(), 0.0, 10.0)?;
    let s = crate::formulation::Setting {
        wind,
        section: Section::default(),
        model,
    };
    let mut out = Vec::with_capacity(pairs.len());
    for p in pairs {
        let Variant::Scanlan3(g) = p.variant else {
            out.push(p);
            continue;
        };
        match g.validate(&s) {
            Ok(()) => out.push(p),
            Err(_) if p.expanded => {}
            Err(e) => {
                return Err(Error::Invalid(format!(
                    "{}: the self-excited forces of {} are not defined under a skew wind                      (domain of {}: {}; at β = {SKEW_PROBE_DEG}°: {e}); the curved girder has                      yaw along it at every direction",
                    p.label(),
                    p.variant.label(),
                    g.info().id,
                    g.info().domain
                )))
            }
        }
    }
    if out.is_empty() {
        return Err(Error::Invalid(
            "no (formulation, variant) pair has self-excited forces defined under a skew wind"
                .into(),
        ));
    }
    Ok(out)
}

/// The half-steps beside the minimum critical speed of `rows` (directions wrapped to
/// [0°, 360°)) that are not yet in it.
pub fn refinement(rows: &[(f64, Option<f64>)], step: f64) -> Vec<f64> {
    let min = rows
        .iter()
        .filter_map(|(d, u)| u.map(|u| (*d, u)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    let Some((d, _)) = min else {
        return Vec::new();
    };
    [d - 0.5 * step, d + 0.5 * step]
        .into_iter()
        .map(|x| x.rem_euclid(360.0))
        .filter(|x| rows.iter().all(|(d, _)| (d - x).abs() > 1e-9))
        .collect()
}

/// The CSV header of `critical.csv`.
pub const CSV_HEADER: &str = "formulation,variant,direction_deg,beta_g_deg,result,u_crit_mps,f_crit_hz,zeta_at_crossing,dominant_mode,modes_involved,structural_f_hz_of_branch,stable_up_to_mps\n";

/// One line of `critical.csv` (modes 1-based; `modes_involved` = mode:participation down
/// to 5 %).
pub fn csv_line(pair: &Pair, r: &DirectionStability) -> String {
    csv_row(
        pair.formulation.info().id,
        &pair.variant.label(),
        r.direction,
        r.beta_g,
        &r.stability,
    )
}

/// One line of `critical.csv` for the series `formulation`/`variant`.
pub fn csv_row(
    formulation: &str,
    variant: &str,
    direction: f64,
    beta_g: f64,
    stability: &Stability,
) -> String {
    let head = format!("{formulation},{variant},{direction},{beta_g:.6}");
    match stability {
        Stability::Unstable(c) => {
            let modes: Vec<String> = c
                .modes(0.05)
                .iter()
                .map(|(k, p)| format!("{}:{p:.3}", k + 1))
                .collect();
            format!(
                "{head},{},{:.6},{:.6},{:.3e},{},{},{:.6},\n",
                c.kind.label(),
                c.u,
                c.frequency_hz(),
                c.root.zeta(),
                c.root.dominant().0 + 1,
                modes.join(";"),
                c.root0.frequency_hz()
            )
        }
        Stability::Stable { u_max } => format!("{head},stable,,,,,,,{u_max}\n"),
    }
}

/// A named curve of (U, ζ %) points.
pub type Curve = (String, Vec<(f64, f64)>);

/// The damping curves (ζ in %) of a direction over [0, u_end] in `steps` steps: the
/// critical branch and the `extra` branches of lowest minimum damping, one per conjugate
/// pair (Im λ ≥ 0 at U = 0), labelled by their structural frequency.
pub fn damping_curves(
    r: &DirectionStability,
    u_end: f64,
    steps: usize,
    extra: usize,
) -> Result<Vec<Curve>> {
    let us: Vec<f64> = (0..=steps)
        .map(|i| u_end * i as f64 / steps as f64)
        .collect();
    let roots = track(&r.qs, &us)?;
    let nb = roots[0].len();
    let mut cands: Vec<(usize, f64)> = (0..nb)
        .filter(|&b| roots[0][b].lambda.im >= 0.0)
        .map(|b| {
            let m = roots
                .iter()
                .map(|rs| rs[b].zeta())
                .fold(f64::INFINITY, f64::min);
            (b, m)
        })
        .collect();
    cands.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut chosen: Vec<usize> = Vec::new();
    if let Stability::Unstable(c) = &r.stability {
        let b = c.branch;
        // the member of the pair with Im λ ≥ 0 at U = 0
        let b = if roots[0][b].lambda.im >= 0.0 {
            b
        } else {
            (0..nb)
                .filter(|&j| roots[0][j].lambda.im >= 0.0)
                .min_by(|&i, &j| {
                    let di = (roots[0][i].lambda - roots[0][b].lambda.conj()).norm();
                    let dj = (roots[0][j].lambda - roots[0][b].lambda.conj()).norm();
                    di.total_cmp(&dj)
                })
                .unwrap_or(b)
        };
        chosen.push(b);
    }
    for (b, _) in cands {
        if chosen.len() > extra {
            break;
        }
        if !chosen.contains(&b) {
            chosen.push(b);
        }
    }
    Ok(chosen
        .into_iter()
        .map(|b| {
            let r0 = &roots[0][b];
            let name = format!(
                "branch of mode {} ({:.4} Hz)",
                r0.dominant().0 + 1,
                r0.frequency_hz()
            );
            let pts = us
                .iter()
                .zip(&roots)
                .map(|(u, rs)| (*u, 100.0 * rs[b].zeta()))
                .collect();
            (name, pts)
        })
        .collect())
}

/// Run `skewwind stability`; returns the summary to print.
pub fn run(a: StabilityArgs) -> Result<String> {
    crate::response::cli::with_threads(a.threads, || run_inner(a))
}

type SeriesRows = Vec<DirectionStability>;

fn run_pairs(
    jobs: &[(usize, f64)],
    pairs: &[Pair],
    problem: &response::ResponseProblem,
    model: &dyn coefficients::DynModel,
    opt: &SearchOptions,
) -> Result<Vec<(usize, DirectionStability)>> {
    let pb = progress(jobs.len(), "directions");
    let res: Vec<Result<(usize, DirectionStability)>> = jobs
        .par_iter()
        .map(|&(p, d)| {
            let aero = Aero {
                formulation: pairs[p].formulation,
                model,
                section: Section::default(),
                variant: pairs[p].variant,
            };
            let r = analyse_direction(problem, &aero, d, opt)
                .map_err(|e| Error::Invalid(format!("{} at {d}°: {e}", pairs[p].label())));
            pb.inc(1);
            r.map(|r| (p, r))
        })
        .collect();
    pb.finish_and_clear();
    res.into_iter().collect()
}

fn run_inner(a: StabilityArgs) -> Result<String> {
    if !(a.hydro_damping.is_finite() && a.hydro_damping >= 0.0 && a.hydro_damping < 100.0) {
        return Err(Error::Invalid(format!(
            "--hydro-damping {} must be in [0, 100) %",
            a.hydro_damping
        )));
    }
    let opt = SearchOptions {
        u_max: a.u_max,
        du: a.du,
        ..SearchOptions::default()
    };
    if !(a.u_max.is_finite() && a.u_max > 0.0) {
        return Err(Error::Invalid(format!(
            "--u-max {} must be a positive speed (m/s)",
            a.u_max
        )));
    }
    if !(a.du.is_finite() && a.du > 0.0 && a.du <= a.u_max) {
        return Err(Error::Invalid(format!(
            "--du {} must be positive and at most --u-max",
            a.du
        )));
    }
    let directions = wind::parse_directions(&a.directions)?;
    let pairs = pairs(&a.formulation, &a.self_excited)?;
    let source = a
        .derivatives
        .as_deref()
        .map(derivatives::load)
        .transpose()?;
    let model = coefficients::load(&a.coefficients)?;
    let pairs = skew_pairs(pairs, model.as_ref())?;
    // --hydro-damping: the constant model's ζ_h, or with a database a modal damping added on
    // top of its radiation damping (a sensitivity; `derivations/response.md` § 18)
    let extra = response::HydroDamping {
        zeta: a.hydro_damping / 100.0,
    };
    let hm = response::hydro::parse_hydro(
        &a.hydro,
        if a.hydro == "constant" {
            extra.zeta
        } else {
            0.0
        },
        1.0,
        1025.0,
        response::hydro::SHIPPED,
    )?;
    create_dir(&a.out)?;
    let base = BridgeBase::with_hydro(a.modes, &hm)?;
    let problem = base.problem_with_damping(&hm, extra)?;
    let jobs: Vec<(usize, f64)> = (0..pairs.len())
        .flat_map(|p| directions.iter().map(move |&d| (p, d)))
        .collect();
    let mut results = run_pairs(&jobs, &pairs, &problem, model.as_ref(), &opt)?;
    let step =
        (a.directions.contains(':') && directions.len() > 1).then(|| directions[1] - directions[0]);
    if let (Some(step), false) = (step, a.no_refine) {
        let mut extra = Vec::new();
        for p in 0..pairs.len() {
            let rows: Vec<(f64, Option<f64>)> = results
                .iter()
                .filter(|(q, _)| *q == p)
                .map(|(_, r)| (r.direction, r.stability.critical_u()))
                .collect();
            extra.extend(refinement(&rows, step).into_iter().map(|d| (p, d)));
        }
        results.extend(run_pairs(&extra, &pairs, &problem, model.as_ref(), &opt)?);
    }
    let mut series: Vec<SeriesRows> = vec![Vec::new(); pairs.len()];
    for (p, r) in results {
        series[p].push(r);
    }
    for s in &mut series {
        s.sort_by(|a, b| a.direction.total_cmp(&b.direction));
    }
    let fd = match &source {
        Some(src) => {
            let pb = progress(directions.len(), "directions (p-k)");
            let rows: Vec<Result<FdRow>> = directions
                .par_iter()
                .map(|&d| {
                    let r =
                        analyse_direction_fd(&problem, src.as_ref(), Section::default(), d, &opt)
                            .map(|(beta_g, r)| FdRow {
                                direction: d,
                                beta_g,
                                result: r,
                            })
                            .map_err(|e| {
                                Error::Invalid(format!("derivatives {} at {d}°: {e}", src.name()))
                            });
                    pb.inc(1);
                    r
                })
                .collect();
            pb.finish_and_clear();
            Some(FdSeries {
                name: src.name(),
                rows: rows.into_iter().collect::<Result<Vec<_>>>()?,
                problem: &problem,
                source: src.as_ref(),
            })
        }
        None => None,
    };
    write_outputs(
        &a.out,
        &pairs,
        &series,
        fd.as_ref(),
        &opt,
        a.modes,
        &model.model_name(),
    )
}

/// One direction of the frequency-dependent series.
pub struct FdRow {
    /// The cardinal direction (deg).
    pub direction: f64,
    /// β_G (deg).
    pub beta_g: f64,
    /// The p-k result.
    pub result: PkStability,
}

/// The frequency-dependent series of a run.
pub struct FdSeries<'a> {
    /// The derivatives' name (`theodorsen` or the file).
    pub name: String,
    /// Per direction, increasing.
    pub rows: Vec<FdRow>,
    /// The bridge.
    pub problem: &'a response::ResponseProblem,
    /// The derivatives.
    pub source: &'a dyn derivatives::DerivativeSource,
}

fn write_outputs(
    out: &Path,
    pairs: &[Pair],
    series: &[SeriesRows],
    fd: Option<&FdSeries<'_>>,
    opt: &SearchOptions,
    modes: usize,
    model: &str,
) -> Result<String> {
    let mut csv = String::from(CSV_HEADER);
    let hydro_pk = series.iter().flatten().any(|r| r.hydro_pk.is_some());
    let mut summary = format!(
        "# Critical mean wind speed (quasi-steady{}), {model}, {modes} modes, U ≤ {} m/s\n\n\
         | formulation | variant | lowest U_crit [m/s] | direction [deg] | kind | f [Hz] | dominant mode |\n\
         |---|---|---|---|---|---|---|\n",
        if hydro_pk {
            "; frequency-dependent pontoon hydrodynamics, p-k"
        } else {
            ""
        },
        opt.u_max
    );
    let mut notes: Vec<String> = Vec::new();
    for (pair, rows) in pairs.iter().zip(series) {
        for r in rows {
            csv.push_str(&csv_line(pair, r));
        }
        let worst = rows
            .iter()
            .filter_map(|r| match &r.stability {
                Stability::Unstable(c) => Some((r, c)),
                Stability::Stable { .. } => None,
            })
            .min_by(|a, b| a.1.u.total_cmp(&b.1.u));
        let tag = format!("{}_{}", pair.formulation.info().id, pair.variant.label());
        match worst {
            Some((r, c)) => {
                summary.push_str(&format!(
                    "| {} | {} | {:.2} | {} | {} | {:.4} | {} |\n",
                    pair.formulation.info().id,
                    pair.variant.label(),
                    c.u,
                    r.direction,
                    c.kind.label(),
                    c.frequency_hz(),
                    c.root.dominant().0 + 1
                ));
                let u_end = (1.25 * c.u).min(opt.u_max).max(c.u);
                let curves = match &r.hydro_pk {
                    None => damping_curves(r, u_end, 150, 5)?,
                    Some(s) => vec![(
                        "least damped root (p-k, frequency-dependent hydrodynamics)".to_string(),
                        s.curve.clone(),
                    )],
                };
                let mut dcsv = String::from("branch,u_mps,zeta_pct\n");
                for (name, pts) in &curves {
                    for (u, z) in pts {
                        dcsv.push_str(&format!("\"{name}\",{u:.6},{z:.6e}\n"));
                    }
                }
                write(&out.join(format!("damping_{tag}.csv")), &dcsv)?;
                plot::damping_vs_u(
                    &out.join(format!("damping_{tag}.svg")).display().to_string(),
                    &format!(
                        "{}: wind from {}°, U_crit = {:.2} m/s ({})",
                        pair.label(),
                        dir_tag(r.direction),
                        c.u,
                        c.kind.label()
                    ),
                    &curves,
                    Some(c.u),
                )?;
            }
            None => summary.push_str(&format!(
                "| {} | {} | stable up to {} | | | | |\n",
                pair.formulation.info().id,
                pair.variant.label(),
                rows.iter()
                    .map(|r| match r.stability {
                        Stability::Stable { u_max } => u_max,
                        Stability::Unstable(_) => opt.u_max,
                    })
                    .fold(opt.u_max, f64::min)
            )),
        }
        let beyond: usize = rows
            .iter()
            .filter_map(|r| r.hydro_pk.as_ref().map(|s| s.beyond_table))
            .max()
            .unwrap_or(0);
        if beyond > 0 {
            notes.push(format!(
                "{}: at some speeds up to {beyond} roots of the p-k search left the hydrodynamic database's frequencies; they were judged on the start system (the fixed-period added mass, no radiation damping), never on extrapolated matrices",
                pair.label()
            ));
        }
    }
    if let Some(fd) = fd {
        for r in &fd.rows {
            csv.push_str(&csv_row(
                "derivatives",
                &fd.name,
                r.direction,
                r.beta_g,
                &r.result.stability,
            ));
        }
        let worst = fd
            .rows
            .iter()
            .filter_map(|r| match &r.result.stability {
                Stability::Unstable(c) => Some((r, c)),
                Stability::Stable { .. } => None,
            })
            .min_by(|a, b| a.1.u.total_cmp(&b.1.u));
        let from = fd
            .rows
            .iter()
            .map(|r| r.result.u_start)
            .fold(0.0f64, f64::max);
        match worst {
            Some((r, c)) => summary.push_str(&format!(
                "| derivatives (p-k) | {} | {:.2} | {} | {} | {:.4} | {} |\n",
                fd.name,
                c.u,
                r.direction,
                c.kind.label(),
                c.frequency_hz(),
                c.root.dominant().0 + 1
            )),
            None => summary.push_str(&format!(
                "| derivatives (p-k) | {} | stable up to {} | | | | |\n",
                fd.name, opt.u_max
            )),
        }
        if let Some((r, c)) = worst {
            // the damping of the p-k branches against U at the critical direction: the
            // critical branch and the five least damped others
            let problem = fd.problem;
            let src = fd.source;
            let bridge = FdBridge::new(problem, src, Section::default(), r.direction)?;
            let u_end = (1.25 * c.u).min(opt.u_max).max(c.u);
            let n = 60;
            let us: Vec<f64> = (1..=n).map(|i| u_end * i as f64 / n as f64).collect();
            let mut curves = pk_damping_curves(&bridge, &us, opt.du)?;
            let f0 = c.root0.frequency_hz();
            curves.sort_by(|a, b| {
                let ka = (a.0 - f0).abs() > 1e-12;
                let kb = (b.0 - f0).abs() > 1e-12;
                let ma = a.1.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
                let mb = b.1.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
                (ka, ma)
                    .partial_cmp(&(kb, mb))
                    .unwrap_or(std::cmp::Ordering::Equal)
            });
            curves.truncate(6);
            let named: Vec<Curve> = curves
                .into_iter()
                .map(|(f, pts)| (format!("p-k branch from {f:.4} Hz"), pts))
                .collect();
            let mut dcsv = String::from("branch,u_mps,zeta_pct\n");
            for (name, pts) in &named {
                for (u, z) in pts {
                    dcsv.push_str(&format!("\"{name}\",{u:.6},{z:.6e}\n"));
                }
            }
            write(&out.join("damping_derivatives.csv"), &dcsv)?;
            plot::damping_vs_u(
                &out.join("damping_derivatives.svg").display().to_string(),
                &format!(
                    "p-k with {}: wind from {}°, U_crit = {:.2} m/s ({})",
                    fd.name,
                    dir_tag(r.direction),
                    c.u,
                    c.kind.label()
                ),
                &named,
                Some(c.u),
            )?;
        }
        if from > 1e-2 {
            summary.push_str(&format!(
                "\nThe p-k search starts at U = {from:.2} m/s: below it the highest mode's reduced \
                 frequency is beyond the derivatives' range.\n"
            ));
        }
    }
    write(&out.join("critical.csv"), &csv)?;
    // one polar panel per variant, one series per formulation; stable points at U_max
    let mut variants: Vec<String> = pairs.iter().map(|p| p.variant.label()).collect();
    variants.dedup();
    variants.sort();
    variants.dedup();
    let mut panels: Vec<response::plot::Panel> = variants
        .iter()
        .map(|v| response::plot::Panel {
            title: format!("critical U [m/s], {v} (stable drawn at the speed searched to)"),
            x_label: String::new(),
            y_label: String::new(),
            series: pairs
                .iter()
                .zip(series)
                .filter(|(p, _)| &p.variant.label() == v)
                .map(|(p, rows)| {
                    (
                        p.formulation.info().id.to_string(),
                        rows.iter()
                            .map(|r| {
                                (
                                    r.direction,
                                    match r.stability {
                                        Stability::Unstable(ref c) => c.u,
                                        Stability::Stable { u_max } => u_max,
                                    },
                                )
                            })
                            .collect(),
                    )
                })
                .collect(),
        })
        .collect();
    if let Some(fd) = fd {
        panels.push(response::plot::Panel {
            title: format!("critical U [m/s], p-k with {} (stable at U_max)", fd.name),
            x_label: String::new(),
            y_label: String::new(),
            series: vec![(
                fd.name.clone(),
                fd.rows
                    .iter()
                    .map(|r| {
                        (
                            r.direction,
                            r.result.stability.critical_u().unwrap_or(opt.u_max),
                        )
                    })
                    .collect(),
            )],
        });
    }
    response::plot::polar(
        &out.join("critical_polar.svg").display().to_string(),
        &format!("Critical mean wind speed against direction ({model}, {modes} modes)"),
        &panels,
        panels.len().clamp(1, 3),
    )?;
    write(&out.join("summary.md"), &summary)?;
    for n in &notes {
        summary.push_str(&format!("\n{n}\n"));
    }
    Ok(summary)
}
