//! Frequency-dependent flutter derivatives (issue 15 item 1): where they come from, and
//! their self-excited matrices in an element's Ls (thesis eqs 104–108).
//!
//! A [`DerivativeSource`] gives the 18 derivatives $`P_i^*, H_i^*, A_i^*`$ (unscaled, the
//! [`NAMES`] order) at an element's mean-wind yaw $`\beta`$ and reduced frequency
//! $`K = B\omega/U`$, **in the thesis' convention** (Ls components; [`Convention`] converts).
//! For an element with mean speed $`U`$ and motion at circular frequency $`\omega`$ they are laid
//! out by eqs 107–108,
//! ```math
//! A_{\Delta,Ls}[r,c] = \tfrac12\rho U^2K^2B^{n}X^*,\qquad
//! A_{\dot\Delta,Ls}[r,c] = \tfrac12\rho UKB^{n}X^* ,
//! ```
//! ([`ls_matrices`], through [`scanlan_matrices`]), i.e. in each element's Ls with the element's
//! own β (eqs 104–108), exactly where the quasi-steady `3dof-*` variants put theirs.
//!
//! Sources:
//! * [`Table`] — a CSV of measured derivatives against the reduced velocity
//!   $`U/(fB) = 2\pi/K`$ (or $`K`$), optionally per yaw angle, interpolated linearly in both;
//!   out of its range it is an error, never an extrapolation;
//! * [`FlatPlate`] — Theodorsen's flat plate ([`super::theodorsen`]), at every yaw;
//! * [`QuasiSteady`] — fixed k-free derivatives (the quasi-steady ones,
//!   $`X^* = \hat X/K^{n}`$), so the frequency-dependent solver can be checked against the
//!   quasi-steady one.
//!
//! **The file** (`--derivatives FILE`): comma-separated, `#` lines are comments, one optional
//! directive line `# convention: scanlan-wind` (default; or `scanlan`, `thesis`), a header
//! naming `u_red` (or `K`), optionally `beta_deg`, and all of `P1 … P6, H1 … H6, A1 … A6`
//! (any column order). Heave $`h`$ and lift $`L`$ are positive **up**, $`\alpha`$ and $`M`$ nose
//! (windward edge) up, drag and lateral motion along the wind: a table in the textbook
//! convention with $`h`$, $`L`$ positive down changes the sign of
//! $`H_2^*, H_3^*, H_5^*, H_6^*, A_1^*, A_4^*, P_5^*, P_6^*`$. With `beta_deg`, each yaw needs
//! the same reduced velocities; without it the derivatives are used at every element's yaw
//! (wind-relative axes with `scanlan-wind`), which is an approximation the output states.

use super::theodorsen;
use crate::error::{Error, Result};
use crate::formulation::scanlan::{
    k_power, scanlan_matrices, Convention, FlutterDerivatives, NAMES,
};
use crate::setting::Section;
use nalgebra::Matrix6;

/// Where frequency-dependent derivatives come from.
pub trait DerivativeSource: Send + Sync {
    /// A short name for outputs.
    fn name(&self) -> String;
    /// The 18 unscaled derivatives in the thesis convention at yaw `beta` (rad, the element's
    /// Ls β) and reduced frequency `kk` = Bω/U (> 0). Out of the source's range: an error.
    fn at(&self, beta: f64, kk: f64) -> Result<[f64; 18]>;
    /// Whether the derivatives depend on β (a source that does not is evaluated once per
    /// frequency for all elements).
    fn yaw_dependent(&self) -> bool;
    /// The smallest K the source covers (its steady end, used for static divergence); 0 when
    /// it has a K → 0 limit.
    fn k_min(&self) -> f64;
    /// The largest K the source covers (∞ when unbounded).
    fn k_max(&self) -> f64;
    /// The steady stiffness derivatives $`K^2X_i^*`$ ($`i \in \{3,4,6\}`$, the rest 0) at β in the
    /// limit K → [`DerivativeSource::k_min`]: what static divergence sees.
    fn steady(&self, beta: f64) -> Result<[f64; 18]>;
}

/// Eqs 107–108: $`(A_{\Delta,Ls}, A_{\dot\Delta,Ls})`$ of the unscaled derivatives `x`
/// (thesis convention) at reduced frequency `kk`, mean speed `u`.
pub fn ls_matrices(
    x: &[f64; 18],
    kk: f64,
    section: Section,
    u: f64,
) -> Result<(Matrix6<f64>, Matrix6<f64>)> {
    let scaled = FlutterDerivatives(std::array::from_fn(|i| x[i] * kk.powi(k_power(i))));
    scanlan_matrices(&scaled, kk, section, u)
}

fn to_thesis(conv: Convention, beta: f64, x: [f64; 18]) -> [f64; 18] {
    // the sign maps are ±1 and their own inverses
    std::array::from_fn(|i| conv.sign_at(i, beta) * x[i])
}

/// Theodorsen's flat plate (at every yaw, in wind-relative axes).
#[derive(Clone, Copy, Debug, Default)]
pub struct FlatPlate;

impl DerivativeSource for FlatPlate {
    fn name(&self) -> String {
        "theodorsen".into()
    }
    fn at(&self, beta: f64, kk: f64) -> Result<[f64; 18]> {
        if !(kk.is_finite() && kk > 0.0) {
            return Err(Error::Invalid(format!(
                "flat plate: reduced frequency K = {kk} must be positive"
            )));
        }
        Ok(to_thesis(
            Convention::ScanlanWind,
            beta,
            theodorsen::flat_plate(kk),
        ))
    }
    fn yaw_dependent(&self) -> bool {
        false
    }
    fn k_min(&self) -> f64 {
        0.0
    }
    fn k_max(&self) -> f64 {
        f64::INFINITY
    }
    fn steady(&self, beta: f64) -> Result<[f64; 18]> {
        let mut x = [0.0; 18];
        x[8] = 2.0 * std::f64::consts::PI; // K²H3* → 2π
        x[14] = 0.5 * std::f64::consts::PI; // K²A3* → π/2
        Ok(to_thesis(Convention::ScanlanWind, beta, x))
    }
}

/// Fixed k-free derivatives (thesis convention), $`X^* = \hat X/K^{n}`$.
#[derive(Clone, Copy, Debug)]
pub struct QuasiSteady(pub FlutterDerivatives);

impl DerivativeSource for QuasiSteady {
    fn name(&self) -> String {
        "quasi-steady".into()
    }
    fn at(&self, _beta: f64, kk: f64) -> Result<[f64; 18]> {
        Ok(std::array::from_fn(|i| self.0 .0[i] / kk.powi(k_power(i))))
    }
    fn yaw_dependent(&self) -> bool {
        false
    }
    fn k_min(&self) -> f64 {
        0.0
    }
    fn k_max(&self) -> f64 {
        f64::INFINITY
    }
    fn steady(&self, _beta: f64) -> Result<[f64; 18]> {
        Ok(std::array::from_fn(|i| {
            if k_power(i) == 2 {
                self.0 .0[i]
            } else {
                0.0
            }
        }))
    }
}

/// Derivatives at one yaw against the reduced velocity.
#[derive(Clone, Debug, PartialEq)]
struct YawSet {
    beta_deg: f64,
    /// (u_red, 18 derivatives in the file's convention), increasing u_red.
    rows: Vec<(f64, [f64; 18])>,
}

/// A table of measured derivatives (module doc: the file).
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    path: String,
    convention: Convention,
    /// Increasing β; one set with β = NaN when the file has no `beta_deg`.
    sets: Vec<YawSet>,
}

/// The header's columns: no repeats, no unknown names, exactly one of `u_red` / `K`, all
/// 18 derivatives.
fn check_header(h: &[String]) -> std::result::Result<(), String> {
    for (j, c) in h.iter().enumerate() {
        if h[..j].contains(c) {
            return Err(format!("column {c} appears twice"));
        }
        if !(c == "u_red" || c == "K" || c == "beta_deg" || NAMES.contains(&c.as_str())) {
            return Err(format!(
                "unknown column {c:?} (expected u_red or K, beta_deg, P1…A6)"
            ));
        }
    }
    let has = |n: &str| h.iter().any(|c| c == n);
    if has("u_red") == has("K") {
        return Err("the header needs exactly one of u_red (U/(fB)) or K (Bω/U)".into());
    }
    if let Some(n) = NAMES.iter().find(|n| !has(n)) {
        return Err(format!("missing column {n}"));
    }
    Ok(())
}

fn lerp(x0: f64, x1: f64, t: f64) -> f64 {
    x0 + (x1 - x0) * t
}

impl Table {
    /// Parse a derivatives file; `path` names it in errors.
    pub fn parse(text: &str, path: &str) -> Result<Self> {
        let bad = |line: usize, msg: String| Error::Invalid(format!("{path}:{line}: {msg}"));
        let mut convention = Convention::ScanlanWind;
        let mut header: Option<(usize, Vec<String>)> = None;
        let mut data: Vec<(usize, Vec<f64>)> = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let line = i + 1;
            let s = raw.trim();
            if s.is_empty() {
                continue;
            }
            if let Some(c) = s.strip_prefix('#') {
                if let Some(v) = c.trim().strip_prefix("convention:") {
                    convention = v
                        .trim()
                        .parse()
                        .map_err(|e: Error| bad(line, e.to_string()))?;
                }
                continue;
            }
            let cells: Vec<&str> = s.split(',').map(str::trim).collect();
            match &header {
                None => {
                    let h: Vec<String> = cells.iter().map(|c| c.to_string()).collect();
                    check_header(&h).map_err(|m| bad(line, m))?;
                    header = Some((line, h));
                }
                Some((_, h)) => {
                    if cells.len() != h.len() {
                        return Err(bad(
                            line,
                            format!("{} fields, the header has {}", cells.len(), h.len()),
                        ));
                    }
                    let mut v = Vec::with_capacity(cells.len());
                    for (c, name) in cells.iter().zip(h) {
                        let x: f64 = c
                            .parse()
                            .map_err(|_| bad(line, format!("{name} = {c:?} is not a number")))?;
                        if !x.is_finite() {
                            return Err(bad(line, format!("{name} = {c} is not finite")));
                        }
                        v.push(x);
                    }
                    data.push((line, v));
                }
            }
        }
        let Some((hline, h)) = header else {
            return Err(Error::Invalid(format!("{path}: no header line")));
        };
        let col = |name: &str| h.iter().position(|c| c == name);
        let (ured_col, is_k) = match (col("u_red"), col("K")) {
            (Some(c), None) => (c, false),
            (None, Some(c)) => (c, true),
            _ => return Err(bad(hline, "no reduced-velocity column".into())),
        };
        let dcols: Vec<usize> = NAMES
            .iter()
            .map(|n| col(n).ok_or_else(|| bad(hline, format!("missing column {n}"))))
            .collect::<Result<_>>()?;
        let bcol = col("beta_deg");
        if data.is_empty() {
            return Err(Error::Invalid(format!("{path}: no data rows")));
        }
        let mut sets: Vec<YawSet> = Vec::new();
        for (line, v) in &data {
            let r = v[ured_col];
            if r <= 0.0 {
                return Err(bad(
                    *line,
                    format!(
                        "{} = {r} must be positive",
                        if is_k { "K" } else { "u_red" }
                    ),
                ));
            }
            let ured = if is_k {
                2.0 * std::f64::consts::PI / r
            } else {
                r
            };
            let beta = bcol.map_or(f64::NAN, |c| v[c]);
            if bcol.is_some() && !(-180.0..=180.0).contains(&beta) {
                return Err(bad(
                    *line,
                    format!("beta_deg = {beta} must be in [-180, 180]"),
                ));
            }
            let x: [f64; 18] = std::array::from_fn(|i| v[dcols[i]]);
            match sets
                .iter_mut()
                .find(|s| s.beta_deg == beta || (s.beta_deg.is_nan() && beta.is_nan()))
            {
                Some(s) => s.rows.push((ured, x)),
                None => sets.push(YawSet {
                    beta_deg: beta,
                    rows: vec![(ured, x)],
                }),
            }
        }
        sets.sort_by(|a, b| a.beta_deg.total_cmp(&b.beta_deg));
        for s in &mut sets {
            s.rows.sort_by(|a, b| a.0.total_cmp(&b.0));
            if s.rows.len() < 2 {
                return Err(Error::Invalid(format!(
                    "{path}: the yaw set β = {} has {} reduced velocity; at least 2 are needed",
                    s.beta_deg,
                    s.rows.len()
                )));
            }
            if s.rows.windows(2).any(|w| w[1].0 <= w[0].0) {
                return Err(Error::Invalid(format!(
                    "{path}: the yaw set β = {} repeats a reduced velocity",
                    s.beta_deg
                )));
            }
        }
        let first: Vec<f64> = sets[0].rows.iter().map(|r| r.0).collect();
        for s in &sets[1..] {
            let these: Vec<f64> = s.rows.iter().map(|r| r.0).collect();
            if these.len() != first.len()
                || these
                    .iter()
                    .zip(&first)
                    .any(|(a, b)| (a - b).abs() > 1e-9 * b)
            {
                return Err(Error::Invalid(format!(
                    "{path}: the yaw set β = {} has other reduced velocities than β = {}; \
                     every yaw needs the same ones",
                    s.beta_deg, sets[0].beta_deg
                )));
            }
        }
        Ok(Self {
            path: path.to_string(),
            convention,
            sets,
        })
    }

    /// Read and parse a derivatives file.
    pub fn load(path: &str) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
            path: path.to_string(),
            source: e,
        })?;
        Self::parse(&text, path)
    }

    /// The covered reduced-velocity range (U/(fB)).
    pub fn u_red_range(&self) -> (f64, f64) {
        let r = &self.sets[0].rows;
        (r[0].0, r[r.len() - 1].0)
    }

    /// The covered yaw range (deg), or `None` when the table is used at every yaw.
    pub fn beta_range(&self) -> Option<(f64, f64)> {
        let b0 = self.sets[0].beta_deg;
        (!b0.is_nan()).then(|| (b0, self.sets[self.sets.len() - 1].beta_deg))
    }

    /// The file's convention.
    pub fn convention(&self) -> Convention {
        self.convention
    }

    fn in_set(&self, s: &YawSet, ured: f64) -> Result<[f64; 18]> {
        let (lo, hi) = (s.rows[0].0, s.rows[s.rows.len() - 1].0);
        if !(ured >= lo * (1.0 - 1e-12) && ured <= hi * (1.0 + 1e-12)) {
            return Err(Error::Invalid(format!(
                "{}: reduced velocity U/(fB) = {ured:.4} is outside the table's {lo}…{hi}; \
                 extend the table or narrow the search (--u-max, --modes)",
                self.path
            )));
        }
        let j = s
            .rows
            .partition_point(|r| r.0 <= ured)
            .clamp(1, s.rows.len() - 1);
        let (a, b) = (&s.rows[j - 1], &s.rows[j]);
        let t = ((ured - a.0) / (b.0 - a.0)).clamp(0.0, 1.0);
        Ok(std::array::from_fn(|i| lerp(a.1[i], b.1[i], t)))
    }

    fn in_file_convention(&self, beta: f64, ured: f64) -> Result<[f64; 18]> {
        if self.sets.len() == 1 {
            let s = &self.sets[0];
            if s.beta_deg.is_nan() || (s.beta_deg - beta.to_degrees()).abs() < 1e-9 {
                return self.in_set(s, ured);
            }
        }
        let bd = beta.to_degrees();
        let (lo, hi) = (
            self.sets[0].beta_deg,
            self.sets[self.sets.len() - 1].beta_deg,
        );
        if !(bd >= lo - 1e-9 && bd <= hi + 1e-9) {
            return Err(Error::Invalid(format!(
                "{}: an element's yaw β = {bd:.3}° is outside the table's β range {lo}…{hi}°",
                self.path
            )));
        }
        if self.sets.len() == 1 {
            return self.in_set(&self.sets[0], ured);
        }
        let j = self
            .sets
            .partition_point(|s| s.beta_deg <= bd)
            .clamp(1, self.sets.len() - 1);
        let (a, b) = (&self.sets[j - 1], &self.sets[j]);
        let t = ((bd - a.beta_deg) / (b.beta_deg - a.beta_deg)).clamp(0.0, 1.0);
        let (xa, xb) = (self.in_set(a, ured)?, self.in_set(b, ured)?);
        Ok(std::array::from_fn(|i| lerp(xa[i], xb[i], t)))
    }
}

impl DerivativeSource for Table {
    fn name(&self) -> String {
        self.path.clone()
    }
    fn at(&self, beta: f64, kk: f64) -> Result<[f64; 18]> {
        if !(kk.is_finite() && kk > 0.0) {
            return Err(Error::Invalid(format!(
                "{}: reduced frequency K = {kk} must be positive",
                self.path
            )));
        }
        let x = self.in_file_convention(beta, 2.0 * std::f64::consts::PI / kk)?;
        Ok(to_thesis(self.convention, beta, x))
    }
    fn yaw_dependent(&self) -> bool {
        self.beta_range().is_some()
    }
    fn k_min(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.u_red_range().1
    }
    fn k_max(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.u_red_range().0
    }
    fn steady(&self, beta: f64) -> Result<[f64; 18]> {
        let kk = self.k_min();
        let x = self.at(beta, kk)?;
        Ok(std::array::from_fn(|i| {
            if k_power(i) == 2 {
                x[i] * kk * kk
            } else {
                0.0
            }
        }))
    }
}

/// `theodorsen` (the flat plate) or a derivatives file.
pub fn load(spec: &str) -> Result<Box<dyn DerivativeSource>> {
    if spec == "theodorsen" {
        Ok(Box::new(FlatPlate))
    } else {
        Ok(Box::new(Table::load(spec)?))
    }
}
