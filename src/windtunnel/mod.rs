//! The Bjørnafjord section-model tests (Costa 2023, Ch. 5): data, angles, fits.
//!
//! * this module — loading Tables 13–19 from `data/windtunnel/*.csv` with errors that name
//!   the file, the line and the column;
//! * [`angles`] — eqs (202)–(205) and (210): the rig's (β_rx0, rx) → (β, θ), θ_yz, U_yz;
//! * [`fit`] — free and equality-constrained least squares of eq. (214) polynomials
//!   (Table 20), and the univariate β = 0 fits of the 2D and cosine-rule approaches;
//! * [`crate::coefficients::symmetry`] — eq. (213), the extension from β ∈ \[0°, 90°\] to
//!   \]−180°, 180°\] (it lives with the coefficient models, which read it);
//! * [`model`] — the fitted models ([`crate::coefficients::fitted::FittedModel`]: bivariate, 2D, cosine rule)
//!   as [`crate::coefficients::CoefficientModel`]s, and their JSON files (schema v2);
//! * [`compare`] — our constrained fit against the thesis author's optimiser;
//! * [`plot`] — SVG figures of the fits over the data.
//!
//! The maths and every choice that is ours: `derivations/windtunnel-fits.md`.

pub mod angles;
pub mod checks;
pub mod compare;
pub mod fit;
pub mod model;
pub mod plot;
pub mod tables;

use crate::coefficients::domain::{Chart, Domain};
use crate::coefficients::{Approach, COMPONENTS};
use crate::error::{Error, Result};
use std::collections::BTreeMap;
use std::path::Path;

/// The angle table and the six coefficient tables: (file name, thesis table number).
pub const TABLE_FILES: [(&str, u32); 7] = [
    ("table13_angles.csv", 13),
    ("table14_cx.csv", 14),
    ("table15_cy.csv", 15),
    ("table16_cz.csv", 16),
    ("table17_crx.csv", 17),
    ("table18_cry.csv", 18),
    ("table19_crz.csv", 19),
];

/// One test of the rig, from Table 13.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TestAngles {
    /// Test number (the transcriber's numbering, see `data/windtunnel/README.md`).
    pub test: u32,
    /// Initial yaw of the rig β_{rx=0} (deg).
    pub beta_rx0_deg: f64,
    /// Rotation of the girder about its x axis rx (deg).
    pub rx_deg: f64,
    /// β as printed in Table 13 (deg) (2 decimals).
    pub beta_printed_deg: f64,
    /// θ as printed in Table 13 (deg) (2 decimals).
    pub theta_printed_deg: f64,
}

impl TestAngles {
    /// β and θ (rad) by eqs (202)–(203) from the rig angles (not the rounded print).
    pub fn beta_theta(&self) -> (f64, f64) {
        angles::beta_theta_from_rig(self.beta_rx0_deg.to_radians(), self.rx_deg.to_radians())
    }
}

/// One measured coefficient value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measured {
    /// The value as printed.
    pub value: f64,
    /// The printed cell carries `*` (forced to 0 by symmetry at β = 0).
    pub forced_zero: bool,
}

/// Measured coefficients at a set of (β, θ) points: the thesis' rig layout (Tables 13–19
/// joined on the test number, in the order of Table 13's rows) or a plain point file
/// ([`parse_points`]).
#[derive(Clone, Debug)]
pub struct Dataset {
    /// Where it came from, as a reader can find it: the folder or file given, or
    /// [`SHIPPED`] for the tables compiled into the binary.
    pub source: String,
    /// The rig layout's Table 13; `None` for a point file.
    pub rig: Option<Vec<TestAngles>>,
    /// (β, θ) (rad) of every point: eqs (202)–(203) of the rig angles, or the file's angles.
    pub points: Vec<(f64, f64)>,
    /// The 1-based line of every point in its file (the rig layout: in Table 13's file).
    pub lines: Vec<usize>,
    /// `values[k][n]` is component `k` (Cx … Crz) at `points[n]`.
    pub values: [Vec<Measured>; 6],
}

/// The name of the shipped wind-tunnel tables (`data/windtunnel/`, compiled in).
pub const SHIPPED: &str = "data/windtunnel (shipped: Costa 2023, Tables 13-19)";
/// The name of the shipped unrounded data (`data/author-fit/`, compiled in).
pub const SHIPPED_UNROUNDED: &str =
    "data/author-fit/experimental_data_unrounded.csv (shipped: the thesis author's unrounded Tables 13-19)";

impl Dataset {
    /// β and θ (rad) of every point.
    pub fn angles(&self) -> Vec<(f64, f64)> {
        self.points.clone()
    }

    /// The rig's tests (Table 13); empty for a point file.
    pub fn tests(&self) -> &[TestAngles] {
        self.rig.as_deref().unwrap_or(&[])
    }

    /// The values of component `k` (0 = Cx … 5 = Crz).
    pub fn component(&self, k: usize) -> Vec<f64> {
        self.values[k].iter().map(|m| m.value).collect()
    }

    /// Indices of the points at β = 0 (the rig: β_rx0 = 0), the only data of the 2D and
    /// cosine fits.
    pub fn beta_zero(&self) -> Vec<usize> {
        match &self.rig {
            Some(tests) => (0..tests.len())
                .filter(|&n| tests[n].beta_rx0_deg == 0.0)
                .collect(),
            None => (0..self.points.len())
                .filter(|&n| self.points[n].0 == 0.0)
                .collect(),
        }
    }

    /// The data domain of a fit by `approach` ([`Domain::from_points`]): every point for a
    /// bivariate fit, the points at β = 0 for the 2D and cosine approaches, in the
    /// approach's chart. Empty or degenerate data are an error naming the data.
    pub fn domain(&self, approach: Approach) -> Result<Domain> {
        let pts: Vec<(f64, f64)> = match approach {
            Approach::Bivariate => self.points.clone(),
            _ => self.beta_zero().iter().map(|&n| self.points[n]).collect(),
        };
        Domain::from_points(Chart::of(approach), &pts, true).map_err(|m| {
            data_err(
                &self.source,
                None,
                None,
                format!("{m} ({} points used)", pts.len()),
            )
        })
    }

    /// Read a data set: a folder in the rig layout (`table13_angles.csv` …
    /// `table19_crz.csv`) or a plain point file ([`parse_points`]).
    pub fn load(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        if path.is_dir() {
            return Self::load_rig(path);
        }
        let shown = path.display().to_string();
        if !path.exists() {
            return Err(data_err(
                &shown,
                None,
                None,
                format!(
                    "not found: give a folder in the rig layout ({} … {}) or a point file \
                     (a CSV with the header {})",
                    TABLE_FILES[0].0,
                    TABLE_FILES[6].0,
                    POINT_COLUMNS.join(",")
                ),
            ));
        }
        let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
            path: shown.clone(),
            source,
        })?;
        Self::from_points(&text, &shown)
    }

    /// Read the rig layout `dir/table13_angles.csv` … `dir/table19_crz.csv`.
    pub fn load_rig(dir: impl AsRef<Path>) -> Result<Self> {
        let dir = dir.as_ref();
        let read = |name: &str| -> Result<(String, String)> {
            let path = dir.join(name);
            let shown = path.display().to_string();
            let text = std::fs::read_to_string(&path).map_err(|source| Error::Io {
                path: shown.clone(),
                source,
            })?;
            Ok((shown, text))
        };
        let mut texts = Vec::new();
        for (file, _) in TABLE_FILES {
            texts.push(read(file)?);
        }
        Self::from_rig_texts(&texts, &dir.display().to_string())
    }

    /// The rig layout from the seven files' (name, text), Table 13 first.
    fn from_rig_texts(texts: &[(String, String)], source: &str) -> Result<Self> {
        let (p13, t13) = &texts[0];
        let (tests, lines) = parse_angles_with_lines(t13, p13)?;
        let mut values: [Vec<Measured>; 6] = Default::default();
        for k in 0..6 {
            let (p, t) = &texts[k + 1];
            values[k] = parse_coefficient(t, p, &tests)?;
        }
        Ok(Self {
            source: source.to_string(),
            points: tests.iter().map(TestAngles::beta_theta).collect(),
            rig: Some(tests),
            lines,
            values,
        })
    }

    /// A plain point file's data set ([`parse_points`]); `path` names it.
    pub fn from_points(text: &str, path: &str) -> Result<Self> {
        let (points, lines, values) = parse_points(text, path)?;
        Ok(Self {
            source: path.to_string(),
            rig: None,
            points,
            lines,
            values,
        })
    }

    /// The data shipped in `data/windtunnel/`, embedded at compile time (so `fit` and
    /// `plot-fits` work from any directory).
    pub fn embedded() -> Result<Self> {
        const T: [&str; 7] = [
            include_str!("../../data/windtunnel/table13_angles.csv"),
            include_str!("../../data/windtunnel/table14_cx.csv"),
            include_str!("../../data/windtunnel/table15_cy.csv"),
            include_str!("../../data/windtunnel/table16_cz.csv"),
            include_str!("../../data/windtunnel/table17_crx.csv"),
            include_str!("../../data/windtunnel/table18_cry.csv"),
            include_str!("../../data/windtunnel/table19_crz.csv"),
        ];
        let texts: Vec<(String, String)> = (0..7)
            .map(|k| {
                (
                    format!("data/windtunnel/{}", TABLE_FILES[k].0),
                    T[k].to_string(),
                )
            })
            .collect();
        Self::from_rig_texts(&texts, SHIPPED)
    }

    /// The thesis author's unrounded data (`data/author-fit/experimental_data_unrounded.csv`,
    /// the same 30 tests, embedded at compile time), as a point file.
    pub fn embedded_unrounded() -> Result<Self> {
        let mut d = Self::from_points(
            include_str!("../../data/author-fit/experimental_data_unrounded.csv"),
            "data/author-fit/experimental_data_unrounded.csv",
        )?;
        d.source = SHIPPED_UNROUNDED.to_string();
        Ok(d)
    }
}

/// A data row: its 1-based line number in the file and its cells by column name.
struct Row<'a> {
    line: usize,
    cells: BTreeMap<&'a str, &'a str>,
}

fn data_err(path: &str, line: Option<usize>, column: Option<&str>, message: String) -> Error {
    Error::DataFile {
        path: path.to_string(),
        line,
        column: column.map(str::to_string),
        message,
    }
}

/// Split a CSV text into rows: `#` lines are comments, the first other line is the header
/// and must contain `required`; every data row must have as many cells as the header.
/// The files are plain (no quoting), so this is a strict hand parser: it can say exactly
/// which line and column is wrong.
fn rows<'a>(text: &'a str, path: &str, required: &[&str]) -> Result<Vec<Row<'a>>> {
    let mut header: Option<(usize, Vec<&str>)> = None;
    let mut out = Vec::new();
    for (n, raw) in text.lines().enumerate() {
        let line = n + 1;
        let l = raw.trim_end_matches('\r');
        if l.trim_start().starts_with('#') {
            continue;
        }
        if l.trim().is_empty() {
            // Blank lines (e.g. a trailing newline) carry nothing.
            continue;
        }
        let cells: Vec<&str> = l.split(',').map(str::trim).collect();
        if l.contains('"') {
            return Err(data_err(
                path,
                Some(line),
                None,
                "quoted cells are not supported in the wind-tunnel tables".into(),
            ));
        }
        match &header {
            None => {
                for name in required {
                    if !cells.contains(name) {
                        return Err(data_err(
                            path,
                            Some(line),
                            Some(name),
                            format!(
                                "missing column in the header (found: {}; expected: {})",
                                cells.join(","),
                                required.join(",")
                            ),
                        ));
                    }
                }
                let mut seen = std::collections::BTreeSet::new();
                for c in &cells {
                    if !seen.insert(*c) {
                        return Err(data_err(
                            path,
                            Some(line),
                            Some(c),
                            "column appears twice in the header".into(),
                        ));
                    }
                }
                header = Some((line, cells));
            }
            Some((_, names)) => {
                if cells.len() != names.len() {
                    let column = names.get(cells.len().min(names.len() - 1)).copied();
                    return Err(data_err(
                        path,
                        Some(line),
                        column,
                        format!(
                            "row has {} cells but the header has {} (truncated or malformed row)",
                            cells.len(),
                            names.len()
                        ),
                    ));
                }
                out.push(Row {
                    line,
                    cells: names.iter().copied().zip(cells).collect(),
                });
            }
        }
    }
    if header.is_none() {
        return Err(data_err(
            path,
            None,
            None,
            "no header line (the file is empty or only comments)".into(),
        ));
    }
    if out.is_empty() {
        return Err(data_err(path, None, None, "no data rows".into()));
    }
    Ok(out)
}

fn num(path: &str, row: &Row, column: &str) -> Result<f64> {
    let s = row.cells[column];
    if s.is_empty() {
        return Err(data_err(
            path,
            Some(row.line),
            Some(column),
            "empty cell: the value is missing".into(),
        ));
    }
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(data_err(
            path,
            Some(row.line),
            Some(column),
            format!("\"{s}\" is not a finite number"),
        )),
    }
}

fn test_no(path: &str, row: &Row) -> Result<u32> {
    let s = row.cells["test"];
    s.parse::<u32>().map_err(|_| {
        data_err(
            path,
            Some(row.line),
            Some("test"),
            format!("\"{s}\" is not a test number (a non-negative integer)"),
        )
    })
}

/// Parse `table13_angles.csv`. The printed `beta_deg`, `theta_deg` must agree with eqs
/// (202)–(203) of the rig angles to half a unit of their last printed digit.
pub fn parse_angles(text: &str, path: &str) -> Result<Vec<TestAngles>> {
    Ok(parse_angles_with_lines(text, path)?.0)
}

/// Half a unit of the last digit of a printed decimal number (`"19.93"` → 0.005).
fn half_unit_of_last_digit(printed: &str) -> f64 {
    let mantissa = printed.split(['e', 'E']).next().unwrap_or(printed);
    let decimals = mantissa.split_once('.').map_or(0, |(_, f)| f.len());
    let exponent: i32 = printed
        .split_once(['e', 'E'])
        .and_then(|(_, e)| e.parse().ok())
        .unwrap_or(0);
    0.5 * 10f64.powi(exponent - decimals as i32)
}

fn parse_angles_with_lines(text: &str, path: &str) -> Result<(Vec<TestAngles>, Vec<usize>)> {
    let cols = ["test", "beta_rx0_deg", "rx_deg", "beta_deg", "theta_deg"];
    let mut seen = BTreeMap::new();
    let mut out = Vec::new();
    let mut lines = Vec::new();
    for row in rows(text, path, &cols)? {
        let t = TestAngles {
            test: test_no(path, &row)?,
            beta_rx0_deg: num(path, &row, "beta_rx0_deg")?,
            rx_deg: num(path, &row, "rx_deg")?,
            beta_printed_deg: num(path, &row, "beta_deg")?,
            theta_printed_deg: num(path, &row, "theta_deg")?,
        };
        for (c, v) in [("beta_rx0_deg", t.beta_rx0_deg), ("rx_deg", t.rx_deg)] {
            if v.abs() >= 90.0 {
                return Err(data_err(
                    path,
                    Some(row.line),
                    Some(c),
                    format!("{v}° is outside ]-90°, 90°[, where eqs (202)-(203) hold"),
                ));
            }
        }
        if let Some(first) = seen.insert(t.test, row.line) {
            return Err(data_err(
                path,
                Some(row.line),
                Some("test"),
                format!("test {} repeats line {first}", t.test),
            ));
        }
        // The printed angles against the rig's: eqs (202)–(203).
        let (b, th) = t.beta_theta();
        for (c, printed, exact, name) in [
            ("beta_deg", t.beta_printed_deg, b.to_degrees(), "β"),
            ("theta_deg", t.theta_printed_deg, th.to_degrees(), "θ"),
        ] {
            let half = half_unit_of_last_digit(row.cells[c]);
            if (printed - exact).abs() > half * (1.0 + 1e-9) {
                return Err(data_err(
                    path,
                    Some(row.line),
                    Some(c),
                    format!(
                        "printed {} disagrees with {name} = {exact:.6}° given by eqs (202)-(203) \
                         from (beta_rx0_deg, rx_deg) = ({}, {}) by more than half a unit of \
                         its last digit ({half})",
                        row.cells[c], t.beta_rx0_deg, t.rx_deg
                    ),
                ));
            }
        }
        out.push(t);
        lines.push(row.line);
    }
    Ok((out, lines))
}

/// Parse one of `table14_cx.csv` … `table19_crz.csv` against the tests of Table 13.
pub fn parse_coefficient(text: &str, path: &str, tests: &[TestAngles]) -> Result<Vec<Measured>> {
    let cols = ["test", "beta_rx0_deg", "rx_deg", "value", "forced_zero"];
    let mut by_test: BTreeMap<u32, Measured> = BTreeMap::new();
    for row in rows(text, path, &cols)? {
        let test = test_no(path, &row)?;
        let Some(angles) = tests.iter().find(|t| t.test == test) else {
            return Err(data_err(
                path,
                Some(row.line),
                Some("test"),
                format!("test {test} is not in Table 13 (table13_angles.csv)"),
            ));
        };
        for (c, v) in [
            ("beta_rx0_deg", angles.beta_rx0_deg),
            ("rx_deg", angles.rx_deg),
        ] {
            let here = num(path, &row, c)?;
            if here != v {
                return Err(data_err(
                    path,
                    Some(row.line),
                    Some(c),
                    format!("{here} disagrees with Table 13's {v} for test {test}"),
                ));
            }
        }
        let value = num(path, &row, "value")?;
        let forced_zero = match row.cells["forced_zero"] {
            "true" => true,
            "false" => false,
            s => {
                return Err(data_err(
                    path,
                    Some(row.line),
                    Some("forced_zero"),
                    format!("\"{s}\" is not true or false"),
                ))
            }
        };
        if forced_zero && value != 0.0 {
            return Err(data_err(
                path,
                Some(row.line),
                Some("value"),
                format!("{value} is marked forced_zero but is not 0"),
            ));
        }
        if by_test
            .insert(test, Measured { value, forced_zero })
            .is_some()
        {
            return Err(data_err(
                path,
                Some(row.line),
                Some("test"),
                format!("test {test} appears twice"),
            ));
        }
    }
    let missing: Vec<String> = tests
        .iter()
        .filter(|t| !by_test.contains_key(&t.test))
        .map(|t| t.test.to_string())
        .collect();
    if !missing.is_empty() {
        return Err(data_err(
            path,
            None,
            Some("test"),
            format!(
                "truncated: no row for test(s) {} of Table 13",
                missing.join(", ")
            ),
        ));
    }
    Ok(tests.iter().map(|t| by_test[&t.test]).collect())
}

/// The component name of coefficient table `k` (0 = Cx).
pub fn component_name(k: usize) -> &'static str {
    COMPONENTS[k]
}

/// The header of a plain point file (any other column, e.g. a test name, is ignored).
pub const POINT_COLUMNS: [&str; 8] = [
    "beta_deg",
    "theta_deg",
    "Cx",
    "Cy",
    "Cz",
    "Crx",
    "Cry",
    "Crz",
];

/// The header of a normal-wind point file in the textbook (and wawi) normalisation
/// ([`from_depth_normalised`]): θ, drag on the deck depth, lift and moment on B, and the
/// two reference lengths (m) of each row.
pub const NORMAL_WIND_COLUMNS: [&str; 6] = ["theta_deg", "C_D", "C_L", "C_M", "D", "B"];

/// The one conversion from the textbook normal-wind coefficients to skewwind's model
/// coefficients. A normal-wind section test gives wind-axis coefficients at the angle of
/// attack θ (the mean wind's inclination, β = 0): drag normalised by the deck depth
/// $`D`$, lift by $`B`$, moment by $`B^2`$, in the Scanlan signs (lift up, moment nose-up:
/// $`C_M = C_{rYv}`$ at β = 0, as in [`crate::formulation::normal::classic_normal_wind`]).
/// They are the Gw coefficients of eq. (4) with the drag renormalised by B, turned into the
/// body axes Ls of eq. (206) by $`T_{LsGw}(0, \theta)`$ (eq. 49 at β = 0):
/// ```math
/// \begin{gathered}
/// C_{Gw} = \Bigl[\tfrac{D}{B}C_D,\ 0,\ C_L,\ 0,\ C_M,\ 0\Bigr]^T,\\
/// C_y = \cos\theta\,\tfrac{D}{B}C_D - \sin\theta\,C_L,\quad
/// C_z = \sin\theta\,\tfrac{D}{B}C_D + \cos\theta\,C_L,\\
/// C_{rx} = -C_M,\quad C_x = C_{ry} = C_{rz} = 0 .
/// \end{gathered}
/// ```
/// The result is normalised by this `b`: run skewwind with `--b` equal to it. Returns
/// [`COMPONENTS`]-ordered values. This is the only place a depth-normalised drag enters
/// skewwind (the `normal` formulation's own H normalisation cancels: eq. 4).
pub fn from_depth_normalised(
    theta: f64,
    (cd, cl, cm): (f64, f64, f64),
    d: f64,
    b: f64,
) -> Result<[f64; 6]> {
    if !(d.is_finite() && d > 0.0 && b.is_finite() && b > 0.0) {
        return Err(Error::Invalid(format!(
            "reference lengths D = {d} m and B = {b} m must be positive"
        )));
    }
    let t = crate::frames::t_ls_gw(0.0, theta);
    let f = t * nalgebra::Vector3::new(cd * d / b, 0.0, cl);
    let m = t * nalgebra::Vector3::new(0.0, cm, 0.0);
    Ok([f[0], f[1], f[2], m[0], m[1], m[2]])
}

/// Two points closer than this in both angles (deg) are the same point.
const SAME_POINT_DEG: f64 = 1e-9;

/// Points of a plain point file: (β, θ) (rad), their lines, and the six components.
pub type PointColumns = (Vec<(f64, f64)>, Vec<usize>, [Vec<Measured>; 6]);

/// Parse a plain point file: `#` comment lines, then a header with at least the columns
/// [`POINT_COLUMNS`] — β and θ in degrees (β ∈ [0°, 90°], the fitting domain before
/// eq. 213; θ ∈ ]−90°, 90°[) and the six coefficients in Ls, normalised as eq. (206) —
/// then one row per point. Other columns are ignored. Every cell must be a finite number
/// and no point may appear twice; the errors name the file, the line and the column.
pub fn parse_points(text: &str, path: &str) -> Result<PointColumns> {
    let header = text
        .lines()
        .map(|l| l.trim())
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .unwrap_or("");
    if header.split(',').any(|c| c.trim() == "C_D") {
        return parse_normal_wind_points(text, path);
    }
    let mut points: Vec<(f64, f64)> = Vec::new();
    let mut lines = Vec::new();
    let mut values: [Vec<Measured>; 6] = Default::default();
    let mut degrees: Vec<(f64, f64)> = Vec::new();
    for row in rows(text, path, &POINT_COLUMNS)? {
        let beta = num(path, &row, "beta_deg")?;
        let theta = num(path, &row, "theta_deg")?;
        if !(0.0..=90.0).contains(&beta) {
            return Err(data_err(
                path,
                Some(row.line),
                Some("beta_deg"),
                format!(
                    "β = {beta}° is outside [0°, 90°], the fitting domain (map other yaw angles \
                     into it by eq. 213 first)"
                ),
            ));
        }
        if theta.abs() >= 90.0 {
            return Err(data_err(
                path,
                Some(row.line),
                Some("theta_deg"),
                format!("θ = {theta}° is outside ]-90°, 90°[ (β is undefined at ±90°)"),
            ));
        }
        if let Some(n) = degrees.iter().position(|&(b, t)| {
            (b - beta).abs() <= SAME_POINT_DEG && (t - theta).abs() <= SAME_POINT_DEG
        }) {
            return Err(data_err(
                path,
                Some(row.line),
                Some("beta_deg, theta_deg"),
                format!(
                    "duplicate point (β, θ) = ({beta}°, {theta}°): line {} has it already",
                    lines[n]
                ),
            ));
        }
        for (k, v) in values.iter_mut().enumerate() {
            v.push(Measured {
                value: num(path, &row, COMPONENTS[k])?,
                forced_zero: false,
            });
        }
        degrees.push((beta, theta));
        points.push((beta.to_radians(), theta.to_radians()));
        lines.push(row.line);
    }
    Ok((points, lines, values))
}

/// Parse a normal-wind point file ([`NORMAL_WIND_COLUMNS`]): `#` comment lines, a header,
/// one row per θ, converted by [`from_depth_normalised`] to Ls points at β = 0 (whose
/// C_x, C_ry, C_rz are zero by symmetry). Every row must give the same B; the errors name
/// the file, the line and the column.
pub fn parse_normal_wind_points(text: &str, path: &str) -> Result<PointColumns> {
    let mut points: Vec<(f64, f64)> = Vec::new();
    let mut lines = Vec::new();
    let mut values: [Vec<Measured>; 6] = Default::default();
    let mut b_first: Option<f64> = None;
    for row in rows(text, path, &NORMAL_WIND_COLUMNS)? {
        let theta = num(path, &row, "theta_deg")?;
        if theta.abs() >= 90.0 {
            return Err(data_err(
                path,
                Some(row.line),
                Some("theta_deg"),
                format!("θ = {theta}° is outside ]-90°, 90°["),
            ));
        }
        if let Some(n) = points
            .iter()
            .position(|&(_, t)| (t.to_degrees() - theta).abs() <= SAME_POINT_DEG)
        {
            return Err(data_err(
                path,
                Some(row.line),
                Some("theta_deg"),
                format!("duplicate θ = {theta}°: line {} has it already", lines[n]),
            ));
        }
        let [cd, cl, cm, d, b] = ["C_D", "C_L", "C_M", "D", "B"].map(|c| num(path, &row, c));
        let (cd, cl, cm, d, b) = (cd?, cl?, cm?, d?, b?);
        if let Some(b0) = b_first {
            if b != b0 {
                return Err(data_err(
                    path,
                    Some(row.line),
                    Some("B"),
                    format!("B = {b} m differs from the first row's {b0} m: one file, one B"),
                ));
            }
        }
        b_first = Some(b);
        let c = from_depth_normalised(theta.to_radians(), (cd, cl, cm), d, b)
            .map_err(|e| data_err(path, Some(row.line), Some("D, B"), e.to_string()))?;
        for (k, v) in values.iter_mut().enumerate() {
            v.push(Measured {
                value: c[k],
                forced_zero: matches!(k, 0 | 4 | 5),
            });
        }
        points.push((0.0, theta.to_radians()));
        lines.push(row.line);
    }
    Ok((points, lines, values))
}
