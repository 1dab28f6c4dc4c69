//! The `skewwind` command line: parse, call the library, format.
//!
//! Library code returns [`crate::Error`]; this layer adds usage errors and decides the
//! exit status. Angles are degrees here and radians everywhere inside.

use crate::audit::{self, report, SampleSet};
use crate::coefficients::{self, COMPONENTS};
use crate::flutter;
use crate::formulation::costa3d::motion;
use crate::formulation::{costa3d, Section, Setting, DEFAULT_B, DEFAULT_RHO};
use crate::frames::MeanWind;
use clap::{Parser, Subcommand, ValueEnum};
use serde_json::{json, Value};

/// skewwind — a theory auditor for skew-wind buffeting of long-span bridges.
#[derive(Debug, Parser)]
#[command(name = "skewwind", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Output format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Human-readable text.
    Text,
    /// JSON.
    Json,
    /// Markdown (book pages).
    Md,
}

/// The sub-commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run every audit check and print a table; fails (exit 1) if any check fails.
    #[command(allow_negative_numbers = true)]
    Audit {
        /// Seed of the sample set.
        #[arg(long, default_value_t = audit::sample::DEFAULT_SEED)]
        seed: u64,
        /// Number of random points after the special ones.
        #[arg(long, default_value_t = audit::sample::DEFAULT_POINTS)]
        points: usize,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
    },
    /// Print the coefficients and buffeting matrices at one mean wind as JSON.
    #[command(allow_negative_numbers = true)]
    Matrices {
        /// Local mean yaw β (deg); wrapped into ]−180°, 180°].
        #[arg(long)]
        beta: f64,
        /// Local mean inclination θ (deg), in ]−90°, 90°[.
        #[arg(long)]
        theta: f64,
        /// Mean wind speed U (m/s).
        #[arg(long)]
        u: f64,
        /// Coefficient file (JSON) or built-in model name: `example`, `bjornafjord-constrained`,
        /// `bjornafjord-free`, `bjornafjord-2d`, `bjornafjord-cosine`.
        #[arg(long)]
        coefficients: String,
        /// Air density ρ (kg/m³).
        #[arg(long, default_value_t = DEFAULT_RHO)]
        rho: f64,
        /// Section width B (m).
        #[arg(long, default_value_t = DEFAULT_B)]
        b: f64,
        /// Output format (JSON only, for now).
        #[arg(long, value_enum, default_value_t = Format::Json)]
        format: Format,
    },
    /// Write the generated pages of the derivation book (audit results, errata register,
    /// coverage) into a folder, at the default audit sample set.
    BookPages {
        /// Output folder (the book's is `derivations/generated`).
        #[arg(long, default_value = "derivations/generated")]
        out: std::path::PathBuf,
    },
    /// Fit the wind-tunnel data (Costa 2023 Tables 13-19) and write a coefficient file.
    Fit {
        /// Folder with table13_angles.csv … table19_crz.csv.
        #[arg(long, default_value = "data/windtunnel")]
        data: String,
        /// The approach.
        #[arg(long, value_enum, default_value_t = FitModel::Bivariate)]
        model: FitModel,
        /// `table20` (bivariate default) or `none` (free fit; the only choice for 2d, cosine).
        #[arg(long)]
        constraints: Option<String>,
        /// "Max" degrees: one number, six (Cx..Crz) or, for 2d/cosine, three (Cy, Cz, Crx).
        /// Default: constrained 3,4,4,4,4,4; free 2,2,1,1,3,4; 2d/cosine 2.
        #[arg(long)]
        degree: Option<String>,
        /// Output coefficient file (JSON, schema version 2); without it only the summary.
        #[arg(long)]
        out: Option<String>,
    },
    /// Write SVG figures of the four fits over the data (coefficients vs β and vs θ).
    PlotFits {
        /// Output folder (created if missing).
        #[arg(long)]
        out: String,
        /// Folder with the wind-tunnel CSVs.
        #[arg(long, default_value = "data/windtunnel")]
        data: String,
    },
    /// The Bjørnafjord floating-bridge structural model (thesis Ch. 4).
    Bridge(crate::bridge::cli::BridgeArgs),
    /// Print the quasi-static flutter derivatives over β = 0° … 180° at one θ
    /// (the same text the golden flutter tables pin).
    #[command(allow_negative_numbers = true)]
    Flutter {
        /// Coefficient file (JSON) or built-in model name (`example`).
        #[arg(long)]
        coefficients: String,
        /// Local mean inclination θ (deg), in ]−90°, 90°[.
        #[arg(long)]
        theta: f64,
        /// β step (deg).
        #[arg(long, default_value_t = 5.0)]
        beta_step: f64,
        /// Output format.
        #[arg(long, value_enum, default_value_t = FlutterFormat::Text)]
        format: FlutterFormat,
        /// Sign convention of the derivatives.
        #[arg(long, value_enum, default_value_t = FlutterConvention::Thesis)]
        convention: FlutterConvention,
    },
    /// Regenerate a golden table (the same text the golden tests pin).
    Table {
        /// Which table.
        #[arg(value_enum)]
        table: Table,
        /// Coefficient file or built-in model name.
        #[arg(long, default_value = "example")]
        coefficients: String,
    },
}

/// The skew-wind approach of a fit (`skewwind fit --model`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FitModel {
    /// Bivariate eq. (214) polynomials (3D approach), constrained by Table 20 or free.
    Bivariate,
    /// Univariate fit at β = 0 with the 2D extrapolation, eq. (211).
    #[value(name = "2d")]
    TwoD,
    /// Univariate fit at β = 0 with the cosine rule, eq. (212).
    Cosine,
}

/// Parse `--degree`: one number for every component, three (Cy, Cz, Crx; 2D and cosine
/// fits) or six (Cx … Crz).
fn parse_degrees(
    spec: Option<&str>,
    kind: crate::windtunnel::model::FitKind,
) -> crate::Result<[u32; 6]> {
    let mut d = kind.default_degrees();
    let Some(spec) = spec else { return Ok(d) };
    let vals: Vec<u32> = spec
        .split(',')
        .map(|s| {
            s.trim().parse::<u32>().map_err(|_| {
                crate::Error::Invalid(format!("--degree: \"{s}\" is not a non-negative integer"))
            })
        })
        .collect::<crate::Result<_>>()?;
    let one_d = kind.approach() != crate::windtunnel::model::Approach::Bivariate;
    match vals.len() {
        1 if one_d => {
            for k in crate::windtunnel::model::TWO_D_COMPONENTS {
                d[k] = vals[0];
            }
        }
        1 => d = [vals[0]; 6],
        3 if one_d => {
            for (n, k) in crate::windtunnel::model::TWO_D_COMPONENTS
                .iter()
                .enumerate()
            {
                d[*k] = vals[n];
            }
        }
        6 => d = [vals[0], vals[1], vals[2], vals[3], vals[4], vals[5]],
        n => {
            return Err(crate::Error::Invalid(format!(
                "--degree takes 1 or 6 numbers{} (got {n})",
                if one_d { ", or 3 for Cy, Cz, Crx" } else { "" }
            )))
        }
    }
    Ok(d)
}

/// Golden tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Table {
    /// A_b,Gw on the β × θ grid (golden/costa3d_a_b_gw.snap).
    #[value(name = "a-b-gw")]
    ABGw,
}

/// Output format of `skewwind flutter`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FlutterFormat {
    /// CSV with `#` comment lines.
    Text,
    /// Plain CSV.
    Csv,
    /// JSON.
    Json,
}

/// Sign convention of `skewwind flutter`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FlutterConvention {
    /// The thesis' Ls components (eqs 107–117).
    Thesis,
    /// Classic Scanlan: D, L up, M and α windward-edge-up.
    Scanlan,
}

/// A command's printed output and whether it succeeded.
#[derive(Debug)]
pub struct Outcome {
    /// What to print on stdout.
    pub output: String,
    /// Exit status 0 when true.
    pub success: bool,
}

fn mat_rows(m: &[f64], rows: usize, cols: usize) -> Value {
    Value::Array(
        (0..rows)
            .map(|r| Value::Array((0..cols).map(|c| json!(m[c * rows + r])).collect()))
            .collect(),
    )
}

/// The motion-dependent matrices (eqs 101–103) and the flutter derivatives (eqs 104–117,
/// thesis convention, k-free) added to the `matrices` JSON.
fn with_motion_matrices(mut v: Value, st: &Setting) -> crate::Result<Value> {
    let ad_j = motion::a_delta_gw_jacobian(st)?;
    let ad_p = motion::a_delta_gw_printed(st)?;
    let add_j = motion::a_deltadot_gw_jacobian(st)?;
    let add_p = motion::a_deltadot_gw_printed(st)?;
    let fj = flutter::derivatives_jacobian(st)?;
    let fc = flutter::derivatives_closed_form(st)?;
    let mut fd = serde_json::Map::new();
    for (i, n) in flutter::NAMES.iter().enumerate() {
        fd.insert(
            (*n).into(),
            json!({"jacobian": fj.0[i], "closed_form": fc.0[i]}),
        );
    }
    if let Value::Object(o) = &mut v {
        o.insert(
            "A_delta_Gw_jacobian".into(),
            mat_rows(ad_j.as_slice(), 6, 6),
        );
        o.insert(
            "A_delta_Gw_closed_form".into(),
            mat_rows(ad_p.as_slice(), 6, 6),
        );
        o.insert(
            "A_deltadot_Gw_jacobian".into(),
            mat_rows(add_j.as_slice(), 6, 6),
        );
        o.insert(
            "A_deltadot_Gw_closed_form".into(),
            mat_rows(add_p.as_slice(), 6, 6),
        );
        o.insert("flutter_derivatives".into(), Value::Object(fd));
        o.insert("k_scaling".into(), json!(flutter::K_SCALING));
        o.insert("flutter_convention".into(), json!("thesis"));
    }
    Ok(v)
}

/// Run a parsed command.
pub fn run(cli: Cli) -> crate::Result<Outcome> {
    match cli.command {
        Command::Audit {
            seed,
            points,
            format,
        } => {
            let set = SampleSet::new(seed, points)?;
            let results = audit::run_all(&set.samples);
            let output = match format {
                Format::Text => report::text(&results, seed),
                Format::Json => format!("{:#}\n", report::json(&results, seed)),
                Format::Md => report::markdown(&results, seed),
            };
            Ok(Outcome {
                output,
                success: report::all_passed(&results),
            })
        }
        Command::Matrices {
            beta,
            theta,
            u,
            coefficients: spec,
            rho,
            b,
            format,
        } => {
            if format != Format::Json {
                return Err(crate::Error::Invalid(
                    "matrices supports --format json only".into(),
                ));
            }
            let wind = MeanWind::from_degrees(beta, theta, u)?;
            let section = Section::new(rho, b)?;
            let model = coefficients::load(&spec)?;
            let st = Setting {
                wind,
                section,
                model: model.as_ref(),
            };
            let jet = model.jet(wind.beta(), wind.theta())?;
            let a_j = costa3d::a_b_gw_jacobian(&st)?;
            let a_p = costa3d::a_b_gw_printed(&st)?;
            let v = json!({
                "beta_deg": crate::frames::wrap_beta_deg(beta),
                "theta_deg": theta,
                "U": wind.u(),
                "rho": rho,
                "B": b,
                "components": COMPONENTS,
                "C_Ls": jet.c.as_slice(),
                "C_Ls_dbeta": jet.d_beta.as_slice(),
                "C_Ls_dtheta": jet.d_theta.as_slice(),
                "A_b_Gw_jacobian": mat_rows(a_j.as_slice(), 6, 3),
                "A_b_Gw_closed_form": mat_rows(a_p.as_slice(), 6, 3),
            });
            let v = with_motion_matrices(v, &st)?;
            Ok(Outcome {
                output: format!("{v:#}\n"),
                success: true,
            })
        }
        Command::BookPages { out } => {
            let pages = book_pages()?;
            std::fs::create_dir_all(&out).map_err(|source| crate::Error::Io {
                path: out.display().to_string(),
                source,
            })?;
            let mut listing = String::new();
            for (name, text) in &pages {
                let path = out.join(name);
                std::fs::write(&path, text).map_err(|source| crate::Error::Io {
                    path: path.display().to_string(),
                    source,
                })?;
                listing.push_str(&format!("wrote {}\n", path.display()));
            }
            Ok(Outcome {
                output: listing,
                success: true,
            })
        }
        Command::Fit {
            data,
            model,
            constraints,
            degree,
            out,
        } => {
            use crate::windtunnel::model::{fit_dataset, FitKind};
            let kind = match (model, constraints.as_deref()) {
                (FitModel::Bivariate, None | Some("table20")) => FitKind::Constrained,
                (FitModel::Bivariate, Some("none")) => FitKind::Free,
                (FitModel::TwoD, None | Some("none")) => FitKind::TwoD,
                (FitModel::Cosine, None | Some("none")) => FitKind::Cosine,
                (FitModel::Bivariate, Some(c)) => {
                    return Err(crate::Error::Invalid(format!(
                        "--constraints {c}: expected table20 or none"
                    )))
                }
                (_, Some(c)) => {
                    return Err(crate::Error::Invalid(format!(
                        "--constraints {c}: the 2d and cosine fits are univariate at β = 0 and take no constraints (none)"
                    )))
                }
            };
            let degrees = parse_degrees(degree.as_deref(), kind)?;
            let ds = crate::windtunnel::Dataset::load(&data)?;
            let report = fit_dataset(&ds, kind, degrees)?;
            let mut output = report.summary();
            if let Some(path) = out {
                std::fs::write(&path, report.model.to_file_text()).map_err(|source| {
                    crate::Error::Io {
                        path: path.clone(),
                        source,
                    }
                })?;
                output.push_str(&format!("# wrote {path}\n"));
            }
            Ok(Outcome {
                output,
                success: true,
            })
        }
        Command::Flutter {
            coefficients: spec,
            theta,
            beta_step,
            format,
            convention,
        } => {
            let model = coefficients::load(&spec)?;
            let conv = match convention {
                FlutterConvention::Thesis => flutter::Convention::Thesis,
                FlutterConvention::Scanlan => flutter::Convention::Scanlan,
            };
            let fmt = match format {
                FlutterFormat::Text => flutter::TableFormat::Text,
                FlutterFormat::Csv => flutter::TableFormat::Csv,
                FlutterFormat::Json => flutter::TableFormat::Json,
            };
            let output = flutter::table(
                model.as_ref(),
                Section::default(),
                theta,
                beta_step,
                conv,
                fmt,
            )?;
            Ok(Outcome {
                output,
                success: true,
            })
        }
        Command::PlotFits { out, data } => {
            let ds = crate::windtunnel::Dataset::load(&data)?;
            let files = crate::windtunnel::plot::plot_all(&ds, std::path::Path::new(&out))?;
            Ok(Outcome {
                output: files.iter().map(|f| format!("{f}\n")).collect(),
                success: true,
            })
        }
        Command::Bridge(args) => {
            crate::bridge::cli::run(args)?;
            Ok(Outcome {
                output: String::new(),
                success: true,
            })
        }
        Command::Table {
            table,
            coefficients: spec,
        } => {
            let model = coefficients::load(&spec)?;
            let output = match table {
                Table::ABGw => crate::golden::a_b_gw_table(model.as_ref(), Section::default())?,
            };
            Ok(Outcome {
                output,
                success: true,
            })
        }
    }
}

/// The generated book pages `(file name, text)` at the default audit sample set.
pub fn book_pages() -> crate::Result<Vec<(&'static str, String)>> {
    let seed = audit::sample::DEFAULT_SEED;
    let set = SampleSet::new(seed, audit::sample::DEFAULT_POINTS)?;
    let results = audit::run_all(&set.samples);
    Ok(vec![
        ("audit.md", report::markdown(&results, seed)),
        ("errata.md", audit::register::errata_markdown(&results)?),
        ("coverage.md", audit::register::coverage_markdown(&results)?),
    ])
}
