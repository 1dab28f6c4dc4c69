//! The `skewwind` command line: parse, call the library, format.
//!
//! One small function per command; each resolves its inputs through the library (models
//! by [`coefficients::load`], formulations by [`formulation::by_id`], the library's own
//! enums for options) and returns what to print. Library code returns [`crate::Error`];
//! `main` prints it and exits 2. Angles are degrees here and radians everywhere inside.

use crate::audit::{self, report, SampleSet};
use crate::coefficients::{self, Approach};
use crate::flutter::{self, Convention, TableFormat};
use crate::formulation::{self, Section, Setting, DEFAULT_B, DEFAULT_H, DEFAULT_RHO};
use crate::frames::MeanWind;
use crate::windtunnel::model::Constraints;
use clap::{Parser, Subcommand, ValueEnum};

/// skewwind — a theory auditor for skew-wind buffeting of long-span bridges.
#[derive(Debug, Parser)]
#[command(name = "skewwind", version, about)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// Output format of `skewwind audit`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Human-readable text.
    Text,
    /// JSON.
    Json,
    /// Markdown (book pages).
    Md,
}

/// Output format of `skewwind matrices`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum MatricesFormat {
    /// One JSON object for one point; a JSON array of them for a grid.
    Json,
    /// A header and one row per point (numbers bit-identical to the JSON's; notes and
    /// labels are in the JSON only).
    Csv,
}

pub use crate::coefficients::builtin::MODELS_HELP;

const CONVENTION_HELP: &str = "Sign convention of the flutter derivatives: thesis (the Ls \
components f_y, f_z, m_rx and Delta_y, Delta_z, Delta_rx), scanlan (D = f_y, L = f_z, M = -m_rx, \
p = Delta_y, h = Delta_z, alpha = -Delta_rx, tied to the girder axes at every beta), \
scanlan-wind (as scanlan for |beta| <= 90 deg; beyond, the axes turn 180 deg about z so drag \
stays along the wind: P5, P6, H2, H3, H5, H6, A1, A4 change sign there; a symmetric model \
then gives the same derivatives at beta and 180 - beta)";

const STRICT_HELP: &str = "Make a point outside the model's data domain an error (exit 2) \
instead of a flag and a warning";

const DATA_HELP: &str = "The data: a folder in the thesis' rig layout (table13_angles.csv … \
table19_crz.csv) or a point file, a CSV with the header beta_deg,theta_deg,Cx,Cy,Cz,Crx,Cry,Crz \
(β in [0°, 90°] and θ in degrees, coefficients in Ls normalised as eq 206; other columns are \
ignored), or a normal-wind point file with the header theta_deg,C_D,C_L,C_M,D,B (wind-axis \
coefficients at the angle of attack, drag normalised by the deck depth D, moment nose-up; \
converted to Ls at beta = 0 with C_y = (D/B) C_D; run skewwind with --b B). Default: the shipped Tables 13-19, compiled into the binary";

/// The sub-commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run every audit check and print a table; fails (exit 1) if any check fails.
    #[command(allow_negative_numbers = true)]
    Audit {
        /// Seed of the sample set.
        #[arg(long, default_value_t = audit::sample::DEFAULT_SEED)]
        seed: u64,
        /// Number of random mean-wind points after the special ones (the checks that draw
        /// their own inputs run at 100 + N/4 draws).
        #[arg(long, default_value_t = audit::sample::DEFAULT_POINTS)]
        points: usize,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Text)]
        format: Format,
        /// Also print, on stderr, where the time goes: each check's time and each module's
        /// share (stdout is unchanged).
        #[arg(long)]
        timings: bool,
    },
    /// Print the coefficients, buffeting and motion-dependent matrices and flutter
    /// derivatives of a formulation at one mean wind or a grid of them, as JSON or CSV.
    ///
    /// Units: coefficients in the element's body axes Ls, angles in radians (derivatives
    /// per rad); forces normalised by B (C_x, C_y, C_z), moments by B² (C_rx, C_ry, C_rz),
    /// except where a formulation normalises drag by H (`skewwind formulations` says
    /// which). Matrices are dimensional, per unit girder length, in Gw (rows Xu … rZw);
    /// each array key K has sibling keys K_labels (rows, columns and their systems) and
    /// K_units (SI units per entry). Flutter derivatives are k-free: k*X for X1,2,5 and
    /// k²*X for X3,4,6 (the quasi-static values at k = 1), in --convention.
    #[command(allow_negative_numbers = true)]
    Matrices {
        /// Local mean yaw β (deg), wrapped into ]−180°, 180°]: a value, a list `0,30,60`
        /// or a half-open range `A:B:S` = {A + kS < B} (e.g. `-90:91:15`).
        #[arg(long, allow_hyphen_values = true, required_unless_present = "grid")]
        beta: Option<String>,
        /// Local mean inclination θ (deg) in ]−90°, 90°[: a value, a list or a half-open
        /// range `A:B:S`, as --beta. A grid of --beta and --theta runs β outer, θ inner.
        #[arg(long, allow_hyphen_values = true, required_unless_present = "grid")]
        theta: Option<String>,
        /// A grid file instead of --beta/--theta: CSV with the header beta_deg,theta_deg
        /// and optionally U (other columns ignored).
        #[arg(long, conflicts_with_all = ["beta", "theta"])]
        grid: Option<String>,
        /// Mean wind speed U (m/s) (a grid file's U column overrides it).
        #[arg(long)]
        u: f64,
        #[arg(long, help = MODELS_HELP)]
        coefficients: String,
        /// Formulation id (`skewwind formulations` lists them).
        #[arg(long, default_value = formulation::DEFAULT_ID)]
        formulation: String,
        /// Air density ρ (kg/m³).
        #[arg(long, default_value_t = DEFAULT_RHO)]
        rho: f64,
        /// Section width B (m): the reference length of every coefficient (B for forces,
        /// B² for moments), except drag where a formulation normalises it by H.
        #[arg(long, default_value_t = DEFAULT_B)]
        b: f64,
        /// Section height H (m) (normalises drag in the formulations that use it).
        #[arg(long, default_value_t = DEFAULT_H)]
        h: f64,
        #[arg(long, value_enum, default_value_t = Convention::Thesis, help = CONVENTION_HELP)]
        convention: Convention,
        /// Output format.
        #[arg(long, value_enum, default_value_t = MatricesFormat::Json)]
        format: MatricesFormat,
        #[arg(long, help = STRICT_HELP)]
        strict: bool,
    },
    /// List the formulations: id, source, native system, what each provides.
    Formulations,
    /// Write the generated pages of the derivation book (audit results, errata register,
    /// coverage) into a folder, at the default audit sample set.
    BookPages {
        /// Output folder (the book's is `derivations/generated`).
        #[arg(long, default_value = "derivations/generated")]
        out: std::path::PathBuf,
    },
    /// Write the figures of the derivation book (the wind-tunnel fits over their data, the
    /// flutter derivatives against β, the bridge mode shapes) as SVG into a folder.
    BookFigures {
        /// Output folder (the book's is `derivations/figures`; its subfolders fits/,
        /// flutter/ and modes/ are written, other files are left alone).
        #[arg(long, default_value = "derivations/figures")]
        out: std::path::PathBuf,
    },
    /// Fit the wind-tunnel data (Costa 2023 Tables 13-19) and write a coefficient file.
    Fit {
        #[arg(long, help = DATA_HELP)]
        data: Option<String>,
        /// The approach.
        #[arg(long, value_enum, default_value_t = Approach::Bivariate)]
        model: Approach,
        /// Table 20 (bivariate default) or none (free fit; the only choice for 2d, cosine).
        #[arg(long, value_enum)]
        constraints: Option<Constraints>,
        /// "Max" degrees: one number, six (Cx..Crz) or, for 2d/cosine, three (Cy, Cz, Crx).
        /// Default: constrained 3,4,4,4,4,4; free 2,2,1,1,3,4; 2d/cosine 2.
        #[arg(long)]
        degree: Option<String>,
        /// Output coefficient file (JSON, schema version 3: with the model's name and data
        /// domain); without it only the summary.
        #[arg(long)]
        out: Option<String>,
        /// The model's name (default: the built-in name for the shipped data, else the data's
        /// file or folder stem and the kind, e.g. mydata-constrained).
        #[arg(long)]
        name: Option<String>,
    },
    /// Write SVG figures of the four fits over the data (coefficients vs β and vs θ), the
    /// region outside the data shaded.
    PlotFits {
        /// Output folder (created if missing).
        #[arg(long)]
        out: String,
        #[arg(long, help = DATA_HELP)]
        data: Option<String>,
    },
    /// The Bjørnafjord floating-bridge structural model (thesis Ch. 4).
    Bridge(crate::bridge::cli::BridgeArgs),
    /// The frequency-domain buffeting response of the Bjørnafjord bridge (eqs 170–180,
    /// Sec. 5.6): per formulation and self-excited variant, over directions or storms.
    Response(Box<crate::response::cli::ResponseArgs>),
    /// The aeroelastic stability of the Bjørnafjord bridge (issue 15): the critical mean
    /// wind speed per direction, formulation and self-excited variant (quasi-steady).
    Stability(Box<crate::stability::cli::StabilityArgs>),
    /// Print a formulation's quasi-static flutter derivatives over β = 0° … 180° at one θ
    /// (the same text the golden flutter tables pin).
    #[command(allow_negative_numbers = true)]
    Flutter {
        #[arg(long, help = MODELS_HELP)]
        coefficients: String,
        /// Formulation id (`skewwind formulations` lists them).
        #[arg(long, default_value = formulation::DEFAULT_ID)]
        formulation: String,
        /// Local mean inclination θ (deg), in ]−90°, 90°[.
        #[arg(long)]
        theta: f64,
        /// β step (deg); the grid stops at the last step ≤ 180°.
        #[arg(long, default_value_t = 5.0)]
        beta_step: f64,
        /// Output format.
        #[arg(long, value_enum, default_value_t = TableFormat::Text)]
        format: TableFormat,
        #[arg(long, value_enum, default_value_t = Convention::Thesis, help = CONVENTION_HELP)]
        convention: Convention,
        #[arg(long, help = STRICT_HELP)]
        strict: bool,
    },
    /// What first-order theory neglects under Gaussian turbulence (issue 14): maps of the
    /// neglected/retained variance and the mean shift per formulation, the 5 % threshold
    /// intensities, the third-order remainder by sampling, the shift along the girder.
    #[command(allow_negative_numbers = true)]
    Nonlinearity(NonlinearityArgs),
    /// Compare formulations entry by entry (the Zhu-comparison tables): the 18 flutter
    /// derivatives and the 18 entries of A_b,Gw of each, as printed (closed form) and by AD
    /// of its non-linear model (Jacobian), against the first one's Jacobian, with absolute
    /// and relative differences, over beta = 0 ... 180 deg and the given theta.
    /// `--coefficients` takes several models, comma-separated or repeated (default: the
    /// golden tables' two).
    #[command(allow_negative_numbers = true)]
    Compare {
        #[arg(long, value_delimiter = ',', default_values = crate::compare::DEFAULT_MODELS, help = MODELS_HELP)]
        coefficients: Vec<String>,
        /// Formulation ids, comma-separated or repeated; the first is the reference
        /// (`skewwind formulations` lists them).
        #[arg(long, alias = "formulation", value_delimiter = ',', default_values = crate::compare::DEFAULT_FORMULATIONS)]
        formulations: Vec<String>,
        /// Inclinations θ (deg), comma-separated, each in ]−90°, 90°[.
        #[arg(long, value_delimiter = ',', allow_hyphen_values = true, default_values_t = crate::compare::THETA_GRID_DEG)]
        theta: Vec<f64>,
        /// β step (deg) of the grid 0° … 180°; the grid stops at the last step ≤ 180°.
        #[arg(long, default_value_t = crate::compare::BETA_STEP_DEG)]
        beta_step: f64,
        /// Mean wind speed U (m/s).
        #[arg(long, default_value_t = crate::compare::DEFAULT_U)]
        u: f64,
        /// Air density ρ (kg/m³).
        #[arg(long, default_value_t = DEFAULT_RHO)]
        rho: f64,
        /// Section width B (m).
        #[arg(long, default_value_t = DEFAULT_B)]
        b: f64,
        /// Section height H (m).
        #[arg(long, default_value_t = DEFAULT_H)]
        h: f64,
        /// Output format.
        #[arg(long, value_enum, default_value_t = crate::compare::Format::Text)]
        format: crate::compare::Format,
    },
    /// The approaches side by side: each formulation's relative Frobenius errors of A_b,Gw,
    /// A_delta,Gw, A_deltadot,Gw and the 18 flutter derivatives against a reference (costa3d by
    /// default), at one mean wind (with --beta, --theta) or as statistics over beta = 0..85 deg
    /// x theta in [-10, 10] deg (without; the side-by-side page's table).
    #[command(allow_negative_numbers = true)]
    Approaches {
        #[arg(long, help = MODELS_HELP)]
        coefficients: String,
        /// A formulation to compare (repeat it for several; default: every Costa (2023)
        /// formulation, `skewwind formulations` lists them).
        #[arg(long)]
        formulation: Vec<String>,
        /// The reference formulation.
        #[arg(long, default_value = formulation::DEFAULT_ID)]
        reference: String,
        /// Local mean yaw β (deg), for a comparison at one point.
        #[arg(long, requires = "theta")]
        beta: Option<f64>,
        /// Local mean inclination θ (deg), for a comparison at one point.
        #[arg(long, requires = "beta")]
        theta: Option<f64>,
        /// Mean wind speed U (m/s) of the comparison at one point.
        #[arg(long, default_value_t = crate::approaches::GRID_U)]
        u: f64,
    },
    /// Regenerate a golden table or a table of the derivation book (the same text the tests
    /// pin). `--coefficients` is used by the a-b-gw table only.
    Table {
        /// Which table.
        #[arg(value_enum)]
        table: Table,
        #[arg(long, default_value = "example", help = MODELS_HELP)]
        coefficients: String,
        /// Formulation id.
        #[arg(long, default_value = formulation::DEFAULT_ID)]
        formulation: String,
    },
}

/// What `skewwind nonlinearity` computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum NonlinearityWhat {
    /// Maps over β ∈ ]−180°, 180°] × θ ∈ [−10°, 10°].
    Map,
    /// The intensity I_u above which first order misses > 5 % of the variance, over
    /// β ∈ [0°, 90°), θ ∈ [−5°, 5°] (the derivations page's table).
    Threshold,
    /// The third-order remainder by sampling, at I_u = 0.137 and 0.25 (or --iu).
    Remainder,
    /// The mean-force shift along the Bjørnafjord girder for the response golden directions.
    Girder,
}

/// Output format of `skewwind nonlinearity`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum NonlinearityFormat {
    /// Text (a summary; markdown tables for threshold and remainder).
    Text,
    /// CSV (map, girder).
    Csv,
    /// JSON (map).
    Json,
    /// SVG heat maps (map; needs --out).
    Svg,
}

/// The options of `skewwind nonlinearity`.
#[derive(Debug, clap::Args)]
pub struct NonlinearityArgs {
    /// Formulation id, a comma list, or `all` (every formulation in the list).
    #[arg(long, default_value = "all")]
    pub formulation: String,
    #[arg(long, default_value = "bjornafjord-constrained", help = MODELS_HELP)]
    pub coefficients: String,
    /// I_u (default Table 12's 0.137); given alone, I_v and I_w follow in Table 12's proportions.
    #[arg(long)]
    pub iu: Option<f64>,
    /// I_v (default Table 12's 0.115).
    #[arg(long)]
    pub iv: Option<f64>,
    /// I_w (default Table 12's 0.082).
    #[arg(long)]
    pub iw: Option<f64>,
    /// Mean wind speed U (m/s).
    #[arg(long, default_value_t = crate::wind::TABLE12.u)]
    pub u: f64,
    /// What to compute.
    #[arg(long, value_enum, default_value_t = NonlinearityWhat::Map)]
    pub what: NonlinearityWhat,
    /// β step of the map (deg).
    #[arg(long, default_value_t = 5.0)]
    pub beta_step: f64,
    /// θ step of the map (deg).
    #[arg(long, default_value_t = 1.0)]
    pub theta_step: f64,
    /// Antithetic sample pairs per point (remainder).
    #[arg(long, default_value_t = 20_000)]
    pub samples: usize,
    /// Seed of the samples (remainder).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Cardinal directions (girder): a value, a list or a range A:B:S.
    #[arg(long, default_value = "280,340,100,10")]
    pub directions: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = NonlinearityFormat::Text)]
    pub format: NonlinearityFormat,
    /// Output folder: write files there (required for svg) and print their names.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
}

/// Golden tables.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Table {
    /// A_b,Gw on the β × θ grid (golden/costa3d_a_b_gw.snap).
    #[value(name = "a-b-gw")]
    ABGw,
    /// Our constrained fit against the thesis author's optimiser: SSR, optimality, Table 20
    /// residuals and what the early stop costs (derivations/windtunnel-fits.md).
    #[value(name = "author-fit")]
    AuthorFit,
}

/// A command's printed output and whether it succeeded.
#[derive(Debug)]
pub struct Outcome {
    /// What to print on stdout.
    pub output: String,
    /// Exit status 0 when true.
    pub success: bool,
    /// Lines for stderr (e.g. one warning when a model is evaluated outside its data).
    pub warnings: Vec<String>,
}

impl Outcome {
    fn ok(output: String) -> Self {
        Self {
            output,
            success: true,
            warnings: Vec::new(),
        }
    }
    fn warn(mut self, warning: Option<String>) -> Self {
        self.warnings.extend(warning);
        self
    }
}

/// Run a parsed command.
pub fn run(cli: Cli) -> crate::Result<Outcome> {
    match cli.command {
        Command::Audit {
            seed,
            points,
            format,
            timings,
        } => audit_cmd(seed, points, format, timings),
        Command::Matrices {
            beta,
            theta,
            grid,
            u,
            coefficients,
            formulation,
            rho,
            b,
            h,
            convention,
            format,
            strict,
        } => {
            let base = crate::record::Point {
                beta_deg: 0.0,
                theta_deg: 0.0,
                u,
                rho,
                b,
                h,
                convention,
            };
            let spec = match (grid, beta, theta) {
                (Some(path), _, _) => GridSpec::File(path),
                (None, Some(b), Some(t)) => GridSpec::Ranges(b, t),
                _ => {
                    return Err(crate::Error::Invalid(
                        "matrices needs --beta and --theta, or --grid FILE".into(),
                    ))
                }
            };
            matrices_cmd(&spec, &base, &coefficients, &formulation, format, strict)
        }
        Command::Formulations => Ok(Outcome::ok(formulations_cmd())),
        Command::BookPages { out } => book_pages_cmd(&out),
        Command::BookFigures { out } => {
            let files = crate::figures::book_figures(&out)?;
            Ok(Outcome::ok(
                files.iter().map(|f| format!("wrote {f}\n")).collect(),
            ))
        }
        Command::Fit {
            data,
            model,
            constraints,
            degree,
            out,
            name,
        } => fit_cmd(
            data.as_deref(),
            model,
            constraints,
            degree.as_deref(),
            out.as_deref(),
            name,
        ),
        Command::Flutter {
            coefficients,
            formulation,
            theta,
            beta_step,
            format,
            convention,
            strict,
        } => flutter_cmd(
            &coefficients,
            &formulation,
            theta,
            (beta_step, format, convention),
            strict,
        ),
        Command::PlotFits { out, data } => plot_fits_cmd(&out, data.as_deref()),
        Command::Bridge(args) => {
            crate::bridge::cli::run(args)?;
            Ok(Outcome::ok(String::new()))
        }
        Command::Response(args) => Ok(Outcome::ok(crate::response::cli::run(*args)?)),
        Command::Stability(args) => Ok(Outcome::ok(crate::stability::cli::run(*args)?)),
        Command::Table {
            table,
            coefficients,
            formulation,
        } => table_cmd(table, &coefficients, &formulation),
        Command::Nonlinearity(args) => nonlinearity_cmd(&args),
        Command::Compare {
            coefficients,
            formulations,
            theta,
            beta_step,
            u,
            rho,
            b,
            h,
            format,
        } => {
            let o = crate::compare::Options {
                formulations,
                models: coefficients,
                thetas_deg: theta,
                beta_step_deg: beta_step,
                section: Section::new(rho, b, h)?,
                u,
            };
            let c = crate::compare::compare(&o)?;
            let mut out = Outcome::ok(crate::compare::render(&c, format));
            for cover in crate::compare::coverage(&o)? {
                out = out.warn(cover.warning("mean winds"));
            }
            Ok(out)
        }
        Command::Approaches {
            coefficients,
            formulation,
            reference,
            beta,
            theta,
            u,
        } => approaches_cmd(&coefficients, &formulation, &reference, beta.zip(theta), u),
    }
}

/// The formulations named by a `--formulation` value: `all`, one id or a comma list.
fn formulations_named(spec: &str) -> crate::Result<Vec<&'static dyn formulation::DynFormulation>> {
    if spec == "all" {
        return Ok(formulation::ALL.to_vec());
    }
    spec.split(',')
        .map(|id| formulation::by_id(id.trim()))
        .collect()
}

fn write_out(dir: &std::path::Path, name: &str, text: &str) -> crate::Result<String> {
    std::fs::create_dir_all(dir).map_err(|source| crate::Error::Io {
        path: dir.display().to_string(),
        source,
    })?;
    let path = dir.join(name);
    std::fs::write(&path, text).map_err(|source| crate::Error::Io {
        path: path.display().to_string(),
        source,
    })?;
    Ok(format!("wrote {}\n", path.display()))
}

fn nonlinearity_cmd(a: &NonlinearityArgs) -> crate::Result<Outcome> {
    use crate::nonlinearity::{self as nl, map};
    let fs = formulations_named(&a.formulation)?;
    let model = coefficients::load(&a.coefficients)?;
    let mut cfg = match (a.iu, a.iv, a.iw) {
        (Some(iu), None, None) => map::Config::with_iu(iu),
        (iu, iv, iw) => {
            let d = map::Config::default();
            map::Config {
                intensity: [
                    iu.unwrap_or(d.intensity[0]),
                    iv.unwrap_or(d.intensity[1]),
                    iw.unwrap_or(d.intensity[2]),
                ],
                ..d
            }
        }
    };
    cfg.u = a.u;
    nl::moments::covariance(cfg.intensity, cfg.u)?;
    if a.format == NonlinearityFormat::Svg && a.out.is_none() {
        return Err(crate::Error::Invalid("--format svg needs --out DIR".into()));
    }
    let only = |allowed: &[NonlinearityFormat]| -> crate::Result<()> {
        if allowed.contains(&a.format) {
            Ok(())
        } else {
            Err(crate::Error::Invalid(format!(
                "--what {:?} does not write --format {:?} (it writes {:?})",
                a.what, a.format, allowed
            )))
        }
    };
    let emit = |name: &str, text: String| -> crate::Result<Outcome> {
        match &a.out {
            Some(dir) => Ok(Outcome::ok(write_out(dir, name, &text)?)),
            None => Ok(Outcome::ok(text)),
        }
    };
    match a.what {
        NonlinearityWhat::Map => {
            let grid = map::Grid::full(a.beta_step, a.theta_step)?;
            let maps: Vec<map::Map> = fs
                .iter()
                .map(|f| map::map(*f, model.as_ref(), &cfg, &grid))
                .collect::<crate::Result<_>>()?;
            match a.format {
                NonlinearityFormat::Text => emit(
                    "nonlinearity_map.txt",
                    maps.iter()
                        .map(|m| m.summary())
                        .collect::<Vec<_>>()
                        .join("\n"),
                ),
                NonlinearityFormat::Csv => {
                    let mut text = String::new();
                    for (i, m) in maps.iter().enumerate() {
                        let csv = m.csv();
                        text.push_str(if i == 0 {
                            &csv
                        } else {
                            csv.split_once('\n').map_or("", |x| x.1)
                        });
                    }
                    emit("nonlinearity_map.csv", text)
                }
                NonlinearityFormat::Json => emit(
                    "nonlinearity_map.json",
                    format!(
                        "{:#}\n",
                        serde_json::Value::Array(maps.iter().map(|m| m.json()).collect())
                    ),
                ),
                NonlinearityFormat::Svg => {
                    let dir = a.out.as_ref().ok_or_else(|| {
                        crate::Error::Invalid("--format svg needs --out DIR".into())
                    })?;
                    let mut listing = String::new();
                    for m in &maps {
                        for q in [nl::plot::Quantity::Variance, nl::plot::Quantity::Shift] {
                            listing
                                .push_str(&format!("wrote {}\n", nl::plot::heat_map(m, q, dir)?));
                        }
                    }
                    Ok(Outcome::ok(listing))
                }
            }
        }
        NonlinearityWhat::Threshold => {
            only(&[NonlinearityFormat::Text])?;
            let grid = map::Grid::threshold(a.beta_step.min(2.5), a.theta_step)?;
            let mut text = String::new();
            for f in &fs {
                let m = map::map(*f, model.as_ref(), &cfg, &grid)?;
                text.push_str(&format!("{}:", f.info().id));
                for t in m.thresholds() {
                    text.push_str(&format!(
                        " {}={} ({}, {})",
                        map::COMPONENTS[t.component],
                        map::short(t.iu),
                        t.beta_deg,
                        t.theta_deg
                    ));
                }
                text.push('\n');
            }
            emit("nonlinearity_threshold.txt", text)
        }
        NonlinearityWhat::Remainder => {
            only(&[NonlinearityFormat::Text])?;
            let ius = match a.iu {
                Some(iu) => vec![iu],
                None => vec![0.137, 0.25],
            };
            let mut text = String::new();
            for f in &fs {
                text.push_str(&remainder_rows(
                    *f,
                    model.as_ref(),
                    &cfg,
                    &ius,
                    a.samples,
                    a.seed,
                )?);
            }
            emit("nonlinearity_remainder.txt", text)
        }
        NonlinearityWhat::Girder => {
            only(&[NonlinearityFormat::Text, NonlinearityFormat::Csv])?;
            let dirs = crate::wind::parse_directions(&a.directions)?;
            let mut text = String::new();
            for f in &fs {
                if a.format == NonlinearityFormat::Csv {
                    let csv = nl::girder::girder_csv(*f, model.as_ref(), &cfg, &dirs)?;
                    text.push_str(if text.is_empty() {
                        &csv
                    } else {
                        csv.split_once('\n').map_or("", |x| x.1)
                    });
                } else {
                    text.push_str(&nl::girder::girder_table_at(
                        *f,
                        model.as_ref(),
                        &cfg,
                        &dirs,
                    )?);
                }
            }
            emit(
                if a.format == NonlinearityFormat::Csv {
                    "nonlinearity_girder.csv"
                } else {
                    "nonlinearity_girder.txt"
                },
                text,
            )
        }
    }
}

/// One formulation's remainder rows: per intensity and point, each component's variance
/// remainder over the retained variance ± its standard error.
fn remainder_rows(
    f: &dyn formulation::DynFormulation,
    model: &dyn coefficients::DynModel,
    base: &crate::nonlinearity::map::Config,
    ius: &[f64],
    pairs: usize,
    seed: u64,
) -> crate::Result<String> {
    use crate::nonlinearity::{self as nl, map};
    let mut out = String::new();
    for &iu in ius {
        let k = iu / base.intensity[0];
        let cfg = map::Config {
            intensity: base.intensity.map(|i| i * k),
            ..*base
        };
        for &(b, t) in &nl::REMAINDER_POINTS {
            out.push_str(&format!(
                "{} I_u={} beta={b} theta={t}:",
                f.info().id,
                cfg.intensity[0]
            ));
            match nl::remainder(f, model, &cfg, b, t, pairs, seed) {
                Err(e) => out.push_str(&format!(" masked ({e})\n")),
                Ok(r) => {
                    for (c, name) in map::COMPONENTS.iter().enumerate() {
                        match (r.var_remainder(c), r.predicted.component(c)) {
                            (Some((v, se)), Some(p)) => out.push_str(&format!(
                                " {name}: N/L={} rem/L={}±{}",
                                map::short(p.ratio),
                                map::short(v),
                                map::short(se)
                            )),
                            _ => out.push_str(&format!(" {name}: —")),
                        }
                    }
                    out.push('\n');
                }
            }
        }
    }
    Ok(out)
}

/// The formulations a comparison takes by default: those of Costa (2023), the reference left
/// out by the comparison itself.
fn default_compared() -> Vec<&'static dyn formulation::DynFormulation> {
    formulation::ALL
        .iter()
        .copied()
        .filter(|f| f.info().source == "costa2023")
        .collect()
}

fn approaches_cmd(
    spec: &str,
    ids: &[String],
    reference: &str,
    point: Option<(f64, f64)>,
    u: f64,
) -> crate::Result<Outcome> {
    let r = formulation::by_id(reference)?;
    let fs = if ids.is_empty() {
        default_compared()
    } else {
        ids.iter()
            .map(|id| formulation::by_id(id))
            .collect::<crate::Result<Vec<_>>>()?
    };
    let model = coefficients::load(spec)?;
    Ok(Outcome::ok(match point {
        Some((beta, theta)) => {
            let st = Setting {
                wind: MeanWind::from_degrees(beta, theta, u)?,
                section: Section::default(),
                model: model.as_ref(),
            };
            crate::approaches::point_text(&fs, r, &st)?
        }
        None => {
            let results = fs
                .iter()
                .filter(|f| f.info().id != r.info().id)
                .map(|f| crate::approaches::grid(*f, r, model.as_ref()))
                .collect::<crate::Result<Vec<_>>>()?;
            crate::approaches::grid_markdown(&results, r)
        }
    }))
}

fn table_cmd(table: Table, spec: &str, formulation_id: &str) -> crate::Result<Outcome> {
    let f = formulation::by_id(formulation_id)?;
    Ok(Outcome::ok(match table {
        Table::ABGw => {
            let model = coefficients::load(spec)?;
            crate::golden::a_b_gw_table(f, model.as_ref(), Section::default())?
        }
        Table::AuthorFit => crate::windtunnel::compare::author_comparison(f)?.markdown(),
    }))
}

fn audit_cmd(seed: u64, points: usize, format: Format, timings: bool) -> crate::Result<Outcome> {
    let t0 = std::time::Instant::now();
    let set = SampleSet::new(seed, points)?;
    let setup = t0.elapsed();
    let t1 = std::time::Instant::now();
    let results = if timings {
        audit::run_all_timed(&set)
    } else {
        audit::run_all(&set)
    };
    let wall = t1.elapsed();
    let output = match format {
        Format::Text => report::text(&results, seed),
        Format::Json => format!("{:#}\n", report::json(&results, seed)),
        Format::Md => report::markdown(&results, seed),
    };
    Ok(Outcome {
        output,
        success: report::all_passed(&results),
        warnings: if timings {
            report::timings(&results, setup, wall)
        } else {
            Vec::new()
        },
    })
}

/// Where `matrices` takes its points from.
enum GridSpec {
    /// A grid file.
    File(String),
    /// `--beta` and `--theta` specs (values, lists or ranges).
    Ranges(String, String),
}

fn matrices_cmd(
    spec: &GridSpec,
    base: &crate::record::Point,
    model_spec: &str,
    formulation_id: &str,
    format: MatricesFormat,
    strict: bool,
) -> crate::Result<Outcome> {
    let f = formulation::by_id(formulation_id)?;
    let model = coefficients::load(model_spec)?;
    let (points, single) = match spec {
        GridSpec::File(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| crate::Error::Invalid(format!("grid file {path}: {e}")))?;
            (crate::record::read_grid(&text, path, base)?, false)
        }
        GridSpec::Ranges(b, t) => {
            let betas = crate::wind::parse_values(b, "--beta")?;
            let thetas = crate::wind::parse_values(t, "--theta")?;
            let single = betas.len() == 1
                && thetas.len() == 1
                && !b.contains([':', ','])
                && !t.contains([':', ',']);
            let pts = betas
                .iter()
                .flat_map(|&beta_deg| {
                    thetas.iter().map(move |&theta_deg| crate::record::Point {
                        beta_deg,
                        theta_deg,
                        ..*base
                    })
                })
                .collect();
            (pts, single)
        }
    };
    let mut records = Vec::with_capacity(points.len());
    for (i, (p, r)) in points
        .iter()
        .zip(crate::record::grid(f, model.as_ref(), &points))
        .enumerate()
    {
        let rec = r.map_err(|e| {
            if single {
                e
            } else {
                crate::Error::Invalid(crate::record::at_point(i, p, &e))
            }
        })?;
        records.push(rec);
    }
    let cover = coefficients::Coverage::new(
        model.as_ref(),
        records
            .iter()
            .map(|r| ((r.beta_deg, r.theta_deg), r.in_data_domain)),
    );
    cover.check_strict(strict)?;
    let text = match format {
        MatricesFormat::Csv => crate::record::to_csv(&records)?,
        MatricesFormat::Json => {
            let v = if single {
                serde_json::to_value(&records[0])
            } else {
                serde_json::to_value(&records)
            }
            .map_err(|e| crate::Error::Invalid(format!("matrices record: {e}")))?;
            format!("{v:#}\n")
        }
    };
    Ok(Outcome::ok(text).warn(cover.warning("points")))
}

fn formulations_cmd() -> String {
    let mut out = String::new();
    for f in formulation::ALL {
        let i = f.info();
        out.push_str(&format!(
            "{}\n  {}\n  source: {}\n  native system: {}; coefficients: {}; self-excited forces: {}\n  domain: {}\n  exact reference: {}\n",
            i.id,
            i.title,
            i.citation,
            i.native_system,
            i.coefficients.describe(),
            match i.self_excited {
                formulation::SelfExcited::Modelled => "modelled".to_string(),
                formulation::SelfExcited::Neglected(why) => format!("neglected ({why})"),
            },
            i.domain,
            i.reference
        ));
    }
    out
}

fn book_pages_cmd(out: &std::path::Path) -> crate::Result<Outcome> {
    let pages = book_pages()?;
    std::fs::create_dir_all(out).map_err(|source| crate::Error::Io {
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
    Ok(Outcome::ok(listing))
}

fn fit_cmd(
    data: Option<&str>,
    approach: Approach,
    constraints: Option<Constraints>,
    degree: Option<&str>,
    out: Option<&str>,
    name: Option<String>,
) -> crate::Result<Outcome> {
    let report = crate::windtunnel::model::fit(data, approach, constraints, degree, name)?;
    let mut output = report.summary();
    if let Some(path) = out {
        std::fs::write(path, report.model.to_file_text()).map_err(|source| crate::Error::Io {
            path: path.to_string(),
            source,
        })?;
        output.push_str(&format!("# wrote {path}\n"));
    }
    Ok(Outcome::ok(output))
}

fn flutter_cmd(
    spec: &str,
    formulation_id: &str,
    theta: f64,
    (beta_step, format, convention): (f64, TableFormat, Convention),
    strict: bool,
) -> crate::Result<Outcome> {
    let f = formulation::by_id(formulation_id)?;
    let model = coefficients::load(spec)?;
    let cover = flutter::coverage(f, model.as_ref(), theta, beta_step)?;
    cover.check_strict(strict)?;
    Ok(Outcome::ok(flutter::table(
        f,
        model.as_ref(),
        Section::default(),
        theta,
        beta_step,
        convention,
        format,
    )?)
    .warn(cover.warning("β points")))
}

/// The data of `fit` and `plot-fits`: the given folder or file, else the shipped tables
/// (compiled in, so the commands work from any directory).
fn dataset(data: Option<&str>) -> crate::Result<crate::windtunnel::Dataset> {
    match data {
        Some(path) => crate::windtunnel::Dataset::load(path),
        None => crate::windtunnel::Dataset::embedded(),
    }
}

fn plot_fits_cmd(out: &str, data: Option<&str>) -> crate::Result<Outcome> {
    let ds = dataset(data)?;
    let files = crate::windtunnel::plot::plot_all(&ds, std::path::Path::new(out))?;
    Ok(Outcome::ok(
        files.iter().map(|f| format!("{f}\n")).collect(),
    ))
}

/// The generated book pages `(file name, text)` at the default audit sample set.
pub fn book_pages() -> crate::Result<Vec<(&'static str, String)>> {
    let seed = audit::sample::DEFAULT_SEED;
    let set = SampleSet::new(seed, audit::sample::DEFAULT_POINTS)?;
    let results = audit::run_all(&set);
    let reference = formulation::default_formulation();
    let approaches = crate::approaches::page_grid(&default_compared(), reference)?;
    let mut pages = vec![
        ("audit.md", report::markdown(&results, seed)),
        ("errata.md", audit::register::errata_markdown(&results)?),
        ("coverage.md", audit::register::coverage_markdown(&results)?),
        ("formulations.md", report::formulations_markdown(&results)),
        (
            "nonlinearity-thresholds.md",
            nonlinearity_thresholds_page()?,
        ),
        (
            "approaches.md",
            crate::approaches::page(&approaches, reference),
        ),
        (
            "approaches-errors.svg",
            crate::approaches::page_figure(&approaches, reference)?,
        ),
        ("zhu-comparison-tables.md", crate::compare::page()?),
    ];
    for f in formulation::ALL {
        pages.extend(f.book_pages()?);
    }
    Ok(pages)
}

/// The generated page of the 5 % threshold intensities (`derivations/nonlinearity.md`).
pub fn nonlinearity_thresholds_page() -> crate::Result<String> {
    let model = coefficients::load("bjornafjord-constrained")?;
    let table = crate::nonlinearity::map::threshold_table(
        model.as_ref(),
        &crate::nonlinearity::map::Grid::threshold_default(),
    )?;
    Ok(format!(
        "# Nonlinearity: threshold intensities\n\n<!-- written by `skewwind book-pages`; do not edit -->\n\n<!-- ANCHOR: table -->\n{table}<!-- ANCHOR_END: table -->\n"
    ))
}
