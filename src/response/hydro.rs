//! The pontoon hydrodynamics of a response (issue 22 item 3; `derivations/response.md` § 18):
//! constant, at the author's fixed periods, or frequency-dependent (eq. 179 with
//! $`\tilde M(\omega)`$, $`\tilde C(\omega)`$; the damping of eq. 195).
//!
//! Every pontoon carries the same body's $`A(\omega)`$, $`B(\omega)`$ in its own axes
//! ([`crate::bridge::hydro_db::HydroDatabase`]); in global axes at its node $`P_{Gs} =
//! T^\top P\,T`$ ([`crate::bridge::element::nodal_to_global`]), so on the modes
//! ```math
//! \begin{aligned}
//! \Phi_p^\top T_p^\top A\,T_p\Phi_p &= \Psi_p^\top A\,\Psi_p \\
//!   &= \sum_{i,j} A_{ij}\,\psi_{p,i}\psi_{p,j}^\top,
//! \end{aligned}
//! ```
//! with $`\Psi_p = T_p\Phi_p`$ (6 × n), and summed over the pontoons
//! $`\sum_p\Psi_p^\top A\Psi_p = \sum_{ij}A_{ij}G_{ij}`$ with the
//! $`n\times n`$ matrices $`G_{ij} = \sum_p\psi_{p,i}\psi_{p,j}^\top`$ computed once. Per frequency
//! bin the modal increments are then 21 scaled sums (A and B are symmetric), full modal
//! coupling included (the off-diagonal $`A_{x,r_y}`$, $`A_{y,r_x}`$ of Fig. 15).
//!
//! The modal basis holds the added mass at the fixed periods
//! ([`crate::bridge::hydro_db::HydroDatabase::fixed_periods`]); the frequency-dependent
//! response adds $`\Delta\tilde M(\omega) = \sum_{ij}(A(\omega) - A_{fixed})_{ij}G_{ij}`$ and
//! $`\tilde C_h(\omega) = \sum_{ij}B_{ij}(\omega)G_{ij}`$ at every bin, so the basis only
//! affects truncation. Pontoon–pontoon interaction is neglected, as in the thesis.

use crate::bridge::hydro_db::HydroDatabase;
use crate::error::{Error, Result};
use faer::{c64, Mat};
use nalgebra::{Matrix3, Matrix6};
use std::sync::Arc;

/// The modal projection of one body's hydrodynamics over its pontoons.
#[derive(Clone, Debug)]
pub struct ModalHydro {
    /// The database.
    pub db: Arc<HydroDatabase>,
    /// $`G_{ij}`$ for $`i \le j`$ (21, in row order), $`G_{ij} + G_{ji}`$ off the diagonal.
    g: Vec<Mat<f64>>,
    /// $`\Psi_p = T_p\Phi_p`$ (6 × n) per pontoon, for the quadratic forms of [`Self::forms`].
    psi: Vec<Mat<f64>>,
    /// The added mass already in the modal basis (pontoon axes).
    pub a_basis: Matrix6<f64>,
}

fn pairs() -> impl Iterator<Item = (usize, usize)> {
    (0..6).flat_map(|i| (i..6).map(move |j| (i, j)))
}

impl ModalHydro {
    /// The projection over the pontoon nodes: `shapes` rows (6 per node) of the modes at
    /// each pontoon (6 × n per pontoon, global axes) and the pontoon frames (rows: the
    /// pontoon's x, y, z in global axes); `a_basis`: the added mass the modes were computed
    /// with.
    pub fn new(
        db: Arc<HydroDatabase>,
        pontoon_rows: &[Mat<f64>],
        frames: &[Matrix3<f64>],
        a_basis: Matrix6<f64>,
    ) -> Result<Self> {
        if pontoon_rows.len() != frames.len() || pontoon_rows.is_empty() {
            return Err(Error::Invalid(format!(
                "hydrodynamics: {} pontoon mode blocks for {} pontoon frames",
                pontoon_rows.len(),
                frames.len()
            )));
        }
        let n = pontoon_rows[0].ncols();
        let mut g: Vec<Mat<f64>> = pairs().map(|_| Mat::zeros(n, n)).collect();
        let mut psis = Vec::with_capacity(frames.len());
        for (rows, r) in pontoon_rows.iter().zip(frames) {
            if rows.nrows() != 6 || rows.ncols() != n {
                return Err(Error::Invalid(format!(
                    "hydrodynamics: a pontoon mode block is {}×{}, expected 6×{n}",
                    rows.nrows(),
                    rows.ncols()
                )));
            }
            // Ψ = T Φ_p, T = diag(R, R)
            let psi = Mat::<f64>::from_fn(6, n, |i, k| {
                let off = if i < 3 { 0 } else { 3 };
                (0..3).map(|c| r[(i - off, c)] * rows[(off + c, k)]).sum()
            });
            for (idx, (i, j)) in pairs().enumerate() {
                let gm = &mut g[idx];
                for b in 0..n {
                    for a in 0..n {
                        let v = psi[(i, a)] * psi[(j, b)];
                        gm[(a, b)] += if i == j {
                            v
                        } else {
                            v + psi[(j, a)] * psi[(i, b)]
                        };
                    }
                }
            }
            psis.push(psi);
        }
        Ok(Self {
            db,
            g,
            psi: psis,
            a_basis,
        })
    }

    /// The 21 quadratic forms $`g_{ij} = x^HG_{ij}x`$ (in the order of the pairs $`i \le j`$)
    /// of a modal vector `x` (n), from $`v_p = \Psi_px`$: $`g_{ii} = \sum_p|v_{p,i}|^2`$,
    /// $`g_{ij} = 2\sum_p\operatorname{Re}(\bar v_{p,i}v_{p,j})`$; real, as every $`G_{ij}`$ is
    /// symmetric. So $`x^H\Delta\tilde M(\omega)x = \sum_{i\le j}(A(\omega) - A_{fixed})_{ij}g_{ij}`$
    /// costs 21 products once the forms are known (the p-k screening of the stability guard).
    pub fn forms(&self, x: &[c64]) -> [f64; 21] {
        let mut out = [0.0; 21];
        for psi in &self.psi {
            let v: [c64; 6] = std::array::from_fn(|i| {
                x.iter().enumerate().map(|(k, xk)| *xk * psi[(i, k)]).sum()
            });
            for (idx, (i, j)) in pairs().enumerate() {
                let p = v[i].conj() * v[j];
                out[idx] += if i == j { p.re } else { 2.0 * p.re };
            }
        }
        out
    }

    /// $`\sum_{i\le j}X_{ij}g_{ij}`$ for the forms `g` of [`Self::forms`].
    pub fn contract(x: &Matrix6<f64>, g: &[f64; 21]) -> f64 {
        pairs().zip(g).map(|((i, j), gij)| x[(i, j)] * gij).sum()
    }

    /// Number of modes.
    pub fn n(&self) -> usize {
        self.g[0].nrows()
    }

    /// $`\sum_{i\le j}X_{ij}G_{ij}`$ of a symmetric $`6\times6`$ matrix X, added to `out`.
    pub fn project_into(&self, x: &Matrix6<f64>, out: &mut Mat<f64>) {
        let n = self.n();
        for (idx, (i, j)) in pairs().enumerate() {
            let s = x[(i, j)];
            if s == 0.0 {
                continue;
            }
            let gm = &self.g[idx];
            for b in 0..n {
                for a in 0..n {
                    out[(a, b)] += s * gm[(a, b)];
                }
            }
        }
    }

    /// $`\sum_{i\le j}X_{ij}G_{ij}`$ (n × n).
    pub fn project(&self, x: &Matrix6<f64>) -> Mat<f64> {
        let mut out = Mat::zeros(self.n(), self.n());
        self.project_into(x, &mut out);
        out
    }

    /// The modal increments at ω (rad/s): $`(\Delta\tilde M, \tilde C_h)`$, added to `dm`, `dc`.
    pub fn add_at(&self, omega: f64, dm: &mut Mat<f64>, dc: &mut Mat<f64>) -> Result<()> {
        let (a, b) = self.db.at(omega).map_err(Error::from)?;
        self.project_into(&(a - self.a_basis), dm);
        self.project_into(&b, dc);
        Ok(())
    }

    /// Refuse a grid the database does not cover (frequencies in Hz).
    pub fn check_covers(&self, f_hz: &[f64]) -> Result<()> {
        let (lo, hi) = self.db.range();
        let tau = std::f64::consts::TAU;
        for f in f_hz {
            if !(tau * f >= lo && tau * f <= hi) {
                return Err(Error::Invalid(format!(
                    "hydrodynamic database {}: the frequency grid reaches {f} Hz, outside the table's {:.6}–{:.6} Hz (not extrapolated)",
                    self.db.source,
                    lo / tau,
                    hi / tau
                )));
            }
        }
        Ok(())
    }
}

impl ModalHydro {
    /// The same projection on the first `n` modes.
    pub fn truncated(&self, n: usize) -> Self {
        Self {
            db: self.db.clone(),
            g: self
                .g
                .iter()
                .map(|m| Mat::from_fn(n, n, |i, j| m[(i, j)]))
                .collect(),
            psi: self
                .psi
                .iter()
                .map(|p| Mat::from_fn(6, n, |i, k| p[(i, k)]))
                .collect(),
            a_basis: self.a_basis,
        }
    }
}

/// Which pontoon hydrodynamics a response (or stability) run uses (`--hydro`).
#[derive(Clone, Debug)]
pub enum HydroModel {
    /// The calibrated constant diagonal added mass with the optional modal ratio ζ_h of
    /// [`super::HydroDamping`] (the model of issue 13).
    Constant(super::HydroDamping),
    /// A database's $`A`$ and $`B`$ at the author's fixed periods (Sec. 5.6.1): the added mass in
    /// the modes, $`\Phi^TB_{fixed}\Phi`$ in the structural damping; no frequency dependence.
    FixedPeriods(Arc<HydroDatabase>),
    /// The fixed-period modal basis with $`A(\omega) - A_{fixed}`$ and $`B(\omega)`$ added at
    /// every frequency (eq. 179; Sec. 5.6.2–5.6.5).
    FrequencyDependent(Arc<HydroDatabase>),
}

impl HydroModel {
    /// `constant`, `fixed-periods`, `frequency-dependent`.
    pub fn label(&self) -> &'static str {
        match self {
            HydroModel::Constant(_) => "constant",
            HydroModel::FixedPeriods(_) => "fixed-periods",
            HydroModel::FrequencyDependent(_) => "frequency-dependent",
        }
    }
    /// The database, if any.
    pub fn database(&self) -> Option<&Arc<HydroDatabase>> {
        match self {
            HydroModel::Constant(_) => None,
            HydroModel::FixedPeriods(d) | HydroModel::FrequencyDependent(d) => Some(d),
        }
    }
}

/// The hydrodynamics of a `--hydro` value: `constant` (with the modal ratio `zeta_h`), or a
/// database at its fixed periods (`fixed-periods`) or frequency-dependent
/// (`frequency-dependent`, or a database FILE: the project's JSON, or a WAMIT `.1` file read
/// with the length scale `ulen` and density `rho`). `shipped` is the project's database, if
/// the build has one. A non-zero `zeta_h` with a database is an error (the database carries
/// its own damping).
pub fn parse_hydro(
    spec: &str,
    zeta_h: f64,
    ulen: f64,
    rho: f64,
    shipped: Option<(&str, &str)>,
) -> Result<HydroModel> {
    if spec == "constant" {
        return Ok(HydroModel::Constant(super::HydroDamping { zeta: zeta_h }));
    }
    if zeta_h != 0.0 {
        return Err(Error::Invalid(format!(
            "--hydro-damping {}% applies to --hydro constant only; --hydro {spec} takes the damping from its database",
            100.0 * zeta_h
        )));
    }
    let load_shipped = || -> Result<Arc<HydroDatabase>> {
        let (text, name) = shipped.ok_or_else(|| {
            Error::Invalid(
                "this build ships no hydrodynamic database: give one with --hydro FILE".into(),
            )
        })?;
        Ok(Arc::new(HydroDatabase::from_json_str(text, name)?))
    };
    match spec {
        "fixed-periods" => Ok(HydroModel::FixedPeriods(load_shipped()?)),
        "frequency-dependent" => Ok(HydroModel::FrequencyDependent(load_shipped()?)),
        path => {
            let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
                path: path.to_string(),
                source: e,
            })?;
            let db = if path.ends_with(".1") {
                HydroDatabase::from_wamit1(&text, path, ulen, rho)?
            } else {
                HydroDatabase::from_json_str(&text, path)?
            };
            Ok(HydroModel::FrequencyDependent(Arc::new(db)))
        }
    }
}

/// The project's shipped BEM database (`data/bridge/hydro/pontoon_bem.json`: Capytaine on the
/// box hull derived from Table 3, `derivations/pontoon-hydrodynamics.md`) and its name.
pub const SHIPPED: Option<(&str, &str)> = Some((
    include_str!("../../data/bridge/hydro/pontoon_bem.json"),
    "data/bridge/hydro/pontoon_bem.json",
));
