//! Frequency-dependent hydrodynamics of a floating body: the $`6\times6`$ added mass
//! $`A(\omega)`$ and radiation (potential) damping $`B(\omega)`$ in the body's axes (thesis
//! Fig. 15, eq. 179 with the damping of eq. 195; issue 22).
//!
//! Two file formats are read:
//!
//! * the project's JSON (`format: "skewwind-hydro"`, version 1; `data/bridge/hydro/`,
//!   `derivations/pontoon-hydrodynamics.md`), SI units;
//! * the WAMIT `.1` exchange format (lines `PER I J Ā B̄`, non-dimensional), which Capytaine
//!   writes and most hydrodynamic codes read: $`A = \rho L^k\bar A`$,
//!   $`B = \rho\,\omega L^k\bar B`$ with $`k = 3, 4, 5`$ for a translation pair, a mixed pair and
//!   a rotation pair, and the length scale $`L`$ (ULEN) and the density $`\rho`$ given by the
//!   caller, since the file holds neither. A period `PER = −1` is the infinite period
//!   ($`\omega \to 0`$) and `PER = 0` the zero period ($`\omega \to \infty`$), WAMIT's convention
//!   (as Capytaine's exporter writes it); there only $`\bar A`$ is given.
//!
//! **Which nodes.** A JSON file may key the body to the structure it was made for: an
//! optional `nodes` list of `{"node": id, "axes": [[…], […], […]]}`, one per body node, with
//! the node id of the structure (the bridge model's 0-based node numbering: girder nodes
//! first, then the pontoons) and the body's axes (rows: its x, y and z in global axes; the
//! axes A and B are given in). A keyed file is checked against the structure it is applied
//! to ([`HydroDatabase::check_nodes`]): the same number of bodies, the same node ids, the same
//! axes. Without `nodes` the one body's matrices apply at every pontoon, in each pontoon's
//! own axes (the shipped database; pontoon–pontoon interaction neglected). A `.1` file
//! holds no keys.
//!
//! Between tabulated frequencies every entry is interpolated linearly in $`\omega`$ (as the
//! thesis author's code does), and below the first one towards the zero-frequency limit
//! $`A(0)`$, $`B(0) = 0`$ when the file gives $`A(0)`$; outside that a frequency is an error naming
//! the file, never an extrapolation.

use super::error::BridgeError;
use nalgebra::{Matrix3, Matrix6, SymmetricEigen};

/// The DOF names, in order.
pub const DOFS: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

/// Relative asymmetry of a matrix tolerated before it is refused (of its largest entry).
pub const SYMMETRY_TOL: f64 = 1e-6;

/// A damping matrix whose least eigenvalue is below `−PSD_TOL × its largest` is refused.
pub const PSD_TOL: f64 = 1e-6;

/// The author's fixed periods of the modal basis (s), per pontoon DOF (x, y, z, rx, ry, rz):
/// 100 s for surge, sway and yaw, 6 s for heave and roll, 5 s for pitch
/// (`derivations/bridge-calibration.md`); the off-diagonal entries at
/// [`FIXED_PERIOD_OFF_DIAGONAL`].
pub const FIXED_PERIODS: [f64; 6] = [100.0, 100.0, 6.0, 6.0, 5.0, 100.0];

/// The period (s) of the off-diagonal entries in the fixed-period matrices: the long-period
/// limit, as the thesis author's companion code takes them (1000 s).
pub const FIXED_PERIOD_OFF_DIAGONAL: f64 = 1000.0;

/// One body's frequency-dependent added mass and damping.
#[derive(Clone, Debug, PartialEq)]
pub struct HydroDatabase {
    /// Where it was read from (for errors).
    pub source: String,
    /// The tabulated circular frequencies (rad/s), strictly increasing, > 0.
    pub omega: Vec<f64>,
    /// $`A(\omega_i)`$ (kg, kg m, kg m²).
    pub added_mass: Vec<Matrix6<f64>>,
    /// $`B(\omega_i)`$ (N s/m, N s, N m s).
    pub damping: Vec<Matrix6<f64>>,
    /// $`A(0)`$, when given.
    pub added_mass_zero: Option<Matrix6<f64>>,
    /// $`A(\infty)`$, when given.
    pub added_mass_infinite: Option<Matrix6<f64>>,
    /// The file's provenance (free form).
    pub provenance: serde_json::Value,
    /// The structure nodes the body is keyed to (`nodes`), if the file keys it.
    pub nodes: Option<Vec<BodyNode>>,
}

/// One node a keyed database applies at: its id and the body's axes there.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyNode {
    /// The node id (the bridge model's 0-based numbering).
    pub node: usize,
    /// Rows: the body's x, y, z in global axes (orthonormal, right-handed).
    pub axes: Matrix3<f64>,
}

/// Tolerance of the orthonormality of a keyed node's axes and of their agreement with the
/// structure's (max abs entry difference).
pub const AXES_TOL: f64 = 1e-6;

fn err(source: &str, line: Option<usize>, msg: impl Into<String>) -> BridgeError {
    BridgeError::HydroDatabase {
        path: source.to_string(),
        reason: match line {
            Some(l) => format!("line {l}: {}", msg.into()),
            None => msg.into(),
        },
    }
}

fn matrix_from_json(
    v: &serde_json::Value,
    source: &str,
    field: &str,
) -> Result<Matrix6<f64>, BridgeError> {
    let bad = || {
        err(
            source,
            None,
            format!("field `{field}`: expected a 6×6 array of numbers"),
        )
    };
    let rows = v.as_array().ok_or_else(bad)?;
    if rows.len() != 6 {
        return Err(bad());
    }
    let mut m = Matrix6::zeros();
    for (i, r) in rows.iter().enumerate() {
        let r = r.as_array().ok_or_else(bad)?;
        if r.len() != 6 {
            return Err(bad());
        }
        for (j, x) in r.iter().enumerate() {
            m[(i, j)] = x.as_f64().ok_or_else(bad)?;
        }
    }
    Ok(m)
}

/// The rows of one period of a `.1` file: (period, A, B, which entries were seen, the
/// period's first line).
type PeriodRows = (f64, Matrix6<f64>, Matrix6<f64>, [[bool; 6]; 6], usize);

/// The k of the WAMIT scaling $`L^k`$ for the DOF pair (i, j) (0-based).
fn wamit_k(i: usize, j: usize) -> i32 {
    3 + i32::from(i >= 3) + i32::from(j >= 3)
}

/// The `nodes` list of a keyed JSON file: objects `{"node": id, "axes": 3×3}`, ids unique,
/// axes orthonormal and right-handed (within [`AXES_TOL`]).
fn parse_nodes(v: &serde_json::Value, source: &str) -> Result<Vec<BodyNode>, BridgeError> {
    let list = v.as_array().ok_or_else(|| {
        err(
            source,
            None,
            "field `nodes`: expected an array of {\"node\", \"axes\"}",
        )
    })?;
    if list.is_empty() {
        return Err(err(source, None, "field `nodes` is empty"));
    }
    let mut out: Vec<BodyNode> = Vec::with_capacity(list.len());
    for (i, e) in list.iter().enumerate() {
        let f = format!("nodes[{i}]");
        let node = e
            .get("node")
            .and_then(|x| x.as_u64())
            .and_then(|x| usize::try_from(x).ok())
            .ok_or_else(|| {
                err(
                    source,
                    None,
                    format!("field `{f}.node`: expected a node id (a whole number >= 0)"),
                )
            })?;
        if let Some(j) = out.iter().position(|b| b.node == node) {
            return Err(err(
                source,
                None,
                format!("field `{f}.node`: node {node} is listed twice (also nodes[{j}])"),
            ));
        }
        let bad = || {
            err(
                source,
                None,
                format!("field `{f}.axes`: expected a 3×3 array of numbers (rows: the body's x, y, z in global axes)"),
            )
        };
        let rows = e.get("axes").and_then(|x| x.as_array()).ok_or_else(bad)?;
        if rows.len() != 3 {
            return Err(bad());
        }
        let mut axes = Matrix3::zeros();
        for (r, row) in rows.iter().enumerate() {
            let row = row.as_array().filter(|x| x.len() == 3).ok_or_else(bad)?;
            for (c, x) in row.iter().enumerate() {
                axes[(r, c)] = x.as_f64().filter(|x| x.is_finite()).ok_or_else(bad)?;
            }
        }
        let dev = (axes * axes.transpose() - Matrix3::identity()).amax();
        if dev > AXES_TOL || axes.determinant() < 0.0 {
            return Err(err(
                source,
                None,
                format!(
                    "field `{f}.axes`: not a rotation (|R Rᵀ − I| = {dev:.2e}, det = {:.6})",
                    axes.determinant()
                ),
            ));
        }
        out.push(BodyNode { node, axes });
    }
    Ok(out)
}

impl HydroDatabase {
    /// A keyed database against the structure it is applied to: `pontoons` lists each body
    /// node of the structure, (node id, axes). Unkeyed, it applies at every one. Keyed, the
    /// counts, the node ids and the axes (within [`AXES_TOL`]) must agree; an error names the
    /// file and the node.
    pub fn check_nodes(&self, pontoons: &[(usize, Matrix3<f64>)]) -> Result<(), BridgeError> {
        let Some(keys) = &self.nodes else {
            return Ok(());
        };
        let s = &self.source;
        if keys.len() != pontoons.len() {
            return Err(err(
                s,
                None,
                format!(
                    "field `nodes` keys {} bodies; the structure has {} pontoons (nodes {}…{})",
                    keys.len(),
                    pontoons.len(),
                    pontoons.first().map_or(0, |p| p.0),
                    pontoons.last().map_or(0, |p| p.0)
                ),
            ));
        }
        for (i, k) in keys.iter().enumerate() {
            let Some((_, axes)) = pontoons.iter().find(|(n, _)| *n == k.node) else {
                return Err(err(
                    s,
                    None,
                    format!(
                        "field `nodes[{i}].node`: node {} is not a pontoon node of the structure (its pontoons are nodes {}…{})",
                        k.node,
                        pontoons.first().map_or(0, |p| p.0),
                        pontoons.last().map_or(0, |p| p.0)
                    ),
                ));
            };
            let d = (k.axes - axes).amax();
            if d > AXES_TOL {
                return Err(err(
                    s,
                    None,
                    format!(
                        "field `nodes[{i}].axes`: the axes at node {} differ from the structure's pontoon axes there by {d:.3e} (max entry)",
                        k.node
                    ),
                ));
            }
        }
        Ok(())
    }

    /// The project's JSON format (`format: "skewwind-hydro"`, version 1).
    pub fn from_json_str(text: &str, source: &str) -> Result<Self, BridgeError> {
        let v: serde_json::Value = serde_json::from_str(text).map_err(|e| BridgeError::Json {
            path: source.to_string(),
            source: e,
        })?;
        let field = |k: &str| {
            v.get(k)
                .ok_or_else(|| err(source, None, format!("missing field `{k}`")))
        };
        if field("format")?.as_str() != Some("skewwind-hydro") {
            return Err(err(
                source,
                None,
                "field `format` must be \"skewwind-hydro\"",
            ));
        }
        if field("version")?.as_u64() != Some(1) {
            return Err(err(source, None, "field `version` must be 1"));
        }
        let dofs: Vec<&str> = field("dofs")?
            .as_array()
            .map(|a| a.iter().filter_map(|x| x.as_str()).collect())
            .unwrap_or_default();
        if dofs != DOFS {
            return Err(err(
                source,
                None,
                format!("field `dofs` must be {DOFS:?} (in that order)"),
            ));
        }
        let omega: Vec<f64> = field("omega_rad_s")?
            .as_array()
            .ok_or_else(|| err(source, None, "field `omega_rad_s`: expected an array"))?
            .iter()
            .enumerate()
            .map(|(i, x)| {
                x.as_f64().ok_or_else(|| {
                    err(
                        source,
                        None,
                        format!("field `omega_rad_s[{i}]`: not a number"),
                    )
                })
            })
            .collect::<Result<_, _>>()?;
        let list = |k: &str| -> Result<Vec<Matrix6<f64>>, BridgeError> {
            field(k)?
                .as_array()
                .ok_or_else(|| err(source, None, format!("field `{k}`: expected an array")))?
                .iter()
                .enumerate()
                .map(|(i, m)| matrix_from_json(m, source, &format!("{k}[{i}]")))
                .collect()
        };
        let opt = |k: &str| -> Result<Option<Matrix6<f64>>, BridgeError> {
            v.get(k).map(|m| matrix_from_json(m, source, k)).transpose()
        };
        let nodes = v.get("nodes").map(|n| parse_nodes(n, source)).transpose()?;
        let db = Self {
            source: source.to_string(),
            added_mass: list("added_mass")?,
            damping: list("damping")?,
            added_mass_zero: opt("added_mass_zero_frequency")?,
            added_mass_infinite: opt("added_mass_infinite_frequency")?,
            provenance: v.get("provenance").cloned().unwrap_or_default(),
            omega,
            nodes,
        };
        db.validate()?;
        Ok(db)
    }

    /// A WAMIT `.1` file with length scale `ulen` (m) and density `rho` (kg/m³).
    pub fn from_wamit1(text: &str, source: &str, ulen: f64, rho: f64) -> Result<Self, BridgeError> {
        for (name, x) in [("ULEN", ulen), ("rho", rho)] {
            if !(x.is_finite() && x > 0.0) {
                return Err(err(
                    source,
                    None,
                    format!("{name} = {x} must be a positive number"),
                ));
            }
        }
        // per period: (period, A, B, which entries seen, its first line)
        let mut finite: Vec<PeriodRows> = Vec::new();
        let mut zero = None::<(Matrix6<f64>, [[bool; 6]; 6])>;
        let mut inf = None::<(Matrix6<f64>, [[bool; 6]; 6])>;
        for (n, line) in text.lines().enumerate() {
            let ln = n + 1;
            let t = line.trim();
            if t.is_empty() {
                continue;
            }
            let f: Vec<&str> = t.split_whitespace().collect();
            if f.len() != 4 && f.len() != 5 {
                return Err(err(
                    source,
                    Some(ln),
                    format!("expected `PER I J Abar [Bbar]`, got {} fields", f.len()),
                ));
            }
            let num = |k: usize, what: &str| -> Result<f64, BridgeError> {
                let x: f64 = f[k].parse().map_err(|_| {
                    err(
                        source,
                        Some(ln),
                        format!("{what} \"{}\" is not a number", f[k]),
                    )
                })?;
                if !x.is_finite() {
                    return Err(err(source, Some(ln), format!("{what} is {x}")));
                }
                Ok(x)
            };
            let per = num(0, "PER")?;
            let idx = |k: usize, what: &str| -> Result<usize, BridgeError> {
                match f[k].parse::<usize>() {
                    Ok(v @ 1..=6) => Ok(v - 1),
                    _ => Err(err(
                        source,
                        Some(ln),
                        format!("{what} \"{}\" is not a DOF index 1–6", f[k]),
                    )),
                }
            };
            let (i, j) = (idx(1, "I")?, idx(2, "J")?);
            let abar = num(3, "Abar")?;
            let scale = rho * ulen.powi(wamit_k(i, j));
            if per == -1.0 || per == 0.0 {
                let slot = if per == -1.0 { &mut zero } else { &mut inf };
                let (m, seen) = slot.get_or_insert((Matrix6::zeros(), [[false; 6]; 6]));
                if seen[i][j] {
                    return Err(err(
                        source,
                        Some(ln),
                        format!("DOF pair ({}, {}) given twice", i + 1, j + 1),
                    ));
                }
                m[(i, j)] = abar * scale;
                seen[i][j] = true;
                continue;
            }
            if per < 0.0 {
                return Err(err(
                    source,
                    Some(ln),
                    format!("period {per} s is negative (only −1 = infinite frequency is)"),
                ));
            }
            if f.len() != 5 {
                return Err(err(source, Some(ln), "a finite period needs Bbar"));
            }
            let bbar = num(4, "Bbar")?;
            let omega = std::f64::consts::TAU / per;
            let k = match finite.iter().position(|e| e.0 == per) {
                Some(k) => k,
                None => {
                    finite.push((per, Matrix6::zeros(), Matrix6::zeros(), [[false; 6]; 6], ln));
                    finite.len() - 1
                }
            };
            let e = &mut finite[k];
            if e.3[i][j] {
                return Err(err(
                    source,
                    Some(ln),
                    format!(
                        "DOF pair ({}, {}) given twice at period {per} s",
                        i + 1,
                        j + 1
                    ),
                ));
            }
            e.1[(i, j)] = abar * scale;
            e.2[(i, j)] = bbar * scale * omega;
            e.3[i][j] = true;
        }
        if finite.is_empty() {
            return Err(err(source, None, "no finite period"));
        }
        // periods must come in one monotonic order (decreasing periods = increasing ω, or the reverse)
        let pers: Vec<f64> = finite.iter().map(|e| e.0).collect();
        let dec = pers.windows(2).all(|w| w[1] < w[0]);
        let inc = pers.windows(2).all(|w| w[1] > w[0]);
        if !(dec || inc) {
            let bad = finite
                .windows(2)
                .find(|w| (w[1].0 < w[0].0) != (pers[1] < pers[0]))
                .map(|w| w[1].4)
                .unwrap_or(0);
            return Err(err(source, Some(bad), "the periods are not monotonic"));
        }
        let missing = |seen: &[[bool; 6]; 6]| -> Option<(usize, usize)> {
            (0..6)
                .flat_map(|i| (0..6).map(move |j| (i, j)))
                .find(|&(i, j)| !seen[i][j] && !seen[j][i])
        };
        for e in &finite {
            if let Some((i, j)) = missing(&e.3) {
                return Err(err(
                    source,
                    Some(e.4),
                    format!("period {} s: DOF pair ({}, {}) missing", e.0, i + 1, j + 1),
                ));
            }
        }
        // a pair given on one side only is symmetric by definition
        let fill = |m: &mut Matrix6<f64>, seen: &[[bool; 6]; 6]| {
            for i in 0..6 {
                for j in 0..6 {
                    if !seen[i][j] && seen[j][i] {
                        m[(i, j)] = m[(j, i)];
                    }
                }
            }
        };
        let mut rows: Vec<(f64, Matrix6<f64>, Matrix6<f64>)> = finite
            .into_iter()
            .map(|(per, mut a, mut b, seen, _)| {
                fill(&mut a, &seen);
                fill(&mut b, &seen);
                (std::f64::consts::TAU / per, a, b)
            })
            .collect();
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        let limit = |s: Option<(Matrix6<f64>, [[bool; 6]; 6])>,
                     what: &str|
         -> Result<Option<Matrix6<f64>>, BridgeError> {
            match s {
                None => Ok(None),
                Some((mut m, seen)) => {
                    if let Some((i, j)) = missing(&seen) {
                        return Err(err(
                            source,
                            None,
                            format!("{what}: DOF pair ({}, {}) missing", i + 1, j + 1),
                        ));
                    }
                    fill(&mut m, &seen);
                    Ok(Some(m))
                }
            }
        };
        let db = Self {
            source: source.to_string(),
            omega: rows.iter().map(|r| r.0).collect(),
            added_mass: rows.iter().map(|r| r.1).collect(),
            damping: rows.iter().map(|r| r.2).collect(),
            added_mass_zero: limit(zero, "period −1 (zero frequency)")?,
            added_mass_infinite: limit(inf, "period 0 (infinite frequency)")?,
            provenance: serde_json::json!({"format": "WAMIT .1", "ulen_m": ulen, "rho_kg_m3": rho}),
            nodes: None,
        };
        db.validate()?;
        Ok(db)
    }

    /// Finite, strictly increasing positive frequencies; one A and one B per frequency;
    /// every matrix finite and symmetric; every B positive semi-definite.
    pub fn validate(&self) -> Result<(), BridgeError> {
        let s = &self.source;
        if self.omega.is_empty() {
            return Err(err(s, None, "no frequency"));
        }
        if self.added_mass.len() != self.omega.len() || self.damping.len() != self.omega.len() {
            return Err(err(
                s,
                None,
                format!(
                    "{} frequencies, {} added-mass and {} damping matrices",
                    self.omega.len(),
                    self.added_mass.len(),
                    self.damping.len()
                ),
            ));
        }
        for (i, w) in self.omega.iter().enumerate() {
            if !(w.is_finite() && *w > 0.0) {
                return Err(err(s, None, format!("frequency {i} is {w} rad/s")));
            }
            if i > 0 && *w <= self.omega[i - 1] {
                return Err(err(
                    s,
                    None,
                    format!("frequencies not strictly increasing at {i} ({w} rad/s)"),
                ));
            }
        }
        let check = |m: &Matrix6<f64>, what: String| -> Result<(), BridgeError> {
            if m.iter().any(|x| !x.is_finite()) {
                return Err(err(s, None, format!("{what}: an entry is not finite")));
            }
            let scale = m.amax().max(f64::MIN_POSITIVE);
            let asym = (m - m.transpose()).amax();
            if asym > SYMMETRY_TOL * scale {
                return Err(err(
                    s,
                    None,
                    format!("{what}: not symmetric (|M − Mᵀ| = {asym:.3e}, {:.1e} of its largest entry)", asym / scale),
                ));
            }
            Ok(())
        };
        for (i, w) in self.omega.iter().enumerate() {
            check(&self.added_mass[i], format!("added mass at {w} rad/s"))?;
            check(&self.damping[i], format!("damping at {w} rad/s"))?;
            let b = &self.damping[i];
            let ev = SymmetricEigen::new((b + b.transpose()) * 0.5).eigenvalues;
            let (lo, hi) = (ev.min(), ev.amax());
            if lo < -PSD_TOL * hi.max(f64::MIN_POSITIVE) {
                return Err(err(
                    s,
                    None,
                    format!(
                        "damping at {w} rad/s is not positive semi-definite (eigenvalue {lo:.3e})"
                    ),
                ));
            }
        }
        for (m, what) in [
            (&self.added_mass_zero, "added mass at zero frequency"),
            (
                &self.added_mass_infinite,
                "added mass at infinite frequency",
            ),
        ] {
            if let Some(m) = m {
                check(m, what.to_string())?;
            }
        }
        Ok(())
    }

    /// The frequency range the table covers (rad/s): from 0 when it gives $`A(0)`$ (the
    /// zero-frequency limit, where the radiation damping vanishes), else from its lowest
    /// tabulated frequency, to its highest.
    pub fn range(&self) -> (f64, f64) {
        let lo = if self.added_mass_zero.is_some() {
            0.0
        } else {
            self.omega[0]
        };
        (lo, self.omega[self.omega.len() - 1])
    }

    /// $`A(\omega)`$ and $`B(\omega)`$, linear in ω between the tabulated frequencies; a
    /// frequency outside the table is an error naming it and the file.
    pub fn at(&self, omega: f64) -> Result<(Matrix6<f64>, Matrix6<f64>), BridgeError> {
        let (lo, hi) = self.range();
        if !(omega >= lo && omega <= hi) {
            return Err(err(
                &self.source,
                None,
                format!(
                    "frequency {:.6} Hz ({omega:.6} rad/s) is outside the table's {:.6}–{:.6} Hz: not extrapolated",
                    omega / std::f64::consts::TAU,
                    lo / std::f64::consts::TAU,
                    hi / std::f64::consts::TAU
                ),
            ));
        }
        let k = self.omega.partition_point(|w| *w <= omega);
        if k == 0 {
            // below the first tabulated frequency: between the zero-frequency limit A(0),
            // B(0) = 0 (a body radiates no waves at zero frequency) and the first row
            return match self.added_mass_zero {
                Some(a0) => {
                    let t = omega / self.omega[0];
                    Ok((a0 * (1.0 - t) + self.added_mass[0] * t, self.damping[0] * t))
                }
                None => Ok((self.added_mass[0], self.damping[0])),
            };
        }
        if k >= self.omega.len() {
            let l = self.omega.len() - 1;
            return Ok((self.added_mass[l], self.damping[l]));
        }
        let (w0, w1) = (self.omega[k - 1], self.omega[k]);
        let t = (omega - w0) / (w1 - w0);
        Ok((
            self.added_mass[k - 1] * (1.0 - t) + self.added_mass[k] * t,
            self.damping[k - 1] * (1.0 - t) + self.damping[k] * t,
        ))
    }

    /// The fixed-period matrices of the modal basis (the author's convention): each
    /// diagonal entry at its DOF's period ([`FIXED_PERIODS`]), every off-diagonal entry at
    /// [`FIXED_PERIOD_OFF_DIAGONAL`]; (A, B). A period outside the table is an error.
    pub fn fixed_periods(&self) -> Result<(Matrix6<f64>, Matrix6<f64>), BridgeError> {
        let tau = std::f64::consts::TAU;
        let (mut a, mut b) = self.at(tau / FIXED_PERIOD_OFF_DIAGONAL)?;
        for (d, per) in FIXED_PERIODS.iter().enumerate() {
            let (ad, bd) = self.at(tau / per)?;
            a[(d, d)] = ad[(d, d)];
            b[(d, d)] = bd[(d, d)];
        }
        Ok((a, b))
    }
}
