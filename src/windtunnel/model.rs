//! Fitting the wind-tunnel data: the four fits of the thesis (Costa 2023, Sec. 5.5) and their
//! reports. The fitted models themselves, and their files, are
//! [`crate::coefficients::fitted::FittedModel`].

use super::fit::{fit_polynomial, Constraint, Degree, PolyFit, TABLE20_MAP};
use super::Dataset;
use crate::coefficients::fitted::{Approach, FittedModel, Symmetry, TWO_D_COMPONENTS};
use crate::coefficients::term::Term;
use crate::coefficients::{CoefficientModel, COMPONENTS};
use crate::error::Result;
use serde_json::{json, Value};

/// The four fits of issue 5.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FitKind {
    /// Bivariate, Table 20 constraints.
    Constrained,
    /// Bivariate, no constraints.
    Free,
    /// Univariate at β = 0, eq. (211).
    TwoD,
    /// Univariate at β = 0, eq. (212).
    Cosine,
}

impl FitKind {
    /// All four, in report order.
    pub const ALL: [FitKind; 4] = [
        FitKind::Constrained,
        FitKind::Free,
        FitKind::TwoD,
        FitKind::Cosine,
    ];
    /// The built-in model name.
    pub fn builtin_name(&self) -> &'static str {
        match self {
            FitKind::Constrained => "bjornafjord-constrained",
            FitKind::Free => "bjornafjord-free",
            FitKind::TwoD => "bjornafjord-2d",
            FitKind::Cosine => "bjornafjord-cosine",
        }
    }
    /// Default degrees per component (Cx … Crz). Bivariate: those of the thesis author's
    /// public companion code (the thesis prints them only in figure captions the extraction
    /// lost; the constrained ones are confirmed by `data/author-fit/`; provenance in
    /// `derivations/windtunnel-fits.md`, "Degrees"). 2D / cosine: not recoverable from the
    /// text; ours (2 for y, z, rx — 5 points at β = 0; see the derivation).
    pub fn default_degrees(&self) -> [u32; 6] {
        match self {
            FitKind::Constrained => [3, 4, 4, 4, 4, 4],
            FitKind::Free => [2, 2, 1, 1, 3, 4],
            FitKind::TwoD | FitKind::Cosine => [0, 2, 2, 2, 0, 0],
        }
    }
    /// The approach.
    pub fn approach(&self) -> Approach {
        match self {
            FitKind::Constrained | FitKind::Free => Approach::Bivariate,
            FitKind::TwoD => Approach::TwoD,
            FitKind::Cosine => Approach::Cosine,
        }
    }
}

/// Which constraints a bivariate fit takes (`skewwind fit --constraints`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Constraints {
    /// The thesis' Table 20 (the bivariate default).
    Table20,
    /// None (a free fit; the only choice of the 2D and cosine fits).
    None,
}

impl FitKind {
    /// The fit of an approach with its constraints: Table 20 by default for a bivariate
    /// fit; the univariate 2D and cosine fits take none.
    pub fn select(approach: Approach, constraints: Option<Constraints>) -> Result<FitKind> {
        match (approach, constraints) {
            (Approach::Bivariate, None | Some(Constraints::Table20)) => Ok(FitKind::Constrained),
            (Approach::Bivariate, Some(Constraints::None)) => Ok(FitKind::Free),
            (Approach::TwoD, None | Some(Constraints::None)) => Ok(FitKind::TwoD),
            (Approach::Cosine, None | Some(Constraints::None)) => Ok(FitKind::Cosine),
            (a, Some(Constraints::Table20)) => Err(crate::error::Error::Invalid(format!(
                "--constraints table20: the {} fit is univariate at β = 0 and takes no constraints (none)",
                a.key()
            ))),
        }
    }

    /// Parse `--degree`: one number for every component, three (Cy, Cz, Crx; 2D and
    /// cosine fits) or six (Cx … Crz); `None` gives [`FitKind::default_degrees`].
    pub fn parse_degrees(&self, spec: Option<&str>) -> Result<[u32; 6]> {
        let mut d = self.default_degrees();
        let Some(spec) = spec else { return Ok(d) };
        let vals: Vec<u32> = spec
            .split(',')
            .map(|s| {
                s.trim().parse::<u32>().map_err(|_| {
                    crate::error::Error::Invalid(format!(
                        "--degree: \"{s}\" is not a non-negative integer"
                    ))
                })
            })
            .collect::<Result<_>>()?;
        let one_d = self.approach() != Approach::Bivariate;
        match vals.len() {
            1 if one_d => {
                for k in TWO_D_COMPONENTS {
                    d[k] = vals[0];
                }
            }
            1 => d = [vals[0]; 6],
            3 if one_d => {
                for (n, k) in TWO_D_COMPONENTS.iter().enumerate() {
                    d[*k] = vals[n];
                }
            }
            6 => d = [vals[0], vals[1], vals[2], vals[3], vals[4], vals[5]],
            n => {
                return Err(crate::error::Error::Invalid(format!(
                    "--degree takes 1 or 6 numbers{} (got {n})",
                    if one_d { ", or 3 for Cy, Cz, Crx" } else { "" }
                )))
            }
        }
        Ok(d)
    }
}

/// A fit of one dataset: the model, the per-component fits and R² of the model on every
/// data point (for the 2D and cosine fits: all 30 points, as the thesis' Figs 29, 31).
#[derive(Clone, Debug)]
pub struct FitReport {
    /// The kind.
    pub kind: FitKind,
    /// The model.
    pub model: FittedModel,
    /// The polynomial fits (bivariate: 6; 2D / cosine: Cy, Cz, Crx at β = 0).
    pub fits: Vec<PolyFit>,
    /// R² of the model against all data, per component.
    pub r2: [f64; 6],
}

impl FitReport {
    /// A human-readable summary: per component the degree, the constraints, the rank of
    /// the constraint rows and R².
    pub fn summary(&self) -> String {
        let source = self
            .model
            .fit_info()
            .and_then(|f| f.get("source"))
            .and_then(Value::as_str)
            .unwrap_or("?");
        let domain = self
            .model
            .domain()
            .map_or("none".to_string(), |d| d.describe());
        let mut out = format!(
            "# {} ({} approach, eq 213 symmetry), fitted to {source}\n# data domain: {domain}\n# component degree constraints(rows/rank) min|Rkk|/|R00| R2_fitted_points R2_all_points\n",
            self.model.name(),
            self.model.approach().key()
        );
        for (k, name) in COMPONENTS.iter().enumerate() {
            let f = self.fits.iter().find(|f| f.component == *name);
            let (deg, cons, ratio, r2f) = match f {
                Some(f) => (
                    format!("({},{})", f.degree.beta, f.degree.theta),
                    format!(
                        "[{}]({}/{})",
                        f.constraints
                            .iter()
                            .map(|c| c.no.to_string())
                            .collect::<Vec<_>>()
                            .join(","),
                        f.constraint_rows,
                        f.constraint_rank
                    ),
                    format!("{:.2e}", f.design_ratio),
                    format!("{:.6}", f.r2),
                ),
                None => ("-".into(), "-".into(), "-".into(), "-".into()),
            };
            out.push_str(&format!(
                "{:<4} {deg:<6} {cons:<22} {ratio:<9} {r2f:<10} {:.6}\n",
                name, self.r2[k]
            ));
        }
        out
    }
}

/// The name a fit of `data` gets unless one is given: the built-in name for the shipped
/// tables, else the file's (or folder's) stem and the kind, e.g. `mydata-constrained`.
pub fn default_name(data: &Dataset, kind: FitKind) -> String {
    if data.source == super::SHIPPED {
        return kind.builtin_name().to_string();
    }
    let stem = std::path::Path::new(&data.source)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "data".into());
    let suffix = kind.builtin_name().rsplit('-').next().unwrap_or("fit");
    format!("{stem}-{suffix}")
}

/// The fit `skewwind fit` and the Python package's `fit` make: the data at `data` (a
/// folder or a file, [`Dataset::load`]), else the shipped wind-tunnel tables
/// ([`Dataset::embedded`]); the approach with its constraints ([`FitKind::select`]); the
/// degrees as `--degree` spells them ([`FitKind::parse_degrees`], `None`: the defaults);
/// the model renamed to `name` when given. Eqs (202)–(217).
pub fn fit(
    data: Option<&str>,
    approach: Approach,
    constraints: Option<Constraints>,
    degree: Option<&str>,
    name: Option<String>,
) -> Result<FitReport> {
    let kind = FitKind::select(approach, constraints)?;
    let degrees = kind.parse_degrees(degree)?;
    let ds = match data {
        Some(path) => Dataset::load(path)?,
        None => Dataset::embedded()?,
    };
    let mut report = fit_dataset(&ds, kind, degrees)?;
    if let Some(name) = name {
        report.model = report.model.with_name(name);
    }
    Ok(report)
}

/// Fit `kind` to `data` with `degrees` (per component; for 2D / cosine only y, z, rx).
/// The model is named [`default_name`], names its data source, and carries its data
/// domain ([`Dataset::domain`]). A fit that cannot be made is an error naming the data
/// and the component.
pub fn fit_dataset(data: &Dataset, kind: FitKind, degrees: [u32; 6]) -> Result<FitReport> {
    fit_dataset_inner(data, kind, degrees).map_err(|e| match e {
        crate::error::Error::Fit { component, message } => crate::error::Error::DataFile {
            path: data.source.clone(),
            line: None,
            column: Some(component.clone()),
            message: format!("fit of {component}: {message}"),
        },
        other => other,
    })
}

fn fit_dataset_inner(data: &Dataset, kind: FitKind, degrees: [u32; 6]) -> Result<FitReport> {
    // The domain first: data at one yaw, say, are better told so than "under-determined".
    let domain = data.domain(kind.approach())?;
    let pts = data.angles();
    let mut terms: [Vec<Term>; 6] = Default::default();
    let mut fits = Vec::new();
    let approach = kind.approach();
    match approach {
        Approach::Bivariate => {
            for k in 0..6 {
                let cons: &[Constraint] = if kind == FitKind::Constrained {
                    TABLE20_MAP[k]
                } else {
                    &[]
                };
                let f = fit_polynomial(
                    COMPONENTS[k],
                    &pts,
                    &data.component(k),
                    Degree::max(degrees[k]),
                    cons,
                )?;
                terms[k] = f.terms.clone();
                fits.push(f);
            }
        }
        _ => {
            let idx = data.beta_zero();
            let p0: Vec<(f64, f64)> = idx.iter().map(|&n| (0.0, pts[n].1)).collect();
            for k in TWO_D_COMPONENTS {
                let y: Vec<f64> = idx.iter().map(|&n| data.values[k][n].value).collect();
                let deg = Degree {
                    beta: 0,
                    theta: degrees[k],
                };
                let f = fit_polynomial(COMPONENTS[k], &p0, &y, deg, &[])?;
                terms[k] = f.terms.clone();
                fits.push(f);
            }
        }
    }
    let provisional = FittedModel::new(
        kind.builtin_name(),
        approach,
        Symmetry::Eq213,
        terms.clone(),
        None,
    )?;
    let mut r2 = [0.0; 6];
    let mut predicted: [Vec<f64>; 6] = Default::default();
    for &(b, t) in &pts {
        let v = provisional.c_ls(b, t)?;
        for k in 0..6 {
            predicted[k].push(v[k]);
        }
    }
    for k in 0..6 {
        r2[k] = super::fit::r_squared(&data.component(k), &predicted[k]);
    }
    let degree_obj: serde_json::Map<String, Value> = (0..6)
        .filter(|&k| approach == Approach::Bivariate || TWO_D_COMPONENTS.contains(&k))
        .map(|k| (COMPONENTS[k].to_string(), json!(degrees[k])))
        .collect();
    let cons_obj: serde_json::Map<String, Value> = (0..6)
        .map(|k| {
            let v = if kind == FitKind::Constrained {
                json!(TABLE20_MAP[k].iter().map(|c| c.no).collect::<Vec<_>>())
            } else {
                json!([])
            };
            (COMPONENTS[k].to_string(), v)
        })
        .collect();
    let r2_obj: serde_json::Map<String, Value> = (0..6)
        .map(|k| (COMPONENTS[k].to_string(), json!(r2[k])))
        .collect();
    let info = json!({
        "source": data.source,
        "angles": match data.rig {
            Some(_) => "beta, theta [rad] by eqs 202-203 from beta_rx0, rx; fitted on beta* in [0, 90 deg], extended by eq 213",
            None => "beta, theta [rad] from the file's beta_deg, theta_deg; fitted on beta* in [0, 90 deg], extended by eq 213",
        },
        "method": match approach {
            Approach::Bivariate => "eq 214 least squares in b = beta/(pi/2), t = theta/(pi/2); Table 20 equality constraints by the SVD null-space method, the coefficients they fix at their exact values; stored c_ij for radians",
            _ => "univariate least squares in theta at the points beta = 0; stored c_j for radians",
        },
        "degrees": degree_obj,
        "constraints_table20": cons_obj,
        "r2_all_points": r2_obj,
    });
    let model = FittedModel::new(
        default_name(data, kind),
        approach,
        Symmetry::Eq213,
        terms,
        Some(info),
    )?
    .with_domain(domain)?;
    Ok(FitReport {
        kind,
        model,
        fits,
        r2,
    })
}
