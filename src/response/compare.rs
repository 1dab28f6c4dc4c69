//! The thesis' comparison sets (Section 5.6, Figs 39–42), our inclination comparison and
//! the table of every supported formulation × variant pair: which runs each set holds, run
//! over the directions, and the ratios the findings checklist
//! (`data/response/thesis_findings.md`) asks for.
//!
//! The thesis' sets are data, not code: `data/response/figure_sets.csv` lists each run
//! (formulation id, coefficient model, dropped coefficients, self-excited variant, pontoon
//! damping, inclination) and `data/response/figure_ratios.csv` the ratios to report. A
//! formulation id is resolved through [`formulation::by_id`]; a run this build cannot make
//! (a formulation not in [`formulation::ALL`], an unsupported pair, a model the formulation
//! refuses) is reported with the reason, never silently dropped. The inclination and pair
//! sets are built from [`formulation::ALL`] and [`super::supported_variants`].

use super::{Aero, DirectionResult, HydroDamping, ResponseProblem, RunConfig, Variant};
use crate::coefficients::{self, c_ls, CoefficientModel, DynModel};
use crate::error::{Error, Result};
use crate::formulation::{self, DynFormulation, Section};
use crate::scalar::{c, Real};
use nalgebra::Vector6;
use std::sync::Arc;

/// The runs of the thesis' figure sets (`set,label,formulation,coefficients,drop,
/// self_excited,hydro_pct,inclination_deg,thesis`).
pub const FIGURE_SETS: &str = include_str!("../../data/response/figure_sets.csv");
/// The ratios reported per figure set (`set,numerator,denominator,findings,what`).
pub const FIGURE_RATIOS: &str = include_str!("../../data/response/figure_ratios.csv");

/// The coefficient model of the inclination and pair sets (the thesis' default).
pub const DEFAULT_COEFFICIENTS: &str = "bjornafjord-constrained";

/// A coefficient model with some Ls components (and their derivatives) set to zero
/// (Fig. 41: without C_x, C_ry, C_rz).
#[derive(Debug)]
pub struct WithoutComponents {
    base: Arc<dyn DynModel>,
    keep: [bool; 6],
}

impl WithoutComponents {
    /// `base` with the components whose `keep` entry is false set to zero.
    pub fn new(base: Arc<dyn DynModel>, keep: [bool; 6]) -> Self {
        Self { base, keep }
    }
}

impl CoefficientModel for WithoutComponents {
    fn name(&self) -> String {
        let dropped: Vec<&str> = (0..6)
            .filter(|&i| !self.keep[i])
            .map(|i| coefficients::COMPONENTS[i])
            .collect();
        format!("{} without {}", self.base.model_name(), dropped.join(", "))
    }
    fn c_ls<D: Real>(&self, beta: D, theta: D) -> Result<Vector6<D>> {
        let v = c_ls(self.base.as_ref(), beta, theta)?;
        Ok(Vector6::from_fn(|i, _| {
            if self.keep[i] {
                v[i]
            } else {
                c::<D>(0.0)
            }
        }))
    }
    fn approach(&self) -> coefficients::Approach {
        self.base.model_approach()
    }
}

/// One run of a comparison set, as listed (before resolution).
#[derive(Clone, Debug, PartialEq)]
pub struct CaseSpec {
    /// Label in tables and plots (unique in its set).
    pub label: String,
    /// Formulation id.
    pub formulation: String,
    /// Coefficient model (built-in name or file).
    pub coefficients: String,
    /// Ls components set to zero (`Cx`, `Cry`, …).
    pub drop: Vec<String>,
    /// Self-excited variant.
    pub variant: String,
    /// Pontoon potential damping ζ_h (%).
    pub hydro_pct: f64,
    /// θ_G (deg).
    pub inclination: f64,
    /// What the thesis calls it (empty for ours).
    pub thesis: String,
}

/// A ratio to report: max σ of `numerator` over max σ of `denominator`, per direction.
#[derive(Clone, Debug, PartialEq)]
pub struct RatioSpec {
    /// Label of the numerator case.
    pub numerator: String,
    /// Label of the denominator case.
    pub denominator: String,
    /// Rows of the findings checklist it answers (`G1 G3`, …).
    pub findings: String,
    /// What the thesis says, in short.
    pub what: String,
}

/// One run of a comparison set, resolved.
#[derive(Clone)]
pub struct Case {
    /// Label in tables and plots.
    pub label: String,
    /// Buffeting formulation.
    pub formulation: &'static dyn DynFormulation,
    /// Coefficients.
    pub model: Arc<dyn DynModel>,
    /// Self-excited variant.
    pub variant: Variant,
    /// Pontoon potential damping ratio ζ_h (a ratio).
    pub hydro: f64,
    /// θ_G (deg).
    pub inclination: f64,
}

/// The comparison sets.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Set {
    /// Fig. 39: 2D, 2D + 1D and 3D with the same constrained fit, 6dof.
    Fig39,
    /// Fig. 40: the four fits with the 3D formulation, plus the cosine formulation.
    Fig40,
    /// Fig. 41: with and without C_x, C_ry, C_rz.
    Fig41,
    /// Fig. 42: the self-excited variants at pontoon damping 0, 1, 2, 5 % (and 0.5 % for
    /// `none` and `6dof`).
    Fig42,
    /// Ours: every formulation, without self-excited forces and with its own, at
    /// θ_G = 0 and 3°; the default formulation also with each 3-DOF variant it supports.
    Inclination,
    /// Every supported formulation × variant pair.
    Pairs,
}

impl Set {
    /// Lower-case name.
    pub fn name(&self) -> &'static str {
        match self {
            Set::Fig39 => "fig39",
            Set::Fig40 => "fig40",
            Set::Fig41 => "fig41",
            Set::Fig42 => "fig42",
            Set::Inclination => "inclination",
            Set::Pairs => "pairs",
        }
    }
}

fn data_err(path: &str, line: usize, column: &str, message: String) -> Error {
    Error::DataFile {
        path: path.into(),
        line: Some(line),
        column: Some(column.into()),
        message,
    }
}

/// Parse `figure_sets.csv`-formatted text: the rows of set `set`.
pub fn parse_sets(text: &str, path: &str, set: &str) -> Result<Vec<CaseSpec>> {
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let mut out = Vec::new();
    for (i, rec) in rdr.records().enumerate() {
        let line = i + 2;
        let rec = rec.map_err(|e| data_err(path, line, "-", e.to_string()))?;
        let get = |k: usize, name: &str| -> Result<String> {
            rec.get(k)
                .map(str::to_string)
                .ok_or_else(|| data_err(path, line, name, "missing value".into()))
        };
        if get(0, "set")? != set {
            continue;
        }
        let num = |k: usize, name: &str| -> Result<f64> {
            let s = get(k, name)?;
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    data_err(path, line, name, format!("\"{s}\" is not a finite number"))
                })
        };
        out.push(CaseSpec {
            label: get(1, "label")?,
            formulation: get(2, "formulation")?,
            coefficients: get(3, "coefficients")?,
            drop: get(4, "drop")?
                .split_whitespace()
                .map(str::to_string)
                .collect(),
            variant: get(5, "self_excited")?,
            hydro_pct: num(6, "hydro_pct")?,
            inclination: num(7, "inclination_deg")?,
            thesis: rec.get(8).unwrap_or("").to_string(),
        });
    }
    Ok(out)
}

/// Parse `figure_ratios.csv`-formatted text: the ratios of set `set`.
pub fn parse_ratios(text: &str, path: &str, set: &str) -> Result<Vec<RatioSpec>> {
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let mut out = Vec::new();
    for (i, rec) in rdr.records().enumerate() {
        let line = i + 2;
        let rec = rec.map_err(|e| data_err(path, line, "-", e.to_string()))?;
        if rec.get(0) != Some(set) {
            continue;
        }
        let get = |k: usize, name: &str| -> Result<String> {
            rec.get(k)
                .map(str::to_string)
                .ok_or_else(|| data_err(path, line, name, "missing value".into()))
        };
        out.push(RatioSpec {
            numerator: get(1, "numerator")?,
            denominator: get(2, "denominator")?,
            findings: rec.get(3).unwrap_or("").to_string(),
            what: rec.get(4).unwrap_or("").to_string(),
        });
    }
    Ok(out)
}

/// The runs and ratios of a set, as listed.
pub fn specs(set: Set) -> Result<(Vec<CaseSpec>, Vec<RatioSpec>)> {
    let spec = |label: String, f: &str, v: &str, incl: f64| CaseSpec {
        label,
        formulation: f.to_string(),
        coefficients: DEFAULT_COEFFICIENTS.into(),
        drop: Vec::new(),
        variant: v.to_string(),
        hydro_pct: 0.0,
        inclination: incl,
        thesis: String::new(),
    };
    match set {
        Set::Fig39 | Set::Fig40 | Set::Fig41 | Set::Fig42 => {
            let path = "data/response/figure_sets.csv";
            let cases = parse_sets(FIGURE_SETS, path, set.name())?;
            let ratios =
                parse_ratios(FIGURE_RATIOS, "data/response/figure_ratios.csv", set.name())?;
            for r in &ratios {
                for l in [&r.numerator, &r.denominator] {
                    if !cases.iter().any(|c| &c.label == l) {
                        return Err(Error::Invalid(format!(
                            "{path}: ratio names case \"{l}\", not a case of {}",
                            set.name()
                        )));
                    }
                }
            }
            Ok((cases, ratios))
        }
        Set::Inclination => {
            let mut cases = Vec::new();
            let mut ratios = Vec::new();
            for f in formulation::ALL {
                let id = f.info().id;
                let default = id == formulation::DEFAULT_ID;
                // none and 6dof for every formulation; for the default one also every
                // 3-DOF variant it supports: their printed derivatives are where the
                // formulations differ at theta != 0 (6dof is each formulation's own AD
                // linearisation, the same for formulations sharing a non-linear model)
                let vs: Vec<String> = super::supported_variants(*f)
                    .iter()
                    .map(|v| v.label())
                    .filter(|l| l == "none" || l == "6dof" || (default && l.starts_with("3dof-")))
                    .collect();
                for v in &vs {
                    let l0 = format!("{id} {v} theta 0");
                    let l3 = format!("{id} {v} theta 3");
                    cases.push(spec(l0.clone(), id, v, 0.0));
                    cases.push(spec(l3.clone(), id, v, 3.0));
                    ratios.push(RatioSpec {
                        numerator: l3,
                        denominator: l0,
                        findings: String::new(),
                        what: format!("{id}, {v}: inclined 3 deg against horizontal"),
                    });
                }
                // the 3-DOF variants against the formulation's own, at each inclination
                let own = Variant::Scanlan3(*f).label();
                if default && vs.contains(&own) {
                    for v in vs.iter().filter(|v| v.starts_with("3dof-") && **v != own) {
                        for t in [0, 3] {
                            ratios.push(RatioSpec {
                                numerator: format!("{id} {v} theta {t}"),
                                denominator: format!("{id} {own} theta {t}"),
                                findings: String::new(),
                                what: format!("{id}: {v} against {own} at theta_G = {t} deg"),
                            });
                        }
                    }
                }
            }
            Ok((cases, ratios))
        }
        Set::Pairs => {
            let mut cases = Vec::new();
            let mut ratios = Vec::new();
            for f in formulation::ALL {
                let id = f.info().id;
                for v in super::supported_variants(*f) {
                    let v = v.label();
                    cases.push(spec(format!("{id} {v}"), id, &v, 0.0));
                    if id != formulation::DEFAULT_ID {
                        ratios.push(RatioSpec {
                            numerator: format!("{id} {v}"),
                            denominator: format!("{} {v}", formulation::DEFAULT_ID),
                            findings: String::new(),
                            what: format!("{id} against the default formulation, both {v}"),
                        });
                    }
                }
            }
            let labels: Vec<String> = cases.iter().map(|c| c.label.clone()).collect();
            ratios.retain(|r| labels.contains(&r.denominator));
            Ok((cases, ratios))
        }
    }
}

/// Resolve one listed run: its formulation, model and variant, and the pair check.
pub fn resolve(s: &CaseSpec) -> Result<Case> {
    let f = formulation::by_id(&s.formulation)?;
    let v = Variant::parse(&s.variant)?;
    v.check_pair(f)?;
    let mut model = coefficients::load(&s.coefficients)?;
    if !s.drop.is_empty() {
        let mut keep = [true; 6];
        for d in &s.drop {
            let i = coefficients::COMPONENTS
                .iter()
                .position(|c| c == d)
                .ok_or_else(|| {
                    Error::Invalid(format!(
                        "unknown coefficient component \"{d}\" (valid: {})",
                        coefficients::COMPONENTS.join(", ")
                    ))
                })?;
            keep[i] = false;
        }
        model = Arc::new(WithoutComponents::new(model, keep));
    }
    if !(s.hydro_pct.is_finite() && (0.0..100.0).contains(&s.hydro_pct)) {
        return Err(Error::Invalid(format!(
            "pontoon damping {} % must be in [0, 100)",
            s.hydro_pct
        )));
    }
    Ok(Case {
        label: s.label.clone(),
        formulation: f,
        model,
        variant: v,
        hydro: s.hydro_pct / 100.0,
        inclination: s.inclination,
    })
}

/// The runs of a set that this build can make, and a note for each member it cannot.
pub fn cases(set: Set) -> Result<(Vec<Case>, Vec<String>, Vec<RatioSpec>)> {
    let (specs, ratios) = specs(set)?;
    let mut out = Vec::new();
    let mut missing = Vec::new();
    for s in &specs {
        match resolve(s) {
            Ok(c) => out.push(c),
            Err(e) => missing.push(format!("{}: {e}", s.label)),
        }
    }
    Ok((out, missing, ratios))
}

/// Max σ per DOF (and node) of one case at one direction.
#[derive(Clone, Debug)]
pub struct CaseRow {
    /// Cardinal direction (deg).
    pub direction: f64,
    /// Max σ along the girder per DOF, with the node.
    pub max: [(f64, usize); 6],
    /// Elements reading the model outside its data domain (`None`: no domain).
    pub outside: Option<usize>,
    /// The stability guard's finding (`unstable` only under `--allow-unstable`).
    pub stability: super::guard::StabilityMargin,
}

/// Run one case over the directions (parallel over directions; `tick` after each).
pub fn run_case(
    base: &super::BridgeBase,
    hm: &super::hydro::HydroModel,
    case: &Case,
    cfg: &RunConfig,
    directions: &[f64],
    tick: &(dyn Fn() + Sync),
) -> Result<Vec<CaseRow>> {
    use rayon::prelude::*;
    let problem: ResponseProblem =
        base.problem_with_damping(hm, HydroDamping { zeta: case.hydro })?;
    let aero = Aero {
        formulation: case.formulation,
        model: case.model.as_ref(),
        section: Section::default(),
        variant: case.variant,
    };
    let cfg = RunConfig {
        inclination: case.inclination.to_radians(),
        ..cfg.clone()
    };
    directions
        .par_iter()
        .map(|&d| {
            let r: Result<DirectionResult> = super::run_direction(&problem, &aero, &cfg, d);
            tick();
            r.map(|r| CaseRow {
                direction: d,
                max: r.max_sigma(),
                outside: r.elements_outside_data_domain,
                stability: r.stability,
            })
        })
        .collect()
}

/// A ratio over the directions, per DOF: min and max of max σ(num)/max σ(den) − 1, with
/// the directions where they occur.
#[derive(Clone, Debug)]
pub struct RatioRow {
    /// The ratio.
    pub spec: RatioSpec,
    /// Per DOF: (min, direction of min, max, direction of max), as fractions.
    pub range: [(f64, f64, f64, f64); 6],
}

/// The ratios of `specs` from the case rows `series` (label, rows); a ratio whose cases did
/// not run is left out.
pub fn ratios(series: &[(String, Vec<CaseRow>)], specs: &[RatioSpec]) -> Vec<RatioRow> {
    let find = |l: &str| series.iter().find(|(s, _)| s == l).map(|(_, r)| r);
    specs
        .iter()
        .filter_map(|s| {
            let (num, den) = (find(&s.numerator)?, find(&s.denominator)?);
            let range = std::array::from_fn(|d| {
                let mut r = (f64::INFINITY, f64::NAN, f64::NEG_INFINITY, f64::NAN);
                for a in num {
                    if let Some(b) = den.iter().find(|b| b.direction == a.direction) {
                        let x = a.max[d].0 / b.max[d].0 - 1.0;
                        if x < r.0 {
                            r.0 = x;
                            r.1 = a.direction;
                        }
                        if x > r.2 {
                            r.2 = x;
                            r.3 = a.direction;
                        }
                    }
                }
                r
            });
            Some(RatioRow {
                spec: s.clone(),
                range,
            })
        })
        .collect()
}
