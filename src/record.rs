//! The record of one evaluation point: what `skewwind matrices` prints, built once here
//! for every consumer (the CLI, batch grids, the Python package).
//!
//! For a formulation, a mean wind and a coefficient model it holds the coefficients and
//! their derivatives in Ls, the buffeting matrix $`A_{b,Gw}`$, the motion-dependent matrices
//! $`A_{\Delta,Gw}`$, $`A_{\dot\Delta,Gw}`$ and the 18 flutter derivatives — each by AD of the
//! formulation's non-linear force (`…_jacobian`) and as its source prints it
//! (`…_closed_form`). A form the source does not print, or that the formulation does not
//! model, is `null`, and `notes` says why under the same key. What the formulation itself
//! says about the point (e.g. that a rule of its own replaces the source's linearisation
//! there) is in `flags`, by the flag's id. `in_data_domain` says whether the formulation
//! reads the coefficient model inside the model's data domain at this mean wind (`false`:
//! its coefficients are extrapolated there, and a note says where; `null`: the model
//! carries no domain, e.g. a polynomial file).
//!
//! **Labels and units.** Beside each array key `K` the record carries `K_labels` (the row
//! names with their axis system and, for a matrix, the column names with theirs) and
//! `K_units` (SI units per unit girder length, element by element, of the same shape), so
//! a program never has to know that the rows of $`A_{b,Gw}`$ are the Gw forces
//! $`X_u, Y_v, Z_w, r_{Xu}, r_{Yv}, r_{Zw}`$ while `components` names the Ls coefficients. The
//! flutter derivatives' labels say, per derivative, its k-scaling, its Ls slot (eqs 107–108)
//! and its force and motion in the record's sign convention (`flutter_convention`).
//!
//! [`point`] is the one function that turns raw inputs (degrees, U, ρ, B, H, a convention)
//! into a record: the CLI's `matrices`, its `--grid` / range batches ([`grid`]) and the
//! Python package all call it, so their outputs are bit-identical.

use crate::coefficients::{DynModel, COMPONENTS};
use crate::error::{Error, Result};
use crate::formulation::scanlan::{
    from_linearisation, k_power, Convention, FlutterDerivatives, K_SCALING, LAYOUT, NAMES,
};
use crate::formulation::{DynFormulation, Form, SelfExcited};
use crate::frames::{wrap_beta_deg, MeanWind};
use crate::setting::{Section, Setting};
use nalgebra::{Dim, Matrix, RawStorage};
use serde::Serialize;
use std::collections::BTreeMap;

/// A matrix as row-major nested vectors.
pub type Rows = Vec<Vec<f64>>;

/// Row-major nested vectors of a nalgebra matrix.
pub fn rows_of<R: Dim, C: Dim, S: RawStorage<f64, R, C>>(m: &Matrix<f64, R, C, S>) -> Rows {
    (0..m.nrows())
        .map(|r| (0..m.ncols()).map(|c| m[(r, c)]).collect())
        .collect()
}

/// One flutter derivative: by AD and as printed.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DerivativePair {
    /// From the AD Jacobians of the non-linear force.
    pub jacobian: f64,
    /// The source's closed form (`null` where it prints none).
    pub closed_form: Option<f64>,
}

/// The `matrices` record (see the module doc). Field names are the JSON keys.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Matrices {
    /// The formulation's id.
    pub formulation: String,
    /// β (deg), wrapped into ]−180°, 180°].
    pub beta_deg: f64,
    /// θ (deg).
    pub theta_deg: f64,
    /// U (m/s).
    pub U: f64,
    /// ρ (kg/m³).
    pub rho: f64,
    /// B (m).
    pub B: f64,
    /// H (m).
    pub H: f64,
    /// The names of the Ls coefficient components.
    pub components: Vec<&'static str>,
    /// Whether (β, θ) is inside the coefficient model's data domain
    /// ([`crate::coefficients::DynModel::in_domain`]); `None` (JSON `null`) when the model
    /// carries no domain.
    pub in_data_domain: Option<bool>,
    /// $`C_{Ls}`$.
    pub C_Ls: Vec<f64>,
    /// $`\partial C_{Ls}/\partial\beta`$ (per rad).
    pub C_Ls_dbeta: Vec<f64>,
    /// $`\partial C_{Ls}/\partial\theta`$ (per rad).
    pub C_Ls_dtheta: Vec<f64>,
    /// $`A_{b,Gw}`$ by AD (6×3).
    pub A_b_Gw_jacobian: Rows,
    /// $`A_{b,Gw}`$ as printed.
    pub A_b_Gw_closed_form: Option<Rows>,
    /// $`A_{\Delta,Gw}`$ by AD (6×6).
    pub A_delta_Gw_jacobian: Option<Rows>,
    /// $`A_{\Delta,Gw}`$ as printed.
    pub A_delta_Gw_closed_form: Option<Rows>,
    /// $`A_{\dot\Delta,Gw}`$ by AD (6×6).
    pub A_deltadot_Gw_jacobian: Option<Rows>,
    /// $`A_{\dot\Delta,Gw}`$ as printed.
    pub A_deltadot_Gw_closed_form: Option<Rows>,
    /// The 18 flutter derivatives (k-free, in `flutter_convention`).
    pub flutter_derivatives: Option<BTreeMap<&'static str, DerivativePair>>,
    /// What the flutter derivatives are scaled by.
    pub k_scaling: &'static str,
    /// Their sign convention ([`Convention`]).
    pub flutter_convention: &'static str,
    /// Why a `null` entry is null, by key.
    pub notes: BTreeMap<&'static str, String>,
    /// The formulation's notes on this point ([`crate::formulation::Flag`]), by id
    /// (empty when it has none).
    pub flags: BTreeMap<&'static str, String>,
    /// `<key>_labels` for each array key (flattened into the record's JSON).
    #[serde(flatten)]
    pub labels: BTreeMap<String, Labels>,
    /// `<key>_units` for each array key (flattened into the record's JSON).
    #[serde(flatten)]
    pub units: BTreeMap<String, Units>,
}

/// The names along an array key's axes.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Labels {
    /// A vector's or a matrix's rows and columns, each with its axis system.
    Axes {
        /// Row names.
        rows: Vec<&'static str>,
        /// The system the rows are in (e.g. `Gw`, `Ls`).
        rows_system: &'static str,
        /// Column names (absent for a vector).
        #[serde(skip_serializing_if = "Option::is_none")]
        columns: Option<Vec<&'static str>>,
        /// What the columns are (absent for a vector).
        #[serde(skip_serializing_if = "Option::is_none")]
        columns_system: Option<&'static str>,
    },
    /// A description per named entry (the flutter derivatives).
    Named(BTreeMap<&'static str, String>),
}

/// The SI units of an array key's entries, per unit girder length.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Units {
    /// Per vector entry.
    Vector(Vec<&'static str>),
    /// Per matrix entry, row-major.
    Matrix(Vec<Vec<&'static str>>),
    /// Per named entry.
    Named(BTreeMap<&'static str, &'static str>),
}

/// The Gw rows of the forces (eq. 42's order).
pub const GW_ROWS: [&str; 6] = ["Xu", "Yv", "Zw", "rXu", "rYv", "rZw"];
/// The turbulence components, the columns of $`A_{b,Gw}`$.
pub const TURBULENCE: [&str; 3] = ["u", "v", "w"];
/// The displacement columns of $`A_{\Delta,Gw}`$.
pub const DELTA_COLUMNS: [&str; 6] = [
    "Delta_Xu",
    "Delta_Yv",
    "Delta_Zw",
    "Delta_rXu",
    "Delta_rYv",
    "Delta_rZw",
];
/// The velocity columns of $`A_{\dot\Delta,Gw}`$.
pub const DELTADOT_COLUMNS: [&str; 6] = [
    "Deltadot_Xu",
    "Deltadot_Yv",
    "Deltadot_Zw",
    "Deltadot_rXu",
    "Deltadot_rYv",
    "Deltadot_rZw",
];

/// The unit of a load row (a force or a moment per unit length) per unit of a column that
/// is a translation or a rotation, a displacement or (`rate`) a velocity.
fn load_unit(moment_row: bool, rotation_col: bool, rate: bool) -> &'static str {
    match (moment_row, rotation_col, rate) {
        (false, false, false) => "N/m^2",
        (false, true, false) => "N/m/rad",
        (true, false, false) => "N/m",
        (true, true, false) => "N/rad",
        (false, false, true) => "N s/m^2",
        (false, true, true) => "N s/m/rad",
        (true, false, true) => "N s/m",
        (true, true, true) => "N s/rad",
    }
}

fn unit_matrix(rows: usize, cols: usize, f: impl Fn(usize, usize) -> &'static str) -> Units {
    Units::Matrix(
        (0..rows)
            .map(|r| (0..cols).map(|c| f(r, c)).collect())
            .collect(),
    )
}

/// The Ls names of a Scanlan slot's row (load) and column (motion) in a convention.
fn slot_names(conv: Convention, row: usize, col: usize) -> (&'static str, &'static str) {
    let thesis = conv == Convention::Thesis;
    let load = match row {
        1 if thesis => "f_y",
        2 if thesis => "f_z",
        3 if thesis => "m_rx",
        1 => "D",
        2 => "L",
        _ => "M",
    };
    let motion = match col {
        1 if thesis => "Delta_y",
        2 if thesis => "Delta_z",
        3 if thesis => "Delta_rx",
        1 => "p",
        2 => "h",
        _ => "alpha",
    };
    (load, motion)
}

/// The sibling `_labels` and `_units` keys of a record in convention `conv`.
pub fn labels_and_units(conv: Convention) -> (BTreeMap<String, Labels>, BTreeMap<String, Units>) {
    let mut labels = BTreeMap::new();
    let mut units = BTreeMap::new();
    let ls = || Labels::Axes {
        rows: COMPONENTS.to_vec(),
        rows_system: "Ls",
        columns: None,
        columns_system: None,
    };
    for (key, unit) in [
        ("C_Ls", "1"),
        ("C_Ls_dbeta", "1/rad"),
        ("C_Ls_dtheta", "1/rad"),
    ] {
        labels.insert(format!("{key}_labels"), ls());
        units.insert(format!("{key}_units"), Units::Vector(vec![unit; 6]));
    }
    for form in ["jacobian", "closed_form"] {
        labels.insert(
            format!("A_b_Gw_{form}_labels"),
            Labels::Axes {
                rows: GW_ROWS.to_vec(),
                rows_system: "Gw",
                columns: Some(TURBULENCE.to_vec()),
                columns_system: Some("turbulence velocity in Gw (m/s)"),
            },
        );
        units.insert(
            format!("A_b_Gw_{form}_units"),
            unit_matrix(6, 3, |r, _| load_unit(r >= 3, false, true)),
        );
        for (key, cols, rate) in [
            ("A_delta_Gw", DELTA_COLUMNS, false),
            ("A_deltadot_Gw", DELTADOT_COLUMNS, true),
        ] {
            labels.insert(
                format!("{key}_{form}_labels"),
                Labels::Axes {
                    rows: GW_ROWS.to_vec(),
                    rows_system: "Gw",
                    columns: Some(cols.to_vec()),
                    columns_system: Some(if rate {
                        "girder velocity in Gw (m/s, rad/s)"
                    } else {
                        "girder displacement in Gw (m, rad)"
                    }),
                },
            );
            units.insert(
                format!("{key}_{form}_units"),
                unit_matrix(6, 6, |r, c| load_unit(r >= 3, c >= 3, rate)),
            );
        }
    }
    let mut fd = BTreeMap::new();
    let mut fu = BTreeMap::new();
    for (i, name) in NAMES.iter().enumerate() {
        let sl = LAYOUT[i];
        let (load, motion) = slot_names(conv, sl.row, sl.col);
        let axis = ["x", "y", "z", "rx", "ry", "rz"];
        let k = if k_power(i) == 1 { "k" } else { "k^2" };
        fd.insert(
            *name,
            format!(
                "{k}*{name}* (k-free: the quasi-static value at k = 1): {load} per {motion}{dot},                  eq {eq} slot (Ls {r}, {c}), scaled by 1/2 rho U{u} B^{bp}, {conv} convention",
                dot = if sl.rate { "-dot" } else { "" },
                eq = if sl.rate { 108 } else { 107 },
                r = axis[sl.row],
                c = axis[sl.col],
                u = if sl.rate { "" } else { "^2" },
                bp = sl.b_power,
            ),
        );
        fu.insert(*name, "1");
    }
    labels.insert("flutter_derivatives_labels".into(), Labels::Named(fd));
    units.insert("flutter_derivatives_units".into(), Units::Named(fu));
    (labels, units)
}

fn note_absent<T>(
    form: Form<T>,
    key: &'static str,
    notes: &mut BTreeMap<&'static str, String>,
) -> Option<T> {
    if let Some(why) = form.reason() {
        notes.insert(key, why.to_string());
    }
    form.printed()
}

/// The raw inputs of one record: the mean wind in degrees, the section and the sign
/// convention of the flutter derivatives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// β (deg).
    pub beta_deg: f64,
    /// θ (deg).
    pub theta_deg: f64,
    /// U (m/s).
    pub u: f64,
    /// ρ (kg/m³).
    pub rho: f64,
    /// B (m).
    pub b: f64,
    /// H (m).
    pub h: f64,
    /// The flutter derivatives' convention.
    pub convention: Convention,
}

impl Point {
    /// A point with the default section ([`Section::default`]) and the thesis convention.
    pub fn new(beta_deg: f64, theta_deg: f64, u: f64) -> Self {
        let d = Section::default();
        Self {
            beta_deg,
            theta_deg,
            u,
            rho: d.rho(),
            b: d.b(),
            h: d.h(),
            convention: Convention::Thesis,
        }
    }
}

/// The record of formulation `f` on coefficient model `model` at point `p`: validates
/// the inputs (θ = ±90°, U ≤ 0, non-finite numbers, the section), and names the point in
/// an error the formulation raises outside its domain. The one entry point for the CLI,
/// [`grid`] and the Python package.
pub fn point(f: &dyn DynFormulation, model: &dyn DynModel, p: &Point) -> Result<Matrices> {
    let at_point = |e: Error| match e {
        Error::OutsideDomain {
            formulation,
            message,
        } => Error::OutsideDomain {
            formulation,
            message: format!(
                "at beta = {} deg, theta = {} deg: {message}",
                p.beta_deg, p.theta_deg
            ),
        },
        e => e,
    };
    let st = Setting {
        wind: MeanWind::from_degrees(p.beta_deg, p.theta_deg, p.u)?,
        section: Section::new(p.rho, p.b, p.h)?,
        model,
    };
    matrices_in(f, &st, p.beta_deg, p.theta_deg, p.convention).map_err(at_point)
}

/// [`point`] at each of `points`, in order, in parallel: one result per point.
pub fn grid(
    f: &dyn DynFormulation,
    model: &dyn DynModel,
    points: &[Point],
) -> Vec<Result<Matrices>> {
    use rayon::prelude::*;
    points.par_iter().map(|p| point(f, model, p)).collect()
}

/// [`matrices_in`] in the thesis convention.
pub fn matrices(
    f: &dyn DynFormulation,
    s: &Setting,
    beta_deg: f64,
    theta_deg: f64,
) -> Result<Matrices> {
    matrices_in(f, s, beta_deg, theta_deg, Convention::Thesis)
}

/// The record of formulation `f` at setting `s`, whose mean wind was given as
/// (`beta_deg`, `theta_deg`) — reported as given (β wrapped into ]−180°, 180°]), so a
/// round trip through radians adds no noise — with the flutter derivatives in `conv`.
pub fn matrices_in(
    f: &dyn DynFormulation,
    s: &Setting,
    beta_deg: f64,
    theta_deg: f64,
    conv: Convention,
) -> Result<Matrices> {
    f.validate(s)?;
    let info = f.info();
    let wind = s.wind;
    let jet = s.model.jet(wind.beta(), wind.theta())?;
    let mut notes = BTreeMap::new();
    let in_data_domain = f.in_data_domain(s)?;
    // No domain (e.g. a polynomial file): `null`, no note — the model stays as it was.
    if let (Some(false), Some(d)) = (in_data_domain, s.model.model_domain()) {
        let at: Vec<String> = f
            .model_points(s)?
            .iter()
            .map(|(b, t)| format!("({:.6}°, {:.6}°)", b.to_degrees(), t.to_degrees()))
            .collect();
        notes.insert(
            "in_data_domain",
            format!(
                "formulation {} reads model {} at (beta, theta) = {}, outside its data \
                     domain ({}): the coefficients are extrapolated there",
                info.id,
                s.model.model_name(),
                at.join(", "),
                d.describe()
            ),
        );
    }
    let a_b = f.a_b_gw_jacobian(s)?;
    let a_b_p = note_absent(f.a_b_gw_printed(s)?, "A_b_Gw_closed_form", &mut notes);
    let (motion, fd) = match info.self_excited {
        SelfExcited::Modelled => {
            let lin = f.linearise(s)?;
            let ad_p = note_absent(
                f.a_delta_gw_printed(s)?,
                "A_delta_Gw_closed_form",
                &mut notes,
            );
            let add_p = note_absent(
                f.a_deltadot_gw_printed(s)?,
                "A_deltadot_Gw_closed_form",
                &mut notes,
            );
            let fj = from_linearisation(&lin, s).in_convention(conv, wind.beta());
            let fc: Option<FlutterDerivatives> = match f.flutter_printed(s)? {
                Form::Printed(d) => Some(d.in_convention(conv, wind.beta())),
                Form::Absent(why) => {
                    notes.insert("flutter_derivatives.closed_form", why.to_string());
                    None
                }
            };
            let map: BTreeMap<&'static str, DerivativePair> = NAMES
                .iter()
                .enumerate()
                .map(|(i, n)| {
                    (
                        *n,
                        DerivativePair {
                            jacobian: fj.0[i],
                            closed_form: fc.map(|c| c.0[i]),
                        },
                    )
                })
                .collect();
            (
                [
                    Some(rows_of(&lin.a_delta)),
                    ad_p.map(|m| rows_of(&m)),
                    Some(rows_of(&lin.a_deltadot)),
                    add_p.map(|m| rows_of(&m)),
                ],
                Some(map),
            )
        }
        SelfExcited::Neglected(why) => {
            for key in [
                "A_delta_Gw_jacobian",
                "A_delta_Gw_closed_form",
                "A_deltadot_Gw_jacobian",
                "A_deltadot_Gw_closed_form",
                "flutter_derivatives",
            ] {
                notes.insert(key, why.to_string());
            }
            ([None, None, None, None], None)
        }
    };
    let [ad_j, ad_p, add_j, add_p] = motion;
    let (labels, units) = labels_and_units(conv);
    let flags = f
        .flags(s)?
        .into_iter()
        .map(|fl| (fl.id, fl.message))
        .collect();
    Ok(Matrices {
        formulation: info.id.to_string(),
        beta_deg: wrap_beta_deg(beta_deg),
        theta_deg,
        U: wind.u(),
        rho: s.section.rho(),
        B: s.section.b(),
        H: s.section.h(),
        components: COMPONENTS.to_vec(),
        in_data_domain,
        C_Ls: jet.c.iter().copied().collect(),
        C_Ls_dbeta: jet.d_beta.iter().copied().collect(),
        C_Ls_dtheta: jet.d_theta.iter().copied().collect(),
        A_b_Gw_jacobian: rows_of(&a_b),
        A_b_Gw_closed_form: a_b_p.map(|m| rows_of(&m)),
        A_delta_Gw_jacobian: ad_j,
        A_delta_Gw_closed_form: ad_p,
        A_deltadot_Gw_jacobian: add_j,
        A_deltadot_Gw_closed_form: add_p,
        flutter_derivatives: fd,
        k_scaling: K_SCALING,
        flutter_convention: conv.label(),
        notes,
        flags,
        labels,
        units,
    })
}

/// The CSV header of [`csv_row`]: the scalars, then every array entry as
/// `key[row]` or `key[row,column]` by its labels, then each flutter derivative's two forms.
pub fn csv_header() -> Vec<String> {
    let mut h: Vec<String> = [
        "formulation",
        "beta_deg",
        "theta_deg",
        "U",
        "rho",
        "B",
        "H",
        "in_data_domain",
        "flutter_convention",
    ]
    .map(String::from)
    .to_vec();
    for key in ["C_Ls", "C_Ls_dbeta", "C_Ls_dtheta"] {
        h.extend(COMPONENTS.iter().map(|c| format!("{key}[{c}]")));
    }
    for (key, cols) in matrix_keys() {
        for r in GW_ROWS {
            h.extend(cols.iter().map(|c| format!("{key}[{r},{c}]")));
        }
    }
    for n in NAMES {
        h.push(format!("{n}_jacobian"));
        h.push(format!("{n}_closed_form"));
    }
    h.push("flags".into());
    h
}

fn matrix_keys() -> [(&'static str, &'static [&'static str]); 6] {
    [
        ("A_b_Gw_jacobian", &TURBULENCE),
        ("A_b_Gw_closed_form", &TURBULENCE),
        ("A_delta_Gw_jacobian", &DELTA_COLUMNS),
        ("A_delta_Gw_closed_form", &DELTA_COLUMNS),
        ("A_deltadot_Gw_jacobian", &DELTADOT_COLUMNS),
        ("A_deltadot_Gw_closed_form", &DELTADOT_COLUMNS),
    ]
}

/// One CSV row of a record, in [`csv_header`]'s order: numbers in Rust's shortest
/// round-trip form (bit-identical to the JSON's), an absent (`null`) entry empty, `flags`
/// their ids joined by `;`. `notes` and the labels are in the JSON only.
pub fn csv_row(m: &Matrices) -> Vec<String> {
    let num = |v: f64| format!("{v:?}");
    let opt = |v: Option<f64>| v.map(num).unwrap_or_default();
    let mut row = vec![
        m.formulation.clone(),
        num(m.beta_deg),
        num(m.theta_deg),
        num(m.U),
        num(m.rho),
        num(m.B),
        num(m.H),
        m.in_data_domain.map(|b| b.to_string()).unwrap_or_default(),
        m.flutter_convention.to_string(),
    ];
    for v in [&m.C_Ls, &m.C_Ls_dbeta, &m.C_Ls_dtheta] {
        row.extend(v.iter().copied().map(num));
    }
    let mats: [(Option<&Rows>, usize); 6] = [
        (Some(&m.A_b_Gw_jacobian), 3),
        (m.A_b_Gw_closed_form.as_ref(), 3),
        (m.A_delta_Gw_jacobian.as_ref(), 6),
        (m.A_delta_Gw_closed_form.as_ref(), 6),
        (m.A_deltadot_Gw_jacobian.as_ref(), 6),
        (m.A_deltadot_Gw_closed_form.as_ref(), 6),
    ];
    for (mat, cols) in mats {
        for r in 0..6 {
            for c in 0..cols {
                row.push(opt(mat.map(|m| m[r][c])));
            }
        }
    }
    for n in NAMES {
        let d = m.flutter_derivatives.as_ref().and_then(|fd| fd.get(n));
        row.push(opt(d.map(|d| d.jacobian)));
        row.push(opt(d.and_then(|d| d.closed_form)));
    }
    row.push(m.flags.keys().copied().collect::<Vec<_>>().join(";"));
    row
}

/// Records as CSV ([`csv_header`], one [`csv_row`] per record).
pub fn to_csv(records: &[Matrices]) -> Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let io = |e: csv::Error| Error::Invalid(format!("writing CSV: {e}"));
    w.write_record(csv_header()).map_err(io)?;
    for m in records {
        w.write_record(csv_row(m)).map_err(io)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| Error::Invalid(format!("writing CSV: {e}")))?;
    String::from_utf8(bytes).map_err(|e| Error::Invalid(format!("writing CSV: {e}")))
}

/// Read a grid file: a CSV with the header `beta_deg,theta_deg` and optionally `U`
/// (other columns are ignored); each row a point on `base` (whose U is used where the
/// file has no `U` column). An error names the file and the row.
pub fn read_grid(text: &str, path: &str, base: &Point) -> Result<Vec<Point>> {
    let bad =
        |row: usize, why: String| Error::Invalid(format!("grid file {path}, row {row}: {why}"));
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let header = rdr
        .headers()
        .map_err(|e| Error::Invalid(format!("grid file {path}: {e}")))?
        .clone();
    let col = |name: &str| header.iter().position(|h| h == name);
    let (Some(ib), Some(it)) = (col("beta_deg"), col("theta_deg")) else {
        return Err(Error::Invalid(format!(
            "grid file {path}: the header must have beta_deg and theta_deg (and optionally U), \
             found {:?}",
            header.iter().collect::<Vec<_>>()
        )));
    };
    let iu = col("U");
    let mut out = Vec::new();
    for (i, rec) in rdr.records().enumerate() {
        let row = i + 2; // 1-based, after the header
        let rec = rec.map_err(|e| bad(row, e.to_string()))?;
        let field = |j: usize, name: &str| -> Result<f64> {
            let s = rec
                .get(j)
                .ok_or_else(|| bad(row, format!("no {name} entry")))?;
            let v: f64 = s
                .parse()
                .map_err(|_| bad(row, format!("{name} = {s:?} is not a number")))?;
            if v.is_finite() {
                Ok(v)
            } else {
                Err(bad(row, format!("{name} = {s} is not finite")))
            }
        };
        out.push(Point {
            beta_deg: field(ib, "beta_deg")?,
            theta_deg: field(it, "theta_deg")?,
            u: match iu {
                Some(j) => field(j, "U")?,
                None => base.u,
            },
            ..*base
        });
    }
    if out.is_empty() {
        return Err(Error::Invalid(format!("grid file {path}: no points")));
    }
    Ok(out)
}
