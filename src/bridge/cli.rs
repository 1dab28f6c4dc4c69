//! `skewwind bridge …`: modes, plot-modes and calibrate. All logic lives here;
//! `src/main.rs` only delegates to [`run`].

use clap::{Args, Subcommand, ValueEnum};
use serde::Serialize;

use super::assembly::{BridgeModel, ModelOptions, Supports};
use super::calibrate::{calibrate, result_json, CalibrationConfig};
use super::error::BridgeError;
use super::hydro::PontoonHydro;
use super::modal::Modes;
use super::model_file::{BridgeModelFile, ModelReference};
use super::reference::{compare, Comparison};

/// `skewwind bridge` arguments.
#[derive(Debug, Clone, Args)]
pub struct BridgeArgs {
    /// What to do.
    #[command(subcommand)]
    pub command: BridgeCommand,
}

/// Options shared by the model-building subcommands.
#[derive(Debug, Clone, Default, Args)]
pub struct ModelArgs {
    /// Bridge model file (JSON, schema skewwind-bridge-model version 1; see
    /// data/bridge/README.md). Default: the shipped Bjørnafjord model
    /// data/bridge/bjornafjord.json, embedded
    #[arg(long, value_name = "FILE")]
    pub model: Option<String>,
    /// Added-mass JSON file replacing the model file's `hydro` (default: the model's; for
    /// the shipped model the calibrated data/bridge/added_mass_calibrated.json)
    #[arg(long)]
    pub added_mass: Option<String>,
    /// Use the thesis' 1e15 end springs instead of eliminating the end DOFs
    #[arg(long)]
    pub springs: bool,
    /// Constant girder axial force (N), tension positive
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub axial_force: f64,
}

/// Output format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned text table.
    Text,
    /// CSV.
    Csv,
    /// JSON.
    Json,
}

/// The bridge subcommands.
#[derive(Debug, Clone, Subcommand)]
pub enum BridgeCommand {
    /// Natural periods, dominant DOF and, when the model file gives a reference, the
    /// paired reference mode, frequency error and MAC, flagging |error| > 5 % or MAC < 0.8
    Modes {
        /// Number of modes
        #[arg(long, default_value_t = 100)]
        n: usize,
        /// Output format: text (table with a column legend), csv or json (labelled)
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
        /// Export the girder mode shapes (mass-normalised, girder local axes, all six
        /// DOFs per girder node): json adds a labelled `shapes` object; csv prints one row
        /// per mode and girder node instead of the table (not with text)
        #[arg(long)]
        shapes: bool,
        #[command(flatten)]
        model: ModelArgs,
    },
    /// SVG mode shapes in plan (XY), elevation (XZ) and girder torsion, like thesis Fig. 20
    PlotModes {
        /// Output directory
        #[arg(long)]
        out: String,
        /// Modes to plot (1-based)
        #[arg(
            long,
            value_delimiter = ',',
            default_value = "1,2,3,4,5,6,7,10,11,32,34,79"
        )]
        modes: Vec<usize>,
        /// Scale of the unit-normalised shapes (m)
        #[arg(long, default_value_t = 200.0)]
        scale: f64,
        #[command(flatten)]
        model: ModelArgs,
    },
    /// Identify the constant pontoon added mass from the model file's reference
    /// frequencies (slow: one dense eigen-solution per evaluation)
    Calibrate {
        /// Output data file (required; an existing file is replaced only with
        /// --overwrite, so the shipped data are never overwritten silently)
        #[arg(long)]
        out: String,
        /// Replace --out if it exists
        #[arg(long)]
        overwrite: bool,
        /// Bridge model file whose geometry, properties and reference are used (default:
        /// the shipped Bjørnafjord model); its `hydro` is ignored (the fit starts from
        /// the default initial added mass)
        #[arg(long, value_name = "FILE")]
        model: Option<String>,
        /// Number of reference modes in the objective
        #[arg(long, default_value_t = 40)]
        n_fit: usize,
        /// Maximum Levenberg-Marquardt iterations
        #[arg(long, default_value_t = 30)]
        max_iter: usize,
        /// Which of the reference modes 1..=n-fit enter the objective; the others are held
        /// out (neither fitted nor used in the fit's pairing) and reported apart
        #[arg(long, value_enum, default_value_t = FitModes::All)]
        fit: FitModes,
    },
}

/// The reference modes a calibration fits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FitModes {
    /// All of 1..=n-fit
    All,
    /// The odd-numbered ones (the even-numbered ones are held out)
    Odd,
    /// The even-numbered ones (the odd-numbered ones are held out)
    Even,
}

/// The model file of `--model` (or the shipped Bjørnafjord model).
pub fn load_model_file(path: Option<&str>) -> Result<BridgeModelFile, BridgeError> {
    match path {
        Some(p) => BridgeModelFile::from_path(p),
        None => BridgeModelFile::bjornafjord(),
    }
}

/// Build the model of `file` with the CLI options (`--added-mass`, `--springs`,
/// `--axial-force`).
pub fn build_model_from(
    file: &BridgeModelFile,
    args: &ModelArgs,
) -> Result<BridgeModel, BridgeError> {
    let hydro = match &args.added_mass {
        Some(p) => PontoonHydro::from_path(p)?,
        None => file.hydro.clone(),
    };
    if !args.axial_force.is_finite() {
        return Err(BridgeError::Argument("axial force must be finite".into()));
    }
    let supports = if args.springs {
        Supports::Springs(file.properties.supports.spring_stiffness)
    } else {
        Supports::Eliminated
    };
    file.build_with(
        hydro,
        ModelOptions {
            girder_axial_force: args.axial_force,
            supports,
        },
    )
}

/// Build the model from the CLI options.
pub fn build_model(args: &ModelArgs) -> Result<BridgeModel, BridgeError> {
    build_model_from(&load_model_file(args.model.as_deref())?, args)
}

/// A mode whose frequency misses its reference by more than this (relative) is flagged `f`.
pub const FLAG_REL_ERROR: f64 = 0.05;
/// A mode whose MAC with its reference is below this is flagged `mac` (for a clustered
/// mode: its reference mode's MAC with the model cluster subspace, since individual MACs
/// inside a near-degenerate cluster depend on the basis).
pub const FLAG_MAC: f64 = 0.8;

/// One row of the modes report.
#[derive(Debug, Clone, Serialize)]
pub struct ModeRow {
    /// Model mode (1-based).
    pub mode: usize,
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// Period (s).
    pub period_s: f64,
    /// Dominant girder DOF.
    pub dominant_dof: String,
    /// Paired reference mode.
    pub reference_mode: Option<usize>,
    /// Reference frequency (Hz).
    pub reference_frequency_hz: Option<f64>,
    /// Relative frequency error (-).
    pub rel_error: Option<f64>,
    /// MAC of the pair.
    pub mac: Option<f64>,
    /// For clustered modes: MAC of the reference mode with the model cluster subspace.
    pub subspace_mac: Option<f64>,
    /// `f` if $`|f/f_{ref} - 1| >`$ [`FLAG_REL_ERROR`], `mac` if the MAC (the subspace MAC
    /// for a clustered mode) is below [`FLAG_MAC`]; empty without a reference.
    pub flags: Vec<String>,
}

/// The modes of a model and, if a reference is given, their comparison with it.
#[derive(Debug, Clone)]
pub struct ModesReport {
    /// The computed modes (at least as many as rows; more when the pairing needs a pool).
    pub modes: Modes,
    /// The comparison with the reference, if any.
    pub comparison: Option<Comparison>,
    /// One row per reported mode.
    pub rows: Vec<ModeRow>,
}

/// The flags of one paired row (see [`ModeRow::flags`]).
pub fn row_flags(
    rel_error: Option<f64>,
    mac: Option<f64>,
    subspace_mac: Option<f64>,
) -> Vec<String> {
    let mut f = Vec::new();
    if rel_error.is_some_and(|e| e.abs() > FLAG_REL_ERROR) {
        f.push("f".to_string());
    }
    if subspace_mac.or(mac).is_some_and(|m| m < FLAG_MAC) {
        f.push("mac".to_string());
    }
    f
}

/// The first `n` modes of `model` and, when `reference` is given, their pairing with it
/// (MAC on the girder translations, clusters by subspace MAC; [`compare`]).
pub fn modes_report(
    model: &BridgeModel,
    n: usize,
    reference: Option<&ModelReference>,
) -> Result<ModesReport, BridgeError> {
    if n == 0 {
        return Err(BridgeError::Argument("--n must be at least 1".into()));
    }
    if n > model.free_dofs.len() {
        return Err(BridgeError::TooManyModes {
            requested: n,
            available: model.free_dofs.len(),
        });
    }
    let (modes, cmp) = match reference {
        None => (model.modes(n)?, None),
        Some(r) => {
            // compare at least through the end of any cluster that starts within the
            // first n modes, so that a cluster is never cut in two
            let cluster_end = r
                .clusters
                .iter()
                .filter(|c| c.0 <= n)
                .map(|c| c.1)
                .max()
                .unwrap_or(0);
            let n_ref = n.max(cluster_end).min(r.data.frequencies.len());
            let pool = (n.max(n_ref) + 20).min(model.free_dofs.len());
            let modes = model.modes(pool)?;
            let cmp = compare(model, &modes, &r.data, n_ref, &r.clusters)?;
            (modes, Some(cmp))
        }
    };
    let rows = (0..n)
        .map(|k| {
            let p = cmp
                .as_ref()
                .and_then(|c| c.pairs.iter().find(|p| p.model == k + 1));
            let rel_error = p.map(|p| p.rel_error);
            let mac = p.map(|p| p.mac);
            let subspace_mac = p.and_then(|p| p.subspace_projection);
            ModeRow {
                mode: k + 1,
                frequency_hz: modes.frequency_hz(k),
                period_s: modes.period(k),
                dominant_dof: model.dominant_dof(&modes, k).to_string(),
                reference_mode: p.map(|p| p.reference),
                reference_frequency_hz: p.map(|p| p.f_reference),
                rel_error,
                mac,
                subspace_mac,
                flags: row_flags(rel_error, mac, subspace_mac),
            }
        })
        .collect();
    Ok(ModesReport {
        modes,
        comparison: cmp,
        rows,
    })
}

/// The model of the CLI options `args` (`--model`, `--added-mass`, …) and its first `n`
/// modes, compared with the model file's reference when it has one: what `skewwind bridge
/// modes` and the Python package's `skewwind.bridge.modes` both report.
pub fn modes_of(args: &ModelArgs, n: usize) -> Result<(BridgeModel, ModesReport), BridgeError> {
    let file = load_model_file(args.model.as_deref())?;
    let model = build_model_from(&file, args)?;
    let report = modes_report(&model, n, file.reference.as_ref())?;
    Ok((model, report))
}

/// Compute the modes and their comparison with the shipped model's reference (the
/// author's modes): `(modes, comparison, rows)`. [`modes_report`] takes any reference.
pub fn modes_table(
    model: &BridgeModel,
    n: usize,
) -> Result<(Modes, Comparison, Vec<ModeRow>), BridgeError> {
    let file = BridgeModelFile::bjornafjord()?;
    let r = modes_report(model, n, file.reference.as_ref())?;
    let cmp = r
        .comparison
        .ok_or_else(|| BridgeError::Reference("the shipped model has no reference".into()))?;
    Ok((r.modes, cmp, r.rows))
}

fn opt(v: Option<f64>, prec: usize) -> String {
    v.map_or_else(|| "-".to_string(), |x| format!("{x:.prec$}"))
}

/// The girder mode shapes of a report's modes: `shapes[k][node] = [x, y, z, rx, ry, rz]`
/// in the girder's local nodal axes, mass-normalised ($`\varphi^\top M \varphi = 1`$).
#[derive(Debug, Clone, Serialize)]
pub struct GirderShapes {
    /// Arc-length coordinate of each girder node from the South end (m).
    pub node_arc_m: Vec<f64>,
    /// Global coordinates $`(X, Y, Z)`$ of each girder node (m).
    pub node_xyz_m: Vec<[f64; 3]>,
    /// Per mode, per girder node, the six DOFs.
    pub shapes: Vec<Vec<[f64; 6]>>,
}

/// The six girder DOF labels of [`GirderShapes`].
pub const SHAPE_DOFS: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

/// The girder shapes of the first `n` modes.
pub fn girder_shapes(model: &BridgeModel, modes: &Modes, n: usize) -> GirderShapes {
    let g = &model.geometry;
    GirderShapes {
        node_arc_m: g.girder_arc_coordinates(),
        node_xyz_m: g.girder_nodes.iter().map(|p| [p.x, p.y, p.z]).collect(),
        shapes: (0..n.min(modes.len()))
            .map(|k| model.girder_local_shape(modes, k))
            .collect(),
    }
}

fn legend_lines(with_reference: bool) -> Vec<String> {
    let mut l = vec![
        "mode: model mode (1-based, ascending frequency)".to_string(),
        "f [Hz]: natural frequency; T [s]: period 1/f".to_string(),
        "dom: dominant girder DOF in girder local axes (x along the girder, y horizontal across, z up, rx torsion counted as the edge displacement rx*B/2), by the sum of squares over the girder nodes".to_string(),
    ];
    if with_reference {
        l.push(
            "ref: paired reference mode; f_ref [Hz]: its frequency; err [%]: 100 (f/f_ref - 1)"
                .to_string(),
        );
        l.push("MAC: modal assurance criterion of the pair on the girder translations (local axes); subMAC: for a clustered mode, the reference mode's MAC with the model cluster subspace".to_string());
        l.push(format!(
            "flag: f = |err| > {:.0} %, mac = MAC < {} (subMAC for a clustered mode)",
            100.0 * FLAG_REL_ERROR,
            FLAG_MAC
        ));
    }
    l
}

/// Format the modes report with the shipped reference's comparison (see [`format_report`]).
pub fn format_modes(
    rows: &[ModeRow],
    cmp: &Comparison,
    format: Format,
) -> Result<String, BridgeError> {
    format_rows(rows, Some(cmp), format, None)
}

/// Format a modes report; `shapes` (json, csv) exports the girder mode shapes of the rows'
/// modes.
pub fn format_report(
    report: &ModesReport,
    model: &BridgeModel,
    format: Format,
    shapes: bool,
) -> Result<String, BridgeError> {
    let sh = if shapes {
        if format == Format::Text {
            return Err(BridgeError::Argument(
                "--shapes needs --format json or --format csv".into(),
            ));
        }
        Some(girder_shapes(model, &report.modes, report.rows.len()))
    } else {
        None
    };
    format_rows(
        &report.rows,
        report.comparison.as_ref(),
        format,
        sh.as_ref(),
    )
}

fn json_err(source: serde_json::Error) -> BridgeError {
    BridgeError::Json {
        path: "<stdout>".into(),
        source,
    }
}

/// The JSON of a modes report (what `skewwind bridge modes --format json` prints and the
/// Python package's `skewwind.bridge.modes(...).report` is): `reference`, the column
/// `legend`, `units`, `flag_thresholds`, the `modes` rows (without the comparison columns
/// when there is no reference), the `clusters` of the comparison and, with `shapes`, the
/// labelled girder mode shapes.
pub fn modes_json(
    rows: &[ModeRow],
    cmp: Option<&Comparison>,
    shapes: Option<&GirderShapes>,
) -> Result<serde_json::Value, BridgeError> {
    let mut modes = serde_json::to_value(rows).map_err(json_err)?;
    if cmp.is_none() {
        if let Some(a) = modes.as_array_mut() {
            for m in a.iter_mut().filter_map(|m| m.as_object_mut()) {
                for k in [
                    "reference_mode",
                    "reference_frequency_hz",
                    "rel_error",
                    "mac",
                    "subspace_mac",
                    "flags",
                ] {
                    m.remove(k);
                }
            }
        }
    }
    let mut v = serde_json::json!({
        "reference": cmp.is_some(),
        "legend": legend_lines(cmp.is_some()),
        "units": {
            "frequency_hz": "Hz", "period_s": "s", "reference_frequency_hz": "Hz",
            "rel_error": "1 (f/f_ref - 1)", "mac": "1", "subspace_mac": "1"
        },
        "flag_thresholds": { "rel_error": FLAG_REL_ERROR, "mac": FLAG_MAC },
        "modes": modes,
    });
    if let Some(cmp) = cmp {
        v["clusters"] = serde_json::to_value(&cmp.clusters).map_err(json_err)?;
    }
    if let Some(sh) = shapes {
        let per_mode: Vec<serde_json::Value> = rows
            .iter()
            .enumerate()
            .map(|(k, r)| {
                let mut m = serde_json::json!({
                    "mode": r.mode,
                    "frequency_hz": r.frequency_hz,
                    "period_s": r.period_s,
                });
                for (i, dof) in SHAPE_DOFS.iter().enumerate() {
                    m[*dof] = sh.shapes[k].iter().map(|d| d[i]).collect();
                }
                m
            })
            .collect();
        v["shapes"] = serde_json::json!({
            "axes": "girder local nodal axes: x along the girder (South to North), y = Z cross x (horizontal), z = x cross y (up); rx, ry, rz rotations about them",
            "normalisation": "mass-normalised: phi^T M phi = 1 over the full model",
            "dofs": SHAPE_DOFS,
            "units": {
                "x": "m kg^-1/2", "y": "m kg^-1/2", "z": "m kg^-1/2",
                "rx": "rad kg^-1/2", "ry": "rad kg^-1/2", "rz": "rad kg^-1/2",
                "node_arc_m": "m", "node_xyz_m": "m"
            },
            "node_arc_m": sh.node_arc_m,
            "node_xyz_m": sh.node_xyz_m,
            "modes": per_mode,
        });
    }
    Ok(v)
}

/// [`modes_json`] of `report`, with the girder shapes of its modes when `shapes`.
pub fn report_json(
    report: &ModesReport,
    model: &BridgeModel,
    shapes: bool,
) -> Result<serde_json::Value, BridgeError> {
    let sh = shapes.then(|| girder_shapes(model, &report.modes, report.rows.len()));
    modes_json(&report.rows, report.comparison.as_ref(), sh.as_ref())
}

fn format_rows(
    rows: &[ModeRow],
    cmp: Option<&Comparison>,
    format: Format,
    shapes: Option<&GirderShapes>,
) -> Result<String, BridgeError> {
    let mut s = String::new();
    match (format, shapes) {
        (Format::Text, _) => {
            if cmp.is_some() {
                s.push_str(
                    "mode   f [Hz]     T [s]  dom  ref  f_ref [Hz]  err [%]    MAC  subMAC  flag\n",
                );
            } else {
                s.push_str("mode   f [Hz]     T [s]  dom\n");
            }
            for r in rows {
                s.push_str(&format!(
                    "{:>4} {:>8.5} {:>9.3} {:>4}",
                    r.mode, r.frequency_hz, r.period_s, r.dominant_dof,
                ));
                if cmp.is_some() {
                    s.push_str(&format!(
                        " {:>4} {:>11} {:>8} {:>6} {:>7}  {}",
                        r.reference_mode.map_or("-".into(), |m| m.to_string()),
                        opt(r.reference_frequency_hz, 5),
                        opt(r.rel_error.map(|e| 100.0 * e), 2),
                        opt(r.mac, 3),
                        opt(r.subspace_mac, 3),
                        r.flags.join(","),
                    ));
                }
                s.push('\n');
            }
            if let Some(cmp) = cmp {
                for c in &cmp.clusters {
                    s.push_str(&format!(
                        "cluster: reference modes {}-{} <-> model modes {:?}: subspace MAC min {:.3}, mean {:.3}\n",
                        c.reference.0, c.reference.1, c.model, c.subspace_mac_min, c.subspace_mac_mean
                    ));
                }
                let flagged: Vec<String> = rows
                    .iter()
                    .filter(|r| !r.flags.is_empty())
                    .map(|r| format!("{} ({})", r.mode, r.flags.join(",")))
                    .collect();
                s.push_str(&format!(
                    "flagged: {} of {} modes{}{}\n",
                    flagged.len(),
                    rows.len(),
                    if flagged.is_empty() { "" } else { ": " },
                    flagged.join(", ")
                ));
            } else {
                s.push_str(
                    "no reference in the model file: modes without the comparison columns\n",
                );
            }
            for l in legend_lines(cmp.is_some()) {
                s.push_str(&format!("legend: {l}\n"));
            }
        }
        (Format::Csv, None) => {
            if cmp.is_some() {
                s.push_str("mode,frequency_hz,period_s,dominant_dof,reference_mode,reference_frequency_hz,rel_error,mac,subspace_mac,flags\n");
            } else {
                s.push_str("mode,frequency_hz,period_s,dominant_dof\n");
            }
            for r in rows {
                s.push_str(&format!(
                    "{},{:.6},{:.4},{}",
                    r.mode, r.frequency_hz, r.period_s, r.dominant_dof,
                ));
                if cmp.is_some() {
                    s.push_str(&format!(
                        ",{},{},{},{},{},{}",
                        r.reference_mode.map_or(String::new(), |m| m.to_string()),
                        r.reference_frequency_hz
                            .map_or(String::new(), |v| format!("{v}")),
                        r.rel_error.map_or(String::new(), |v| format!("{v:.5}")),
                        r.mac.map_or(String::new(), |v| format!("{v:.4}")),
                        r.subspace_mac.map_or(String::new(), |v| format!("{v:.4}")),
                        r.flags.join(";"),
                    ));
                }
                s.push('\n');
            }
        }
        (Format::Csv, Some(sh)) => {
            s.push_str("mode,frequency_hz,period_s,node,arc_m,x,y,z,rx,ry,rz\n");
            for (k, r) in rows.iter().enumerate() {
                for (node, d) in sh.shapes[k].iter().enumerate() {
                    s.push_str(&format!(
                        "{},{:e},{:e},{},{},{:e},{:e},{:e},{:e},{:e},{:e}\n",
                        r.mode,
                        r.frequency_hz,
                        r.period_s,
                        node,
                        sh.node_arc_m[node],
                        d[0],
                        d[1],
                        d[2],
                        d[3],
                        d[4],
                        d[5]
                    ));
                }
            }
        }
        (Format::Json, _) => {
            let v = modes_json(rows, cmp, shapes)?;
            s = serde_json::to_string_pretty(&v).map_err(json_err)?;
            s.push('\n');
        }
    }
    Ok(s)
}

/// Run a `skewwind bridge` subcommand.
pub fn run(args: BridgeArgs) -> Result<(), BridgeError> {
    match args.command {
        BridgeCommand::Modes {
            n,
            format,
            shapes,
            model,
        } => {
            if shapes && format == Format::Text {
                return Err(BridgeError::Argument(
                    "--shapes needs --format json or --format csv".into(),
                ));
            }
            let (m, report) = modes_of(&model, n)?;
            print!("{}", format_report(&report, &m, format, shapes)?);
            Ok(())
        }
        BridgeCommand::PlotModes {
            out,
            modes,
            scale,
            model,
        } => {
            let m = build_model(&model)?;
            let files = super::plot::plot_modes(&m, &modes, scale, &out)?;
            for f in files {
                println!("{f}");
            }
            Ok(())
        }
        BridgeCommand::Calibrate {
            out,
            overwrite,
            model,
            n_fit,
            max_iter,
            fit,
        } => {
            if !overwrite && std::path::Path::new(&out).exists() {
                return Err(BridgeError::Argument(format!(
                    "--out {out} exists: pass --overwrite to replace it (the shipped data are never overwritten silently)"
                )));
            }
            let file = load_model_file(model.as_deref())?;
            let reference = file.reference.as_ref().ok_or_else(|| {
                BridgeError::Argument(format!(
                    "the model file {} has no `reference`: nothing to calibrate against",
                    file.file
                ))
            })?;
            let defaults = CalibrationConfig::default();
            let model = file.build_with(
                PontoonHydro {
                    added_mass: defaults.initial,
                    ..PontoonHydro::none()
                },
                ModelOptions::default(),
            )?;
            let cfg = CalibrationConfig {
                n_fit,
                // the pairing pool, at most the model's free DOFs (a small model file)
                n_model: (n_fit + 30).max(70).min(model.free_dofs.len()),
                max_iter,
                clusters: reference.clusters.clone(),
                ..defaults
            };
            let cfg = match fit {
                FitModes::All => cfg,
                FitModes::Odd => cfg.fit_odd(),
                FitModes::Even => cfg.fit_even(),
            };
            let res = calibrate(model, &reference.data, &cfg, |r| {
                eprintln!(
                    "iter {:>2}  cost {:.6e}  lambda {:.1e}  added mass {:?}",
                    r.iteration, r.cost, r.lambda, r.added_mass
                );
            })?;
            let json = result_json(&res);
            let text = serde_json::to_string_pretty(&json).map_err(|source| BridgeError::Json {
                path: out.clone(),
                source,
            })?;
            std::fs::write(&out, text + "\n").map_err(|e| BridgeError::io(&out, e))?;
            println!(
                "identified added mass (x, y, z [kg]; rx, ry, rz [kg m^2]): {:?}",
                res.added_mass
            );
            println!("rel. std (log space): {:?}", res.rel_std);
            let show = |name: &str, f: &super::calibrate::Figures| {
                println!(
                    "{name} ({} modes): rms error {:.4}, max |error| {:.4} (mode {}), min MAC {:.4} (mode {}){}",
                    f.modes.len(),
                    f.rms_rel_error,
                    f.max_abs_rel_error,
                    f.worst_mode,
                    f.min_mac_isolated,
                    f.min_mac_mode,
                    f.min_subspace_projection
                        .map_or(String::new(), |v| format!(", min cluster projection {v:.4}"))
                );
            };
            show("in sample", &res.in_sample);
            if let Some(h) = &res.held_out {
                show("held out", h);
            }
            for p in &res.evaluation.pairs {
                let tag = if res.config.held_out.contains(&p.reference) {
                    "  (held out)"
                } else {
                    ""
                };
                println!(
                    "ref {:>3} model {:>3}  f_ref {:.5}  f {:.5}  err {:+.2}%  MAC {:.3}{}{tag}",
                    p.reference,
                    p.model,
                    p.f_reference,
                    p.f_model,
                    100.0 * p.rel_error,
                    p.mac,
                    p.subspace_projection
                        .map_or(String::new(), |v| format!("  subspace {v:.3}"))
                );
            }
            for c in &res.evaluation.clusters {
                println!(
                    "cluster {:?} <-> {:?}: subspace MAC min {:.3} mean {:.3}",
                    c.reference, c.model, c.subspace_mac_min, c.subspace_mac_mean
                );
            }
            println!("wrote {out}");
            Ok(())
        }
    }
}
