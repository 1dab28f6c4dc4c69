//! `skewwind response`: the buffeting response per formulation and variant, over
//! directions or storms, with CSV and SVG outputs; the comparison sets; the equal-area
//! grid.

use super::compare::{self, Set};
use super::grid::{self, FrequencyGrid, Weights};
use super::guard::{GuardStatus, StabilityMargin};
use super::sensitivity;
use super::{
    plot, Aero, BridgeBase, Coupling, DirectionResult, HydroDamping, ResponseProblem, RunConfig,
    Variant, DOFS,
};
use crate::coefficients;
use crate::error::{Error, Result};
use crate::formulation::{self, Section};
use crate::wind::{self, WindParams, TABLE12};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

/// The committed 128-bin equal-area grid (`skewwind response --write-grid`, base case
/// 280°, 4096 uniform bins on 0.002–0.5 Hz).
pub const GRID_128: &str = include_str!("../../data/response/grid_equal_area_128.csv");

/// Which grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum GridKind {
    /// The thesis' equal-area grid (the committed file for 128 bins on 0.002–0.5 Hz, else
    /// built from the base case).
    EqualArea,
    /// Uniform, both ends included.
    Uniform,
    /// `--bins` log-spaced bins (use --weights trapezoid): the same relative spacing at
    /// every frequency, our accuracy reference for lightly damped peaks (not the thesis').
    Log,
}

/// Arguments of `skewwind response`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct ResponseArgs {
    /// Buffeting formulation id (`skewwind formulations`).
    #[arg(long, default_value = formulation::DEFAULT_ID)]
    pub formulation: String,
    #[arg(long, default_value = "bjornafjord-constrained", help = crate::coefficients::builtin::MODELS_HELP)]
    pub coefficients: String,
    /// Self-excited forces: none, 6dof, or `3dof-<formulation>` (3dof-costa, 3dof-zhu, …).
    #[arg(long, default_value = "6dof")]
    pub self_excited: String,
    /// Cardinal directions the wind comes from (deg): `280`, `280,340` or the half-open
    /// range `A:B:S`.
    #[arg(long, default_value = "0:360:10")]
    pub directions: String,
    /// Inclination θ_G of the mean wind (deg), on every element.
    #[arg(long, default_value_t = 0.0)]
    pub inclination: f64,
    /// Number of frequency bins.
    #[arg(long, default_value_t = 128)]
    pub bins: usize,
    /// Grid kind.
    #[arg(long, value_enum, default_value_t = GridKind::EqualArea)]
    pub grid: GridKind,
    /// A grid file (`f_hz` column) instead of --grid.
    #[arg(long)]
    pub grid_file: Option<String>,
    /// Lowest frequency (Hz).
    #[arg(long, default_value_t = 0.002)]
    pub fmin: f64,
    /// Highest frequency (Hz).
    #[arg(long, default_value_t = 0.5)]
    pub fmax: f64,
    /// Integration weights.
    #[arg(long, value_enum, default_value_t = Weights::Author)]
    pub weights: Weights,
    /// Log-spaced backbone frequencies in an equal-area grid built here (0 = the thesis).
    #[arg(long, default_value_t = 0)]
    pub backbone: usize,
    /// Number of modes.
    #[arg(long, default_value_t = 100)]
    pub modes: usize,
    /// Modal coupling.
    #[arg(long, value_enum, default_value_t = Coupling::Cqc)]
    pub coupling: Coupling,
    /// Pontoon potential damping ζ_h (%), weighted by each mode's pontoon mass share: the
    /// constant model's, or with a database added on top of its radiation damping (a
    /// sensitivity).
    #[arg(long, default_value_t = 0.0)]
    pub hydro_damping: f64,
    /// Pontoon hydrodynamics: `constant` (the calibrated constant added mass, with
    /// --hydro-damping), `fixed-periods` or `frequency-dependent` (the shipped BEM database
    /// at the author's fixed periods, or added at every frequency: eq. 179), or a database
    /// FILE (the project's JSON, or a WAMIT `.1` file), frequency-dependent
    /// (`derivations/response.md` § 18).
    #[arg(long, default_value = "frequency-dependent")]
    pub hydro: String,
    /// Length scale ULEN (m) of a WAMIT `.1` file given to --hydro (the file does not hold it).
    #[arg(long, default_value_t = 1.0)]
    pub hydro_ulen: f64,
    /// Water density ρ (kg/m³) of a WAMIT `.1` file given to --hydro.
    #[arg(long, default_value_t = 1025.0)]
    pub hydro_rho: f64,
    /// Mean wind speed (m/s) at height --z, carried to the girder by eqs 197–199
    /// (default: Table 12's 33.4 m/s at the girder).
    #[arg(long)]
    pub u: Option<f64>,
    /// Height of --u (m).
    #[arg(long, default_value_t = 14.5)]
    pub z: f64,
    /// Turbulence intensity I_u (Table 12: 0.137).
    #[arg(long)]
    pub iu: Option<f64>,
    /// Turbulence intensity I_v (Table 12: 0.115; with --iu alone, 0.115/0.137 of it).
    #[arg(long)]
    pub iv: Option<f64>,
    /// Turbulence intensity I_w (Table 12: 0.082; with --iu alone, 0.082/0.137 of it).
    #[arg(long)]
    pub iw: Option<f64>,
    /// A CSV of storms `id,u_mps,direction_deg,iu[,z_m,iv,iw,inclination_deg]`, one output
    /// row per storm.
    #[arg(long)]
    pub storms: Option<String>,
    /// Run a grid that does not resolve the first mode.
    #[arg(long)]
    pub allow_coarse_grid: bool,
    /// Compute directions (and storms) whose aeroelastic system is past flutter or
    /// divergence instead of refusing them; their rows are flagged `unstable` in every
    /// output (`derivations/response.md` § 17).
    #[arg(long)]
    pub allow_unstable: bool,
    /// Girder nodes whose auto-spectra are written (comma list).
    #[arg(long)]
    pub spectra_at: Option<String>,
    /// Write a figure set instead of one run.
    #[arg(long, value_enum)]
    pub compare: Option<Set>,
    /// Run a table of the thesis' sensitivity study (7: modes, 8: uniform bins, 9: highest
    /// frequency, 10: lowest frequency, 11: equal-area bins) at load cases 280° and 340°, and
    /// write it beside the printed values. Table 7 runs the mode counts up to --modes.
    #[arg(long)]
    pub sensitivity: Option<u32>,
    /// Build the equal-area grid of --bins from the base case (280°, default formulation,
    /// constrained fit, 6dof) on --base-bins uniform bins and write it to this file.
    #[arg(long)]
    pub write_grid: Option<String>,
    /// Uniform bins of the base case of --write-grid.
    #[arg(long, default_value_t = 4096)]
    pub base_bins: usize,
    /// Worker threads (default: all cores); results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Output folder (required, except with --write-grid).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// A progress bar on stderr (hidden when stderr is not a terminal).
pub fn progress(n: usize, what: &str) -> ProgressBar {
    let pb = ProgressBar::with_draw_target(Some(n as u64), ProgressDrawTarget::stderr());
    if !std::io::stderr().is_terminal() {
        pb.set_draw_target(ProgressDrawTarget::hidden());
    }
    if let Ok(st) = ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} ({elapsed})") {
        pb.set_style(st.progress_chars("=> "));
    }
    pb.set_message(what.to_string());
    pb
}

/// The wind of the arguments (Table 12 by default).
pub fn wind_params(
    u: Option<f64>,
    z: f64,
    iu: Option<f64>,
    iv: Option<f64>,
    iw: Option<f64>,
) -> Result<WindParams> {
    let mut w = TABLE12;
    if let Some(u) = u {
        w.u = wind::girder_speed(u, z, TABLE12.z)?;
    } else if z != TABLE12.z {
        return Err(Error::Invalid(
            "--z needs --u (the speed at that height)".into(),
        ));
    }
    if let Some(iu) = iu {
        w.intensity = [
            iu,
            iu * TABLE12.intensity[1] / TABLE12.intensity[0],
            iu * TABLE12.intensity[2] / TABLE12.intensity[0],
        ];
    }
    if let Some(v) = iv {
        w.intensity[1] = v;
    }
    if let Some(v) = iw {
        w.intensity[2] = v;
    }
    w.validate()?;
    Ok(w)
}

/// The equal-area grid from the base case (`derivations/response.md` § 9): LC1 (280°), the
/// default formulation, the constrained fit, `6dof`, on `base_bins` uniform bins, on the
/// modes and hydrodynamics of `problem` (the run's `--hydro`).
pub fn build_equal_area(
    problem: &ResponseProblem,
    n: usize,
    base_bins: usize,
    fmin: f64,
    fmax: f64,
    backbone: usize,
    weights: Weights,
) -> Result<FrequencyGrid> {
    let model = coefficients::load(compare::DEFAULT_COEFFICIENTS)?;
    let aero = Aero {
        formulation: formulation::default_formulation(),
        model: model.as_ref(),
        section: Section::default(),
        variant: Variant::Full6,
    };
    let cfg = RunConfig {
        wind: TABLE12,
        inclination: 0.0,
        grid: FrequencyGrid::uniform(fmin, fmax, base_bins, Weights::Author)?,
        check_grid: false,
        coupling: Coupling::Cqc,
        spectra_nodes: Vec::new(),
        // the thesis' base case, whatever its stability in our model: the grid only places
        // bins where the base case's spectra have their area (§ 9)
        allow_unstable: true,
    };
    let env = sensitivity::envelopes(problem, &aero, &cfg)?;
    grid::equal_area(&cfg.grid.f, &env, n, backbone, weights)
}

/// [`build_equal_area`] with the grid options of `a` (--bins, --base-bins, --fmin, --fmax,
/// --backbone, --weights).
fn equal_area_of(a: &ResponseArgs, problem: &ResponseProblem) -> Result<FrequencyGrid> {
    build_equal_area(
        problem,
        a.bins,
        a.base_bins,
        a.fmin,
        a.fmax,
        a.backbone,
        a.weights,
    )
}

fn make_grid(a: &ResponseArgs, problem: &ResponseProblem) -> Result<FrequencyGrid> {
    if let Some(p) = &a.grid_file {
        let text = std::fs::read_to_string(p).map_err(|e| Error::Io {
            path: p.clone(),
            source: e,
        })?;
        return FrequencyGrid::from_csv(&text, p, a.weights);
    }
    match a.grid {
        GridKind::Uniform => FrequencyGrid::uniform(a.fmin, a.fmax, a.bins, a.weights),
        GridKind::Log => FrequencyGrid::log(a.fmin, a.fmax, a.bins, a.weights),
        GridKind::EqualArea => {
            if a.bins == 128 && a.fmin == 0.002 && a.fmax == 0.5 && a.backbone == 0 {
                FrequencyGrid::from_csv(
                    GRID_128,
                    "data/response/grid_equal_area_128.csv",
                    a.weights,
                )
            } else {
                equal_area_of(a, problem)
            }
        }
    }
}

/// `mkdir -p` with the path in the error.
pub fn create_dir(p: &Path) -> Result<()> {
    std::fs::create_dir_all(p).map_err(|e| Error::Io {
        path: p.display().to_string(),
        source: e,
    })
}

/// Write a file with the path in the error.
pub fn write(p: &Path, text: &str) -> Result<()> {
    std::fs::write(p, text).map_err(|e| Error::Io {
        path: p.display().to_string(),
        source: e,
    })
}

/// A direction as a file-name tag (`010`, `12.5`).
pub fn dir_tag(d: f64) -> String {
    if d.fract() == 0.0 {
        format!("{:03}", d as i64)
    } else {
        format!("{d}")
    }
}

/// σ along the girder as CSV.
pub fn sigma_csv(problem: &ResponseProblem, r: &DirectionResult, le: f64) -> String {
    let mut s = String::from("node,s_m,X_m,Y_m,Z_m,sigma_x_m,sigma_y_m,sigma_z_m,sigma_rx_rad,sigma_ry_rad,sigma_rz_rad,stability\n");
    for (n, sg) in r.sigma.iter().enumerate() {
        let p = problem.girder.nodes[n];
        s.push_str(&format!(
            "{n},{},{:.4},{:.4},{:.4}",
            n as f64 * le,
            p.x,
            p.y,
            p.z
        ));
        for v in sg {
            s.push_str(&format!(",{v:.9e}"));
        }
        s.push(',');
        s.push_str(r.stability.status.label());
        s.push('\n');
    }
    s
}

/// Per mode: the structural frequency, the frequency and damping ratio with the
/// aerodynamic stiffness and damping of the run (diagonal entries).
pub fn modal_csv(problem: &ResponseProblem, r: &DirectionResult) -> String {
    let mut s =
        String::from("mode,f_structural_hz,f_with_aero_hz,zeta_total,zeta_structural_and_hydro\n");
    let tau = std::f64::consts::TAU;
    for (k, z) in r.zeta.iter().enumerate() {
        let w = problem.base.omega[k];
        let fa = (r.modal.k[(k, k)] / r.modal.m[(k, k)]).max(0.0).sqrt() / tau;
        let zs = problem.base.structural.c[(k, k)] / (2.0 * w);
        s.push_str(&format!(
            "{},{:.9e},{fa:.9e},{z:.9e},{zs:.9e}\n",
            k + 1,
            w / tau
        ));
    }
    s
}

/// Max σ along the girder per DOF, with the node.
type MaxSigma = [(f64, usize); 6];
/// A labelled curve of max σ against the direction.
type Series = (String, Vec<(f64, MaxSigma)>);

fn max_header() -> String {
    let mut h = String::from("direction_deg");
    for d in DOFS {
        h.push_str(&format!(",max_sigma_{d},node_{d}"));
    }
    h.push_str(",elements_outside_data_domain,");
    h.push_str(STABILITY_COLUMNS);
    h.push('\n');
    h
}

/// The stability guard's columns of every per-direction and per-storm table
/// (`derivations/response.md` § 17).
pub const STABILITY_COLUMNS: &str =
    "stability,min_total_damping_ratio,least_damped_mode,u_critical_mps";

/// The values of [`STABILITY_COLUMNS`] (the critical speed empty when not searched or none
/// found up to the search limit).
pub fn stability_fields(m: &StabilityMargin) -> String {
    format!(
        "{},{:.6e},{},{}",
        m.status.label(),
        m.min_zeta,
        m.min_zeta_mode,
        m.critical
            .map(|c| format!("{:.4}", c.u))
            .unwrap_or_default()
    )
}

fn max_line(
    direction: f64,
    max: &[(f64, usize); 6],
    outside: Option<usize>,
    stability: &StabilityMargin,
) -> String {
    let mut s = format!("{direction}");
    for (v, n) in max {
        s.push_str(&format!(",{v:.9e},{n}"));
    }
    match outside {
        Some(k) => s.push_str(&format!(",{k},")),
        None => s.push_str(",,"),
    }
    s.push_str(&stability_fields(stability));
    s.push('\n');
    s
}

const PLOT_DOFS: [(usize, &str); 4] = [(0, "x [m]"), (1, "y [m]"), (2, "z [m]"), (3, "rx [rad]")];

fn max_panels(series: &[Series]) -> Vec<plot::Panel> {
    PLOT_DOFS
        .iter()
        .map(|&(d, name)| plot::Panel {
            title: format!("max σ {name}"),
            x_label: "direction the wind comes from [deg]".into(),
            y_label: format!("max σ {name}"),
            series: series
                .iter()
                .map(|(l, rows)| {
                    (
                        l.clone(),
                        rows.iter().map(|(dir, m)| (*dir, m[d].0)).collect(),
                    )
                })
                .collect(),
        })
        .collect()
}

fn write_max_plots(out: &Path, stem: &str, title: &str, series: &[Series]) -> Result<()> {
    let panels = max_panels(series);
    plot::panels(
        &out.join(format!("{stem}.svg")).display().to_string(),
        title,
        &panels,
        2,
    )?;
    plot::polar(
        &out.join(format!("{stem}_polar.svg")).display().to_string(),
        title,
        &panels,
        2,
    )
}

/// Run `f` on a rayon pool of `threads` threads (`--threads`), or on the global pool (every
/// core) when `None`; `Some(0)` is an error. `response` and
/// [`crate::stability::cli`] use it.
pub(crate) fn with_threads<T: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> crate::Result<T> + Send,
) -> crate::Result<T> {
    match threads {
        Some(0) => Err(crate::Error::Invalid("--threads must be at least 1".into())),
        Some(t) => rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .map_err(|e| crate::Error::Invalid(format!("thread pool: {e}")))?
            .install(f),
        None => f(),
    }
}

/// Run `skewwind response`; returns the summary to print.
pub fn run(a: ResponseArgs) -> Result<String> {
    with_threads(a.threads, || run_inner(a))
}

fn run_inner(a: ResponseArgs) -> Result<String> {
    if !(a.hydro_damping.is_finite() && a.hydro_damping >= 0.0 && a.hydro_damping < 100.0) {
        return Err(Error::Invalid(format!(
            "--hydro-damping {} must be in [0, 100) %",
            a.hydro_damping
        )));
    }
    let wind = wind_params(a.u, a.z, a.iu, a.iv, a.iw)?;
    let directions = wind::parse_directions(&a.directions)?;
    let f = formulation::by_id(&a.formulation)?;
    let variant = Variant::parse(&a.self_excited)?;
    variant.check_pair(f)?;
    let model = coefficients::load(&a.coefficients)?;
    if !(a.inclination.is_finite() && a.inclination.abs() < 90.0) {
        return Err(Error::ThetaOutOfRange {
            theta_deg: a.inclination,
        });
    }
    let storms = match &a.storms {
        None => None,
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
                path: path.clone(),
                source: e,
            })?;
            let st = parse_storms(&text, path)?;
            for s in &st {
                wind_params(Some(s.u), s.z, Some(s.iu), s.iv, s.iw)
                    .map_err(|e| storm_err(path, s.line, e))?;
                if s.inclination.abs() >= 90.0 {
                    return Err(storm_err(
                        path,
                        s.line,
                        Error::ThetaOutOfRange {
                            theta_deg: s.inclination,
                        },
                    ));
                }
            }
            Some((path.clone(), st))
        }
    };
    let spectra_nodes: Vec<usize> = match &a.spectra_at {
        None => Vec::new(),
        Some(s) => s
            .split(',')
            .map(|x| {
                x.trim().parse::<usize>().map_err(|_| {
                    Error::Invalid(format!("--spectra-at: \"{x}\" is not a node index"))
                })
            })
            .collect::<Result<_>>()?,
    };
    // --hydro-damping: the constant model's ζ_h, or with a database a modal damping added on
    // top of its radiation damping (a sensitivity; `derivations/response.md` § 18)
    let extra = HydroDamping {
        zeta: a.hydro_damping / 100.0,
    };
    let hm = super::hydro::parse_hydro(
        &a.hydro,
        if a.hydro == "constant" {
            extra.zeta
        } else {
            0.0
        },
        a.hydro_ulen,
        a.hydro_rho,
        super::hydro::SHIPPED,
    )?;
    if let Some(p) = &a.write_grid {
        let base = BridgeBase::with_hydro(a.modes, &hm)?;
        let problem = base.problem_with_damping(&hm, extra)?;
        let g = equal_area_of(&a, &problem)?;
        write(Path::new(p), &g.to_csv())?;
        return Ok(format!("wrote {p}: {}\n", g.label));
    }
    let out = a
        .out
        .clone()
        .ok_or_else(|| Error::Invalid("--out DIR is required".into()))?;
    create_dir(&out)?;
    let base = BridgeBase::with_hydro(a.modes, &hm)?;
    let problem = base.problem_with_damping(&hm, extra)?;
    let grid = make_grid(&a, &problem)?;
    let cfg = RunConfig {
        wind,
        inclination: a.inclination.to_radians(),
        grid,
        check_grid: !a.allow_coarse_grid,
        coupling: a.coupling,
        spectra_nodes,
        allow_unstable: a.allow_unstable,
    };
    let run_json = serde_json::json!({
        "formulation": f.info().id,
        "coefficients": model.model_name(),
        "self_excited": variant.label(),
        "inclination_deg": a.inclination,
        "wind": {"u_girder_mps": wind.u, "intensity": wind.intensity, "a": wind.a, "length_m": wind.length, "decay": wind.decay},
        "grid": {"label": cfg.grid.label, "bins": cfg.grid.len(), "weights": a.weights, "f_hz": cfg.grid.f},
        "modes": a.modes,
        "coupling": a.coupling,
        "hydro_damping_pct": a.hydro_damping,
        "hydro": {"model": hm.label(), "database": hm.database().map(|d| d.source.clone()), "provenance": hm.database().map(|d| d.provenance.clone())},
        "rayleigh": {"a0": base.rayleigh.a0, "a1": base.rayleigh.a1},
        "version": env!("CARGO_PKG_VERSION"),
        "data_domain": model.model_domain().map(|d| d.describe()),
        "data_domain_note": "max_sigma.csv, column elements_outside_data_domain: per direction, the elements where the formulation reads the coefficient model outside its data domain (issue 16); empty when the model carries no domain",
    });
    if let Some(set) = a.compare {
        return run_compare(set, &base, &hm, &cfg, &directions, &out);
    }
    let aero = Aero {
        formulation: f,
        model: model.as_ref(),
        section: Section::default(),
        variant,
    };
    if let Some(t) = a.sensitivity {
        let pb = progress(sensitivity::printed(t)?.len(), &format!("table {t}"));
        let rows = sensitivity::run(t, &problem, &aero, &cfg, a.weights, &|i, _| {
            pb.set_position(i as u64)
        })?;
        pb.finish_and_clear();
        let md = sensitivity::to_markdown(t, &rows);
        write(
            &out.join(format!("table{t}.csv")),
            &sensitivity::to_csv(&rows),
        )?;
        write(&out.join(format!("table{t}.md")), &md)?;
        return Ok(md);
    }
    let le = base.model.geometry.params.elem_length;
    if let Some((path, st)) = &storms {
        return run_storms(path, st, &problem, &aero, &cfg, &out);
    }
    write(
        &out.join("run.json"),
        &serde_json::to_string_pretty(&run_json).unwrap_or_default(),
    )?;
    let pb = progress(directions.len(), "directions");
    let results: Vec<Result<DirectionResult>> = directions
        .par_iter()
        .map(|&d| {
            let r = super::run_direction(&problem, &aero, &cfg, d);
            pb.inc(1);
            r
        })
        .collect();
    pb.finish_and_clear();
    let mut refused = Vec::new();
    let mut done = Vec::new();
    for r in results {
        match r {
            Ok(r) => done.push(r),
            Err(e @ Error::Unstable { .. }) => refused.push(e.to_string()),
            Err(e) => return Err(e),
        }
    }
    if !refused.is_empty() {
        return Err(Error::Invalid(format!(
            "{} of {} directions refused by the stability guard (nothing written but run.json):\n  {}",
            refused.len(),
            directions.len(),
            refused.join("\n  ")
        )));
    }
    let mut max_csv = max_header();
    let mut rows = Vec::new();
    let mut outside_dirs = Vec::new();
    let mut flagged = Vec::new();
    let mut statuses = Vec::new();
    for r in done {
        let tag = dir_tag(r.direction);
        write(
            &out.join(format!("sigma_{tag}.csv")),
            &sigma_csv(&problem, &r, le),
        )?;
        write(
            &out.join(format!("modal_{tag}.csv")),
            &modal_csv(&problem, &r),
        )?;
        let s_along: Vec<f64> = (0..r.sigma.len()).map(|n| n as f64 * le).collect();
        let panels: Vec<plot::Panel> = PLOT_DOFS
            .iter()
            .map(|&(d, name)| plot::Panel {
                title: format!("σ {name}"),
                x_label: "s along the girder [m]".into(),
                y_label: format!("σ {name}"),
                series: vec![(
                    variant.label(),
                    s_along
                        .iter()
                        .zip(&r.sigma)
                        .map(|(s, v)| (*s, v[d]))
                        .collect(),
                )],
            })
            .collect();
        plot::panels(
            &out.join(format!("sigma_{tag}.svg")).display().to_string(),
            &format!(
                "{} / {} / {}: wind from {}°{}",
                f.info().id,
                model.model_name(),
                variant.label(),
                r.direction,
                match r.stability.status {
                    GuardStatus::Stable => "",
                    GuardStatus::Near => " (NEAR INSTABILITY)",
                    GuardStatus::Unstable => " (UNSTABLE: not a response)",
                }
            ),
            &panels,
            2,
        )?;
        if !r.spectra.is_empty() {
            let mut s = String::from("node,f_hz");
            for d in DOFS {
                s.push_str(&format!(",S_{d}"));
            }
            s.push('\n');
            for (node, sp) in &r.spectra {
                for (k, fk) in cfg.grid.f.iter().enumerate() {
                    s.push_str(&format!("{node},{fk:.9e}"));
                    for dd in sp {
                        s.push_str(&format!(",{:.9e}", dd[k]));
                    }
                    s.push('\n');
                }
            }
            write(&out.join(format!("spectra_{tag}.csv")), &s)?;
        }
        let m = r.max_sigma();
        max_csv.push_str(&max_line(
            r.direction,
            &m,
            r.elements_outside_data_domain,
            &r.stability,
        ));
        if r.stability.status != GuardStatus::Stable {
            flagged.push(format!("{}°: {}", r.direction, r.stability.describe()));
        }
        statuses.push(r.stability.status);
        if let Some(k) = r.elements_outside_data_domain.filter(|&k| k > 0) {
            outside_dirs.push((r.direction, k));
        }
        rows.push((r.direction, m));
    }
    write(&out.join("max_sigma.csv"), &max_csv)?;
    if rows.len() > 1 {
        write_max_plots(
            &out,
            "max_sigma",
            &format!(
                "{} / {} / {}",
                f.info().id,
                model.model_name(),
                variant.label()
            ),
            &[(variant.label(), rows.clone())],
        )?;
    }
    let mut summary = format!(
        "{} {} {}: {} directions, {} modes, {} bins -> {}\n",
        f.info().id,
        model.model_name(),
        variant.label(),
        rows.len(),
        a.modes,
        cfg.grid.len(),
        out.display()
    );
    for ((d, m), st) in rows.iter().zip(&statuses) {
        let tag = match st {
            GuardStatus::Stable => String::new(),
            other => format!(" [{}]", other.label()),
        };
        summary.push_str(&format!(
            "{d:>6} deg: max sigma y {:.4} m, z {:.4} m, rx {:.3e} rad{tag}\n",
            m[1].0, m[2].0, m[3].0
        ));
    }
    if !flagged.is_empty() {
        summary.push_str(&format!(
            "warning: the stability guard flags {} of {} directions (max_sigma.csv, column stability):\n  {}\n",
            flagged.len(),
            rows.len(),
            flagged.join("\n  ")
        ));
    }
    if !outside_dirs.is_empty() {
        let n = problem.girder.elements.len();
        let list: Vec<String> = outside_dirs
            .iter()
            .map(|(d, k)| format!("{d}° ({k}/{n})"))
            .collect();
        summary.push_str(&format!(
            "warning: {} reads {} outside its data domain at some elements, for {} of {} directions: {}\n",
            f.info().id,
            model.model_name(),
            outside_dirs.len(),
            rows.len(),
            list.join(", ")
        ));
    }
    Ok(summary)
}

fn run_storms(
    path: &str,
    storms: &[Storm],
    problem: &ResponseProblem,
    aero: &Aero,
    cfg: &RunConfig,
    out: &Path,
) -> Result<String> {
    let pb = progress(storms.len(), "storms");
    // a storm refused by the stability guard is a row of its own (σ empty), and the batch
    // goes on
    let res: Vec<Result<(Storm, std::result::Result<DirectionResult, String>)>> = storms
        .par_iter()
        .map(|s| {
            let w = wind_params(Some(s.u), s.z, Some(s.iu), s.iv, s.iw)
                .map_err(|e| storm_err(path, s.line, e))?;
            let c = RunConfig {
                wind: w,
                inclination: s.inclination.to_radians(),
                ..cfg.clone()
            };
            let r = match super::run_direction(problem, aero, &c, s.direction) {
                Ok(r) => Ok(r),
                Err(e @ Error::Unstable { .. }) => Err(e.to_string()),
                Err(e) => return Err(storm_err(path, s.line, e)),
            };
            pb.inc(1);
            Ok((s.clone(), r))
        })
        .collect();
    pb.finish_and_clear();
    let mut csv = String::from("id,u_mps,z_m,u_girder_mps,direction_deg,iu,iv,iw,inclination_deg");
    for d in DOFS {
        csv.push_str(&format!(",max_sigma_{d},node_{d}"));
    }
    csv.push(',');
    csv.push_str(STABILITY_COLUMNS);
    csv.push('\n');
    let mut refused = Vec::new();
    let mut flagged = 0usize;
    for r in res {
        let (s, r) = r?;
        let w = wind_params(Some(s.u), s.z, Some(s.iu), s.iv, s.iw)?;
        csv.push_str(&format!(
            "{},{},{},{:.6},{},{},{},{},{}",
            s.id,
            s.u,
            s.z,
            w.u,
            s.direction,
            w.intensity[0],
            w.intensity[1],
            w.intensity[2],
            s.inclination
        ));
        match r {
            Ok(r) => {
                for (v, n) in r.max_sigma() {
                    csv.push_str(&format!(",{v:.9e},{n}"));
                }
                csv.push(',');
                csv.push_str(&stability_fields(&r.stability));
                flagged += usize::from(r.stability.status != GuardStatus::Stable);
            }
            Err(msg) => {
                csv.push_str(&",,".repeat(6));
                csv.push_str(",refused,,,");
                refused.push(format!("storm {} (line {}): {msg}", s.id, s.line));
            }
        }
        csv.push('\n');
    }
    write(&out.join("storms.csv"), &csv)?;
    let mut summary = format!(
        "{} storms -> {}\n",
        storms.len(),
        out.join("storms.csv").display()
    );
    if flagged > 0 {
        summary.push_str(&format!(
            "warning: the stability guard flags {flagged} storms as near flutter or divergence, or (with --allow-unstable) past it (storms.csv, column stability)\n"
        ));
    }
    if !refused.is_empty() {
        summary.push_str(&format!(
            "warning: {} of {} storms refused by the stability guard (rows with stability = refused, no σ):\n  {}\n",
            refused.len(),
            storms.len(),
            refused.join("\n  ")
        ));
    }
    Ok(summary)
}

fn storm_err(path: &str, line: usize, e: Error) -> Error {
    Error::DataFile {
        path: path.into(),
        line: Some(line),
        column: None,
        message: e.to_string(),
    }
}

/// One storm of a `--storms` file.
#[derive(Clone, Debug, PartialEq)]
pub struct Storm {
    /// Its id.
    pub id: String,
    /// Mean speed (m/s) at height `z`.
    pub u: f64,
    /// Height of `u` (m).
    pub z: f64,
    /// Cardinal direction (deg).
    pub direction: f64,
    /// I_u.
    pub iu: f64,
    /// I_v (default: Table 12's ratio to I_u).
    pub iv: Option<f64>,
    /// I_w (default: Table 12's ratio to I_u).
    pub iw: Option<f64>,
    /// θ_G (deg).
    pub inclination: f64,
    /// 1-based line in the file.
    pub line: usize,
}

/// Parse a storms CSV (`id,u_mps,direction_deg,iu[,z_m,iv,iw,inclination_deg]`); a
/// missing or non-finite value names the file, the line and the column.
pub fn parse_storms(text: &str, path: &str) -> Result<Vec<Storm>> {
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let err = |line: Option<usize>, col: Option<&str>, m: String| Error::DataFile {
        path: path.into(),
        line,
        column: col.map(String::from),
        message: m,
    };
    let headers = rdr
        .headers()
        .map_err(|e| err(Some(1), None, e.to_string()))?
        .clone();
    let col = |name: &str| headers.iter().position(|h| h == name);
    for h in headers.iter() {
        if ![
            "id",
            "u_mps",
            "direction_deg",
            "iu",
            "z_m",
            "iv",
            "iw",
            "inclination_deg",
        ]
        .contains(&h)
        {
            return Err(err(
                Some(1),
                Some(h),
                "unknown column (expected id,u_mps,direction_deg,iu[,z_m,iv,iw,inclination_deg])"
                    .into(),
            ));
        }
    }
    for req in ["id", "u_mps", "direction_deg", "iu"] {
        if col(req).is_none() {
            return Err(err(Some(1), Some(req), "missing column".into()));
        }
    }
    let mut out = Vec::new();
    for (i, rec) in rdr.records().enumerate() {
        let line = i + 2;
        let rec = rec.map_err(|e| err(Some(line), None, e.to_string()))?;
        let num = |name: &str| -> Result<Option<f64>> {
            match col(name).and_then(|c| rec.get(c)) {
                None | Some("") => Ok(None),
                Some(s) => {
                    let v: f64 = s.parse().map_err(|_| {
                        err(Some(line), Some(name), format!("\"{s}\" is not a number"))
                    })?;
                    if !v.is_finite() {
                        return Err(err(Some(line), Some(name), format!("{v} is not finite")));
                    }
                    Ok(Some(v))
                }
            }
        };
        let req = |name: &str| -> Result<f64> {
            num(name)?.ok_or_else(|| err(Some(line), Some(name), "missing value".into()))
        };
        let id = rec.get(col("id").unwrap_or(0)).unwrap_or("").to_string();
        if id.is_empty() {
            return Err(err(Some(line), Some("id"), "missing value".into()));
        }
        let direction = req("direction_deg")?;
        wind::cardinal_to_beta_g(direction)
            .map_err(|e| err(Some(line), Some("direction_deg"), e.to_string()))?;
        out.push(Storm {
            id,
            u: req("u_mps")?,
            z: num("z_m")?.unwrap_or(TABLE12.z),
            direction,
            iu: req("iu")?,
            iv: num("iv")?,
            iw: num("iw")?,
            inclination: num("inclination_deg")?.unwrap_or(0.0),
            line,
        });
    }
    if out.is_empty() {
        return Err(err(None, None, "no storms".into()));
    }
    Ok(out)
}

fn file_stem(label: &str) -> String {
    label
        .chars()
        .map(|ch| {
            if ch.is_ascii_alphanumeric() || ch == '-' {
                ch
            } else {
                '_'
            }
        })
        .collect()
}

/// Percent with a sign, for the summary tables.
fn pct(x: f64) -> String {
    if x.is_finite() {
        format!("{:+.2} %", 100.0 * x)
    } else {
        "–".into()
    }
}

fn run_compare(
    set: Set,
    base: &BridgeBase,
    hm: &super::hydro::HydroModel,
    cfg: &RunConfig,
    directions: &[f64],
    out: &Path,
) -> Result<String> {
    let (cases, mut missing, ratio_specs) = compare::cases(set)?;
    if cases.is_empty() {
        return Err(Error::Invalid(format!(
            "{}: no case can run in this build: {}",
            set.name(),
            missing.join("; ")
        )));
    }
    let pb = progress(cases.len() * directions.len(), set.name());
    let tick = || pb.inc(1);
    let mut series: Vec<(String, Vec<compare::CaseRow>)> = Vec::new();
    let mut hydro_of = Vec::new();
    for c in &cases {
        let rows = match compare::run_case(base, hm, c, cfg, directions, &tick) {
            Ok(r) => r,
            Err(e) => {
                missing.push(format!("{}: {e}", c.label));
                continue;
            }
        };
        let mut csv = max_header();
        for r in &rows {
            csv.push_str(&max_line(r.direction, &r.max, r.outside, &r.stability));
        }
        write(
            &out.join(format!("max_sigma_{}.csv", file_stem(&c.label))),
            &csv,
        )?;
        series.push((c.label.clone(), rows));
        hydro_of.push(c.hydro);
    }
    pb.finish_and_clear();
    let plot_series = |idx: &[usize]| -> Vec<Series> {
        idx.iter()
            .map(|&i| {
                let (l, rows) = &series[i];
                (
                    l.clone(),
                    rows.iter().map(|r| (r.direction, r.max)).collect(),
                )
            })
            .collect()
    };
    if directions.len() > 1 {
        let mut levels: Vec<f64> = hydro_of.clone();
        levels.sort_by(f64::total_cmp);
        levels.dedup();
        if levels.len() > 1 {
            for h in levels {
                let idx: Vec<usize> = (0..series.len()).filter(|&i| hydro_of[i] == h).collect();
                let pct_label = format!("{}", 100.0 * h);
                write_max_plots(
                    out,
                    &format!("{}_hydro{}", set.name(), pct_label.replace('.', "p")),
                    &format!("{}: pontoon damping {pct_label} %", set.name()),
                    &plot_series(&idx),
                )?;
            }
        } else {
            let all: Vec<usize> = (0..series.len()).collect();
            let chunks: Vec<&[usize]> = all.chunks(8).collect();
            for (k, idx) in chunks.iter().enumerate() {
                let stem = if chunks.len() > 1 {
                    format!("{}_{k}", set.name())
                } else {
                    set.name().to_string()
                };
                write_max_plots(out, &stem, set.name(), &plot_series(idx))?;
            }
        }
    }
    let mut text = format!(
        "# {}: {} cases over {} directions\n",
        set.name(),
        series.len(),
        directions.len()
    );
    for m in &missing {
        text.push_str(&format!("# not run: {m}\n"));
    }
    for (label, rows) in &series {
        let k = rows
            .iter()
            .filter(|r| r.outside.is_some_and(|k| k > 0))
            .count();
        if k > 0 {
            text.push_str(&format!(
                "# {label}: the coefficients are read outside their data domain at some elements for {k} of {} directions\n",
                rows.len()
            ));
        }
    }
    text.push_str("case");
    for d in DOFS {
        text.push_str(&format!(",peak_{d},peak_dir_{d}"));
    }
    text.push('\n');
    for (label, rows) in &series {
        text.push_str(label);
        for d in 0..6 {
            let (v, dir) = rows
                .iter()
                .map(|r| (r.max[d].0, r.direction))
                .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
            text.push_str(&format!(",{v:.6e},{dir}"));
        }
        text.push('\n');
    }
    write(&out.join("compare.csv"), &text)?;
    let ratios = compare::ratios(&series, &ratio_specs);
    let mut rcsv = String::from("numerator,denominator,findings,dof,min,dir_min,max,dir_max\n");
    let mut md = format!(
        "Max σ along the girder of the numerator over the denominator, minus 1, over the {} directions \
         ({}); minimum and maximum over the directions.\n\n| numerator / denominator | findings | y | z | r_x | x |\n|---|---|---|---|---|---|\n",
        directions.len(),
        cfg.grid.label
    );
    for r in &ratios {
        for (d, name) in DOFS.iter().enumerate() {
            let (lo, dlo, hi, dhi) = r.range[d];
            rcsv.push_str(&format!(
                "{},{},{},{name},{lo:.6e},{dlo},{hi:.6e},{dhi}\n",
                r.spec.numerator, r.spec.denominator, r.spec.findings
            ));
        }
        let cell = |d: usize| {
            let (lo, _, hi, _) = r.range[d];
            format!("{} … {}", pct(lo), pct(hi))
        };
        md.push_str(&format!(
            "| {} / {} | {} | {} | {} | {} | {} |\n",
            r.spec.numerator,
            r.spec.denominator,
            r.spec.findings,
            cell(1),
            cell(2),
            cell(3),
            cell(0)
        ));
    }
    for m in &missing {
        md.push_str(&format!("\nNot run: {m}\n"));
    }
    write(&out.join("ratios.csv"), &rcsv)?;
    write(&out.join("ratios.md"), &md)?;
    text.push('\n');
    text.push_str(&md);
    Ok(text)
}
